# Issue 20: gear_endurance with traction control, one of the three studies of
# conf/decision/gear_tc.yaml: every event of a decision is run with the same
# driver. 57 runs of 4 h.
description: "Endurance, 4 h on the hilly lap, over gear ratio and surface, with traction control (loss-map motor)"
scenario: endurance_lap_4h
mode: product
axes:
  driveline.gear_ratio: range(5, 14.5, 0.5)
  surface: dry_dirt, loose_gravel, wet_asphalt
fixed:
  motor: pmsm_8p4kw_map
  driver.traction_control: true
figure_columns: [specific_energy_wh_per_km, energy_kwh, distance_km, eta_motor_drive]
table_columns: [duration_s, pack_lasts, distance_km, energy_kwh, specific_energy_wh_per_km, soc_final,
                eta_motor_drive]
