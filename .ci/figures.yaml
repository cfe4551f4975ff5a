# The figures of the last recorded run of .ci/run, which wrote this file (commit it after a CI run); the manual's
# page "Measured by CI" (measured.md, made by docs/hooks.py) is built from it. Times in seconds, wall clock.
recorded_by: .ci/run
commit: 96fbb36
date: 2026-12-25
machine: 2 cores, Python 3.11.7
environment_s: 59
tests_s: 195
tests_passed: 1484
tests_skipped: 2
tests_unit: 1436
reproducibility_check_s: 301
cluster_step_s: 784
cluster_tests_passed: 2
total_s: 1557
notes: {}
