# Between the motor and the driven wheels, Table 3 "Modified" and Eq. (2):
# a single 8:1 reduction, its efficiency, and the lag of the drive's torque loop.
name: reduction_8to1
gear_ratio: 8.0                # motor.gear, Table 3
gear_efficiency: 0.95          # eta_t, Eq. (2)
torque_time_constant_s: 0.02   # torque loop of the drive (Simscape default order)
