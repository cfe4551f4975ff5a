# The Leaf cell's 3C discharges (four rested ones, as cell_2c.yaml's) against the cell fitted from the
# HPPC tests alone: a rate the fit never saw, nothing here fitted to this file. The data owner's
# thermocouple file of this test logs only its first hour (1316 rows of 3 s: the unrested first
# discharge), so no temperature is compared here; cell_3c_first.yaml compares that discharge.
#     snakemake --cores 1 results/validation/cell_3c/summary.json
name: cell_3c
description: Nissan Leaf cell, 3C (91.8 A) constant-current discharges to 3.0 V, 25 degC chamber
data: {path: conf/measured/data/nissan_leaf/3C-Discharge-Bitrode-data.csv.gz, format: bitrode_cell}
cell: nissan_leaf_2013
thermal: nissan_leaf_2013
arrangement: {modules_in_series: 1, cells_in_series: 1, cells_in_parallel: 1}
cutoff_v: 3.0
rest_min_s: 300.0
overrun_s: 600.0
