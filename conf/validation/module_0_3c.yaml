# Three Leaf modules in series (6S2P) at 0.3C (19.5 A) until group A1 reaches 3.0 V: the test the
# group differences are fitted from (conf/validation/groups/module123.yaml, rule fit_groups), so
# this one shows the fit, not a prediction; module_1c.yaml is the prediction. Its capacity is the
# calibrated cell's, not this test's (capacity_reference below), so it delivers more than measured.
#     snakemake --cores 1 results/validation/module_0_3c/summary.json
name: module_0_3c
description: Leaf modules 1-3 in series, 6S2P, 0.3C discharge to the first group's 3.0 V
data: {path: conf/measured/data/nissan_leaf/module123-irdischarge-65ah-0_3c.csv.gz, format: bitrode_module}
cell: nissan_leaf_2013
thermal: nissan_leaf_2013
arrangement: {modules_in_series: 3, cells_in_series: 2, cells_in_parallel: 2}
groups: module123
fits_groups: true          # conf/validation/groups/module123.yaml is fitted from this test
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
