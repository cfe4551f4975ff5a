# Issue 12, "Decide": which gear ratio for the Baja SAE events (pipelines/analysis/decision.py).
# Its five studies share the axes, gear ratio 5 to 14 by 0.5 and three surfaces,
# and the loss-map motor; the surface is a condition, not a choice, so each
# surface gets its own Pareto front, and the rule picks the gear that falls
# least short of the best on any event on any surface. Issue 24 adds the two
# objectives of the Baja endurance course (conf/cycle/track/): the flying lap's
# time and the whole laps the pack gives in the 4 h event. Laps are whole
# numbers, so gears tie on them; a tie on the largest shortfall goes to the
# smaller sum of shortfalls (pipelines/analysis/decision.py).
description: "Gear ratio for acceleration, endurance, hill climb, lap time and laps in 4 h"
design: driveline.gear_ratio
per: [surface]
objectives:
  - study: gear_acceleration
    column: time_to_45_72m_s
    direction: minimize
    label: "45.72 m time (s)"
  - study: gear_endurance
    column: specific_energy_wh_per_km
    direction: minimize
    label: "endurance energy (Wh/km)"
  - study: gear_hill_climb
    column: climbable_grade_deg
    direction: maximize
    label: "climbable grade (deg)"
  - study: track_gear_lap
    column: lap_time_s
    direction: minimize
    label: "flying lap time (s)"
  - study: track_gear_endurance
    column: laps_completed
    direction: maximize
    label: "laps in 4 h (-)"
rule: minimax_shortfall
paper: 8.0                  # Table 3's G_r
