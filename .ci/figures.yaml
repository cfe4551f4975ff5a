# The figures of the last recorded run of .ci/run, which wrote this file (commit it after a CI run); the manual's
# page "Measured by CI" (measured.md, made by docs/hooks.py) is built from it. Times in seconds, wall clock.
recorded_by: .ci/run
commit: c14cb35
date: 2026-12-25
machine: 2 cores, Python 3.11.7
environment_s: 54
tests_s: 173
tests_passed: 1449
tests_skipped: 2
tests_unit: 1405
reproducibility_check_s: 281
cluster_step_s: 717
cluster_tests_passed: 2
total_s: 1389
notes: {}
