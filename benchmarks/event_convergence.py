"""The events at the default step and at a 10x finer one, with what the drive did.

    python benchmarks/event_convergence.py [--fine-dt 0.01]

For each event case of issue 20 (acceleration on wet asphalt with the map
motor at G_r 6.5, on dry dirt and on ice; hill climb on dry dirt and wet
asphalt; and two with traction control) it prints each event figure at the default step and at the fine
one, the peak pack current at both, the peak shaft speed against the motor's
limit and the peak mechanical drive power against its rating (both at the
default step, from the loop's own peaks within a step where it books them).
The run checks are bypassed (model.timeloop.run, then the analytics), so a
run that breaks them still prints its figures.
"""

from __future__ import annotations

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

import model
from model import analytics, events
from model.timeloop import run

CASES = (
    (
        "acceleration",
        ["scenario=acceleration", "surface=wet_asphalt", "motor=pmsm_8p4kw_map", "driveline.gear_ratio=6.5"],
    ),
    ("acceleration", ["scenario=acceleration", "surface=dry_dirt"]),
    ("acceleration", ["scenario=acceleration", "surface=ice"]),
    ("hill_climb", ["scenario=hill_climb", "surface=dry_dirt"]),
    ("hill_climb", ["scenario=hill_climb", "surface=wet_asphalt"]),
    ("acceleration", ["scenario=acceleration", "surface=wet_asphalt", "driver.traction_control=true"]),
    ("hill_climb", ["scenario=hill_climb", "surface=wet_asphalt", "driver.traction_control=true"]),
)


def figures(overrides: list[str]) -> tuple[dict, dict, object]:
    raw = run(model.compose(overrides))
    df = analytics.timeseries(raw)
    summary = analytics.summary(raw, df)
    event = events.summary(raw.config, df)
    drive = {k: summary[k] for k in ("pack_current_peak_a", "shaft_speed_peak_rpm", "drive_power_peak_w")}
    return event, drive, raw.config


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fine-dt", type=float, default=0.01)
    args = ap.parse_args()
    fine = [f"sim.dt_s={args.fine_dt}", f"sim.output_dt_s={args.fine_dt}"]
    print("| case | figure | default step | fine step | diff |")
    print("|---|---|---|---|---|")
    for _name, ov in CASES:
        ev0, dr0, c = figures(ov)
        ev1, dr1, _ = figures(ov + fine)
        label = " ".join(o.split("=")[1] for o in ov)
        for k in ev0:
            if k.startswith("traction_bound") or k.startswith("climbable_grade_static"):
                continue
            a, b = ev0[k], ev1[k]
            d = (a - b) / b * 100 if isinstance(a, float) and b and not math.isnan(b) else float("nan")
            print(f"| {label} | {k} | {a:.4f} | {b:.4f} | {d:+.2f} % |")
        a, b = dr0["pack_current_peak_a"], dr1["pack_current_peak_a"]
        print(f"| {label} | pack_current_peak_a | {a:.1f} | {b:.1f} | {(a - b) / b * 100:+.2f} % |")
        lim = c.motor.speed_max_rpm
        print(
            f"| {label} | shaft speed peak / limit (rpm) | {dr0['shaft_speed_peak_rpm']:.0f} / {lim:.0f} "
            f"| {dr1['shaft_speed_peak_rpm']:.0f} / {lim:.0f} | |"
        )
        rating = c.motor.power_max_w
        print(
            f"| {label} | drive power peak / rating (kW) | {dr0['drive_power_peak_w'] / 1e3:.2f} / {rating / 1e3:.2f} "
            f"| {dr1['drive_power_peak_w'] / 1e3:.2f} / {rating / 1e3:.2f} | |"
        )


if __name__ == "__main__":
    main()
