# Issue 12, "Decide": the 4-hour endurance event on the hilly lap over the gear
# ratio and the surfaces of gear_acceleration (see there), with the loss-map
# motor, whose losses depend on the torque and speed the gear asks for (the
# constant-efficiency motor's energy cannot depend on the gear). One of the
# three studies of conf/decision/gear.yaml. 57 runs of 4 h: about 1 s each,
# one batch job.
description: "Endurance, 4 h on the hilly lap, over gear ratio and surface (loss-map motor)"
scenario: endurance_lap_4h
mode: product
axes:
  driveline.gear_ratio: range(5, 14.5, 0.5)
  surface: dry_dirt, loose_gravel, wet_asphalt
fixed:
  driver.traction_control: false   # full throttle: the demand goes to the tyres as asked (conf/study/gear_endurance_tc.yaml: on)
  motor: pmsm_8p4kw_map
figure_columns: [specific_energy_wh_per_km, energy_kwh, distance_km, eta_motor_drive]
table_columns: [duration_s, pack_lasts, distance_km, energy_kwh, specific_energy_wh_per_km, soc_final,
                eta_motor_drive]
