# The paper's published numbers (../shared/seeds/000_842b6938894ac164.txt):
# reference data for the comparison in report/, never an input to a result.
#
# Each compared number names where ours comes from: a study, a column of its
# results/<study>/summary.parquet and, for table rows, the axis value.
# Verdict: "agrees" if |ours - paper| <= tolerance_rel * |paper| (or
# <= tolerance_abs where given), else "differs". `reason` is printed only for
# a number that differs: what we know makes ours and the paper's disagree;
# `note` is printed always.
tolerance_rel:
  analytic: 0.005    # closed-form figures: the paper's rounding, nothing more
  simulated: 0.05    # figures from a simulated run

headline:
  - label: "Cumulative energy, 1000 s run (Sec. VIII-B)"
    paper: 0.149
    unit: kWh
    study: reference
    column: energy_kwh
    kind: simulated
    reason: >-
      Road work on the cycle is 0.102 kWh; through the 0.95 gear and the 0.92
      drive it needs 0.118 kWh. 0.149 kWh implies a chain efficiency of 0.69,
      below the paper's own Eq. (18); its tyre and driveline losses have no
      counterpart in a longitudinal model (the part-load motor loss model,
      motor=pmsm_8p4kw_losses, gives 0.147 kWh).
  - label: "Final SOC, 1000 s run (Fig. 3)"
    paper: 0.996
    unit: "-"
    study: reference
    column: soc_final
    kind: simulated
    tolerance_abs: 0.002
    reason: >-
      Our SOC follows Coulomb counting of the charge drawn (1.42 Ah of 80 Ah).
      The paper's own 0.149 kWh at about 83 V is 1.8 Ah, a drop of 0.022, not
      0.004: the discrepancy the paper itself reports.
  - label: "Linear range at start (Fig. 4)"
    paper: 95.00
    unit: km
    study: reference
    column: range_linear_km_initial
    kind: simulated
    note: "Agrees by construction: R_full of Eq. (15) is set to the paper's 95 km (analytics.range_full_km)."
  - label: "Linear range at 1000 s (Fig. 4)"
    paper: 94.61
    unit: km
    study: reference
    column: range_linear_km_final
    kind: simulated
    tolerance_abs: 0.2
    reason: "Eq. (15) is R_full x SOC, so it inherits the SOC difference above."
  - label: "Maximum tractive force at G_r = 8, Eq. (2a)"
    paper: 2006.2
    unit: N
    study: reference
    column: tractive_force_max_n
    kind: analytic
    reason: "79.22 x 8 x 0.95 / 0.30 = 2006.9 N; the paper's 2006.2 is an arithmetic slip."
  - label: "Grade force at 10 degrees, Eq. (5)"
    paper: 459.8
    unit: N
    study: reference
    column: grade_force_10deg_n
    kind: analytic
  - label: "Power crossover speed, Eq. (7)"
    paper: 106.04
    unit: rad/s
    study: reference
    column: crossover_speed_rad_s
    kind: analytic
  - label: "Powertrain efficiency, Eq. (18)"
    paper: 0.807
    unit: "-"
    study: reference
    column: eta_total
    kind: simulated
    reason: >-
      Ours is realised on the run: battery x motor+drive x gear energy ratios.
      Table 3's 0.92 is the overall motor+drive efficiency, while Eq. (18)
      multiplies in a separate 0.95 converter and a 0.97 battery factor; and
      0.95 x 0.92 x 0.95 x 0.97 is 0.805, not 0.807.
  - label: "Pack energy, 72 V x 80 Ah (Sec. VI-C)"
    paper: 5.76
    unit: kWh
    study: reference
    column: pack_energy_kwh
    kind: analytic

tables:
  table4:
    title: "Table 4. Gear ratio parametric analysis"
    study: gear_ratio
    axis: driveline.gear_ratio
    axis_label: "G_r"
    columns:
      - column: tractive_force_max_n
        label: "F_tract,max (N)"
        kind: analytic
        reason: "Eq. (2) gives tau_max x G_r x 0.95 / 0.30; the paper's values are off by up to 0.04 %."
      - column: top_speed_kmh
        label: "v_max (km/h)"
        kind: analytic
        reason: >-
          Ours is where the motor envelope (4500 rpm limit, our assumption)
          meets the road load, so it scales as 1/G_r. The paper's column does
          not fit any single speed limit: 74.8/63.2 is 1.18, not 8/6 = 1.33.
      - column: energy_kwh
        label: "E_total (kWh)"
        kind: simulated
        reason: >-
          The paper does not say which run these come from; on our
          reconstructed 4 h endurance run the vehicle drives 70.8 km. With
          Table 3's constant 92 % drive efficiency the energy cannot depend on
          G_r (the same wheel work through the same efficiencies); with the
          part-load loss model (motor=pmsm_8p4kw_losses) it rises with G_r on
          this cycle. Neither has the paper's minimum at G_r = 8.
      - column: specific_energy_wh_per_km
        label: "e_spec (Wh/km)"
        kind: simulated
        reason: >-
          The paper's 68 to 81 Wh/km is 3.6 to 4.3 times the road work per km
          of this vehicle on this cycle (18.9 Wh/km at the wheels: aero and
          rolling resistance on the reference run).
      - column: soc_final
        label: "Final SOC"
        kind: simulated
        reason: "Follows from the energy column: our pack ends the 4 h near 0.76."
    rows:   # axis value: paper values in the order of `columns`
      6: [1505.2, 74.8, 5.12, 81.4, 0.112]
      7: [1756.0, 68.1, 4.89, 74.2, 0.151]
      8: [2006.2, 63.2, 4.51, 68.1, 0.217]
      9: [2257.8, 55.7, 4.68, 72.6, 0.188]
      10: [2508.6, 47.3, 4.95, 79.3, 0.141]

  table5:
    title: "Table 5. Vehicle mass sensitivity (G_r = 8, 15 degree grade)"
    study: vehicle_mass
    axis: vehicle.mass_kg
    axis_label: "Mass (kg)"
    columns:
      - column: grade_force_15deg_n
        label: "F_grade,15deg (N)"
        kind: analytic
        reason: "m g sin(15 deg) with g = 9.81; the paper's values are about 0.1 % high."
      - column: rolling_force_n
        label: "F_roll (N)"
        kind: analytic
      - column: hill_margin
        label: "Hill margin"
        kind: analytic
      - column: energy_kwh
        label: "Rel. energy"
        kind: simulated
        relative_to_base: true   # energy / energy at the base configuration's value - 1
        tolerance_abs: 0.02
        reason: >-
          Mass enters the energy only through rolling resistance and the
          kinetic energy not regained; on this cycle aero drag takes 40 % of
          the road work, so energy grows slower than mass.
    rows:
      240: [610.0, 35.3, 3.29, -0.11]
      255: [648.1, 37.5, 3.10, -0.05]
      270: [686.3, 39.7, 2.92, 0.0]
      285: [724.5, 41.9, 2.77, 0.05]
      300: [762.6, 44.1, 2.63, 0.10]

  table6:
    title: "Table 6. Battery pack configuration at 80 Ah (G_r = 8, 270 kg)"
    study: battery_config
    axis: battery.modules_in_series
    axis_label: "Modules"
    columns:
      - column: pack_voltage_nominal_v
        label: "V_nom (V)"
        kind: analytic
      - column: pack_capacity_ah
        label: "Q (Ah)"
        kind: analytic
      - column: pack_energy_kwh
        label: "E_pack (kWh)"
        kind: analytic
      - column: range_to_cutoff_km
        label: "Range (km)"
        kind: simulated
        tolerance_rel: 0.15   # the paper's own stated uncertainty
        reason: >-
          The paper scales its assumed R_full = 95 km with pack energy (Eq. 15).
          Ours is driven: the cycle repeated until the first cell reaches its
          cut-off, at the 22 Wh/km this vehicle needs.
    rows:
      4: [57.6, 80, 4.61, 77]
      5: [72.0, 80, 5.76, 95]
      6: [86.4, 80, 6.91, 114]
    # Why the numbers of the 4- and 6-module packs moved when the mass budget came in (issue 12):
    # one sentence per moved number, under the table in the report.
    notes:
      - >-
        The mass budget (model/mass.py): vehicle.mass_kg = 270 kg is the vehicle with the paper's
        5-module pack of 320 cells (vehicle.mass_includes_cells), and each cell more or fewer adds or
        sheds battery.cell.mass_kg / battery.cell_to_pack_mass_ratio = 69 g / 0.8 = 86.25 g: the
        4-module vehicle weighs 264.48 kg and the 6-module one 275.52 kg (column vehicle_mass_kg of the
        battery_config study), while the 5-module row is the paper's vehicle and did not move.
      - >-
        Range, 4 modules (221.29 km; 218.43 km before the mass budget): 5.52 kg lighter, the vehicle
        needs 1.3 % less energy per km (21.50 against 21.77 Wh/km), so the same pack goes 1.3 % further.
      - >-
        Range, 6 modules (326.78 km; 330.74 km before): 5.52 kg heavier, it needs 1.2 % more per km
        (22.03 Wh/km), so it goes 1.2 % less far.
      - >-
        In the battery_config study's table the same masses move the 4- and 6-module rows:
        duration_s and distance_km with the range; specific_energy_wh_per_km with the mass, as the
        rolling work of Eq. (4) scales with it; energy_kwh by +0.03 % and -0.01 %, as a lighter vehicle
        draws less current (pack_current_max_a 68.34 against 69.62 A), so less is lost in the cells'
        resistance before the cut-off, and a heavier one more (45.25 against 44.51 A); soc_final, the
        SOC of the step at which the first cell reached its cut-off; top_speed_kmh by +-0.003 %, the
        rolling resistance's share of the road load at top speed; hill_margin (2.989 and 2.869
        against 2.928) as the grade force of Eq. (5) scales with the mass; pack_voltage_min_v,
        motor_torque_max_nm and speed_error_max_kmh, as the same cycle asks a lighter vehicle for less
        torque and a heavier one for more. Its new columns vehicle_mass_kg and pack_mass_kg (22.08,
        27.6 and 33.12 kg) are the budget itself.

# Tables 2 and 3 list parameters; they are shown with our value beside the
# paper's, not given verdicts. `ours` is a config key or an analytic column.
table2:
  title: "Table 2. Cell parameters (ModuleType1, MathWorks default Li-ion dataset)"
  rows:
    - {parameter: "SOC breakpoints", symbol: "SOC_vecCell", paper: "[0...1]", unit: "-", ours: battery.cell.soc}
    - {parameter: "Open-circuit voltage", symbol: "V0(SOC)", paper: "3.0-4.2 V table", unit: V, ours: battery.cell.ocv_v}
    - {parameter: "Terminal resistance", symbol: "R0(SOC)", paper: "table", unit: ohm, ours: battery.cell.r0_ohm}
    - {parameter: "Polarisation resistance", symbol: "R1(SOC)", paper: "table", unit: ohm, ours: battery.cell.r1_ohm}
    - {parameter: "Time constant", symbol: "tau1(SOC)", paper: "table", unit: s, ours: battery.cell.tau1_s}
    - {parameter: "Cell capacity", symbol: "Q_cell", paper: 5, unit: Ah, ours: battery.cell.capacity_ah}
    - {parameter: "Cells in series", symbol: "N_s", paper: 4, unit: "-", ours: battery.cells_in_series}
    - {parameter: "Cells in parallel", symbol: "N_p", paper: 16, unit: "-", ours: battery.cells_in_parallel}

table3:
  title: "Table 3. Vehicle and battery parameters (vehicleData.m)"
  rows:
    - {parameter: battery.nominalVoltage, base: 48, paper: 72, unit: V, ours: pack_voltage_nominal_v}
    - {parameter: battery.inResistance, base: 0.005, paper: 0.05, unit: ohm, ours: battery.wiring_resistance_ohm}
    - {parameter: battery.capacity, base: 110, paper: 80, unit: Ah, ours: pack_capacity_ah}
    - {parameter: motor.gear, base: 12, paper: 8, unit: "-", ours: driveline.gear_ratio}
    - {parameter: motor.maxTorque, base: 35, paper: 79.22, unit: Nm, ours: motor.torque_max_nm}
    - {parameter: motor.maxPower, base: 6000, paper: 8400, unit: W, ours: motor.power_max_w}
    - {parameter: motor.overallEfficiency, base: 1.0, paper: 0.92, unit: "-", ours: motor.efficiency}
    - {parameter: vehicle.mass, base: 250, paper: 270, unit: kg, ours: vehicle.mass_kg}
    - {parameter: vehicle.tireRollingRadius, base: 0.2794, paper: 0.300, unit: m, ours: vehicle.tire_radius_m}
    - {parameter: brake.cylinderBore, base: 10, paper: 19.05, unit: mm, ours: null}   # our brakes are a force limit, driver.brake_force_max_n
