# The Leaf cell's first 3C discharge, the one the data owner's 3C thermocouple file covers (it logs only
# the test's first hour), against the cell fitted from the HPPC tests alone: the thermal set fitted at 1C
# at a rate it never saw. The discharge follows no logged rest; it starts full, as the rested ones after
# their CC-CV charge do (it delivers 28.6 Ah to the cut-off, they 28.5 on average). Nothing here is fitted
# to this file.
#     snakemake --cores 1 results/validation/cell_3c_first/summary.json
name: cell_3c_first
description: Nissan Leaf cell, 3C (91.8 A), the file's first discharge to 3.0 V, with its thermocouples
data: {path: conf/measured/data/nissan_leaf/3C-Discharge-Bitrode-data.csv.gz, format: bitrode_cell}
thermocouples: {path: conf/measured/data/nissan_leaf/Temperature-3C-discharge.lvm.gz, format: labview_thermocouples}
cell: nissan_leaf_2013
thermal: nissan_leaf_2013
arrangement: {modules_in_series: 1, cells_in_series: 1, cells_in_parallel: 1}
cutoff_v: 3.0
rest_min_s: 300.0
overrun_s: 600.0
first_discharge_soc: 1.0
