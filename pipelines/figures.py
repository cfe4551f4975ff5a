"""Figures: the paper's scopes from the reference run, and one figure per study.

Every figure is byte-identical run after run: the Agg renderer, matplotlib's
bundled fonts, no timestamp or version in the file's metadata (PNG, SVG or
PDF), a fixed SVG hash salt and a fixed SOURCE_DATE_EPOCH. Beside each figure
goes the data it plots (``figures/data/<name>.csv``), so the reproducibility
check can say which series moved and by how much, and can still check a
figure on its data where other library versions change its pixels.
"""

import math
import os
from dataclasses import dataclass
from typing import Any, Dict, List, Optional

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from model.cycle import DriveCycle  # noqa: E402
from model.io import atomic_path, write_csv  # noqa: E402
from pipelines.plan import figure_data_path  # noqa: E402
from pipelines.studies import format_value  # noqa: E402

STYLE = {
    "figure.figsize": (8.0, 3.6),
    "figure.dpi": 110,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.titlesize": 10,
    "axes.labelsize": 9,
    "xtick.labelsize": 8,
    "ytick.labelsize": 8,
    "legend.fontsize": 8,
    "legend.frameon": False,
    "lines.linewidth": 1.2,
    "axes.formatter.useoffset": False,   # 21.75, not "+2.174e1" and 0.01
}
REF_COLOR, OURS_COLOR, PAPER_COLOR = "0.55", "tab:blue", "black"
MAX_LINES = 12   # a study figure draws a line per value of its other axes up to this many


# Per format, the metadata keys that would carry a date or a version.
NO_STAMPS = {
    "png": {"Software": None},
    "svg": {"Date": None, "Creator": None},
    "pdf": {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None},
}


@dataclass(frozen=True)
class Render:
    """How figures are written (conf/report.yaml, key ``render``)."""

    svg_hashsalt: str
    source_date_epoch: int
    data_max_points: int      # per plotted series in figures/data/*.csv; longer series are decimated

    @classmethod
    def from_conf(cls, conf: Dict[str, Any]) -> "Render":
        r = conf["render"]
        return cls(str(r["svg_hashsalt"]), int(r["source_date_epoch"]), int(r["figure_data_max_points"]))


def _decimated(n: int, max_points: int) -> np.ndarray:
    """Every k-th sample and the last one: at most about max_points of n."""
    step = max(1, math.ceil(n / max_points))
    return np.unique(np.r_[np.arange(0, n, step), n - 1]) if n else np.arange(0)


def figure_data(fig, max_points: int) -> pd.DataFrame:
    """The plotted lines of a figure, read back from its artists: one row per (panel, series, point).

    Reading the artists, not the frames that fed them, records what was drawn
    (after any unit conversion or selection) with no second code path to keep in step.
    """
    rows = []
    for panel, ax in enumerate(fig.axes):
        title = (ax.get_ylabel() or ax.get_title()).replace("\n", " ")
        for k, line in enumerate(ax.get_lines()):
            label = line.get_label()
            series = label if not label.startswith("_") else f"line {k}"
            x = np.asarray(line.get_xdata(), dtype=float)
            y = np.asarray(line.get_ydata(), dtype=float)
            for i in _decimated(len(x), max_points):
                rows.append((panel, title, series, int(i), x[i], y[i]))
    return pd.DataFrame(rows, columns=["panel", "panel_title", "series", "point", "x", "y"])


def save(fig, path: str, render: Render) -> None:
    """The figure in the format its extension names, and its plotted data beside it."""
    fmt = os.path.splitext(path)[1].lstrip(".").lower()
    fig.tight_layout()
    data = figure_data(fig, render.data_max_points)
    # PDF's and PS's own dates fall back to this when the metadata does not drop them.
    os.environ["SOURCE_DATE_EPOCH"] = str(render.source_date_epoch)
    with matplotlib.rc_context({"svg.hashsalt": render.svg_hashsalt}), atomic_path(path) as tmp:
        fig.savefig(tmp, format=fmt, metadata=NO_STAMPS.get(fmt))
    write_csv(data, figure_data_path(path))
    plt.close(fig)


def _time_axis(ax, df: pd.DataFrame) -> None:
    ax.set_xlabel("time (s)")
    ax.set_xlim(df["time_s"].iloc[0], df["time_s"].iloc[-1])


def _trace(df: pd.DataFrame, column: str, ylabel: str, title: str, color: str = OURS_COLOR):
    fig, ax = plt.subplots()
    ax.plot(df["time_s"], df[column], color=color)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    _time_axis(ax, df)
    return fig, ax


# --------------------------------------------------------------------------
# scopes of the reference run


def scope_figures(df: pd.DataFrame, cycle: DriveCycle, paths: Dict[str, str], render: Render) -> None:
    """Fig. 1 to 7, the current scope and the per-module view; paths: figure name -> file."""
    with plt.rc_context(STYLE):
        one = pd.DataFrame({"time_s": cycle.time_s, "speed_kmh": cycle.speed_mps * 3.6})
        fig, ax = _trace(one, "speed_kmh", "speed (km/h)", "")
        ax.fill_between(one["time_s"], one["speed_kmh"], color=OURS_COLOR, alpha=0.12)
        ax.set_title(f"Drive cycle {cycle.name}: {cycle.duration_s:.0f} s, mean {cycle.mean_speed_kmh:.1f} km/h, "
                     f"peak {cycle.peak_speed_kmh:.1f} km/h, {cycle.distance_m / 1000:.2f} km")
        ax.set_ylim(bottom=0)
        save(fig, paths["fig1_cycle"], render)

        fig, (ax, ax_err) = plt.subplots(2, 1, sharex=True, figsize=(8.0, 4.6), height_ratios=(3, 1))
        ax.plot(df["time_s"], df["speed_ref_kmh"], color=REF_COLOR, lw=2.2, label="reference")
        ax.plot(df["time_s"], df["velocity_kmh"], color=OURS_COLOR, label="vehicle")
        ax.set_ylabel("speed (km/h)")
        ax.legend(loc="upper right")
        err = df["speed_ref_kmh"] - df["velocity_kmh"]
        ax.set_title(f"Velocity tracking: max error {err.abs().max():.2f} km/h, "
                     f"rms {math.sqrt((err ** 2).mean()):.3f} km/h")
        ax_err.plot(df["time_s"], err, color="tab:red", lw=0.9)
        ax_err.set_ylabel("ref - actual\n(km/h)")
        _time_axis(ax_err, df)
        save(fig, paths["fig2_velocity"], render)

        fig, ax = _trace(df, "soc", "SOC (-)", "State of charge and distance")
        ax2 = ax.twinx()
        ax2.plot(df["time_s"], df["distance_km"], color="tab:orange")
        ax2.set_ylabel("distance (km)", color="tab:orange")
        ax2.grid(False)
        ax2.spines["right"].set_visible(True)
        ax.set_ylabel("SOC (-)", color=OURS_COLOR)
        save(fig, paths["fig3_soc_distance"], render)

        fig, (a1, a2) = plt.subplots(2, 1, sharex=True, figsize=(8.0, 4.6))
        a1.plot(df["time_s"], df["soc_range_km"], color=OURS_COLOR)
        a1.set_ylabel("linear (km)")
        a1.set_title("Range estimators: linear R_full x SOC (Eq. 15) and energy-based (Eq. 17)")
        a2.plot(df["time_s"], df["range_energy_km"], color="tab:green")
        a2.set_ylabel("energy-based (km)")
        _time_axis(a2, df)
        save(fig, paths["fig4_range"], render)

        fig, _ = _trace(df, "voltage_v", "pack voltage (V)", "Pack terminal voltage")
        save(fig, paths["fig5_voltage"], render)
        fig, ax = _trace(df, "motor_torque_nm", "torque (N m)", "Motor torque")
        ax.axhline(0, color="0.3", lw=0.6)
        save(fig, paths["fig6_torque"], render)
        fig, _ = _trace(df, "energy_kwh", "energy (kWh)", "Cumulative energy drawn from the pack")
        save(fig, paths["fig7_energy"], render)
        fig, ax = _trace(df, "current_a", "pack current (A)", "Pack current (positive = discharge)")
        ax.axhline(0, color="0.3", lw=0.6)
        save(fig, paths["current"], render)

        modules = sorted({int(c.split("_")[1]) for c in df.columns if c.startswith("module_") and c.endswith("_soc")})
        fig, (a1, a2) = plt.subplots(2, 1, sharex=True, figsize=(8.0, 4.6))
        for m in modules:
            a1.plot(df["time_s"], df[f"module_{m}_soc"], label=f"module {m}")
            a2.plot(df["time_s"], df[f"module_{m}_voltage_v"], label=f"module {m}")
        a1.set_ylabel("module SOC (-)")
        a1.set_title(f"Per-module SOC and voltage ({len(modules)} modules in series)")
        a1.legend(ncol=len(modules), loc="upper right")
        a2.set_ylabel("module voltage (V)")
        _time_axis(a2, df)
        save(fig, paths["modules"], render)


# --------------------------------------------------------------------------
# one figure per study


def paper_marks(published: Dict[str, Any], study: str, axis: Optional[str]) -> Dict[str, List[tuple]]:
    """column -> [(axis value, paper value)] of the published numbers that belong to this study."""
    marks: Dict[str, List[tuple]] = {}
    for table in published.get("tables", {}).values():
        if table["study"] != study or table["axis"] != axis:
            continue
        for i, col in enumerate(table["columns"]):
            if col.get("relative_to_base"):
                continue  # the paper's value is a ratio, ours is in kWh
            marks.setdefault(col["column"], []).extend((x, row[i]) for x, row in table["rows"].items())
    for h in published.get("headline", []):
        if h["study"] == study and axis is None:
            marks.setdefault(h["column"], []).append((None, h["paper"]))
    return marks


def _no_magnified_noise(ax, y: np.ndarray) -> None:
    """Autoscale would blow a change of 1e-4 up to the full height; show such a column as flat."""
    y = y[np.isfinite(y)]
    if len(y) == 0:
        return
    scale = max(float(np.abs(y).max()), 1.0)
    if float(y.max() - y.min()) < 1e-3 * scale:
        mid = 0.5 * float(y.max() + y.min())
        ax.set_ylim(mid - 0.05 * scale, mid + 0.05 * scale)


def ratio_figure(row: pd.Series, marks: Dict[str, List[tuple]], labels: Dict[str, str], description: str,
                 path: str, render: Render) -> None:
    """A study of one point: each published number it has, as ours / paper (1 = the paper's value)."""
    items = [(labels.get(c, c), float(row[c]), v) for c, pts in marks.items() for _, v in pts if c in row.index]
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(8.0, 0.45 * len(items) + 1.2))
        ys = np.arange(len(items))[::-1]
        ratios = [ours / paper for _, ours, paper in items]
        ax.axvline(1.0, color=PAPER_COLOR, lw=1.0)
        ax.hlines(ys, 1.0, ratios, color=OURS_COLOR, lw=2.0)
        ax.plot(ratios, ys, "o", color=OURS_COLOR)
        ax.set_yticks(ys, [f"{name}  (ours {ours:.5g}, paper {paper:g})" for name, ours, paper in items])
        ax.set_xlabel("ours / paper")
        ax.grid(axis="y", visible=False)
        ax.set_title(description)
        save(fig, path, render)


def study_figure(df: pd.DataFrame, axes: List[str], columns: List[str], labels: Dict[str, str],
                 published: Dict[str, Any], study: str, description: str, path: str, render: Render) -> None:
    """A panel per column against the first axis, a line per value of the other axes, paper values as crosses."""
    axis = axes[0] if axes else None
    marks = paper_marks(published, study, axis)
    if axis is None:
        ratio_figure(df.iloc[0], marks, labels, description, path, render)
        return
    wanted = list(dict.fromkeys([*columns, *marks]))
    panels = [c for c in wanted if c in df.columns and pd.to_numeric(df[c], errors="coerce").notna().any()]
    ncols = 3
    nrows = max(1, math.ceil(len(panels) / ncols))
    with plt.rc_context(STYLE):
        fig, grid = plt.subplots(nrows, ncols, figsize=(10.0, 2.7 * nrows + 0.5), squeeze=False)
        if pd.api.types.is_numeric_dtype(df[axis]):
            xs, ticks = df[axis].to_numpy(dtype=float), None
        else:
            cats = list(dict.fromkeys(df[axis]))
            xs, ticks = np.array([cats.index(v) for v in df[axis]], dtype=float), cats
        groups = df.groupby(axes[1:], sort=False).indices if len(axes) > 1 else {None: np.arange(len(df))}
        style = "o-"
        if len(groups) > MAX_LINES:   # a sampled design (pipelines/designs.py): a cloud of points, not lines
            groups, style = {None: np.argsort(xs, kind="stable")}, "o"
        for i, (ax, col) in enumerate(zip(grid.flat, panels)):
            y = pd.to_numeric(df[col], errors="coerce").to_numpy(dtype=float)
            for key, idx in groups.items():
                label = "ours" if key is None else ", ".join(f"{k}={v}" for k, v in zip(axes[1:], np.atleast_1d(key)))
                ax.plot(xs[idx], y[idx], style, ms=4, label=label)
            if col in marks:
                ax.plot([float(x) for x, _ in marks[col]], [v for _, v in marks[col]], "x", color=PAPER_COLOR,
                        ms=7, mew=1.6, label="paper")
            ax.set_title(labels.get(col, col))
            _no_magnified_noise(ax, y)
            ax.set_xlabel(axis)
            if ticks is not None:
                ax.set_xticks(range(len(ticks)), ticks)
            elif len(set(xs)) <= 12:
                ax.set_xticks(sorted(set(xs)), [format_value(v) for v in sorted(set(df[axis]))])
            if col in marks or (i == 0 and len(groups) > 1):
                ax.legend()
        for ax in list(grid.flat)[len(panels):]:
            ax.set_visible(False)
        fig.suptitle(description, fontsize=11)
        save(fig, path, render)


if __name__ == "__main__":
    from omegaconf import OmegaConf

    from pipelines import joblog
    from pipelines.plan import by_stem
    from pipelines.studies import read_yaml

    sm = globals()["snakemake"]
    joblog.start(sm)
    report_conf = read_yaml(sm.input.report_conf)
    render = Render.from_conf(report_conf)
    if sm.rule == "scope_figures":
        from model import cycle, to_config
        from model.io import read_metadata

        ts = pd.read_parquet(sm.input.timeseries)
        cfg = to_config(OmegaConf.create(read_metadata(sm.input.timeseries)["model.config"]))
        scope_figures(ts, cycle.from_config(cfg.cycle), by_stem(sm.output.figures), render)
    else:
        from pipelines.tables import study_table

        published = read_yaml(sm.input.published)
        summary = pd.read_parquet(sm.input.summary)
        study_figure(summary, sm.params.axes, report_conf["study_figure"]["columns"], report_conf["labels"],
                     published, sm.wildcards.study, sm.params.description, sm.output.figure, render)
        study_table(summary, sm.params.axes, report_conf["study_table"]["columns"], sm.output.csv, sm.output.md)
