"""The time loop of this checkout against the loop of another revision, side by side in one process.

    python benchmarks/compare_revisions.py REV [--repeats 41] [overrides ...]

REV's model/ and conf/ are taken from git into a scratch folder and imported
as a second package, so both loops (and the floor kernel, the yardstick of
benchmarks/minimal_kernel.py) run alternately in the same process on the same
machine load: on a shared machine that is the only comparison of two versions
that means anything. Each loop runs the reference config of its own revision;
the script checks that both move the same terminal energy (to 1e-9) before it
times them, and prints medians, fastest runs and ratios.
"""

from __future__ import annotations

import argparse
import importlib
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "benchmarks"))

import minimal_kernel  # noqa: E402

import model  # noqa: E402
from model import battery, thermal, timeloop  # noqa: E402


def _import_revision(rev: str, scratch: str):
    """REV's model package, imported as model_at_rev, and the path of its conf/."""
    archive = subprocess.run(["git", "-C", ROOT, "archive", rev, "model", "conf"], capture_output=True, check=True)
    subprocess.run(["tar", "-x", "-C", scratch], input=archive.stdout, check=True)
    shutil.move(os.path.join(scratch, "model"), os.path.join(scratch, "model_at_rev"))
    sys.path.insert(0, scratch)
    return importlib.import_module("model_at_rev"), os.path.join(scratch, "conf")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("rev", help="git revision to compare with, e.g. 7e4876c or main~3")
    ap.add_argument("--repeats", type=int, default=41)
    ap.add_argument("overrides", nargs="*")
    args = ap.parse_args()

    with tempfile.TemporaryDirectory() as scratch:
        other, other_conf = _import_revision(args.rev, scratch)
        other_loop = importlib.import_module("model_at_rev.timeloop")
        cfg = model.to_config(model.compose(args.overrides))
        cfg_other = other.to_config(other.compose(args.overrides, config_dir=other_conf))

        here, there = timeloop.run(cfg), other_loop.run(cfg_other)  # compiles (or loads) both
        e_here, e_there = here.accumulators["terminal_j"], there.accumulators["terminal_j"]
        print(f"terminal energy: this checkout {e_here:.6f} J, {args.rev} {e_there:.6f} J")
        if abs(e_here - e_there) > 1e-9 * abs(e_there):
            print("  (the two revisions compute different runs; the timing compares different work)")

        dt = cfg.sim.dt_s
        pp = battery.params(cfg.battery, dt)
        hp = thermal.params(cfg.battery, dt)
        currents = np.ascontiguousarray(here.signals["pack_current_a"][1 : here.steps + 1])
        minimal_kernel._run_floor(cfg, pp, hp, dt, currents)

        new_s, old_s, min_s = [], [], []
        for _ in range(args.repeats):  # alternating, so all three see the same machine load
            new_s.append(timeloop.run(cfg).cpu_time_s)
            old = other_loop.run(cfg_other)
            old_s.append(getattr(old, "cpu_time_s", old.wall_time_s))  # revisions before cpu_time_s: wall
            min_s.append(minimal_kernel._run_floor(cfg, pp, hp, dt, currents)[1])

    med = {k: statistics.median(v) for k, v in (("new", new_s), ("old", old_s), ("min", min_s))}
    cells = pp.capacity_c.size
    print(f"thread CPU time, medians of {args.repeats} alternating runs ({here.steps} steps x {cells} cells):")
    print(
        f"  this checkout   {med['new'] * 1e3:8.2f} ms  (fastest {min(new_s) * 1e3:.2f})  "
        f"{med['new'] / med['min']:.2f}x the floor kernel"
    )
    print(
        f"  {args.rev:<15} {med['old'] * 1e3:8.2f} ms  (fastest {min(old_s) * 1e3:.2f})  "
        f"{med['old'] / med['min']:.2f}x the floor kernel"
    )
    print(f"  floor kernel    {med['min'] * 1e3:8.2f} ms  (fastest {min(min_s) * 1e3:.2f})")
    print(f"  this checkout / {args.rev}: {med['new'] / med['old']:.3f}")


if __name__ == "__main__":
    main()
