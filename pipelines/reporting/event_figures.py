"""Figures of the tyres, the events and the motor map (issue 12), beside the paper's and the studies' own.

* :func:`tyre_curves`: the Magic Formula force of the driven tyres against
  their slip on every surface of ``conf/surface/`` (model/tyre.py's own
  function, no simulation), at the static driven-axle load of the reference
  vehicle, each peak marked. Rule ``tyre_curves``.
* The figures a study file asks for beside its own (``extra_figures:``), from
  its points' timeseries, ``report/figures/study_<study>.<kind>.png``; rule
  ``study_extra_figure``, :func:`run_study_extra_figure`:

  - ``runs`` (:func:`runs_figure`): speed and distance against time, a line
    per point, the scenario's event distances and where each run passes them;
  - ``motor_map`` (:func:`motor_map_figure`): each point's (speed, torque) on
    the efficiency map of its motor and drive, contours of
    tau omega / (tau omega + P_loss) motoring and (|tau omega| - P_loss) /
    |tau omega| generating, inside the torque envelope;
  - ``pack`` (:func:`pack_figure`): the spread of the module SOCs and of
    the cell voltages against time, and the hottest cell with thermal cells
    (the balancing and thermal studies of issue 13);
  - ``soc_error`` (:func:`soc_error_figure`): the worst module's SOC error
    against time, Coulomb counting and the EKF, a colour per point (a scenario
    with the estimator on).
  - ``lap_track``, ``lap_speed``, ``lap_gg``: a lap of a track (issue 24),
    pipelines/reporting/lap_figures.py.

Every figure goes through pipelines.reporting.figures.save: deterministic bytes, and
its plotted lines in ``figures/data/<name>.csv``.
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np
import pandas as pd

from pipelines.reporting import lap_figures
from pipelines.reporting.figures import STYLE, Render, save

# Efficiency contours of the motor map figure.
EFFICIENCY_LEVELS = (0.5, 0.6, 0.7, 0.75, 0.8, 0.85, 0.88, 0.9, 0.92, 0.94, 0.96)
MAP_GRID = (226, 161)  # speeds x torques of the drawn map: 20 rpm, 1 N m


# --------------------------------------------------------------------------
# tyres


def read_surfaces(paths: list[str]) -> dict[str, Any]:
    """Surface files of conf/surface/, each checked by its schema (model.config.SurfaceConfig)."""
    from model.config import SurfaceConfig
    from model.schema import load_yaml

    out = {}
    for path in paths:
        s = load_yaml(path, SurfaceConfig)
        out[os.path.splitext(os.path.basename(path))[0]] = s
    return out


def tyre_params_on(c, surface) -> Any:
    """The Magic Formula contact of config c's vehicle on `surface` (a SurfaceConfig), whatever c's tyre option."""
    from model import tyre

    return tyre.params(c)._replace(model=tyre.MODEL_MAGIC_FORMULA, b=surface.b, c=surface.c, d=surface.d, e=surface.e)


def static_driven_load_n(c) -> float:
    """The normal load on the driven tyres of c's vehicle at rest on the flat (its pack's mass included)."""
    from model import mass, tyre

    return float(
        tyre.driven_load(mass.total_mass_kg(c.vehicle, c.battery), c.vehicle.gravity_m_s2, 0.0, 0.0, tyre.params(c))
    )


def tyre_curve(slip: np.ndarray, load_n: float, p) -> np.ndarray:
    """F_x (N) of model.tyre.magic_formula at each slip ratio."""
    from model import tyre

    return np.array([tyre.magic_formula(float(k), load_n, p) for k in slip])


def tyre_curves(c, surfaces: dict[str, Any], slip_max: float, points: int, path: str, render: Render) -> None:
    """The force-slip figure: a line per surface, its peak (D F_z at the peak slip) marked."""
    import matplotlib.pyplot as plt

    from model import tyre

    load = static_driven_load_n(c)
    slip = np.linspace(0.0, slip_max, points)
    order = sorted(surfaces, key=lambda n: -surfaces[n].d)  # the legend from the grippiest down
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(8.0, 4.4))
        peaks_x, peaks_y = [], []
        seen: dict[tuple, str] = {}
        for k, name in enumerate(order):
            s = surfaces[name]
            p = tyre_params_on(c, s)
            same = seen.setdefault((s.b, s.c, s.d, s.e), name)  # a surface with another's curve: dashed over it
            label = f"{name} (D = {s.d:g})" if same == name else f"{name} (= {same})"
            ax.plot(slip, tyre_curve(slip, load, p), color=f"C{k % 10}", ls="-" if same == name else "--", label=label)
            kp = tyre.peak_slip(p)
            if kp <= slip_max:
                peaks_x.append(kp)
                peaks_y.append(tyre.magic_formula(kp, load, p))
        ax.plot(peaks_x, peaks_y, "o", color="black", ms=4, ls="none", label="peak: D F_z")
        ax.set_xlim(0.0, slip_max)
        ax.set_ylim(bottom=0.0)
        ax.set_xlabel("slip ratio kappa = (omega r - v) / v (-)")
        ax.set_ylabel("driven tyres' force F_x (N)")
        ax.set_title(
            f"Magic Formula, driven tyres ({c.vehicle.driven_axle} axle) at their static load "
            f"F_z = {load:.0f} N ({c.vehicle.mass_kg:g} kg vehicle)"
        )
        ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5))
        save(fig, path, render)


def run_tyre_curves(config_path: str, surface_paths: list[str], report_conf_path: str, figure_path: str) -> None:
    """Rule tyre_curves: the force-slip figure of every surface, for the reference run's vehicle."""
    from omegaconf import OmegaConf

    from model import to_config
    from model.schema import read_yaml
    from pipelines.schemas.settings import load_report

    report_conf = load_report(report_conf_path)
    options = report_conf["tyre_figure"]
    c = to_config(OmegaConf.create(read_yaml(config_path)))
    tyre_curves(
        c,
        read_surfaces(surface_paths),
        float(options["slip_max"]),
        int(options["points"]),
        figure_path,
        Render.from_conf(report_conf),
    )


# --------------------------------------------------------------------------
# a study's runs against time


def _label(values: dict[str, Any]) -> str:
    from pipelines.core.point_ids import format_value

    return ", ".join(f"{format_value(v)}" if k == "surface" else f"{k}={format_value(v)}" for k, v in values.items())


def runs_figure(runs: dict[str, pd.DataFrame], distances_m: list[float], title: str, path: str, render: Render):
    """Speed and distance against time, a line per run (label -> timeseries), the event distances marked."""
    import matplotlib.pyplot as plt

    from model.events import time_to_distance_s

    passed = {label: [time_to_distance_s(ts, d) for d in distances_m] for label, ts in runs.items()}
    reached = [t for times in passed.values() for t in times if np.isfinite(t)]
    t_end = max(ts["time_s"].iloc[-1] for ts in runs.values())
    t_max = min(t_end, 1.1 * max(reached)) if reached else t_end
    with plt.rc_context(STYLE):
        fig, (a_v, a_d) = plt.subplots(1, 2, figsize=(10.0, 4.2), layout="constrained")
        for k, (label, ts) in enumerate(runs.items()):
            color = f"C{k % 10}"
            a_v.plot(ts["time_s"], ts["velocity_kmh"], color=color, label=label)
            a_d.plot(ts["time_s"], ts["distance_km"] * 1000.0, color=color, label=label)
            hit = [(t, d) for t, d in zip(passed[label], distances_m, strict=True) if np.isfinite(t)]
            if hit:
                a_d.plot(
                    [t for t, _ in hit],
                    [d for _, d in hit],
                    "o",
                    color=color,
                    ms=4,
                    ls="none",
                    label=f"{label}, passes",
                )
        for d in distances_m:
            a_d.axhline(d, color="0.4", lw=0.8, ls=":")
        a_v.set_ylabel("speed (km/h)")
        a_d.set_ylabel("distance (m)")
        a_d.set_ylim(0.0, 1.15 * max(distances_m) if distances_m else None)
        for ax in (a_v, a_d):
            ax.set_xlabel("time (s)")
            ax.set_xlim(0.0, t_max)
        a_v.set_ylim(bottom=0.0)
        handles, labels = a_v.get_legend_handles_labels()
        fig.legend(handles, labels, loc="outside lower center", ncol=min(len(labels), 5), fontsize=8)
        fig.suptitle(title, fontsize=10)
        save(fig, path, render)


# --------------------------------------------------------------------------
# the pack's spreads


def module_soc_spread(ts: pd.DataFrame) -> np.ndarray:
    """Highest less lowest module SOC at every row of a timeseries (its module_<m>_soc columns)."""
    socs = ts[[c for c in ts.columns if c.startswith("module_") and c.endswith("_soc")]].to_numpy()
    return socs.max(axis=1) - socs.min(axis=1)


def _short(label: str) -> str:
    """A run's label with each key by its last part: cells_in_parallel=4, not battery.cells_in_parallel=4."""
    return ", ".join(
        part.split("=", 1)[0].rsplit(".", 1)[-1] + part[part.find("=") :] if "=" in part else part
        for part in label.split(", ")
    )


def pack_figure(runs: dict[str, pd.DataFrame], title: str, path: str, render: Render) -> None:
    """Module SOC spread, cell voltage spread and the hottest cell against time, a line per run.

    A panel is drawn where it tells the runs apart: the spreads where some run
    has one (a balancing study), the hottest cell where every run's cells have
    temperatures (battery.thermal.model=lumped); the spreads if neither.
    """
    import matplotlib.pyplot as plt

    from model.analytics import BALANCED_SOC_SPREAD

    series = {
        label: {
            "soc": module_soc_spread(ts) * 100.0,
            "voltage": (ts["cell_voltage_max_v"] - ts["cell_voltage_min_v"]).to_numpy() * 1000.0,
            "temperature": ts["cell_temperature_max_k"].to_numpy() if "cell_temperature_max_k" in ts else None,
        }
        for label, ts in runs.items()
    }
    thermal = all(s["temperature"] is not None for s in series.values())
    spread = any(np.nanmax(s["soc"]) > 0.0 or np.nanmax(s["voltage"]) > 0.0 for s in series.values())
    panels = [*(("soc", "voltage") if spread or not thermal else ()), *(("temperature",) if thermal else ())]
    ylabels = {
        "soc": "module SOC spread, max - min (%)",
        "voltage": "cell voltage spread, max - min (mV)",
        "temperature": "hottest cell (K)",
    }
    t_end = max(ts["time_s"].iloc[-1] for ts in runs.values())
    scale, unit = (3600.0, "h") if t_end > 7200.0 else (1.0, "s")
    with plt.rc_context(STYLE):
        width = 4.5 * len(panels) + 3.5  # and the legend's column on the right
        fig, axes = plt.subplots(1, len(panels), figsize=(width, 4.2), layout="constrained", squeeze=False)
        by_panel = dict(zip(panels, axes[0], strict=True))
        for k, (label, ts) in enumerate(runs.items()):
            for panel, ax in by_panel.items():
                ax.plot(ts["time_s"] / scale, series[label][panel], color=f"C{k % 10}", label=_short(label))
        if "soc" in by_panel:
            by_panel["soc"].axhline(BALANCED_SOC_SPREAD * 100.0, color="0.4", lw=0.8, ls=":")
        for panel, ax in by_panel.items():
            ax.set_ylabel(ylabels[panel])
            ax.set_xlabel(f"time ({unit})")
            ax.set_xlim(0.0, t_end / scale)
            if panel != "temperature":
                ax.set_ylim(bottom=0.0)
        handles, labels = axes[0][0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="outside right center", fontsize=8)
        fig.suptitle(title, fontsize=10)
        save(fig, path, render)


# --------------------------------------------------------------------------
# SOC estimation against time


def soc_error_figure(runs: dict[str, pd.DataFrame], title: str, path: str, render: Render) -> None:
    """The worst module's |SOC error| against time, Coulomb counting (solid) and the EKF (dashed), a colour per run.

    A log axis: the two estimators' errors differ by orders of magnitude; an exact estimate (0) is not drawn.
    """
    import matplotlib.pyplot as plt

    from pipelines.reporting.soc_estimation import NAMES, worst_error

    missing = [label for label, ts in runs.items() if not any(c.endswith("_soc_cc") for c in ts.columns)]
    if missing:
        raise ValueError(
            f"point {missing[0]}: its timeseries has no estimator columns (module_<m>_soc_cc); a soc_error figure "
            "needs a scenario with the estimator on (battery.estimator), e.g. soc_estimation_4h"
        )
    t_end = max(ts["time_s"].iloc[-1] for ts in runs.values())
    scale, unit = (3600.0, "h") if t_end > 7200.0 else (1.0, "s")
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(8.0, 4.2), layout="constrained")
        for k, (label, ts) in enumerate(runs.items()):
            for name, style in (("cc", "-"), ("ekf", "--")):
                t, err = worst_error(ts, name)
                shown = np.where(err > 0, err, np.nan)
                ax.plot(t / scale, shown, style, color=f"C{k % 10}", label=f"{NAMES[name]}, {label}")
        ax.set_yscale("log")
        ax.set_xlabel(f"time ({unit})")
        ax.set_ylabel("|SOC error|, worst module (-)")
        ax.set_xlim(0.0, t_end / scale)
        handles, labels = ax.get_legend_handles_labels()
        fig.legend(handles, labels, loc="outside lower center", ncol=2, fontsize=8)
        fig.suptitle(f"{title}: the SOC error against time", fontsize=10)
        save(fig, path, render)


# --------------------------------------------------------------------------
# operating points on the motor map


def efficiency_map(mp, speed_rpm: np.ndarray, torque_nm: np.ndarray) -> np.ndarray:
    """Efficiency of motor and drive (model.motor.loss_power) on a (speed x torque) grid, NaN outside the envelope.

    Motoring (torque > 0): shaft power / electrical power; generating: electrical / shaft.
    """
    from model import motor
    from model.units import RAD_S_PER_RPM

    eta = np.full((len(torque_nm), len(speed_rpm)), np.nan)
    for j, n in enumerate(speed_rpm):
        w = float(n) * RAD_S_PER_RPM
        top, bottom = motor.torque_limit_motoring(w, mp), motor.torque_limit_generating(w, mp)
        for i, t in enumerate(torque_nm):
            t = float(t)
            mech = t * w
            if mech == 0.0 or t > top or -t > bottom:
                continue
            loss = motor.loss_power(t, w, mp)
            eta[i, j] = mech / (mech + loss) if t > 0 else max(abs(mech) - loss, 0.0) / abs(mech)
    return eta


def motor_map_figure(c, runs: dict[str, pd.DataFrame], title: str, path: str, render: Render) -> None:
    """Contours of the efficiency map of c's motor, its envelope, and each run's (speed, torque) points."""
    import matplotlib.pyplot as plt

    from model import motor
    from model.units import RAD_S_PER_RPM

    mp = motor.params(c.motor)
    top_rpm = c.motor.speed_max_rpm
    speed = np.linspace(0.0, top_rpm, MAP_GRID[0])
    torque = np.linspace(-c.motor.torque_max_nm, c.motor.torque_max_nm, MAP_GRID[1])
    eta = efficiency_map(mp, speed, torque)
    fine = np.linspace(0.0, top_rpm, 400)
    up = [motor.torque_limit_motoring(float(n) * RAD_S_PER_RPM, mp) for n in fine]
    down = [-motor.torque_limit_generating(float(n) * RAD_S_PER_RPM, mp) for n in fine]
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(9.0, 5.2), layout="constrained")
        filled = ax.contourf(speed, torque, eta, levels=EFFICIENCY_LEVELS, cmap="Greys", alpha=0.55, extend="min")
        lines = ax.contour(speed, torque, eta, levels=EFFICIENCY_LEVELS, colors="0.35", linewidths=0.5)
        ax.clabel(lines, fmt="%.2f", fontsize=6.5)
        cbar = fig.colorbar(filled, ax=ax)
        cbar.set_label("efficiency of motor and drive (-)", fontsize=8)
        ax.plot(fine, up, color="black", lw=1.2, label="envelope")
        ax.plot(fine, down, color="black", lw=1.2, label="_envelope")
        for k, (label, ts) in enumerate(runs.items()):
            ax.plot(
                ts["motor_speed_rpm"],
                ts["motor_torque_nm"],
                "o",
                ms=2.2,
                alpha=0.5,
                color=f"C{k % 10}",
                ls="none",
                label=label,
            )
        ax.axhline(0.0, color="0.3", lw=0.6)
        ax.set_xlim(0.0, top_rpm)
        ax.set_ylim(-1.08 * c.motor.torque_max_nm, 1.08 * c.motor.torque_max_nm)
        ax.set_xlabel("motor speed (rpm)")
        ax.set_ylabel("motor torque (N m)")
        ax.set_title(f"{title}\nmotor {c.motor.name} ({c.motor.loss_model} losses)", fontsize=10)
        fig.legend(loc="outside lower center", ncol=min(len(runs) + 1, 3), markerscale=3, fontsize=8)
        save(fig, path, render)


def same_motor(configs: dict[str, Any]) -> None:
    """The points of a motor map figure share one motor (their drivelines, the gear among them, may differ):
    ValueError naming the first that does not."""
    first_label, first = next(iter(configs.items()))
    base = vars(first.motor)
    for label, c in configs.items():
        other = vars(c.motor)
        if other != base:
            moved = sorted(k for k in base if base.get(k) != other.get(k))
            raise ValueError(
                f"point {label}: its motor differs from point {first_label}'s in {moved}; a motor map figure "
                "draws one motor's map, so its points may differ in the driveline (driveline.gear_ratio) only"
            )


def run_study_extra_figure(
    kind: str,
    timeseries_paths: list[str],
    points: list[str],
    axes: list[str],
    summary_path: str,
    report_conf_path: str,
    description: str,
    figure_path: str,
) -> None:
    """Rule study_extra_figure: a study's `runs`, `motor_map`, `pack`, `soc_error` or lap figure from its points'
    timeseries.

    timeseries_paths: results/<study>/<point>/timeseries.parquet of each of `points`, in that order;
    axes: the study's axes, whose values label each run."""
    from omegaconf import OmegaConf

    from model import to_config
    from model.io import read_metadata
    from pipelines.schemas.settings import load_report

    render = Render.from_conf(load_report(report_conf_path))
    summary = pd.read_parquet(summary_path).set_index("point")
    runs, configs = {}, {}
    for point, path in zip(points, timeseries_paths, strict=True):
        values = {a: summary.at[point, a] for a in axes}
        label = _label({k: (v.item() if hasattr(v, "item") else v) for k, v in values.items()}) or point
        runs[label] = pd.read_parquet(path)
        configs[label] = to_config(OmegaConf.create(read_metadata(path)["model.config"]))
    if kind == "runs":
        first = next(iter(configs.values()))
        runs_figure(runs, list(first.scenario.event_distances_m), description, figure_path, render)
        return
    if kind == "motor_map":
        same_motor(configs)
        eta = {label: summary.at[p, "eta_motor_drive"] for label, p in zip(runs, points, strict=True)}
        labelled = {f"{label}: realised {float(eta[label]):.3f}": ts for label, ts in runs.items()}
        motor_map_figure(next(iter(configs.values())), labelled, description, figure_path, render)
        return
    if kind == "pack":
        pack_figure(runs, description, figure_path, render)
        return
    if kind == "soc_error":
        soc_error_figure(runs, description, figure_path, render)
        return
    if kind in lap_figures.KINDS:
        lap_figures.lap_figure(
            kind, {label: (ts, configs[label]) for label, ts in runs.items()}, description, figure_path, render
        )
        return
    raise ValueError(
        f"{kind!r}: not a figure a study may ask for; expected runs, motor_map, pack, soc_error or "
        f"{', '.join(lap_figures.KINDS)}"
    )


__all__ = [
    "EFFICIENCY_LEVELS",
    "efficiency_map",
    "module_soc_spread",
    "motor_map_figure",
    "pack_figure",
    "read_surfaces",
    "run_study_extra_figure",
    "run_tyre_curves",
    "runs_figure",
    "same_motor",
    "soc_error_figure",
    "static_driven_load_n",
    "tyre_curve",
    "tyre_curves",
    "tyre_params_on",
]
