# The figures of the last recorded run of .ci/run, which wrote this file (commit it after a CI run); the manual's
# page "Measured by CI" (measured.md, made by docs/hooks.py) is built from it. Times in seconds, wall clock.
recorded_by: .ci/run
commit: 088c2f7
date: 2026-12-24
machine: 2 cores, Python 3.11.7
environment_s: 69
tests_s: 306
tests_passed: 1414
tests_skipped: 2
tests_unit: 1370
reproducibility_check_s: 317
cluster_step_s: 758
cluster_tests_passed: 2
total_s: 1698
notes: {}
