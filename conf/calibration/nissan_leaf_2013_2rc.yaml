# The same cell as nissan_leaf_2013.yaml, with two RC branches (rc_branches: 2): R1, tau1 (the fast
# branch, tau1 < 100 s) and R2, tau2 (the slow one) from every pulse's second-order fit (rule calibrate_cell):
#     snakemake --cores 1 conf/battery/cell/nissan_leaf_2013_2rc.yaml
# writes conf/battery/cell/nissan_leaf_2013_2rc.yaml, conf/battery/thermal/nissan_leaf_2013_2rc.yaml and
# results/calibration/nissan_leaf_2013_2rc/fit.json. Use it with battery.cell=nissan_leaf_2013_2rc.
name: nissan_leaf_2013_2rc
description: 2013 Nissan Leaf cell (laminate pouch, LMO/LNO against graphite, 33.1 Ah rated), ORNL
source: Wiggins, Allu and Wang, Battery cell data from a 2013 Nissan Leaf, ORNL, doi:10.5281/zenodo.2580327
format: bitrode_cell
hppc:
  - {path: conf/measured/data/nissan_leaf/NissanLeaf-cell-Low-Current-HPPC-10C.csv.gz, temperature_k: 283.15}
  - {path: conf/measured/data/nissan_leaf/NissanLeaf-cell-Low-Current-HPPC-25C-2.csv.gz, temperature_k: 298.15}
  - {path: conf/measured/data/nissan_leaf/NissanLeaf-cell-Low-Current-HPPC-40C-1.csv.gz, temperature_k: 313.15}
capacity_temperature_k: 298.15
window: sequence
rc_branches: 2
pulse_current_a: 20.0       # the HPPC's 30 A pulses; its low-current discharges are 10 A
pulse_max_s: 60.0           # they last 30 s
rest_min_s: 1800.0          # after the 1 h rests
# Finer where the OCV bends: below 20 % SOC, and every 0.5 % below 2 % where it falls 220 mV, where the
# pseudo-OCV of the final 10 A discharge resolves it (a point every 0.4 % of SOC). The 0.5 % steps were
# chosen after the 1C validation showed its largest error at the knee, with 2 % steps; the values on
# the grid come from the HPPC files alone.
soc_grid: [0.0, 0.005, 0.01, 0.015, 0.02, 0.03, 0.04, 0.05, 0.06, 0.08, 0.1, 0.125, 0.15, 0.175, 0.2, 0.25, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
voltage_nominal_v: 3.8      # datasheet
mass_kg: 0.799              # datasheet
thermal:
  cycler: {path: conf/measured/data/nissan_leaf/1C-Discharge-Bitrode-data.csv.gz, format: bitrode_cell}
  thermocouples: {path: conf/measured/data/nissan_leaf/Temperature-1C-discharge.lvm.gz, format: labview_thermocouples}
rc2_pays_rel: 0.3
