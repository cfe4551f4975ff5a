"""Rule simulate_batch (pipelines/rules/simulate.smk): one batch of points, simulated in one process.

I/O only: the job's files and params go to pipelines/jobs/simulate_batch.py; the logic is there.
"""

from pipelines.core import joblog
from pipelines.core.checkout import conf_dir
from pipelines.jobs import simulate_batch

sm = globals()["snakemake"]
joblog.start(sm)
simulate_batch.run(
    conf_dir(sm.config),
    sm.params.study,
    sm.params.batch,
    list(sm.params.points),
    sm.params.digest,
    sm.output.batch,
    code=sm.params.code,
)
