"""The mass budget: the vehicle weighed with its pack, and each other cell's share of a pack.

The mass the road forces accelerate is ``vehicle.mass_kg`` (the paper's 270 kg,
driver included) with the pack it was weighed with, ``vehicle.mass_includes_cells``
cells (the paper's 5 x 4S16P, 320); a pack of more or fewer cells adds or sheds
each cell's share of the pack, ``battery.cell.mass_kg / battery.cell_to_pack_mass_ratio``
(:func:`total_mass_kg`). So the paper's pack keeps the paper's mass exactly, and a
six-module pack is heavier by its 64 more cells and their housings.

Plain Python, apart from the compiled force laws (vehicle.py): a config's check needs it, and a planner that
checks thousands of points must not import numba for that.
"""

from __future__ import annotations

import dataclasses

from .config import BatteryConfig, Config, VehicleConfig
from .schema import ConfigError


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


# The mass budget's keys, named in its errors (total_mass_kg).
MASS_KEYS = (
    "vehicle.mass_kg",
    "vehicle.mass_includes_cells",
    "battery.cell.mass_kg",
    "battery.cell_to_pack_mass_ratio",
)


def _given(v: VehicleConfig, b: BatteryConfig) -> str:
    values = (v.mass_kg, v.mass_includes_cells, b.cell.mass_kg, b.cell_to_pack_mass_ratio)
    return ", ".join(f"{k}={x}" for k, x in zip(MASS_KEYS, values, strict=True))


# The heaviest vehicle the schema admits, which the vehicle with its pack must not exceed either.
MASS_MAX_KG = next(f.metadata for f in dataclasses.fields(VehicleConfig) if f.name == "mass_kg")["le"]


def check_mass(cfg: Config) -> None:
    """The vehicle without its pack, and the vehicle with this one, must weigh something."""
    v, b = cfg.vehicle, cfg.battery
    per_cell = pack_mass_per_cell_kg(b)
    body = v.mass_kg - v.mass_includes_cells * per_cell
    if body <= 0:
        raise ConfigError(
            f"the vehicle without its pack weighs {body:.4g} kg: vehicle.mass_kg less the "
            f"{v.mass_includes_cells} cells it includes at {per_cell:.4g} kg each ({_given(v, b)}); expected a "
            "mass > 0: a cell's share of the pack, battery.cell.mass_kg / battery.cell_to_pack_mass_ratio, is too large"
        )
    total = total_mass_kg(v, b)
    if total > MASS_MAX_KG:
        raise ConfigError(
            f"the vehicle with its pack of {pack_cells(b)} cells weighs {total:.4g} kg ({_given(v, b)}, "
            f"battery.modules_in_series={b.modules_in_series}, battery.cells_in_series={b.cells_in_series}, "
            f"battery.cells_in_parallel={b.cells_in_parallel}); expected at most {MASS_MAX_KG} kg, as vehicle.mass_kg"
        )
