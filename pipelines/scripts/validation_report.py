"""Rule validation_report (pipelines/rules/validation.smk): the report's validation section.

I/O only: the job's files go to pipelines/reporting/validation_report.py; the logic is there.
"""

from pipelines.core import joblog
from pipelines.reporting import validation_report

sm = globals()["snakemake"]
joblog.start(sm)
validation_report.run(
    list(sm.input.summaries),
    list(sm.input.traces),
    list(sm.input.fits),
    sm.input.reference,
    sm.input.report_conf,
    sm.output.table_md,
    sm.output.table_csv,
    list(sm.output.figures),
)
