# Cell temperatures (model/thermal.py). The paper's cells are isothermal at
# their tables' temperature (293 K); `battery.thermal.model=lumped` gives
# each cell a thermal mass, heated by its losses and cooled to the coolant,
# with OCV, R0, R1, tau1 read from the cell's 2-D tables (battery.cell.*_by_temperature).
model: isothermal
# Simscape Battery Builder's default cell thermal mass (ModuleType1 thermal_mass = 100 J/K);
# a 70 g 21700-size cell at about 1.1 kJ/(kg K) gives some 80 J/K.
heat_capacity_j_per_k: 100.0
initial_temperature_k: 293.0      # the tables' 293 K column: a lumped run starts where the paper's stays
coolant_temperature_k: 293.0
# One cell to the coolant (air over the module): h of about 20 W/(m^2 K) over the
# 0.005 m^2 of a 21700-size can. An estimate, not a measured value: the
# figure a team changes first for its own pack.
coolant_conductance_w_per_k: 0.1
cell_to_cell_conductance_w_per_k: 0.0   # conduction between the cells of a group: none unless given
# The entropic heat -i T dU/dT: off, because dU/dT here would come from the
# Simscape table's OCV(T), whose 10 mV steps are not a measured entropic coefficient.
reversible_heat: false
# The 2-D tables are read into a line in SOC per cell at its temperature, and read
# again when the cell has warmed or cooled this much since (or its SOC left the
# line's segment): the steepest table, R1 at 278-293 K, moves 0.02 % per mK, so
# 1 mK holds every parameter within 0.02 % of the exact lookup, and a pack that
# barely warms (the paper's, 0.05 K in 4 h) reads its tables almost never.
# 0 reads them every step.
table_tolerance_k: 0.001
derate_start_k: 318.15            # 45 degC: the BMS starts cutting the discharge current
derate_end_k: 333.15              # 60 degC: none allowed (the usual Li-ion discharge limit)
