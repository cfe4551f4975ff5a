"""Closed-form design figures of a configuration: the analytic columns of Tables 4 to 6.

These need no simulation: they follow from the parameters through the
paper's equations, so a study's summary can carry them beside the simulated
figures and the report can check the paper's arithmetic.
"""

from __future__ import annotations

import math

from . import analytics, battery, driveline, mass, motor, vehicle
from .config import Config
from .units import KMH_PER_MPS

HILL_GRADE_DEG = 15.0  # Table 5's hill
EQ5_EXAMPLE_GRADE_DEG = 10.0  # the worked example under Eq. (5)


def figures(c: Config) -> dict[str, float]:
    """Every analytic figure of a configuration, keyed as in the study summaries."""
    vp, mp = vehicle.params(c.vehicle, c.surface, c.battery), motor.params(c.motor)
    tractive = driveline.tractive_force(
        c.motor.torque_max_nm, driveline.params(c.driveline), vp.wheel_radius_m
    )  # Eq. (2)
    hill = vehicle.grade_force(math.radians(HILL_GRADE_DEG), vp)  # Eq. (5)
    v_nom = battery.nominal_voltage_v(c.battery)
    q_ah = battery.nominal_capacity_ah(c.battery)
    return {
        "tractive_force_max_n": tractive,
        "top_speed_kmh": analytics.top_speed_mps(c) * KMH_PER_MPS,
        "crossover_speed_rad_s": motor.crossover_speed(mp),  # Eq. (7)
        "grade_force_15deg_n": hill,
        "grade_force_10deg_n": vehicle.grade_force(math.radians(EQ5_EXAMPLE_GRADE_DEG), vp),
        # Table 5 quotes mu_r*m*g, i.e. Eq. (4) on the flat.
        "rolling_force_n": vehicle.rolling_force(0.0, vp),
        "hill_margin": tractive / hill,
        "pack_voltage_nominal_v": v_nom,
        "pack_capacity_ah": q_ah,
        "pack_energy_kwh": battery.nominal_energy_kwh(c.battery),
        "vehicle_mass_kg": vp.mass_kg,  # with this pack (mass.total_mass_kg)
        "pack_mass_kg": mass.pack_cells(c.battery) * mass.pack_mass_per_cell_kg(c.battery),
    }
