"""Schemas of the pipeline's own files of conf/: published, report, repro and sweep (YAML files).

The same mechanism as the model's groups (model/schema.py): a dataclass per
file, its fields' types and bounds in the schema, the values in the YAML,
read by :func:`model.schema.load_yaml`. Plan.load (pipelines/planning/plan.py) loads
all four when the Snakefile is parsed, so a typo'd key or a value of the
wrong type stops the workflow before any job runs, naming the file, the key,
the value and what was expected. Rule scripts read the same files through
the same loaders (``load_published`` and ``load_report`` give plain dicts,
as the file is written: an optional key the file leaves out is absent).

Every value these files give is required (no default here); a field keeps a
default only where leaving it out has a meaning of its own (``reason`` and
``note`` of a compared number: none; ``baseline_studies``: every study;
``skip``: no file).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any

from model.schema import ConfigError, load_yaml, plain, required, schema_field

KINDS = ("analytic", "simulated")


# --------------------------------------------------------------------------
# conf/published.yaml: the paper's numbers


@dataclass
class Tolerances:
    analytic: float = required("relative tolerance of closed-form figures", ge=0)
    simulated: float = required("relative tolerance of figures from a simulated run", ge=0)


@dataclass
class Compared:
    """What a compared number may say about its verdict (both for headline numbers and table columns)."""

    tolerance_abs: float | None = schema_field(None, "absolute tolerance, instead of the kind's relative one", ge=0)
    tolerance_rel: float | None = schema_field(None, "relative tolerance, instead of the kind's", ge=0)
    reason: str | None = schema_field(None, "printed when the number differs: why")
    note: str | None = schema_field(None, "printed always")


@dataclass
class Headline(Compared):
    label: str = required("the quantity and where the paper gives it")
    paper: float = required("the paper's value")
    unit: str = required("its unit ('-' for none)")
    study: str = required("the study (conf/study/) whose summary holds ours")
    column: str = required("the column of results/<study>/summary.parquet")
    kind: str = required("analytic | simulated: which tolerance_rel applies", choices=KINDS)


@dataclass
class TableColumn(Compared):
    column: str = required("the column of the study's summary")
    label: str = required("the column's title in the table")
    kind: str = required("analytic | simulated", choices=KINDS)
    unit: str | None = schema_field(None, "its unit, in the comparison")
    relative_to_base: bool | None = schema_field(None, "ours as value / value at the base configuration - 1")


@dataclass
class PaperTable:
    title: str = required("the table's caption")
    study: str = required("the study (conf/study/) behind it")
    axis: str = required("the study's axis its rows are at")
    axis_label: str = required("the title of the axis column")
    columns: list[TableColumn] = required("the compared columns, in the paper's order")
    rows: dict[Any, list[Any]] = required("axis value: the paper's values in the order of columns")
    notes: list[str] = schema_field([], "paragraphs under the table in the report: why its numbers are what they are")


@dataclass
class ParameterRow:
    parameter: str = required("the parameter's name in the paper")
    paper: Any = required("the paper's value (a number or text)")
    unit: str = required("its unit")
    ours: str | None = required("a config key or a summary column of the reference run; null: not modelled")
    symbol: str | None = schema_field(None, "its symbol (Table 2)")
    base: Any = schema_field(None, "the base model's value (Table 3)")


@dataclass
class ParameterTable:
    title: str = required("the table's caption")
    rows: list[ParameterRow] = required("one per parameter")


@dataclass
class Published:
    tolerance_rel: Tolerances = required("relative tolerance per kind of number")
    headline: list[Headline] = required("the headline numbers")
    tables: dict[str, PaperTable] = required("Tables 4 to 6: the paper's parametric tables")
    table2: ParameterTable = required("Table 2, cell parameters")
    table3: ParameterTable = required("Table 3, vehicle and battery parameters")


# --------------------------------------------------------------------------
# conf/report.yaml: what the report shows


@dataclass
class StudyFigure:
    columns: list[str] = required("summary columns drawn against each study's axis")
    widen_max: float = required("how far a paper value may widen a panel (times our values' range)", ge=1)


@dataclass
class StudyTable:
    columns: list[str] = required("summary columns of the per-study tables, after the axes")


@dataclass
class RenderSettings:
    svg_hashsalt: str = required("salt of SVG element ids (fixed: the same data, the same bytes)")
    source_date_epoch: int = required("the date written into PDFs", ge=0)
    figure_data_max_points: int = required("points per series in figures/data/*.csv", ge=2)


@dataclass
class TyreFigure:
    caption: str = required("the caption of the force-slip figure of every surface")
    slip_max: float = required("the slip ratio axis runs from 0 to this", gt=0, le=1)
    points: int = required("points of each curve", ge=10)


@dataclass
class SensitivitySettings:
    conf_fraction_max: float = required(
        "an index counts as resolved when its 95 % interval half-width is at most this share of it",
        gt=0,
        le=1,
        why="an interval as wide as its index says nothing of it",
    )
    negligible_fraction: float = required(
        "... or when index and interval together stay below this share of the output's largest index",
        ge=0,
        lt=1,
    )


@dataclass
class ReportSettings:
    reference_study: str = required("the study of one point whose timeseries draw Fig. 1 to 7")
    study_figure: StudyFigure = required("the figure of each study")
    labels: dict[str, str] = required("axis titles of summary columns")
    study_table: StudyTable = required("the table of each study")
    figures: dict[str, str] = required("the caption of each scope figure")
    render: RenderSettings = required("how figures are written")
    tyre_figure: TyreFigure = required("the tyre force against slip on every surface of conf/surface/")
    extra_figures: dict[str, str] = required(
        "the caption of each figure a study file may ask for (extra_figures: runs, motor_map, pack, soc_error, lap_*)"
    )
    sensitivity: SensitivitySettings = required("when a sensitivity study's indices count as resolved")
    rule_figures: dict[str, dict[str, str]] = schema_field(
        {},
        "figures a rule of their own draws for a study, {study: {kind: caption}}: "
        "report/figures/study_<study>.<kind>.png, shown in the study's section when it is reported",
    )


# --------------------------------------------------------------------------
# conf/repro.yaml: the reproducibility check


@dataclass
class Tolerance:
    rel: float = required("relative part", ge=0)
    abs: float = required("absolute part", ge=0)


@dataclass
class ReproTolerances:
    figure_data: Tolerance = required("the plotted series, figures/data/*.csv")
    table_cells: Tolerance = required("numbers as printed in tables/*.csv")


@dataclass
class ReproSettings:
    baseline: str = required("the committed report folder, the reference")
    build: str = required("scratch folder of the clean rebuild")
    diff: str = required("where a failed check writes its summary and difference images")
    tolerance: ReproTolerances = required("how much data may move in another environment")
    max_listed: int = required("moved cells or series listed per file", ge=1)
    skip: list[str] = schema_field([], "files of report/ that differ by design")
    baseline_studies: list[str] | None = schema_field(
        None, "the studies (and decisions, conf/decision/) the baseline covers (null: every study)"
    )
    numpy_disabled_simd: list[str] = schema_field(
        [], "numpy's SIMD dispatch targets every job runs without (pipelines/core/numerics.py)"
    )


# --------------------------------------------------------------------------
# conf/sweep.yaml: how points are batched


@dataclass
class JobSettings:
    """What a job asks a cluster for (the rules' resources: runtime in minutes, mem_mb), sized from measured jobs."""

    startup_s: float = required("a batch job's time before its first point on a cluster node (s)", gt=0)
    runtime_factor: float = required("the wall time asked, as a multiple of the job's estimated time", ge=1)
    min_runtime_min: int = required("the least wall time a batch job asks for (minutes)", ge=1)
    batch_mem_mb: int = required("a batch job's memory before the rows its runs record (MB)", gt=0)
    mem_mb_per_krow: float = required("a batch job's memory per 1000 rows a run records (MB)", ge=0)
    cells_mb_per_krow: float = required("with outputs: cells, more memory per 1000 recorded rows (MB)", ge=0)
    rule_runtime_min: int = required("the wall time every other rule's job asks for (minutes)", ge=1)
    rule_mem_mb: int = required("the memory every other rule's job asks for (MB)", gt=0)


@dataclass
class SweepSettings:
    max_points: int = required("the largest study that runs without its own max_points", gt=0)
    target_job_s: float = required("a batch job's intended run time (s)", gt=0)
    share_cores: int = required("the cores a study's batches share: none costs more than the study / share_cores", ge=1)
    min_split_s: float = required("a study's cost below which it is not split for the cores (s)", ge=0)
    point_fixed_s: float = required("a point's fixed CPU time (s)", gt=0)
    cost_per_simulated_s: float = required("a point's CPU time per simulated second", gt=0)
    timeseries_cost_per_row_s: float = required("CPU time per written timeseries row (s)", gt=0)
    scenario_point_s: dict[str, float] = schema_field(
        {}, "a scenario's measured CPU time per point (s), replacing the estimate from its duration", gt=0
    )
    jobs: JobSettings = required("what each job asks a cluster for (profiles/slurm/)")


FILES = {
    "published.yaml": Published,
    "report.yaml": ReportSettings,
    "repro.yaml": ReproSettings,
    "sweep.yaml": SweepSettings,
}


def load(conf_dir: str, name: str) -> Any:
    """conf/<name> as a checked instance of its schema (FILES); ConfigError names the file, key and value."""
    return load_yaml(os.path.join(conf_dir, name), FILES[name])


def load_published(path: str) -> dict[str, Any]:
    """conf/published.yaml as plain data (the rule scripts' form), checked."""
    return plain(load_yaml(path, Published))


def load_report(path: str) -> dict[str, Any]:
    """conf/report.yaml as plain data, checked."""
    return plain(load_yaml(path, ReportSettings))


def check_published(pub: Published, shown: str) -> None:
    """What the schema cannot say: each table row has a paper value per column, and numbers."""
    for name, table in pub.tables.items():
        for x, values in table.rows.items():
            if len(values) != len(table.columns):
                raise ConfigError(
                    f"{shown}: tables.{name}.rows.{x}={list(values)!r}: expected "
                    f"{len(table.columns)} values, one per column of tables.{name}.columns"
                )
            for v in values:
                if isinstance(v, bool) or not isinstance(v, (int, float)):
                    raise ConfigError(
                        f"{shown}: tables.{name}.rows.{x}={list(values)!r}: expected numbers, found {v!r}"
                    )


__all__ = [
    "FILES",
    "Published",
    "ReportSettings",
    "ReproSettings",
    "SweepSettings",
    "check_published",
    "load",
    "load_published",
    "load_report",
]
