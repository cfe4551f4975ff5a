# How the workflow runs a study's points (pipelines/planning/batches.py), not what they compute:
# no point's config reads this file, so changing it reruns nothing but a regrouping.
#
# A study bigger than this needs its own `max_points:` (a grid of a few axes is
# easily 10^5 points: a typo should not plan a day of work).
max_points: 2000
# Points run in batches, one job each, sized to take at most about this long
# (a job's start-up, ~2.5 s of imports and numba's cache, is paid once per batch), ...
target_job_s: 60
# ... and at most the study's share of this many cores (its estimated cost / share_cores), so that a long
# study runs on every core of the 2-core machine the paper is timed on instead of as one job while the other
# idles; a study whose share would cost less than min_split_s is not split (another job's start-up would
# cost more than it saves). Batching depends on this file, never on --cores: a call with other cores
# reruns nothing.
share_cores: 2
min_split_s: 20
# The estimated CPU time of a point: fixed + per simulated second (+ per written timeseries row).
# Measured on the 2-core machine, one process, numba loaded (benchmarks/sweep_scale.py):
point_fixed_s: 0.02              # validation, summary, design figures, the batch table's row
cost_per_simulated_s: 6.0e-5     # the compiled loop and the analytics: ~0.06 s per 1000 s run
timeseries_cost_per_row_s: 2.0e-6  # building and writing a timeseries row (outputs: timeseries)
# ... except where a scenario's duration is only a cap (a run to cut-off, a lap) or its drive costs more per
# second than the reference's (a track, the tyres' slip): its measured CPU time per point instead, the median of
# its study's batch job in the paper's run from clean (benchmarks/paper_from_clean.py; load average 7 to 10,
# where the reference's point measured 0.069 s):
scenario_point_s:
  endurance_lap_4h: 1.4       # gear_endurance: 1.36 s, gear_endurance_tc: 1.42 s (estimate from 4 h: 0.88 s)
  endurance_track_4h: 1.1     # track_gear_endurance: 1.1 s, track_pace_endurance: 1.1 s
  lap: 0.5                    # track_gear_lap: 0.5 s (estimate from its 3600 s cap: 0.24 s)
  to_cutoff: 6.5              # battery_config: 6.47 s (estimate from its 48 h cap: 10.4 s)
  balancing_rest: 2.2         # 2.19 s (estimate: 5.2 s)
  balancing_to_cutoff: 2.4    # 2.43 s (estimate: 6.0 s)
  hill_climb: 0.8             # gear_hill_climb_tc: 0.8 s, gear_hill_climb: 0.2 s (estimate from 30 s: 0.02 s)
# What each job asks a cluster for (the rules' resources; profiles/slurm/, README "Run on a cluster"),
# from jobs measured on this 2-core machine, loaded, by benchmarks/job_sizes.py on its single-node SLURM
# (scripts/slurm_single_node.sh): a job's memory is its whole process tree, as a site's cgroup counts it:
# the SLURM job's Snakemake, its job step's Snakemake (~240 MB each) and the rule's script.
# A study's own `resources:` (runtime_min, mem_mb) replace a batch job's figures.
jobs:
  # a batch job: its wall time before the first point (two Snakemake parses, the script's imports,
  # numba's cache; measured 10 s: 14 s for a batch of 50 reference points of 0.08 s each), ...
  startup_s: 15
  # ... asked for this many times over, with its points' CPU time estimated as above (a shared node
  # runs the loop 4 to 12 times slower than a quiet one), and never less than
  runtime_factor: 5
  min_runtime_min: 5
  # memory: 755 MB before rows, + 0.64 MB per 1000 rows a run records (duration / sim.output_dt_s; measured
  # 761 MB for the reference's 10,001, 865 MB for to_cutoff's 172,801), + 71 MB per 1000 rows with
  # outputs: cells (1000 MB for the reference's script alone, against 285 MB); asked with a third more
  batch_mem_mb: 1000
  mem_mb_per_krow: 1.0
  cells_mb_per_krow: 100
  # every other job (aggregate, tables, figures, report, provenance): scripts of 180 to 290 MB, the longest
  # 11 s (scope_figures)
  rule_runtime_min: 5
  rule_mem_mb: 1000
