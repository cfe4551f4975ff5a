"""Remove a study's (or a decision's) outputs: its results, its job logs and its report files.

    python -m pipelines.clean mine              # results/mine/, its job logs, report/*/study_mine.*
    python -m pipelines.clean mine --dry-run    # what it would delete
    python -m pipelines.clean gear_ratio --force   # a study of the baseline: only when forced

Removing a study is deleting its ``conf/study/<study>.yaml`` (the next run then drops it from
``report/user_studies.md``) and running this, which deletes what the workflow built for it;
nothing else, and nothing of another study: a file of ``results/<study>/`` that the workflow does not write
(a user's notes or analysis) is kept, and named. A study the baseline covers (conf/repro.yaml,
``baseline_studies``) is refused unless forced: the check would then miss its files until
``python -m pipelines.repro accept --remove <study>`` takes it out of the baseline (or the
next run rebuilds it, if its study file is still there).

Only a name that is a study or a decision is taken: one with a file in ``conf/study/`` or
``conf/decision/``, or whose outputs are a study's (``results/<name>/`` holding a summary or
batches, report files named for it, or batch job logs of a run that failed before any result). The
folders of ``results/`` that are no study's (``runs``, ``logs``, ...: pipelines/core/names.py) are
refused by name.
"""

import argparse
import contextlib
import glob
import os
import re
import shutil
import sys

from model.io import TEMP_SUFFIX
from pipelines.core.checkout import ROOT
from pipelines.core.names import NAME, name_problem
from pipelines.planning.cache import FOLDER as CACHE_FOLDER
from pipelines.planning.cache import SUFFIX as CACHE_SUFFIX
from pipelines.planning.plan import POINT_FILES
from pipelines.repro.baseline import read_baseline_studies

# What names a report file of a study or a decision: report/{tables,figures,figures/data}/<prefix><name>.*
REPORT_PREFIXES = ("study_", "sensitivity_", "decision_")
REPORT_FOLDERS = ("report/tables", "report/figures", "report/figures/data")
# The files the workflow writes in results/<study>/: its summary, its batch tables (batches/<batch>.parquet,
# a batch named all or by hex digits, pipelines/planning/batches.py) and each point's files, whatever the
# study's outputs
SUMMARY_FILE = re.compile(r"summary\.parquet")
BATCH_FILE = re.compile(r"(all|[0-9a-f]+)\.parquet")
POINT_FILE = re.compile("|".join(sorted(re.escape(n) for names in POINT_FILES.values() for n in names)))


def report_files(name: str, workdir: str = ".") -> list[str]:
    """The report files of study or decision `name` that exist (its table, figure, figure data, extra
    and rule figures, sensitivity table and figure, decision table and figure)."""
    found = []
    for folder in REPORT_FOLDERS:
        for prefix in REPORT_PREFIXES:
            # a name has no '.', so study_<name>.* never matches another study's files (study_<name>_x.*)
            pattern = os.path.join(glob.escape(os.path.join(workdir, folder)), f"{prefix}{glob.escape(name)}.*")
            found += sorted(os.path.relpath(p, workdir) for p in glob.glob(pattern) if os.path.isfile(p))
    return found


def is_study_results(folder: str) -> bool:
    """Whether `folder` holds what a study's results folder does: its summary or its batch tables."""
    return os.path.isfile(os.path.join(folder, "summary.parquet")) or os.path.isdir(os.path.join(folder, "batches"))


def _written(name: str, pattern: re.Pattern) -> bool:
    """Whether a file named `name` is one the workflow writes (its name matches `pattern`), or a temporary of
    one (model/io.py: ``.<name>.<host>.<pid>.<random>.tmp``)."""
    if name.startswith(".") and name.endswith(TEMP_SUFFIX):
        name = name[1 : -len(TEMP_SUFFIX)].rsplit(".", 3)[0]
    return pattern.fullmatch(name) is not None


def _is_point_folder(name: str) -> bool:
    """A point's folder is named by its id: ``key=value,...``, ``i=0042`` of a sampled design, ``base``."""
    return name == "base" or "=" in name


def results_entries(study: str, workdir: str = ".") -> tuple[list[str], list[str]]:
    """What is in ``results/<study>/``, relative to the working directory: the files the workflow writes there
    (its summary, its batch tables, each point's files) and everything else (a user's notes, an analysis, a
    folder of their own): ``clean`` deletes the first and keeps the second."""
    top = os.path.join(workdir, "results", study)
    ours: list[str] = []
    other: list[str] = []
    if not is_study_results(top) or os.path.islink(top):
        return ours, other
    for entry in sorted(os.listdir(top)):
        path, rel = os.path.join(top, entry), f"results/{study}/{entry}"
        folder = os.path.isdir(path) and not os.path.islink(path)
        if folder and (entry == "batches" or _is_point_folder(entry)):
            pattern = BATCH_FILE if entry == "batches" else POINT_FILE
            for sub in sorted(os.listdir(path)):
                plain = os.path.isfile(os.path.join(path, sub)) and not os.path.islink(os.path.join(path, sub))
                (ours if plain and _written(sub, pattern) else other).append(f"{rel}/{sub}")
        elif not folder and os.path.isfile(path) and not os.path.islink(path) and _written(entry, SUMMARY_FILE):
            ours.append(rel)
        else:
            other.append(rel)
    return ours, other


def study_outputs(study: str, workdir: str = ".") -> list[str]:
    """Every file and folder the workflow wrote for `study` (relative to the working directory) that exists:
    ``results/<study>`` whole if it holds nothing else, else the workflow's files in it one by one."""
    top = os.path.join(workdir, "results", study)
    ours, other = results_entries(study, workdir)
    candidates = [] if not is_study_results(top) else ([f"results/{study}"] if not other else ours)
    candidates += report_files(study, workdir)
    candidates += _logs(study, workdir)
    # its plan and its file's reading kept for the next call (pipelines/planning/cache.py)
    candidates += [os.path.join(CACHE_FOLDER, kind, f"{study}{CACHE_SUFFIX}") for kind in ("plan", "study")]
    return [c for c in dict.fromkeys(candidates) if os.path.lexists(os.path.join(workdir, c))]


def _logs(study: str, workdir: str) -> list[str]:
    """A study's job logs that exist: results/logs/<rule>/<study>/ and results/logs/<rule>/<study>[.kind].log (a
    run that failed before any result leaves only these)."""
    logs = os.path.join(workdir, "results", "logs")
    found = []
    for rule in sorted(os.listdir(logs)) if os.path.isdir(logs) else ():
        found.append(f"results/logs/{rule}/{study}")
        pattern = os.path.join(glob.escape(os.path.join(logs, rule)), f"{glob.escape(study)}.*log")
        found += sorted(os.path.relpath(p, workdir) for p in glob.glob(pattern))
    return [f for f in found if os.path.lexists(os.path.join(workdir, f))]


def refuse_unknown(name: str, workdir: str, conf_dir: str) -> None:
    """Raise ValueError unless `name` is a study or decision (a file of conf/, or outputs of a study)."""
    if not NAME.fullmatch(name):
        raise ValueError(f"{name!r}: not a study name (letters, digits, _ and -)")
    problem = name_problem(name)
    if problem:
        raise ValueError(f"{name}: {problem}")
    files = [os.path.join(conf_dir, kind, f"{name}.yaml") for kind in ("study", "decision")]
    if any(os.path.isfile(f) for f in files):
        return
    if is_study_results(os.path.join(workdir, "results", name)) or report_files(name, workdir):
        return
    if os.path.isdir(os.path.join(workdir, "results", "logs", "simulate_batch", name)):
        return  # a study's batch logs: a run that failed before any result
    known = sorted(
        {os.path.splitext(f)[0] for kind in ("study", "decision") for f in _yaml_files(os.path.join(conf_dir, kind))}
    )
    raise ValueError(
        f"{name}: not a study or a decision: no {files[0]} nor {files[1]}, and no results/{name}/ of a study, "
        f"report files or batch job logs of one in {os.path.abspath(workdir)}; expected one of {known}"
    )


def _yaml_files(folder: str) -> list[str]:
    return [f for f in os.listdir(folder) if f.endswith(".yaml")] if os.path.isdir(folder) else []


def clean(
    study: str, workdir: str = ".", conf_dir: str | None = None, force: bool = False, dry_run: bool = False
) -> list[str]:
    """Delete a study's outputs under `workdir`; the paths deleted (or that would be, with dry_run)."""
    conf_dir = conf_dir or os.path.join(ROOT, "conf")
    refuse_unknown(study, workdir, conf_dir)
    baseline = read_baseline_studies(conf_dir)
    if not force and (baseline is None or study in baseline):
        raise ValueError(
            f"{study}: a study of the baseline (conf/repro.yaml baseline_studies: "
            f"{', '.join(baseline) if baseline else 'every study'}); deleting its files fails the "
            "check until `python -m pipelines.repro accept --remove "
            f"{study}`; pass --force to delete them all the same"
        )
    paths = study_outputs(study, workdir)
    if not dry_run:
        for rel in paths:
            path = os.path.join(workdir, rel)
            if os.path.isdir(path) and not os.path.islink(path):
                shutil.rmtree(path)
            else:
                os.remove(path)
        _remove_emptied_folders(os.path.join(workdir, "results", study))
    return paths


def _remove_emptied_folders(top: str) -> None:
    """The workflow's folders of results/<study>/ (batches/, the points') that deleting its files left empty,
    then results/<study>/ itself if nothing is left in it; a folder of the user's stays, empty or not."""
    if not os.path.isdir(top) or os.path.islink(top):
        return
    for entry in os.listdir(top):
        path = os.path.join(top, entry)
        if (entry == "batches" or _is_point_folder(entry)) and os.path.isdir(path) and not os.path.islink(path):
            with contextlib.suppress(OSError):  # not empty: a user's file is in it
                os.rmdir(path)
    with contextlib.suppress(OSError):
        os.rmdir(top)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m pipelines.clean", description=__doc__.split("\n\n")[0])
    parser.add_argument("study", nargs="+", help="a study's or a decision's name")
    parser.add_argument("--force", action="store_true", help="also a study of the baseline")
    parser.add_argument("--dry-run", "-n", action="store_true", help="list what would be deleted")
    parser.add_argument("--directory", "-d", default=".", help="the workflow's working directory (default: .)")
    parser.add_argument("--conf", default=os.path.join(ROOT, "conf"), help="config tree (default: conf/)")
    args = parser.parse_args(argv)
    try:
        for study in args.study:  # every name is checked before anything is deleted
            refuse_unknown(study, args.directory, args.conf)
        for study in args.study:
            kept = results_entries(study, args.directory)[1]
            paths = clean(study, args.directory, args.conf, args.force, args.dry_run)
            verb = "would delete" if args.dry_run else "deleted"
            print("\n".join(f"{verb} {p}" for p in paths) or f"{study}: nothing to delete")
            for p in kept:
                print(f"{'would keep' if args.dry_run else 'kept'} {p}: not a file the workflow writes")
            for kind in ("study", "decision"):
                path = os.path.join(args.conf, kind, f"{study}.yaml")
                if os.path.exists(path):
                    print(
                        f"note: {path} is still there, so the next `snakemake --cores 2` rebuilds its results "
                        f"and report files; delete it to remove the {kind}"
                    )
    except (ValueError, OSError) as exc:
        print(f"clean: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
