# module_0_3c.yaml with the two-branch cell: its own group fit (conf/validation/groups/module123_2rc.yaml),
# fitted from this test as module123.yaml is for the one-branch cell.
#     snakemake --cores 1 results/validation/module_0_3c_2rc/summary.json
name: module_0_3c_2rc
description: Leaf modules 1-3 in series, 6S2P, 0.3C discharge to the first group's 3.0 V, two RC branches
data: {path: conf/measured/data/nissan_leaf/module123-irdischarge-65ah-0_3c.csv.gz, format: bitrode_module}
cell: nissan_leaf_2013_2rc
thermal: nissan_leaf_2013_2rc
arrangement: {modules_in_series: 3, cells_in_series: 2, cells_in_parallel: 2}
groups: module123_2rc
fits_groups: true          # conf/validation/groups/module123_2rc.yaml is fitted from this test
# 0.3C alone barely fixes the cells' resistance: left free it trades against the module cells' OCV
# shape and comes out 0.52-0.70 of the HPPC's. A log-scale deviation of 1 costs as much as 20 mV rms.
resistance_prior_mv: 20.0
# One resistance scale for all six groups: per group, the fitted scales follow each group's starting
# SOC (A1 and A4, which start 4-6 % lower, get the lowest), not its resistance (the step at the
# discharge's onset, dV/I at 1 s: A4 as A3, A1 the lowest), so they stand for the OCV shape of the
# groups' SOC windows and do not carry to other rates (docs/calibration.md).
group_resistance: common
# The test gives how its groups differ, not the module's capacity: it came three weeks after the
# others (4 May 2017 against 10-13 April) and needs 1.9 % less capacity than the 1C and 2C tests
# deliver, which no fit of it can know. So the groups' capacity scales have the calibrated cell's
# mean (1); the test's own level is written beside them. capacity_reference: test keeps it.
capacity_reference: cell
cutoff_v: 3.0
# The module files log only the last 20 s of the rest before the discharge (every group flat to 1 mV).
rest_min_s: 15.0
overrun_s: 600.0
