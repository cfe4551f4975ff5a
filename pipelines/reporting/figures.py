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
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from model.cycle import DriveCycle  # noqa: E402
from model.io import atomic_path, write_csv  # noqa: E402
from model.units import KMH_PER_MPS  # noqa: E402
from pipelines.core.paths import figure_data_path  # noqa: E402
from pipelines.core.point_ids import format_value, id_texts  # noqa: E402
from pipelines.reporting.layout import StudyLayout, study_layout  # noqa: E402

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
    "axes.formatter.useoffset": False,  # 21.75, not "+2.174e1" and 0.01
}
REF_COLOR, OURS_COLOR, PAPER_COLOR = "0.55", "tab:blue", "black"
MAX_LINES = 12  # a study figure draws a line per value of its other axes up to this many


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
    data_max_points: int  # per plotted series in figures/data/*.csv; longer series are decimated

    @classmethod
    def from_conf(cls, conf: dict[str, Any]) -> "Render":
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
    from matplotlib.collections import QuadMesh

    rows = []
    panels = [ax for ax in fig.axes if not hasattr(ax, "_colorbar")]  # a colour bar repeats its panel
    for panel, ax in enumerate(panels):
        meshes = [c for c in ax.collections if isinstance(c, QuadMesh)]
        if meshes:
            rows += _heatmap_rows(panel, ax, meshes[0])
            continue
        title = (ax.get_ylabel() or ax.get_title()).replace("\n", " ")
        for k, line in enumerate(ax.get_lines()):
            label = line.get_label()
            series = label if not label.startswith("_") else f"line {k}"
            x = np.asarray(line.get_xdata(), dtype=float)
            y = np.asarray(line.get_ydata(), dtype=float)
            for i in _decimated(len(x), max_points):
                rows.append((panel, title, series, int(i), x[i], y[i]))
    return pd.DataFrame(rows, columns=["panel", "panel_title", "series", "point", "x", "y"])


def _tick_values(axis) -> dict[int, Any]:
    """Tick index -> the value its label shows (a number where it reads as one)."""
    out = {}
    for loc, label in zip(axis.get_ticklocs(), axis.get_ticklabels(), strict=True):
        text = label.get_text()
        try:
            out[int(round(loc))] = float(text)
        except ValueError:
            out[int(round(loc))] = text
    return out


def _heatmap_rows(panel: int, ax, mesh) -> list[tuple]:
    """A heat map's cells: a series per row (named by the y axis and its value), x the column's value.

    The cells sit at index positions; their axis values are read back from the tick labels.
    """
    title = ax.get_title().replace("\n", " ")
    ny, nx = (n - 1 for n in mesh.get_coordinates().shape[:2])
    values = np.ma.filled(np.ma.asarray(mesh.get_array(), dtype=float), np.nan).reshape(ny, nx)
    xs, ys = _tick_values(ax.xaxis), _tick_values(ax.yaxis)
    rows = []
    for i in range(ny):
        y = ys.get(i, i)
        series = f"{ax.get_ylabel()}={format_value(y) if isinstance(y, float) else y}"
        for j in range(nx):
            x = xs.get(j, j)
            rows.append((panel, title, series, j, x if isinstance(x, float) else float(j), values[i, j]))
    return rows


def save(fig, path: str, render: Render) -> None:
    """The figure in the format its extension names, and its plotted data beside it."""
    fmt = os.path.splitext(path)[1].lstrip(".").lower()
    if fig.get_layout_engine() is None:  # figures laid out by constrained layout keep it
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


def scope_figures(df: pd.DataFrame, cycle: DriveCycle, paths: dict[str, str], render: Render) -> None:
    """Fig. 1 to 7, the current scope and the per-module view; paths: figure name -> file."""
    with plt.rc_context(STYLE):
        one = pd.DataFrame({"time_s": cycle.time_s, "speed_kmh": cycle.speed_mps * KMH_PER_MPS})
        fig, ax = _trace(one, "speed_kmh", "speed (km/h)", "")
        ax.fill_between(one["time_s"], one["speed_kmh"], color=OURS_COLOR, alpha=0.12)
        ax.set_title(
            f"Drive cycle {cycle.name}: {cycle.duration_s:.0f} s, mean {cycle.mean_speed_kmh:.1f} km/h, "
            f"peak {cycle.peak_speed_kmh:.1f} km/h, {cycle.distance_m / 1000:.2f} km"
        )
        ax.set_ylim(bottom=0)
        save(fig, paths["fig1_cycle"], render)

        fig, (ax, ax_err) = plt.subplots(2, 1, sharex=True, figsize=(8.0, 4.6), height_ratios=(3, 1))
        ax.plot(df["time_s"], df["speed_ref_kmh"], color=REF_COLOR, lw=2.2, label="reference")
        ax.plot(df["time_s"], df["velocity_kmh"], color=OURS_COLOR, label="vehicle")
        ax.set_ylabel("speed (km/h)")
        ax.legend(loc="upper right")
        err = df["speed_ref_kmh"] - df["velocity_kmh"]
        ax.set_title(
            f"Velocity tracking: max error {err.abs().max():.2f} km/h, rms {math.sqrt((err**2).mean()):.3f} km/h"
        )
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


def paper_marks(published: dict[str, Any], study: str, axis: str | None) -> dict[str, list[tuple]]:
    """column -> [(axis value, paper value)] of the published numbers that belong to this study."""
    marks: dict[str, list[tuple]] = {}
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


def ratio_figure(
    row: pd.Series, marks: dict[str, list[tuple]], labels: dict[str, str], description: str, path: str, render: Render
) -> None:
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


def _distinct(df: pd.DataFrame, axes: list[str]) -> dict[str, list[Any]]:
    return {a: list(dict.fromkeys(df[a].tolist())) for a in axes}


def _flat(y: np.ndarray) -> bool:
    scale = max(float(np.abs(y).max()), 1.0)
    return float(y.max() - y.min()) < 1e-3 * scale


def _own_window(y: np.ndarray) -> tuple[float, float]:
    """The y range a panel would give our values alone: 5 % margins; a flat column stays flat.

    (Autoscale would blow a change of 1e-4 up to the full height.)
    """
    lo, hi = float(y.min()), float(y.max())
    if _flat(y):
        scale = max(float(np.abs(y).max()), 1.0)
        mid = 0.5 * (lo + hi)
        return mid - 0.05 * scale, mid + 0.05 * scale
    pad = 0.05 * (hi - lo)
    return lo - pad, hi + pad


def y_limits(ours: np.ndarray, paper: np.ndarray, widen_max: float) -> tuple[tuple[float, float], np.ndarray]:
    """(the panel's y limits, which paper values are off its scale).

    Paper values outside our range widen the panel as long as it stays at most `widen_max`
    times as tall as ours alone (a flat column of ours has nothing to lose and always widens);
    beyond that, the panel keeps our range and those paper values are marked at its edge.
    """
    ours = ours[np.isfinite(ours)]
    paper = np.asarray(paper, dtype=float)
    if len(ours) == 0:
        ours = paper[np.isfinite(paper)] if np.isfinite(paper).any() else np.array([0.0])
    lo, hi = _own_window(ours)
    finite = np.isfinite(paper)
    outside = finite & ((paper < lo) | (paper > hi))
    if not outside.any():
        return (lo, hi), outside
    wlo, whi = min(lo, float(paper[finite].min())), max(hi, float(paper[finite].max()))
    pad = 0.05 * (whi - wlo)
    wlo, whi = min(lo, wlo - pad), max(hi, whi + pad)
    if _flat(ours) or (whi - wlo) <= widen_max * (hi - lo):
        return (wlo, whi), np.zeros_like(outside)
    # headroom for the edge markers and their values on the side(s) they sit
    h = hi - lo
    if (paper[outside] > hi).any():
        hi += 0.22 * h
    if (paper[outside] < lo).any():
        lo -= 0.22 * h
    return (lo, hi), outside


OFF_SCALE = "paper, off scale (value written)"


def _paper_marks(ax, xs: np.ndarray, ys: np.ndarray, limits: tuple[float, float], off: np.ndarray) -> None:
    """The paper's values as crosses; those off the panel's scale as triangles at its edge, value beside."""
    lo, hi = limits
    if (~off).any():
        ax.plot(xs[~off], ys[~off], "x", color=PAPER_COLOR, ms=7, mew=1.6, label="paper", zorder=4)
    if off.any():
        h = hi - lo
        up = ys[off] > hi
        edge = np.where(up, hi - 0.04 * h, lo + 0.04 * h)
        for marker, sel in (("^", up), ("v", ~up)):
            if sel.any():
                ax.plot(xs[off][sel], edge[sel], marker, color=PAPER_COLOR, ms=6, ls="none", label=OFF_SCALE, zorder=4)
        for x, y, e, u in zip(xs[off], ys[off], edge, up, strict=True):
            ax.annotate(
                f"{y:.4g}",
                (x, e),
                xytext=(0, -5 if u else 5),
                textcoords="offset points",
                ha="center",
                va="top" if u else "bottom",
                fontsize=7,
                color=PAPER_COLOR,
            )


def _figure_legend(fig, grid) -> None:
    """One legend for the figure, in a strip of its own below the panels: never over data or ticks."""
    handles: dict[str, Any] = {}
    for ax in grid:
        for h, label in zip(*ax.get_legend_handles_labels(), strict=True):
            handles.setdefault(label, h)
    if handles:
        # as many columns as fit the figure's width (about 0.065 in a character at 8 pt), at most 5
        fits = int(fig.get_figwidth() / (0.065 * max(len(label) for label in handles) + 0.6))
        ncol = max(1, min(len(handles), 5, fits))
        fig.legend(list(handles.values()), list(handles), loc="outside lower center", ncol=ncol, fontsize=8)


def grid_labels(df: pd.DataFrame, key: str) -> list[str]:
    """A grid axis's values in order, each labelled as the study file writes it (its points' ids: 240, where
    the summary holds the 240.0 that ran); a table without point ids: each value's own text."""
    values = sorted(set(df[key]))
    if "point" not in df.columns:
        return [format_value(v) for v in values]
    texts: dict[Any, str] = {}
    for value, point in zip(df[key], df["point"], strict=True):
        texts.setdefault(value, id_texts(point).get(key, format_value(value)))
    return [texts[v] for v in values]


def _grid_ticks(ax, values: list[float], labels: list[str]) -> None:
    """A grid's values as x ticks at their places, the labels turned upright where two neighbours would overlap
    (values spaced unevenly, as 0, 0.0025, 0.005, 0.01, 0.02): judged from the axes' nominal width and the
    labels' lengths at the tick font's size, before any layout, so the same figure always decides the same."""
    ax.set_xticks(values, labels)
    span = values[-1] - values[0] if len(values) > 1 else 0.0
    if span <= 0.0:
        return
    width_pt = ax.get_position().width * ax.figure.get_figwidth() * 72.0
    size_pt = ax.xaxis.get_ticklabels()[0].get_fontsize()
    char_pt = 0.62 * size_pt  # DejaVu Sans's mean digit advance is about 0.64 em; a gap of a few points kept
    crowded = any(
        (b - a) / span * width_pt < char_pt * (len(la) + len(lb)) / 2.0 + 3.0
        for a, b, la, lb in zip(values, values[1:], labels, labels[1:], strict=False)
    )
    if crowded:
        ax.tick_params(axis="x", labelrotation=90)


def _axis_ticks(ax, which: str, values: list[Any]) -> None:
    """Every value of an axis as a tick at its index (heat maps, categorical axes)."""
    labels = [format_value(v.item() if hasattr(v, "item") else v) for v in values]
    rotate = which == "x" and (len(values) > 8 or max(len(t) for t in labels) > 6)
    getattr(ax, f"set_{which}ticks")(range(len(values)), labels, rotation=90 if rotate else 0)


def _heatmap_panel(ax, fig, df: pd.DataFrame, layout: StudyLayout, col: str, label: str) -> None:
    xv, yv = _distinct(df, [layout.x])[layout.x], _distinct(df, [layout.y])[layout.y]
    xv, yv = sorted(xv), sorted(yv)
    grid = np.full((len(yv), len(xv)), np.nan)
    values = pd.to_numeric(df[col], errors="coerce").to_numpy(dtype=float)
    for v, x, y in zip(values, df[layout.x], df[layout.y], strict=True):
        grid[yv.index(y), xv.index(x)] = v
    mesh = ax.pcolormesh(
        np.arange(len(xv) + 1) - 0.5,
        np.arange(len(yv) + 1) - 0.5,
        np.ma.masked_invalid(grid),
        cmap="viridis",
        shading="flat",
    )
    finite = grid[np.isfinite(grid)]
    if len(finite) and _flat(finite):  # a flat quantity is one colour, not noise blown up to the full scale
        lo, hi = _own_window(finite)
        mesh.set_clim(lo, hi)
    cbar = fig.colorbar(mesh, ax=ax)
    cbar.set_label(label, fontsize=8)
    cbar.ax.tick_params(labelsize=7)
    ax.set_title(label)
    ax.set_xlabel(layout.x)
    ax.set_ylabel(layout.y)
    ax.grid(False)
    _axis_ticks(ax, "x", xv)
    _axis_ticks(ax, "y", yv)
    if grid.size <= 48:  # each cell's value, in a colour it can be read on
        lo, hi = mesh.get_clim()
        fmt = cell_format(finite)
        for (i, j), v in np.ndenumerate(grid):
            if np.isfinite(v):
                dark = (v - lo) / (hi - lo) < 0.55 if hi > lo else True
                ax.text(j, i, fmt(v), ha="center", va="center", fontsize=6.5, color="white" if dark else "black")


def cell_format(values: np.ndarray):
    """How a heat map writes its cells: digits enough to tell the study's values apart (a 0.9 K spread at
    293 K reads 293.1 to 294.0, not 293 in every cell), never fewer than three significant ones."""
    spread = float(values.max() - values.min()) if len(values) else 0.0
    if spread <= 0 or not np.isfinite(spread):
        return lambda v: f"{v:.3g}"
    if np.all(values == np.round(values)):
        return lambda v: f"{v:.0f}"
    decimals = min(6, max(0, -math.floor(math.log10(spread / 5.0))))  # a fifth of the spread shows
    return lambda v: f"{v:.{decimals}f}" if abs(v) >= 10.0 ** (2 - decimals) else f"{v:.3g}"


def draw_study_figure(
    df: pd.DataFrame,
    axes: list[str],
    columns: list[str],
    labels: dict[str, str],
    published: dict[str, Any],
    study: str,
    description: str,
    mode: str = "product",
    widen_max: float = 4.0,
):
    """A study's figure (see StudyLayout), not yet saved; the figure is returned."""
    layout = study_layout(_distinct(df, axes), mode)
    marks = paper_marks(published, study, layout.x) if layout.kind == "lines" and layout.x else {}
    wanted = list(dict.fromkeys([*columns, *marks]))
    panels = [c for c in wanted if c in df.columns and pd.to_numeric(df[c], errors="coerce").notna().any()]
    ncols = min(3, max(1, len(panels)))
    nrows = max(1, math.ceil(len(panels) / ncols))
    title = description
    if layout.fixed:
        title += "\n" + ", ".join(f"{a} = {format_value(df[a].iloc[0])}" for a in layout.fixed)
    fig, grid = plt.subplots(
        nrows, ncols, figsize=(max(5.0, 10.0 * ncols / 3), 2.8 * nrows + 0.9), squeeze=False, layout="constrained"
    )
    used = list(grid.flat)[: len(panels)]
    for ax in list(grid.flat)[len(panels) :]:
        ax.remove()
    if layout.kind == "heatmap":
        for ax, col in zip(used, panels, strict=False):
            _heatmap_panel(ax, fig, df, layout, col, labels.get(col, col))
        fig.suptitle(title, fontsize=11)
        return fig
    if layout.x is None:
        xs, ticks = np.zeros(len(df)), ["one point"]
    elif pd.api.types.is_numeric_dtype(df[layout.x]):
        xs, ticks = df[layout.x].to_numpy(dtype=float), None
    else:
        cats = list(dict.fromkeys(df[layout.x]))
        xs, ticks = np.array([cats.index(v) for v in df[layout.x]], dtype=float), cats
    groups = df.groupby(list(layout.groups), sort=False).indices if layout.groups else {None: np.arange(len(df))}
    # a sampled design (pipelines/studies/designs.py), or more lines than a reader can tell apart: a cloud of points
    # A categorical axis (surfaces, motors) as points: a line between them would read as an axis in between.
    style = "o-" if mode in ("product", "zip") and ticks is None else "o"
    if len(groups) > MAX_LINES:
        groups, style = {None: np.arange(len(df))}, "o"
    colors = (
        plt.get_cmap("viridis")(np.linspace(0.0, 0.9, len(groups)))
        if len(groups) > 10
        else [f"C{k}" for k in range(len(groups))]
    )
    for ax, col in zip(used, panels, strict=False):
        y = pd.to_numeric(df[col], errors="coerce").to_numpy(dtype=float)
        for (key, idx), color in zip(groups.items(), colors, strict=True):
            idx = idx[np.argsort(xs[idx], kind="stable")]
            label = (
                "ours"
                if key is None
                else ", ".join(
                    f"{k}={format_value(v.item() if hasattr(v, 'item') else v)}"
                    for k, v in zip(layout.groups, np.atleast_1d(key), strict=True)
                )
            )
            ax.plot(xs[idx], y[idx], style, ms=4, color=color, label=label)
        px = np.array([float(x) for x, _ in marks.get(col, [])])
        py = np.array([float(v) for _, v in marks.get(col, [])])
        limits, off = y_limits(y, py, widen_max)
        ax.set_ylim(*limits)
        if len(px):
            _paper_marks(ax, px, py, limits, off)
        ax.set_title(labels.get(col, col))
        ax.set_xlabel(layout.x or "")
        if ticks is not None:
            _axis_ticks(ax, "x", ticks)
        elif mode in ("product", "zip") and len(set(xs)) <= 12:  # a grid's values; a sample's are not round
            _grid_ticks(ax, sorted(set(xs)), grid_labels(df, layout.x))
    _figure_legend(fig, used)
    fig.suptitle(title, fontsize=11)
    return fig


def study_figure(
    df: pd.DataFrame,
    axes: list[str],
    columns: list[str],
    labels: dict[str, str],
    published: dict[str, Any],
    study: str,
    description: str,
    path: str,
    render: Render,
    mode: str = "product",
    widen_max: float = 4.0,
) -> None:
    """A study's figure (see StudyLayout), with its plotted data beside it."""
    if not axes:
        ratio_figure(df.iloc[0], paper_marks(published, study, None), labels, description, path, render)
        return
    with plt.rc_context(STYLE):
        fig = draw_study_figure(df, axes, columns, labels, published, study, description, mode, widen_max)
        save(fig, path, render)


def run_scope_figures(timeseries_path: str, report_conf_path: str, figure_paths: list[str]) -> None:
    """Rule scope_figures: Fig. 1 to 7 and the two pack views from the reference run's timeseries."""
    from omegaconf import OmegaConf

    from model import cycle, to_config
    from model.io import read_metadata
    from pipelines.core.paths import by_stem
    from pipelines.schemas.settings import load_report

    render = Render.from_conf(load_report(report_conf_path))
    ts = pd.read_parquet(timeseries_path)
    cfg = to_config(OmegaConf.create(read_metadata(timeseries_path)["model.config"]))
    scope_figures(ts, cycle.from_config(cfg.cycle), by_stem(figure_paths), render)


def run_study_report(
    summary_path: str,
    published_path: str,
    report_conf_path: str,
    axes: list[str],
    study: str,
    description: str,
    mode: str,
    figure_path: str,
    csv_path: str,
    md_path: str,
    figure_columns: list[str] | None = None,
    table_columns: list[str] | None = None,
) -> None:
    """Rule study_report: a study's figure (with its data beside it) and its table.

    figure_columns, table_columns: the study's own (its file's keys), else conf/report.yaml's; a column
    the study names itself must be in its summary (conf/report.yaml's are drawn where a study has them).
    """
    from pipelines.reporting.tables import study_table
    from pipelines.schemas.settings import load_published, load_report

    report_conf = load_report(report_conf_path)
    render = Render.from_conf(report_conf)
    published = load_published(published_path)
    summary = pd.read_parquet(summary_path)
    check_study_columns(study, summary, figure_columns=figure_columns, table_columns=table_columns)
    options = report_conf["study_figure"]
    study_figure(
        summary,
        axes,
        list(figure_columns) if figure_columns else options["columns"],
        report_conf["labels"],
        published,
        study,
        description,
        figure_path,
        render,
        mode=mode,
        widen_max=float(options.get("widen_max", 4.0)),
    )
    study_table(
        summary,
        axes,
        list(table_columns) if table_columns else report_conf["study_table"]["columns"],
        csv_path,
        md_path,
    )


def check_study_columns(study: str, summary: pd.DataFrame, **columns: list[str] | None) -> None:
    """The columns a study file names (figure_columns=..., table_columns=...) are its summary's; ValueError if not."""
    for key, names in columns.items():
        missing = [c for c in names or () if c not in summary.columns]
        if missing:
            raise ValueError(
                f"conf/study/{study}.yaml: {key}: {missing} not a column of the study's summary; expected "
                f"some of {sorted(c for c in summary.columns if c != 'point')}"
            )
