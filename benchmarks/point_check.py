"""Benchmark: what the planner pays per point of a study for its config (issue 23, a 10^5-point ``-n``).

    .venv/bin/python benchmarks/point_check.py [--points 20000] [--repeats 5] [-C CHECKOUT]

Writes sweep_scale.py's study (``vehicle.mass_kg`` x ``vehicle.drag_coefficient`` on the reference scenario) into
a copy of conf/, then, in a fresh process of the checkout (``-C``: another one, to compare two versions in the
same minutes), resolves its points as the main Snakemake process does (pipelines/studies/study.py, Resolver:
the values set on the composed base, their bounds and the cross-field rules checked, the digest), after one
point that composes the base. Prints the median over ``--repeats`` processes of the CPU time per point, and
what 10^5 points would cost at that rate, beside the 5 s that issue 23 gives the whole ``-n`` of such a study.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

from sweep_scale import study_text

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

JOB = """
import os, sys, time
sys.path.insert(0, os.getcwd())
from pipelines.studies.reader import read_study
from pipelines.studies.study import Resolver
conf = sys.argv[1]
study = read_study(os.path.join(conf, "study", "scale.yaml"), conf)
resolver = Resolver(conf)
points = study.points
resolver.resolve(study, points[0])
t0 = time.process_time()
for point in points[1:]:
    resolver.resolve(study, point)
print((time.process_time() - t0) / (len(points) - 1))
"""


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--points", type=int, default=20_000)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("-C", "--checkout", default=HERE, help="the checkout to measure (default: this one)")
    args = ap.parse_args()
    root = os.path.abspath(args.checkout)
    with tempfile.TemporaryDirectory() as tmp:
        conf = shutil.copytree(os.path.join(root, "conf"), os.path.join(tmp, "conf"))
        with open(os.path.join(conf, "study", "scale.yaml"), "w") as fh:
            fh.write(study_text(args.points, legacy=False))
        per_point = [
            float(
                subprocess.run(
                    [sys.executable, "-c", JOB, conf], cwd=root, capture_output=True, text=True, check=True
                ).stdout
            )
            for _ in range(args.repeats)
        ]
    median = statistics.median(per_point)
    print(f"checkout {root}: {args.points} points, median of {args.repeats} processes")
    print(f"  CPU per point: {median * 1e6:.1f} us (from {min(per_point) * 1e6:.1f} to {max(per_point) * 1e6:.1f})")
    print(f"  at 10^5 points: {median * 1e5:.1f} s (the whole -n of such a study: target 5 s)")
    print(f"  load average {os.getloadavg()[0]:.2f} (the machine may be shared)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
