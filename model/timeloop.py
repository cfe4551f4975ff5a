"""The time loop: driver -> motor -> pack -> vehicle, one fixed step at a time.

This is the only place where the subsystems meet. The loop is compiled with
numba because a 1000 s run at 0.1 s with 320 individually simulated cells is
3.2 million cell-steps; an interpreted loop would spend ~100x longer in
bookkeeping than in physics.

Order within a step (all forces from the state at the start of the step):
  1. PID on the speed error -> wheel-force demand (traction or braking);
  2. motor torque command within the envelope of Eq. (7), then the torque lag;
  3. the drive's DC power, the pack current from the closed-form quadratic,
     clipped to what the cells allow; the torque is derated if it is clipped;
  4. friction brake for the braking the motor did not take;
  5. Eq. (1) advances the speed; every cell advances under its own current.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import battery, cycle, driver, motor, vehicle
from .battery import LIMIT_NONE, LIMIT_POWER, LIMIT_REGEN
from .config import Config, to_config
from .jit import kernel

# Recorded signals, one row each of the signal matrix.
SIGNALS = (
    "time_s", "speed_ref_mps", "speed_mps", "motor_speed_rad_s", "distance_m", "grade_rad",
    "soc", "pack_voltage_v", "pack_current_a", "pack_power_w", "motor_torque_nm", "tractive_force_n",
    "brake_force_n", "energy_j", "charge_c", "cell_voltage_min_v", "cell_voltage_max_v",
    "cell_soc_min", "cell_soc_max", "limit",
)
(S_T, S_VREF, S_V, S_OMEGA, S_DIST, S_GRADE, S_SOC, S_VPACK, S_I, S_P, S_TORQUE, S_FTRACT,
 S_FBRAKE, S_E, S_Q, S_VCMIN, S_VCMAX, S_SOCMIN, S_SOCMAX, S_LIMIT) = range(len(SIGNALS))

# Energy accumulators (J, C or s), the terms of the energy balance.
ACCUMULATORS = (
    "terminal_j", "traction_j", "regen_j", "charge_c", "aero_j", "rolling_j", "grade_j", "brake_j",
    "gear_loss_j", "motor_loss_j", "wiring_loss_j", "cell_ohmic_loss_j", "cell_rc_loss_j",
    "cell_rc_stored_j", "chemical_flow_j", "shaft_j", "wheel_j", "derated_s", "regen_limited_s",
)
(A_TERM, A_TRAC, A_REGEN, A_Q, A_AERO, A_ROLL, A_GRADE, A_BRAKE, A_GEAR, A_MOTOR, A_WIRE,
 A_CELL, A_RC, A_RCSTORED, A_CHEM, A_SHAFT, A_WHEEL, A_DERATED, A_REGENLIM) = range(len(ACCUMULATORS))
A_BATTERY = A_CELL  # advance() books its four terms from here on

CUTOFF_NONE = 0


@kernel
def _record(row, sig, mod, cells, groups, state, pp, w, t, v_ref, v, omega, dist, grade,
            current, v_pack, power, torque, f_tract, f_brake, acc, limit):
    sig[S_T, row] = t
    sig[S_VREF, row] = v_ref
    sig[S_V, row] = v
    sig[S_OMEGA, row] = omega
    sig[S_DIST, row] = dist
    sig[S_GRADE, row] = grade
    sig[S_VPACK, row] = v_pack
    sig[S_I, row] = current
    sig[S_P, row] = power
    sig[S_TORQUE, row] = torque
    sig[S_FTRACT, row] = f_tract
    sig[S_FBRAKE, row] = f_brake
    sig[S_E, row] = acc[A_TERM]
    sig[S_Q, row] = acc[A_Q]
    sig[S_LIMIT, row] = limit
    gpm = pp.groups_per_module
    q_all = 0.0
    qs_all = 0.0
    for m in range(pp.n_modules):
        q_mod = 0.0
        qs_mod = 0.0
        v_mod = 0.0
        for g in range(m * gpm, (m + 1) * gpm):
            v_mod += w.v_group[g]
            q_mod += pp.group_capacity[g]
            qs_mod += pp.group_capacity[g] * w.soc_group[g]
        mod[0, m, row] = qs_mod / q_mod
        mod[1, m, row] = v_mod
        mod[2, m, row] = current
        q_all += q_mod
        qs_all += qs_mod
    sig[S_SOC, row] = qs_all / q_all
    sig[S_VCMIN, row] = w.v_group.min()
    sig[S_VCMAX, row] = w.v_group.max()
    sig[S_SOCMIN, row] = w.soc_low.min()
    sig[S_SOCMAX, row] = w.soc_high.max()
    if cells.shape[1] > 0:
        n_g, n_p = state.soc.shape
        for g in range(n_g):
            groups[0, row, g] = w.v_group[g]
            groups[1, row, g] = w.soc_group[g]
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


@kernel
def _loop(v_ref, grade_dist, grade_rad, dt, n_steps, every, cutoff_stop,
          vp, mp, dp, pp, state, w, sig, mod, cells, groups, acc):
    """Run up to n_steps; return (steps done, rows written, cut-off reason)."""
    v = 0.0
    dist = 0.0
    integral = 0.0
    deriv = 0.0
    err_prev = 0.0
    torque = 0.0
    lag = math.exp(-dt / mp.lag) if mp.lag > 0.0 else 0.0
    gear = mp.gear_ratio

    # t = 0: at rest, no current; the terminal voltage is the open-circuit one.
    e_pack, r_pack, soc_pack = battery.thevenin(state, pp, dt, w)
    battery.at_rest(state, pp, w)
    v_oc = w.e_group.sum()
    grade = _grade_at(0.0, grade_dist, grade_rad)
    # what the last completed step applied, for the record
    current = 0.0
    v_pack = v_oc
    power = 0.0
    f_tract = 0.0
    f_brake = 0.0
    limit = LIMIT_NONE
    _record(0, sig, mod, cells, groups, state, pp, w, 0.0, v_ref[0], 0.0, 0.0, 0.0, grade,
            current, v_pack, power, torque, f_tract, f_brake, acc, limit)
    row = 1
    reason = CUTOFF_NONE
    n = 0
    while n < n_steps:
        omega = vehicle.motor_speed(v, gear, vp)
        grade = _grade_at(dist, grade_dist, grade_rad)

        # 1. driver
        err = v_ref[n] - v
        t_mot = motor.torque_limit_motoring(omega, mp)
        t_gen = motor.torque_limit_generating(omega, mp)
        f_max = vehicle.tractive_force(t_mot, gear, vp)
        f_min = -(dp.brake_force_max - vehicle.tractive_force(-t_gen, gear, vp))
        demand, integral, deriv = driver.pid_step(err, err_prev, integral, deriv, f_min, f_max, dt, dp)
        err_prev = err

        # 2. motor torque command and lag
        if demand >= 0.0:
            t_cmd = min(vehicle.motor_torque_for_force(demand, gear, vp), t_mot)
        elif omega > 0.0:
            t_cmd = max(vehicle.motor_torque_for_force(dp.regen_fraction * demand, gear, vp), -t_gen)
        else:
            t_cmd = 0.0
        t_step = t_cmd + (torque - t_cmd) * lag
        t_step = min(max(t_step, -t_gen), t_mot)

        # 3. pack current
        p_elec = motor.electrical_power(t_step, omega, mp)
        regen_ok = soc_pack < pp.soc_regen_max
        i_min, i_max, why = battery.current_limits(state, pp, dt, w, e_pack, r_pack, regen_ok)
        i_step = battery.current_for_power(p_elec, e_pack, r_pack)
        step_limit = LIMIT_NONE
        if i_step > i_max:
            if cutoff_stop and why != LIMIT_POWER:
                reason = why
                break
            step_limit = why
        elif i_step < i_min:
            step_limit = LIMIT_REGEN
        if step_limit != LIMIT_NONE:
            i_clip = min(max(i_step, i_min), i_max)
            p_avail = (e_pack - r_pack * i_clip) * i_clip
            t_step = motor.torque_for_power(p_avail, omega, 1.0 if t_step >= 0.0 else -1.0, mp)
            p_elec = motor.electrical_power(t_step, omega, mp)
            i_step = min(max(battery.current_for_power(p_elec, e_pack, r_pack), i_min), i_max)
            if step_limit == LIMIT_REGEN:
                acc[A_REGENLIM] += dt
            else:
                acc[A_DERATED] += dt
        torque = t_step
        current = i_step
        limit = step_limit

        # 4. brakes
        f_tract = vehicle.tractive_force(torque, gear, vp)
        f_brake = 0.0
        if demand < 0.0:
            f_brake = min(max(f_tract - demand, 0.0), dp.brake_force_max)

        # 5. vehicle, Eq. (1); rolling resistance and brakes hold, never push back
        f_aero = vehicle.aero_force(v, vp)
        f_grade = vehicle.grade_force(grade, vp)
        f_roll = vehicle.rolling_force(grade, vp)
        drive = f_tract - f_aero - f_grade
        resist = f_roll + f_brake
        if v > 0.0:
            v_new = v + dt * (drive - resist) / vp.mass
            if v_new < 0.0:
                v_new = 0.0
        elif drive > resist:
            v_new = dt * (drive - resist) / vp.mass
        else:
            v_new = 0.0

        v_pack, e_pack, r_pack, soc_pack = battery.advance(state, pp, dt, w, current,
                                                           acc[A_BATTERY:A_BATTERY + 4])
        power = v_pack * current
        acc[A_TERM] += power * dt
        if power > 0.0:
            acc[A_TRAC] += power * dt
        else:
            acc[A_REGEN] -= power * dt
        acc[A_Q] += current * dt
        acc[A_WIRE] += pp.r_wire * current * current * dt
        shaft = torque * omega
        acc[A_SHAFT] += shaft * dt
        acc[A_MOTOR] += (power - shaft) * dt
        acc[A_GEAR] += (shaft - f_tract * v) * dt
        acc[A_WHEEL] += f_tract * v * dt
        acc[A_AERO] += f_aero * v * dt
        acc[A_GRADE] += f_grade * v * dt
        if v > 0.0:  # at standstill they hold the vehicle and do no work
            acc[A_ROLL] += f_roll * v * dt
            acc[A_BRAKE] += f_brake * v * dt

        dist += 0.5 * (v + v_new) * dt
        v = v_new
        n += 1
        if n % every == 0:
            _record(row, sig, mod, cells, groups, state, pp, w, n * dt, v_ref[n], v,
                    vehicle.motor_speed(v, gear, vp), dist, _grade_at(dist, grade_dist, grade_rad),
                    current, v_pack, power, torque, f_tract, f_brake, acc, limit)
            row += 1
    if reason != CUTOFF_NONE and n % every != 0:
        # record the last completed step, so that the series ends where the run did
        _record(row, sig, mod, cells, groups, state, pp, w, n * dt, v_ref[n], v,
                vehicle.motor_speed(v, gear, vp), dist, _grade_at(dist, grade_dist, grade_rad),
                current, v_pack, power, torque, f_tract, f_brake, acc, limit)
        row += 1
    return n, row, reason


@dataclass(frozen=True)
class RawRun:
    """What the loop produced, before analytics."""
    config: Config
    signals: dict            # name -> (rows,) array
    modules: np.ndarray      # (3, n_modules, rows): soc, voltage, current
    cells: np.ndarray        # (4, rows, G, P): current, voltage, soc, throughput (Ah)  or empty
    groups: np.ndarray       # (2, rows, G): voltage, soc  or empty
    accumulators: dict       # name -> value
    steps: int
    cutoff: str              # "" or the reason the run stopped
    soc_cells_initial: np.ndarray
    soc_cells_final: np.ndarray
    pack: battery.PackParams
    wall_time_s: float


_CUTOFF_NAMES = {battery.LIMIT_VOLTAGE: "cell_voltage_min", battery.LIMIT_SOC: "cell_soc_min"}


def run(cfg: Any) -> RawRun:
    """Validate a config and run the loop; see :func:`model.simulate` for the full result."""
    c = to_config(cfg)
    cyc = cycle.from_config(c.cycle)
    dt = c.sim.dt_s
    n_steps = int(round(c.sim.duration_s / dt))
    every = int(round(c.sim.output_dt_s / dt))
    n_rows = n_steps // every + 2
    v_ref = cyc.speed_at(np.arange(n_steps + 1) * dt)
    grade_dist, grade_rad = cycle.grade_table(c.cycle)

    vp = vehicle.params(c.vehicle)
    mp = motor.params(c.motor)
    dp = driver.params(c.driver)
    pp = battery.params(c.battery, dt)
    state = battery.initial_state(c.battery, pp)
    soc0 = state.soc.copy()
    w = battery.work_arrays(pp)
    n_g, n_p = pp.capacity.shape
    sig = np.zeros((len(SIGNALS), n_rows))
    mod = np.zeros((3, pp.n_modules, n_rows))
    cells = np.zeros((4, n_rows, n_g, n_p) if c.sim.record_cells else (4, 0, n_g, n_p))
    groups = np.zeros((2, n_rows, n_g) if c.sim.record_cells else (2, 0, n_g))
    acc = np.zeros(len(ACCUMULATORS))

    t0 = time.perf_counter()
    steps, rows, reason = _loop(v_ref, grade_dist, grade_rad, dt, n_steps, every,
                                c.battery.cutoff_action == "stop", vp, mp, dp, pp, state, w,
                                sig, mod, cells, groups, acc)
    wall = time.perf_counter() - t0
    if c.sim.record_cells:
        cells = cells[:, :rows].copy()
        cells[3] /= 3600.0
        groups = groups[:, :rows]
    accs = dict(zip(ACCUMULATORS, acc.tolist()))
    return RawRun(
        config=c,
        signals={name: sig[i, :rows].copy() for i, name in enumerate(SIGNALS)},
        modules=mod[:, :, :rows].copy(),
        cells=cells,
        groups=groups,
        accumulators=accs,
        steps=int(steps),
        cutoff=_CUTOFF_NAMES.get(int(reason), ""),
        soc_cells_initial=soc0,
        soc_cells_final=state.soc.copy(),
        pack=pp,
        wall_time_s=wall,
    )
