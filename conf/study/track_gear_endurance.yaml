# Issue 24: the 4 h endurance event on the Baja endurance course over the
# gear ratio and the surfaces of conf/decision/gear.yaml's studies (the
# loss-map motor, full throttle), so that laps in 4 h can join that decision
# as an objective. Driven at the profile's pace (cycle.drive_share 0.9), the
# paper's pack runs out before 4 h, so the laps count what the pack gives.
description: "4 h endurance on the Baja endurance course over gear ratio and surface (loss-map motor)"
scenario: endurance_track_4h
mode: product
axes:
  driveline.gear_ratio: range(5, 14.5, 0.5)
  surface: dry_dirt, loose_gravel, wet_asphalt
fixed:
  driver.traction_control: false
  motor: pmsm_8p4kw_map
figure_columns: [laps_completed, distance_km, energy_kwh, duration_s]
table_columns: [laps_completed, pack_lasts, duration_s, distance_km, energy_kwh, soc_final]
