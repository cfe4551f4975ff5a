"""What one batch job of a large study pays to read its points' configs from the plan files, and its memory.

    .venv/bin/python benchmarks/job_start.py [POINTS] [-C CHECKOUT] [--repeats 5]

Plans a ``POINTS``-point study (the grid of benchmarks/sweep_scale.py, default 10^5) with ``snakemake -n``
in a scratch folder, as the main Snakemake process does before a run, and prints the plan files' sizes.
Then, in fresh processes, times what a batch job of the middle batch does for its configs
(pipelines/planning/handoff.py, ``Handoff.configs``): wall and CPU time, and the process's peak memory
(VmHWM) before and after, the medians of ``--repeats``. ``-C`` measures another checkout the same way.
Figures are printed, not asserted.
"""

import argparse
import glob
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(HERE, "benchmarks"))

from sweep_scale import grid, study_text  # noqa: E402

PROBE = r"""
import json, sys, time

def peak_kb():
    with open("/proc/self/status") as fh:
        return next(int(line.split()[1]) for line in fh if line.startswith("VmHWM"))

sys.path.insert(0, {root!r})
from pipelines.planning.handoff import Handoff

with open({ask!r}) as fh:
    ask = json.load(fh)
handoff = Handoff.__new__(Handoff)  # the key the planner used, without the code digest that made it
handoff.folder, handoff.write, handoff.key = {folder!r}, False, {key!r}
before = peak_kb()
t, c = time.perf_counter(), time.process_time()
handed = handoff.configs("scale", ask["batch"], ask["points"], ask["digest"])
print(time.perf_counter() - t, time.process_time() - c, before / 1024, peak_kb() / 1024, len(handed["points"]))
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("points", nargs="?", type=int, default=100_000)
    ap.add_argument("-C", "--checkout", default=HERE)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    root = os.path.abspath(args.checkout)
    scratch = tempfile.mkdtemp(prefix="job_start_")
    try:
        conf, work = os.path.join(scratch, "conf"), os.path.join(scratch, "work")
        shutil.copytree(os.path.join(root, "conf"), conf)
        with open(os.path.join(conf, "study", "scale.yaml"), "w") as fh:
            fh.write(study_text(args.points, False))
        smk = [sys.executable, "-m", "snakemake", "-s", os.path.join(root, "Snakefile"), "-d", work]
        t = time.perf_counter()
        run = subprocess.run(
            [*smk, "--config", f"conf={conf}", "--cores", "2", "-n", "results/scale/summary.parquet"],
            capture_output=True,
            text=True,
            env={**os.environ, "PYTHONPATH": root},
        )
        if run.returncode != 0:
            raise SystemExit(run.stderr[-3000:])
        print(f"{args.points} points ({' x '.join(map(str, grid(args.points)))}), checkout {root}")
        print(f"  snakemake -n from clean: {time.perf_counter() - t:.1f} s")
        folder = os.path.join(work, ".snakemake", "ebaja-plan")
        files = glob.glob(os.path.join(folder, "scale.*.json"))
        study_file = next(f for f in files if ".batch-" not in f)
        largest = max(os.path.getsize(f) for f in files if f != study_file) if len(files) > 1 else 0
        print(
            f"  plan files: {len(files)}; the study's {os.path.getsize(study_file) / 1e6:.1f} MB, "
            f"the largest batch's {largest / 1e6:.2f} MB"
        )
        with open(study_file) as fh:
            doc = json.load(fh)
        batch = sorted(doc["batches"])[len(doc["batches"]) // 2]
        ask = os.path.join(scratch, "ask.json")
        with open(ask, "w") as fh:
            json.dump({"batch": batch, "points": doc["batches"][batch], "digest": doc["digests"][batch]}, fh)
        del doc
        key = os.path.basename(study_file).split(".")[1]
        code = PROBE.format(root=root, ask=ask, folder=folder, key=key)
        runs = [
            [
                float(x)
                for x in subprocess.run([sys.executable, "-c", code], capture_output=True, text=True).stdout.split()
            ]
            for _ in range(args.repeats)
        ]
        wall, cpu, before, after, n = (statistics.median(r[i] for r in runs) for i in range(5))
        print(
            f"  a batch job's read of its configs (batch {batch}, median of {args.repeats} fresh processes): "
            f"{wall:.3f} s wall, {cpu:.3f} s CPU; peak memory {before:.0f} MB before, {after:.0f} MB after; "
            f"{n:.0f} points handed"
        )
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    main()
