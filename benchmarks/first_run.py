"""Benchmark: what the first run on a fresh machine costs, alone and with jobs starting together.

    python benchmarks/first_run.py [--jobs 2] [--repeats 1] [overrides ...]

Each case starts from an empty numba cache (a temporary NUMBA_CACHE_DIR) and runs the reference point
in fresh processes (`python -c "import model; model.simulate(...)"`, the work of a batch job's first
point): one process alone, then `--jobs` processes started at once, as a cold run's batch jobs start.
It prints each case's wall time and the processes' CPU time, and the ratio of the concurrent case's CPU
to what `--jobs` processes would cost if each compiled for itself (`--jobs` x alone). With one compile
per machine (model/jit.py: a kernel's first call holds the cache folder's lock) the concurrent case costs
one compile and loads for the others: the ratio near 1 / jobs plus their imports. Then once more alone
on the warm cache: the cost of every later job's first point. Medians over `--repeats`. Figures are
printed, not asserted; on a machine others share, quote them with the load average printed beside them.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def children_cpu_s() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def start(cache: str, overrides: list[str]) -> subprocess.Popen:
    code = f"import model; model.simulate(model.compose({json.dumps(overrides)}))"
    env = dict(os.environ, NUMBA_CACHE_DIR=cache)
    return subprocess.Popen([sys.executable, "-c", code], cwd=ROOT, env=env)


def case(cache: str, jobs: int, overrides: list[str]) -> tuple[float, float]:
    """(wall s, CPU s of all processes) of `jobs` processes started at once on the cache folder `cache`."""
    cpu0, t0 = children_cpu_s(), time.perf_counter()
    procs = [start(cache, overrides) for _ in range(jobs)]
    codes = [p.wait() for p in procs]
    if any(codes):
        raise SystemExit(f"a run failed (exit codes {codes})")
    return time.perf_counter() - t0, children_cpu_s() - cpu0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("overrides", nargs="*")
    args = ap.parse_args()
    rows = {"alone, cold cache": [], f"{args.jobs} at once, cold cache": [], "alone, warm cache": []}
    for _ in range(args.repeats):
        with tempfile.TemporaryDirectory() as cold:
            rows["alone, cold cache"].append(case(cold, 1, args.overrides))
        with tempfile.TemporaryDirectory() as cold:
            rows[f"{args.jobs} at once, cold cache"].append(case(cold, args.jobs, args.overrides))
            rows["alone, warm cache"].append(case(cold, 1, args.overrides))
    print(f"load average {os.getloadavg()[0]:.2f} (1 min) on {os.cpu_count()} cores")
    print(f"{'case':<24} {'wall (s)':>9} {'CPU (s)':>9}")
    med = {}
    for name, vals in rows.items():
        med[name] = (statistics.median(v[0] for v in vals), statistics.median(v[1] for v in vals))
        print(f"{name:<24} {med[name][0]:9.1f} {med[name][1]:9.1f}")
    alone, together = med["alone, cold cache"][1], med[f"{args.jobs} at once, cold cache"][1]
    print(
        f"{args.jobs} at once cost {together / (args.jobs * alone):.2f} of {args.jobs} x alone "
        f"({together:.1f} s against {args.jobs * alone:.1f} s of CPU); each compiling for itself, 1.00 or more"
    )


if __name__ == "__main__":
    main()
