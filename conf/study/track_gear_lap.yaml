# Issue 24: the flying lap of the Baja endurance course (conf/cycle/track/)
# over the gear ratio and the surfaces of conf/decision/gear.yaml's studies
# (the loss-map motor, full throttle), so that it can join that decision as
# an objective: a low gear tops out later on the straights, a high one
# leaves the motor at its speed limit.
description: "Flying lap of the Baja endurance course over gear ratio and surface (loss-map motor)"
scenario: lap
mode: product
axes:
  driveline.gear_ratio: range(5, 14.5, 0.5)
  surface: dry_dirt, loose_gravel, wet_asphalt
fixed:
  driver.traction_control: false
  motor: pmsm_8p4kw_map
figure_columns: [lap_time_s, lap_energy_kwh, speed_min_kmh, lateral_accel_max_mps2]
table_columns: [lap_time_s, lap_energy_kwh, speed_min_kmh, velocity_max_kmh, lateral_accel_max_mps2]
