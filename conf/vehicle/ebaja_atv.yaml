# eBAJA eATV, Table 3 "Modified" column and Section IV.
name: ebaja_atv
mass_kg: 270.0                # vehicle.mass, Table 3: the total, driver and the paper's pack included
# The mass budget (model/mass.py, total_mass_kg): the paper gives one total,
# 270 kg with its 5 x 4S16P pack, and no split of it, so that total stays the
# configured value and another pack adds or sheds its difference in cells,
# battery.cell.mass_kg / battery.cell_to_pack_mass_ratio each (86.25 g). The
# paper's pack gives exactly 270 kg; 4 modules 264.48 kg, 6 modules 275.52 kg.
# (A split into chassis + driver + pack would have to invent the chassis mass
# and would move every study of vehicle.mass_kg, Table 5's among them.)
mass_includes_cells: 320      # 5 modules x 4 series x 16 parallel: the pack weighed in mass_kg
tire_radius_m: 0.30           # vehicle.tireRollingRadius, Table 3
drag_coefficient: 0.7         # C_D, Eq. (3)
frontal_area_m2: 0.9          # A_f, Eq. (3)
air_density_kg_m3: 1.2        # rho_a, Eq. (3)
wind_speed_mps: 0.0           # v_w, Eq. (3)
gravity_m_s2: 9.81
# Geometry and inertia, for the load transfer and slip of tyre=magic_formula.
# The paper gives none; Baja SAE cars of this size: a 1.52 m (60 in) wheelbase
# and a 0.61 m (24 in) CG height on one team's published spec sheet, 1.50 m
# on others; the rear-engined layout puts about 60 % of the weight on the rear.
wheelbase_m: 1.50
cg_height_m: 0.61             # 24 in, the CG height of that team's spec sheet (it was 0.55, from no source)
cg_to_front_axle_m: 0.90      # 60 % of the static load on the rear axle
driven_axle: rear
# No measured value for a 23-inch knobby wheel and tyre was found; a Formula
# SAE team's model (Georgia Tech HyTech) uses 0.215 kg m^2 for its smaller
# wheel. An estimate, to be replaced by a measurement (bifilar pendulum).
wheel_inertia_kg_m2: 0.35
