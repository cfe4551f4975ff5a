# What the motor & drive of Table 3 "Modified" and Eq. (7) has whatever its loss
# model: included by conf/motor/pmsm_8p4kw.yaml (constant efficiency) and
# pmsm_8p4kw_losses.yaml (rated-point losses), each after its option's schema.
torque_max_nm: 79.22          # motor.maxTorque, Table 3
power_max_w: 8400.0           # motor.maxPower, Table 3 (crossover 106.04 rad/s)
# The paper gives no speed limit. 4500 rpm is a typical limit of the 48-96 V
# PMSMs eBAJA teams use; at G_r = 8 (conf/driveline/) it caps the vehicle at 63.6 km/h.
speed_max_rpm: 4500.0
speed_limit_band_rpm: 100.0   # the speed limiter tapers torque to zero over the last 100 rpm
regen_power_max_w: 8400.0     # regeneration limited to the motoring power rating
# A 5-10 kW PMSM's rotor: an estimate (0.004 to 0.012 kg m^2); an EMRAX 188,
# a larger axial-flux motor, has 0.0134. Through G_r = 8 it counts 64 times
# at the wheels, as much as two wheels.
rotor_inertia_kg_m2: 0.008
