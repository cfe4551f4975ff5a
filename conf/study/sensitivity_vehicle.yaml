# Global sensitivity of the reference run (issue 10): which of four vehicle and
# drive parameters moves the energy, the specific energy and the top speed, and
# how much through interactions. Sobol' indices by SALib: N = 128 base samples of
# a scrambled Sobol' sequence, cross-sampled (Saltelli), 128 x (4 + 2) = 768 runs
# (N = 32 left 95 % intervals of +-0.3 on the indices; 128 halves them).
# Bounds: +-11 % around the paper's 270 kg; drag and rolling resistance across
# what an ATV body and off-road tyres span; the gear ratios of Table 4.
description: "Sobol' sensitivity of the reference run: mass, drag, rolling resistance, gear ratio"
scenario: reference
# In batches, 768 runs of the reference scenario take about 80 s on 2 cores,
# so the study is part of the paper rebuild and of the committed baseline.
sensitivity:
  method: sobol
  n: 128
  seed: 1
  outputs: [energy_kwh, specific_energy_wh_per_km, top_speed_kmh]
bounds:
  vehicle.mass_kg: [240, 300]
  vehicle.drag_coefficient: [0.5, 0.9]
  surface.rolling_resistance: [0.010, 0.020]
  driveline.gear_ratio: [6, 10]
