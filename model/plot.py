"""One look at a run: speed against its reference, SOC, pack current and voltage, motor torque and energy.

``model.simulate(cfg).plot()`` (PyBaMM's ``sim.plot()``, FASTSim's demo plots): a figure of six panels
against time from the run's timeseries, returned, and written where a path is given. The paper's seven
scopes, with its values beside ours, are the report's
(``snakemake --cores 2 --force report/figures/fig2_velocity.png``).
"""

from __future__ import annotations

from typing import Any

# (column, axis title, line colour): each panel of the figure, in reading order
PANELS = (
    ("velocity_kmh", "Speed (km/h)", "C0"),
    ("soc", "SOC (-)", "C2"),
    ("current_a", "Pack current (A)", "C3"),
    ("voltage_v", "Pack voltage (V)", "C4"),
    ("motor_torque_nm", "Motor torque (N m)", "C1"),
    ("energy_kwh", "Energy from the pack (kWh)", "C5"),
)


def run_figure(timeseries, summary: dict[str, Any], title: str = "", path: str | None = None):
    """The figure of one run; written to `path` (its format from the extension) when one is given."""
    import matplotlib.pyplot as plt  # here: a run without a plot imports no matplotlib

    from .io import atomic_path

    t = timeseries["time_s"].to_numpy(float)
    fig, axes = plt.subplots(2, 3, figsize=(12.0, 6.0), sharex=True, layout="constrained")
    for ax, (column, label, color) in zip(axes.flat, PANELS, strict=True):
        if column == "velocity_kmh" and "speed_ref_kmh" in timeseries:
            ax.plot(t, timeseries["speed_ref_kmh"], color="0.6", lw=2.0, label="reference")
        ax.plot(t, timeseries[column], color=color, lw=1.0, label="run")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        if column == "velocity_kmh":
            ax.legend(fontsize=8, loc="upper right")
    for ax in axes[1]:
        ax.set_xlabel("Time (s)")
    moved = f"{summary['specific_energy_wh_per_km']:.1f} Wh/km" if summary.get("moved") else "did not move"
    fig.suptitle(
        (title + ": " if title else "")
        + f"{summary['duration_s']:.0f} s, {summary['distance_km']:.3f} km, {summary['energy_kwh']:.4f} kWh "
        f"({moved}), SOC {summary['soc_initial']:.3f} -> {summary['soc_final']:.3f}",
        fontsize=11,
    )
    if path is not None:
        fmt = path.rsplit(".", 1)[-1].lower()
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=fmt, dpi=110)
    return fig
