"""Benchmark: the README's quick start, the reference run and its figures, from a clean results/ (issue 25).

    python benchmarks/quick_start.py [--cold]

Runs ``snakemake --cores 2 --force report/figures/fig2_velocity.png`` in a scratch working directory (so
nothing of the checkout's results/ or report/ is touched) and prints its wall time beside the 60 s
target, the CPU of snakemake and its jobs, the load average before and after (the machine may be
shared: a figure measured under load is slower than the machine's own), and where the time went:
planning (the call's start to its first job), the reference run, the figures. ``--cold`` gives numba an
empty cache, as on a fresh clone, so the time loop is compiled again.
"""

from __future__ import annotations

import argparse
import os
import re
import resource
import subprocess
import sys
import tempfile
import time
from datetime import datetime

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TARGET = "report/figures/fig2_velocity.png"
TARGET_S = 60.0
STAMP = re.compile(r"^\[(\w{3} \w{3} +\d+ [\d:]+ \d{4})\]\n(?:local)?rule (\w+):", re.M)
DONE = re.compile(r"^\[(\w{3} \w{3} +\d+ [\d:]+ \d{4})\]\nFinished jobid: \d+ \(Rule: (\w+)\)", re.M)


def _time(stamp: str) -> float:
    return datetime.strptime(" ".join(stamp.split()), "%a %b %d %H:%M:%S %Y").timestamp()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cold", action="store_true", help="an empty numba cache: the time loop compiled again")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="quick_start_") as work:
        env = dict(os.environ)
        if args.cold:
            env["NUMBA_CACHE_DIR"] = os.path.join(work, "numba_cache")
        cmd = [sys.executable, "-m", "snakemake", "-s", os.path.join(ROOT, "Snakefile"), "-d", work]
        cmd += ["--cores", "2", "--force", TARGET]
        load_before = os.getloadavg()[0]
        start = time.time()
        run = subprocess.run(cmd, capture_output=True, text=True, env=env, check=False)
        wall = time.time() - start
        load_after = os.getloadavg()[0]
        if run.returncode:
            print(run.stderr[-3000:], file=sys.stderr)
            return run.returncode
        cpu = resource.getrusage(resource.RUSAGE_CHILDREN)
        log = run.stdout + run.stderr
        started = {rule: _time(t) for t, rule in STAMP.findall(log)}
        finished = {rule: _time(t) for t, rule in DONE.findall(log)}
    first = min(started.values())
    print(f"quick start ({'cold' if args.cold else 'warm'} numba cache): {wall:.1f} s wall (target {TARGET_S:.0f} s)")
    print(f"  CPU {cpu.ru_utime + cpu.ru_stime:.1f} s, load average {load_before:.2f} before, {load_after:.2f} after")
    print(f"  planning (start to the first job, whole seconds): {first - start:.0f} s")
    for rule in started:
        print(f"  {rule}: {finished[rule] - started[rule]:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
