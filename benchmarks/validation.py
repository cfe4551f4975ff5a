"""Benchmark: the cell fit from the HPPC files, the module's group fit, and each validation.

    python benchmarks/validation.py [--repeats 3]

Times, in process and from the committed files (no Snakemake): pipelines.measurement.calibration.fit on
each conf/calibration/*.yaml (nissan_leaf_2013: three HPPC files, 30 pulses, and the heat),
pipelines.measurement.groups.fit on the 0.3C module test, and pipelines.measurement.validation.validate of each
conf/validation/*.yaml. Prints the median of the repeats (the first call of the replay compiles the pack's
step, which numba then caches on disk: run once before timing on a fresh clone). Times are printed, not
asserted; on a machine others share, quote medians of one run.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

from pipelines.measurement import calibration, groups, validation  # noqa: E402

CONF = os.path.join(ROOT, "conf")


def timed(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    names = validation._yaml_names(os.path.join(CONF, "validation"))
    settings = {n: validation.load(os.path.join(CONF, "validation", f"{n}.yaml")) for n in names}
    first_of_cell = {v.cell: v for v in reversed(settings.values())}
    for v in first_of_cell.values():  # compile each pack step once (a cell set with two RC branches has its own)
        validation.validate(v, CONF)
    rows = []
    for c in validation._yaml_names(os.path.join(CONF, "calibration")):
        path = os.path.join(CONF, "calibration", f"{c}.yaml")
        fit = timed(lambda path=path: calibration.fit(calibration.load(path)), args.repeats)
        rows.append((f"calibrate_cell {c}", fit))
    for n, v in settings.items():
        if v.fits_groups:
            rows.append((f"fit_groups {v.groups} (from {n})", timed(lambda v=v: groups.fit(v, CONF), args.repeats)))
    for n, v in settings.items():
        rows.append((f"validate {n}", timed(lambda v=v: validation.validate(v, CONF), args.repeats)))
    width = max(len(r[0]) for r in rows)
    print(f"{'job':<{width}}  median of {args.repeats} (s)")
    for name, t in rows:
        print(f"{name:<{width}}  {t:8.2f}")


if __name__ == "__main__":
    main()
