# Issue 20: gear_acceleration with traction control (driver.traction_control:
# the drive holds the driven tyres' slip at their peak), one of the three
# studies of conf/decision/gear_tc.yaml. The same axes and motor.
description: "Acceleration, 45.72 m, over gear ratio and surface, with traction control (loss-map motor)"
scenario: acceleration
mode: product
axes:
  driveline.gear_ratio: range(5, 14.5, 0.5)
  surface: dry_dirt, loose_gravel, wet_asphalt
fixed:
  motor: pmsm_8p4kw_map
  driver.traction_control: true
figure_columns: [time_to_45_72m_s, traction_bound_45_72m_s, time_to_30_48m_s]
table_columns: [time_to_30_48m_s, time_to_45_72m_s, traction_bound_45_72m_s, velocity_max_kmh, energy_kwh]
