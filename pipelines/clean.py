"""Remove a study's outputs: its results and its report files.

    python -m pipelines.clean mine              # results/mine/, its job logs, report/*/study_mine.*
    python -m pipelines.clean mine --dry-run    # what it would delete
    python -m pipelines.clean gear_ratio --force   # a study of the baseline: only when forced

Removing a study is deleting its ``conf/study/<study>.yaml`` (the next run then drops it from
``report/user_studies.md``) and running this, which deletes what the workflow built for it;
nothing else, and nothing of another study. A study the baseline covers (conf/repro.yaml,
``baseline_studies``) is refused unless forced: the check would then miss its files until
``python -m pipelines.repro accept --remove <study>`` takes it out of the baseline (or the
next run rebuilds it, if its study file is still there).
"""

import argparse
import os
import shutil
import sys

from pipelines import ROOT
from pipelines.plan import figure_data_path
from pipelines.repro import STUDY_NAME, read_baseline_studies


def study_outputs(study: str, workdir: str = ".", rule_figures: tuple[str, ...] = ()) -> list[str]:
    """Every file and folder the workflow writes for `study` (relative to the working directory) that exists;
    rule_figures: the kinds of the figures rules of their own draw for it (conf/report.yaml)."""
    from pipelines.study_schema import EXTRA_FIGURES

    figure = f"report/figures/study_{study}.png"
    # its extra_figures, and its rule figures
    extras = [f"report/figures/study_{study}.{kind}.png" for kind in (*EXTRA_FIGURES, *rule_figures)]
    candidates = [
        f"results/{study}",
        figure,
        figure_data_path(figure),
        *(f for e in extras for f in (e, figure_data_path(e))),
        f"report/tables/study_{study}.csv",
        f"report/tables/study_{study}.md",
    ]
    logs = os.path.join(workdir, "results", "logs")
    if os.path.isdir(logs):
        for rule in sorted(os.listdir(logs)):  # results/logs/<rule>/<study>/ and results/logs/<rule>/<study>.log
            candidates += [f"results/logs/{rule}/{study}", f"results/logs/{rule}/{study}.log"]
            candidates += [f"results/logs/{rule}/{study}.{kind}.log" for kind in EXTRA_FIGURES]
    return [c for c in candidates if os.path.lexists(os.path.join(workdir, c))]


def clean(
    study: str, workdir: str = ".", conf_dir: str | None = None, force: bool = False, dry_run: bool = False
) -> list[str]:
    """Delete a study's outputs under `workdir`; the paths deleted (or that would be, with dry_run)."""
    if not STUDY_NAME.fullmatch(study):
        raise ValueError(f"{study!r}: not a study name (letters, digits, _ and -)")
    baseline = read_baseline_studies(conf_dir or os.path.join(ROOT, "conf"))
    if not force and (baseline is None or study in baseline):
        raise ValueError(
            f"{study}: a study of the baseline (conf/repro.yaml baseline_studies: "
            f"{', '.join(baseline) if baseline else 'every study'}); deleting its files fails the "
            "check until `python -m pipelines.repro accept --remove "
            f"{study}`; pass --force to delete them all the same"
        )
    from pipelines.settings import load_report

    report_path = os.path.join(conf_dir or os.path.join(ROOT, "conf"), "report.yaml")
    rule_figures = tuple(load_report(report_path)["rule_figures"].get(study, {})) if os.path.exists(report_path) else ()
    paths = study_outputs(study, workdir, rule_figures)
    if not dry_run:
        for rel in paths:
            path = os.path.join(workdir, rel)
            if os.path.isdir(path) and not os.path.islink(path):
                shutil.rmtree(path)
            else:
                os.remove(path)
    return paths


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m pipelines.clean", description=__doc__.split("\n\n")[0])
    parser.add_argument("study", nargs="+")
    parser.add_argument("--force", action="store_true", help="also a study of the baseline")
    parser.add_argument("--dry-run", "-n", action="store_true", help="list what would be deleted")
    parser.add_argument("--directory", "-d", default=".", help="the workflow's working directory (default: .)")
    parser.add_argument("--conf", default=os.path.join(ROOT, "conf"), help="config tree (default: conf/)")
    args = parser.parse_args(argv)
    try:
        for study in args.study:
            paths = clean(study, args.directory, args.conf, args.force, args.dry_run)
            verb = "would delete" if args.dry_run else "deleted"
            print("\n".join(f"{verb} {p}" for p in paths) or f"{study}: nothing to delete")
            if os.path.exists(os.path.join(args.conf, "study", f"{study}.yaml")):
                print(
                    f"note: {os.path.join(args.conf, 'study', study + '.yaml')} is still there, so the next run "
                    "builds the study again; delete it to remove the study"
                )
    except (ValueError, OSError) as exc:
        print(f"clean: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
