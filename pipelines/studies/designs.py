"""Sampled studies: space-filling designs, SALib's sensitivity samplers, and fixed overrides.

A grid (``mode: product``) grows as the product of its axes; a sampled design
spreads ``n`` points over the box of ``bounds`` instead::

    mode: lhs                  # lhs | sobol | halton (scipy.stats.qmc), or sensitivity (below)
    n: 32                      # points of the design (sobol: a power of two)
    seed: 7                    # the same seed and n give the same points, run after run
    bounds:                    # per axis [low, high]: a config key with a numeric value
      vehicle.mass_kg: [240, 300]
      driveline.gear_ratio: [6, 10]
    integer: [battery.modules_in_series]   # optional: axes sampled as whole numbers
    fixed:                     # optional, every mode: config overrides for every point, not in the ids
      motor: pmsm_8p4kw_losses

A sensitivity study lets SALib place the points, so that its estimators can
read the results back (pipelines/analysis/sensitivity.py)::

    sensitivity:
      method: sobol            # sobol (Saltelli/Sobol' indices) or morris (elementary effects)
      n: 32                    # sobol: N, a power of two, N x (axes + 2) points; morris: N trajectories, N x (axes + 1)
      seed: 1                  # at least 1: SALib's Sobol' analyzer takes a seed of 0 for "no seed"
      outputs: [energy_kwh]    # columns of results/<study>/summary.parquet to analyse
      levels: 4                # morris only: the grid levels of a trajectory
    bounds: ...

A sampled point's id is its index in the design, ``i=0042``, zero-padded to
the design's size, so ids stay short and sort in design order whatever the
axes; its values are the axis columns of the study's summary table.

Sampled values are rounded to 6 significant digits of their axis' width (the
range divided into a million steps): far finer than any effect, and the
resolved config (a Snakemake param, so the trigger of a rerun) reads
``mass_kg: 262.7134`` rather than 17 digits whose last bits might depend on the
platform. An integer axis maps the unit interval onto low..high in equal parts,
so each whole number is equally likely, and its values stay ints.

The keys of a sampled study file, their types and ranges (n >= 2, a seed,
a method, outputs) are its mode's schema (pipelines/schemas/study.py); this
module checks what the schema cannot say (bounds of numeric config keys,
low < high, a Sobol' n a power of two, the design's size).

The reader of study files (pipelines/studies/reader.py) calls it; it imports only the study's own
types and checks (pipelines/studies/study.py), so it sits between the two.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from model.io import temporary_name

# The study file's keys, types and ranges per mode: pipelines/schemas/study.py.
from pipelines.schemas.study import DESIGN_MODES, METHODS, MORRIS_LEVELS, SENSITIVITY_MODE  # noqa: F401
from pipelines.studies.study import Point, StudyError, check_key, check_value

SAMPLED_MODES = (*DESIGN_MODES, SENSITIVITY_MODE)  # the modes this module draws points for
POINT_KEY = "i"  # a sampled point's id: i=0042
MIN_ID_DIGITS = 4
# Parsing a study plans all its points at once; a mistyped n must not hang the workflow's start.
MAX_SAMPLED_POINTS = 10_000
SIGNIFICANT_DIGITS = 6


@dataclass(frozen=True)
class Bound:
    key: str
    low: float
    high: float
    integer: bool = False


@dataclass(frozen=True)
class Design:
    """How a sampled study places its points; plain values, so a rule can get it as a param."""

    mode: str  # lhs | sobol | halton | sensitivity
    n: int
    seed: int
    bounds: tuple[Bound, ...]
    method: str | None = None  # sensitivity: sobol | morris
    outputs: tuple[str, ...] = ()
    levels: int = MORRIS_LEVELS

    @property
    def keys(self) -> list[str]:
        return [b.key for b in self.bounds]

    def as_params(self) -> dict[str, Any]:
        """The design as plain data (a Snakemake param: a changed design reruns the analysis)."""
        return {
            "mode": self.mode,
            "n": self.n,
            "seed": self.seed,
            "method": self.method,
            "outputs": list(self.outputs),
            "levels": self.levels,
            "bounds": [[b.key, b.low, b.high, b.integer] for b in self.bounds],
        }

    @classmethod
    def from_params(cls, p: dict[str, Any]) -> Design:
        return cls(
            mode=p["mode"],
            n=int(p["n"]),
            seed=int(p["seed"]),
            method=p["method"],
            outputs=tuple(p["outputs"]),
            levels=int(p["levels"]),
            bounds=tuple(Bound(k, lo, hi, bool(i)) for k, lo, hi, i in p["bounds"]),
        )


@dataclass(frozen=True)
class Sampled:
    """What read() gives pipelines/studies/study.py: the design (None for a grid), its points and the fixed block."""

    design: Design | None
    points: tuple[Point, ...] = ()
    axes: dict[str, list[Any]] = field(default_factory=dict)
    fixed: dict[str, Any] = field(default_factory=dict)
    in_report: bool = True


# --------------------------------------------------------------------------
# reading a study file: what its schema (pipelines/schemas/study.py) cannot say


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _power_of_two(path: str, where: str, n: int) -> None:
    """Sobol' points balance only in blocks of 2^m: any other n loses the design's properties."""
    if n & (n - 1):
        below, above = 1 << (n.bit_length() - 1), 1 << n.bit_length()
        raise StudyError(
            f"{path}: {where}={n}: a Sobol' sequence is balanced only in powers of two; "
            f"expected e.g. {below} or {above}"
        )


def _check_key(path: str, section: str, key: str) -> None:
    """check_key, its message naming the section the key is in (it says axes.<key>)."""
    try:
        check_key(path, key)
    except StudyError as exc:
        raise StudyError(str(exc).replace(f"{path}: axes.", f"{path}: {section}.", 1)) from None


def read_fixed(path: str, raw: dict[str, Any], axis_keys: list[str]) -> dict[str, Any]:
    """The fixed block: config key (or group) -> one literal value, for every point."""
    fixed = {}
    for key, value in raw.items():
        key = str(key)
        _check_key(path, "fixed", key)
        where = f"{path}: fixed.{key}"
        if key == "scenario":
            raise StudyError(
                f"{where}: the scenario is the study's own key; expected `scenario: {value}` at the top of the file"
            )
        if key in axis_keys:
            raise StudyError(
                f"{where}: {key} is also an axis of the study; expected a key either fixed or varied, not both"
            )
        if isinstance(value, (list, dict)) or value is None:
            raise StudyError(f"{where}={value!r}: expected one scalar value for every point")
        check_value(where, value, key)
        fixed[key] = value
    return fixed


def read_bounds(path: str, raw: dict[str, Any], integer: list[str], conf_dir: str | None = None) -> tuple[Bound, ...]:
    if not raw:
        raise StudyError(
            f"{path}: bounds={raw!r}; a sampled study needs [low, high] per axis, e.g. "
            "bounds: {vehicle.mass_kg: [240, 300]}"
        )
    if any(k not in raw for k in integer):
        raise StudyError(f"{path}: integer={integer!r}; expected a list of keys of bounds ({[str(k) for k in raw]})")
    out = []
    for key, pair in raw.items():
        key = str(key)
        _check_key(path, "bounds", key)
        where = f"{path}: bounds.{key}"
        if conf_dir and os.path.isdir(os.path.join(conf_dir, key.replace(".", "/"))):
            raise StudyError(
                f"{where}: {key} is a config group (files of conf/{key.replace('.', '/')}/); "
                "a sampled axis is a numeric config key, a group goes on a grid study's axes"
            )
        if not isinstance(pair, list) or len(pair) != 2:
            raise StudyError(f"{where}={pair!r}; expected [low, high]")
        low, high = pair
        for name, v in (("low", low), ("high", high)):
            if not _is_number(v):
                raise StudyError(
                    f"{where}: {name}={v!r}; expected a number (a sampled axis is numeric: "
                    "a config group or a text value goes on a grid study's axes)"
                )
        if not low < high:
            raise StudyError(f"{where}=[{low}, {high}]: expected low < high")
        is_int = key in integer
        if is_int and not (float(low).is_integer() and float(high).is_integer()):
            raise StudyError(f"{where}=[{low}, {high}]: an integer axis needs whole-number bounds")
        out.append(Bound(key, int(low) if is_int else float(low), int(high) if is_int else float(high), is_int))
    return tuple(out)


def read(path: str, spec: Any, conf_dir: str | None = None) -> Sampled:
    """The sampled part of a study file (its schema object, study_schema), checked; a grid's fixed block only."""
    if spec.mode not in SAMPLED_MODES:  # a grid (study_schema.GridStudy)
        return Sampled(
            design=None, fixed=read_fixed(path, spec.fixed, [str(k) for k in spec.axes]), in_report=spec.in_report
        )
    bounds = read_bounds(path, spec.bounds, list(spec.integer), conf_dir)
    if spec.mode == SENSITIVITY_MODE:
        s = spec.sensitivity
        if len(set(s.outputs)) != len(s.outputs) or not s.outputs or not all(s.outputs):
            raise StudyError(
                f"{path}: sensitivity.outputs={list(s.outputs)!r}: expected a list of summary "
                "columns, each once, e.g. [energy_kwh, specific_energy_wh_per_km]"
            )
        if s.method == "sobol":
            _power_of_two(path, "sensitivity.n", s.n)
        design = Design(
            mode=spec.mode,
            n=s.n,
            seed=s.seed,
            bounds=bounds,
            method=s.method,
            outputs=tuple(s.outputs),
            levels=getattr(s, "levels", MORRIS_LEVELS),
        )
    else:
        if spec.mode == "sobol":
            _power_of_two(path, "n", spec.n)
        design = Design(mode=spec.mode, n=spec.n, seed=spec.seed, bounds=bounds)
    count = point_count(design)
    if count > MAX_SAMPLED_POINTS:
        raise StudyError(f"{path}: {count} points; expected at most {MAX_SAMPLED_POINTS} for a sampled study")
    points, axes = design_points(design)
    return Sampled(
        design=design,
        points=points,
        axes=axes,
        fixed=read_fixed(path, spec.fixed, design.keys),
        in_report=spec.in_report,
    )


def report_files(study: str) -> list[str]:
    """What rule sensitivity_report writes for a sensitivity study (pipelines/rules/sensitivity.smk)."""
    from pipelines.core.paths import figure_data_path

    figure = f"report/figures/sensitivity_{study}.png"
    return [
        figure,
        figure_data_path(figure),
        f"report/tables/sensitivity_{study}.csv",
        f"report/tables/sensitivity_{study}.md",
    ]


# --------------------------------------------------------------------------
# placing the points


def point_count(design: Design) -> int:
    d = len(design.bounds)
    if design.mode != SENSITIVITY_MODE:
        return design.n
    return design.n * (d + 2) if design.method == "sobol" else design.n * (d + 1)


def salib_problem(design: Design, unit: bool = True) -> dict[str, Any]:
    """SALib's problem: unit bounds by default (we scale, so integer axes and rounding are ours)."""
    return {
        "num_vars": len(design.bounds),
        "names": design.keys,
        "bounds": [[0.0, 1.0] if unit else [b.low, b.high] for b in design.bounds],
    }


def _cache_file(design: Design) -> str:
    """Where a design's unit sample is kept: keyed by what the sample depends on, the samplers' versions too.

    In $EBAJA_DESIGN_CACHE, or ~/.cache/ebaja-powertrain/designs. Importing SALib and scipy.stats to
    sample a design costs 1.2 s, paid by every Snakemake call that plans a sampled study; read back, the
    array is the same to the bit (.npy keeps float64 as it is).
    """
    from importlib import metadata

    key = {
        "mode": design.mode,
        "method": getattr(design, "method", None),
        "n": design.n,
        "levels": getattr(design, "levels", None),
        "seed": design.seed,
        "axes": len(design.bounds),
        "salib": metadata.version("SALib"),
        "scipy": metadata.version("scipy"),
    }
    digest = hashlib.sha256(json.dumps(key, sort_keys=True).encode()).hexdigest()[:32]
    folder = os.environ.get("EBAJA_DESIGN_CACHE") or os.path.join(
        os.path.expanduser("~"), ".cache", "ebaja-powertrain", "designs"
    )
    return os.path.join(folder, f"{digest}.npy")


def unit_sample(design: Design) -> np.ndarray:
    """The design in the unit cube, (points, axes); the same design gives the same array (cached, _cache_file)."""
    path = _cache_file(design)
    try:
        return np.load(path, allow_pickle=False)
    except (OSError, ValueError):
        pass
    unit = _sample(design)
    try:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        # named by host and process: the cache may be in a home folder that a cluster's nodes share
        tmp = os.path.join(os.path.dirname(path), temporary_name(os.path.basename(path)))
        with open(tmp, "wb") as fh:
            np.save(fh, unit, allow_pickle=False)
        os.replace(tmp, path)  # whole or not at all: a reader never sees half an array
    except OSError:
        pass  # a cache that cannot be written only costs the next call the sampling again
    return unit


def _sample(design: Design) -> np.ndarray:
    """The design in the unit cube, sampled by SALib (sensitivity) or scipy.stats.qmc."""
    d = len(design.bounds)
    if design.mode == SENSITIVITY_MODE:
        if design.method == "sobol":
            from SALib.sample import sobol

            # Saltelli's cross-sampling of a scrambled Sobol' sequence: A, the AB_i, B per base row.
            return sobol.sample(
                salib_problem(design), design.n, calc_second_order=False, scramble=True, seed=design.seed
            )
        from SALib.sample import morris

        return morris.sample(salib_problem(design), design.n, num_levels=design.levels, seed=design.seed)
    from scipy.stats import qmc

    if design.mode == "lhs":
        engine = qmc.LatinHypercube(d, seed=design.seed)
    elif design.mode == "sobol":
        engine = qmc.Sobol(d, scramble=True, seed=design.seed)
    else:
        engine = qmc.Halton(d, scramble=True, seed=design.seed)
    return engine.random(design.n)


def scale(unit: np.ndarray, bounds: tuple[Bound, ...]) -> list[list[Any]]:
    """Unit-cube rows to axis values: rounded floats within [low, high], or ints of low..high."""
    rows = [[None] * len(bounds) for _ in range(len(unit))]
    for j, b in enumerate(bounds):
        u = np.clip(unit[:, j], 0.0, 1.0)
        if b.integer:
            # n + 1 equal parts of [0, 1] for the n + 1 whole numbers; u = 1 (a Morris level) is the top one.
            col = np.minimum(np.floor(b.low + u * (b.high - b.low + 1)), b.high).astype(int)
            values = [int(v) for v in col]
        else:
            width = b.high - b.low
            decimals = SIGNIFICANT_DIGITS - 1 - math.floor(math.log10(width))
            col = np.clip(np.round(b.low + u * width, decimals), b.low, b.high)
            values = [float(v) for v in col]
        for i, v in enumerate(values):
            rows[i][j] = v
    return rows


def point_id(index: int, count: int) -> str:
    return f"{POINT_KEY}={index:0{max(MIN_ID_DIGITS, len(str(count - 1)))}d}"


def design_points(design: Design) -> tuple[tuple[Point, ...], dict[str, list[Any]]]:
    """The points (id by index, the sampled values by axis key) and each axis' values in point order."""
    rows = scale(unit_sample(design), design.bounds)
    keys = design.keys
    points = tuple(
        Point(id=point_id(i, len(rows)), values=dict(zip(keys, row, strict=True))) for i, row in enumerate(rows)
    )
    axes = {k: [row[j] for row in rows] for j, k in enumerate(keys)}
    return points, axes
