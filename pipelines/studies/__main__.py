"""``python -m pipelines.studies``: list the studies, their batches and points, each checked."""

import os
import sys

from pipelines.core.checkout import ROOT


def main(argv: list[str] | None = None) -> int:
    """``python -m pipelines.studies``: list the studies, their batches and points (and check them)."""
    import argparse

    from model.schema import ConfigError
    from pipelines.planning.plan import Plan
    from pipelines.studies.study import StudyError

    ap = argparse.ArgumentParser(description=main.__doc__)
    ap.add_argument("--conf", default=os.path.join(ROOT, "conf"))
    ap.add_argument("--points", action="store_true", help="also list every point")
    args = ap.parse_args(argv)
    try:
        plan = Plan.load(args.conf)
        for name in plan.studies:
            plan.planned(name)  # composes and checks every point
    except (StudyError, ConfigError) as exc:
        print(f"error: {exc}")
        return 2
    for s in plan.studies.values():
        groups = plan.batches(s.name)
        print(
            f"{s.name}: {s.description} [scenario {s.scenario}, {s.mode}, {len(s.points)} points in "
            f"{len(groups)} batches, outputs: {s.outputs}]"
        )
        for batch, ids in groups.items():
            print(f"  results/{s.name}/batches/{batch}.parquet: {len(ids)} points")
            for p in ids if args.points else ():
                print(f"    {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
