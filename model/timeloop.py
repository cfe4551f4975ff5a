"""The time loop: driver -> motor -> pack -> vehicle, one fixed step at a time.

This is the only place where the subsystems meet. The loop is compiled with
numba because a 1000 s run at 0.1 s with 320 individually simulated cells is
3.2 million cell-steps; an interpreted loop would spend ~100x longer in
bookkeeping than in physics.

Order within a step (all forces from the state at the start of the step,
held over it):
  1. the driver: feed-forward of the reference plus PID on the speed error
     -> wheel-force demand (traction or braking), or the brakes held at a stop;
  2. motor torque command within the envelope of Eq. (7), then the torque lag;
  3. friction brake for the braking the motor did not take; Eq. (1) gives the
     speed at the end of the step and the distance travelled in it; the
     drive's DC power for that shaft work, and the pack current from the
     closed-form quadratic; if the cells cannot carry it, the torque is
     derated to what they can. On Magic Formula tyres the wheel and the
     shaft settle in milliseconds: a step that moves the shaft speed by more
     than tyre.shaft_speed_step_max_rpm is taken in wheel sub-steps
     (_wheel_motion), each with the lag, the drag and the drive's limits read
     at the speed its shaft reaches; the pack carries their mean current;
  4. every cell advances under its own current; every energy flow is booked
     as force x distance travelled (or torque x shaft angle), so that
     kinetic energy + work + losses = battery energy holds in every step,
     whatever its length (vehicle.advance).
"""

from __future__ import annotations

import functools
import logging
import math
import time
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from . import balancing, battery, cycle, driveline, driver, lap_profile, motor, thermal, tyre, vehicle
from .battery import LIMIT_NONE, LIMIT_POWER, LIMIT_REGEN, LIMIT_TEMPERATURE
from .config import Config
from .configure import to_config
from .jit import first_call, inline_kernel, kernel, variant
from .units import C_PER_AH

log = logging.getLogger("model")

# Recorded signals: one record (a row of named fields) per output step.
SIGNALS = (
    "time_s",
    "speed_ref_mps",
    "speed_mps",
    "motor_speed_rad_s",
    "distance_m",
    "grade_rad",
    "soc",
    "pack_voltage_v",
    "pack_current_a",
    "pack_power_w",
    "motor_torque_nm",
    "tractive_force_n",
    "brake_force_n",
    "energy_j",
    "charge_c",
    "cell_voltage_min_v",
    "cell_voltage_max_v",
    "cell_soc_min",
    "cell_soc_max",
    "cell_temperature_min_k",
    "cell_temperature_max_k",
    "limit",
)
SIGNAL = np.dtype([(name, np.float64) for name in SIGNALS])

# Energy accumulators (J, C or s), the terms of the energy balance: one record, added to by name.
ACCUMULATORS = (
    "terminal_j",
    "traction_j",
    "regen_j",
    "charge_c",
    "aero_j",
    "rolling_j",
    "grade_j",
    "brake_j",
    "gear_loss_j",
    "motor_loss_j",
    "wiring_loss_j",
    "cell_ohmic_loss_j",
    "cell_polarisation_j",
    "chemical_flow_j",
    "shaft_j",
    "wheel_j",
    "slip_loss_j",
    "rotation_j",
    "balancing_j",
    "cell_heat_j",
    "reversible_heat_j",
    "coolant_heat_j",
    "derated_s",
    "regen_limited_s",
    "shaft_speed_peak_rad_s",  # the peaks within the steps (over wheel sub-steps), for the run checks
    "drive_power_peak_w",
    "pack_current_peak_a",
)
ACCUMULATOR = np.dtype([(name, np.float64) for name in ACCUMULATORS])

# Per-module signals, recorded with each row.
MODULE_SIGNALS = ("soc", "voltage_v", "current_a", "temperature_k")
MODULE = np.dtype([(name, np.float64) for name in MODULE_SIGNALS])

CUTOFF_NONE = 0
STOP_DISTANCE = -10  # run(stop_distance_m=...): the distance reached; not a limit of battery.LIMIT_*


@inline_kernel
def _record(sig, mod, row, acc, pack, soc_low, soc_high, v_module, charge_module, t_module, module_capacity):
    """Complete row (which holds the loop's signals after the last step) with the pack's.

    The pack's step (a PackStep, scalars only) already holds what the record
    needs of every group, summed while advance() had each group at hand. It
    takes the arrays it reads, not the pack's tuples: numba copies a tuple
    argument whole into every call.
    """
    now = sig[row]
    now.energy_j = acc.terminal_j
    now.charge_c = acc.charge_c
    now.soc = pack.soc_pack
    now.cell_soc_min = soc_low
    now.cell_soc_max = soc_high
    now.cell_voltage_min_v = pack.v_group_min_v
    now.cell_voltage_max_v = pack.v_group_max_v
    now.cell_temperature_min_k = pack.t_min_k
    now.cell_temperature_max_k = pack.t_max_k
    for m in range(module_capacity.size):
        rec = mod[row, m]
        rec.soc = charge_module[m] / module_capacity[m]
        rec.voltage_v = v_module[m]
        rec.current_a = now.pack_current_a
        rec.temperature_k = t_module[m]


@kernel
def _record_cells(cells, groups, row, state, w, group_capacity):
    """Every cell's and group's state into row (sim.record_cells)."""
    n_g, n_p = state.soc.shape
    for g in range(n_g):
        groups[0, row, g] = w.v_group[g]
        groups[1, row, g] = w.charge_group[g] / group_capacity[g]
        for j in range(n_p):
            cells[0, row, g, j] = w.i[g, j]
            cells[1, row, g, j] = w.v_group[g]
            cells[2, row, g, j] = state.soc[g, j]
            cells[3, row, g, j] = state.throughput[g, j]


@kernel
def _grade_at(dist, grade_dist, grade_rad):
    if grade_dist.size == 1:
        return grade_rad[0]
    return np.interp(dist, grade_dist, grade_rad)


class Motion(NamedTuple):
    """What a motor torque held over one step does."""

    torque_nm: float  # the motor torque applied (over wheel sub-steps: the shaft work / the shaft angle)
    tyre_force_n: float  # the road's push on the vehicle; what the gear delivers, for rigid tyres
    brake_force_n: float
    speed_mps: float  # at the end of the step
    distance_m: float
    wheel_speed_rad_s: float  # of the driven wheels, at the end of the step
    motor_angle_rad: float  # the shaft's angle over the step
    wheel_work_j: float  # what the gear delivers at the wheels over the step
    slip_loss_j: float  # tyre force x (wheel rim travel - distance)
    power_w: float  # the drive's DC power
    aero_force_n: float  # the drag whose work over the distance is the step's (read per wheel sub-step)
    lag_nm: float  # the torque loop's state at the end of the step (wheel sub-steps; rigid: the loop's own)
    shaft_speed_peak_rad_s: float  # the fastest the shaft turned in the step
    drive_power_peak_w: float  # the largest mechanical drive power of the step (of a sub-step, over its angle)
    dc_power_peak_w: float  # the largest DC power the drive draws in the step (of a sub-step)


@inline_kernel
def _motion(torque, demand, v, wheel, f_aero, f_grade, f_roll, grade, dt, vp, dl, mp, dp, tyre_p):
    """What a motor torque held over the step does to a vehicle on rigid tyres (Eq. 1, 2).

    The friction brakes take the braking the motor did not, on the vehicle.
    The drive's DC power is taken at the shaft's mean speed over the step
    (its angle / dt), so the energy the pack pays is the shaft work the step
    really does.
    """
    f_wheel = driveline.tractive_force(torque, dl, vp.wheel_radius_m)
    f_brake = 0.0
    if demand < 0.0:
        f_brake = min(max(f_wheel - demand, 0.0), dp.brake_force_max_n)
    v_new, ds = vehicle.advance(v, f_wheel - f_aero - f_grade, f_roll + f_brake, dt, vp.mass_kg)
    omega_mean = driveline.motor_speed(ds / dt, dl, vp.wheel_radius_m)
    power = motor.electrical_power(torque, omega_mean, mp)
    return Motion(
        torque,
        f_wheel,
        f_brake,
        v_new,
        ds,
        v_new / vp.wheel_radius_m,
        driveline.motor_speed(ds, dl, vp.wheel_radius_m),
        f_wheel * ds,
        0.0,
        power,
        f_aero,
        torque,
        max(driveline.motor_speed(v, dl, vp.wheel_radius_m), driveline.motor_speed(v_new, dl, vp.wheel_radius_m)),
        torque * omega_mean,
        power,
    )


# "Near the peak": a slip past this share of the tyre's peak slip.
_NEAR_PEAK = 0.5

# Halvings of the search for the torque the drive's limit allows at the shaft speed a step reaches:
# the motor's torque to 1e-10 of its peak.
_LIMIT_HALVINGS = 34
# The wheel sub-step's search for that torque (and traction control's) ends on a bracket as narrow as
# _LIMIT_HALVINGS halvings leave, in at most this many evaluations: a bisection step follows any three
# that did not halve the bracket, so it never takes more than four times the bisection's.
_LIMIT_SEARCH_STEPS = 4 * _LIMIT_HALVINGS


@inline_kernel
def _contact(torque, demand, v, wheel, f_aero, f_grade, f_roll, grade, dt, vp, dl, mp, dp, tyre_p):
    """One implicit step of vehicle and driven wheels (tyre.contact_step) under a motor torque held over it.

    Returns (F_x, new speed, distance, new wheel speed, wheel angle, motor torque applied, brake force).
    """
    radius = vp.wheel_radius_m
    f_wheel = driveline.tractive_force(torque, dl, radius)
    f_brake = 0.0
    if demand < 0.0:
        f_brake = min(max(f_wheel - demand, 0.0), dp.brake_force_max_n)
    f_x, v_new, ds, w_new, wheel_angle, _load, t_wheel = tyre.contact_step(
        v,
        wheel,
        f_wheel * radius,
        -f_aero - f_grade,
        f_roll + f_brake,
        vp.mass_kg,
        vp.gravity_m_s2,
        grade,
        dt,
        radius,
        tyre_p,
    )
    if t_wheel != f_wheel * radius:  # a locked wheel took less braking torque than asked
        torque = driveline.motor_torque_for_force(t_wheel / radius, dl, radius)
    return f_x, v_new, ds, w_new, wheel_angle, torque, f_brake


@kernel
def _wheel_substep(torque, demand, v, wheel, f_aero, f_grade, f_roll, grade, h, vp, dl, mp, dp, tyre_p, hint):
    """A wheel sub-step of h under a motor torque asked, within the drive's limits at the speed it reaches.

    The generating limit is read at the start; a motoring torque that would
    take the shaft past the speed at which its limit (Eq. 7 and the speed
    limiter's taper) allows that torque is brought down, by a bracketed search
    (_margin), to the largest the limit allows at the speed it then reaches: the limiter holds
    its speed without overshoot, and the power P_max / omega is never
    exceeded at the step's end speed. Traction control brings it down the same
    way to the largest that leaves the slip at the tyre's peak. Returns the
    contact (_contact), the wheel speed the torque asked would have reached,
    and whether traction control held the slip. hint, the torque the sub-step
    before was brought down to (or nothing, -1), is where the search looks first:
    held at the tyre's peak or the limiter, it barely moves from one sub-step to the next.
    """
    gear = dl.gear_ratio
    omega = wheel * gear
    t = min(max(torque, -motor.torque_limit_generating(omega, mp)), motor.torque_limit_motoring(omega, mp))
    r = _contact(t, demand, v, wheel, f_aero, f_grade, f_roll, grade, h, vp, dl, mp, dp, tyre_p)
    free = r[3]
    gripping = (
        dp.traction_control and t > 0.0 and tyre.slip_ratio(free * vp.wheel_radius_m, r[1], tyre_p) > tyre_p.slip_peak
    )
    if t <= 0.0:
        return r, free, gripping
    # the slip is weighed in torque, the torque asked per peak slip; 0: no slip to hold (a tyre whose
    # force rises with the slip all the way has no peak)
    scale = t / tyre_p.slip_peak if dp.traction_control and tyre_p.slip_peak < math.inf else 0.0
    m_hi = _margin(t, r[1], r[3], scale, vp, dl, mp, dp, tyre_p)
    if m_hi >= 0.0:
        return r, free, gripping
    # The largest torque in [0, t] with a margin >= 0, by the Illinois variant of regula falsi on the
    # margin, bracketed as a bisection is and ending on the same width, in 3 to 12 evaluations instead
    # of the bisection's 35; the torque kept is the bracket's allowed end.
    lo = 0.0
    hi = t
    r = _contact(lo, demand, v, wheel, f_aero, f_grade, f_roll, grade, h, vp, dl, mp, dp, tyre_p)
    m_lo = _margin(lo, r[1], r[3], scale, vp, dl, mp, dp, tyre_p)
    if m_lo < 0.0:  # not even no torque is allowed: none is applied
        return r, free, gripping
    width_end = math.ldexp(t, -_LIMIT_HALVINGS)
    side = 0
    halve = False
    widths = (t, t, t)  # the bracket's width before each of the last three steps
    for _ in range(_LIMIT_SEARCH_STEPS):
        width = hi - lo
        if width <= width_end:
            break
        if hint > 0.0:
            mid = hint
            hint = -1.0
        elif halve:
            mid = 0.5 * (lo + hi)
        else:
            mid = hi - m_hi * width / (m_hi - m_lo)
        # a point found next to the root closes the bracket with the next, not with a crawl of the far end
        mid = min(max(mid, lo + 0.5 * width_end), hi - 0.5 * width_end)
        r_mid = _contact(mid, demand, v, wheel, f_aero, f_grade, f_roll, grade, h, vp, dl, mp, dp, tyre_p)
        m_mid = _margin(mid, r_mid[1], r_mid[3], scale, vp, dl, mp, dp, tyre_p)
        if m_mid >= 0.0:
            lo, m_lo, r = mid, m_mid, r_mid
            if side == -1:
                m_hi *= 0.5  # the end that stays put a second time counts half
            side = -1
        else:
            hi, m_hi = mid, m_mid
            if side == 1:
                m_lo *= 0.5
            side = 1
        halve = hi - lo > 0.5 * widths[0]  # three steps that did not halve it: the next one does
        widths = (widths[1], widths[2], width)
    return r, free, gripping


@inline_kernel
def _margin(torque, speed, wheel, scale, vp, dl, mp, dp, tyre_p):
    """How far a motoring torque is within the drive's limit at the shaft speed it reached (N m) and, with
    traction control (scale > 0), the driven tyres' slip within their peak, weighed by scale (N m per unit
    of slip): the lesser of the two, >= 0 where the torque is allowed."""
    margin = motor.torque_limit_motoring(wheel * dl.gear_ratio, mp) - torque
    if scale > 0.0:
        slip = tyre.slip_ratio(wheel * vp.wheel_radius_m, speed, tyre_p)
        margin = min(margin, scale * (tyre_p.slip_peak - slip))
    return margin


@kernel
def _wheel_motion(t_cmd, t_lag, cap_lo, cap_hi, demand, v, wheel, f_grade, f_roll, grade, dt, vp, dl, mp, dp, tyre_p):
    """What the motor command does over the step on Magic Formula tyres, in wheel sub-steps where it must.

    The wheel's slip and the shaft settle in milliseconds: a step whose shaft
    speed moves by more than tyre_p.shaft_speed_step_max_rad_s is taken again in
    as many equal sub-steps as keep each within it (at most tyre_p.substeps_max).
    Each sub-step advances the torque loop's lag (its exact mean over the
    sub-step, as the loop does over a step), reads the drive's limits at the
    shaft speed it reaches (_wheel_substep) and the drag at its own speed;
    a step that ends with the slip past half the tyre's peak slip, or in
    which traction control holds it at the peak, is taken in sub-steps of at
    most tyre.near_peak_step_s (as is a start from rest while the torque rises),
    and clips the torque to [cap_lo, cap_hi] (the pack's derating). The step's
    flows are the sums of the sub-steps', so its energy closes as each
    sub-step's does.
    """
    gear = dl.gear_ratio
    n = 1
    while True:
        h = dt / n
        lag, lag_mean = driveline.lag_factors(h, dl)
        vs = v
        ws = wheel
        tl = t_lag
        shaft = 0.0
        angle = 0.0
        energy = 0.0
        work = 0.0
        slip = 0.0
        push = 0.0
        brake = 0.0
        drag = 0.0
        dist = 0.0
        t = 0.0
        f_x = 0.0
        f_b = 0.0
        f_a = 0.0
        free = 0.0
        gripping = False
        hint = -1.0
        w_peak = ws * gear
        p_peak = 0.0
        dc_peak = -math.inf
        for _ in range(n):
            f_a = vehicle.aero_force(vs, vp)
            t_ask = min(max(t_cmd + (tl - t_cmd) * lag_mean, cap_lo), cap_hi)
            (f_x, v1, ds, w1, wheel_angle, t, f_b), free, gripping = _wheel_substep(
                t_ask, demand, vs, ws, f_a, f_grade, f_roll, grade, h, vp, dl, mp, dp, tyre_p, hint
            )
            hint = t if t < t_ask else -1.0  # brought down: the next sub-step's search starts there
            shaft_angle = wheel_angle * gear
            omega1 = w1 * gear
            tl = t_cmd + (tl - t_cmd) * lag
            tl = min(max(tl, -motor.torque_limit_generating(omega1, mp)), motor.torque_limit_motoring(omega1, mp))
            tl = min(max(tl, cap_lo), cap_hi)
            t_wheel = driveline.tractive_force(t, dl, vp.wheel_radius_m) * vp.wheel_radius_m
            shaft += t * shaft_angle
            angle += shaft_angle
            p_dc = motor.electrical_power(t, shaft_angle / h, mp)
            energy += p_dc * h
            dc_peak = max(dc_peak, p_dc)
            work += t_wheel * wheel_angle
            slip += f_x * (vp.wheel_radius_m * wheel_angle - ds)
            push += f_x * ds
            brake += f_b * ds
            drag += f_a * ds
            dist += ds
            w_peak = max(w_peak, omega1)
            p_peak = max(p_peak, t * shaft_angle / h)
            vs = v1
            ws = w1
        move = abs(ws - wheel) * gear
        if ws == 0.0 and vs == 0.0:
            # held at a standstill by a limit over the whole step (traction control): within the step the
            # wheel would turn, so the step is judged by how far the torque asked would move it
            move = max(move, (min(free, mp.speed_max_rad_s / gear) - wheel) * gear)
        # near the tyre's peak one implicit step has two roots, gripping and spinning: there the step is taken
        # in sub-steps of at most tyre_p.near_peak_step_s, as it is where traction control holds the slip at it
        near_peak = gripping or tyre.slip_ratio(ws * vp.wheel_radius_m, vs, tyre_p) > _NEAR_PEAK * tyre_p.slip_peak
        # a start from rest while the torque rises: held over the whole step, the torque the lag reaches
        # by its end would meet the tyre at once, not as the vehicle's load transfer builds
        near_peak = near_peak or (v == 0.0 and wheel == 0.0 and tl != t_lag)
        n_peak = int(math.ceil(dt / tyre_p.near_peak_step_s - 1e-9)) if near_peak else 1
        if n > 1 or tyre_p.substeps_max <= 1 or (move <= tyre_p.shaft_speed_step_max_rad_s and n_peak == 1):
            break
        n = min(max(int(math.ceil(move / tyre_p.shaft_speed_step_max_rad_s)), n_peak), tyre_p.substeps_max)
    if dist > 0.0:
        f_x, f_b, f_a = push / dist, brake / dist, drag / dist
    torque = shaft / angle if angle != 0.0 else t
    return Motion(torque, f_x, f_b, vs, dist, ws, angle, work, slip, energy / dt, f_a, tl, w_peak, p_peak, dc_peak)


@kernel
def _power_max(e_pack, r_pack):
    """The most the pack can deliver, E^2/4r (W)."""
    return e_pack * e_pack / (4.0 * r_pack)


@kernel
def _allowed_torque(
    t_want, demand, v, wheel, f_aero, f_grade, f_roll, grade, dt, vp, dl, mp, dp, tyre_p, e_pack, r_pack, i_min, i_max
):
    """The torque nearest t_want, between 0 and t_want, whose current the cells allow.

    The DC power depends on the torque through the shaft speed too, so the
    bound is found by bisection, not by inverting the loss model; 50 halvings
    resolve the torque to rounding. It runs only in the steps the pack limits.
    """
    lo = 0.0
    hi = t_want
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        p = _motion(mid, demand, v, wheel, f_aero, f_grade, f_roll, grade, dt, vp, dl, mp, dp, tyre_p).power_w
        i = battery.current_for_power(p, e_pack, r_pack)
        if i_min <= i <= i_max and p <= _power_max(e_pack, r_pack):
            lo = mid
        else:
            hi = mid
    return lo


@kernel
def _limited_torque(t_want, demand, v, f_aero, f_grade, f_roll, grade, dt, vp, dl, mp, dp, tyre_p):
    """Rigid tyres: the largest motoring torque up to t_want that the drive's limit allows at the shaft
    speed the step ends at (by bisection, as _wheel_substep does for a wheel sub-step)."""
    lo = 0.0
    hi = t_want
    for _ in range(_LIMIT_HALVINGS):
        mid = 0.5 * (lo + hi)
        v_end = _motion(mid, demand, v, 0.0, f_aero, f_grade, f_roll, grade, dt, vp, dl, mp, dp, tyre_p).speed_mps
        if motor.torque_limit_motoring(driveline.motor_speed(v_end, dl, vp.wheel_radius_m), mp) >= mid:
            lo = mid
        else:
            hi = mid
    return lo


@kernel
def _allowed_cap(
    t_want,
    t_cmd,
    t_lag,
    demand,
    v,
    wheel,
    f_grade,
    f_roll,
    grade,
    dt,
    vp,
    dl,
    mp,
    dp,
    tyre_p,
    e_pack,
    r_pack,
    i_min,
    i_max,
):
    """_allowed_torque for wheel sub-steps: the cap on every sub-step's torque, between 0 and t_want."""
    lo = 0.0
    hi = t_want
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        cap_lo, cap_hi = (-math.inf, mid) if t_want >= 0.0 else (mid, math.inf)
        p = _wheel_motion(
            t_cmd, t_lag, cap_lo, cap_hi, demand, v, wheel, f_grade, f_roll, grade, dt, vp, dl, mp, dp, tyre_p
        )
        i = battery.current_for_power(p.power_w, e_pack, r_pack)
        if i_min <= i <= i_max and p.power_w <= _power_max(e_pack, r_pack):
            lo = mid
        else:
            hi = mid
    return (-math.inf, lo) if t_want >= 0.0 else (lo, math.inf)


# The pack _loop drives, constants of each compiled loop (loop_for): these are the paper's pack, the
# isothermal first-order one, and the names _loop reads them by.
LUMPED = False  # battery.thermal.model=lumped: a temperature per cell, which derates the pack
PACK_STEP = battery.advance  # the pack's compiled step, battery.pack_step


def _loop(
    v_ref,
    grade_dist,
    grade_rad,
    dt,
    n_steps,
    every,
    cutoff_stop,
    stop_distance,
    vp,
    dl,
    mp,
    dp,
    tyre_p,
    pp,
    hp,
    state,
    w,
    sig,
    mod,
    cells,
    groups,
    acc,
):
    """Run up to n_steps, or until the distance reaches stop_distance; return (steps done, rows written,
    cut-off reason, the driven wheels' speed).

    `acc` (an ACCUMULATOR record) books the energy flows. Each step writes
    what it applied and where it left the vehicle into `now`, the next row of
    `sig`; a recorded step completes that row with the pack's signals and
    moves on to the next, so a row is never copied.
    """
    rigid = tyre_p.model == tyre.MODEL_RIGID
    track_cells = cells.shape[1] > 0  # cell currents and throughput are only read by the record of every cell
    grade_varies = grade_dist.size > 1
    v = 0.0
    dist = 0.0
    integral = 0.0
    deriv = 0.0
    err_prev = 0.0
    t_lag = 0.0  # the torque loop's state
    # The torque loop is a first-order lag under a command held over the step:
    # its state at the end of the step decays by `lag`, and the torque the step
    # applies is the lag's exact mean over the step, which decays by `lag_mean`
    # (as the RC branch of the cells is integrated), so the step's work does not
    # depend on how the lag compares with the step.
    lag, lag_mean = driveline.lag_factors(dt, dl)
    gear = dl.gear_ratio
    decay = driver.derivative_decay(dt, dp)

    # t = 0: at rest, no current; the terminal voltage is the open-circuit one.
    pack = battery.rest(state, pp, dt, w, hp)
    e_pack, r_pack, soc_pack = pack.e_pack_v, pack.r_pack_ohm, pack.soc_pack
    soc_low, soc_high = battery.soc_extremes(state.soc_flat)
    omega = 0.0
    wheel_speed = 0.0  # of the driven wheels (tyre=magic_formula; rigid wheels turn with v / r)
    grade = _grade_at(0.0, grade_dist, grade_rad)
    f_grade = vehicle.grade_force(grade, vp)
    f_roll = vehicle.rolling_force(grade, vp)
    row = 0
    now = sig[row]  # the record that the steps write their signals into, until it is kept
    now.speed_ref_mps = v_ref[0]
    now.grade_rad = grade
    now.pack_voltage_v = pack.terminal_v
    now.limit = LIMIT_NONE
    reason = CUTOFF_NONE
    n = 0
    while True:
        # Keep the row (t = 0, then every `every` steps), and the last completed step of a run that stops
        # early unless it was kept already, so that the series ends where the run did.
        due = n % every == 0 if reason == CUTOFF_NONE else n % every != 0
        if due:
            _record(
                sig,
                mod,
                row,
                acc,
                pack,
                soc_low,
                soc_high,
                w.v_module,
                w.charge_module,
                w.t_module,
                pp.module_capacity_c,
            )
            if track_cells:
                _record_cells(cells, groups, row, state, w, pp.group_capacity_c)
            row += 1
        if reason != CUTOFF_NONE or n == n_steps:
            break
        if dist >= stop_distance:
            reason = STOP_DISTANCE  # as a cut-off: the row of the step that got there is kept, then the run ends
            continue
        if due:
            now = sig[row]
        f_aero = vehicle.aero_force(v, vp)

        # 1. driver
        err = v_ref[n] - v
        t_mot = motor.torque_limit_motoring(omega, mp)
        t_gen = motor.torque_limit_generating(omega, mp)
        f_max = driveline.tractive_force(t_mot, dl, vp.wheel_radius_m)
        f_min = -(dp.brake_force_max_n - driveline.tractive_force(-t_gen, dl, vp.wheel_radius_m))
        if driver.holding(v, v_ref[n + 1]):
            demand = f_min
            integral = 0.0
            deriv = 0.0
        else:
            ff = driver.feedforward(v_ref[n], v_ref[n + 1], f_aero + f_grade + f_roll, vp.mass_kg, dt, dp)
            demand, integral, deriv = driver.pid_step(err, err_prev, integral, deriv, ff, f_min, f_max, dt, decay, dp)
        err_prev = err

        # 2. motor torque command and lag
        if demand >= 0.0:
            t_cmd = min(driveline.motor_torque_for_force(demand, dl, vp.wheel_radius_m), t_mot)
        elif omega > 0.0:
            t_cmd = max(driveline.motor_torque_for_force(dp.regen_fraction * demand, dl, vp.wheel_radius_m), -t_gen)
        else:
            t_cmd = 0.0
        t_end = t_cmd + (t_lag - t_cmd) * lag
        t_step = min(max(t_cmd + (t_lag - t_cmd) * lag_mean, -t_gen), t_mot)

        # 3. brakes, motion over the step, and the pack current that pays for it
        if rigid:
            m = _motion(t_step, demand, v, wheel_speed, f_aero, f_grade, f_roll, grade, dt, vp, dl, mp, dp, tyre_p)
            omega_end = driveline.motor_speed(m.speed_mps, dl, vp.wheel_radius_m)
            if t_step > 0.0 and omega_end < mp.speed_max_rad_s and motor.torque_limit_motoring(omega_end, mp) < t_step:
                # the shaft would end the step past the speed at which its limit allows this torque; a step
                # that would take it past the motor's speed limit itself is not resolved, and the checks say so
                t_step = _limited_torque(t_step, demand, v, f_aero, f_grade, f_roll, grade, dt, vp, dl, mp, dp, tyre_p)
                t_end = min(t_end, t_step)
                m = _motion(t_step, demand, v, wheel_speed, f_aero, f_grade, f_roll, grade, dt, vp, dl, mp, dp, tyre_p)
        else:
            m = _wheel_motion(
                t_cmd,
                t_lag,
                -math.inf,
                math.inf,
                demand,
                v,
                wheel_speed,
                f_grade,
                f_roll,
                grade,
                dt,
                vp,
                dl,
                mp,
                dp,
                tyre_p,
            )
        p_elec = m.power_w
        # the pack as its terminals see it in this step: what the balancing draws shifts each group's voltage
        e_avail, i_max_v, i_min_v = e_pack, pack.i_max_voltage_a, pack.i_min_voltage_a
        if pp.balancing != balancing.NONE:
            shift, i_max_v, i_min_v = balancing.plan(state, pp, w)
            e_avail = e_pack - shift
        i_step = battery.current_for_power(p_elec, e_avail, r_pack)
        derate = thermal.derating(pack.t_max_k, hp) if LUMPED else 1.0
        i_min, i_max, why = battery.current_limits(
            e_avail, r_pack, i_max_v, i_min_v, soc_pack < pp.soc_regen_max, derate
        )
        if battery.near_soc_limit(soc_low, soc_high, i_step, pp.soc_min, pp.soc_guard):
            i_min, i_max, why = battery.soc_limits(state, pp, dt, w, i_min, i_max, why)
        limit = LIMIT_NONE
        if i_step > i_max or p_elec > _power_max(e_avail, r_pack):
            if cutoff_stop and why != LIMIT_POWER and why != LIMIT_TEMPERATURE:
                reason = why  # the step is not taken: the run ends where the last one left it
                continue
            limit = why
        elif i_step < i_min:
            limit = LIMIT_REGEN
        if limit != LIMIT_NONE and not rigid:
            cap_lo, cap_hi = _allowed_cap(
                m.torque_nm,
                t_cmd,
                t_lag,
                demand,
                v,
                wheel_speed,
                f_grade,
                f_roll,
                grade,
                dt,
                vp,
                dl,
                mp,
                dp,
                tyre_p,
                e_avail,
                r_pack,
                i_min,
                i_max,
            )
            m = _wheel_motion(
                t_cmd, t_lag, cap_lo, cap_hi, demand, v, wheel_speed, f_grade, f_roll, grade, dt, vp, dl, mp, dp, tyre_p
            )
            i_step = min(max(battery.current_for_power(m.power_w, e_avail, r_pack), i_min), i_max)
            if limit == LIMIT_REGEN:
                acc.regen_limited_s += dt
            else:
                acc.derated_s += dt
        elif limit != LIMIT_NONE:
            t_step = _allowed_torque(
                t_step,
                demand,
                v,
                wheel_speed,
                f_aero,
                f_grade,
                f_roll,
                grade,
                dt,
                vp,
                dl,
                mp,
                dp,
                tyre_p,
                e_avail,
                r_pack,
                i_min,
                i_max,
            )
            m = _motion(t_step, demand, v, wheel_speed, f_aero, f_grade, f_roll, grade, dt, vp, dl, mp, dp, tyre_p)
            i_step = min(max(battery.current_for_power(m.power_w, e_avail, r_pack), i_min), i_max)
            if limit == LIMIT_REGEN:
                acc.regen_limited_s += dt
            else:
                acc.derated_s += dt
        t_step = m.torque_nm  # less than asked where a locked wheel took no more
        f_tract, f_brake, ds = m.tyre_force_n, m.brake_force_n, m.distance_m
        # the lag's state (the sub-steps': their own); where the pack derated the step, the torque it allowed
        if rigid:
            t_end = t_step if limit != LIMIT_NONE else min(max(t_end, -t_gen), t_mot)
        t_lag = t_end if rigid else m.lag_nm
        if m.shaft_speed_peak_rad_s > acc.shaft_speed_peak_rad_s:
            acc.shaft_speed_peak_rad_s = m.shaft_speed_peak_rad_s
        if m.drive_power_peak_w > acc.drive_power_peak_w:
            acc.drive_power_peak_w = m.drive_power_peak_w
        # the pack holds the step's mean current; the drive's terminals see each sub-step's
        i_peak = max(i_step, battery.current_for_power(m.dc_power_peak_w, e_avail, r_pack))
        if i_peak > acc.pack_current_peak_a:
            acc.pack_current_peak_a = i_peak

        # 4. the pack delivers it; every flow is booked over the distance the
        # step travelled, so kinetic energy and work close step by step
        # track_cells as a constant of each call, so that each compiled step has its cell loop free of
        # the branch, which would keep LLVM from vectorising it (model/jit.py)
        if track_cells:
            pack = PACK_STEP(state, pp, dt, w, i_step, True, hp)
        else:
            pack = PACK_STEP(state, pp, dt, w, i_step, False, hp)
        e_pack, r_pack, soc_pack = pack.e_pack_v, pack.r_pack_ohm, pack.soc_pack
        power = pack.terminal_v * i_step
        acc.terminal_j += power * dt
        if power > 0.0:
            acc.traction_j += power * dt
        else:
            acc.regen_j -= power * dt
        acc.charge_c += i_step * dt
        acc.wiring_loss_j += pp.r_wire_ohm * i_step * i_step * dt
        acc.cell_ohmic_loss_j += pack.cell_ohmic_loss_j
        acc.cell_polarisation_j += pack.cell_polarisation_j
        acc.chemical_flow_j += pack.chemical_flow_j
        acc.balancing_j += pack.balancing_j
        acc.cell_heat_j += pack.cell_heat_j
        acc.reversible_heat_j += pack.reversible_heat_j
        acc.coolant_heat_j += pack.coolant_heat_j
        shaft = t_step * m.motor_angle_rad
        acc.shaft_j += shaft
        acc.motor_loss_j += power * dt - shaft
        acc.gear_loss_j += shaft - m.wheel_work_j
        acc.wheel_j += m.wheel_work_j
        acc.slip_loss_j += m.slip_loss_j
        acc.rotation_j += m.wheel_work_j - f_tract * ds - m.slip_loss_j  # into the rotating inertia
        acc.aero_j += m.aero_force_n * ds
        acc.grade_j += f_grade * ds
        acc.rolling_j += f_roll * ds
        acc.brake_j += f_brake * ds

        # the state at the end of the step, which the next step starts from
        dist += ds
        v = m.speed_mps
        n += 1
        if rigid:
            omega = driveline.motor_speed(v, dl, vp.wheel_radius_m)
        else:
            wheel_speed = m.wheel_speed_rad_s
            omega = wheel_speed * gear
        if grade_varies:
            grade_next = _grade_at(dist, grade_dist, grade_rad)
            if grade_next != grade:  # sin and cos only where the road changes
                grade = grade_next
                f_grade = vehicle.grade_force(grade, vp)
                f_roll = vehicle.rolling_force(grade, vp)
        soc_low, soc_high = battery.soc_extremes(state.soc_flat)
        now.time_s = n * dt
        now.speed_ref_mps = v_ref[n]
        now.speed_mps = v
        now.motor_speed_rad_s = omega
        now.distance_m = dist
        now.grade_rad = grade
        now.pack_voltage_v = pack.terminal_v
        now.pack_current_a = i_step
        now.pack_power_w = power
        now.motor_torque_nm = t_step
        now.tractive_force_n = f_tract
        now.brake_force_n = f_brake
        now.limit = limit
    return n, row, reason, wheel_speed


@functools.cache
def loop_for(lumped: bool, two_rc: bool):
    """_loop compiled for one kind of pack: isothermal or lumped (lumped), one RC branch or two (two_rc).

    The pack's step and whether it derates with temperature are constants of each compiled loop, as
    battery.pack_step's variants are of theirs, so a run compiles the loop with its own step inlined and
    not the three it never takes: on a fresh machine, the paper's reference run waits for a third less
    compiling. The loop is one source: each variant is _loop's code under its own globals and its own
    name (numba files a cached function by its name).
    """
    name = "_loop" + ("_thermal" if lumped else "") + ("_2rc" if two_rc else "")
    return variant(_loop, name, LUMPED=lumped, PACK_STEP=battery.pack_step_for(lumped, two_rc))


@dataclass(frozen=True)
class RawRun:
    """What the loop produced, before analytics."""

    config: Config
    signals: dict  # name -> (rows,) array
    modules: np.ndarray  # (4, n_modules, rows): MODULE_SIGNALS
    cells: np.ndarray  # (4, rows, G, P): current, voltage, soc, throughput (Ah)  or empty
    groups: np.ndarray  # (2, rows, G): voltage, soc  or empty
    accumulators: dict  # name -> value
    steps: int
    cutoff: str  # "" or the reason the run stopped
    soc_cells_initial: np.ndarray
    soc_cells_final: np.ndarray
    pack: battery.PackParams
    thermal: thermal.ThermalParams
    temperature_cells_initial: np.ndarray  # K
    temperature_cells_final: np.ndarray
    wall_time_s: float
    cpu_time_s: float  # the loop's thread CPU time: on a shared machine, what the loop cost without the waits
    wheel_speed_final_rad_s: float  # the driven wheels' (tyre=magic_formula), for their kinetic energy
    lap: lap_profile.LapProfile | None = None  # the track's speed profile the drive came from (cycle.source track)


_CUTOFF_NAMES = {
    battery.LIMIT_VOLTAGE: "cell_voltage_min",
    battery.LIMIT_SOC: "cell_soc_min",
    STOP_DISTANCE: "stop_distance",
}


def played_steps(c: Config, cycle_duration_s: float) -> int:
    """The run's steps: sim.duration_s, or, for a cycle played once (cycle.repeat false), up to the cycle's
    end if that comes first, to the last whole output step within it. A logged drive of 300 s under a
    scenario of 1000 s is 300 s of drive, not 300 s and 700 s of its last speed held."""
    dt = c.sim.dt_s
    every = int(round(c.sim.output_dt_s / dt))
    n_steps = int(round(c.sim.duration_s / dt))
    if c.cycle.repeat:
        return n_steps
    once = int(math.floor(cycle_duration_s / c.sim.output_dt_s + 1e-9)) * every
    if once < n_steps:
        log.info(
            "cycle %s played once: the run ends with it at %.6g s, before sim.duration_s=%s (cycle.repeat=true "
            "repeats it)",
            c.cycle.name,
            once * dt,
            c.sim.duration_s,
        )
    return max(min(n_steps, once), every)


def run(cfg: Any, stop_distance_m: float = math.inf) -> RawRun:
    """Validate a config and run the loop; see :func:`model.simulate` for the full result.

    stop_distance_m ends the run at the first step whose distance reaches it (its cutoff is then
    "stop_distance"): the vehicle never rolls back, so a run that gets there ends there or further, and
    a question of whether it does (events.climbs) needs no more steps than that.
    """
    c = to_config(cfg)
    dt = c.sim.dt_s
    every = int(round(c.sim.output_dt_s / dt))
    lap = None
    if c.cycle.source == "track":
        cyc, (grade_dist, grade_rad), lap = lap_profile.drive(c)
        n_steps = int(round(c.sim.duration_s / dt))
        if c.cycle.laps is not None:  # the run ends with its laps
            n_steps = min(n_steps, int(math.ceil(cyc.duration_s / dt - 1e-9)))
    else:
        cyc = cycle.from_config(c.cycle)
        grade_dist, grade_rad = cycle.grade_table(c.cycle)
        n_steps = played_steps(c, cyc.duration_s)
    n_rows = n_steps // every + 2
    v_ref = cyc.speed_at(np.arange(n_steps + 1) * dt)

    vp = vehicle.params(c.vehicle, c.surface, c.battery)
    dl = driveline.params(c.driveline)
    mp = motor.params(c.motor)
    dp = driver.params(c.driver)
    tyre_p = tyre.params(c)
    pp = battery.params(c.battery, dt)
    hp = thermal.params(c.battery, dt)
    state = battery.initial_state(c.battery, pp)
    soc0 = state.soc.copy()
    temp0 = state.temperature.copy()
    w = battery.work_arrays(pp)
    n_g, n_p = pp.capacity_c.shape
    sig = np.zeros(n_rows, SIGNAL)
    mod = np.zeros((n_rows, pp.n_modules), MODULE)
    cells = np.zeros((4, n_rows, n_g, n_p) if c.sim.record_cells else (4, 0, n_g, n_p))
    groups = np.zeros((2, n_rows, n_g) if c.sim.record_cells else (2, 0, n_g))
    acc = np.zeros(1, ACCUMULATOR)

    t0, c0 = time.perf_counter(), time.thread_time()
    steps, rows, reason, wheel_speed = first_call(
        loop_for(hp.lumped, pp.two_rc),
        v_ref,
        grade_dist,
        grade_rad,
        dt,
        n_steps,
        every,
        c.battery.cutoff_action == "stop",
        float(stop_distance_m),
        vp,
        dl,
        mp,
        dp,
        tyre_p,
        pp,
        hp,
        state,
        w,
        sig,
        mod,
        cells,
        groups,
        acc[0],
    )
    wall, cpu = time.perf_counter() - t0, time.thread_time() - c0
    if c.sim.record_cells:
        cells = cells[:, :rows].copy()
        cells[3] /= C_PER_AH
        groups = groups[:, :rows]
    accs = {name: float(acc[0][name]) for name in ACCUMULATORS}
    # The polarisation splits into what the RC branches dissipated and what they still hold.
    accs["cell_rc_stored_j"] = battery.rc_stored_j(state, pp, hp, w)
    accs["cell_rc_loss_j"] = accs.pop("cell_polarisation_j") - accs["cell_rc_stored_j"]
    return RawRun(
        config=c,
        signals={name: np.ascontiguousarray(sig[name][:rows]) for name in SIGNALS},
        modules=np.stack([mod[name][:rows].T for name in MODULE_SIGNALS]),
        cells=cells,
        groups=groups,
        accumulators=accs,
        steps=int(steps),
        cutoff=_CUTOFF_NAMES.get(int(reason), ""),
        soc_cells_initial=soc0,
        soc_cells_final=state.soc.copy(),
        wheel_speed_final_rad_s=float(wheel_speed),
        pack=pp,
        thermal=hp,
        temperature_cells_initial=temp0,
        temperature_cells_final=state.temperature.copy(),
        wall_time_s=wall,
        cpu_time_s=cpu,
        lap=lap,
    )
