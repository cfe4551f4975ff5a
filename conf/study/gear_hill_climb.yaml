# Issue 12, "Decide": the hill climb over the gear ratio and the surfaces of
# gear_acceleration (see there): the steepest grade the run gets up from
# standstill at full throttle (runs of its own, model/events.py), the static
# bound beside it, and the time up 30 m of 15 deg. One of the three studies of
# conf/decision/gear.yaml.
description: "Hill climb over gear ratio and surface (loss-map motor)"
scenario: hill_climb
mode: product
axes:
  driveline.gear_ratio: range(5, 14.5, 0.5)
  surface: dry_dirt, loose_gravel, wet_asphalt
fixed:
  driver.traction_control: false   # full throttle: the demand goes to the tyres as asked (conf/study/gear_hill_climb_tc.yaml: on)
  motor: pmsm_8p4kw_map
figure_columns: [climbable_grade_deg, climbable_grade_static_deg, time_up_slope_s]
table_columns: [climbable_grade_deg, climbable_grade_static_deg, time_up_slope_s, velocity_max_kmh, energy_kwh]
