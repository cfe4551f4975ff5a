# Paper Table 4: gear ratio 6 to 10 at 270 kg, five-module pack.
description: "Gear ratio sweep (paper Table 4)"
scenario: endurance_4h
mode: product
axes:
  driveline.gear_ratio: range(6, 11)
