"""The quasi-steady-state speed profile a vehicle can drive round a track, and the drive cycle it makes.

On each point of the resampled track (model/track.py) the vehicle is taken in
steady state (Heilmeier et al., 2019; OpenLAP):

- **the grip limit** from the curvature: the speed at which the lateral
  force m v^2 kappa, split between the axles by the static moment balance,
  and the driven axle's force for the road load fill the friction ellipse of
  each axle, (F_x / mu F_z)^2 + (F_y / mu F_z)^2 <= 1, mu being the surface's
  peak (its Magic Formula D) times ``cycle.grip_share``. The grade and the
  longitudinal acceleration move load between the axles
  (tyre.driven_load); the lateral load transfer moves it between the left and
  the right tyres, and with a peak force linear in the load (D F_z) it leaves
  each axle's total grip as it was;
- **a forward pass**: the acceleration the motor's envelope (Eq. 7, through
  the gear; ``cycle.drive_share`` of it) and the driven axle's grip left by
  the lateral force allow, less the road load, over the mass with the
  rotating inertia;
- **a backward pass**: the deceleration the four tyres' grip left by the
  lateral force allow (an ideal brake balance), at most what the friction
  brakes and the regeneration give, plus the road load.

The flying lap is periodic: the passes run twice round the lap from its
slowest point, where the speed is the grip limit's, and the second round is
kept. The standing-start lap is the forward pass from rest under the flying
lap. The drive cycle is the standing-start lap, then flying laps, turned into
time by dt = ds / v_mean; the closed-loop driver follows it through the full
model (model/timeloop.py), so the pack, the tyres and the energy balance are
the model's own.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from . import driveline, motor, track, tyre, vehicle
from .config import Config, TrackCycleConfig
from .cycle import DriveCycle, _laps
from .jit import kernel
from .schema import ConfigError

# Bisection halvings for the grip limit (to 1e-12 of the top speed) and the slip (to 1e-9 of the peak's),
# and fixed-point rounds for the acceleration that the load it moves onto the driven axle allows
# (h mu / L < 1 contracts it), until it moves by less than the tolerance.
_HALVINGS = 48
_SLIP_HALVINGS = 30
_LOAD_ROUNDS = 12
_ACCEL_TOLERANCE_M_S2 = 1e-9
# The profile never asks for less than this speed: a stop on the course would make dt = ds / v infinite.
SPEED_MIN_MPS = 0.05


class _Plan(NamedTuple):
    """What the profile plans with, beside the vehicle's and the motor's own parameters."""

    mass_kg: float
    mass_eff_kg: float  # with the rotating inertia seen at the wheels
    gravity: float
    mu: float
    wheelbase_m: float
    cg_height_m: float
    front_share: float  # of the static load on the front axle: (L - l_f) / L
    driven_axle: int
    brake_force_max_n: float
    regen_fraction: float
    drive_share: float
    top_speed_mps: float  # at the motor's speed limit, through the gear


@dataclass(frozen=True)
class LapProfile:
    """The profile along one lap of a track (index 0 the start line, the last point the lap's end)."""

    track: track.Track
    limit_mps: np.ndarray  # the grip limit of the curvature (capped at the motor's top speed)
    flying_mps: np.ndarray  # the periodic lap
    standing_mps: np.ndarray  # the lap from a standing start, joining the flying lap

    def at(self, distance_m: np.ndarray, which: str = "flying") -> np.ndarray:
        """A profile (limit, flying, standing) at run distances, lap after lap."""
        s = np.mod(np.asarray(distance_m, float), self.track.length_m)
        return np.interp(s, self.track.distance_m, getattr(self, f"{which}_mps"))

    def curvature_at(self, distance_m: np.ndarray) -> np.ndarray:
        s = np.mod(np.asarray(distance_m, float), self.track.length_m)
        return np.interp(s, self.track.distance_m, self.track.curvature_per_m)


def _plan(c: Config) -> tuple[_Plan, vehicle.VehicleParams, driveline.DrivelineParams, motor.MotorParams]:
    cy, v = c.cycle, c.vehicle
    vp = vehicle.params(v, c.surface, c.battery)
    dl = driveline.params(c.driveline)
    mp = motor.params(c.motor)
    tp = tyre.params(c)
    inertia = tp.inertia_kg_m2 + tp.undriven_inertia_kg_m2
    plan = _Plan(
        mass_kg=vp.mass_kg,
        mass_eff_kg=vp.mass_kg + inertia / vp.wheel_radius_m**2,
        gravity=vp.gravity_m_s2,
        mu=c.surface.d * cy.grip_share,
        wheelbase_m=v.wheelbase_m,
        cg_height_m=v.cg_height_m,
        front_share=(v.wheelbase_m - v.cg_to_front_axle_m) / v.wheelbase_m,
        driven_axle=tp.driven_axle,
        brake_force_max_n=c.driver.brake_force_max_n,
        regen_fraction=c.driver.regen_fraction,
        drive_share=cy.drive_share,
        top_speed_mps=mp.speed_max_rad_s * vp.wheel_radius_m / dl.gear_ratio,
    )
    return plan, vp, dl, mp


@kernel
def _road_load(v, grade, vp):
    return vehicle.aero_force(v, vp) + vehicle.rolling_force(grade, vp) + vehicle.grade_force(grade, vp)


@kernel
def _traction(v, kappa, grade, accel, p):
    """The largest drive force the driven tyres give beside their lateral force, and whether the free axle
    (the front of a rear drive) carries its own lateral force at that acceleration.

    The lateral force m v^2 kappa is split between the axles as their static loads are (the moments
    about the centre of gravity); the grade and the acceleration move load between them.
    """
    lateral = p.mass_kg * v * v * abs(kappa)
    weight = p.mass_kg * p.gravity * math.cos(grade)
    shift = p.mass_kg * (accel + p.gravity * math.sin(grade)) * p.cg_height_m / p.wheelbase_m
    rear = min(max(weight * (1.0 - p.front_share) + shift, 0.0), weight)
    front = weight - rear
    if p.driven_axle == tyre.DRIVEN_ALL:
        return _ellipse(p.mu * weight, lateral), True
    f_front = lateral * p.front_share
    f_rear = lateral - f_front
    if p.driven_axle == tyre.DRIVEN_REAR:
        driven, free, f_driven, f_free = rear, front, f_rear, f_front
    else:
        driven, free, f_driven, f_free = front, rear, f_front, f_rear
    return _ellipse(p.mu * driven, f_driven), f_free <= p.mu * free


@kernel
def _ellipse(grip, lateral):
    """The longitudinal force the friction ellipse leaves beside a lateral force; past the ellipse, minus the
    excess, so that a speed beyond the grip limit never reads as one the tyres hold."""
    if lateral > grip:
        return grip - lateral
    return math.sqrt(grip * grip - lateral * lateral)


@kernel
def _holds(v, kappa, grade, p, vp):
    drive, free_ok = _traction(v, kappa, grade, 0.0, p)
    return free_ok and drive >= max(_road_load(v, grade, vp), 0.0)


@kernel
def _grip_limit(kappa, grade, p, vp):
    out = np.empty_like(kappa)
    for i in range(kappa.size):
        hi = p.top_speed_mps
        if _holds(hi, kappa[i], grade[i], p, vp):
            out[i] = hi
            continue
        lo = 0.0
        for _ in range(_HALVINGS):
            mid = 0.5 * (lo + hi)
            if _holds(mid, kappa[i], grade[i], p, vp):
                lo = mid
            else:
                hi = mid
        out[i] = lo
    return out


def grip_limit_mps(c: Config, tr: track.Track) -> np.ndarray:
    """At each point of tr, the fastest steady speed whose lateral force and road load c's tyres carry."""
    p, vp, _, _ = _plan(c)
    return _grip_limit(tr.curvature_per_m, tr.grade_rad, p, vp)


@kernel
def _slip(force_share, tp):
    """The driven tyres' slip at which they give force_share of their peak (Magic Formula; rigid: none)."""
    if tp.model == tyre.MODEL_RIGID or force_share <= 0.0:
        return 0.0
    lo = 0.0
    hi = tp.slip_peak
    for _ in range(_SLIP_HALVINGS):
        mid = 0.5 * (lo + hi)
        if tyre.magic_formula(mid, 1.0, tp) < force_share * tp.d:
            lo = mid
        else:
            hi = mid
    return lo


@kernel
def _accel_max(v, kappa, grade, p, vp, dl, mp, tp):
    """The largest acceleration at speed v: the motor's envelope or the grip left, less the road load.

    The motor turns at the driven wheels' speed, which the tyres' slip puts above the vehicle's: near the
    motor's speed limit a few per cent of slip is what its limiter takes off the top speed.
    """
    load = _road_load(v, grade, vp)
    a = 0.0
    drive = 0.0
    for _ in range(_LOAD_ROUNDS):
        grip, free_ok = _traction(v, kappa, grade, a, p)
        driven = _driven_load(grade, a, p)
        slip = _slip(min(drive, grip) / (tp.d * driven) if drive > 0.0 and driven > 0.0 else 0.0, tp)
        omega = driveline.motor_speed(v * (1.0 + slip), dl, vp.wheel_radius_m)
        drive = p.drive_share * driveline.tractive_force(motor.torque_limit_motoring(omega, mp), dl, vp.wheel_radius_m)
        a_next = (min(drive, grip) - load) / p.mass_eff_kg
        if not free_ok and a_next > a:  # the free axle is full: no more load off it
            break
        done = abs(a_next - a) < _ACCEL_TOLERANCE_M_S2
        a = a_next
        if done:
            break
    return a


@kernel
def _driven_load(grade, accel, p):
    """The driven axle's normal load (both axles' for an all-wheel drive)."""
    weight = p.mass_kg * p.gravity * math.cos(grade)
    shift = p.mass_kg * (accel + p.gravity * math.sin(grade)) * p.cg_height_m / p.wheelbase_m
    rear = min(max(weight * (1.0 - p.front_share) + shift, 0.0), weight)
    if p.driven_axle == tyre.DRIVEN_ALL:
        return weight
    return rear if p.driven_axle == tyre.DRIVEN_REAR else weight - rear


@kernel
def _decel_max(v, kappa, grade, p, vp, dl, mp):
    """The largest deceleration at speed v: the four tyres' grip left by the lateral force, at most what the
    brakes give (friction and regeneration), plus the road load."""
    weight = p.mass_kg * p.gravity * math.cos(grade)
    lateral = p.mass_kg * v * v * abs(kappa)
    grip = math.sqrt(max((p.mu * weight) ** 2 - lateral * lateral, 0.0))
    omega = driveline.motor_speed(v, dl, vp.wheel_radius_m)
    regen = motor.torque_limit_generating(omega, mp) * dl.gear_ratio / (dl.efficiency * vp.wheel_radius_m)
    brakes = p.brake_force_max_n + p.regen_fraction * regen
    return (min(grip, brakes) + _road_load(v, grade, vp)) / p.mass_eff_kg


@kernel
def _forward(v0, cap, kappa, grade, ds, p, vp, dl, mp, tp):
    """Accelerating as hard as the vehicle can, under cap; the acceleration at the step's middle (second
    order in ds)."""
    out = np.empty_like(cap)
    out[0] = min(v0, cap[0])
    for i in range(cap.size - 1):
        v = out[i]
        a = _accel_max(v, kappa[i], grade[i], p, vp, dl, mp, tp)
        # at the step's middle speed, never above the grip limit of either end: at the limit the ellipse
        # is full, and a speed past it would read as a deceleration the vehicle need not make
        v_mid = min(math.sqrt(max(v * v + a * ds, 0.0)), cap[i], cap[i + 1])
        a = _accel_max(v_mid, 0.5 * (kappa[i] + kappa[i + 1]), 0.5 * (grade[i] + grade[i + 1]), p, vp, dl, mp, tp)
        out[i + 1] = min(math.sqrt(max(v * v + 2.0 * a * ds, 0.0)), cap[i + 1])
    return out


@kernel
def _backward(v_end, cap, kappa, grade, ds, p, vp, dl, mp):
    """Braking as hard as the vehicle can, under cap, from the end back."""
    out = np.empty_like(cap)
    out[-1] = min(v_end, cap[-1])
    for i in range(cap.size - 1, 0, -1):
        v = out[i]
        b = _decel_max(v, kappa[i], grade[i], p, vp, dl, mp)
        v_mid = min(math.sqrt(v * v + b * ds), cap[i], cap[i - 1])
        b = _decel_max(v_mid, 0.5 * (kappa[i] + kappa[i - 1]), 0.5 * (grade[i] + grade[i - 1]), p, vp, dl, mp)
        out[i - 1] = min(math.sqrt(v * v + 2.0 * b * ds), cap[i - 1])
    return out


def _twice(x: np.ndarray, k: int) -> np.ndarray:
    """Two rounds of a lap's values (its last point the first's) from index k."""
    one = np.roll(x[:-1], -k)
    return np.concatenate([one, one, one[:1]])


def profile(c: Config) -> LapProfile:
    """The grip limit, the flying lap and the standing-start lap of c's track, for c's vehicle."""
    cy = c.cycle
    if not isinstance(cy, TrackCycleConfig):
        raise ConfigError(f"cycle.source={cy.source!r}: expected track for a lap profile")
    tr = track.load(cy.track)
    p, vp, dl, mp = _plan(c)
    tp = tyre.params(c)
    limit = _grip_limit(tr.curvature_per_m, tr.grade_rad, p, vp)
    n = tr.distance_m.size - 1
    ds = tr.length_m / n
    k = int(np.argmin(limit[:-1]))  # the slowest point: the profile there is its grip limit
    cap, kappa, grade = _twice(limit, k), _twice(tr.curvature_per_m, k), _twice(tr.grade_rad, k)
    fwd = _forward(cap[0], cap, kappa, grade, ds, p, vp, dl, mp, tp)[n:]
    bwd = _backward(cap[-1], cap, kappa, grade, ds, p, vp, dl, mp)[: n + 1]
    lap = np.minimum(fwd, bwd)
    flying = np.roll(lap[:-1], k)
    flying = np.append(flying, flying[0])
    slow = np.flatnonzero(flying < SPEED_MIN_MPS)
    if slow.size:
        i = int(slow[0])
        raise ConfigError(
            f"cycle.track ({tr.name}): the vehicle stalls {tr.distance_m[i]:.0f} m from the start "
            f"(grade {math.degrees(tr.grade_rad[i]):.1f} deg): its motor and tyres on surface {c.surface.name} "
            "cannot keep it moving there; expected a course it can drive"
        )
    standing = _forward(0.0, flying, tr.curvature_per_m, tr.grade_rad, ds, p, vp, dl, mp, tp)
    return LapProfile(tr, limit, flying, standing)


def drive(c: Config) -> tuple[DriveCycle, tuple[np.ndarray, np.ndarray], LapProfile]:
    """The drive cycle of c's track (a standing-start lap, then flying laps), its grade table, and the profile.

    With cycle.laps set the cycle covers that many flying laps and cycle.run_on_m more; else flying laps
    until sim.duration_s.
    """
    cy = c.cycle
    lap = profile(c)
    tr = lap.track
    ds = np.diff(tr.distance_m)
    flying_dt = ds / (0.5 * (lap.flying_mps[1:] + lap.flying_mps[:-1]))
    standing_mean = 0.5 * (lap.standing_mps[1:] + lap.standing_mps[:-1])
    standing_dt = ds / standing_mean
    lap_s = float(flying_dt.sum())
    if cy.laps is None:
        flying_laps = max(1, math.ceil(max(c.sim.duration_s - standing_dt.sum(), 0.0) / lap_s) + 1)
        run_on = 0.0
    else:
        flying_laps, run_on = cy.laps, cy.run_on_m
    dts = [standing_dt] + [flying_dt] * flying_laps
    speeds = [lap.standing_mps[:1], lap.standing_mps[1:]] + [lap.flying_mps[1:]] * flying_laps
    if run_on > 0.0:
        m = int(np.searchsorted(tr.distance_m, min(run_on, tr.length_m), side="left"))
        dts.append(flying_dt[:m])
        speeds.append(lap.flying_mps[1 : m + 1])
    t = np.concatenate([[0.0], np.cumsum(np.concatenate(dts))])
    v = np.concatenate(speeds)
    grid = np.arange(int(math.floor(t[-1] / cy.sample_dt_s)) + 1) * cy.sample_dt_s
    cyc = DriveCycle(name=cy.name, time_s=grid, speed_mps=np.interp(grid, t, v), repeat=False)
    grade = _laps(tr.distance_m, tr.grade_rad)
    return cyc, grade, lap
