# Issue 24: the 4 h endurance event on the Baja endurance course over the
# vehicle's mass, 240 to 300 kg as the paper's Table 5 (dry dirt, G_r = 8):
# a lighter vehicle is faster out of each turn and up each climb, and uses
# less energy per lap.
description: "4 h endurance on the Baja endurance course over vehicle mass (dry dirt)"
scenario: endurance_track_4h
mode: product
axes:
  vehicle.mass_kg: 240, 255, 270, 285, 300
fixed:
  surface: dry_dirt
figure_columns: [laps_completed, distance_km, energy_kwh, duration_s]
table_columns: [laps_completed, pack_lasts, duration_s, distance_km, energy_kwh, soc_final]
