# What the report shows and how it labels it. The studies themselves are
# conf/study/*.yaml; every study gets a table and a figure automatically.
reference_study: reference     # its one point is the paper's run behind Fig. 1 to 7

# Columns of results/<study>/summary.parquet drawn against each study's axis;
# the columns of the paper's tables for that study are drawn too.
study_figure:
  # (each where the study's summary has it: the SOC errors only with an estimator, battery/estimator=ekf).
  # Figures of the runs by default; a closed-form column (top_speed_kmh, hill_margin: model/closed_form.py)
  # is drawn where a study's paper table or its own figure_columns names it.
  columns: [energy_kwh, specific_energy_wh_per_km, soc_final, distance_km, velocity_max_kmh,
            soc_error_rms_cc, soc_error_rms_ekf, soc_error_max_cc, soc_error_max_ekf]
  # A paper value beyond a panel's range widens the panel while it stays at most this many
  # times as tall as our values alone; beyond that the value is marked at the panel's edge
  # (a triangle, the value written beside it). A flat column of ours always widens.
  widen_max: 4.0

# Axis titles for summary columns (a column without one is titled by its name).
labels:
  energy_kwh: "Energy (kWh)"
  specific_energy_wh_per_km: "Specific energy (Wh/km)"
  soc_final: "Final SOC (-)"
  distance_km: "Distance (km)"
  top_speed_kmh: "Top speed, closed form (km/h)"
  hill_margin: "Hill margin, 15 deg, closed form (-)"
  tractive_force_max_n: "Max tractive force, Eq. 2 (N)"
  grade_force_15deg_n: "Grade force, 15 deg (N)"
  rolling_force_n: "Rolling resistance (N)"
  pack_voltage_nominal_v: "Nominal pack voltage (V)"
  pack_capacity_ah: "Pack capacity (Ah)"
  pack_energy_kwh: "Nominal pack energy (kWh)"
  range_to_cutoff_km: "Range to cut-off (km)"
  range_linear_km_initial: "Linear range at start (km)"
  range_linear_km_final: "Linear range at end (km)"
  grade_force_10deg_n: "Grade force, 10 deg (N)"
  crossover_speed_rad_s: "Power crossover speed (rad/s)"
  eta_total: "Powertrain efficiency (-)"
  time_to_balance_s: "Time to balance within 1 % (s)"
  balancing_energy_kwh: "Energy spent balancing (kWh)"
  module_soc_spread_initial: "Module SOC spread at start (-)"
  module_soc_spread_final: "Module SOC spread at end (-)"
  cell_temperature_peak_k: "Peak cell temperature (K)"
  cell_temperature_final_max_k: "Hottest cell at the end (K)"
  soc_error_rms_cc: "SOC error RMS, Coulomb counting (-)"
  soc_error_rms_ekf: "SOC error RMS, EKF (-)"
  soc_error_max_cc: "SOC error max, Coulomb counting (-)"
  soc_error_max_ekf: "SOC error max, EKF (-)"
  soc_error_final_cc: "SOC error at the end, Coulomb counting (-)"
  soc_error_final_ekf: "SOC error at the end, EKF (-)"
  eta_motor_drive: "Motor and drive efficiency, realised (-)"
  vehicle_mass_kg: "Vehicle mass with its pack (kg)"
  pack_mass_kg: "Pack mass (kg)"
  time_to_30_48m_s: "Time to 30.48 m (s)"
  time_to_45_72m_s: "Time to 45.72 m (s)"
  traction_bound_45_72m_s: "Traction bound to 45.72 m (s)"
  traction_bound_30_48m_s: "Traction bound to 30.48 m (s)"
  climbable_grade_deg: "Climbable grade, run (deg)"
  climbable_grade_static_deg: "Climbable grade, static bound (deg)"
  time_up_slope_s: "Time up the slope (s)"
  velocity_max_kmh: "Highest speed reached (km/h)"
  lap_time_s: "Flying lap time (s)"
  lap_energy_kwh: "Flying lap energy (kWh)"
  speed_min_kmh: "Lowest speed on the lap (km/h)"
  lateral_accel_max_mps2: "Peak lateral acceleration (m/s2)"
  laps_completed: "Laps completed in 4 h (-)"
  duration_s: "Time driven, to the end or the cut-off (s)"

# Columns of the per-study tables (report/tables/study_<name>.csv), after the axes.
study_table:
  columns: [duration_s, cutoff, distance_km, energy_kwh, specific_energy_wh_per_km, soc_final,
            range_to_cutoff_km, top_speed_kmh, tractive_force_max_n, hill_margin,
            pack_voltage_min_v, pack_current_max_a, motor_torque_max_nm, speed_error_max_kmh,
            soc_error_rms_cc, soc_error_max_cc, soc_error_final_cc, soc_error_rms_ekf, soc_error_max_ekf,
            soc_error_final_ekf]

figures:
  fig1_cycle: "Fig. 1. The 600 s ATV competition drive cycle (reference profile)."
  fig2_velocity: "Fig. 2. Velocity comparison: reference vs. actual vehicle velocity, 1000 s run."
  fig3_soc_distance: "Fig. 3. Battery SOC and cumulative distance."
  fig4_range: "Fig. 4. Estimated range: linear (Eq. 15) and energy-based (Eq. 17) estimators."
  fig5_voltage: "Fig. 5. Pack terminal voltage."
  fig6_torque: "Fig. 6. Motor torque."
  fig7_energy: "Fig. 7. Cumulative energy drawn from the pack (Eq. 14)."
  current: "Current scope: pack current (positive = discharge)."
  modules: "Per-module SOC and voltage of the series modules (identical unless battery.spread gives the cells a spread)."

# The tyre model on every surface of conf/surface/ (rule tyre_curves, pipelines/reporting/event_figures.py):
# the driven tyres' force against their slip at the static load of the reference vehicle.
tyre_figure:
  caption: "Magic Formula force of the driven tyres against their slip ratio on every surface of conf/surface/, at the static driven-axle load of the reference vehicle; a dot marks each peak, D F_z at the peak slip."
  slip_max: 1.0
  points: 401

# Captions of the figures a study file asks for beside its own (its extra_figures key),
# drawn from its points' timeseries (rule study_extra_figure, pipelines/reporting/event_figures.py).
extra_figures:
  runs: "Speed and distance against time, a line per point; the dotted lines are the scenario's event distances, a dot where each run passes them."
  pack: "The pack against time, a line per point: the spread of its module SOCs (the dotted line is the 1 % that counts as balanced), the spread of its cell voltages and, with thermal cells (battery.thermal.model=lumped), the hottest cell's temperature."
  lap_track: "The course seen from above, a panel per point, coloured by the driven speed on the flying lap (the second lap of a standing start), on one colour scale; the triangle is the start line."
  lap_speed: "Speed against the distance from the start line on the flying lap, a panel per point: the grip limit of the curvature (grey), the profile the closed-loop driver follows (the forward pass of the motor's envelope and traction, the backward pass of the brakes, under the grip limit) and the speed the full model drives (dashed); the course's height below."
  lap_gg: "The g-g diagram of the flying lap, a panel per point: longitudinal acceleration the tyres' grip gives (dv/dt, plus the drag and the grade's pull over the mass) against lateral (v^2 kappa, left positive) at every written step, inside the friction ellipse of the surface's peak, mu g (the Magic Formula's D, the same along and across the tyre: a circle), and the one the profile plans with (dotted, cycle.grip_share of it)."
  soc_error: "The worst module's SOC error against time, Coulomb counting (solid) and the EKF (dashed) on the modules' measured current and voltage, a colour per point; log scale, an exact estimate not drawn."
  motor_map: "Each point's operating points (shaft speed, torque; one per written step) on the efficiency map of its motor and drive, motoring above zero torque and generating below, inside the envelope (black); the legend gives each run's realised motor-and-drive efficiency."

# Figures a rule of their own draws for a study (from more than its points' timeseries), shown in
# the study's section when the study is reported: report/figures/study_<study>.<kind>.png.
# When a sensitivity study's indices count as resolved by its sample (pipelines/analysis/sensitivity.py):
# below that, the table says resolved = False with the n that would do, the figure hatches the bar, and
# the job warns.
sensitivity:
  conf_fraction_max: 0.5       # the 95 % half-width at most half the index
  negligible_fraction: 0.05    # or index + half-width under 5 % of the output's largest index
rule_figures:
  soc_estimation:   # pipelines/rules/soc_estimation.smk: the robustness grid and soc_estimation_trace's runs
    errors: "The worst module's SOC error, EKF against Coulomb counting, both on the modules' measured current and voltage: (a), (b) RMS and maximum error against the current sensor's offset, estimators started at the true SOC, the EKF a line per voltage noise; (c) RMS error with the estimators started 0.2 below the truth; (d) the error against time at an offset of 1 % of 1C (study soc_estimation_trace)."

# How figures are written. Both stamps are fixed so that the same data gives
# the same bytes: SVG element ids are salted hashes, PDF dates fall back to
# SOURCE_DATE_EPOCH. Series longer than figure_data_max_points are decimated
# (every k-th sample and the last) in figures/data/<name>.csv.
render:
  svg_hashsalt: ebaja-powertrain
  source_date_epoch: 0
  figure_data_max_points: 300
