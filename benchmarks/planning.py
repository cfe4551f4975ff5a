"""Benchmark: what a Snakemake call of the paper costs in planning, each figure beside its target (issue 23).

    .venv/bin/python benchmarks/planning.py [--repeats 3] [--study vehicle_mass]

Prints, as medians of ``--repeats`` calls, wall and user CPU time with the load average before each:

* ``no-op``: ``snakemake --cores 2`` in this checkout when nothing changed (build the paper once first);
* ``-n``: ``snakemake -n`` in this checkout;
* ``-n after a one-value study edit``: on a copy of conf/ in a scratch working directory (the real conf/ is
  not touched): a ``-n`` to fill the plan cache, then one value added to the study's first axis, then ``-n``
  again, timed; beside it the studies the call composed again (the plan files it rewrote,
  pipelines/planning/cache.py), which should be that study alone;
* whether a planner or a report edit plans any simulation: on a copy of model/ and pipelines/, each module
  of PLANNER_AND_REPORT edited in turn, the batch jobs' code digest (their rerun trigger, the Snakefile's
  CODE["simulate_batch"]) compared; and the simulation jobs of this checkout's ``-n`` counted (none when the
  paper is built).

The machine may be shared: a figure measured under load is slower than the machine's own, so the load
average is printed beside each.
"""

from __future__ import annotations

import argparse
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SNAKEMAKE = [sys.executable, "-m", "snakemake", "-s", os.path.join(ROOT, "Snakefile")]
PLANS = os.path.join(".cache", "ebaja-plan", "plan")


def timed(args: list[str], cwd: str) -> tuple[float, float, float, subprocess.CompletedProcess]:
    """(wall s, user+sys CPU s of the call, load average before, the run)."""
    load = os.getloadavg()[0]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    run = subprocess.run(args, cwd=cwd, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if run.returncode != 0:
        sys.exit(f"{' '.join(args)} failed:\n{run.stderr[-3000:]}")
    cpu = after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime
    return wall, cpu, load, run


def median_of(repeats: int, call) -> tuple[float, float, str, subprocess.CompletedProcess]:
    runs = [call() for _ in range(repeats)]
    loads = ", ".join(f"{r[2]:.1f}" for r in runs)
    return statistics.median(r[0] for r in runs), statistics.median(r[1] for r in runs), loads, runs[-1][3]


def simulation_jobs(stdout: str) -> int:
    return sum(int(n) for rule, n in re.findall(r"^(simulate_batch\w*)\s+(\d+)$", stdout, re.M))


def row(what: str, wall: float, cpu: float, target: str, loads: str, extra: str = "") -> None:
    print(f"{what:36s} {wall:8.2f} {cpu:8.2f} {target:>8s}  {loads:18s} {extra}")


def edited_study(conf: str, study: str) -> None:
    """One value added to the study's first axis: its last value plus one (a number) or a copy of it."""
    path = os.path.join(conf, "study", f"{study}.yaml")
    with open(path) as fh:
        text = fh.read()
    found = re.search(r"^(axes:\s*\n\s+[\w.]+:\s*)(.+)$", text, re.M)
    if not found:
        sys.exit(f"{path}: no axis to add a value to")
    values = found.group(2).split("#")[0].strip()
    last = re.findall(r"-?[0-9.]+", values)[-1]
    new = f"{float(last) + 1:g}"
    line = values[:-1] + f", {new}]" if values.endswith("]") else f"{values}, {new}"
    with open(path, "w") as fh:
        fh.write(text[: found.start(2)] + line + text[found.end(2) :])


def edit_case(repeats: int, study: str) -> None:
    walls, cpus, loads, replanned = [], [], [], set()
    for _ in range(repeats):
        with tempfile.TemporaryDirectory() as tmp:
            conf = shutil.copytree(os.path.join(ROOT, "conf"), os.path.join(tmp, "conf"))
            work = os.path.join(tmp, "work")
            dry = [*SNAKEMAKE, "-d", work, "-n", "--config", f"conf={conf}"]
            timed(dry, ROOT)  # fills the plan cache
            plans = os.path.join(work, PLANS)
            stamps = {f: os.stat(os.path.join(plans, f)).st_mtime_ns for f in os.listdir(plans)}
            edited_study(conf, study)
            wall, cpu, load, _ = timed(dry, ROOT)
            walls.append(wall), cpus.append(cpu), loads.append(f"{load:.1f}")
            replanned |= {
                os.path.splitext(f)[0]
                for f in os.listdir(plans)
                if stamps.get(f) != os.stat(os.path.join(plans, f)).st_mtime_ns
            }
    composed = ", ".join(sorted(replanned)) or "none"
    row(f"-n after a {study} edit", statistics.median(walls), statistics.median(cpus), "<= 3", ", ".join(loads))
    print(f"{'':36s} studies composed again: {composed} (expected: {study} only)")


# Code that plans the simulations or reports them, not code they run (pipelines/core/provenance.py, CONFIG_BUILDERS).
PLANNER_AND_REPORT = (
    "pipelines/planning/plan.py",
    "pipelines/planning/batches.py",
    "pipelines/planning/handoff.py",
    "pipelines/studies/study.py",
    "pipelines/studies/reader.py",
    "pipelines/studies/designs.py",
    "pipelines/schemas/study.py",
    "pipelines/schemas/settings.py",
    "pipelines/jobs/batch_configs.py",
    "pipelines/reporting/report.py",
    "pipelines/core/paths.py",
)


def code_edit_case() -> None:
    """Whether an edit of a planner or report message moves the batch jobs' code digest (their rerun trigger)."""
    sys.path.insert(0, ROOT)
    from pipelines.core.provenance import code_digest

    with tempfile.TemporaryDirectory() as tmp:
        for package in ("model", "pipelines"):
            shutil.copytree(os.path.join(ROOT, package), os.path.join(tmp, package))
        script = os.path.join(tmp, "pipelines", "scripts", "simulate_batch.py")
        before = code_digest(script, tmp)
        for source in PLANNER_AND_REPORT:
            with open(os.path.join(tmp, source), "a") as fh:
                fh.write("# an edit\n")  # any byte counts: the digest is of the files' contents
            moved = code_digest(script, tmp) != before
            print(f"{'edit of ' + source:44s} simulations rerun: {'yes' if moved else 'none'} (target: none)")
        with open(os.path.join(tmp, "model", "vehicle.py"), "a") as fh:  # the control: code the simulations run
            fh.write("# an edit\n")
        moved = code_digest(script, tmp) != before
        print(f"{'edit of model/vehicle.py':44s} simulations rerun: {'yes' if moved else 'none'} (target: yes)")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--study", default="vehicle_mass", help="the study whose file the edit case changes")
    args = ap.parse_args()
    print(f"{'call':36s} {'wall s':>8s} {'CPU s':>8s} {'target':>8s}  {'load avg (1 min)':18s}")
    timed([*SNAKEMAKE, "-n"], ROOT)  # fills the plan cache after an edit of the code
    wall, cpu, loads, run = median_of(args.repeats, lambda: timed([*SNAKEMAKE, "--cores", "2"], ROOT))
    row("no-op: snakemake --cores 2", wall, cpu, "<= 2", loads)
    wall, cpu, loads, run = median_of(args.repeats, lambda: timed([*SNAKEMAKE, "-n"], ROOT))
    jobs = simulation_jobs(run.stdout)
    row("snakemake -n", wall, cpu, "<= 2", loads, f"simulation jobs planned: {jobs}")
    edit_case(args.repeats, args.study)
    code_edit_case()
    return 0


if __name__ == "__main__":
    sys.exit(main())
