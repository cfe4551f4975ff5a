"""The driver: a PID speed controller that asks for a wheel force.

Positive demand goes to the motor; negative demand is braking, offered first
to the motor (regeneration) and the rest to the friction brakes. The
integrator stops integrating while the output is saturated and the error would
push it further (conditional integration), so it does not wind up at the
torque limit.

Two things a human driver (and Simscape's Longitudinal Driver) does that a
bare PID does not:

* feed-forward: the force the reference itself asks, m dv_ref/dt plus the
  road load, so the PID only corrects what the driver's model misses and a
  ramp is tracked from its first step instead of after the loop catches up;
* standstill hold: stopped, with a zero reference, the driver holds the
  brakes and the integrator is cleared, so no force demand is carried
  through an idle and the pull-away starts from the feed-forward alone.

Traction control (``driver.traction_control``), a design option of the
drive: on Magic Formula tyres no motoring torque takes the driven tyres'
slip past the slip at which their force peaks (model/timeloop.py, in each
wheel sub-step), so a full-demand launch pushes with the peak grip instead
of the spinning tyre's lower force. Off, the driver's demand goes to the
tyres as asked. Every event of a run uses the one driver.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from .config import DriverConfig
from .jit import kernel


class DriverParams(NamedTuple):
    kp_n_per_mps: float
    ki_n_per_m: float
    kd_n_s2_per_m: float
    filter_time_s: float  # derivative filter
    regen_fraction: float
    brake_force_max_n: float
    feedforward_gain: float
    traction_control: bool  # the drive holds the driven tyres' slip at their peak (Magic Formula tyres)


def params(c: DriverConfig) -> DriverParams:
    return DriverParams(
        kp_n_per_mps=c.kp_n_per_mps,
        ki_n_per_m=c.ki_n_per_m,
        kd_n_s2_per_m=c.kd_n_s2_per_m,
        filter_time_s=c.derivative_filter_s,
        regen_fraction=c.regen_fraction,
        brake_force_max_n=c.brake_force_max_n,
        feedforward_gain=c.feedforward_gain,
        traction_control=c.traction_control,
    )


@kernel
def feedforward(speed_ref_now, speed_ref_next, road_load_n, mass_kg, dt, p):
    """The wheel force that takes the vehicle along the reference over the coming step (N)."""
    return p.feedforward_gain * (mass_kg * (speed_ref_next - speed_ref_now) / dt + road_load_n)


@kernel
def holding(speed_mps, speed_ref_next):
    """Stopped and asked to stay stopped: the brakes hold the vehicle."""
    return speed_mps <= 0.0 and speed_ref_next <= 0.0


@kernel
def derivative_decay(dt, p):
    """How much the derivative filter's state decays in one step of dt."""
    return math.exp(-dt / p.filter_time_s)


@kernel
def pid_step(error, error_prev, integral, deriv, feedforward_n, force_min, force_max, dt, decay, p):
    """One controller step; returns (force demand N, new integral, new filtered derivative).

    decay: derivative_decay(dt, p), computed once per run rather than per step.
    """
    deriv = decay * deriv + (1.0 - decay) * (error - error_prev) / dt
    trial = integral + error * dt
    u = feedforward_n + p.kp_n_per_mps * error + p.ki_n_per_m * trial + p.kd_n_s2_per_m * deriv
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
