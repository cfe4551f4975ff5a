# Every table and figure of the paper, from the studies in conf/study/:
#
#     snakemake --cores 2
#
# A study is one YAML file in conf/study/ (see pipelines/studies.py); drop a
# new one there and the next run simulates its points, aggregates them and
# adds its table and figure to the report. Rules live in pipelines/*.smk,
# the code they run in pipelines/*.py, the physics in model/.

import glob
import os
import sys

from snakemake.utils import min_version

min_version("9.0")

ROOT = workflow.basedir
sys.path.insert(0, ROOT)
# Rule scripts run in their own Python processes and import model/ and pipelines/.
os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (ROOT, os.environ.get("PYTHONPATH")) if p)

from pipelines.plan import PAPER_TABLES, SCOPE_FIGURES, Plan, StudyError, source_digest  # noqa: E402

# `--config conf=DIR` runs the same workflow on another config tree (the tests do).
CONF = os.path.abspath(config.get("conf", os.path.join(ROOT, "conf")))
try:
    PLAN = Plan.load(CONF)
except StudyError as exc:
    sys.exit(f"Study error: {exc}")

wildcard_constraints:
    study=r"[A-Za-z0-9_-]+",
    point=r"[^/]+",


rule all:
    input:
        "report/README.md",


include: "pipelines/simulate.smk"
include: "pipelines/aggregate.smk"
include: "pipelines/report.smk"
