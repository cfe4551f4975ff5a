"""Motor and drive: torque-speed envelope, Eq. (7), and losses (the gear and the torque lag: model/driveline.py).

Three loss models:

* ``constant``: the paper's overall efficiency (92 %): P_elec = P_mech/eta when
  motoring and P_mech*eta when generating.
* ``rated_point``: Simscape's system-level split, P_loss = k_c tau^2 + k_i w^2
  + P_0, with the three terms set by the efficiency at one rated point. The
  same loss is drawn in all four quadrants, so regeneration recovers
  P_mech - P_loss.
* ``map``: a loss-power table P_loss(|tau|, |omega|) on a torque x speed grid
  (model/motor_map.py reads it from a CSV file), interpolated bilinearly.
  P_elec = tau*omega + P_loss in all four quadrants, as for ``rated_point``:
  this is the convention of Simscape's Motor & Drive (System Level) with
  tabulated losses (losses given against speed and torque), not an
  efficiency table: eta = P_out/P_in is 0/0 at zero torque or speed, where a
  loss table is smooth and finite (the iron and fixed losses of a spinning,
  unloaded motor), and one table serves motoring and generating without the
  1/eta vs. eta switch. FASTSim's ``mc_eff_map`` over ``mc_pwr_out_perc``
  (efficiency against the fraction of peak output power, one curve for both
  directions) is the efficiency-table convention this avoids; an efficiency
  map converts to this table as P_loss = |P_mech| (1/eta - 1) away from zero.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .config import MotorConfig
from .jit import kernel
from .units import RAD_S_PER_RPM

LOSS_CONSTANT = 0
LOSS_RATED_POINT = 1
LOSS_MAP = 2

_NO_AXIS = np.zeros(2)  # the map arrays of a motor without a map: typed like a map's, never read
_NO_TABLE = np.zeros((2, 2))


class MotorParams(NamedTuple):
    torque_max_nm: float
    power_max_w: float  # mechanical
    speed_max_rad_s: float
    speed_band_rad_s: float  # torque tapers to zero over this band below speed_max
    regen_power_max_w: float  # mechanical
    loss_kind: int
    efficiency: float  # constant model
    k_copper_w_per_nm2: float
    k_iron_w_s2: float
    loss_fixed_w: float
    map_torque_nm: np.ndarray  # loss_model map: the |torque| axis, increasing from 0
    map_speed_rad_s: np.ndarray  # the |speed| axis, increasing from 0
    map_loss_w: np.ndarray  # P_loss[speed, torque]


def params(c: MotorConfig) -> MotorParams:
    k_cu = k_fe = p0 = 0.0
    kind = {"constant": LOSS_CONSTANT, "rated_point": LOSS_RATED_POINT, "map": LOSS_MAP}[c.loss_model]
    torque_axis, speed_axis, table = _NO_AXIS, _NO_AXIS, _NO_TABLE
    if kind == LOSS_MAP:
        from . import motor_map

        m = motor_map.load(c)
        torque_axis, speed_axis, table = m.torque_nm, m.speed_rpm * RAD_S_PER_RPM, m.loss_w
    if kind == LOSS_RATED_POINT:
        r = c.rated
        w = r.speed_rpm * RAD_S_PER_RPM
        loss = r.torque_nm * w * (1.0 / r.efficiency - 1.0)
        p0 = r.fixed_loss_fraction * loss
        k_fe = r.iron_loss_fraction * loss / w**2
        k_cu = max(0.0, 1.0 - r.fixed_loss_fraction - r.iron_loss_fraction) * loss / r.torque_nm**2
    return MotorParams(
        torque_max_nm=c.torque_max_nm,
        power_max_w=c.power_max_w,
        speed_max_rad_s=c.speed_max_rpm * RAD_S_PER_RPM,
        speed_band_rad_s=min(c.speed_limit_band_rpm, c.speed_max_rpm) * RAD_S_PER_RPM,
        regen_power_max_w=c.regen_power_max_w,
        loss_kind=kind,
        efficiency=c.efficiency if kind == LOSS_CONSTANT else 1.0,  # the loss models: no constant efficiency (unused)
        k_copper_w_per_nm2=k_cu,
        k_iron_w_s2=k_fe,
        loss_fixed_w=p0,
        map_torque_nm=torque_axis,
        map_speed_rad_s=speed_axis,
        map_loss_w=table,
    )


def crossover_speed(p: MotorParams) -> float:
    """omega_c = P_max / tau_max, Section IV-G (106.04 rad/s)."""
    return p.power_max_w / p.torque_max_nm


@kernel
def torque_limit_motoring(omega, p):
    """Eq. (7): min(tau_max, P_max/omega), tapering to zero at the speed limit.

    The taper stands for the drive's speed limiter; a step to zero torque
    would make a fixed-step simulation chatter across the limit.
    """
    if omega >= p.speed_max_rad_s:
        return 0.0
    t = p.power_max_w / omega if omega * p.torque_max_nm > p.power_max_w else p.torque_max_nm
    start = p.speed_max_rad_s - p.speed_band_rad_s
    if omega > start:
        t *= (p.speed_max_rad_s - omega) / p.speed_band_rad_s
    return t


@kernel
def torque_limit_generating(omega, p):
    """Largest braking torque magnitude: tau_max, capped by the regen power."""
    if omega * p.torque_max_nm > p.regen_power_max_w:
        return p.regen_power_max_w / omega
    return p.torque_max_nm


@kernel
def _cell(axis, x):
    """The grid cell [axis[i], axis[i+1]] holding x, clamped to the axis, and x's fraction across it."""
    n = axis.size
    if x <= axis[0]:
        return 0, 0.0
    if x >= axis[n - 1]:
        return n - 2, 1.0
    i = np.searchsorted(axis, x, side="right") - 1
    return i, (x - axis[i]) / (axis[i + 1] - axis[i])


@kernel
def map_loss(torque, omega, p):
    """P_loss(|torque|, |omega|), bilinear in the table p.map_loss_w; held at the grid's edges (W)."""
    j, u = _cell(p.map_torque_nm, abs(torque))
    i, s = _cell(p.map_speed_rad_s, abs(omega))
    t = p.map_loss_w
    # (1-f) a + f b: exact at both nodes of a cell (f = 0 or 1)
    lo = (1.0 - u) * t[i, j] + u * t[i, j + 1]
    hi = (1.0 - u) * t[i + 1, j] + u * t[i + 1, j + 1]
    return (1.0 - s) * lo + s * hi


@kernel
def electrical_power(torque, omega, p):
    """DC power drawn by motor and drive (negative when regenerating)."""
    mech = torque * omega
    if p.loss_kind == LOSS_CONSTANT:
        return mech / p.efficiency if mech >= 0.0 else mech * p.efficiency
    if p.loss_kind == LOSS_MAP:
        return mech + map_loss(torque, omega, p)
    return mech + p.k_copper_w_per_nm2 * torque * torque + p.k_iron_w_s2 * omega * omega + p.loss_fixed_w


def loss_power(torque: float, omega: float, p: MotorParams) -> float:
    """Power lost in motor and drive at a torque and speed (W, >= 0)."""
    return electrical_power(torque, omega, p) - torque * omega
