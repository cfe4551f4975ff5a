# Issue 12, "Decide": the Baja SAE acceleration event (45.72 m from a standing
# start) over the gear ratio and three surfaces, one of the three studies of
# the decision conf/decision/gear.yaml (with gear_hill_climb and
# gear_endurance: the same axes, the same motor). 19 x 3 = 57 runs of 30 s.
# Surfaces: the Baja course's firm dirt, its loose gravel and a wet paved
# section; mud, sand and snow are left out: on them the vehicle cannot pull up
# the endurance lap's 8 % climb (mud, sand) or runs away downhill past the
# motor's speed limit at the highest gears (snow), so the endurance study
# would measure a stuck or a braked-out vehicle, not a gear.
description: "Acceleration, 45.72 m, over gear ratio and surface (loss-map motor)"
scenario: acceleration
mode: product
axes:
  driveline.gear_ratio: range(5, 14.5, 0.5)
  surface: dry_dirt, loose_gravel, wet_asphalt
fixed:
  driver.traction_control: false   # full throttle: the demand goes to the tyres as asked (conf/study/gear_acceleration_tc.yaml: on)
  motor: pmsm_8p4kw_map      # the loss map: where the gear puts the motor on it sets the energy
figure_columns: [time_to_45_72m_s, traction_bound_45_72m_s, time_to_30_48m_s]
table_columns: [time_to_30_48m_s, time_to_45_72m_s, traction_bound_45_72m_s, velocity_max_kmh, energy_kwh]
