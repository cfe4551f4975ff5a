# Global sensitivity of the reference run (issue 10): which of four vehicle and
# drive parameters moves the energy, the specific energy and the top speed, and
# how much through interactions. Sobol' indices by SALib: N = 32 base samples of
# a scrambled Sobol' sequence, cross-sampled (Saltelli), 32 x (4 + 2) = 192 runs.
# Bounds: +-11 % around the paper's 270 kg; drag and rolling resistance across
# what an ATV body and off-road tyres span; the gear ratios of Table 4.
description: "Sobol' sensitivity of the reference run: mass, drag, rolling resistance, gear ratio"
scenario: reference
# 192 runs are some 6 minutes on 2 cores, too long for the paper rebuild:
# `snakemake --cores 2 sensitivity` builds them and the indices.
in_report: false
sensitivity:
  method: sobol
  n: 32
  seed: 1
  outputs: [energy_kwh, specific_energy_wh_per_km, top_speed_kmh]
bounds:
  vehicle.mass_kg: [240, 300]
  vehicle.drag_coefficient: [0.5, 0.9]
  vehicle.rolling_resistance: [0.010, 0.020]
  motor.gear_ratio: [6, 10]
