"""The run checks itself: energy balance and physical bounds, after every run.

A fixed-step model can return numbers for inputs it cannot resolve; a tool
that designs are chosen with must not print them with exit code 0. Each
check compares one figure of the finished run with a bound of
``sim.checks`` and, past it, raises :class:`RunCheckError` naming the
figure, the bound's key, the likely cause and what to change.
"""

from __future__ import annotations

import numpy as np

from . import driveline
from .config import Config
from .units import KMH_PER_MPS, RAD_S_PER_RPM


class RunCheckError(RuntimeError):
    """A finished run whose figures fall outside what the model can stand behind."""


def speed_limit_mps(c: Config) -> float:
    """The vehicle speed at which the motor reaches its speed limit, through the gear."""
    return c.motor.speed_max_rpm * RAD_S_PER_RPM * c.vehicle.tire_radius_m / c.driveline.gear_ratio


def problems(c: Config, signals: dict[str, np.ndarray], summary: dict[str, float]) -> list[str]:
    """Every bound the run broke, each as a sentence; empty if it holds them all."""
    k = c.sim.checks
    out = []
    residual = summary["balance_residual_rel"]
    if not abs(residual) <= k.balance_residual_max:
        out.append(
            f"the energy balance misses {100 * residual:+.3g} % of the energy moved, beyond "
            f"sim.checks.balance_residual_max={k.balance_residual_max}; the step sim.dt_s={c.sim.dt_s} does not "
            f"resolve this run: try sim.dt_s={c.sim.dt_s / 4:g}"
        )
    v = signals["speed_mps"]
    # over each output interval: a lower bound of the peak, enough to catch the unphysical
    a_max = float(np.max(np.abs(np.diff(v)) / np.diff(signals["time_s"]))) if v.size > 1 else 0.0
    if not a_max <= k.acceleration_max_m_s2:
        f_wheel = driveline.tractive_force(
            c.motor.torque_max_nm, driveline.params(c.driveline), c.vehicle.tire_radius_m
        )
        out.append(
            f"the vehicle accelerated at {a_max:.3g} m/s^2, beyond sim.checks.acceleration_max_m_s2="
            f"{k.acceleration_max_m_s2}: the motor's wheel force {f_wheel:.4g} N (motor.torque_max_nm="
            f"{c.motor.torque_max_nm} x driveline.gear_ratio={c.driveline.gear_ratio} / vehicle.tire_radius_m="
            f"{c.vehicle.tire_radius_m}) on vehicle.mass_kg={c.vehicle.mass_kg} is not a physical vehicle; "
            f"check those values (the defaults 79.22 Nm, 8, 0.3 m, 270 kg run)"
        )
    v_cap = speed_limit_mps(c)
    v_max = float(np.max(v)) if v.size else 0.0
    if not v_max <= v_cap * (1.0 + k.overspeed_max):
        out.append(
            f"the vehicle reached {KMH_PER_MPS * v_max:.4g} km/h, beyond the {KMH_PER_MPS * v_cap:.4g} km/h "
            f"at which the motor reaches motor.speed_max_rpm={c.motor.speed_max_rpm} through "
            f"driveline.gear_ratio={c.driveline.gear_ratio} "
            f"(sim.checks.overspeed_max={k.overspeed_max}); likely causes: a gear ratio out of range, or a "
            f"downhill grade that driver.brake_force_max_n={c.driver.brake_force_max_n} cannot hold"
        )
    rpm, rpm_cap = summary["shaft_speed_peak_rpm"], c.motor.speed_max_rpm
    if not rpm <= rpm_cap * (1.0 + k.shaft_overspeed_max):
        out.append(
            f"the motor's shaft reached {rpm:.5g} rpm within a step, beyond motor.speed_max_rpm={rpm_cap} "
            f"(sim.checks.shaft_overspeed_max={k.shaft_overspeed_max}); likely causes: a downhill grade that "
            f"driver.brake_force_max_n={c.driver.brake_force_max_n} cannot hold, or a wheel spinning faster than "
            f"the wheel sub-steps resolve: a smaller tyre.shaft_speed_step_max_rpm or sim.dt_s"
        )
    p_peak, p_cap = summary["drive_power_peak_w"], c.motor.power_max_w
    if not p_peak <= p_cap * (1.0 + k.drive_power_over_max):
        out.append(
            f"the drive delivered {p_peak / 1e3:.4g} kW at its shaft within a step, beyond motor.power_max_w="
            f"{p_cap} (sim.checks.drive_power_over_max={k.drive_power_over_max}): the step reads the torque "
            f"limit at a shaft speed far from the one it reaches; a smaller sim.dt_s (rigid tyres) or "
            f"tyre.shaft_speed_step_max_rpm (Magic Formula tyres) resolves it"
        )
    q_ah = c.battery.cells_in_parallel * c.battery.cell.capacity_ah
    i = signals["pack_current_a"]
    c_rate = float(np.max(np.abs(i))) / q_ah if i.size else 0.0
    if not c_rate <= k.c_rate_max:
        out.append(
            f"the pack carried {c_rate:.3g} C ({float(np.max(np.abs(i))):.4g} A on {q_ah:g} Ah per series group), "
            f"beyond sim.checks.c_rate_max={k.c_rate_max}, where the cell tables (battery.cell) no longer hold; "
            f"more cells in parallel (battery.cells_in_parallel={c.battery.cells_in_parallel}) or a smaller "
            f"motor.power_max_w={c.motor.power_max_w} bring it down"
        )
    return out


def check(c: Config, signals: dict[str, np.ndarray], summary: dict[str, float]) -> None:
    """Raise RunCheckError listing every bound the run broke."""
    found = problems(c, signals, summary)
    if found:
        raise RunCheckError("the run fails its checks: " + "; ".join(found))
