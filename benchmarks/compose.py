"""Benchmark: the CPU time of a compose (model.compose), a base's first and a repeat with other values on top.

    .venv/bin/python benchmarks/compose.py [--repeats 20]

Prints, as medians of ``--repeats`` calls in one process, the user and system CPU time of: one whole Hydra
call (model/composition.py, hydra_compose), the first compose of a base (Hydra composes it and it is kept),
and a compose of a kept base with new values (a deep copy of it, Hydra's overrides applied), for the default
base and a scenario's; and the load average (the machine may be shared: CPU time moves less with the load
than wall time, but it moves).
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import model
from model import composition

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONF = os.path.join(ROOT, "conf")


def cpu(compose, overrides: list[str]) -> float:
    t0 = time.process_time()
    compose(overrides)
    return time.process_time() - t0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=20)
    args = ap.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f}")
    print(f"{'compose':64s} {'CPU ms':>8s}")
    for base in ([], ["scenario=hill_climb", "motor=pmsm_8p4kw_map"]):
        shown = " ".join(base) or "(default)"
        whole = [cpu(lambda o: composition.hydra_compose(CONF, o), [*base, "vehicle.mass_kg=285"]) for _ in range(3)]
        first = []
        for _ in range(3):
            composition._bases.clear()
            first.append(cpu(model.compose, [*base, "vehicle.mass_kg=285"]))
        kept = [cpu(model.compose, [*base, f"vehicle.mass_kg={250 + i}"]) for i in range(args.repeats)]
        print(f"{'one whole Hydra call, ' + shown:64s} {1e3 * statistics.median(whole):8.0f}")
        print(f"{'first of its base (Hydra, then kept), ' + shown:64s} {1e3 * statistics.median(first):8.0f}")
        print(f"{'kept base, new values, ' + shown:64s} {1e3 * statistics.median(kept):8.0f}")
    print(f"load average {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
