"""Cell temperatures: a lumped thermal mass per cell, and the cell tables over temperature.

The paper's cells are isothermal (battery.thermal.model=isothermal): their
tables are those of one temperature. With ``lumped`` every cell carries its
own temperature T_j, heated by its losses and cooled through a conductance
h to the module coolant:

    C dT_j/dt = q_j + k (T_group - T_j) - h (T_j - T_coolant)

q_j = (OCV_j - v_group) i_j is everything the cell loses over the step,
R0 i^2 and what enters its RC branch (which that branch gives up as heat
within tau1: lumping it with the heat shifts it by at most tau1, and the RC
branch holds well under a joule per cell); optionally plus the entropic heat
-i_j T dU/dT, dU/dT from the OCV(SOC, T) table. With the sources held over the
step the equation is integrated exactly (an exponential), so the heat that
left for the coolant is the heat put in less C dT, to rounding, whatever the
step. Conduction to the group's mean is taken from the temperatures at the
start of the step, so its flows over a group sum to zero and move no heat in
or out (stable while k dt / C <= 1/2, which the config check enforces).

OCV, R0, R1 and tau1 (and R2, tau2 of a cell with a second RC branch)
follow the cell's 2-D tables (SOC x T), bilinear
within each cell of the grid and held at the edges of the temperature range
(Simscape's table-based battery interpolates the same way, with
nearest-value extrapolation in T).

**Tables read per cell, when its temperature moves.** At a fixed temperature
a bilinear table is a line in SOC over each segment of the SOC grid, so every
cell keeps its four tables as lines (and the OCV's temperature slope), read
at its temperature T_ref (read_tables()); a step evaluates them as the
isothermal cell does its 1-D table. They are read again when the cell's SOC
leaves the segment or its temperature has moved more than
``battery.thermal.table_tolerance_k`` from T_ref, which bounds the parameters'
error by the tables' temperature slopes times that tolerance (0: read every
step, the exact bilinear lookup). The temperatures themselves, the heat and
the energy balance are integrated every step, exactly as before.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from .config import BatteryConfig, CellConfig
from .jit import inline_cell_kernel, kernel

TABLES = ("ocv_v", "r0_ohm", "r1_ohm", "tau1_s")
TABLES_RC2 = ("r2_ohm", "tau2_s")  # a cell's second RC branch, in a surface of its own (surface_rc2)


class ThermalParams(NamedTuple):
    lumped: bool
    t_bp: np.ndarray  # (M,) K, temperature breakpoints
    surface: np.ndarray  # ((K-1) (M-1) 16,): per grid cell (k, m), c0 + c1 s + c2 T + c3 s T of ocv, r0, r1, tau
    surface_rc2: np.ndarray  # ((K-1) (M-1) 8,): the same of r2, tau2 (a cell with a second RC branch; else zeros)
    decay: float  # exp(-h dt / C): how much of T - T_coolant is left after a step
    gain_k_per_w: float  # the temperature a constant heat source adds over a step, per watt
    coolant_k: float
    heat_capacity_j_per_k: float
    conductance_cell_w_per_k: float  # to the group's mean
    reversible: bool
    derate_start_k: float
    derate_end_k: float
    tolerance_k: float  # a cell's tables are read again when its temperature moves this far from where they were


LINE_VALUES = 10  # per cell: (A, B) of OCV, R0, R1, tau1 (f = A + B s at its temperature), and of dOCV/dT
LINE_VALUES_RC2 = 4  # per cell with a second RC branch: (A, B) of R2 and tau2


def bilinear_surface(cell: CellConfig, tables: tuple[str, ...] = TABLES) -> np.ndarray:
    """Each 2-D table as c0 + c1 s + c2 T + c3 s T per grid cell: bilinear, at three FMAs per value.

    Flat, the 16 numbers of a grid cell side by side: one cache line and a
    half per lookup, and an index the cell loop computes in two operations.
    """
    soc = np.asarray(cell.soc, float)
    t = np.asarray(cell.temperature_k, float)
    out = np.zeros((4 * len(tables), soc.size - 1, t.size - 1))
    for q, name in enumerate(tables):
        f = np.asarray(getattr(cell, f"{name}_by_temperature"), float)
        for k in range(soc.size - 1):
            for m in range(t.size - 1):
                s0, s1, t0, t1 = soc[k], soc[k + 1], t[m], t[m + 1]
                f00, f10, f01, f11 = f[k, m], f[k + 1, m], f[k, m + 1], f[k + 1, m + 1]
                area = (s1 - s0) * (t1 - t0)
                # f = [f00 (s1-s)(t1-T) + f10 (s-s0)(t1-T) + f01 (s1-s)(T-t0) + f11 (s-s0)(T-t0)] / area
                c3 = (f00 - f10 - f01 + f11) / area
                c1 = (-f00 * t1 + f10 * t1 + f01 * t0 - f11 * t0) / area
                c2 = (-f00 * s1 + f10 * s0 + f01 * s1 - f11 * s0) / area
                c0 = (f00 * s1 * t1 - f10 * s0 * t1 - f01 * s1 * t0 + f11 * s0 * t0) / area
                out[4 * q : 4 * q + 4, k, m] = (c0, c1, c2, c3)
    return np.ascontiguousarray(out.transpose(1, 2, 0)).ravel()


def params(c: BatteryConfig, dt: float) -> ThermalParams:
    t = c.thermal
    lumped = t.model == "lumped"
    h, cap = t.coolant_conductance_w_per_k, t.heat_capacity_j_per_k
    decay = math.exp(-h * dt / cap)
    # (1 - e^(-h dt/C)) / h, which tends to dt / C as h -> 0 (adiabatic)
    gain = -math.expm1(-h * dt / cap) / h if h > 0 else dt / cap
    return ThermalParams(
        lumped=lumped,
        t_bp=np.asarray(c.cell.temperature_k if lumped else [0.0, 1.0], float),
        surface=bilinear_surface(c.cell) if lumped else np.zeros(16),
        surface_rc2=bilinear_surface(c.cell, TABLES_RC2) if lumped and c.cell.r2_ohm else np.zeros(8),
        decay=decay,
        gain_k_per_w=gain,
        coolant_k=t.coolant_temperature_k,
        heat_capacity_j_per_k=cap,
        conductance_cell_w_per_k=t.cell_to_cell_conductance_w_per_k,
        reversible=t.reversible_heat,
        derate_start_k=t.derate_start_k,
        derate_end_k=t.derate_end_k,
        tolerance_k=t.table_tolerance_k,
    )


@inline_cell_kernel
def step(t0, source_w, coolant_k, decay, gain_k_per_w):
    """A cell's temperature after a step with source_w (W) held: the exact solution of the lumped equation."""
    return coolant_k + (t0 - coolant_k) * decay + source_w * gain_k_per_w


@inline_cell_kernel
def segment(s, soc_bp):
    """The SOC table's segment that holds s, counted without branches (0 to len(soc_bp) - 2)."""
    k = 0
    for b in range(1, soc_bp.size - 1):
        k += s > soc_bp[b]
    return k


@inline_cell_kernel
def _grid_cell(k, temp, t_bp):
    """(offset of the surface's grid cell for SOC segment k at temp, temp held to the range, whether it was inside)."""
    n_t = t_bp.size
    t = min(max(temp, t_bp[0]), t_bp[n_t - 1])  # held at the edges of the range, as Simscape's "nearest"
    m = 0
    for b in range(1, n_t - 1):
        m += t > t_bp[b]
    return (k * (n_t - 1) + m) * 16, t, t == temp


@inline_cell_kernel
def lookup(s, temp, soc_bp, t_bp, surface):
    """(OCV, R0, R1, tau1, dOCV/dT) of a cell at SOC s and temperature temp (K), from the 2-D tables: exact."""
    c, t, inside = _grid_cell(segment(s, soc_bp), temp, t_bp)
    st = s * t
    ocv = surface[c] + surface[c + 1] * s + surface[c + 2] * t + surface[c + 3] * st
    r0 = surface[c + 4] + surface[c + 5] * s + surface[c + 6] * t + surface[c + 7] * st
    r1 = surface[c + 8] + surface[c + 9] * s + surface[c + 10] * t + surface[c + 11] * st
    tau = surface[c + 12] + surface[c + 13] * s + surface[c + 14] * t + surface[c + 15] * st
    # beyond the range the tables are held, so the OCV no longer changes with T
    docv_dt = surface[c + 2] + surface[c + 3] * s if inside else 0.0
    return ocv, r0, r1, tau, docv_dt


@inline_cell_kernel
def read_tables(k, temp, t_bp, surface, cell_lines, segments, temperatures, g, j):
    """Write cell (g, j)'s tables at temperature temp, on SOC segment k, as lines f = A + B s into cell_lines[g, j],
    and the segment and temperature they were read at into segments[g, j] and temperatures[g, j].

    c0 + c1 s + c2 T + c3 s T at T fixed is (c0 + c2 T) + (c1 + c3 T) s; the
    OCV's slope in T, c2 + c3 s, is kept as a line too (zero beyond the range).
    """
    segments[g, j] = k
    temperatures[g, j] = temp
    c, t, inside = _grid_cell(k, temp, t_bp)
    for q in range(4):
        cell_lines[g, j, 2 * q] = surface[c + 4 * q] + surface[c + 4 * q + 2] * t
        cell_lines[g, j, 2 * q + 1] = surface[c + 4 * q + 1] + surface[c + 4 * q + 3] * t
    cell_lines[g, j, 8] = surface[c + 2] if inside else 0.0
    cell_lines[g, j, 9] = surface[c + 3] if inside else 0.0


@inline_cell_kernel
def read_tables_rc2(k, temp, t_bp, surface_rc2, cell_lines_rc2, g, j):
    """read_tables() of the second RC branch: cell (g, j)'s R2 and tau2 at temp on SOC segment k, as lines.

    Called with read_tables() and the same k and temp, so both branches' lines are of one state.
    """
    c, t, _ = _grid_cell(k, temp, t_bp)
    c = c // 2  # _grid_cell's offset counts 16 values a grid cell; this surface holds 8
    for q in range(2):
        cell_lines_rc2[g, j, 2 * q] = surface_rc2[c + 4 * q] + surface_rc2[c + 4 * q + 2] * t
        cell_lines_rc2[g, j, 2 * q + 1] = surface_rc2[c + 4 * q + 1] + surface_rc2[c + 4 * q + 3] * t


@kernel
def derating(t_max, thermal_p):
    """The share of the discharge current the BMS allows at the hottest cell's temperature (1 to 0)."""
    if not thermal_p.lumped or t_max <= thermal_p.derate_start_k:
        return 1.0
    return max(0.0, (thermal_p.derate_end_k - t_max) / (thermal_p.derate_end_k - thermal_p.derate_start_k))


def adiabatic_rise_k(heat_j: float, thermal_p: ThermalParams) -> float:
    """Closed form: the temperature rise of a cell with no path to the coolant, for heat_j put in."""
    return heat_j / thermal_p.heat_capacity_j_per_k


def approach_k(t0: float, heat_w: float, seconds: float, conductance_w_per_k: float, thermal_p: ThermalParams) -> float:
    """Closed form: a cell's temperature after `seconds` of a constant heat_w, cooled through the conductance."""
    t_inf = thermal_p.coolant_k + heat_w / conductance_w_per_k
    return t_inf + (t0 - t_inf) * math.exp(-conductance_w_per_k * seconds / thermal_p.heat_capacity_j_per_k)
