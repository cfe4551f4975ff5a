# eBAJA eATV, Table 3 "Modified" column and Section IV.
name: ebaja_atv
mass_kg: 270.0                # vehicle.mass, Table 3
tire_radius_m: 0.30           # vehicle.tireRollingRadius, Table 3
drag_coefficient: 0.7         # C_D, Eq. (3)
frontal_area_m2: 0.9          # A_f, Eq. (3)
air_density_kg_m3: 1.2        # rho_a, Eq. (3)
wind_speed_mps: 0.0           # v_w, Eq. (3)
rolling_resistance: 0.015     # mu_r, Eq. (4)
gravity_m_s2: 9.81
transmission_efficiency: 0.95 # eta_t, Eq. (2)
