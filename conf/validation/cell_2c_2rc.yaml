# cell_2c.yaml with the two-branch cell (conf/calibration/nissan_leaf_2013_2rc.yaml): a prediction,
# nothing fitted to this file.
#     snakemake --cores 1 results/validation/cell_2c_2rc/summary.json
name: cell_2c_2rc
description: Nissan Leaf cell, 2C (61.2 A) constant-current discharges to 3.0 V, 25 degC chamber, two RC branches
data: {path: conf/measured/data/nissan_leaf/2C-Discharge-Bitrode-data.csv.gz, format: bitrode_cell}
thermocouples: {path: conf/measured/data/nissan_leaf/Temperature-2C-discharge.lvm.gz, format: labview_thermocouples}
cell: nissan_leaf_2013_2rc
thermal: nissan_leaf_2013_2rc
arrangement: {modules_in_series: 1, cells_in_series: 1, cells_in_parallel: 1}
cutoff_v: 3.0
rest_min_s: 300.0
overrun_s: 600.0
