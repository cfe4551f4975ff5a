# The paper's run: 1000 s, i.e. one 600 s pass and 400 s of the next.
duration_s: 1000.0
dt_s: 0.1
output_dt_s: 0.1
record_cells: false
