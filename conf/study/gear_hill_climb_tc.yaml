# Issue 20: gear_hill_climb with traction control, one of the three studies
# of conf/decision/gear_tc.yaml: the steepest grade the run gets up with the
# drive holding the slip at the tyre's peak, beside the static bound.
description: "Hill climb over gear ratio and surface, with traction control (loss-map motor)"
scenario: hill_climb
mode: product
axes:
  driveline.gear_ratio: range(5, 14.5, 0.5)
  surface: dry_dirt, loose_gravel, wet_asphalt
fixed:
  motor: pmsm_8p4kw_map
  driver.traction_control: true
figure_columns: [climbable_grade_deg, climbable_grade_static_deg, time_up_slope_s]
table_columns: [climbable_grade_deg, climbable_grade_static_deg, time_up_slope_s, velocity_max_kmh, energy_kwh]
