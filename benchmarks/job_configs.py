"""What a batch job pays for its points' configs before it runs them: resolved again, or taken from the plan file.

    .venv/bin/python benchmarks/job_configs.py [--conf CONF] [--repeats N] [STUDY]

A planner (the main Snakemake process) plans the study first and writes its plan file into a scratch
working directory. Then, in fresh processes, the CPU time of what a batch job does for the configs of
every batch of the study, imports excluded:

* ``resolved``: what the job did before the handover: read the study file, compose its base (Hydra),
  resolve and validate every point (pipelines/studies/study.py, Resolver), check the batch digest, and
  validate each config again as ``simulate`` takes it (model.configure.to_config);
* ``plan file``: what it does now: read the plan file (pipelines/planning/handoff.py) and rebuild each
  point's config from it (model.configure.from_plan), validated by the planner and taken as it is.

Each figure is the median of ``--repeats`` processes; the runs themselves come on top, the same in both.
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CODE = "benchmark"

PLAN = r"""
import sys
from pipelines.planning import plan
conf, study = sys.argv[1:3]
p = plan.Plan.load(conf)
p.handoff = plan.Handoff(conf, {code!r}, write=True)
for b in p.batches(study):
    p.batch_digest(study, b)
"""

STEPS = r"""
import os, sys, time
from model.configure import Validated, from_plan, to_config
from pipelines.jobs.batch_configs import resolve_batch
from pipelines.planning import plan
from pipelines.studies.reader import read_study
from pipelines.studies.study import Resolver
mode, conf, study_name = sys.argv[1:4]
handoff = plan.Handoff(conf, {code!r}, write=False)
doc = handoff.read(study_name)
t = time.process_time()
study = read_study(os.path.join(conf, "study", study_name + ".yaml"), conf)
n = 0
for batch, points in doc["batches"].items():
    if mode == "resolved":
        resolved, _ = resolve_batch(study, batch, points, doc["digests"][batch], Resolver(conf), conf)
        configs = [to_config(r.config) for r in resolved]
    else:
        handed = plan.Handoff(conf, {code!r}, write=False).configs(study_name, batch, points, doc["digests"][batch])
        built = dict()
        configs = [to_config(from_plan(handed["bases"], handed["points"][p], built)) for p in points]
    n += len(configs)
print(time.process_time() - t, n)
"""


def cpu_s(code: str, *args: str, cwd: str) -> list[str]:
    env = {**os.environ, "PYTHONPATH": HERE}
    out = subprocess.run([sys.executable, "-c", code, *args], cwd=cwd, env=env, capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(out.stderr)
    return out.stdout.split()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study", nargs="?", default="gear_ratio")
    parser.add_argument("--conf", default=os.path.join(HERE, "conf"))
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    conf = os.path.abspath(args.conf)
    with tempfile.TemporaryDirectory() as work:
        cpu_s(PLAN.format(code=CODE), conf, args.study, cwd=work)
        for mode in ("resolved", "plan file"):
            runs = [cpu_s(STEPS.format(code=CODE), mode, conf, args.study, cwd=work) for _ in range(args.repeats)]
            median = statistics.median(float(r[0]) for r in runs)
            print(f"{args.study} ({runs[0][1]} points), {mode}: {median:.3f} s of CPU (median of {args.repeats})")


if __name__ == "__main__":
    main()
