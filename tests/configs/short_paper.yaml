# The short paper of the clean-rebuild tests (tests/workflow/test_repro_rebuild.py), made from a copy of conf/
# by tests/helpers.py (short_paper): the reference run and the three studies that conf/published.yaml compares
# with the paper, with every scenario cut to `duration_s`. Its report is the paper's Tables 2 to 6, Fig. 1 to
# 7, the comparison with the paper and each study's table and figure, through the rules that build them.
#
# Left out, as the tests assert nothing of them: the other studies of conf/study/, the decisions
# (conf/decision/), the rule figures (conf/report.yaml), the validations (conf/validation/) and the cell
# calibrations (conf/calibration/). That a clean build of them agrees byte for byte with the accepted report
# is CI's reproducibility check of the whole paper (`python -m pipelines.repro check`, .ci/run).
studies: [reference, gear_ratio, vehicle_mass, battery_config]
duration_s: 60.0
