# module_2_0c.yaml with the two-branch cell (conf/calibration/nissan_leaf_2013_2rc.yaml) and the group
# fit of module_0_3c_2rc.yaml: a prediction, nothing fitted to this file.
#     snakemake --cores 1 results/validation/module_2_0c_2rc/summary.json
name: module_2_0c_2rc
description: Leaf modules 1-3 in series, 6S2P, 2C discharge to the first group's 3.0 V, two RC branches
data: {path: conf/measured/data/nissan_leaf/module123-irdischarge-65ah-2_0c.csv.gz, format: bitrode_module}
cell: nissan_leaf_2013_2rc
thermal: nissan_leaf_2013_2rc
arrangement: {modules_in_series: 3, cells_in_series: 2, cells_in_parallel: 2}
groups: module123_2rc
cutoff_v: 3.0
# The module files log only the last 20 s of the rest before the discharge (every group flat to 1 mV).
rest_min_s: 15.0
overrun_s: 600.0
