"""Longitudinal vehicle dynamics, Eq. (1) and (3) to (5) (the gear, Eq. (2) and (6): driveline.py; the mass
the road forces accelerate: mass.py).

The force laws are scalar functions compiled with numba so that the time loop
(:mod:`model.simulate`) and the analytic studies share one implementation.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from .config import BatteryConfig, SurfaceConfig, VehicleConfig
from .jit import kernel
from .mass import total_mass_kg


class VehicleParams(NamedTuple):
    mass_kg: float
    wheel_radius_m: float
    half_rho_cd_a_kg_m: float  # 0.5 * rho_a * C_D * A_f of Eq. (3)
    wind_speed_mps: float
    rolling_coeff: float  # mu_r
    gravity_m_s2: float


def params(c: VehicleConfig, surface: SurfaceConfig, battery: BatteryConfig) -> VehicleParams:
    """The vehicle with its pack on a surface: the mass is the budget's (total_mass_kg), the rolling
    resistance the tyres' on that surface."""
    return VehicleParams(
        mass_kg=total_mass_kg(c, battery),
        wheel_radius_m=c.tire_radius_m,
        half_rho_cd_a_kg_m=0.5 * c.air_density_kg_m3 * c.drag_coefficient * c.frontal_area_m2,
        wind_speed_mps=c.wind_speed_mps,
        rolling_coeff=surface.rolling_resistance,
        gravity_m_s2=c.gravity_m_s2,
    )


@kernel
def aero_force(speed_mps, p):
    """Eq. (3); signed so that a tail wind faster than the vehicle pushes."""
    rel = speed_mps - p.wind_speed_mps
    return p.half_rho_cd_a_kg_m * rel * abs(rel)


@kernel
def rolling_force(grade_rad, p):
    """Eq. (4): magnitude while the wheels roll."""
    return p.rolling_coeff * p.mass_kg * p.gravity_m_s2 * math.cos(grade_rad)


@kernel
def grade_force(grade_rad, p):
    """Eq. (5)."""
    return p.mass_kg * p.gravity_m_s2 * math.sin(grade_rad)


@kernel
def advance(speed_mps, drive_n, resist_n, dt, mass_kg):
    """Eq. (1) over one step of forces held constant: (new speed, distance travelled).

    drive_n pushes (traction minus aero and grade), resist_n only holds
    (rolling resistance and brakes: they stop the vehicle, never push it back).
    The speed is linear in time within the step, so the distance is exact and
    every force's work over the step is that force times this distance: the
    kinetic energy gained, (1/2) m (v1^2 - v0^2) with m = mass_kg (the mass
    being accelerated, rotating inertia included where there is one), equals the net force times
    the distance to rounding, whatever the step. If the vehicle stops inside
    the step it stays stopped, and the distance is the one to where it stopped.
    """
    if speed_mps > 0.0:
        net = drive_n - resist_n
        v_new = speed_mps + dt * net / mass_kg
        if v_new >= 0.0:
            return v_new, 0.5 * (speed_mps + v_new) * dt
        # stops at t* = m v0 / -net < dt, having travelled v0 t* / 2
        return 0.0, 0.5 * speed_mps * speed_mps * mass_kg / -net
    if drive_n > resist_n:
        v_new = dt * (drive_n - resist_n) / mass_kg
        return v_new, 0.5 * v_new * dt
    return 0.0, 0.0


def road_load(speed_mps: float, grade_rad: float, p: VehicleParams) -> float:
    """Steady resistance F_aero + F_roll + F_grade at a speed > 0."""
    return aero_force(speed_mps, p) + rolling_force(grade_rad, p) + grade_force(grade_rad, p)


def top_speed_mps(wheel_force_max, p: VehicleParams, grade_rad: float = 0.0, speed_cap_mps: float = 200.0) -> float:
    """Steady-state top speed: where the available wheel force meets the road load.

    wheel_force_max(v) is the largest tractive force at speed v (the motor
    envelope through the gear). Returns speed_cap_mps if the force never falls
    below the road load before it, and 0 if the vehicle cannot move off.
    """
    from scipy.optimize import brentq  # here, not at the top: it costs every pipeline job 0.4 s of import

    def surplus(v):
        return wheel_force_max(v) - road_load(v, grade_rad, p)

    if surplus(1e-6) <= 0:
        return 0.0
    if surplus(speed_cap_mps) >= 0:
        return speed_cap_mps
    return brentq(surplus, 1e-6, speed_cap_mps, xtol=1e-10)
