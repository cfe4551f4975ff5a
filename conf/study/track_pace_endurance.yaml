# Issue 24: the 4 h endurance event on the Baja endurance course over the
# pace the profile plans with (cycle.drive_share, the share of the motor's
# envelope; dry dirt, G_r = 8): at full pace the paper's pack runs out after
# some 66 min, so a slower pace may complete more laps in 4 h: the pace at
# which the pack lasts the event is what a team's driver plans to.
description: "4 h endurance on the Baja endurance course over the planned pace (dry dirt)"
scenario: endurance_track_4h
mode: product
axes:
  cycle.drive_share: 0.25, 0.3, 0.35, 0.4, 0.5, 0.6, 0.75, 0.9   # below 0.2 it stalls on the 8 % climb
fixed:
  surface: dry_dirt
figure_columns: [laps_completed, distance_km, energy_kwh, duration_s]
table_columns: [laps_completed, pack_lasts, duration_s, distance_km, energy_kwh, soc_final]
