# Issue 12: where the gear puts the motor on its efficiency map. One lap of the
# endurance event (600 s) on dry dirt at four gears of conf/decision/gear.yaml's
# range, with the loss-map motor; their timeseries draw the operating points
# on the map (extra_figures: motor_map).
description: "Operating points on the motor map: one endurance lap on dry dirt at four gears"
scenario: endurance_lap_4h
mode: product
axes:
  driveline.gear_ratio: 5.0, 8.0, 11.0, 14.0
fixed:
  surface: dry_dirt
  motor: pmsm_8p4kw_map
  sim.duration_s: 600.0       # one pass of the lap, the cycle's 600 s
outputs: timeseries          # 601 rows a point
extra_figures: [motor_map]
figure_columns: [specific_energy_wh_per_km, eta_motor_drive, velocity_max_kmh]
table_columns: [distance_km, energy_kwh, specific_energy_wh_per_km, eta_motor_drive, motor_torque_max_nm,
                velocity_max_kmh]
