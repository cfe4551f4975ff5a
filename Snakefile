# Every table and figure of the paper, from the studies in conf/study/:
#
#     snakemake --cores 2
#
# A study is one YAML file in conf/study/ (see pipelines/studies/study.py); drop a
# new one there and the next run simulates its points, aggregates them and
# adds its table and figure to the report. Rules live in pipelines/rules/*.smk,
# the script each runs in pipelines/scripts/<rule>.py, the library code behind
# them in pipelines/*.py, the physics in model/ (see pipelines/README.md).
# profiles/default/ sets how a run restarts after a kill.

import os
import subprocess
import sys

from snakemake.utils import min_version

min_version("9.0")

ROOT = workflow.basedir
sys.path.insert(0, ROOT)


# Rule scripts run in their own Python processes and import model/ and
# pipelines/ as installed (pip install -e .): from this checkout, or the jobs
# would run another copy's code. Asked of a fresh interpreter, as a job would.
# (With --use-conda the jobs run in pipelines/envs/pipeline.yaml, which installs it.)
USE_CONDA = "conda" in {str(m).lower() for m in workflow.deployment_settings.deployment_method}
IMPORTED_FROM = (
    ""
    if USE_CONDA
    else subprocess.run(
        # find_spec locates the package without running it (importing model would cost 0.7 s of every call)
        [
            sys.executable,
            "-c",
            "import os, importlib.util as u; print(os.path.dirname(os.path.dirname(u.find_spec('model').origin)))",
        ],
        capture_output=True,
        text=True,
        cwd=os.path.dirname(ROOT),
    ).stdout.strip()
)
if not USE_CONDA and (not IMPORTED_FROM or os.path.realpath(IMPORTED_FROM) != os.path.realpath(ROOT)):
    sys.exit(
        f"Setup error: {sys.executable} imports the project from {IMPORTED_FROM or 'nowhere'}, not from "
        f"{ROOT}; run: pip install -c requirements.lock -e {ROOT}"
    )

from model.io import remove_stale_temporaries  # noqa: E402
from model.schema import ConfigError  # noqa: E402
from pipelines.core.numerics import pin_numpy_simd  # noqa: E402
from pipelines.core.checkout import conf_dir  # noqa: E402
from pipelines.planning.batches import batch_path  # noqa: E402
from pipelines.planning.cache import PlanCache  # noqa: E402
from pipelines.planning.plan import (
    PAPER_TABLES,
    SCOPE_FIGURES,
    READABLE_OUTPUTS,
    DamagedOutput,
    Handoff,
    Plan,
    StudyError,
    existing_outputs,
    measurement_plan,
    missing_report_inputs,
    rebuilt_by_all,
    remove_damaged,
)
from pipelines.core.paths import figure_data_path

# `--config conf=DIR` runs the same workflow on another config tree (the tests do).
CONF = conf_dir(config)
# Study files are read here; a study's points are composed when its first job is planned
# (pipelines/planning/plan.py), and a bad one stops the run there, before any job starts.
# conf/published.yaml, report.yaml, repro.yaml and sweep.yaml are checked here too, by their
# schemas (pipelines/schemas/settings.py): a typo stops the run naming the file, the key and the value.
# The last call's reads of conf/ and plan of each study, reused while the files they were made from are
# unchanged: a call that changes nothing composes nothing (.cache/ebaja-plan/, pipelines/planning/cache.py).
# A job's own Snakemake reads it and writes nothing: the main process wrote it before any job started,
# and what it misses (a node that sees another folder) the job reads from conf/ itself.
CACHE = PlanCache(CONF, read_only=not workflow.is_main_process)
try:
    PLAN = Plan.load(CONF, validate=workflow.is_main_process, cache=CACHE)
except StudyError as exc:
    sys.exit(f"Study error: {exc}")
except ConfigError as exc:
    sys.exit(f"Config error: {exc}")
PLAN.on_error = lambda exc: sys.exit(f"Study error: {exc}")
# Hydra composes a base in 0.3 to 0.5 s, and a fresh clone's first call of the whole paper composes
# some 40 (conf/'s every study, not yet in the plan cache): they are composed first on the call's cores
# (--cores) at once, and the studies planned from what they stored. Parsing needs the scenarios of the
# studies that write files per point (their batches name their outputs, pipelines/rules/simulate.smk),
# whatever the targets; the rest once the DAG's targets are known, and only for a call of the whole
# paper (none given): a call with targets plans what they need, as they ask for it.
# (resource_settings.cores: None where no --cores is given, as on a cluster; workflow.cores would raise)
CORES = max(1, min(getattr(workflow.resource_settings, "cores", None) or 1, os.cpu_count() or 1))
if workflow.is_main_process:
    PLAN.compose_bases(CORES, studies=PLAN.file_studies(), points=False)
    PLAN.before_planning = lambda: (
        False
        if workflow.dag_settings is None  # still parsing
        else workflow.dag_settings.targets or PLAN.compose_bases(CORES)
    )
# Every job's numpy without the SIMD targets of conf/repro.yaml (numpy_disabled_simd): the same kernels,
# so the same fits, on every x86-64 CPU (pipelines/core/numerics.py). The jobs inherit this environment.
try:
    pin_numpy_simd(PLAN.numpy_disabled_simd, shown=os.path.join(CONF, "repro.yaml"))
except ConfigError as exc:
    sys.exit(f"Config error: {exc}")
# A truncated output would be up to date for Snakemake and fail every run downstream: removed here,
# before the DAG is built. Snakemake does not rebuild a missing file whose consumers are up to date, so
# the removed ones, and what the report is built from that is missing (a study cleaned, a summary
# deleted by hand), are inputs of rule all as well: the plain call that finds them rebuilds them and all
# downstream (pipelines/planning/plan.py); a call with targets rebuilds them where its targets need them.
# Rule all's input function says what it rebuilds, so a call with targets, which has no rule all, does not
# claim to. By the main process only: a job's own Snakemake (on a cluster node) would read every output's
# footer again, per job, while others write.
REBUILD = []
if workflow.is_main_process:
    try:
        for path, why in remove_damaged(existing_outputs(list(PLAN.studies)), record=READABLE_OUTPUTS):
            print(
                f"removed a damaged output: {path} ({why}); a call of the whole workflow (no target) "
                "rebuilds it, as does a call that names it",
                file=sys.stderr,
            )
            REBUILD.append(path)
    except DamagedOutput as exc:
        sys.exit(f"Output error: {exc}")
    REBUILD += [p for p in missing_report_inputs(PLAN) if p not in REBUILD]
# Software for every rule: the pinned environment (used with --use-conda).
ENV = os.path.join(ROOT, "pipelines", "envs", "pipeline.yaml")
# What every job but the batches' asks a cluster for (profiles/slurm/): conf/sweep.yaml's jobs, measured.
# The batch jobs' are sized per batch (pipelines/rules/simulate.smk). Every rule is single-threaded.
RULE_RESOURCES = PLAN.rule_resources()

# One rerun trigger for all code: a `code` param on every rule whose outputs depend on code. It is a
# digest of the rule's script and of every source file of model/ and pipelines/ that the script imports,
# directly or not (pipelines/core/provenance.py, code_digest: read from the import statements, computed once
# per script when the workflow is parsed). Snakemake reruns a job whose params changed, so a change to the
# model reruns the simulations and all that follows, a change to the report's library only the tables and
# figures that run it, and a commit or checkout that changes no byte of that code reruns nothing. No rule
# lists code files as inputs. CODE[<rule>] is the param of the rule that runs
# pipelines/scripts/<rule>.py. The batch jobs record theirs, so a dry run can say the code moved.
# (Snakemake also reruns a job whose script file is newer than its outputs, its own check for
# script:; git rewrites a file only when its content changes, so that adds no rerun the digest would not.)
CODE = {
    os.path.splitext(name)[0]: CACHE.code_digest(os.path.join(ROOT, "pipelines", "scripts", name))
    for name in sorted(os.listdir(os.path.join(ROOT, "pipelines", "scripts")))
    if name.endswith(".py")
}
# The plan is composed once, by the main process, and handed to the jobs: a job's own Snakemake (on a
# cluster node) reads its study's batches and digests from .snakemake/ebaja-plan/ (pipelines/planning/plan.py,
# Handoff) instead of composing every point of the study again.
PLAN.handoff = Handoff(CONF, CODE["simulate_batch"], write=workflow.is_main_process)


wildcard_constraints:
    study=r"[A-Za-z0-9_-]+",
    point=r"[^/]+",


onstart:
    # A job killed by SIGKILL cannot delete its temporary file; it goes once its writer is gone. Only this
    # host's: a temporary of another host (a cluster node) may be a live job's, whatever its pid is here.
    _foreign = []
    for path in remove_stale_temporaries(["results", "report"], foreign=_foreign):
        print(f"removed a temporary file left by a killed job: {path}")
    if _foreign:
        print(
            f"kept {len(_foreign)} temporary file(s) of other hosts (a cluster job's, maybe live), e.g. {_foreign[0]}; "
            "delete them by hand once no job of this workflow runs"
        )


# Targets only, no job of their own: never submitted to a cluster.
localrules:
    all,
    sensitivity,
    soc_estimation,


rule all:
    input:
        "report/README.md",
        "report/provenance.md",
        # damaged outputs removed above, and report inputs found missing: rebuilt by this call
        rebuilt_by_all(REBUILD),
        # the sensitivity studies of the report (pipelines/rules/sensitivity.smk)
        [
            f"report/{kind}/sensitivity_{name}.{ext}"
            for name in PLAN.sensitivity_studies(reported_only=True)
            for kind, ext in (("tables", "md"), ("figures", "png"))
        ],


include: "pipelines/rules/simulate.smk"
include: "pipelines/rules/aggregate.smk"
include: "pipelines/rules/validation.smk"
include: "pipelines/rules/report.smk"
include: "pipelines/rules/sensitivity.smk"
include: "pipelines/rules/soc_estimation.smk"
include: "pipelines/rules/events.smk"
include: "pipelines/rules/decision.smk"
