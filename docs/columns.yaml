# What each summary column means, for the manual's page "Summary columns" (columns.md, built by docs/hooks.py).
# The columns themselves come from the registry, model/columns.py: the build fails on a column of the registry
# that has no entry here, and on an entry here that the registry no longer has. The unit comes from the name's
# suffix (_kwh, _s, _kmh, ...; SI where there is none, as in the code); `unit:` is given only where the name
# has no unit suffix.

duration_s: {meaning: "time simulated: the scenario's sim.duration_s, or less where the pack's cut-off stopped the run"}
steps: {unit: count, meaning: "time-loop steps taken (of sim.dt_s each)"}
cutoff: {unit: text, meaning: "the pack limit that stopped the run ('' if none: it ran its full duration)"}
energy_kwh: {meaning: "net energy out of the pack's terminals: traction less regeneration"}
energy_traction_kwh: {meaning: "energy the pack delivered while driving"}
energy_regen_kwh: {meaning: "energy regenerative braking returned to the pack"}
charge_ah: {meaning: "net charge drawn from the pack"}
distance_km: {meaning: "distance travelled"}
moved: {unit: "true/false", meaning: "whether the run travelled at least analytics.moved_distance_min_m (else no energy per distance)"}
specific_energy_wh_per_km: {meaning: "energy_kwh per distance_km (Eq. 16); empty for a run that did not move"}
soc_initial: {unit: "1 (fraction)", meaning: "pack state of charge at the start"}
soc_final: {unit: "1 (fraction)", meaning: "pack state of charge at the end"}
soc_drop_charge_ah: {unit: Ah, meaning: "the SOC drop times the pack's capacity: the charge the SOC says was used"}
range_linear_km_initial: {unit: km, meaning: "linear range R_full x SOC at the start (Eq. 15); R_full scales with the pack's rated energy"}
range_linear_km_final: {unit: km, meaning: "linear range R_full x SOC at the end (Eq. 15)"}
range_energy_km_final: {unit: km, meaning: "energy-based range at the end: remaining OCV energy over specific energy (Eq. 17); empty before its warm-up"}
speed_error_rms_kmh: {meaning: "RMS of the reference speed less the vehicle's speed over the written steps"}
speed_error_max_kmh: {meaning: "largest |reference speed - vehicle speed|"}
speed_undershoot_max_kmh: {meaning: "largest amount by which the vehicle fell below the reference speed (0 if never)"}
pack_voltage_min_v: {meaning: "lowest pack terminal voltage of the written steps"}
pack_voltage_max_v: {meaning: "highest pack terminal voltage of the written steps"}
pack_current_max_a: {meaning: "largest pack current of the written steps (discharge positive)"}
pack_current_min_a: {meaning: "smallest pack current of the written steps (negative: charging, regeneration)"}
pack_current_peak_a: {meaning: "largest pack current within the steps, the wheel's sub-steps included"}
shaft_speed_peak_rpm: {meaning: "highest motor shaft speed within the steps"}
drive_power_peak_w: {meaning: "highest DC power at the drive's terminals within the steps"}
cell_voltage_min_v: {meaning: "lowest terminal voltage of any cell"}
motor_torque_max_nm: {meaning: "largest motor torque (motoring)"}
motor_torque_min_nm: {meaning: "smallest motor torque (negative: generating)"}
velocity_max_kmh: {meaning: "highest vehicle speed of the written steps"}
derated_s: {meaning: "time the drive's torque was cut to what the cells could deliver (cell voltage, SOC or pack power limit)"}
regen_limited_s: {meaning: "time regeneration was cut to what the cells could take (cell maximum voltage, SOC 1, battery.soc_regen_max)"}
cell_temperature_peak_k: {meaning: "hottest cell temperature at any written step"}
cell_temperature_final_max_k: {meaning: "hottest cell temperature at the end"}
module_soc_spread_initial: {unit: "1 (fraction)", meaning: "largest less smallest module SOC at the start"}
module_soc_spread_final: {unit: "1 (fraction)", meaning: "largest less smallest module SOC at the end"}
time_to_balance_s: {meaning: "first time the module SOC spread was within 0.01; empty if never"}
balancing_energy_kwh: {meaning: "energy the balancing spent (passive: the bleed resistors; active: the converter's loss)"}
balance_chemical_released_j: {meaning: "chemical energy the cells released: each cell's OCV integrated over the SOC it lost"}
balance_aero_j: {meaning: "work against aerodynamic drag"}
balance_rolling_j: {meaning: "work against rolling resistance"}
balance_grade_j: {meaning: "work against the grade (negative downhill)"}
balance_kinetic_j: {meaning: "kinetic energy at the end: the vehicle's translation and the wheels' and rotor's rotation"}
balance_slip_loss_j: {meaning: "energy lost in the driven tyres' slip (Magic Formula tyres; 0 with rigid ones)"}
balance_brake_j: {meaning: "energy the friction brakes dissipated"}
balance_gear_loss_j: {meaning: "energy lost in the gear"}
balance_motor_loss_j: {meaning: "energy lost in the motor and its drive"}
balance_wiring_loss_j: {meaning: "energy lost in the pack's wiring resistance"}
balance_cell_ohmic_loss_j: {meaning: "energy lost in the cells' series resistance R0"}
balance_cell_rc_loss_j: {meaning: "energy dissipated in the cells' RC branches"}
balance_cell_rc_stored_j: {meaning: "energy still held in the cells' RC branches at the end"}
balance_balancing_j: {meaning: "energy the balancing spent"}
balance_accounted_j: {meaning: "sum of the terms above (kinetic energy, work and every loss)"}
balance_residual_j: {meaning: "chemical energy released less the energy accounted for"}
balance_residual_rel: {meaning: "the residual over the energy moved (every flow's magnitude, halved): the energy balance's check (sim.checks)"}
balance_cell_heat_j: {meaning: "the cells' losses turned into heat (R0 i^2 and what entered the RC branches)"}
balance_reversible_heat_j: {meaning: "the cells' entropic (reversible) heat"}
balance_thermal_stored_j: {meaning: "heat held by the cells' thermal masses at the end: C x each cell's temperature rise"}
balance_coolant_heat_j: {meaning: "heat the cells gave to the coolant"}
balance_thermal_residual_rel: {meaning: "heat put in less heat stored and to the coolant, relative to their magnitudes"}
eta_battery: {unit: "1 (fraction)", meaning: "terminal energy over chemical energy released (Eq. 18, as realised)"}
eta_motor_drive: {unit: "1 (fraction)", meaning: "shaft energy over terminal energy (Eq. 18, as realised)"}
eta_gear: {unit: "1 (fraction)", meaning: "wheel energy over shaft energy (Eq. 18, as realised)"}
eta_total: {unit: "1 (fraction)", meaning: "the product of the three (Eq. 18, as realised)"}
time_to_30_48m_s: {meaning: "time from the standing start to 30.48 m (100 ft); empty if the run never got there"}
traction_bound_30_48m_s: {meaning: "least time to 30.48 m if the driven tyres pushed at their peak grip all the way: a lower bound for any run on the surface"}
time_to_45_72m_s: {meaning: "time from the standing start to 45.72 m (150 ft); empty if the run never got there"}
traction_bound_45_72m_s: {meaning: "least time to 45.72 m if the driven tyres pushed at their peak grip all the way: a lower bound for any run on the surface"}
climbable_grade_deg: {meaning: "steepest grade the run gets up with its own driver (a bisection over runs, to scenario.grade_resolution_deg)"}
climbable_grade_static_deg: {meaning: "steepest grade on which the largest wheel force pulls away at an ideal throttle: a bound, not what a driver gets up"}
time_up_slope_s: {meaning: "time up the scenario's slope (its grade, its first event distance) from a standing start"}
top_speed_reached_kmh: {meaning: "highest speed reached in the run"}
pack_lasts: {unit: "true/false", meaning: "whether the run lasted its full sim.duration_s without the pack's cut-off"}
lap_time_s: {meaning: "scenario lap: the flying lap's time, between the vehicle's crossings of one and two lap lengths (the first lap starts from rest)"}
lap_energy_kwh: {meaning: "scenario lap: the pack's net energy over the flying lap"}
speed_min_kmh: {meaning: "scenario lap: the lowest vehicle speed of the flying lap"}
lateral_accel_max_mps2: {meaning: "scenario lap: the largest lateral acceleration v^2 x curvature of the flying lap, at the vehicle's own position on the track"}
laps_completed: {unit: count, meaning: "scenario endurance_track_4h: whole laps of the track driven, the standing-start lap included"}
lap_length_m: {meaning: "scenario endurance_track_4h: the track's length along the road, as resampled"}
soc_error_rms_cc: {unit: "1 (SOC)", meaning: "Coulomb counting: the largest over modules of the RMS error against the true SOC"}
soc_error_max_cc: {unit: "1 (SOC)", meaning: "Coulomb counting: the largest |error| of any module at any sample"}
soc_error_final_cc: {unit: "1 (SOC)", meaning: "Coulomb counting: the largest |error| at the last sample"}
soc_error_rms_ekf: {unit: "1 (SOC)", meaning: "EKF: the largest over modules of the RMS error against the true SOC"}
soc_error_max_ekf: {unit: "1 (SOC)", meaning: "EKF: the largest |error| of any module at any sample"}
soc_error_final_ekf: {unit: "1 (SOC)", meaning: "EKF: the largest |error| at the last sample"}
tractive_force_max_n: {meaning: "largest tractive force from the motor's peak torque through the gear (Eq. 2)"}
top_speed_kmh: {meaning: "closed-form steady top speed on the flat: where the motor's torque envelope (tapering to zero at its speed limit) through the gear meets the road load; not a speed a run reached"}
crossover_speed_rad_s: {meaning: "motor speed where peak torque meets peak power, P_max / tau_max (Eq. 7)"}
grade_force_15deg_n: {meaning: "grade force on 15 deg (Eq. 5)"}
grade_force_10deg_n: {meaning: "grade force on 10 deg (the paper's example of Eq. 5)"}
rolling_force_n: {meaning: "rolling resistance on the flat, mu_r m g (Eq. 4; Table 5's)"}
hill_margin: {unit: "1 (ratio)", meaning: "tractive_force_max_n over grade_force_15deg_n"}
pack_voltage_nominal_v: {meaning: "pack nominal voltage (Eq. 12, corrected: modules x series groups x cell nominal voltage)"}
pack_capacity_ah: {meaning: "pack nominal capacity: cells in parallel x cell capacity"}
pack_energy_kwh: {meaning: "pack nominal energy: nominal voltage x capacity"}
vehicle_mass_kg: {meaning: "vehicle mass with this pack (the mass budget: vehicle.mass_kg plus or minus each other cell's share)"}
pack_mass_kg: {meaning: "mass of the pack: cells x cell mass over the cell-to-pack mass ratio"}
