# Simscape Battery default Li-ion cell table (Battery Builder ModuleType1),
# Table 2, with the paper's cell capacity Q_cell = 80 Ah / 16 = 5 Ah (Eq. 11).
name: simscape_default
capacity_ah: 5.0
soc:    [0.0,    0.1,    0.25,   0.5,    0.75,   0.9,    1.0]
ocv_v:  [3.5057, 3.566,  3.6337, 3.7127, 3.9259, 4.0777, 4.1928]
r0_ohm: [0.0085, 0.0085, 0.0087, 0.0082, 0.0083, 0.0085, 0.0085]
r1_ohm: [0.0029, 0.0024, 0.0026, 0.0016, 0.0023, 0.0018, 0.0017]
tau1_s: [36.0,   45.0,   105.0,  29.0,   77.0,   33.0,   39.0]
voltage_nominal_v: 3.6        # Section VI-C: 5 x 4 x 3.6 V = 72 V
