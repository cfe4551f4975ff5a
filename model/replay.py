"""A measured current replayed through the pack: the same cell step as every run (model/battery.py).

The time loop (model/timeloop.py) asks the pack for a power; a measured test gives its current. So
this drives the pack's own step, battery.pack_step (isothermal or lumped, one RC branch or two), with the
current of each step given, on a uniform grid: a single cell is a pack of one (1S1P), a module the
hierarchical pack of its arrangement, each series group with its own voltage.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from . import battery, thermal
from .config import BatteryConfig
from .jit import first_call, variant


@dataclass(frozen=True)
class Replayed:
    time_s: np.ndarray  # (N,) the grid; row 0 is the rest before the first step
    current_a: np.ndarray  # (N,) of the step that ends at each row (row 0: none)
    pack_voltage_v: np.ndarray  # (N,) the cells' series sum less the wiring's i R
    group_voltage_v: np.ndarray  # (N, G)
    temperature_k: np.ndarray  # (N,) mean cell temperature (lumped; else the initial one)
    soc: np.ndarray  # (N,) capacity-weighted pack SOC
    charge_ah: np.ndarray  # (N,) delivered since row 0


def replay(b: BatteryConfig, time_s: np.ndarray, current_a: np.ndarray) -> Replayed:
    """The pack of b under current_a[n] (A, discharge positive) held over (time_s[n-1], time_s[n]].

    time_s is a uniform grid. The state starts as b says (soc_initial, the spread, thermal.initial_*).
    """
    currents = np.ascontiguousarray(current_a, dtype=float)
    if currents.shape != np.shape(time_s):  # the compiled steps write a row per current, unchecked
        raise ValueError(f"replay: expected a current for each time, got {currents.shape} for {np.shape(time_s)}")
    dt = float(time_s[1] - time_s[0])
    if not np.allclose(np.diff(time_s), dt, rtol=1e-9, atol=1e-9):
        raise ValueError("replay: expected a uniform time grid")
    p = battery.params(b, dt)
    thermal_p = thermal.params(b, dt)
    state = battery.initial_state(b, p)
    w = battery.work_arrays(p)
    n = time_s.size
    g = battery.series_groups(p)
    pack_v = np.empty(n)
    group_v = np.empty((n, g))
    temps = np.empty((n, state.temperature.size))  # each cell's: their mean is numpy's, as a run's record is
    soc = np.empty(n)
    first = first_call(battery.rest, state, p, dt, w, thermal_p)
    pack_v[0] = first.terminal_v
    group_v[0] = w.v_group
    temps[0] = state.temperature.ravel()
    soc[0] = first.soc_pack
    steps = _steps_for(thermal_p.lumped, p.two_rc)
    first_call(steps, state, p, dt, w, currents, False, thermal_p, pack_v, group_v, temps, soc)
    current = currents.copy()
    current[0] = 0.0
    temp = temps.mean(axis=1)
    return Replayed(time_s, current, pack_v, group_v, temp, soc, np.cumsum(current * dt) / 3600.0)


PACK_STEP = battery.advance  # the pack's compiled step in each variant of _steps (_steps_for)


def _steps(state, p, dt, w, current, track, thermal_p, pack_v, group_v, temps, soc):
    """Steps 1 to N-1 of a replay, compiled with the pack's step, PACK_STEP, a constant of each variant: a call
    from Python per step would cost far more than the step (numba types its NamedTuple arguments on each call)."""
    for k in range(1, current.size):
        out = PACK_STEP(state, p, dt, w, current[k], track, thermal_p)
        pack_v[k] = out.terminal_v
        group_v[k, :] = w.v_group
        temps[k, :] = state.temperature.ravel()
        soc[k] = out.soc_pack


@functools.cache
def _steps_for(lumped: bool, two_rc: bool):
    """_steps compiled for one kind of pack (as timeloop.loop_for: one source, a name per variant)."""
    name = "_steps" + ("_thermal" if lumped else "") + ("_2rc" if two_rc else "")
    return variant(_steps, name, PACK_STEP=battery.pack_step_for(lumped, two_rc))
