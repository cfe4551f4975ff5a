# How the workflow runs a study's points (pipelines/batches.py), not what they compute:
# no point's config reads this file, so changing it reruns nothing but a regrouping.
#
# A study bigger than this needs its own `max_points:` (a grid of a few axes is
# easily 10^5 points: a typo should not plan a day of work).
max_points: 2000
# Points run in batches, one job each, sized to take about this long
# (a job's start-up, ~2.5 s of imports and numba's cache, is paid once per batch).
target_job_s: 60
# The estimated CPU time of a point: fixed + per simulated second (+ per written timeseries row).
# Measured on the 2-core machine, one process, numba loaded (benchmarks/sweep_scale.py):
point_fixed_s: 0.02              # validation, summary, design figures, the batch table's row
cost_per_simulated_s: 6.0e-5     # the compiled loop and the analytics: ~0.06 s per 1000 s run
timeseries_cost_per_row_s: 2.0e-6  # building and writing a timeseries row (outputs: timeseries)
