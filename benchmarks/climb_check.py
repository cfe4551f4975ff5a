"""The climbable grade a hill climb reports is what its run climbs: 0.5 deg below it yes, 1 deg above it no.

    python benchmarks/climb_check.py

For surfaces and gears beyond the decision's, at full throttle and with
traction control, it prints the reported climbable_grade_deg, the static
bound beside it, and whether the scenario's run gets up the slope at the
grade 0.5 deg below and 1 deg above (model.events.climbs), and the CPU time
of the bisection over runs that finds the grade (the loop compiled or loaded
from numba's cache first, so the first case is not its compile).
"""

from __future__ import annotations

import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

import model
from model import events

CASES = (
    ["surface=loose_gravel", "driveline.gear_ratio=5"],
    ["surface=loose_gravel", "driveline.gear_ratio=11"],
    ["surface=dry_asphalt", "driveline.gear_ratio=6.5"],
    ["surface=dry_asphalt", "driveline.gear_ratio=12"],
    ["surface=mud", "driveline.gear_ratio=8"],
    ["surface=snow", "driveline.gear_ratio=8"],
    ["surface=sand", "driveline.gear_ratio=10"],
    ["surface=wet_asphalt", "driveline.gear_ratio=14"],
)


def main() -> None:
    print(
        "| surface, gear | traction control | climbable (deg) | static bound (deg) | climbs at -0.5 | climbs at +1 "
        "| CPU s |"
    )
    print("|---|---|---|---|---|---|---|")
    warm = model.to_config(model.compose(["scenario=hill_climb", "motor=pmsm_8p4kw_map"]))
    events.climbs(warm, 5.0)  # the loop compiled or loaded from the cache for this motor first
    total = 0.0
    for ov in CASES:
        for tc in ("false", "true"):
            c = model.to_config(
                model.compose(["scenario=hill_climb", "motor=pmsm_8p4kw_map", f"driver.traction_control={tc}", *ov])
            )
            cpu = time.thread_time()
            grade = events.climbable_grade_deg(c)
            cpu = time.thread_time() - cpu
            total += cpu
            below, above = events.climbs(c, grade - 0.5), events.climbs(c, grade + 1.0)
            label = ", ".join(o.split("=")[1] for o in ov)
            static = events.climbable_grade_static_deg(c)
            print(
                f"| {label} | {'on' if tc == 'true' else 'off'} | {grade:.2f} | {static:.2f} | "
                f"{'yes' if below else 'NO'} | {'YES' if above else 'no'} | {cpu:.2f} |"
            )
    print(f"\nthe {2 * len(CASES)} climbable grades: {total:.1f} s of CPU")


if __name__ == "__main__":
    main()
