"""Figures of a lap of a track (issue 24), a panel per run of scenario lap, from its timeseries.

A study of scenario ``lap`` asks for them beside its own figure (``extra_figures:``; rule
``study_extra_figure``, pipelines/reporting/event_figures.py), ``report/figures/study_<study>.<kind>.png``:

* ``lap_track`` (:func:`track_speed_figure`): the course seen from above, the flying lap's driven speed
  as the colour, on one colour scale for every run;
* ``lap_speed`` (:func:`speed_distance_figure`): speed against distance on the flying lap, the driven
  speed beside the profile the driver followed and the profile's grip limit, the course's height below;
* ``lap_gg`` (:func:`gg_figure`): the flying lap's longitudinal against lateral acceleration (the g-g
  diagram; the longitudinal the tyres' grip gives, drag and the grade's pull taken out) inside the
  friction ellipse of the surface's peak, mu g in every direction (the Magic Formula's D, the same along
  and across the tyre), and the one the profile planned with (cycle.grip_share of it). The full model's
  tyres carry no lateral force, so where the driver brakes or drives into a turn later than the profile
  planned the lap leaves the ellipse: each panel's title gives the share of its steps outside it.

The laps a 4 h endurance run completes against a study's axis are that study's own figure
(``figure_columns: [laps_completed, ...]``, rule ``study_report``).

Every figure goes through pipelines.reporting.figures.save: deterministic bytes, and its plotted lines
in ``figures/data/<name>.csv`` (the course's outline and the start line of ``lap_track``: the speeds
it colours by are ``lap_speed``'s).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from pipelines.reporting.figures import STYLE, Render, save

# The timeseries columns of a drive round a track (model/analytics.py, lap_columns).
LAP_COLUMNS = ("speed_limit_kmh", "speed_profile_kmh", "lateral_accel_mps2")
KINDS = ("lap_track", "lap_speed", "lap_gg")


def flying(ts: pd.DataFrame, length_m: float) -> pd.DataFrame:
    """The rows of the flying lap: the vehicle between one and two lap lengths."""
    d = ts["distance_km"].to_numpy() * 1000.0
    return ts[(d >= length_m) & (d <= 2.0 * length_m)]


def lap_distance_m(rows: pd.DataFrame, length_m: float) -> np.ndarray:
    """Distance from the start line within its lap (m)."""
    return np.mod(rows["distance_km"].to_numpy() * 1000.0, length_m)


def accelerations(rows: pd.DataFrame, tr, c) -> tuple[np.ndarray, np.ndarray]:
    """(longitudinal, lateral) accelerations (m/s2) the tyres' grip gives the rows of config c's run.

    Longitudinal: dv/dt by central differences, plus the drag and the grade's pull over the mass
    (model/vehicle.py), which act on the vehicle without using the grip (the rolling resistance is the
    tyres' own loss, not grip: left out). Lateral: v^2 kappa, signed by the turn (left positive).
    """
    from model import vehicle

    vp = vehicle.params(c.vehicle, c.surface, c.battery)
    t = rows["time_s"].to_numpy()
    v = rows["velocity_kmh"].to_numpy() / 3.6
    s = lap_distance_m(rows, tr.length_m)
    grade = np.interp(s, tr.distance_m, tr.grade_rad)
    road = np.array(
        [vehicle.aero_force(float(u), vp) + vehicle.grade_force(float(g), vp) for u, g in zip(v, grade, strict=True)]
    )
    sign = np.sign(np.interp(s, tr.distance_m, tr.curvature_per_m))
    return np.gradient(v, t) + road / vp.mass_kg, sign * rows["lateral_accel_mps2"].to_numpy()


def lap_time_s(ts: pd.DataFrame, length_m: float) -> float:
    """The flying lap's time, as the run's summary has it (model.events.lap_figures)."""
    from model.events import lap_figures

    return float(lap_figures(ts, length_m)["lap_time_s"])


def check_lap_runs(runs: dict[str, tuple[pd.DataFrame, Any]]) -> None:
    """Every run is a drive round a track with the lap columns; ValueError names the first that is not (a run
    too short for its flying lap is drawn as an empty panel that says so: panel_title)."""
    for label, (ts, c) in runs.items():
        missing = [k for k in LAP_COLUMNS if k not in ts.columns]
        if missing or getattr(c.cycle, "source", None) != "track":
            raise ValueError(
                f"point {label}: its timeseries has no {missing[0] if missing else 'track'} column (cycle.source="
                f"{getattr(c.cycle, 'source', None)!r}); the lap figures draw runs round a track, expected a "
                "study of scenario lap"
            )


def _tracks(runs: dict[str, tuple[pd.DataFrame, Any]]) -> dict[str, Any]:
    from model import track

    return {label: track.load(c.cycle.track) for label, (_, c) in runs.items()}


def panel_title(label: str, ts: pd.DataFrame, length_m: float) -> str:
    """The panel's title: the flying lap's time, or why there is none (a run shorter than its two laps, as a
    short sim.duration_s gives: its panel stays empty rather than the figure failing)."""
    if flying(ts, length_m).empty:
        driven = float(ts["distance_km"].max()) * 1000.0 if len(ts) else 0.0
        return f"{label}: no flying lap (drove {driven:.0f} m of the {2.0 * length_m:.0f} m it needs)"
    return f"{label}: flying lap {lap_time_s(ts, length_m):.1f} s"


def track_speed_figure(runs: dict[str, tuple[pd.DataFrame, Any]], title: str, path: str, render: Render) -> None:
    """The course from above, a panel per run (label -> (timeseries, config)), coloured by the driven speed."""
    import matplotlib.pyplot as plt
    from matplotlib.colors import Normalize

    check_lap_runs(runs)
    tracks = _tracks(runs)
    laps = {label: flying(ts, tracks[label].length_m) for label, (ts, _) in runs.items()}
    speeds = np.concatenate([r["velocity_kmh"].to_numpy() for r in laps.values()])
    norm = Normalize(vmin=float(np.floor(speeds.min())), vmax=float(np.ceil(speeds.max()))) if speeds.size else None
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(
            1, len(runs), figsize=(3.3 * len(runs) + 1.4, 5.6), layout="constrained", squeeze=False
        )
        for ax, (label, rows) in zip(axes[0], laps.items(), strict=True):
            tr = tracks[label]
            ts = runs[label][0]
            s = lap_distance_m(rows, tr.length_m)
            x, y = np.interp(s, tr.distance_m, tr.x_m), np.interp(s, tr.distance_m, tr.y_m)
            ax.plot(tr.x_m, tr.y_m, color="0.85", lw=7, zorder=0, label="course")
            dots = ax.scatter(x, y, c=rows["velocity_kmh"], s=5, cmap="viridis", norm=norm, zorder=1)
            ax.plot(tr.x_m[:1], tr.y_m[:1], "k>", ms=8, ls="none", label="start line")
            ax.set_aspect("equal")
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
            ax.set_title(panel_title(label, ts, tr.length_m), fontsize=9)
        axes[0][0].legend(loc="best", fontsize=7)
        fig.colorbar(dots, ax=list(axes[0]), label="driven speed on the flying lap (km/h)", shrink=0.85)
        fig.suptitle(f"{title}: the course coloured by speed", fontsize=10)
        save(fig, path, render)


def speed_distance_figure(runs: dict[str, tuple[pd.DataFrame, Any]], title: str, path: str, render: Render) -> None:
    """Speed against distance on the flying lap, a panel per run: grip limit, profile, driven; the height below."""
    import matplotlib.pyplot as plt

    check_lap_runs(runs)
    tracks = _tracks(runs)
    n = len(runs)
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(
            n + 1,
            1,
            figsize=(9.0, 2.5 * n + 1.6),
            sharex=True,
            layout="constrained",
            gridspec_kw={"height_ratios": [3] * n + [1.2]},
        )
        top = 0.0
        for ax, (label, (ts, _)) in zip(axes[:-1], runs.items(), strict=True):
            tr = tracks[label]
            rows = flying(ts, tr.length_m)
            s = lap_distance_m(rows, tr.length_m)
            order = np.argsort(s, kind="stable")  # the last row, at two lap lengths, is the start line again
            s, rows = s[order], rows.iloc[order]
            ax.plot(s, rows["speed_limit_kmh"], color="0.6", lw=1.0, label="grip limit of the curvature")
            ax.plot(s, rows["speed_profile_kmh"], color="C1", lw=1.3, label="profile (the driver's target)")
            ax.plot(s, rows["velocity_kmh"], color="C0", lw=1.0, ls="--", label="driven (full model)")
            ax.set_ylabel("speed (km/h)")
            ax.set_title(panel_title(label, ts, tr.length_m), fontsize=9)
            if len(rows):
                top = max(top, float(rows["speed_limit_kmh"].max()), float(rows["velocity_kmh"].max()))
        for ax in axes[:-1]:
            ax.set_ylim(0.0, 1.1 * top if top > 0 else 1.0)
        axes[0].legend(loc="lower right", ncol=3, fontsize=7)
        tr = next(iter(tracks.values()))
        axes[-1].plot(tr.distance_m, tr.z_m - tr.z_m.min(), color="C2", lw=1.0, label="course height")
        axes[-1].set_ylabel("height (m)")
        axes[-1].set_xlabel("distance from the start line (m)")
        axes[-1].set_xlim(0.0, tr.length_m)
        fig.suptitle(f"{title}: speed against distance", fontsize=10)
        save(fig, path, render)


def gg_figure(runs: dict[str, tuple[pd.DataFrame, Any]], title: str, path: str, render: Render) -> None:
    """The g-g diagram of the flying lap, a panel per run, inside the friction ellipse of its surface."""
    import matplotlib.pyplot as plt

    check_lap_runs(runs)
    tracks = _tracks(runs)
    a = np.linspace(0.0, 2.0 * np.pi, 361)
    reach = max(c.surface.d * c.vehicle.gravity_m_s2 for _, c in runs.values())
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(
            1, len(runs), figsize=(4.0 * len(runs), 5.3), layout="constrained", squeeze=False, sharey=True
        )
        for ax, (label, (ts, c)) in zip(axes[0], runs.items(), strict=True):
            rows = flying(ts, tracks[label].length_m)
            along, across = accelerations(rows, tracks[label], c) if len(rows) > 1 else (np.zeros(0), np.zeros(0))
            mu, g = c.surface.d, c.vehicle.gravity_m_s2
            planned = mu * c.cycle.grip_share
            outside = float(np.mean(np.hypot(along, across) > mu * g)) if len(along) else float("nan")
            ax.plot(mu * g * np.cos(a), mu * g * np.sin(a), color="k", lw=1.0, label="friction ellipse, mu g")
            ax.plot(
                planned * g * np.cos(a),
                planned * g * np.sin(a),
                color="0.5",
                lw=0.8,
                ls=":",
                label="planned, grip_share mu g",
            )
            ax.plot(across, along, ".", ms=2, color="C0", label="flying lap (full model)")
            ax.set_aspect("equal")
            ax.set_xlim(-1.1 * reach, 1.1 * reach)
            ax.set_ylim(-1.1 * reach, 1.1 * reach)
            ax.set_xlabel("lateral acceleration (m/s2, left positive)")
            share = f"{100.0 * outside:.1f} % of the steps outside mu g" if len(along) else "no flying lap"
            ax.set_title(f"{label}: mu = {mu:g}\n{share}", fontsize=9)
        axes[0][0].set_ylabel("longitudinal acceleration, grip's share (m/s2)")
        handles, labels = axes[0][0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="outside lower center", ncol=3, fontsize=8, markerscale=4)
        fig.suptitle(f"{title}: the g-g diagram", fontsize=10)
        save(fig, path, render)


FIGURES = {"lap_track": track_speed_figure, "lap_speed": speed_distance_figure, "lap_gg": gg_figure}


def lap_figure(kind: str, runs: dict[str, tuple[pd.DataFrame, Any]], title: str, path: str, render: Render) -> None:
    """The figure `kind` (one of KINDS) of the runs (label -> (timeseries, config))."""
    FIGURES[kind](runs, title, path, render)


__all__ = [
    "FIGURES",
    "KINDS",
    "LAP_COLUMNS",
    "accelerations",
    "check_lap_runs",
    "flying",
    "gg_figure",
    "lap_distance_m",
    "lap_figure",
    "lap_time_s",
    "panel_title",
    "speed_distance_figure",
    "track_speed_figure",
]
