# The Leaf cell's 2C discharges (four rested ones, each after a CC-CV charge and 10 min rest; the
# file's first discharge follows no logged rest and is not compared) against the cell fitted from the
# HPPC tests alone (conf/calibration/nissan_leaf_2013.yaml): a rate the fit never saw, nothing here
# fitted to this file. Its thermocouples against the lumped thermal model fitted at 1C:
#     snakemake --cores 1 results/validation/cell_2c/summary.json
name: cell_2c
description: Nissan Leaf cell, 2C (61.2 A) constant-current discharges to 3.0 V, 25 degC chamber
data: {path: conf/measured/data/nissan_leaf/2C-Discharge-Bitrode-data.csv.gz, format: bitrode_cell}
thermocouples: {path: conf/measured/data/nissan_leaf/Temperature-2C-discharge.lvm.gz, format: labview_thermocouples}
cell: nissan_leaf_2013
thermal: nissan_leaf_2013
arrangement: {modules_in_series: 1, cells_in_series: 1, cells_in_parallel: 1}
cutoff_v: 3.0
rest_min_s: 300.0
overrun_s: 600.0
