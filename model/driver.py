"""The driver: a PID speed controller that asks for a wheel force.

Positive demand goes to the motor; negative demand is braking, offered first
to the motor (regeneration) and the rest to the friction brakes. The
integrator stops integrating while the output is saturated and the error would
push it further (conditional integration), so it does not wind up at the
torque limit or at standstill.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from .config import DriverConfig
from .jit import kernel


class DriverParams(NamedTuple):
    kp: float            # N per m/s
    ki: float            # N per m
    kd: float            # N per m/s^2
    filter_time: float   # s, derivative filter
    regen_fraction: float
    brake_force_max: float  # N


def params(c: DriverConfig) -> DriverParams:
    return DriverParams(
        kp=c.kp_n_per_mps,
        ki=c.ki_n_per_m,
        kd=c.kd_n_s2_per_m,
        filter_time=c.derivative_filter_s,
        regen_fraction=c.regen_fraction,
        brake_force_max=c.brake_force_max_n,
    )


@kernel
def pid_step(error, error_prev, integral, deriv, force_min, force_max, dt, p):
    """One controller step; returns (force demand N, new integral, new filtered derivative)."""
    a = math.exp(-dt / p.filter_time)
    deriv = a * deriv + (1.0 - a) * (error - error_prev) / dt
    trial = integral + error * dt
    u = p.kp * error + p.ki * trial + p.kd * deriv
    if u > force_max:
        if error <= 0.0:
            integral = trial
        u = force_max
    elif u < force_min:
        if error >= 0.0:
            integral = trial
        u = force_min
    else:
        integral = trial
    return u, integral, deriv
