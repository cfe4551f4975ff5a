# Issue 20: conf/decision/gear.yaml with traction control on in all three of its
# studies (driver.traction_control: true), so that a team can set the full-
# throttle pick (gear.yaml: off) beside the one the launch mode gives.
# Issue 12, "Decide": which gear ratio for the Baja SAE events (pipelines/analysis/decision.py).
# Its three studies share the axes, gear ratio 5 to 14 by 0.5 and three surfaces,
# and the loss-map motor; the surface is a condition, not a choice, so each
# surface gets its own Pareto front, and the rule picks the gear that falls
# least short of the best on any event on any surface.
description: "Gear ratio for acceleration, endurance and hill climb, with traction control"
design: driveline.gear_ratio
per: [surface]
objectives:
  - study: gear_acceleration_tc
    column: time_to_45_72m_s
    direction: minimize
    label: "45.72 m time (s)"
  - study: gear_endurance_tc
    column: specific_energy_wh_per_km
    direction: minimize
    label: "endurance energy (Wh/km)"
  - study: gear_hill_climb_tc
    column: climbable_grade_deg
    direction: maximize
    label: "climbable grade (deg)"
rule: minimax_shortfall
paper: 8.0                  # Table 3's G_r
