"""The Baja SAE dynamic events a gear, a motor and a pack are chosen for, as figures of a run.

Acceleration: a standing start at full demand, timed to 30.48 m and 45.72 m
(100 ft and 150 ft, the event's two distances). Hill climb: the steepest
grade the run gets up from standstill, on its surface, with its own driver
(a bisection over runs of the scenario), and the time up a given slope from
a standing start; beside it the static bound, the grade on which the largest
wheel force at an ideal throttle balances grade and rolling resistance. Top speed:
the highest speed a full-demand run reaches. Endurance is the 4-hour
scenario itself (distance, energy, cut-off, final SOC are in every summary).

Each bound that physics gives without a simulation is here too, so a result
can be judged against it: the traction-limited time to a distance, with the
load the acceleration itself moves onto the driven axle.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pandas as pd

from . import driveline, motor, tyre, vehicle
from .columns import distance_key
from .config import Config


def time_to_distance_s(ts: pd.DataFrame, distance_m: float) -> float:
    """When a run's distance first reaches distance_m (linear between rows); NaN if it never does."""
    d = ts["distance_km"].to_numpy() * 1000.0
    t = ts["time_s"].to_numpy()
    k = int(np.searchsorted(d, distance_m, side="left"))
    if k >= d.size:
        return float("nan")
    if k == 0:
        return float(t[0])
    return float(t[k - 1] + (distance_m - d[k - 1]) * (t[k] - t[k - 1]) / (d[k] - d[k - 1]))


def wheel_force_max_n(c: Config, grade_rad: float = 0.0, accel_m_s2: float = 0.0) -> float:
    """The largest forward push at the tyres from standstill: the motor's peak torque through the gear,
    or, with Magic Formula tyres, the driven axle's peak grip if that is less."""
    vp, mp = vehicle.params(c.vehicle, c.surface, c.battery), motor.params(c.motor)
    drive = driveline.tractive_force(
        motor.torque_limit_motoring(0.0, mp), driveline.params(c.driveline), vp.wheel_radius_m
    )
    tyre_p = tyre.params(c)
    if tyre_p.model == tyre.MODEL_RIGID:
        return drive
    grip = tyre_p.d * tyre.driven_load(vp.mass_kg, vp.gravity_m_s2, grade_rad, accel_m_s2, tyre_p)
    return min(drive, grip)


def climbable_grade_static_deg(c: Config) -> float:
    """The steepest grade (deg) on which the largest wheel force, at an ideal throttle, pulls away:
    largest wheel force = m g (sin + mu_r cos). A bound, not what a driver gets up the slope.

    On a grade the driven rear axle carries more of the weight, so the grip
    bound is taken at that grade's load; the root is found by bisection.
    """
    vp = vehicle.params(c.vehicle, c.surface, c.battery)

    def surplus(theta):
        return wheel_force_max_n(c, theta) - vp.mass_kg * vp.gravity_m_s2 * (
            math.sin(theta) + vp.rolling_coeff * math.cos(theta)
        )

    if surplus(0.0) <= 0.0:
        return 0.0
    lo, hi = 0.0, 0.5 * math.pi
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if surplus(mid) > 0.0:
            lo = mid
        else:
            hi = mid
    return math.degrees(lo)


# The steepest grade a run is tried on (cycle.grade_deg must stay below 45 deg).
_GRADE_MAX_DEG = 44.9


def climbs(c: Config, grade_deg: float) -> bool:
    """Whether c's run, with its driver, gets up the slope (its first event distance) at grade_deg in time."""
    from .timeloop import run  # here: the time loop's module imports the analytics that import this one

    trial = dataclasses.replace(c, cycle=dataclasses.replace(c.cycle, grade_deg=float(grade_deg)))
    length = c.scenario.event_distances_m[0]
    raw = run(trial, stop_distance_m=length)  # no step past the top of the slope: the answer is known there
    return bool(raw.signals["distance_m"][-1] >= length)


def climbable_grade_deg(c: Config) -> float:
    """The steepest grade (deg) the run gets up with its own driver: bisection over runs of c's scenario.

    Each trial is c with cycle.grade_deg set, run for c's sim.duration_s, and
    climbs if it covers the slope's length (scenario.event_distances_m[0]);
    the result is the steepest grade that climbed, to scenario.grade_resolution_deg.
    The static bound (climbable_grade_static_deg), plus one degree, brackets it from above.
    """
    if not climbs(c, 0.0):
        return 0.0
    lo, hi = 0.0, min(climbable_grade_static_deg(c) + 1.0, _GRADE_MAX_DEG)
    if climbs(c, hi):
        return hi
    while hi - lo > c.scenario.grade_resolution_deg:
        mid = 0.5 * (lo + hi)
        if climbs(c, mid):
            lo = mid
        else:
            hi = mid
    return lo


def traction_bound_time_s(c: Config, distance_m: float) -> float:
    """The least time to distance_m from standstill if the driven tyres pushed at their peak grip all the way.

    The acceleration that peak grip allows is a fixed point (the load it
    moves onto the rear axle raises the grip); with the rolling resistance
    and the free wheels' inertia, and without aero drag, the motor's limits
    or slip, it is a lower bound for any run on that surface: sqrt(2 d / a).
    """
    vp = vehicle.params(c.vehicle, c.surface, c.battery)
    tyre_p = tyre.params(c)
    mass = tyre.mass_with_free_wheels_kg(vp.mass_kg, vp.wheel_radius_m, tyre_p)
    roll = vp.rolling_coeff * vp.mass_kg * vp.gravity_m_s2
    a = 0.0
    for _ in range(100):
        a_next = (tyre_p.d * tyre.driven_load(vp.mass_kg, vp.gravity_m_s2, 0.0, a, tyre_p) - roll) / mass
        if abs(a_next - a) < 1e-12:
            break
        a = a_next
    return math.sqrt(2.0 * distance_m / a) if a > 0.0 else float("inf")


def lap_figures(ts: pd.DataFrame, length_m: float) -> dict[str, float]:
    """The flying lap's figures: the second lap of a run that starts from rest (the first is the out-lap).

    Each figure is read between the instants the vehicle's distance crosses one and two lap lengths,
    linearly between written rows; the lap's energy is the pack's between those instants.
    """
    t0, t1 = time_to_distance_s(ts, length_m), time_to_distance_s(ts, 2.0 * length_m)
    t = ts["time_s"].to_numpy()
    inside = (t >= t0) & (t <= t1)
    energy = ts["energy_kwh"].to_numpy()
    return {
        "lap_time_s": t1 - t0,
        "lap_energy_kwh": float(np.interp(t1, t, energy) - np.interp(t0, t, energy)),
        "speed_min_kmh": float(ts["velocity_kmh"].to_numpy()[inside].min()) if inside.any() else float("nan"),
        "lateral_accel_max_mps2": (
            float(ts["lateral_accel_mps2"].to_numpy()[inside].max()) if inside.any() else float("nan")
        ),
    }


def summary(c: Config, ts: pd.DataFrame, lap=None) -> dict[str, object]:
    """The figures of c's event (scenario.event) from its run's time series; {} for a drive (event none).

    acceleration: the time to each distance and the traction bound on it;
    hill_climb: the steepest grade the run gets up with its driver (runs of
    its own), the static bound on it, and the time up the slope (the
    scenario's grade, its first distance);
    top_speed: the highest speed reached; endurance: whether the pack lasted;
    lap (a drive round lap.track, model/lap_profile.py): the flying lap's figures (lap_figures);
    endurance_track: the whole laps driven and whether the pack lasted.
    """
    event = c.scenario.event
    out: dict[str, object] = {}
    if event == "acceleration":
        for d in c.scenario.event_distances_m:
            key = distance_key(d)
            out[f"time_to_{key}_s"] = time_to_distance_s(ts, d)
            out[f"traction_bound_{key}_s"] = traction_bound_time_s(c, d)
    elif event == "hill_climb":
        out["climbable_grade_deg"] = climbable_grade_deg(c)
        out["climbable_grade_static_deg"] = climbable_grade_static_deg(c)
        out["time_up_slope_s"] = time_to_distance_s(ts, c.scenario.event_distances_m[0])
    elif event == "top_speed":
        out["top_speed_reached_kmh"] = float(ts["velocity_kmh"].max())
    elif event == "endurance":
        out["pack_lasts"] = bool(ts["time_s"].iloc[-1] >= c.sim.duration_s - 0.5 * c.sim.dt_s)
    elif event == "lap":
        out.update(lap_figures(ts, lap.track.length_m))
    elif event == "endurance_track":
        out["laps_completed"] = int(ts["distance_km"].iloc[-1] * 1000.0 // lap.track.length_m)
        out["pack_lasts"] = bool(ts["time_s"].iloc[-1] >= c.sim.duration_s - 0.5 * c.sim.dt_s)
        out["lap_length_m"] = lap.track.length_m
    return out
