# Paper Table 5: total mass 240 to 300 kg at G_r = 8. Its relative energy
# column is taken from the paper's own 1000 s run.
description: "Vehicle mass sensitivity (paper Table 5)"
scenario: reference
mode: product
axes:
  vehicle.mass_kg: 240, 255, 270, 285, 300
