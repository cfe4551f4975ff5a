# Primary config: the paper's "Modified" model (Table 3) on its 1000 s run.
# `schema` (model/config.py) comes first so every group below is type-checked.
defaults:
  - schema
  - vehicle: ebaja_atv
  - surface: paper          # what the tyres roll on: Table 3's rolling resistance, Simscape's dry tarmac
  - tyre: rigid             # rigid: no slip, as the paper's numbers are reproduced; magic_formula: slip and grip
  - driveline: reduction_8to1 # the gear between motor and wheels, its efficiency, the torque loop's lag
  - motor: pmsm_8p4kw
  - driver: pid
  - battery: pack_5x4s16p
  - cycle: atv_competition
  - sim: reference
  - analytics: paper
  - scenario: reference     # a run definition: sets duration, output step, cut-off
  - _self_

# What `python -m model` returns, for a Hydra sweeper (Optuna, an optional extra:
# see the README): a figure of the run's summary, negated to maximise.
objective:
  key: energy_kwh
  direction: minimize

hydra:
  run:
    dir: results/runs/${now:%Y-%m-%d_%H-%M-%S}
  job:
    chdir: false
