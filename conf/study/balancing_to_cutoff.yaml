# The usable capacity balancing gains (issue 13, item 2): the competition
# cycle until the first cell's cut-off from a +-10 % module SOC mismatch, with
# no balancing, passive and active (conf/battery/balancing/bms.yaml): the
# distance against none is the range it gains; its pack figure the SOC and
# voltage spreads against time. Three runs, about 6 s.
description: "Balancing on the road: the range to the first cell's cut-off from a +-10 % mismatch"
scenario: balancing_to_cutoff
outputs: timeseries
timeseries_dt_s: 30.0        # about 1,450 rows a point over the 12 h to the cut-off
extra_figures: [pack]
mode: product
axes:
  battery.balancing.mode: none, passive, active
figure_columns: [distance_km, balancing_energy_kwh, module_soc_spread_final]
table_columns: [distance_km, duration_s, energy_kwh, balancing_energy_kwh, time_to_balance_s, module_soc_spread_final]
