"""What the Snakefile builds: the studies, their batches of points, and the report's inputs.

Study files are read and checked when Snakemake parses the workflow; a
study's points are composed when the first of its jobs is planned. Either
way a bad study file stops the run before any job starts.

**Handed to the jobs.** The main Snakemake process writes what it planned of
each study to a plan file (pipelines/planning/handoff.py), which a job's own
Snakemake reads instead of composing the study again.
"""

from __future__ import annotations

import difflib
import json
import os
import sys
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from model.schema import ConfigError, plain, read_yaml
from pipelines.core.paths import DAMAGED_FIX, TYRE_FIGURE, decision_files, extra_figure_path
from pipelines.planning import batches
from pipelines.planning.cache import PlanCache, composed_files, conf_files, read_record, write_record
from pipelines.planning.handoff import Handoff, conf_digest
from pipelines.planning.meter import Meter
from pipelines.schemas import settings as settings_files
from pipelines.studies.reader import read_study
from pipelines.studies.study import (
    SWEEP_FILE,
    Resolved,
    Resolver,
    Study,
    StudyError,
    available,
    flatten,
    refuse_other_suffixes,
    sweep_settings,
)

__all__ = [
    "Plan",
    "StudyError",
    "SCOPE_FIGURES",
    "PAPER_TABLES",
    "damage",
    "remove_damaged",
    "READABLE_OUTPUTS",
    "DamagedOutput",
    "missing_report_inputs",
    "rebuilt_by_all",
    "DAMAGED_FIX",
    "existing_outputs",
    "POINT_FILES",
    "Handoff",
    "conf_digest",
]

# The paper's seven scopes (Fig. 1 to 7) and the two extra views of the pack.
SCOPE_FIGURES = (
    "fig1_cycle",
    "fig2_velocity",
    "fig3_soc_distance",
    "fig4_range",
    "fig5_voltage",
    "fig6_torque",
    "fig7_energy",
    "current",
    "modules",
)
PAPER_TABLES = ("table2", "table3", "table4", "table5", "table6", "paper_comparison")


# --------------------------------------------------------------------------
# damaged and missing outputs
#
# Outputs are renamed into place whole (model/io.py), but a full disk, a copy
# or a restore can still leave a truncated file. Snakemake judges a file by
# its existence and age, so it would keep it, and every run would fail where
# it is read. The Snakefile removes damaged outputs at parse time instead.
# Snakemake does not rebuild a missing file whose consumers are up to date,
# though (a summary removed under its study's table, a study's table removed
# by `clean` under report/README.md): so the removed files, and the report's
# inputs found missing, are made inputs of rule all too, and the call that
# found them rebuilds them and everything downstream.

# What a batch job writes per point when its study asks for more than summaries (pipelines/planning/batches.py).
POINT_FILES = {
    "summary": (),
    "timeseries": ("timeseries.parquet", "config.yaml"),
    "cells": ("timeseries.parquet", "config.yaml", "cells.parquet"),
}


def damage(path: str) -> str | None:
    """Why an output cannot be read, or None. Cheap: a Parquet footer, a JSON or YAML parse."""
    import pyarrow.parquet as pq

    try:
        if path.endswith(".parquet"):
            pq.read_metadata(path)
            return None
        if path.endswith(".json"):
            with open(path) as fh:
                doc = json.load(fh)
        else:
            doc = read_yaml(path)
    except (OSError, ValueError) as exc:  # ArrowInvalid, JSONDecodeError and ConfigError are ValueErrors
        return str(exc).splitlines()[0] if str(exc) else type(exc).__name__
    return None if isinstance(doc, dict) else f"expected a mapping, found {type(doc).__name__}"


class DamagedOutput(RuntimeError):
    """A damaged output that could not be removed; the message names it and the fix."""


# Where the last check keeps the outputs it found readable, by size and modification time: the next call reads
# only what changed since (a cut file has another size; a file written again, another time).
READABLE_OUTPUTS = os.path.join(".cache", "ebaja-plan", "readable-outputs.json")
# Beside the plan cache: the batch files' footers found up to date (batches.Footers).
BATCH_FOOTERS = "batch-footers.json"


def remove_damaged(paths: list[str], record: str | None = None) -> list[tuple[str, str]]:
    """Delete the existing outputs among `paths` that cannot be read; (path, why) of each.

    With `record` (a JSON file), an output whose size and modification time are those it had when a call last
    found it readable is not read again, and the record is rewritten (whole, by a rename) when it changed."""
    import stat

    seen = read_record(record)  # none yet, or damaged: every output is read
    readable: dict[str, list[int]] = {}
    removed = []
    for path in paths:
        try:
            st = os.stat(path)
        except OSError:
            continue
        if not stat.S_ISREG(st.st_mode):
            continue
        mark = [st.st_size, st.st_mtime_ns]
        why = None if seen.get(path) == mark else damage(path)
        if why is None:
            readable[path] = mark
            continue
        try:
            os.remove(path)
        except OSError as exc:
            raise DamagedOutput(
                f"{path}: a damaged output ({why}) that cannot be removed ({exc.strerror}); "
                "delete it by hand and run snakemake again"
            ) from None
        removed.append((path, why))
    if record is not None and readable != seen:
        write_record(readable, record)
    return removed


def missing_report_inputs(plan: Plan) -> list[str]:
    """What report/README.md is built from that is missing while README.md is there (e.g. after
    ``python -m pipelines.clean`` of a study whose file is still there); [] before the first report."""
    if not os.path.exists("report/README.md"):
        return []
    files = [f for v in plan.report_inputs().values() for f in ([v] if isinstance(v, str) else v)]
    return [f for f in files if not os.path.exists(f)]


def rebuilt_by_all(paths: list[str]) -> Callable[[Any], list[str]]:
    """Rule all's input function for what the call must build again (damaged outputs it removed, report inputs
    it found missing): it says so, once, when Snakemake evaluates it, which it does only where rule all is in
    the DAG, a call of the whole workflow; a call with targets, which would not build them, says nothing."""
    said: list[bool] = []

    def inputs(_wildcards: Any) -> list[str]:
        if paths and not said:
            shown = ", ".join(paths[:3]) + (f" and {len(paths) - 3} more" if len(paths) > 3 else "")
            print(f"missing or removed, this call rebuilds them: {shown}", file=sys.stderr)
            said.append(True)
        return paths

    return inputs


def existing_outputs(studies: list[str], results: str = "results") -> list[str]:
    """The outputs of these studies that exist now: found by listing folders, without planning any point."""
    out = []
    for name in studies:
        folder = os.path.join(results, name)
        if not os.path.isdir(folder):
            continue
        with os.scandir(folder) as entries:
            for entry in entries:
                if entry.name == "summary.parquet":
                    out.append(os.path.join(folder, entry.name))
                elif entry.is_dir() and entry.name == batches.BATCH_DIR:
                    out += sorted(os.path.join(entry.path, f) for f in os.listdir(entry.path) if f.endswith(".parquet"))
                elif entry.is_dir():
                    out += [
                        os.path.join(entry.path, f)
                        for f in POINT_FILES["cells"]
                        if os.path.isfile(os.path.join(entry.path, f))
                    ]
    return out


def _read(path: str) -> dict[str, Any]:
    return read_yaml(path) or {}


def measurement_plan(conf_dir: str, cache: PlanCache | None = None) -> dict[str, dict]:
    """What the workflow builds of conf/calibration/ and conf/validation/ (pipelines.measurement.validation.plan),
    kept in the plan cache while conf/'s file names, those files and the code that reads them are unchanged: a
    call that finds it there imports none of the fitting and replay code (pandas, SciPy)."""

    def compute():
        from pipelines.measurement.validation import plan

        return plan(conf_dir)

    if cache is None:
        return compute()
    from pipelines.core.checkout import ROOT

    read = [f for f in conf_files(conf_dir) if os.path.relpath(f, conf_dir).split(os.sep)[0] in MEASUREMENT_CONF]
    code = [os.path.join(ROOT, "pipelines", "measurement", name) for name in ("validation.py", "calibration.py")]
    return cache.memo("measurement", "plan", [os.path.abspath(conf_dir) + os.sep, *read, *code], compute)


MEASUREMENT_CONF = ("calibration", "validation")  # the folders of conf/ the measurement plan reads


def check_scenarios(conf_dir: str) -> None:
    """Every file of conf/scenario/ against the model's schema, as a part of the config it is merged onto.

    A scenario (``# @package _global_``) sets some keys of the whole config
    (model.config.Config): its keys must be the config's, its values of their
    type and range; the keys it leaves out come from the groups. Checked here
    (milliseconds), a typo names the scenario file at parse time, not the
    composed config of the first point planned.
    """
    from model.config import Config
    from model.schema import check_partial, shown_path

    for name in available(conf_dir, "scenario"):
        path = os.path.join(conf_dir, "scenario", f"{name}.yaml")
        shown = shown_path(path)
        doc = read_yaml(path, shown)
        if isinstance(doc, dict):
            chosen = _check_scenario_defaults(doc.pop("defaults", []), conf_dir, shown)
            doc = _with_chosen_options(doc, chosen, conf_dir)
        check_partial(doc, Config, shown)


def _with_chosen_options(doc: dict, chosen: dict[str, str], conf_dir: str) -> dict:
    """The scenario's data with the option it chooses of a group with options (model.config.OPTIONS) named in
    the keys it sets there, so that they are judged by that option's schema: ``override /battery/estimator: ekf``
    and ``battery.estimator.soc_initial`` (a key of the ekf option only)."""
    import copy

    from model.config import OPTIONS

    out = doc
    for group, (key, _) in OPTIONS.items():
        option = chosen.get(group.replace(".", "/"))
        node = doc
        for part in group.split("."):
            node = node.get(part) if isinstance(node, dict) else None
        if option is None or not isinstance(node, dict) or key in node:
            continue
        value = (_read(os.path.join(conf_dir, group.replace(".", "/"), f"{option}.yaml")) or {}).get(key)
        if out is doc:
            out = copy.deepcopy(doc)
        target = out
        for part in group.split("."):
            target = target[part]
        target[key] = value
    return out


def _check_scenario_defaults(defaults: Any, conf_dir: str, shown: str) -> dict[str, str]:
    """A scenario's defaults list may only choose other groups' options: ``override /tyre: magic_formula``.

    Returns the options chosen, by group (``battery/estimator``: ``ekf``)."""
    from model.schema import ConfigError

    chosen = {}
    for i, entry in enumerate(defaults if isinstance(defaults, list) else [defaults]):
        if entry == "_self_":
            continue
        (key, option), *more = entry.items() if isinstance(entry, dict) else [(entry, None)]
        group = key[len("override /") :] if isinstance(key, str) and key.startswith("override /") else None
        if more or group is None or not isinstance(option, str):
            raise ConfigError(
                f"{shown}: defaults.{i}={entry!r}: expected a group's option chosen as 'override /<group>: <option>'"
            )
        if option not in available(conf_dir, group):
            raise ConfigError(
                f"{shown}: defaults.{i}: override /{group}={option!r}: expected one of {available(conf_dir, group)}"
            )
        chosen[group] = option
    return chosen


def check_cross_files(
    conf_dir: str, studies: dict[str, Study], repro: Any, report: Any, decisions: dict[str, Any] | None = None
) -> None:
    """What the pipeline files say about the studies: repro.yaml's baseline_studies are study files (or
    decision files, whose studies the baseline covers too), and report.yaml has a caption for each of the
    paper's scope figures (SCOPE_FIGURES)."""
    import difflib

    decisions = decisions or {}
    repro_path = os.path.join(conf_dir, "repro.yaml")
    baseline = list(repro.baseline_studies or ())
    for i, name in enumerate(baseline):
        if name not in studies and name not in decisions:
            close = difflib.get_close_matches(name, [*studies, *decisions], n=1)
            hint = f" (did you mean {close[0]}?)" if close else ""
            raise ConfigError(
                f"{repro_path}: baseline_studies.{i}={name!r}: no file conf/study/{name}.yaml nor "
                f"conf/decision/{name}.yaml{hint}; expected one of {sorted([*studies, *decisions])}"
            )
        if name in decisions and repro.baseline_studies is not None:
            outside = [s for s in decisions[name].studies if s not in baseline]
            if outside:
                raise ConfigError(
                    f"{repro_path}: baseline_studies.{i}={name!r}: the decision's studies {outside} are not in "
                    "baseline_studies; expected them there too, so that the report's decision and its data "
                    f"are checked alike (python -m pipelines.repro accept --add {outside[0]})"
                )
    missing = [f for f in SCOPE_FIGURES if f not in report.figures]
    if missing:
        raise ConfigError(
            f"{os.path.join(conf_dir, 'report.yaml')}: figures.{missing[0]} is missing; expected a "
            f"caption for each figure of {list(SCOPE_FIGURES)}"
        )
    from pipelines.schemas.study import EXTRA_FIGURES

    for kind in [*EXTRA_FIGURES, *report.extra_figures]:
        if kind not in EXTRA_FIGURES or kind not in report.extra_figures:
            raise ConfigError(
                f"{os.path.join(conf_dir, 'report.yaml')}: extra_figures.{kind}: "
                + ("is missing" if kind in EXTRA_FIGURES else "not a figure a study may ask for")
                + f"; expected a caption for each of {list(EXTRA_FIGURES)}"
            )
    for name, kinds in report.rule_figures.items():
        if name not in studies:
            close = difflib.get_close_matches(name, list(studies), n=1)
            raise ConfigError(
                f"{os.path.join(conf_dir, 'report.yaml')}: rule_figures.{name}: no file conf/study/{name}.yaml"
                + (f" (did you mean {close[0]}?)" if close else "")
                + f"; expected one of {sorted(studies)}"
            )
        for kind in kinds:
            if kind in EXTRA_FIGURES or kind in studies[name].extra_figures:
                raise ConfigError(
                    f"{os.path.join(conf_dir, 'report.yaml')}: rule_figures.{name}.{kind}: {kind!r} is a figure "
                    f"rule study_extra_figure draws; expected another name than {list(EXTRA_FIGURES)}"
                )


def check_study_columns(study: Study, columns: list[str]) -> None:
    """The columns a study file names (figure_columns, table_columns, sensitivity.outputs) are its summary's
    (Plan.summary_columns). The outputs first: a sensitivity study's figure draws them unless it names its own
    figure_columns, and a typo is named where it was written."""
    named = {}
    if study.design is not None and study.design.method is not None:
        named["sensitivity.outputs"] = study.design.outputs
    named.update({key: getattr(study, key) or () for key in ("figure_columns", "table_columns")})
    for key, names in named.items():
        for i, name in enumerate(names):
            if name not in columns:
                known = sorted(c for c in columns if c != "point")
                close = difflib.get_close_matches(name, known, n=1)
                raise StudyError(
                    f"{study.path}: {key}.{i}={name!r}: not a column of the study's summary"
                    + (f" (did you mean {close[0]}?)" if close else "")
                    + f"; expected one of {known}"
                )


class Studies(dict):
    """The studies by name. A name that is none of them, as a target names it (``results/<name>/summary.parquet``,
    ``report/tables/study_<name>.md``), is a StudyError naming it, the closest study and the known ones,
    not a KeyError in a rule's input function."""

    def __init__(self, studies: dict[str, Study], fail: Callable[[StudyError], None]):
        super().__init__(studies)
        self._fail = fail

    def __missing__(self, name: str) -> Study:
        close = difflib.get_close_matches(str(name), list(self), n=1)
        self._fail(
            StudyError(
                f"no study {name!r}: no file conf/study/{name}.yaml"
                + (f" (did you mean {close[0]}?)" if close else "")
                + f"; expected one of {sorted(self)}"
            )
        )
        raise KeyError(name)  # not reached: _fail raises


class Plan:
    """The studies (read and checked at once, cheaply) and their points' configs (composed when first asked).

    Snakemake evaluates a rule's input and params functions only for the jobs
    of the DAG it builds, so a call that does not touch a study never
    composes its points: reading the study files and expanding their axes
    costs milliseconds, composing 10,000 points a few seconds.
    """

    def __init__(
        self,
        conf_dir: str,
        studies: dict[str, Study],
        published: dict[str, Any],
        report: dict[str, Any],
        settings: dict[str, Any],
    ):
        self.conf_dir = conf_dir
        self.studies = Studies(studies, self._fail)
        self.published = published
        self.report = report
        self.settings = settings
        # The batch jobs' code digest (provenance.code_digest of their script), set by the Snakefile:
        # their `code` param, and named in the dry-run diff when it moved.
        self.code_digest: str | None = None
        # What a StudyError met while planning does (the Snakefile exits with it: Snakemake would
        # otherwise wrap it in a traceback of the rule's params function).
        self.on_error: Callable[[StudyError], None] | None = None
        # called before this process first composes to plan a study, until it returns anything but False
        # (the Snakefile's compose_bases of a call of the whole paper, which must wait for the DAG's targets)
        self.before_planning: Callable[[], Any] | None = None
        # The plan files shared with the jobs' own Snakemake processes (set by the Snakefile; see Handoff).
        self.handoff: Handoff | None = None
        # The last call's plans, reused while their files are unchanged (main process; pipelines/planning/cache.py).
        self.cache: PlanCache | None = None
        self._cached: dict[str, dict[str, Any] | None] = {}
        self._handed: dict[str, dict[str, Any] | None] = {}
        self._resolver = Resolver(conf_dir)
        self._batches: dict[str, dict[str, tuple[str, ...]]] = {}
        self._point_cost_s: dict[str, float] = {}  # a point's estimated CPU time, per study (batches)
        self._resources: dict[str, dict[str, dict[str, int]]] = {}  # study -> batch -> its job's request
        self._planned: dict[str, StudyPlan] = {}
        self._footer_record: batches.Footers | None = None
        # conf/decision/*.yaml (pipelines/analysis/decision.py), set by load
        self.decisions: dict[str, Any] = {}
        # conf/repro.yaml's baseline_studies (every study if it names none), set by load
        self.baseline_studies: list[str] = []
        # conf/repro.yaml's numpy_disabled_simd, set by load: the Snakefile holds every job's numpy to it
        self.numpy_disabled_simd: list[str] = []

    @classmethod
    def load(cls, conf_dir: str, validate: bool = True, cache: PlanCache | None = None) -> Plan:
        """The studies of conf/ and the pipeline's settings, checked. ``validate=False`` (a job's own
        Snakemake, after the main process checked the same files) leaves out the scenario files' check
        against the model's schema, which only validates. ``cache``: the last call's reads and checks of
        the files that are unchanged, and its plans (pipelines/planning/cache.py), kept as the plan's."""
        from model.schema import check_encoding

        check_encoding(conf_dir)  # before any file is parsed: Hydra's own reads would fail naming none
        refuse_other_suffixes(conf_dir)
        folder = os.path.join(conf_dir, "study")
        memo = cache.memo if cache is not None else (lambda kind, name, deps, compute: compute())
        # what a study file's reading depends on besides it: the point limit, which groups and scenarios exist
        around = [os.path.join(conf_dir, SWEEP_FILE), os.path.abspath(conf_dir) + os.sep]

        def study(name):
            path = os.path.join(folder, f"{name}.yaml")
            return memo("study", name, [os.path.abspath(path), *around], lambda: read_study(path, conf_dir))

        studies = {name: study(name) for name in available(conf_dir, "study")}
        # conf/'s own files, checked by their schemas (pipelines/schemas/settings.py) before any job is planned
        published_path = os.path.join(conf_dir, "published.yaml")
        report_path = os.path.join(conf_dir, "report.yaml")
        typed, sweep = memo(
            "settings",
            "files",
            [os.path.abspath(os.path.join(conf_dir, name)) for name in settings_files.FILES],
            lambda: (
                {name: settings_files.load(conf_dir, name) for name in settings_files.FILES},
                sweep_settings(conf_dir),
            ),
        )
        settings_files.check_published(typed["published.yaml"], published_path)
        published, report = plain(typed["published.yaml"]), plain(typed["report.yaml"])
        for i, h in enumerate(published["headline"]):
            if h["study"] not in studies:
                raise ConfigError(
                    f"{published_path}: headline.{i}.study={h['study']!r} is not a study in "
                    f"conf/study/; expected one of {sorted(studies)}"
                )
        ref = report.get("reference_study")
        if ref not in studies:
            raise StudyError(f"{report_path}: reference_study={ref!r} is not a study in conf/study/")
        if studies[ref].axes:
            raise StudyError(f"{report_path}: reference_study={ref!r} must have no axes (one point)")
        if studies[ref].outputs == "summary":
            raise StudyError(
                f"{studies[ref].path}: outputs='summary': the reference study's timeseries draw "
                "Fig. 1 to 7; expected outputs: timeseries or cells"
            )
        if validate:  # every scenario against the model's schema, and the group options they choose
            groups = [
                f
                for f in conf_files(conf_dir)
                if f.endswith(".yaml") and os.path.relpath(f, conf_dir).split(os.sep)[0] not in ("study", "decision")
            ]
            memo("checked", "scenarios", groups, lambda: check_scenarios(conf_dir) or True)
        from pipelines.repro.baseline import checked_baseline_studies
        from pipelines.schemas.decision import DECISION_DIR, load_decisions

        # checked against the studies they name, so kept while those files are unchanged too
        decision_dir = os.path.join(conf_dir, DECISION_DIR)
        decisions = memo(
            "decisions",
            "files",
            [
                os.path.abspath(decision_dir) + os.sep,
                *(os.path.abspath(os.path.join(decision_dir, f"{n}.yaml")) for n in available(conf_dir, DECISION_DIR)),
                *(os.path.abspath(s.path) for s in studies.values()),
                *around,
            ],
            lambda: load_decisions(conf_dir, studies),
        )
        check_cross_files(conf_dir, studies, typed["repro.yaml"], typed["report.yaml"], decisions)
        repro_path = os.path.join(conf_dir, "repro.yaml")
        try:
            baseline_studies = checked_baseline_studies(typed["repro.yaml"].baseline_studies, repro_path)
        except ValueError as exc:
            raise ConfigError(str(exc)) from None
        for name, table in published.get("tables", {}).items():
            if table["study"] not in studies:
                raise StudyError(
                    f"{published_path}: tables.{name}.study={table['study']!r} is not a study in conf/study/"
                )
            if table["axis"] not in studies[table["study"]].axes:
                raise StudyError(
                    f"{published_path}: tables.{name}.axis={table['axis']!r} is not an axis of "
                    f"conf/study/{table['study']}.yaml"
                )
        plan = cls(conf_dir, studies, published, report, sweep)
        plan.decisions = decisions
        plan.baseline_studies = list(studies) if baseline_studies is None else baseline_studies
        plan.numpy_disabled_simd = list(typed["repro.yaml"].numpy_disabled_simd)
        plan.cache = cache
        return plan

    # ---- batches (cheap: the study's scenario is composed once, no point) ---

    def _fail(self, exc: StudyError) -> None:
        if self.on_error is not None:
            self.on_error(exc)
        raise exc

    def compose_bases(self, workers: int, studies: list[str] | None = None, points: bool = True) -> int:
        """Compose the bases that planning these studies (default: all) will ask for, in up to `workers`
        processes at once (model.composition.compose_bases), and the study's planning then takes them from
        the store: each study's scenario, and with `points` the bases of its points. Only studies with no
        plan in the cache and none handed over: on a fresh clone, the whole paper's some 40 bases, 0.3 to
        0.5 s of Hydra each, one after another on one core. Returns how many processes composed."""
        bases: list[list[str]] = []
        for name in self.studies if studies is None else studies:
            s = self.studies[name]
            if self._handed_plan(name) is not None or self._cached_plan(name) is not None:
                continue
            bases.append([f"scenario={s.scenario}"])
            try:
                bases += [list(self._resolver.base(s, p)) for p in s.points] if points else []
            except StudyError:
                continue  # refused with its message when the study is planned
        if not bases:
            return 0  # every plan kept: a call that plans nothing imports none of Hydra
        from model.composition import compose_bases

        return compose_bases(self.conf_dir, bases, workers)

    def _before_composing(self) -> None:
        if self.before_planning is not None and self.before_planning() is not False:
            self.before_planning = None

    def _handed_plan(self, study: str) -> dict[str, Any] | None:
        """The main process's plan of the study, in a job's process that has it (Handoff); else None."""
        if self.handoff is None:
            return None
        if study not in self._handed:
            self._handed[study] = self.handoff.read(study)
        return self._handed[study]

    def _cached_plan(self, study: str) -> dict[str, Any] | None:
        """The last call's plan of the study, while every file it was made from is unchanged (PlanCache); else None."""
        if self.cache is None:
            return None
        if study not in self._cached:
            found = self.cache.get(study)
            self._cached[study] = found if found is not None and "digests" in found else None
        return self._cached[study]

    def _kept_points(self, study: str) -> dict[str, Any]:
        """The cached plan's per-point part (CACHE_POINTS: point digests and configs), read only when a call
        needs it (a plan file to write); gone or damaged, the study is planned again."""
        found = self.cache.get(study, CACHE_POINTS) if self.cache is not None else None
        if found is None:
            planned = self._plan(self.studies[study])
            return {"point_digests": planned.point_digests, "configs": planned.configs}
        return found

    def batches(self, study: str) -> dict[str, tuple[str, ...]]:
        """batch id -> point ids, for one study."""
        handed = self._handed_plan(study) or self._cached_plan(study)
        if handed is not None and study not in self._batches:
            self._batches[study] = {b: tuple(ids) for b, ids in handed["batches"].items()}
            self._resources[study] = handed["resources"]
            self._point_cost_s[study] = handed["point_cost_s"]
        if study not in self._batches:
            s = self.studies[study]
            duration, every = self._scenario_timing(s)
            size = batches.batch_size(s, duration, every, self.settings)
            self._batches[study] = batches.group(s, size)
            self._point_cost_s[study] = batches.point_cost_s(duration, every, s.outputs, self.settings, s.scenario)
            self._resources[study] = {
                b: batches.job_resources(s, len(ids), duration, every, self.settings)
                for b, ids in self._batches[study].items()
            }
        return self._batches[study]

    def _scenario_timing(self, s: Study) -> tuple[float, float]:
        """(sim.duration_s, sim.output_dt_s) of a study's scenario: what its batches are sized by. Kept in the
        plan cache while the files the scenario composes are unchanged, so that a call that plans one study
        does not compose the scenario of every other study only to name their batches."""
        overrides = (f"scenario={s.scenario}",)

        def compute() -> list[float]:
            self._before_composing()
            try:
                base = self._resolver.composed(overrides)
            except Exception as exc:
                self._fail(StudyError(f"{s.path}: composing scenario={s.scenario}: {str(exc).splitlines()[0]}"))
            return [float(base.sim.duration_s), float(base.sim.output_dt_s)]

        if self.cache is None:
            return tuple(compute())
        composed = composed_files(self.conf_dir, overrides)
        deps = conf_files(self.conf_dir) if composed is None else composed
        return tuple(self.cache.memo("scenario-timing", s.scenario, deps, compute))

    def batch_priority(self, study: str, batch: str) -> int:
        """A batch job's Snakemake priority: its estimated CPU seconds (conf/sweep.yaml's cost of a point).

        Of the jobs ready to run, Snakemake starts those of higher priority first: the longest batches
        start first, so that none is left to run alone on one core at the end (longest processing time
        first). The estimate orders the jobs and changes no result.
        """
        points = self.batches(study)[batch]
        return max(1, round(len(points) * self._point_cost_s[study]))

    def batch_files(self, study: str) -> list[str]:
        return [batches.batch_path(study, b) for b in self.batches(study)]

    def point_files(self, study: str, batch: str | None = None) -> list[str]:
        """The per-point files the study's outputs choice writes (none for summaries), of one batch or all."""
        names = POINT_FILES[self.studies[study].outputs]
        ids = self.batches(study)[batch] if batch else [p.id for p in self.studies[study].points]
        return [f"results/{study}/{p}/{f}" for p in ids for f in names]

    def timeseries_files(self, study: str) -> list[str]:
        """Each point's timeseries, in the study's order (a study whose outputs write them)."""
        return [f for f in self.point_files(study) if f.endswith("/timeseries.parquet")]

    def file_studies(self) -> list[str]:
        """Studies that write files per point: their batch jobs declare them as outputs."""
        return [n for n, s in self.studies.items() if s.outputs != "summary"]

    # ---- points (composed once per study, when first asked) ----------------

    def planned(self, study: str) -> StudyPlan:
        if study not in self._planned:
            s = self.studies[study]
            cached = self._cached_plan(study)
            if cached is not None:
                groups = self.batches(study)
                points = _Kept(lambda study=study: self._kept_points(study))
                self._planned[study] = StudyPlan(
                    s,
                    groups,
                    _Kept(lambda: points["point_digests"]),
                    cached["digests"],
                    cached["bases"],
                    cached["columns"],
                    _Kept(lambda: points["configs"]),
                )
            else:
                self._planned[study] = self._plan(s)
            planned = self._planned[study]
            groups, digests = planned.batches, planned.digests
            if self.handoff is not None:
                self.handoff.save(
                    study,
                    groups,
                    digests,
                    self._resources[study],
                    self._point_cost_s[study],
                    lambda: {
                        "bases": planned.bases,
                        "points": dict(planned.configs),
                        "point_digests": dict(planned.point_digests),
                    },
                    reused=cached is not None,
                )
            if self.code_digest is not None and (self.handoff is None or self.handoff.write):
                footers = self._footers()
                recorded = {
                    b: footers.recorded(batches.batch_path(study, b), digests[b], self.code_digest) for b in groups
                }
                footers.save()
                line = batches.changes(s, groups, digests, self._planned[study].bases, self.code_digest, recorded)
                if line:
                    print(line, file=sys.stderr)
        return self._planned[study]

    def _footers(self) -> batches.Footers:
        """The batch files' footers, kept beside the plan cache (none kept without one)."""
        if self._footer_record is None:
            folder = self.cache.folder if self.cache is not None else None
            self._footer_record = batches.Footers(folder and os.path.join(folder, BATCH_FOOTERS))
        return self._footer_record

    def _plan(self, s: Study) -> StudyPlan:
        """Compose and check every point of a study (and keep the plan in the cache, if there is one)."""
        self._before_composing()
        meter = Meter(f"planning study {s.name}: points checked", len(s.points))
        resolved = {}
        try:
            for i, p in enumerate(s.points, 1):
                resolved[p.id] = self._resolver.resolve(s, p)
                if not i % 512:
                    meter.step(i)
        except StudyError as exc:
            self._fail(exc)
        meter.end()
        groups = self.batches(s.name)
        digests = {b: batches.batch_digest([[p, resolved[p].digest] for p in ids], s) for b, ids in groups.items()}
        used = {r.base for r in resolved.values()}
        bases = {key: flatten(obj) for key, obj in self._resolver.bases().items() if key in used}
        columns = dict.fromkeys([*s.axes, "point"])
        for r in resolved.values():
            columns.update(dict.fromkeys(r.point.values))
        for r in resolved.values():
            columns.update(dict.fromkeys(batches.point_columns(r.config)))
        point_digests = {p: r.digest for p, r in resolved.items()}
        configs = {p: r.handed() for p, r in resolved.items()}
        planned = StudyPlan(s, groups, point_digests, digests, bases, tuple(columns), configs)
        try:
            check_study_columns(s, list(planned.columns))
        except StudyError as exc:
            self._fail(exc)  # not kept: refused again if asked again
        if self.cache is not None:
            inputs = self._inputs(s, used, resolved.values())
            self.cache.put(s.name, {"point_digests": point_digests, "configs": configs}, inputs, CACHE_POINTS)
            self.cache.put(s.name, self._cache_entry(s.name, planned), inputs)
        return planned

    def _cache_entry(self, study: str, planned: StudyPlan) -> dict[str, Any]:
        return {
            "batches": {b: list(ids) for b, ids in planned.batches.items()},
            "resources": self._resources[study],
            "point_cost_s": self._point_cost_s[study],
            "digests": planned.digests,
            "bases": planned.bases,
            "columns": planned.columns,
        }

    def _inputs(self, s: Study, used: set[str], resolved: Iterable[Resolved]) -> list[str]:
        """The files a study's plan is made from: its file, conf/sweep.yaml, what its bases compose, its data files."""
        from model.io import data_path
        from pipelines.studies.study import data_files

        files = [os.path.join(self.conf_dir, "study", f"{s.name}.yaml"), os.path.join(self.conf_dir, SWEEP_FILE)]
        for base in sorted(used | {f"scenario={s.scenario}"}):
            composed = composed_files(self.conf_dir, tuple(base.split(",")))
            files += conf_files(self.conf_dir) if composed is None else composed
        names = {name for r in resolved for name in data_files(r.config)}
        return files + [os.path.abspath(data_path(name)) for name in sorted(names)]

    def summary_columns(self, study: str) -> list[str]:
        """The columns results/<study>/summary.parquet will have, from its points' configs (no run): its
        axes, point, then each figure any of its points' rows has (batches.point_columns, model/columns.py)."""
        return list(self.planned(study).columns)

    def decision_summaries(self, name: str) -> list[str]:
        """A decision's studies' summaries (rule decision_report's input), its objectives' columns checked
        first against what those summaries will hold (summary_columns): a typo stops the call before any job."""
        decision = self.decisions[name]
        if self.handoff is None or self.handoff.write:  # a job's own Snakemake: the main process checked
            for i, o in enumerate(decision.objectives):
                columns = [c for c in self.summary_columns(o.study) if c not in (*decision.axes, "point")]
                if o.column not in columns:
                    close = difflib.get_close_matches(o.column, columns, n=1)
                    self._fail(
                        StudyError(
                            f"{decision.path}: objectives.{i}.column={o.column!r}: not a column of "
                            f"results/{o.study}/summary.parquet"
                            + (f" (did you mean {close[0]}?)" if close else "")
                            + f"; expected one of {sorted(columns)}"
                        )
                    )
        return [f"results/{s}/summary.parquet" for s in decision.studies]

    def batch_digest(self, study: str, batch: str) -> str:
        handed = self._handed_plan(study)
        if handed is not None and batch in handed["digests"]:
            return handed["digests"][batch]
        return self.planned(study).digests[batch]

    def batch_params(self, study: str | None = None, batch: str | None = None) -> dict[str, Any]:
        """A batch job's params as functions (evaluated for the jobs of the DAG only): for the wildcard
        rule (study and batch None) or for one fixed batch."""

        def pick(w):
            return (study or w.study), (batch or w.batch)

        return dict(
            study=lambda w: pick(w)[0],
            batch=lambda w: pick(w)[1],
            points=lambda w: list(self.batches(pick(w)[0])[pick(w)[1]]),
            digest=lambda w: self.batch_digest(*pick(w)),
            code=self.code_digest,
        )

    def batch_resources(self, study: str | None = None, batch: str | None = None) -> dict[str, Any]:
        """A batch job's resources (conf/sweep.yaml's jobs, the study's own resources:), as functions of the
        job's wildcards like batch_params: ``runtime`` in minutes, ``mem_mb``."""

        def get(w, key):
            name = study or w.study
            self.batches(name)
            return self._resources[name][batch or w.batch][key]

        return dict(runtime=lambda w: get(w, "runtime"), mem_mb=lambda w: get(w, "mem_mb"))

    def rule_resources(self) -> dict[str, int]:
        """The resources of every job but the batches' (aggregate, tables, figures, report): conf/sweep.yaml."""
        jobs = self.settings["jobs"]
        return dict(runtime=jobs["rule_runtime_min"], mem_mb=jobs["rule_mem_mb"])

    def summary_studies_pattern(self) -> str:
        """A wildcard constraint matching the names of the studies of summaries only."""
        import re

        return "|".join(re.escape(n) for n in self.studies if n not in self.file_studies()) or "(?!)"

    # ---- paths -------------------------------------------------------------

    @property
    def reference(self) -> str:
        return self.report["reference_study"]

    def scenarios(self, studies: Iterable[str] | None = None) -> dict[str, str]:
        """Scenario name -> its description, for the scenarios the given studies (default: all) use."""
        chosen = self.studies if studies is None else {n: self.studies[n] for n in studies if n in self.studies}
        out = {}
        for name in sorted({s.scenario for s in chosen.values()}):
            doc = _read(os.path.join(self.conf_dir, "scenario", f"{name}.yaml"))
            out[name] = (doc.get("scenario") or {}).get("description", "")
        return out

    def paper_table_inputs(self) -> dict[str, str]:
        """The study summaries behind Tables 2 to 6 and the headline comparison."""
        names = {t["study"] for t in self.published["tables"].values()}
        names |= {h["study"] for h in self.published["headline"]} | {self.reference}
        return {n: f"results/{n}/summary.parquet" for n in sorted(names)}

    def report_inputs(self) -> dict[str, str | list[str]]:
        """What report/README.md is built from, by kind (the report rule's inputs, but its conf file)."""
        reported = list(self.reported)
        return {
            "tables": [f"report/tables/{name}.md" for name in PAPER_TABLES],
            "comparison": "report/tables/paper_comparison.csv",
            "figures": [f"report/figures/{name}.png" for name in SCOPE_FIGURES],
            "study_tables": [f"report/tables/study_{s}.md" for s in reported],
            "study_figures": [f"report/figures/study_{s}.png" for s in reported],
            "summaries": [f"results/{s}/summary.parquet" for s in reported],
            "sensitivity": [
                f"report/{kind}/sensitivity_{s}.{ext}"
                for s in self.sensitivity_studies(reported_only=True)
                for kind, ext in (("tables", "md"), ("figures", "png"))
            ],
            "tyre_figure": TYRE_FIGURE,
            "extra_figures": self.extra_figures(),
            "decision_tables": [decision_files(d)["csv"] for d in self.reported_decisions],
            "decision_figures": [decision_files(d)["figure"] for d in self.reported_decisions],
        }

    def point_ids(self, study: str) -> list[str]:
        """The study's points in its order (the rows of its summary table)."""
        return [p.id for p in self.studies[study].points]

    # ---- sampled and sensitivity studies (pipelines/studies/designs.py) --------------

    @property
    def reported(self) -> dict[str, Study]:
        """The studies of the paper rebuild (rule all, report/); `in_report: false` ones run when named."""
        return {n: s for n, s in self.studies.items() if s.in_report}

    def extra_figures(self, reported_only: bool = True) -> list[str]:
        """The figures the studies ask for beside their own, and those rules of their own draw for them
        (conf/report.yaml rule_figures): report/figures/study_<study>.<kind>.png."""
        pool = self.reported if reported_only else self.studies
        return [extra_figure_path(n, k) for n, s in pool.items() for k in self.figure_kinds(n)]

    def figure_kinds(self, study: str) -> list[str]:
        """The kinds of a study's figures beside its own: its extra_figures, then its rule_figures."""
        return [*self.studies[study].extra_figures, *self.report.get("rule_figures", {}).get(study, {})]

    @property
    def reported_decisions(self) -> dict[str, Any]:
        """The decisions of the paper rebuild: those whose studies all are in it."""
        return {n: d for n, d in self.decisions.items() if all(self.studies[s].in_report for s in d.studies)}

    def sensitivity_studies(self, reported_only: bool = False) -> list[str]:
        pool = self.reported if reported_only else self.studies
        return [n for n, s in pool.items() if s.design is not None and s.design.method is not None]


CACHE_POINTS = "plan-points"  # the plan cache's kind for a plan's per-point part, kept apart from the rest


class _Kept(Mapping):
    """A mapping read when first used: the part of a cached plan that a call seldom needs and that is most
    of its bytes (the configs of 10^5 points: a second of unpickling for a call that plans nothing)."""

    def __init__(self, load: Callable[[], Mapping]):
        self._load, self._value = load, None

    def _mapping(self) -> Mapping:
        if self._value is None:
            self._value = self._load()
        return self._value

    def __getitem__(self, key):
        return self._mapping()[key]

    def __iter__(self):
        return iter(self._mapping())

    def __len__(self) -> int:
        return len(self._mapping())


@dataclass(frozen=True)
class StudyPlan:
    study: Study
    batches: dict[str, tuple[str, ...]]  # batch id -> point ids
    point_digests: Mapping[str, str]  # point id -> its config's digest
    digests: dict[str, str]  # batch id -> batch digest
    bases: dict[str, dict[str, Any]]  # base overrides -> its flattened config
    columns: tuple[str, ...]  # the summary's columns (Plan.summary_columns)
    # point id -> what its plan file hands its job: its base and the values it sets (Resolved.handed)
    configs: Mapping[str, dict[str, Any]]
