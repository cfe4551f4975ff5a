"""Drive cycles: the speed reference the driver follows, and the road grade.

A :class:`DriveCycle` is a sampled speed trace (SI inside). It is built from
breakpoints, a CSV file (``time_s,speed_kmh``) or a MATLAB ``driveCycle.mat``
as the MathWorks eBAJA model ships it, and is repeated when a run is longer
than the cycle (the paper's 1000 s run = one 600 s pass plus 400 s).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from .config import ConfigError, CycleConfig

KMH = 1.0 / 3.6
_SPEED_UNIT_MPS = {"kmh": KMH, "mps": 1.0, "mph": 0.44704}
_PROJECT_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


@dataclass(frozen=True)
class DriveCycle:
    name: str
    time_s: np.ndarray
    speed_mps: np.ndarray
    repeat: bool = True

    @property
    def duration_s(self) -> float:
        return float(self.time_s[-1] - self.time_s[0])

    @property
    def mean_speed_kmh(self) -> float:
        """Time-average speed over one pass (trapezoidal, as the samples are linear)."""
        return float(np.trapezoid(self.speed_mps, self.time_s) / self.duration_s / KMH)

    @property
    def peak_speed_kmh(self) -> float:
        return float(self.speed_mps.max() / KMH)

    @property
    def distance_m(self) -> float:
        return float(np.trapezoid(self.speed_mps, self.time_s))

    def speed_at(self, t_s: np.ndarray) -> np.ndarray:
        """Reference speed at times t_s; repeats the cycle, or holds its last value."""
        t = np.asarray(t_s, dtype=float) - self.time_s[0]
        if self.repeat:
            # the instant a pass ends belongs to that pass (its last sample),
            # not to the next one: a run of whole passes ends where the cycle does
            wrapped = np.mod(t, self.duration_s)
            t = np.where((wrapped == 0.0) & (t > 0.0), self.duration_s, wrapped)
        return np.interp(t + self.time_s[0], self.time_s, self.speed_mps)


def _checked(name: str, t: np.ndarray, v_mps: np.ndarray, where: str, repeat: bool) -> DriveCycle:
    t = np.asarray(t, dtype=float).ravel()
    v = np.asarray(v_mps, dtype=float).ravel()
    if t.size < 2 or t.size != v.size:
        raise ConfigError(f"{where}: expected at least two samples of equal length, got {t.size} and {v.size}")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(v))):
        raise ConfigError(f"{where}: expected finite times and speeds")
    bad = np.flatnonzero(np.diff(t) <= 0)
    if bad.size:
        i = int(bad[0])
        raise ConfigError(f"{where}: time must increase, but t[{i}]={t[i]} is followed by t[{i+1}]={t[i+1]}")
    if np.any(v < 0):
        i = int(np.flatnonzero(v < 0)[0])
        raise ConfigError(f"{where}: expected speeds >= 0, found {v[i]} at t={t[i]} s")
    return DriveCycle(name=name, time_s=t, speed_mps=v, repeat=repeat)


def from_breakpoints(
    breakpoints: Sequence[Sequence[float]], sample_dt_s: float = 0.1, name: str = "cycle", repeat: bool = True
) -> DriveCycle:
    """Linear interpolation between (time_s, speed_kmh) breakpoints, sampled at sample_dt_s."""
    bp = np.asarray(breakpoints, dtype=float)
    coarse = _checked(name, bp[:, 0], bp[:, 1] * KMH, "cycle.breakpoints", repeat)
    n = int(round(coarse.duration_s / sample_dt_s)) + 1
    t = coarse.time_s[0] + np.arange(n) * sample_dt_s
    return DriveCycle(name=name, time_s=t, speed_mps=np.interp(t, coarse.time_s, coarse.speed_mps), repeat=repeat)


def from_csv(path: str, name: Optional[str] = None, repeat: bool = True) -> DriveCycle:
    """A CSV with columns ``time_s`` and ``speed_kmh`` (any others are ignored)."""
    import pandas as pd

    df = pd.read_csv(path)
    missing = [c for c in ("time_s", "speed_kmh") if c not in df.columns]
    if missing:
        raise ConfigError(
            f"cycle.path={path!r}: missing column(s) {missing}; expected time_s,speed_kmh, found {list(df.columns)}"
        )
    return _checked(name or os.path.basename(path), df["time_s"].to_numpy(), df["speed_kmh"].to_numpy() * KMH,
                    f"cycle.path={path!r}", repeat)


_TIME_NAMES = ("time", "time_s", "t")
_SPEED_NAMES = ("speed", "data", "velocity", "speed_kmh", "v")


def _pick(names, wanted):
    lower = {n.lower(): n for n in names}
    return next((lower[k] for k in wanted if k in lower), None)


def _mat_arrays(var, where: str):
    """(time, speed) from an N x 2 matrix or a struct with time/speed fields."""
    if getattr(var, "dtype", None) is not None and var.dtype.names:
        tkey, vkey = _pick(var.dtype.names, _TIME_NAMES), _pick(var.dtype.names, _SPEED_NAMES)
        if tkey is None or vkey is None:
            raise ConfigError(f"{where}: struct fields {list(var.dtype.names)}; expected a time and a speed/Data field")
        return np.asarray(var[tkey][0, 0], float).ravel(), np.asarray(var[vkey][0, 0], float).ravel()
    arr = np.asarray(var, dtype=float)
    if arr.ndim != 2 or 2 not in arr.shape:
        raise ConfigError(f"{where}: array of shape {arr.shape}; expected N x 2 [time, speed]")
    if arr.shape[1] != 2:
        arr = arr.T
    return arr[:, 0], arr[:, 1]


def from_mat(path: str, variable: Optional[str] = None, speed_unit: str = "kmh", name: Optional[str] = None,
             repeat: bool = True) -> DriveCycle:
    """A MATLAB ``driveCycle.mat``: an N x 2 [time, speed] matrix, a struct of time and
    speed, or two vectors named like time and speed."""
    from scipy.io import loadmat

    data = {k: v for k, v in loadmat(path).items() if not k.startswith("__")}
    where = f"cycle.path={path!r}"
    tkey, vkey = _pick(data, _TIME_NAMES), _pick(data, _SPEED_NAMES)
    if variable is None and len(data) == 2 and tkey and vkey:
        return _checked(name or os.path.basename(path), np.asarray(data[tkey], float),
                        np.asarray(data[vkey], float) * _SPEED_UNIT_MPS[speed_unit], where, repeat)
    if variable is None:
        if len(data) != 1:
            raise ConfigError(f"{where}: holds {sorted(data)}; set cycle.mat_variable to one of them")
        variable = next(iter(data))
    if variable not in data:
        raise ConfigError(f"cycle.mat_variable={variable!r}: not in {path!r}, which holds {sorted(data)}")
    t, v = _mat_arrays(data[variable], f"{where} variable {variable!r}")
    return _checked(name or variable, t, v * _SPEED_UNIT_MPS[speed_unit], where, repeat)


def _resolve(path: str) -> str:
    return path if os.path.isabs(path) or os.path.exists(path) else os.path.join(_PROJECT_ROOT, path)


def from_config(c: CycleConfig) -> DriveCycle:
    if c.source == "breakpoints":
        return from_breakpoints(c.breakpoints, c.sample_dt_s, c.name, c.repeat)
    path = _resolve(c.path)
    if not os.path.exists(path):
        raise ConfigError(f"cycle.path={c.path!r}: no such file")
    if c.source == "csv":
        return from_csv(path, c.name, c.repeat)
    return from_mat(path, c.mat_variable, c.mat_speed_unit, c.name, c.repeat)


def grade_table(c: CycleConfig) -> tuple[np.ndarray, np.ndarray]:
    """(distance_m, grade_rad) breakpoints; a constant grade is a one-point table."""
    if not c.grade_profile.distance_m:
        return np.array([0.0]), np.array([np.deg2rad(c.grade_deg)])
    return (np.asarray(c.grade_profile.distance_m, float), np.deg2rad(np.asarray(c.grade_profile.grade_deg, float)))
