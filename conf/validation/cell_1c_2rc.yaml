# The 1C discharges of cell_1c.yaml against the two-branch cell (conf/calibration/nissan_leaf_2013_2rc.yaml):
# the same test, the same fit method, a second RC branch.
#     snakemake --cores 1 results/validation/cell_1c_2rc/summary.json
name: cell_1c_2rc
description: Nissan Leaf cell, 1C (30.6 A) constant-current discharges to 3.0 V, 25 degC chamber, two RC branches
data: {path: conf/measured/data/nissan_leaf/1C-Discharge-Bitrode-data.csv.gz, format: bitrode_cell}
thermocouples: {path: conf/measured/data/nissan_leaf/Temperature-1C-discharge.lvm.gz, format: labview_thermocouples}
cell: nissan_leaf_2013_2rc
thermal: nissan_leaf_2013_2rc
arrangement: {modules_in_series: 1, cells_in_series: 1, cells_in_parallel: 1}
cutoff_v: 3.0
rest_min_s: 300.0
overrun_s: 600.0
