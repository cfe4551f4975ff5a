# Issue 24: the 4 h endurance event on the Baja endurance course over the
# pack's modules in series, 4 to 8 (paper Table 6: 4, 5 and 6): a module more is
# 5.52 kg more (the mass budget, docs/model.md) and 20 % more energy. Dry
# dirt, G_r = 8.
description: "4 h endurance on the Baja endurance course over modules in series (dry dirt)"
scenario: endurance_track_4h
mode: product
axes:
  battery.modules_in_series: 4, 5, 6, 7, 8
fixed:
  surface: dry_dirt
figure_columns: [laps_completed, distance_km, energy_kwh, vehicle_mass_kg]
table_columns: [laps_completed, pack_lasts, duration_s, distance_km, energy_kwh, soc_final, vehicle_mass_kg]
