"""Schemas of a study file (conf/study/*.yaml): one per mode, in the mechanism of model/schema.py.

A study's ``mode`` selects its schema, as a config group's option does in
model/config.py: a grid (``product``, ``zip``) has ``axes``; a plain design
(``lhs``, ``sobol``, ``halton``) has ``n``, ``seed`` and ``bounds``; a
sensitivity study (``mode: sensitivity``, or no mode and a ``sensitivity``
block) has ``bounds`` and the block, whose ``method`` selects its own schema
(``sobol``: Sobol' indices; ``morris``: elementary effects, with ``levels``).
Every mode shares the keys of :class:`StudyFile`.

:func:`read` checks a study file's data with the shared walker: a key of
no schema is refused with the keys the mode has there and a did-you-mean,
a key of another mode naming the mode (``bounds: mode product is a grid
...``), a value of the wrong type or out of range naming the key, the
value and the bound. What a schema cannot say stays with the code that
reads the study (pipelines/studies/study.py, pipelines/studies/designs.py): that an axis
key is a config key, that its values parse in Hydra's override grammar and
fit a folder name, that low < high, that a Sobol' n is a power of two.

A study file's values become folder names and resolved configs, so they are
literal: a ``${...}`` anywhere is refused before OmegaConf (which would
resolve it) sees the file.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from model.schema import (
    ConfigError,
    check_bounds,
    refuse_interpolations,
    refuse_option_keys,
    required,
    schema_field,
    typed,
)

GRID_MODES = ("product", "zip")
DESIGN_MODES = ("lhs", "sobol", "halton")
SENSITIVITY_MODE = "sensitivity"
MODES = (*GRID_MODES, *DESIGN_MODES, SENSITIVITY_MODE)
METHODS = ("sobol", "morris")
# What a study writes per point (pipelines/planning/batches.py): summary figures only (one file per batch), also
# each point's timeseries, or also every cell's states.
OUTPUTS = ("summary", "timeseries", "cells")
# Figures a study may ask for beside its own, drawn from its points' timeseries (pipelines/reporting/event_figures.py):
# the runs against time, the operating points on the motor's efficiency map, the pack's spreads
# (module SOC, cell voltage) and hottest cell against time, the worst module's SOC error against time, and a
# lap's course coloured by speed, its speed against distance and its g-g diagram
# (pipelines/reporting/lap_figures.py).
EXTRA_FIGURES = ("runs", "motor_map", "pack", "soc_error", "lap_track", "lap_speed", "lap_gg")
MORRIS_LEVELS = 4  # SALib's default: levels of the Morris grid


@dataclass
class JobResources:
    """A batch job's request on a cluster (profiles/slurm/): each key set here replaces the figure sized from
    conf/sweep.yaml's ``jobs`` for every batch of the study."""

    runtime_min: int | None = schema_field(None, "the wall time each batch job asks for, in minutes", ge=1)
    mem_mb: int | None = schema_field(None, "the memory each batch job asks for, in MB (its whole process tree)", ge=1)


@dataclass
class StudyFile:
    """The keys of every mode."""

    description: str | None = schema_field(None, "what the study is for, in the report (default: its name)")
    scenario: str = schema_field("reference", "the run definition, a file of conf/scenario/")
    outputs: str = schema_field("summary", "what each point writes", choices=OUTPUTS)
    timeseries_dt_s: float | None = schema_field(
        None, "the written timeseries' interval (default: sim.output_dt_s)", gt=0
    )
    batch_size: int | None = schema_field(None, "points per job (default: from conf/sweep.yaml's target_job_s)", ge=1)
    max_points: int | None = schema_field(None, "the study's own point limit, needed above conf/sweep.yaml's", ge=1)
    fixed: dict[str, Any] = schema_field({}, "config key (or group) -> one value, for every point, not in the ids")
    in_report: bool = schema_field(True, "false: out of the paper rebuild (rule all), run when its files are named")
    figure_columns: list[str] | None = schema_field(
        None, "summary columns its figure draws (default: conf/report.yaml's study_figure.columns)"
    )
    table_columns: list[str] | None = schema_field(
        None, "summary columns its table lists after the axes (default: conf/report.yaml's study_table.columns)"
    )
    extra_figures: list[str] = schema_field(
        [],
        "figures of its points' timeseries beside its own: runs, motor_map, pack, soc_error, lap_track, lap_speed, "
        "lap_gg (needs outputs: timeseries)",
    )
    resources: JobResources = schema_field(JobResources, "runtime_min, mem_mb: the batch jobs' request on a cluster")


@dataclass
class GridStudy(StudyFile):
    """is a grid of its axes' values."""

    mode: str = schema_field(
        "product", "product: every combination; zip: the axes' values side by side", choices=GRID_MODES
    )
    axes: dict[str, Any] = schema_field(
        {}, "config key (or group) -> its values: Hydra sweep text, one value or a list"
    )


@dataclass
class SampledStudy(StudyFile):
    bounds: dict[str, Any] = required("config key -> [low, high]: the box the design fills, a numeric key each")
    integer: list[str] = schema_field([], "keys of bounds sampled as whole numbers")


@dataclass
class DesignStudy(SampledStudy):
    """samples its axes from bounds, n points of a space-filling design."""

    mode: str = required(
        "lhs | sobol | halton: scipy.stats.qmc's LatinHypercube, scrambled Sobol or Halton", choices=DESIGN_MODES
    )
    n: int = required("the number of points of the design, n >= 2 (sobol: a power of two)", ge=2)
    seed: int = required(
        "the design's seed, n >= 0: a sampled design without a seed would place other points on every run", ge=0
    )


@dataclass
class Sensitivity:
    method: str = required("sobol (Saltelli/Sobol' indices) or morris (elementary effects)", choices=METHODS)
    n: int = required("sobol: N, a power of two, N x (axes + 2) points; morris: N trajectories, N x (axes + 1)", ge=2)
    seed: int = required(
        "SALib's seed, at least 1",
        ge=1,
        why="SALib takes a seed of 0 as no seed, and its confidence intervals would differ run to run",
    )
    outputs: list[str] = required("columns of results/<study>/summary.parquet to analyse, e.g. [energy_kwh]")


@dataclass
class SobolIndices(Sensitivity):
    """(Sobol' indices) places N x (axes + 2) points by Saltelli's scheme."""


@dataclass
class MorrisEffects(Sensitivity):
    """(elementary effects) places N trajectories of axes + 1 points."""

    levels: int = schema_field(MORRIS_LEVELS, "the grid levels of a Morris trajectory", ge=2)


SENSITIVITY_OPTIONS = {"sobol": SobolIndices, "morris": MorrisEffects}


@dataclass
class SensitivityStudy(SampledStudy):
    """lets SALib place the points of its sensitivity block."""

    mode: str = schema_field(
        SENSITIVITY_MODE, "sensitivity (the default with a sensitivity block)", choices=(SENSITIVITY_MODE,)
    )
    sensitivity: Sensitivity = required("method, n, seed and outputs of the sensitivity analysis")


@dataclass
class SobolStudy(SensitivityStudy):
    sensitivity: SobolIndices = required("method sobol, n, seed and outputs")


@dataclass
class MorrisStudy(SensitivityStudy):
    sensitivity: MorrisEffects = required("method morris, n, seed, outputs and levels")


# A study's mode -> its schema (sensitivity: chosen again by the block's method).
MODE_SCHEMAS = {
    **{m: GridStudy for m in GRID_MODES},
    **{m: DesignStudy for m in DESIGN_MODES},
    SENSITIVITY_MODE: SensitivityStudy,
}
SENSITIVITY_SCHEMAS = {"sobol": SobolStudy, "morris": MorrisStudy}


def default_mode(doc: dict[str, Any]) -> str:
    """A study with a sensitivity block is a sensitivity study unless it says otherwise (and is refused)."""
    return SENSITIVITY_MODE if "sensitivity" in doc else "product"


def _field_meta(schema: type, name: str) -> dict:
    return schema.__dataclass_fields__[name].metadata


def read(doc: Any, shown: str) -> StudyFile:
    """A study file's data as a checked instance of its mode's schema; ConfigError names `shown` and the key."""
    if not isinstance(doc, dict):
        raise ConfigError(
            f"{shown}: {type(doc).__name__} {doc!r}: expected a mapping with keys "
            f"{sorted(GridStudy.__dataclass_fields__)} (a grid) or a sampled study's"
        )
    refuse_interpolations(doc, f"{shown}: ")
    mode = doc.get("mode", default_mode(doc))
    try:
        check_bounds(mode, "mode", {"choices": MODES})
    except ConfigError as exc:
        raise ConfigError(f"{shown}: {exc}") from None
    schema = MODE_SCHEMAS[mode]
    # A key of another mode is refused naming the mode, before the generic unknown-key refusal.
    refuse_option_keys(doc, mode, MODE_SCHEMAS, "mode", f"{shown}: ")
    if mode == SENSITIVITY_MODE:
        block = doc.get("sensitivity")
        method = block.get("method") if isinstance(block, dict) else None
        if method in SENSITIVITY_SCHEMAS:
            schema = SENSITIVITY_SCHEMAS[method]
            refuse_option_keys(block, method, SENSITIVITY_OPTIONS, "method", f"{shown}: ", "sensitivity.")
    return typed(doc, schema, shown)


__all__ = [
    "DESIGN_MODES",
    "GRID_MODES",
    "METHODS",
    "MODES",
    "MODE_SCHEMAS",
    "OUTPUTS",
    "EXTRA_FIGURES",
    "SENSITIVITY_MODE",
    "StudyFile",
    "JobResources",
    "GridStudy",
    "DesignStudy",
    "SensitivityStudy",
    "SobolStudy",
    "MorrisStudy",
    "default_mode",
    "read",
]
