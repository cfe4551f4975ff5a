"""eBAJA eATV powertrain model: vehicle, motor, driver, hierarchical Thevenin pack.

Compose a config as ``python -m model`` would (:func:`compose`), run it (:func:`simulate`) and read the
:class:`Result`:

>>> import model
>>> cfg = model.compose(["sim.duration_s=20", "vehicle.mass_kg=285"])
>>> result = model.simulate(cfg)
>>> list(result.timeseries.columns[1:10])  # the paper's nine ports, right after time_s
['velocity_kmh', 'motor_speed_rpm', 'soc', 'soc_range_km', 'current_a', 'voltage_v', 'distance_km',
 'motor_torque_nm', 'energy_kwh']
>>> round(result.summary["distance_km"], 3)
0.097
"""

from __future__ import annotations

import importlib
import logging
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import pandas as pd

    from .checks import RunCheckError
    from .config import Config
    from .configure import compose, to_config
    from .schema import ConfigError

__all__ = ["Config", "ConfigError", "Result", "RunCheckError", "compose", "simulate", "to_config"]
log = logging.getLogger("model")

# The public names, each imported from its module at its first use: importing one module of the package
# (the workflow's planning reads model.schema and model.io) does not load numba and the blocks with it.
_PUBLIC = {
    "Config": ".config",
    "ConfigError": ".schema",
    "RunCheckError": ".checks",
    "compose": ".configure",
    "to_config": ".configure",
}


def __getattr__(name: str) -> Any:
    if name not in _PUBLIC:
        raise AttributeError(f"module 'model' has no attribute {name!r}")
    value = getattr(importlib.import_module(_PUBLIC[name], __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *_PUBLIC])


@dataclass(frozen=True)
class Result:
    """One finished run of the model, as :func:`simulate` returns it.

    Attributes
    ----------
    timeseries : pandas.DataFrame
        A row per written step (every ``sim.output_dt_s``, and the last step): ``time_s``, the paper's
        nine ports (``velocity_kmh`` to ``energy_kwh``), then the reference speed, power, ranges and each
        module's SOC, voltage and current. Units are in the column names.
    summary : dict of str to Any
        The run's headline figures (``energy_kwh``, ``distance_km``, ``soc_final``,
        ``specific_energy_wh_per_km``, ...), computed from every step, and its energy balance
        (``balance_*_j``). ``cutoff`` names the pack limit that stopped the run (``''`` if none).
    cells : pandas.DataFrame or None
        Every cell's current, voltage, SOC and throughput at every written step, a row per cell and step;
        None unless ``sim.record_cells`` is true.
    raw : model.timeloop.RawRun
        The time loop's own arrays and the validated :class:`Config` they were run with.
    estimates : model.estimator.Estimates or None
        Each module's SOC by Coulomb counting and by the EKF at every sensor sample, beside the truth;
        None unless ``battery.estimator.method`` is ``ekf`` (``battery/estimator=ekf``).

    Examples
    --------
    >>> import model
    >>> result = model.simulate(model.compose(["sim.duration_s=20"]))
    >>> len(result.timeseries), float(result.timeseries["time_s"].iloc[-1])
    (201, 20.0)
    >>> result.cells is None, round(result.summary["soc_final"], 3), result.summary["cutoff"]
    (True, 0.999, '')
    >>> cells = model.simulate(model.compose(["sim.duration_s=20", "sim.record_cells=true"])).cells
    >>> cells.shape[0] == 201 * 320  # every one of the 320 cells at every written step
    True
    """

    timeseries: pd.DataFrame
    summary: dict[str, Any]
    cells: pd.DataFrame | None
    raw: Any  # model.timeloop.RawRun
    estimates: Any = None  # model.estimator.Estimates, with battery.estimator.method ekf

    def plot(self, path: str | None = None):
        """The run at a glance: speed against its reference, SOC, pack current and voltage, motor torque
        and energy against time (model/plot.py); a matplotlib Figure, written to `path` if one is given.

        >>> import model
        >>> fig = model.simulate(model.compose(["sim.duration_s=20"])).plot()
        >>> [ax.get_ylabel() for ax in fig.axes][:2]
        ['Speed (km/h)', 'SOC (-)']
        """
        from .plot import run_figure

        return run_figure(self.timeseries, self.summary, self.raw.config.cycle.name, path)


def simulate(cfg: Any) -> Result:
    """Run the model for a config as Hydra composes it (:func:`compose`).

    The config is validated first, then the time loop runs, and the finished run is checked
    (``model/checks.py``). A pack cut-off or a derated motor is logged as a warning on logger ``model``.

    Parameters
    ----------
    cfg : omegaconf.DictConfig, Config, dict or model.configure.Validated
        The whole config, as :func:`compose` gives it. A plain dict or a :class:`Config` is accepted too;
        it is merged onto the schema's defaults, which (unlike ``conf/``) carry no drive cycle, so give the
        whole config. Every one is validated, but a ``Validated`` one: a Config that validation passed
        where it was made (a study's point, by the planner), run as it is.

    Returns
    -------
    Result
        The run's timeseries, summary, cell states (if ``sim.record_cells``) and raw arrays.

    Raises
    ------
    ConfigError
        A value out of range, of the wrong type, or a cycle file that is missing or malformed, before any
        work; the message names the key, the value and what was expected.
    RunCheckError
        The finished run breaks the energy balance or a physical bound of ``sim.checks`` (an unphysical gear,
        a C-rate beyond the cell's, a step too coarse); the message names the likely cause.

    Examples
    --------
    >>> import model
    >>> result = model.simulate(model.compose(["sim.duration_s=20"]))
    >>> round(result.summary["energy_kwh"] * 1000, 1)  # Wh drawn from the pack in the cycle's first 20 s
    5.8
    >>> model.simulate(model.compose(["sim.duration_s=20", "vehicle.mass_kg=-1"]))
    Traceback (most recent call last):
    ...
    model.ConfigError: vehicle.mass_kg=-1.0: expected a value > 0 (with driver; Baja and FS cars weigh ...)
    """
    from . import analytics, checks, estimator
    from .timeloop import run

    raw = run(cfg)
    estimates = estimator.run(raw)  # after the loop, on what it recorded: nothing feeds back
    df = analytics.timeseries(raw, estimates)
    cells = analytics.cell_states(raw) if raw.config.sim.record_cells else None
    summary = analytics.summary(raw, df, estimates)
    checks.check(raw.config, raw.signals, summary)
    if raw.cutoff:
        log.warning("pack cut-off (%s) at t = %.1f s: the run stopped there", raw.cutoff, summary["duration_s"])
    if summary["derated_s"] > 0:
        log.warning("the pack derated the motor power for %.1f s", summary["derated_s"])
    return Result(timeseries=df, summary=summary, cells=cells, raw=raw, estimates=estimates)
