"""Whether a step resolves the driver loop (driver.py): the loop's fastest closed-loop pole on the vehicle.

Plain Python, as mass.py: a config's check needs it, and a planner must not import numba for that.
"""

from __future__ import annotations

import math

from .config import Config
from .mass import total_mass_kg
from .schema import ConfigError

# The step must resolve the driver loop: dt times its fastest closed-loop pole
# at most this. Forward stepping of the loop is unstable past 2 and visibly
# wrong well before; 0.5 leaves the paper's step (0.1 s) a margin of 2.5 on
# the 270 kg vehicle and admits its 240 kg point.
DT_POLE_PRODUCT_MAX = 0.5


def fastest_pole_rad_s(cfg: Config) -> float:
    """Fastest pole of the driver loop on the vehicle: roots of (m + kd) s^2 + kp s + ki (rad/s)."""
    m = total_mass_kg(cfg.vehicle, cfg.battery) + cfg.driver.kd_n_s2_per_m
    kp, ki = cfg.driver.kp_n_per_mps, cfg.driver.ki_n_per_m
    disc = kp * kp - 4.0 * m * ki
    if disc >= 0:
        return (kp + math.sqrt(disc)) / (2.0 * m)
    return math.sqrt(ki / m)  # complex pair: |s| = w_n


def check_step(cfg: Config) -> None:
    """The step resolves the driver loop on this vehicle, or ConfigError naming sim.dt_s and its bound."""
    pole = fastest_pole_rad_s(cfg)
    if pole * cfg.sim.dt_s > DT_POLE_PRODUCT_MAX:
        dt_max = DT_POLE_PRODUCT_MAX / pole
        raise ConfigError(
            f"sim.dt_s={cfg.sim.dt_s}: expected at most {dt_max:.3g} s; the driver loop's fastest pole is "
            f"{pole:.3g} rad/s (driver.kp_n_per_mps={cfg.driver.kp_n_per_mps}, driver.ki_n_per_m="
            f"{cfg.driver.ki_n_per_m} on vehicle.mass_kg={cfg.vehicle.mass_kg}) and the step must resolve it "
            f"(dt x pole <= {DT_POLE_PRODUCT_MAX}); use a smaller sim.dt_s, or gains scaled to the mass"
        )
