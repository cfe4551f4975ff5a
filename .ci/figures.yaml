# The figures of the last recorded run of .ci/run, which wrote this file (commit it after a CI run); the manual's
# page "Measured by CI" (measured.md, made by docs/hooks.py) is built from it. Times in seconds, wall clock.
recorded_by: .ci/run
commit: cfc9096
date: 2026-12-25
machine: 2 cores, Python 3.11.7
environment_s: 75
tests_s: 238
tests_passed: 1435
tests_skipped: 2
tests_unit: 1391
reproducibility_check_s: 318
cluster_step_s: 1174
cluster_tests_passed: 2
total_s: 2004
notes:
  cluster_step_s: the last 13 minutes beside a build of the paper on the same 2 cores (834 s alone at 3dc344e)
  total_s: with the cluster step so slowed
