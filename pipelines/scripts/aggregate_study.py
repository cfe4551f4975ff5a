"""Rule aggregate_study (pipelines/rules/aggregate.smk): a study's batch tables joined into its summary table.

I/O only: the job's files and params go to pipelines/jobs/aggregate.py; the logic is there.
"""

from pipelines.core import handed, joblog
from pipelines.jobs import aggregate

sm = globals()["snakemake"]
joblog.start(sm)
aggregate.run(
    list(sm.input),
    sm.output[0],
    handed.read(sm.params.points),
    list(sm.params.axes),
    sm.wildcards.study,
    sm.params.scenario,
    sm.params.description,
)
