"""A study's points: their axes expanded, their ids checked, each resolved into a whole config.

A study file names a scenario (``conf/scenario/``), a mode and its axes::

    description: Gear ratio sweep (paper Table 4)
    scenario: endurance_4h
    mode: product            # product (grid) or zip
    axes:
      driveline.gear_ratio: range(6, 11)

Axis values are written as Hydra sweeps (``a,b,c``, ``range(...)``,
``choice(...)``), a single value, or a YAML list. An axis key is a config
key (``vehicle.mass_kg``) or a config group (``motor``, choosing a file of
``conf/motor/``). Everything is checked here, before Snakemake schedules a
job, and every error names the study file and the key.

A point's id is ``key=value`` per axis, joined by ``,`` (Hydra's own
override_dirname style), so ``results/gear_ratio/driveline.gear_ratio=6/``
reads as what it ran. An id is a folder name and a Snakemake wildcard, so
values are literal (no ``${...}`` interpolation), made of a safe set of
characters, and ids fit a file name (255 bytes).

A study file's keys, their types and ranges are its mode's schema
(pipelines/schemas/study.py, checked by model/schema.py's walker); this
module checks what a schema cannot say: axis keys and values against the
config and Hydra's grammar, the point ids, the study's size. The study files themselves are read by
pipelines/studies/reader.py, which calls this module and the sampled designs (pipelines/studies/designs.py).
"""

from __future__ import annotations

import collections
import dataclasses
import hashlib
import itertools
import json
import math
import os
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from omegaconf import OmegaConf

from pipelines.core.batch_file import flatten  # noqa: F401  (a config as dotted keys: the planner's too)
from pipelines.core.checkout import ROOT
from pipelines.core.point_ids import BASE_POINT, format_value, id_texts  # noqa: F401  (the planner's too)
from pipelines.schemas.study import GRID_MODES, OUTPUTS  # noqa: F401  (OUTPUTS: what a study writes per point)

# A study file's keys, their types and ranges: one schema per mode (pipelines/schemas/study.py).
# The pipeline's own settings (batch sizing, the point limit): conf/sweep.yaml (pipelines/schemas/settings.py).
SWEEP_FILE = "sweep.yaml"
# A study file is a few lines; a bigger one is a mistake or an attack on the parser.
MAX_STUDY_BYTES = 64 * 1024
# An axis key: names joined by '.', as in vehicle.mass_kg or a nested group battery.cell.
_KEY = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*$")
# A value goes into a point id, i.e. a folder name and a Snakemake wildcard: braces
# would be read as wildcards, '/' as a folder, ',' and '=' would make the id ambiguous,
# a NUL byte cannot be in a path. Numbers, booleans and file names of conf/ fit this set.
_SAFE_VALUE = re.compile(r"^[A-Za-z0-9._+-]+$")
SAFE_VALUE_CHARS = "ASCII letters, digits, '.', '_', '+' and '-'"
# One path component (file or folder name) on Linux and macOS file systems.
NAME_MAX = 255
# The longest names made of a point id and a study name (pipelines/rules/*.smk):
# results/<study>/<point>/timeseries.parquet (a folder) and report/figures/study_<study>.png.
POINT_NAME_EXTRA = len(".log")
STUDY_NAME_EXTRA = len("study_.png")


class StudyError(ValueError):
    """A study file that cannot be run; the message names the file and the key."""


@dataclass(frozen=True)
class Point:
    id: str
    values: dict[str, Any]  # axis key -> value, typed as written (int stays int)


@dataclass(frozen=True)
class Study:
    name: str
    path: str
    description: str
    scenario: str
    mode: str
    axes: dict[str, list[Any]]
    points: tuple[Point, ...]
    outputs: str = "summary"  # one of OUTPUTS
    timeseries_dt_s: float | None = None  # the written timeseries' interval (None: sim.output_dt_s)
    batch_size: int | None = None  # points per job (None: from conf/sweep.yaml's target job time)
    max_points: int | None = None  # the study's own limit, needed above conf/sweep.yaml's
    # A sampled design and the fixed overrides of every point (pipelines/studies/designs.py).
    fixed: dict[str, Any] = field(default_factory=dict)
    design: Any | None = None  # designs.Design; None for a grid (product, zip)
    in_report: bool = True  # false: out of rule all, built when its files are named
    # The summary columns its figure draws and its table lists (None: conf/report.yaml's).
    figure_columns: tuple[str, ...] | None = None
    table_columns: tuple[str, ...] | None = None
    # Figures of its points' timeseries beside its own (study_schema.EXTRA_FIGURES).
    extra_figures: tuple[str, ...] = ()
    # The batch jobs' request on a cluster where the study sets it (runtime_min, mem_mb): over conf/sweep.yaml's jobs.
    resources: dict[str, int] = field(default_factory=dict)

    def section(self, key: str) -> str:
        """The study file's section that sets `key`, for error messages: fixed, bounds or axes."""
        return "fixed" if key in self.fixed else "bounds" if self.design is not None else "axes"


def sweep_settings(conf_dir: str) -> dict[str, Any]:
    """conf/sweep.yaml, checked by its schema (pipelines/schemas/settings.py); an error names the file and the key."""
    from model.schema import ConfigError
    from pipelines.schemas import settings

    try:
        return dataclasses.asdict(settings.load(conf_dir, SWEEP_FILE))
    except ConfigError as exc:
        raise StudyError(str(exc)) from None


# --------------------------------------------------------------------------
# axis values


def sweep_length(sweep: Any) -> int | None:
    """The values a Hydra range() sweep holds, counted without listing them; None for another sweep."""
    from hydra.core.override_parser.types import RangeSweep

    if not isinstance(sweep, RangeSweep) or not sweep.step:
        return None
    return max(0, math.ceil((sweep.stop - sweep.start) / sweep.step))


def parse_axis(path: str, key: str, raw: Any, check_count: Callable[[int], None] | None = None) -> list[Any]:
    """The values of one axis, from Hydra sweep text, a single value or a YAML list.

    check_count: called with the axis's number of values before they are listed (a range() is
    counted arithmetically), so that a typo of a few characters cannot take minutes and all memory.
    """
    from hydra.core.override_parser.overrides_parser import OverridesParser
    from hydra.core.override_parser.types import QuotedString, RangeSweep

    where = f"{path}: axes.{key}"
    if raw is None or (isinstance(raw, (str, list)) and len(raw) == 0):
        raise StudyError(f"{where}: the axis has no values; expected e.g. 'a,b,c', 'range(6, 11)' or a list")
    if isinstance(raw, list):
        values = list(raw)
    elif isinstance(raw, dict):
        raise StudyError(f"{where}={raw!r}: expected sweep text or a list of values, not a mapping")
    else:
        try:
            override = OverridesParser.create().parse_override(f"{key}={raw}")
        except Exception as exc:
            raise StudyError(f"{where}={raw!r}: not a Hydra sweep ({exc})") from None
        if override.is_sweep_override():
            if not override.is_discrete_sweep():
                raise StudyError(f"{where}={raw!r}: expected discrete values (a,b,c / range / choice), not an interval")
            if isinstance(override.value(), RangeSweep) and not override.value().step:
                raise StudyError(f"{where}={raw!r}: a range() with a step of 0; expected a step that is not 0")
            count = sweep_length(override.value())
            if count is not None and check_count is not None:
                check_count(count)
            # A quoted element of a sweep ('a b', '7') comes back as a QuotedString, not its text.
            values = [v.text if isinstance(v, QuotedString) else v for v in override.sweep_iterator()]
        else:
            values = [override.value()]
    if not values:
        raise StudyError(f"{where}={raw!r}: the axis has no values")
    for v in values:
        check_value(where, v, key)
    return values


def _repeated(texts: list[str]) -> list[str]:
    return sorted(t for t, n in collections.Counter(texts).items() if n > 1)


def same_value(value: Any) -> Any:
    """What makes two axis values the same point: 6 and 6.0 are one gear ratio (the config holds floats)."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    return format_value(value)


def _repeated_values(values: list[Any]) -> list[str]:
    """The values of `values` given more than once, counting 6 and 6.0 as one, as written."""
    groups: dict[Any, list[str]] = collections.defaultdict(list)
    for v in values:
        groups[same_value(v)].append(format_value(v))
    return sorted(
        " and ".join(texts) if len(set(texts)) > 1 else texts[0] for texts in groups.values() if len(texts) > 1
    )


def check_key(path: str, key: str) -> None:
    """An axis key names a config key or group with dots; a '/' would make its point id a nested folder."""
    if "/" in key:
        raise StudyError(
            f"{path}: axes.{key}: '/' in an axis key; expected a nested group written with dots, "
            f"{key.replace('/', '.')!r}"
        )
    if not _KEY.match(key):
        raise StudyError(
            f"{path}: axes.{key}: not a config key; expected names of letters, digits and '_' "
            "joined by '.' (e.g. vehicle.mass_kg, or a group: motor, battery.cell)"
        )


def is_path_key(key: str | None) -> bool:
    """A key that names a file (``cycle.path``, any ``*.path``): its values are paths, not id text."""
    return key is not None and key.rpartition(".")[2] == "path"


def id_value(key: str, value: Any) -> str:
    """A value's text in a point id: the value itself; for a file path that cannot be one (a folder, an
    absolute path), its file name and a digest of the whole path: ``cycle.path=lap1.csv-3f2a9c1e``. The
    path itself is what the point runs, and its axis column in the summary."""
    text = format_value(value)
    if not is_path_key(key) or _SAFE_VALUE.match(text):
        return text
    name = re.sub(r"[^A-Za-z0-9._+-]", "_", os.path.basename(text.rstrip("/"))) or "file"
    return f"{name}-{hashlib.sha256(text.encode()).hexdigest()[:8]}"


def check_value(where: str, value: Any, key: str | None = None) -> None:
    """One value of an axis: a literal scalar whose text can be part of a point id (a path, for a key
    named path: its id is made safe by id_value)."""
    if isinstance(value, (dict, list)):
        raise StudyError(f"{where}: value {value!r} is a {type(value).__name__}; expected a scalar per point")
    if isinstance(value, float) and not math.isfinite(value):
        raise StudyError(f"{where}: value {value!r}; expected a finite number")
    text = format_value(value)
    if is_path_key(key):
        if not isinstance(value, str) or not value or "\0" in value or "$" in value:
            raise StudyError(f"{where}: value {value!r}: expected a file path")
        return
    # A literal ${...} in the file is refused with the file's schema (study_schema.read); the safe set has no '$'.
    if not _SAFE_VALUE.match(text):
        bad = sorted({ch for ch in text if not _SAFE_VALUE.match(ch)}) or ["nothing (empty)"]
        raise StudyError(
            f"{where}: value {text!r} has {', '.join(map(repr, bad))}; a value is part of the point's folder "
            f"name, so expected only {SAFE_VALUE_CHARS}"
        )


def check_names(study: str, path: str, points: list[Point]) -> None:
    """Every file name made of the study's name and its point ids fits NAME_MAX bytes."""
    if len(study.encode()) + STUDY_NAME_EXTRA > NAME_MAX:
        raise StudyError(
            f"{path}: the study name is {len(study.encode())} bytes; expected at most "
            f"{NAME_MAX - STUDY_NAME_EXTRA} (report/figures/study_<name>.png is a file name)"
        )
    for p in points:
        size = len(p.id.encode())
        if size + POINT_NAME_EXTRA > NAME_MAX:
            raise StudyError(
                f"{path}: point {p.id[:60]}... has an id of {size} bytes; expected at most "
                f"{NAME_MAX - POINT_NAME_EXTRA} (it names the point's folder and log file): "
                "use shorter values or fewer axes"
            )


def expand(axes: dict[str, list[Any]], mode: str, path: str = "<study>") -> list[Point]:
    """The points of a study: the grid of its axes (product) or their values side by side (zip)."""
    keys = list(axes)
    if not keys:
        return [Point(id=BASE_POINT, values={})]
    if mode == "zip":
        lengths = {k: len(v) for k, v in axes.items()}
        if len(set(lengths.values())) > 1:
            raise StudyError(f"{path}: mode: zip needs axes of equal length, got {lengths}")
        combos = list(zip(*axes.values(), strict=True))
    else:
        # A grid with a value twice would run its row twice; in zip mode a value may repeat in other pairs.
        for key, values in axes.items():
            dupes = _repeated_values(values)
            if dupes:
                raise StudyError(f"{path}: axes.{key}: repeated value(s) {dupes}; expected each value once")
        combos = list(itertools.product(*axes.values()))
    points = [
        Point(
            id=",".join(f"{k}={id_value(k, v)}" for k, v in zip(keys, combo, strict=True)),
            values=dict(zip(keys, combo, strict=True)),
        )
        for combo in combos
    ]
    seen: dict[tuple, str] = {}
    dupes = []
    for p in points:
        same = tuple(same_value(v) for v in p.values.values())
        if same in seen:
            dupes.append(p.id if seen[same] == p.id else f"{seen[same]} and {p.id}")
        seen.setdefault(same, p.id)
    if dupes:
        raise StudyError(f"{path}: mode: zip: repeated pair(s) {sorted(dupes)}; expected each point once")
    return points


# --------------------------------------------------------------------------
# study sizes


def grid_size(axes: dict[str, list[Any]], mode: str) -> int:
    """The points a grid study will have, counted before it is expanded."""
    sizes = [len(v) for v in axes.values()]
    return 1 if not sizes else (max(sizes) if mode == "zip" else math.prod(sizes))


def check_size(path: str, count: int, max_points: int | None, limit: int) -> None:
    """A study above conf/sweep.yaml's max_points runs only if its own file says so, before it is expanded.

    Ten axes of ten values are a few lines and 10^10 points: a typo should not plan a month of work.
    """
    if max_points is None and count > limit:
        raise StudyError(
            f"{path}: {count} points, above the limit of {limit} points (max_points in "
            f"conf/{SWEEP_FILE}); a study this big runs only with max_points: {count} (or more) "
            "in its study file"
        )
    if max_points is not None and count > max_points:
        raise StudyError(
            f"{path}: {count} points, above the study's max_points: {max_points}; expected at most "
            f"that many, or a larger max_points"
        )


def refuse_other_suffixes(conf_dir: str, groups: tuple[str, ...] = ("study", "decision")) -> None:
    """A study or decision file named *.yml would be left out without a word: it is refused, naming it."""
    from model.schema import shown_path

    for group in groups:
        folder = os.path.join(conf_dir, group)
        for name in sorted(os.listdir(folder)) if os.path.isdir(folder) else ():
            stem, suffix = os.path.splitext(name)
            if not name.startswith(".") and suffix.lower() in (".yml", ".yaml") and suffix != ".yaml":
                raise StudyError(
                    f"{shown_path(os.path.join(folder, name))}: a {group} file is read only as <name>.yaml; "
                    f"expected {stem}.yaml"
                )


def available(conf_dir: str, group: str) -> list[str]:
    """The options of a config group: the YAML files of conf/<group>/ (``battery/cell``, or with dots)."""
    from model.configure import group_options

    return group_options(conf_dir, group.replace("/", "."))


# --------------------------------------------------------------------------
# resolving points into whole configs


@dataclass(frozen=True)
class Resolved:
    """One point, resolved: its validated config, the base it was set on, and a digest of the whole."""

    point: Point
    config: Any  # model.config.Config, validated
    base: str  # the Hydra overrides of its base config (scenario and group choices), e.g. "scenario=reference"
    digest: str  # sha256 of the point's whole config: equal digests, equal configs
    # What the point sets on its base, as the config holds it: (dotted key, typed value) pairs; a point
    # of a base with an interpolation (on_base False): every field of its config.
    values: tuple[tuple[str, Any], ...] = ()
    on_base: bool = True

    def handed(self) -> dict[str, Any]:
        """The point as its plan file hands it to its job (model.configure.from_plan rebuilds it)."""
        return {"base": self.base, "on_base": self.on_base, "set": [list(kv) for kv in self.values]}


# json.dumps(items, sort_keys=True, default=repr) makes this encoder anew per call: a third of a point's digest
_ENCODER = json.JSONEncoder(sort_keys=True, default=repr)


def _digest(items: Any) -> str:
    return hashlib.sha256(_ENCODER.encode(items).encode()).hexdigest()


def _has_interpolation(node: Any) -> bool:
    if OmegaConf.is_dict(node):
        return any(OmegaConf.is_interpolation(node, k) or _has_interpolation(node[k]) for k in node)
    if OmegaConf.is_list(node):
        return any(OmegaConf.is_interpolation(node, i) or _has_interpolation(node[i]) for i in range(len(node)))
    return False


class Resolver:
    """Resolves points into whole, validated configs: Hydra once per base, then each point's values set cheaply.

    Composing is the slow part (about 0.1 s), so Hydra composes once per
    scenario and group choice (a base). Each distinct axis value is set once
    on a scratch copy of the base's DictConfig, which checks its key and type
    as Hydra would and gives the typed value; a point is then its base's
    validated dataclass with its values replaced (dataclasses.replace) and
    validated again (model.configure.validate, 0.3 ms), so 10,000 points
    resolve in a few seconds. A base with an interpolation (``${...}``) could
    derive a value from an axis key, so its points take the slow road: a copy
    of the DictConfig each, set, then converted.
    """

    def __init__(self, conf_dir: str):
        self.conf_dir = conf_dir
        self._composed: dict[tuple[str, ...], Any] = {}
        self._objects: dict[tuple[str, ...], Any] = {}
        self._scratch: dict[tuple[str, ...], Any] = {}
        self._typed: dict[tuple[Any, ...], Any] = {}
        self._base_digests: dict[tuple[Any, ...], str] = {}
        self._options: dict[str, list[str]] = {}
        self._groups: dict[str, bool] = {}
        self._cycles_found: set = set()
        self._file_digests: dict[tuple[Any, ...], str] = {}
        self._bases_in_range: dict[tuple[str, ...], bool] = {}  # (path, size, mtime) -> sha256 of a data file
        self._fills: dict[tuple[str, ...], list[tuple[str, Any]]] = {}

    def composed(self, overrides: tuple[str, ...]):
        """The composed base; a required key its file leaves to the user (``path: ???`` of cycle=csv_file)
        that the study sets is filled with the first point's value, which every point then replaces."""
        if overrides not in self._composed:
            from model.configure import compose
            from model.schema import ConfigError

            fill: list[str] = []
            given = dict(self._fills.get(overrides, ()))
            while True:
                try:
                    self._composed[overrides] = compose([*overrides, *fill], config_dir=self.conf_dir)
                    break
                except ConfigError as exc:
                    key = str(exc).split(": missing in ", 1)[0]
                    if key not in given or any(f.startswith(key + "=") for f in fill):
                        raise
                    fill.append(f"{key}={format_value(given[key])}")
        return self._composed[overrides]

    def is_group(self, key: str) -> bool:
        if key not in self._groups:
            self._groups[key] = os.path.isdir(os.path.join(self.conf_dir, key.replace(".", "/")))
        return self._groups[key]

    def _split(self, study: Study, point: Point) -> tuple[tuple[str, ...], list[tuple[str, Any]]]:
        """The point's base (Hydra overrides) and its scalar values."""
        groups, scalars = [], []
        for key, value in {**study.fixed, **point.values}.items():  # fixed: every point, not in its id
            (groups if self.is_group(key) else scalars).append((key, value))
        for key, value in groups:
            if key not in self._options:
                self._options[key] = available(self.conf_dir, key.replace(".", "/"))
            options = self._options[key]
            if format_value(value) not in options:
                raise StudyError(
                    f"{study.path}: {study.section(key)}.{key}={value!r}: no file "
                    f"conf/{key.replace('.', '/')}/{value}.yaml; expected one of {options}"
                )
        overrides = tuple(f"{k.replace('.', '/')}={format_value(v)}" for k, v in groups)
        if "scenario" not in point.values:  # a scenario axis overrides the study's scenario
            overrides = (f"scenario={study.scenario}", *overrides)
        self._fills.setdefault(overrides, scalars)
        return overrides, scalars

    def base(self, study: Study, point: Point) -> tuple[str, ...]:
        """The Hydra overrides of a point's base (its scenario and group choices), composing nothing."""
        return self._split(study, point)[0]

    def _composed_base(self, study: Study, overrides: tuple[str, ...]):
        try:
            return self.composed(overrides)
        except Exception as exc:  # a broken file in conf/, named by Hydra's message
            raise StudyError(f"{study.path}: composing {list(overrides)}: {str(exc).splitlines()[0]}") from None

    def _object(self, study: Study, point: Point, overrides: tuple[str, ...]):
        """The base as an (unvalidated) dataclass: its points may make a base that is invalid alone valid."""
        if overrides not in self._objects:
            from model.config import Config
            from model.schema import ConfigError, refuse_unknown_keys

            base = self._composed_base(study, overrides)
            try:
                refuse_unknown_keys(base, Config)
                self._objects[overrides] = OmegaConf.to_object(base)
            except Exception as exc:
                keys = ", ".join(f"axes.{k}" for k in point.values) or "scenario"
                msg = str(exc) if isinstance(exc, ConfigError) else str(exc).splitlines()[0]
                raise StudyError(f"{study.path}: point {point.id} ({keys}): {msg}") from None
        return self._objects[overrides]

    def _typed_value(self, study: Study, overrides: tuple[str, ...], key: str, value: Any) -> Any:
        """An axis value as the config holds it (250 -> 250.0 for a float key), checked once per value."""
        memo = (overrides, key, type(value).__name__, format_value(value))
        if memo not in self._typed:
            if overrides not in self._scratch:
                self._scratch[overrides] = self._composed_base(study, overrides).copy()
            scratch = self._scratch[overrides]
            self._set(scratch, study, key, value)
            self._typed[memo] = OmegaConf.select(scratch, key)
        return self._typed[memo]

    def _interpolated(self, study: Study, overrides: tuple[str, ...]) -> bool:
        memo = ("interpolated", overrides)
        if memo not in self._typed:
            self._typed[memo] = _has_interpolation(self._composed_base(study, overrides))
        return self._typed[memo]

    def _base_digest(self, overrides: tuple[str, ...], obj: Any, set_keys: tuple[str, ...]) -> str:
        """Digest of a base without the keys each point sets itself: with the point's values, its whole config."""
        memo = (overrides, set_keys)
        if memo not in self._base_digests:
            self._base_digests[memo] = _digest({k: v for k, v in flatten(obj).items() if k not in set_keys})
        return self._base_digests[memo]

    def resolve(self, study: Study, point: Point) -> Resolved:
        """One point, validated (raises StudyError naming the file, the point and the key)."""
        from model.configure import to_config, validate, with_value
        from model.schema import ConfigError

        overrides, scalars = self._split(study, point)
        on_base = True
        try:
            if self._interpolated(study, overrides):
                cfg = self._composed_base(study, overrides).copy()
                for key, value in scalars:
                    self._set(cfg, study, key, value)
                if study.outputs == "cells":
                    cfg.sim.record_cells = True
                obj = to_config(cfg)
                whole = flatten(obj)
                digest = _digest(whole)
                values, on_base = tuple(whole.items()), False
            else:
                base = self._object(study, point, overrides)
                typed = [(k, self._typed_value(study, overrides, k, v)) for k, v in scalars]
                if study.outputs == "cells" and "sim.record_cells" not in point.values:
                    typed.append(("sim.record_cells", True))  # what the study asked to be written
                obj = base
                for key, value in typed:
                    obj = with_value(obj, key, value)
                # a base whose every field is in range needs only the point's keys walked
                obj = validate(obj, changed=[k for k, _ in typed] if self._base_in_range(overrides, base) else None)
                typed.sort()
                digest = _digest([self._base_digest(overrides, base, tuple(k for k, _ in typed)), typed])
                values = tuple(typed)
        except ConfigError as exc:
            keys = ", ".join(f"{study.section(k)}.{k}" for k in {**study.fixed, **point.values}) or "scenario"
            raise StudyError(f"{study.path}: point {point.id} ({keys}): {exc}") from None
        if study.timeseries_dt_s is not None:
            ratio = study.timeseries_dt_s / obj.sim.output_dt_s
            if abs(ratio - round(ratio)) > 1e-9 * max(1.0, ratio) or round(ratio) < 1:
                raise StudyError(
                    f"{study.path}: timeseries_dt_s={study.timeseries_dt_s}: expected a whole multiple "
                    f"of sim.output_dt_s={obj.sim.output_dt_s} (point {point.id})"
                )
        # a logged drive is read once per reading of it: its file and how (its columns, units, variable, offset)
        path = _cycle_file(obj)
        cycle = (obj.cycle.source, path, repr(obj.cycle) if path is not None else None)
        if cycle not in self._cycles_found:
            check_cycle_file(study, point, obj)
            self._cycles_found.add(cycle)
        files = data_files(obj)
        if files:  # a point reruns when a file its config names changes, not only when the name does
            digest = _digest([digest, [self._file_digest(path) for path in files]])
        return Resolved(point, obj, ",".join(overrides), digest, values, on_base)

    def _base_in_range(self, overrides: tuple[str, ...], base: Any) -> bool:
        """Whether every field of a base is within its bounds (once per base; a point may mend one that is not)."""
        if overrides not in self._bases_in_range:
            from model.schema import ConfigError, check

            try:
                check(base)
                self._bases_in_range[overrides] = True
            except ConfigError:
                self._bases_in_range[overrides] = False
        return self._bases_in_range[overrides]

    def _file_digest(self, path: str) -> str:
        """The sha256 of a data file, read once per (path, size, mtime) however many points name it."""
        from model.io import data_path

        full = data_path(path)
        stat = os.stat(full)
        memo = (full, stat.st_size, stat.st_mtime_ns)
        if memo not in self._file_digests:
            with open(full, "rb") as fh:
                self._file_digests[memo] = hashlib.sha256(fh.read()).hexdigest()
        return self._file_digests[memo]

    def bases(self) -> dict[str, Any]:
        """The base configs composed so far (as dataclasses), by their overrides joined with ','."""
        return {",".join(k): v for k, v in self._objects.items()}

    def config(self, study: Study, point: Point):
        """The validated config of one point as a DictConfig (what Hydra would compose)."""
        return OmegaConf.structured(self.resolve(study, point).config)

    def _set(self, cfg, study: Study, key: str, value: Any) -> None:
        from model.configure import moved

        node, path, section = cfg, [], study.section(key)
        relocated = moved(key, f"{study.path}: {section}.{key}={format_value(value)}", format_value(value))
        if relocated is not None:
            raise StudyError(str(relocated))
        for part in key.split("."):
            where = ".".join(path)
            if not OmegaConf.is_dict(node):
                raise StudyError(
                    f"{study.path}: {section}.{key}: not a config key; {where} is a value without key {part!r}"
                )
            if part not in node:
                known = [f"{where}.{k}" if where else k for k in sorted(node.keys())]
                raise StudyError(
                    f"{study.path}: {section}.{key}: not a config key; expected one of {known}"
                    + ("" if path else " or a config group")
                )
            node, path = node[part], path + [part]
        if OmegaConf.is_dict(node):
            raise StudyError(
                f"{study.path}: {section}.{key}: is a section of the config, not a value; name a key inside it"
            )
        try:
            OmegaConf.update(cfg, key, value, merge=False)
        except Exception as exc:
            msg = str(exc).splitlines()[0]
            raise StudyError(f"{study.path}: {section}.{key}={value!r}: wrong type ({msg})") from None

    def yaml(self, study: Study, point: Point) -> str:
        return OmegaConf.to_yaml(self.config(study, point), resolve=True)


def _cycle_file(cfg) -> str | None:
    """The file a config's cycle reads: a csv or mat cycle's, a track's centre line (layout csv); else None."""
    if cfg.cycle.source in ("csv", "mat"):
        return cfg.cycle.path
    if cfg.cycle.source == "track" and cfg.cycle.track.layout == "csv":
        return cfg.cycle.track.path
    return None


def data_files(cfg) -> list[str]:
    """The data files a config reads, as it names them: the cycle's (csv, mat, a track's) and the motor's loss map."""
    files = [f for f in [_cycle_file(cfg)] if f]
    if getattr(cfg.motor, "loss_model", "") == "map":
        files.append(cfg.motor.map.path)
    return files


def check_cycle_file(study: Study, point: Point, cfg) -> None:
    """A point's cycle file exists, found as the job will find it (model/cycle.py), and a logged drive's (a
    csv or mat cycle) reads as one: its time increasing, its speeds finite. Here, not when its job runs, where
    a bad file would fail its whole batch."""
    from model.io import data_path
    from model.schema import ConfigError

    source, path = cfg.cycle.source, _cycle_file(cfg)
    if path is None:
        return
    name = "cycle.track.path" if source == "track" else "cycle.path"
    key = f"{study.section(name)}.{name}" if name in {**study.fixed, **point.values} else name
    if not os.path.exists(data_path(path)):
        raise StudyError(
            f"{study.path}: point {point.id}: {key}={path!r} (cycle.source={source}): no such file; expected a path "
            f"that is absolute, relative to the working directory ({os.getcwd()}) or to the project root ({ROOT})"
        )
    if source in ("csv", "mat"):
        from model import cycle

        try:
            cycle.from_config(cfg.cycle)
            cycle.grade_table(cfg.cycle)
        except ConfigError as exc:
            raise StudyError(f"{study.path}: point {point.id} ({key}): {exc}") from None
