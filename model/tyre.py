"""Tyre-road contact: Pacejka's Magic Formula, the slip ratio, the axle loads and the wheel's own step.

The longitudinal force of the driven tyres (Pacejka & Besselink, *Tyre and
Vehicle Dynamics*, 2012; the paper's Sec. II-F and its Simscape model):

    F_x = F_z D sin(C atan(B k - E (B k - atan(B k))))

with k the slip ratio of the driven wheels, (omega r - v) / max(|v|, v_th),
and F_z the driven axle's normal load, which the acceleration and the grade
shift between the axles (longitudinal load transfer over the wheelbase).

The driven wheels carry the rotating inertia of everything behind them: the
wheels, and the motor's rotor and the gear through G_r^2. Their slip settles
in milliseconds, a hundred times faster than the loop's step, so the wheel is
stepped implicitly (:func:`contact_step`), in sub-steps of the loop's step
where the shaft speed moves fast (model/timeloop.py): the tyre force held over the step
is the one at the step's end, found by bisection on a monotone residual. A
step is then exact in energy by construction, as vehicle.advance is: the
wheel torque's work over the wheel's angle equals the change of the rotating
kinetic energy, the work done on the vehicle over its distance, and the slip
loss F_x (r angle - distance).
"""

from __future__ import annotations

import math
from typing import NamedTuple

from .config import Config
from .jit import kernel
from .units import RAD_S_PER_RPM
from .vehicle import advance


class TyreParams(NamedTuple):
    model: int  # MODEL_RIGID or MODEL_MAGIC_FORMULA
    b: float  # stiffness factor
    c: float  # shape factor
    d: float  # peak friction coefficient
    e: float  # curvature factor
    slip_speed_min_mps: float  # the slip is referred to at least this speed: no singularity at rest
    inertia_kg_m2: float  # rotating inertia seen at the driven wheels: wheels + (rotor and gear) G_r^2
    undriven_inertia_kg_m2: float  # the free-rolling wheels': it adds (J / r^2) to the mass being accelerated
    cg_height_m: float
    wheelbase_m: float
    cg_to_front_axle_m: float
    driven_axle: int  # DRIVEN_REAR, DRIVEN_FRONT or DRIVEN_ALL
    shaft_speed_step_max_rad_s: float = 0.0  # a loop step moving the shaft by more is taken in wheel sub-steps
    substeps_max: int = 1
    slip_peak: float = math.inf  # where the force peaks (peak_slip): what traction control holds the slip at
    near_peak_step_s: float = math.inf  # the longest wheel sub-step near the peak slip


MODEL_RIGID = 0
MODEL_MAGIC_FORMULA = 1
DRIVEN_REAR = 0
DRIVEN_FRONT = 1
DRIVEN_ALL = 2
_DRIVEN = {"rear": DRIVEN_REAR, "front": DRIVEN_FRONT, "all": DRIVEN_ALL}


def params(c: Config) -> TyreParams:
    """The contact of c's tyres on c's surface; rigid tyres carry no inertia (the paper's model)."""
    v, s = c.vehicle, c.surface
    driven = _DRIVEN[v.driven_axle]
    if c.tyre.model == "rigid":
        return TyreParams(
            MODEL_RIGID, s.b, s.c, s.d, s.e, 1.0, 0.0, 0.0, v.cg_height_m, v.wheelbase_m, v.cg_to_front_axle_m, driven
        )
    wheels_driven = 4 if driven == DRIVEN_ALL else 2
    inertia = wheels_driven * v.wheel_inertia_kg_m2 + c.motor.rotor_inertia_kg_m2 * c.driveline.gear_ratio**2
    mf = TyreParams(MODEL_MAGIC_FORMULA, s.b, s.c, s.d, s.e, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, driven)
    return TyreParams(
        MODEL_MAGIC_FORMULA,
        s.b,
        s.c,
        s.d,
        s.e,
        c.tyre.slip_speed_min_mps,
        inertia,
        (4 - wheels_driven) * v.wheel_inertia_kg_m2,
        v.cg_height_m,
        v.wheelbase_m,
        v.cg_to_front_axle_m,
        driven,
        c.tyre.shaft_speed_step_max_rpm * RAD_S_PER_RPM,
        c.tyre.substeps_max,
        peak_slip(mf) if s.c > 1.0 else math.inf,  # C <= 1: the force rises with the slip all the way
        c.tyre.near_peak_step_s,
    )


def mass_with_free_wheels_kg(mass_kg: float, radius_m: float, p: TyreParams) -> float:
    """The mass the road forces accelerate: the vehicle's and the free-rolling wheels' inertia / r^2."""
    return mass_kg + p.undriven_inertia_kg_m2 / (radius_m * radius_m)


# Halvings of peak_slip's bisection: to rounding.
_HALVINGS = 60
# The implicit tyre force: found to this (N), in at most this many regula falsi steps (about ten are needed).
_FORCE_TOLERANCE_N = 1e-9
_ITERATIONS = 60


@kernel
def magic_formula(slip, normal_load_n, p):
    """F_x (N) of the driven tyres at a slip ratio and a normal load; odd in the slip."""
    bk = p.b * slip
    return normal_load_n * p.d * math.sin(p.c * math.atan(bk - p.e * (bk - math.atan(bk))))


@kernel
def slip_ratio(wheel_speed_mps, speed_mps, p):
    """(omega r - v) / max(|v|, v_th): positive when driving, -1 for a locked wheel."""
    return (wheel_speed_mps - speed_mps) / max(abs(speed_mps), p.slip_speed_min_mps)


@kernel
def driven_load(mass_kg, gravity_m_s2, grade_rad, accel_m_s2, p):
    """Normal load (N) on the driven tyres: the static share plus the longitudinal load transfer.

    Moments about the front contact patch, aerodynamic moments neglected:
    F_z,rear L = m g cos(grade) l_f + m (a + g sin(grade)) h.
    """
    return _load(mass_kg, gravity_m_s2 * math.cos(grade_rad), gravity_m_s2 * math.sin(grade_rad), accel_m_s2, p)


@kernel
def _load(mass_kg, g_cos, g_sin, accel_m_s2, p):
    """driven_load with the grade's cosine and sine taken once per step."""
    weight = mass_kg * g_cos
    if p.driven_axle == DRIVEN_ALL:
        return weight
    rear = (weight * p.cg_to_front_axle_m + mass_kg * (accel_m_s2 + g_sin) * p.cg_height_m) / p.wheelbase_m
    rear = min(max(rear, 0.0), weight)  # past these the vehicle would tip over
    return rear if p.driven_axle == DRIVEN_REAR else weight - rear


@kernel
def peak_slip(p):
    """The slip ratio at which the Magic Formula peaks (D F_z), for C > 1: C atan(...) = pi / 2."""
    target = math.tan(0.5 * math.pi / p.c)
    lo = 0.0
    hi = 1.0
    while hi * p.b - p.e * (hi * p.b - math.atan(hi * p.b)) < target and hi < 1e6:
        hi *= 2.0
    for _ in range(_HALVINGS):
        mid = 0.5 * (lo + hi)
        bk = p.b * mid
        if bk - p.e * (bk - math.atan(bk)) < target:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


@kernel
def _trial(force, speed, wheel, wheel_torque, drive_n, resist_n, mass_kg, mass_eff, g_cos, g_sin, dt, radius, p):
    """A held tyre force's step, and how far the force is from what the tyre gives at the step's end.

    Returns (residual F - F_x(slip, load), new speed, distance, new wheel speed, wheel angle, load).
    The residual rises with F wherever the tyre is below its peak.
    """
    v1, ds = advance(speed, force + drive_n, resist_n, dt, mass_eff)
    w1 = wheel + dt * (wheel_torque - radius * force) / p.inertia_kg_m2
    load = _load(mass_kg, g_cos, g_sin, (v1 - speed) / dt, p)
    residual = force - magic_formula(slip_ratio(max(w1, 0.0) * radius, v1, p), load, p)
    return residual, v1, ds, w1, 0.5 * (wheel + w1) * dt, load


@kernel
def contact_step(speed, wheel, wheel_torque, drive_n, resist_n, mass_kg, gravity_m_s2, grade_rad, dt, radius, p):
    """One implicit step of vehicle and driven wheels under a wheel torque held over it.

    speed (m/s) and wheel (rad/s) at the start; drive_n are the pushing road
    forces other than the tyre's (minus aero and grade), resist_n the ones
    that only hold (rolling resistance, brakes), as for vehicle.advance.
    Returns (F_x, new speed, distance, new wheel speed, wheel angle, normal
    load, wheel torque applied): F_x is the tyre force at the step's end slip
    and load, held over the step. A braking torque that would turn the wheel
    backwards locks it instead: the wheel stops, and the torque applied is
    what stops it in the step, no more (the drive cannot push a locked wheel).

    The force is the root of the residual within +-(1.2 D m g + |T| / r), by
    the Illinois variant of regula falsi: bracketed like bisection, but some
    ten evaluations instead of sixty. At rest, with a torque the grip
    holds and nothing pushing harder than what holds the vehicle, the step
    is exactly nothing. The step's energy closes whatever the
    root's accuracy, since the wheel and the vehicle are stepped under the
    same held force; the accuracy only sets how well F_x obeys the tyre law.
    """
    mass_eff = mass_kg + p.undriven_inertia_kg_m2 / (radius * radius)
    if speed == 0.0 and wheel == 0.0:
        # At rest, static grip holds the wheel against its torque while what holds the vehicle (brakes,
        # rolling resistance) holds it against that force: nothing moves, no work is done.
        load = driven_load(mass_kg, gravity_m_s2, grade_rad, 0.0, p)
        grip = wheel_torque / radius
        if abs(grip) <= p.d * load and grip + drive_n <= resist_n:
            return grip, 0.0, 0.0, 0.0, 0.0, load, wheel_torque
    g_cos = gravity_m_s2 * math.cos(grade_rad)
    g_sin = gravity_m_s2 * math.sin(grade_rad)
    # The bracket starts around the force that would turn wheel and vehicle together (no slip), and
    # widens until the residual changes sign: a few evaluations, not the sixty of a bisection.
    bound = 1.2 * p.d * mass_kg * gravity_m_s2 + abs(wheel_torque) / radius
    accel = (wheel_torque / radius + drive_n - resist_n) / (mass_eff + p.inertia_kg_m2 / (radius * radius))
    guess = min(max(wheel_torque / radius - p.inertia_kg_m2 * accel / radius, -bound), bound)
    width = 0.05 * abs(guess) + 10.0
    a, b = max(guess - width, -bound), min(guess + width, bound)
    fa = _trial(a, speed, wheel, wheel_torque, drive_n, resist_n, mass_kg, mass_eff, g_cos, g_sin, dt, radius, p)[0]
    while fa > 0.0 and a > -bound:
        a = max(a - 4.0 * width, -bound)
        width *= 4.0
        fa = _trial(a, speed, wheel, wheel_torque, drive_n, resist_n, mass_kg, mass_eff, g_cos, g_sin, dt, radius, p)[0]
    fb = _trial(b, speed, wheel, wheel_torque, drive_n, resist_n, mass_kg, mass_eff, g_cos, g_sin, dt, radius, p)[0]
    while fb < 0.0 and b < bound:
        b = min(b + 4.0 * width, bound)
        width *= 4.0
        fb = _trial(b, speed, wheel, wheel_torque, drive_n, resist_n, mass_kg, mass_eff, g_cos, g_sin, dt, radius, p)[0]
    tol = _FORCE_TOLERANCE_N
    side = 0
    for _ in range(_ITERATIONS):
        c = b - fb * (b - a) / (fb - fa)
        fc = _trial(c, speed, wheel, wheel_torque, drive_n, resist_n, mass_kg, mass_eff, g_cos, g_sin, dt, radius, p)[0]
        if fc > 0.0:
            b, fb = c, fc
            if side == 1:
                fa *= 0.5  # the Illinois step: the end that stays put counts half
            side = 1
        elif fc < 0.0:
            a, fa = c, fc
            if side == -1:
                fb *= 0.5
            side = -1
        else:
            a = b = c
        if b - a < tol or abs(fc) < tol:
            break
    force = c
    _r, v1, ds, w1, angle, load = _trial(
        force, speed, wheel, wheel_torque, drive_n, resist_n, mass_kg, mass_eff, g_cos, g_sin, dt, radius, p
    )
    if w1 < 0.0:
        w1 = 0.0
        angle = 0.5 * wheel * dt
        wheel_torque = radius * force - p.inertia_kg_m2 * wheel / dt
    return force, v1, ds, w1, angle, load, wheel_torque
