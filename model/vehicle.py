"""Longitudinal vehicle dynamics, Eq. (1) and (3) to (5), and the mass budget (the gear, Eq. (2) and (6): driveline.py).

The force laws are scalar functions compiled with numba so that the time loop
(:mod:`model.simulate`) and the analytic studies share one implementation.

The mass the road forces accelerate is ``vehicle.mass_kg`` (the paper's 270 kg,
driver included) with the pack it was weighed with, ``vehicle.mass_includes_cells``
cells (the paper's 5 x 4S16P, 320); a pack of more or fewer cells adds or sheds
each cell's share of the pack, ``battery.cell.mass_kg / battery.cell_to_pack_mass_ratio``
(:func:`total_mass_kg`). So the paper's pack keeps the paper's mass exactly, and a
six-module pack is heavier by its 64 more cells and their housings.
"""

from __future__ import annotations

import dataclasses
import math
from typing import NamedTuple

from .config import BatteryConfig, Config, SurfaceConfig, VehicleConfig
from .jit import kernel
from .schema import ConfigError


class VehicleParams(NamedTuple):
    mass_kg: float
    wheel_radius_m: float
    half_rho_cd_a_kg_m: float  # 0.5 * rho_a * C_D * A_f of Eq. (3)
    wind_speed_mps: float
    rolling_coeff: float  # mu_r
    gravity_m_s2: float


def pack_cells(b: BatteryConfig) -> int:
    """The cells of a pack: modules x series groups x cells in parallel."""
    return b.modules_in_series * b.cells_in_series * b.cells_in_parallel


def pack_mass_per_cell_kg(b: BatteryConfig) -> float:
    """What one cell adds to the pack: its own mass and its share of housings, busbars and BMS."""
    return b.cell.mass_kg / b.cell_to_pack_mass_ratio


def total_mass_kg(c: VehicleConfig, b: BatteryConfig) -> float:
    """The vehicle's mass with pack b: vehicle.mass_kg, weighed with mass_includes_cells cells, plus the
    difference in cells times each one's share of the pack (exactly mass_kg for the pack it was weighed with)."""
    extra = pack_cells(b) - c.mass_includes_cells
    return c.mass_kg + extra * pack_mass_per_cell_kg(b) if extra else c.mass_kg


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


# The mass budget's keys, named in its errors (total_mass_kg).
MASS_KEYS = (
    "vehicle.mass_kg",
    "vehicle.mass_includes_cells",
    "battery.cell.mass_kg",
    "battery.cell_to_pack_mass_ratio",
)


def check_mass(cfg: Config) -> None:
    """The vehicle without its pack, and the vehicle with this one, must weigh something."""
    v, b = cfg.vehicle, cfg.battery
    per_cell = pack_mass_per_cell_kg(b)
    body = v.mass_kg - v.mass_includes_cells * per_cell
    given = ", ".join(
        f"{k}={x}"
        for k, x in zip(
            MASS_KEYS, (v.mass_kg, v.mass_includes_cells, b.cell.mass_kg, b.cell_to_pack_mass_ratio), strict=True
        )
    )
    if body <= 0:
        raise ConfigError(
            f"the vehicle without its pack weighs {body:.4g} kg: vehicle.mass_kg less the "
            f"{v.mass_includes_cells} cells it includes at {per_cell:.4g} kg each ({given}); expected a mass > 0: "
            "a cell's share of the pack, battery.cell.mass_kg / battery.cell_to_pack_mass_ratio, is too large"
        )
    total = total_mass_kg(v, b)
    bound = next(f.metadata for f in dataclasses.fields(VehicleConfig) if f.name == "mass_kg")["le"]
    if total > bound:
        raise ConfigError(
            f"the vehicle with its pack of {pack_cells(b)} cells weighs {total:.4g} kg ({given}, "
            f"battery.modules_in_series={b.modules_in_series}, battery.cells_in_series={b.cells_in_series}, "
            f"battery.cells_in_parallel={b.cells_in_parallel}); expected at most {bound} kg, as vehicle.mass_kg"
        )
