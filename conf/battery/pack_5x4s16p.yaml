# Hierarchical pack of the paper (Section VI): 5 modules in series, each 4S16P.
defaults:
  - cell: simscape_default
  - thermal: simscape_cell     # conf/battery/thermal/: model isothermal, as in the paper
  - balancing: bms             # conf/battery/balancing/: mode none, as in the paper
  - sensors: ideal          # what the BMS measures of each module (model/sensors.py); read only by an estimator
  - estimator: none         # SOC estimation: none (the paper's runs) or ekf, with Coulomb counting beside it
  - _self_
name: pack_5x4s16p
modules_in_series: 5
cells_in_series: 4
cells_in_parallel: 16
wiring_resistance_ohm: 0.05   # battery.inResistance, Table 3 / Eq. (12)
# The cells' share of the pack's mass, for the mass budget (model/mass.py):
# batterydesign.net's "Cell to Pack Mass Ratio" gives 84 % for the BMW i3 pack
# (2013) and 90 % for the BYD Han (2023), large packs with little structure per
# cell; a small pack of 64-cell modules in housings carries more per cell, and
# 80 % is an estimate for it. So each cell adds 69 g / 0.8 = 86.25 g to the pack.
cell_to_pack_mass_ratio: 0.8
soc_initial: 1.0
soc_min: 0.0
soc_regen_max: 1.0
cell_voltage_min_v: 3.0
cell_voltage_max_v: 4.2
cutoff_action: stop
imbalance:                    # a deliberate initial SOC mismatch; none in the paper
  module_soc_offsets: []      # e.g. [0.1, 0.05, 0.0, -0.05, -0.1]: added to soc_initial, module by module
spread:                       # cell-to-cell variation; none in the paper
  capacity_rel_std: 0.0
  resistance_rel_std: 0.0
  soc_std: 0.0
  seed: 0
