"""eBAJA eATV powertrain model: vehicle, motor, driver, hierarchical Thevenin pack.

    >>> import model
    >>> cfg = model.compose(["vehicle.mass_kg=285"])
    >>> result = model.simulate(cfg)
    >>> result.summary["energy_kwh"], list(result.timeseries.columns[1:10])  # the paper's nine ports
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Any, Dict, Optional

import pandas as pd

from .checks import RunCheckError
from .config import Config, ConfigError, compose, to_config

__all__ = ["Config", "ConfigError", "Result", "RunCheckError", "compose", "simulate", "to_config"]
log = logging.getLogger("model")


@dataclass(frozen=True)
class Result:
    timeseries: pd.DataFrame
    summary: Dict[str, Any]
    cells: Optional[pd.DataFrame]
    raw: Any  # model.timeloop.RawRun


def simulate(cfg: Any) -> Result:
    """Run the model for a config as Hydra composes it (:func:`compose`).

    A plain dict or a :class:`Config` is accepted too; it is merged onto the
    schema's defaults, which (unlike conf/) carry no drive cycle, so give the
    whole config. It is validated first: a bad value raises ConfigError before
    any work. The finished run is checked (model/checks.py): one that breaks
    the energy balance or a physical bound of ``sim.checks`` raises
    RunCheckError, naming the likely cause.
    """
    from . import analytics, checks
    from .timeloop import run

    raw = run(cfg)
    df = analytics.timeseries(raw)
    cells = analytics.cell_states(raw) if raw.config.sim.record_cells else None
    summary = analytics.summary(raw, df)
    checks.check(raw.config, raw.signals, summary)
    if raw.cutoff:
        log.warning("pack cut-off (%s) at t = %.1f s: the run stopped there", raw.cutoff, summary["duration_s"])
    if summary["derated_s"] > 0:
        log.warning("the pack derated the motor power for %.1f s", summary["derated_s"])
    return Result(timeseries=df, summary=summary, cells=cells, raw=raw)
