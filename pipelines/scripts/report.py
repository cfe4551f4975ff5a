"""Rule report (pipelines/rules/report.smk): report/README.md and report/user_studies.md.

I/O only: the job's files and params go to pipelines/reporting/report.py; the logic is there.
"""

from pipelines.core import handed, joblog
from pipelines.reporting import report

sm = globals()["snakemake"]
joblog.start(sm)
info = handed.read(sm.params.info)  # studies, decisions, baseline, scenarios (pipelines/core/handed.py)
report.run(
    list(sm.input.tables),
    sm.input.comparison,
    list(sm.input.figures),
    list(sm.input.study_tables),
    list(sm.input.study_figures),
    sm.input.report_conf,
    info["studies"],
    info["baseline"],
    info["scenarios"],
    sm.output.readme,
    sm.output.user_studies,
    tyre_figure=sm.input.tyre_figure,
    decisions=info["decisions"],
    decision_tables=list(sm.input.decision_tables),
    validation_table=next(iter(sm.input.validation_table), None),
    validation_figures=list(sm.input.validation_figures),
)
