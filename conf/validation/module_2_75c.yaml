# Three Leaf modules in series (6S2P) at 2.75C until group A1 reaches 3.0 V: a prediction, with the cells
# fitted from the cell's HPPC and the group differences from the 0.3C test only
# (conf/validation/groups/module123.yaml); nothing here is fitted to this file.
#     snakemake --cores 1 results/validation/module_2_75c/summary.json
name: module_2_75c
description: Leaf modules 1-3 in series, 6S2P, 2.75C discharge to the first group's 3.0 V
data: {path: conf/measured/data/nissan_leaf/module123-irdischarge-65ah-2_75c.csv.gz, format: bitrode_module}
cell: nissan_leaf_2013
thermal: nissan_leaf_2013
arrangement: {modules_in_series: 3, cells_in_series: 2, cells_in_parallel: 2}
groups: module123
cutoff_v: 3.0
# The module files log only the last 20 s of the rest before the discharge (every group flat to 1 mV).
rest_min_s: 15.0
overrun_s: 600.0
