# Balancing at rest (issue 13, item 2): the pack parked 24 h from a +-10 %
# module SOC mismatch about 0.8, with no balancing, passive bleeds and an
# active module-to-module converter (conf/battery/balancing/bms.yaml). Its
# table gives the time until the modules are within 1 % (time_to_balance_s;
# empty: never) and the energy each spent; its pack figure the SOC and
# voltage spreads against time. Three runs, about 3 s.
description: "Balancing at rest: none, passive and active, from a +-10 % module SOC mismatch (24 h parked)"
scenario: balancing_rest
outputs: timeseries          # 1441 rows a point (the scenario writes a row a minute)
extra_figures: [pack]
mode: product
axes:
  battery.balancing.mode: none, passive, active
figure_columns: [time_to_balance_s, balancing_energy_kwh, module_soc_spread_final]
table_columns: [time_to_balance_s, balancing_energy_kwh, module_soc_spread_initial, module_soc_spread_final]
