"""eBAJA eATV powertrain model: vehicle, motor, driver, hierarchical Thevenin pack.

    >>> import model
    >>> cfg = model.compose(["vehicle.mass_kg=285"])
    >>> result = model.simulate(cfg)
    >>> result.summary["energy_kwh"], result.timeseries.columns[:9]
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Dict, Optional

import pandas as pd

from .config import Config, ConfigError, compose, to_config

__all__ = ["Config", "ConfigError", "Result", "compose", "simulate", "to_config"]


@dataclass(frozen=True)
class Result:
    timeseries: pd.DataFrame
    summary: Dict[str, Any]
    cells: Optional[pd.DataFrame]
    raw: Any  # model.timeloop.RawRun


def simulate(cfg: Any) -> Result:
    """Run the model for a config as Hydra composes it (or a dict or a Config).

    The config is validated first: a bad value raises ConfigError before any work.
    """
    from . import analytics
    from .timeloop import run

    raw = run(cfg)
    df = analytics.timeseries(raw)
    cells = analytics.cell_states(raw) if raw.config.sim.record_cells else None
    return Result(timeseries=df, summary=analytics.summary(raw, df), cells=cells, raw=raw)
