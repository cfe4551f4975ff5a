"""The driveline: the gear between the motor's shaft and the driven wheels, Eq. (2) and (6), and the lag of
the drive's torque loop.

The gear multiplies the motor's torque by G_r and divides its speed by G_r; it loses a share
1 - eta_t of the power it passes, whichever way the power flows. The torque the drive applies follows
the torque asked through a first-order lag (``torque_time_constant_s``); the loop (model/timeloop.py)
integrates it with the factors :func:`lag_factors` gives for its step.

The force laws are scalar functions compiled with numba, as the vehicle's are, so that the time loop
and the analytic figures (model/analytics.py, model/closed_form.py) share one implementation.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from .config import DrivelineConfig
from .jit import kernel


class DrivelineParams(NamedTuple):
    gear_ratio: float  # G_r: shaft speed / wheel speed
    efficiency: float  # eta_t, each way
    lag_s: float  # time constant of the torque loop; 0: the torque asked is applied at once


def params(c: DrivelineConfig) -> DrivelineParams:
    return DrivelineParams(gear_ratio=c.gear_ratio, efficiency=c.gear_efficiency, lag_s=c.torque_time_constant_s)


@kernel
def tractive_force(torque_nm, p, wheel_radius_m):
    """Wheel force from motor torque, Eq. (2).

    In regeneration the power flows the other way through the gear, so the
    wheel must supply tau*G/r_w/eta_t for the motor to receive tau.
    """
    if torque_nm >= 0.0:
        return torque_nm * p.gear_ratio * p.efficiency / wheel_radius_m
    return torque_nm * p.gear_ratio / (p.efficiency * wheel_radius_m)


@kernel
def motor_torque_for_force(force_n, p, wheel_radius_m):
    """Inverse of :func:`tractive_force`."""
    if force_n >= 0.0:
        return force_n * wheel_radius_m / (p.gear_ratio * p.efficiency)
    return force_n * wheel_radius_m * p.efficiency / p.gear_ratio


@kernel
def motor_speed(speed_mps, p, wheel_radius_m):
    """Eq. (6) solved for omega_m: the shaft speed of a wheel rolling at speed_mps."""
    return speed_mps * p.gear_ratio / wheel_radius_m


@kernel
def lag_factors(dt, p):
    """The torque loop over a step dt under a command held over it: (decay of its state by the step's end,
    decay of its exact mean over the step), so the step's work does not depend on how the lag compares
    with the step (as the RC branch of the cells is integrated). A lag of 0 applies the command at once."""
    if p.lag_s > 0.0:
        lag = math.exp(-dt / p.lag_s)
        return lag, (1.0 - lag) * p.lag_s / dt
    return 0.0, 0.0
