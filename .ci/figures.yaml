# The figures of the last recorded run of .ci/run, which wrote this file (commit it after a CI run); the manual's
# page "Measured by CI" (measured.md, made by docs/hooks.py) is built from it. Times in seconds, wall clock.
recorded_by: .ci/run
commit: 0ef9818
date: 2026-12-25
machine: 2 cores, Python 3.11.7
environment_s: 57
tests_s: 184
tests_passed: 1453
tests_skipped: 2
tests_unit: 1409
reproducibility_check_s: 268
cluster_step_s: 660
cluster_tests_passed: 2
total_s: 1330
notes: {}
