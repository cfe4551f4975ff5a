# Issue 24: the flying lap of the Baja endurance course (conf/cycle/track/) at
# the paper's G_r = 8 on the surfaces of conf/decision/gear.yaml's studies
# (the loss-map motor, full throttle), drawn from its points' timeseries: the
# course coloured by the driven speed, the speed against distance beside the
# profile and its grip limit, and the g-g diagram inside the friction ellipse
# (pipelines/reporting/lap_figures.py). Three laps of some 3 min, 0.1 s rows.
description: "Flying lap of the Baja endurance course at G_r = 8 on three surfaces (loss-map motor)"
scenario: lap
mode: product
outputs: timeseries
axes:
  surface: dry_dirt, loose_gravel, wet_asphalt
fixed:
  driver.traction_control: false
  motor: pmsm_8p4kw_map
extra_figures: [lap_track, lap_speed, lap_gg]
figure_columns: [lap_time_s, lap_energy_kwh, speed_min_kmh, lateral_accel_max_mps2]
table_columns: [lap_time_s, lap_energy_kwh, speed_min_kmh, velocity_max_kmh, lateral_accel_max_mps2]
