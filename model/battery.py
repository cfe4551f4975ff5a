"""Hierarchical battery pack of first-order Thevenin cells, Eq. (8) to (12), optionally with a second RC branch.

Topology: ``modules_in_series`` modules in series, each ``cells_in_series``
parallel groups in series, each group ``cells_in_parallel`` cells. Internally
the pack is an array of shape (series groups, cells per group): every cell
keeps its own SOC, RC voltage and charge throughput.

Within one time step the cell current is held constant (zero-order hold), so
the RC branch of Eq. (9) is integrated exactly and its step-average voltage is
linear in the current. Each cell is then a Thevenin source (E_j, r_j) for the
step; the cells of a group share its terminal voltage (Norton sum), the groups
add in series with the wiring resistance (Eq. 12), and the current that
delivers a given terminal power is the root of a quadratic: no iteration.

A cell parameter set with R2 and tau2 tables has a second RC branch in
series with the first (a fast and a slow polarisation, as fitted from pulse
tests): each branch is integrated exactly as Eq. (9), so the step equivalent
is E = OCV - g1 v1 - g2 v2, r = R0 + R1 (1 - g1) + R2 (1 - g2), g the step
average of each branch's free decay. Whether there is one is a constant of
the compiled step (as the thermal model is), so a first-order cell runs the
paper's code and nothing of the second branch.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from . import thermal
from .config import BALANCING_MODES as BALANCING_MODE_NAMES
from .config import BatteryConfig
from .jit import as_float, cell_kernel, inline_cell_kernel, inline_kernel, kernel
from .units import C_PER_AH, WH_PER_KWH

# What limited the pack current in a step (the `limit` column of the time series).
LIMIT_NONE = 0
LIMIT_VOLTAGE = 1  # discharge: a cell at its minimum voltage
LIMIT_SOC = 2  # discharge: a cell at its minimum SOC
LIMIT_POWER = 3  # discharge: the pack's maximum power E^2/4r
LIMIT_REGEN = -1  # charge: a cell at its maximum voltage or SOC, or the pack full
LIMIT_TEMPERATURE = 4  # discharge: the BMS derating for the hottest cell's temperature (battery.thermal)

BALANCING_MODES = {name: code for code, name in enumerate(BALANCING_MODE_NAMES)}  # name -> the kernels' code
# The isothermal step keeps each cell's table segment (StepCoefficients.segment_lines): 8 rows of lines (OCV,
# R0, R1, tau1: intercept, slope) and 4 of lines_rc2. Its bounds are finite sentinels, not infinities: the cell
# kernels compile with fastmath, which lets LLVM assume that no value is infinite.
SEGMENT_ROWS = 12
SEGMENT_UNSET = 1e300  # low bound of an empty cache, and the open ends of the first and last segments
SERIES_LIMIT = 0.01  # dt/tau below which the step average of an RC decay is its Taylor series (_gamma_series)


class PackParams(NamedTuple):
    n_modules: int
    groups_per_module: int
    soc_bp: np.ndarray  # (K,) table breakpoints
    ocv_v: np.ndarray  # (K,) V, the OCV table (closed forms outside the loop)
    lines: np.ndarray  # (8, K-1) per table segment: intercept and slope in SOC of ocv, r0, r1, tau
    capacity_c: np.ndarray  # (G, P) C, per cell
    inv_capacity_per_c: np.ndarray  # (G, P) 1/C
    group_capacity_c: np.ndarray  # (G,) C
    module_capacity_c: np.ndarray  # (modules,) C, sum of its groups'
    pack_capacity_c: float  # sum of the modules'
    r_scale: np.ndarray  # (G, P) resistance multiplier per cell
    r_wire_ohm: float
    v_min_v: float
    v_max_v: float
    soc_min: float
    soc_regen_max: float
    soc_guard: float  # SOC distance from a limit within which cell SOC bounds are checked
    balancing: int  # BALANCING_MODES
    balance_threshold_soc: float
    balance_dead_band_soc: float
    bleed_conductance_s: float  # passive: 1 / the bleed resistor
    transfer_current_a: float  # active
    transfer_efficiency: float  # active
    two_rc: bool  # the cell has a second RC branch (battery.cell.r2_ohm, tau2_s)
    lines_rc2: np.ndarray  # (4, K-1) per table segment: intercept and slope in SOC of r2, tau2 (zeros without)


class PackState(NamedTuple):
    soc: np.ndarray  # (G, P)
    v_rc: np.ndarray  # (G, P) V, Eq. (9)
    v_rc2: np.ndarray  # (G, P) V, the second RC branch's (zero without one)
    throughput: np.ndarray  # (G, P) C, |i| integrated
    soc_flat: np.ndarray  # (G*P,) the same memory as soc, for passes over every cell (soc_extremes)
    temperature: np.ndarray  # (G, P) K (battery.thermal.model=lumped; else the initial temperature, unused)
    balancing_on: np.ndarray  # (G,) 1.0 where the BMS balances this group (passive) or its module (active)


class StepCoefficients(NamedTuple):
    """Per-cell Thevenin equivalent of the coming step, and per-group summaries (work arrays)."""

    e: np.ndarray  # (G, P) V
    inv_r: np.ndarray  # (G, P) S, 1/r of the cell's step equivalent
    r0: np.ndarray  # (G, P) Ohm
    r1: np.ndarray  # (G, P) Ohm
    a: np.ndarray  # (G, P) exp(-dt/tau)
    r2: np.ndarray  # (G, P) Ohm, of the second RC branch (two_rc)
    a2: np.ndarray  # (G, P) exp(-dt/tau2) (two_rc)
    ocv: np.ndarray  # (G, P) V
    i: np.ndarray  # (G, P) A, cell current of the step (written by advance)
    cell_lines: np.ndarray  # (G, P, 10) battery.thermal: each cell's tables at its temperature (thermal.read_tables)
    cell_lines_rc2: np.ndarray  # (G, P, 4) battery.thermal with two_rc: the second branch's (thermal.read_tables_rc2)
    line_segment: np.ndarray  # (G, P) int, the SOC segment they were read on
    segment_lines: np.ndarray  # (G, 12, P) isothermal: each cell's segment of lines and lines_rc2, rows before cells
    segment_low: np.ndarray  # (G, P) the SOC above which that segment holds (SEGMENT_UNSET: none cached)
    segment_high: np.ndarray  # (G, P) and up to which it holds
    line_temperature_k: np.ndarray  # (G, P) K, and the temperature
    e_group: np.ndarray  # (G,) V
    r_group: np.ndarray  # (G,) Ohm
    v_group: np.ndarray  # (G,) V, group terminal voltage of the step (written by advance)
    charge_group: np.ndarray  # (G,) C, charge held after the step: sum of its cells' SOC x capacity
    v_module: np.ndarray  # (modules,) V, module terminal voltage of the step
    charge_module: np.ndarray  # (modules,) C, charge held after the step
    x_group: np.ndarray  # (G,) A, what the balancing draws from a group on top of the pack current (model/balancing.py)
    t_group: np.ndarray  # (G,) K, mean cell temperature after the step
    t_module: np.ndarray  # (modules,) K, mean cell temperature after the step


class PackStep(NamedTuple):
    """What one step of advance() did, and the pack's equivalent for the next step."""

    terminal_v: float  # pack terminal voltage over the step (wiring included)
    e_pack_v: float  # open-circuit voltage of the next step's equivalent
    r_pack_ohm: float  # its resistance (wiring included)
    soc_pack: float  # capacity-weighted pack SOC after the step
    cell_ohmic_loss_j: float  # sum of R0 i^2 dt
    cell_polarisation_j: float  # what the RC branches took: dissipated, or still stored
    chemical_flow_j: float  # sum of OCV i dt: the chemical energy released
    i_max_voltage_a: float  # next step: the most pack current before a group reaches v_min
    i_min_voltage_a: float  # next step: the least (most negative) before a group reaches v_max
    v_group_min_v: float  # of this step: the lowest group (= cell) terminal voltage
    v_group_max_v: float  # and the highest
    balancing_j: float  # what the balancing took from the groups: bleed heat, or the converter's loss
    cell_heat_j: float  # battery.thermal: the cells' losses, (OCV - v) i dt, into their thermal masses
    reversible_heat_j: float  # battery.thermal: the entropic heat -i T dU/dT dt
    coolant_heat_j: float  # battery.thermal: what left the cells for the coolant
    t_min_k: float  # after the step: the coldest cell
    t_max_k: float  # and the hottest


def nominal_voltage_v(c: BatteryConfig) -> float:
    """Eq. (12) at nominal cell voltage; it must count the N_s cells in series in each module."""
    return c.modules_in_series * c.cells_in_series * c.cell.voltage_nominal_v


def nominal_capacity_ah(c: BatteryConfig) -> float:
    """Q_pack = N_p * Q_cell (Sec. VI-C)."""
    return c.cells_in_parallel * c.cell.capacity_ah


def nominal_energy_kwh(c: BatteryConfig) -> float:
    """The pack's rated energy, its nominal voltage times its capacity (Table 6's E_pack)."""
    return nominal_voltage_v(c) * nominal_capacity_ah(c) / WH_PER_KWH


def params(c: BatteryConfig, dt_max: float) -> PackParams:
    """Pack parameters for steps of at most dt_max seconds."""
    g = c.modules_in_series * c.cells_in_series
    shape = (g, c.cells_in_parallel)
    rng = np.random.default_rng(c.spread.seed)
    # Draw in a fixed order so that one spread does not change with another.
    # Clipped to +-50 % so that no draw gives a non-physical (or negative) cell.
    cap_scale = np.clip(1.0 + c.spread.capacity_rel_std * rng.standard_normal(shape), 0.5, 1.5)
    r_scale = np.clip(1.0 + c.spread.resistance_rel_std * rng.standard_normal(shape), 0.5, 1.5)
    if c.spread.group_capacity_scale:  # measured group differences (a fit), on top of the draw
        cap_scale = cap_scale * np.asarray(c.spread.group_capacity_scale, float)[:, None]
    if c.spread.group_resistance_scale:
        r_scale = r_scale * np.asarray(c.spread.group_resistance_scale, float)[:, None]
    cell = c.cell
    capacity = cap_scale * cell.capacity_ah * C_PER_AH
    # No cell can carry more than what its ohmic resistance allows between the
    # voltage limits and the OCV table (x4 for the RC voltage and margin); in
    # one step that moves its SOC by at most soc_guard, so further from a SOC
    # limit than this the per-cell SOC bounds cannot bind and are skipped.
    r0_min = min(cell.r0_ohm) * float(r_scale.min())
    swing = max(max(cell.ocv_v) - c.cell_voltage_min_v, c.cell_voltage_max_v - min(cell.ocv_v), 0.1)
    soc_guard = 4.0 * swing / r0_min * dt_max / float(capacity.min())
    group_capacity = capacity.sum(axis=1)
    # summed one group after another, as the record sums the groups' charge
    module_capacity = np.array([sum(m.tolist()) for m in group_capacity.reshape(c.modules_in_series, -1)])
    return PackParams(
        n_modules=c.modules_in_series,
        groups_per_module=c.cells_in_series,
        soc_bp=np.asarray(cell.soc, float),
        ocv_v=np.asarray(cell.ocv_v, float),
        lines=_segment_lines(cell),
        capacity_c=capacity,
        inv_capacity_per_c=1.0 / capacity,
        group_capacity_c=group_capacity,
        module_capacity_c=module_capacity,
        pack_capacity_c=float(sum(module_capacity.tolist())),
        r_scale=r_scale,
        r_wire_ohm=c.wiring_resistance_ohm,
        v_min_v=c.cell_voltage_min_v,
        v_max_v=c.cell_voltage_max_v,
        soc_min=c.soc_min,
        soc_regen_max=c.soc_regen_max,
        soc_guard=soc_guard,
        balancing=BALANCING_MODES[c.balancing.mode],
        balance_threshold_soc=c.balancing.threshold_soc,
        balance_dead_band_soc=c.balancing.dead_band_soc,
        bleed_conductance_s=1.0 / c.balancing.bleed_resistance_ohm,
        transfer_current_a=c.balancing.transfer_current_a,
        transfer_efficiency=c.balancing.transfer_efficiency,
        two_rc=bool(cell.r2_ohm),
        lines_rc2=_segment_lines(cell, (cell.r2_ohm, cell.tau2_s)) if cell.r2_ohm else np.zeros((4, len(cell.soc) - 1)),
    )


def _segment_lines(cell, tables=None) -> np.ndarray:
    """Each table as intercept + slope * SOC per segment: the same linear
    interpolation, at two flops per value in the cell loop."""
    soc = np.asarray(cell.soc, float)
    rows = []
    for table in tables or (cell.ocv_v, cell.r0_ohm, cell.r1_ohm, cell.tau1_s):
        t = np.asarray(table, float)
        slope = np.diff(t) / np.diff(soc)
        rows += [t[:-1] - slope * soc[:-1], slope]
    return np.ascontiguousarray(rows)


def initial_state(c: BatteryConfig, p: PackParams) -> PackState:
    rng = np.random.default_rng(c.spread.seed + 1)
    soc = c.soc_initial + c.spread.soc_std * rng.standard_normal(p.capacity_c.shape)
    if c.imbalance.module_soc_offsets:  # the same offset for every cell of a module
        soc += np.repeat(np.asarray(c.imbalance.module_soc_offsets, float), c.cells_in_series)[:, None]
    if c.spread.group_soc_offset:
        soc += np.asarray(c.spread.group_soc_offset, float)[:, None]
    soc = np.ascontiguousarray(np.clip(soc, 0.0, 1.0))
    return PackState(
        soc=soc,
        v_rc=np.zeros(p.capacity_c.shape),
        v_rc2=np.zeros(p.capacity_c.shape),
        throughput=np.zeros(p.capacity_c.shape),
        soc_flat=soc.reshape(-1),
        temperature=np.full(p.capacity_c.shape, c.thermal.initial_temperature_k),
        balancing_on=np.zeros(p.capacity_c.shape[0]),
    )


def work_arrays(p: PackParams) -> StepCoefficients:
    shape = p.capacity_c.shape
    per_cell = ("e", "inv_r", "r0", "r1", "a", "r2", "a2", "ocv", "i", "line_segment", "line_temperature_k")
    per_module = ("v_module", "charge_module", "t_module")
    size = {
        name: shape if name in per_cell else p.n_modules if name in per_module else shape[0]
        for name in StepCoefficients._fields
    }
    size["cell_lines"] = (*shape, thermal.LINE_VALUES)
    size["cell_lines_rc2"] = (*shape, thermal.LINE_VALUES_RC2)
    size["segment_lines"] = (shape[0], SEGMENT_ROWS, shape[1])
    arrays = {name: np.zeros(n) for name, n in size.items()}
    arrays["line_segment"] = np.zeros(shape, np.int64)
    arrays["segment_low"] = np.full(shape, SEGMENT_UNSET)  # no SOC lies in (UNSET, -UNSET]: read at the first step
    arrays["segment_high"] = np.full(shape, -SEGMENT_UNSET)
    return StepCoefficients(**arrays)


# --------------------------------------------------------------------------
# closed forms on the pack as a whole (analytics and tests)


def cell_ocv(soc, p: PackParams):
    """Eq. (10): V0(SOC) by linear interpolation of the table."""
    return np.interp(soc, p.soc_bp, p.ocv_v)


def ocv_integral(soc, p: PackParams):
    """int_0^soc V0(s) ds (V), exact for the piecewise-linear table."""
    soc = np.asarray(soc, float)
    seg = np.diff(p.soc_bp) * 0.5 * (p.ocv_v[1:] + p.ocv_v[:-1])
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    k = np.clip(np.searchsorted(p.soc_bp, soc, side="right") - 1, 0, len(p.soc_bp) - 2)
    v = np.interp(soc, p.soc_bp, p.ocv_v)
    return cum[k] + (soc - p.soc_bp[k]) * 0.5 * (p.ocv_v[k] + v)


def chemical_energy(soc: np.ndarray, p: PackParams) -> float:
    """Energy (J) the cells hold above SOC 0: sum over cells of Q_j * int_0^soc V0."""
    return float(np.sum(p.capacity_c * ocv_integral(soc, p)))


def series_groups(p: PackParams) -> int:
    return p.n_modules * p.groups_per_module


def pack_capacity_ah(p: PackParams) -> float:
    """Mean capacity of a series group (80 Ah for 16 cells of 5 Ah)."""
    return float(p.group_capacity_c.mean() / C_PER_AH)


def pack_soc(soc: np.ndarray, p: PackParams) -> float:
    return float(np.sum(soc * p.capacity_c) / np.sum(p.capacity_c))


# --------------------------------------------------------------------------
# the step, compiled


@inline_kernel
def _gamma_series(x):
    """(1 - exp(-x))/x by its Taylor series: exact to double precision for x < SERIES_LIMIT, and free of
    branches and calls, so that a loop over cells that uses it can be vectorised."""
    return 1.0 - x * (0.5 - x * (1.0 / 6.0 - x * (1.0 / 24.0 - x * (1.0 / 120.0 - x / 720.0))))


@inline_kernel
def _expm1_ratio(x):
    """(exp(-x), (1 - exp(-x))/x) for x = dt/tau > 0.

    For the small x of a 0.1 s step (dt/tau < 0.01) the Taylor series is exact
    to double precision and several times cheaper than exp and a division.
    """
    if x < SERIES_LIMIT:
        g = _gamma_series(x)
        return 1.0 - x * g, g
    a = math.exp(-x)
    return a, (1.0 - a) / x


@inline_cell_kernel
def _store_equivalent(ocv, r0, r1, tau, v_rc, dt, w, g, j):
    """Write the Thevenin equivalent of cell (g, j), of these parameters, for a step of dt into w; return (E_j, 1/r_j).

    Eq. (8) with the RC voltage of Eq. (9) averaged over the step, so that
    the cell voltage is E_j - r_j i for a constant cell current i.
    """
    a, gamma = _expm1_ratio(dt / tau)  # gamma: step-average of the free RC decay
    e = ocv - gamma * v_rc
    inv_r = 1.0 / (r0 + r1 * (1.0 - gamma))
    w.e[g, j] = e
    w.inv_r[g, j] = inv_r
    w.r0[g, j] = r0
    w.r1[g, j] = r1
    w.a[g, j] = a
    w.ocv[g, j] = ocv
    return e, inv_r


@inline_cell_kernel
def _equivalent_lines(s, v_rc, scale, dt, cell_lines, w, g, j):
    """_store_equivalent from cell (g, j)'s own lines, its tables at its temperature (battery.thermal.model=lumped)."""
    ocv = cell_lines[g, j, 0] + cell_lines[g, j, 1] * s
    r0 = scale * (cell_lines[g, j, 2] + cell_lines[g, j, 3] * s)
    r1 = scale * (cell_lines[g, j, 4] + cell_lines[g, j, 5] * s)
    tau = cell_lines[g, j, 6] + cell_lines[g, j, 7] * s
    return _store_equivalent(ocv, r0, r1, tau, v_rc, dt, w, g, j)


@inline_cell_kernel
def _store_equivalent_2rc(ocv, r0, r1, tau, r2, tau2, v_rc, v_rc2, dt, w, g, j):
    """_store_equivalent of a cell with a second RC branch: each branch's step average, as Eq. (9)."""
    a, gamma = _expm1_ratio(dt / tau)
    a2, gamma2 = _expm1_ratio(dt / tau2)
    e = ocv - gamma * v_rc - gamma2 * v_rc2
    inv_r = 1.0 / (r0 + r1 * (1.0 - gamma) + r2 * (1.0 - gamma2))
    w.e[g, j] = e
    w.inv_r[g, j] = inv_r
    w.r0[g, j] = r0
    w.r1[g, j] = r1
    w.a[g, j] = a
    w.r2[g, j] = r2
    w.a2[g, j] = a2
    w.ocv[g, j] = ocv
    return e, inv_r


@inline_cell_kernel
def _equivalent_lines_2rc(s, v_rc, v_rc2, scale, dt, cell_lines, cell_lines_rc2, w, g, j):
    """_equivalent_lines of a cell with a second RC branch (battery.thermal.model=lumped)."""
    ocv = cell_lines[g, j, 0] + cell_lines[g, j, 1] * s
    r0 = scale * (cell_lines[g, j, 2] + cell_lines[g, j, 3] * s)
    r1 = scale * (cell_lines[g, j, 4] + cell_lines[g, j, 5] * s)
    tau = cell_lines[g, j, 6] + cell_lines[g, j, 7] * s
    r2 = scale * (cell_lines_rc2[g, j, 0] + cell_lines_rc2[g, j, 1] * s)
    tau2 = cell_lines_rc2[g, j, 2] + cell_lines_rc2[g, j, 3] * s
    return _store_equivalent_2rc(ocv, r0, r1, tau, r2, tau2, v_rc, v_rc2, dt, w, g, j)


@inline_cell_kernel
def _segment_tables(sl, g, j, s, scale):
    """(OCV, R0, R1, tau1) of cell (g, j) at SOC s from its kept segment (Eq. 10), R scaled by the cell's spread."""
    ocv = sl[g, 0, j] + sl[g, 1, j] * s
    r0 = scale * (sl[g, 2, j] + sl[g, 3, j] * s)
    r1 = scale * (sl[g, 4, j] + sl[g, 5, j] * s)
    tau = sl[g, 6, j] + sl[g, 7, j] * s
    return ocv, r0, r1, tau


@inline_cell_kernel
def _segment_tables_rc2(sl, g, j, s, scale):
    """(R2, tau2) of cell (g, j) at SOC s from its kept segment."""
    return scale * (sl[g, 8, j] + sl[g, 9, j] * s), sl[g, 10, j] + sl[g, 11, j] * s


@cell_kernel
def keep_segments(g, soc_a, p, w):
    """Keep, for each cell of group g whose SOC left its kept segment, the segment that holds it now."""
    soc_bp, lines, lines_rc2, sl, low, high = (
        p.soc_bp,
        p.lines,
        p.lines_rc2,
        w.segment_lines,
        w.segment_low,
        w.segment_high,
    )
    last = soc_bp.size - 2
    for j in range(soc_a.shape[1]):
        s = soc_a[g, j]
        if s > low[g, j] and s <= high[g, j]:
            continue
        k = thermal.segment(s, soc_bp)
        low[g, j] = soc_bp[k] if k > 0 else -SEGMENT_UNSET
        high[g, j] = soc_bp[k + 1] if k < last else SEGMENT_UNSET
        for r in range(8):
            sl[g, r, j] = lines[r, k]
        for r in range(4):
            sl[g, 8 + r, j] = lines_rc2[r, k]


@cell_kernel
def group_equivalents(g, state, p, dt, w, two_rc):
    """_store_equivalent (or its _2rc) of every cell of group g, from their kept segments: the exact step,
    exp and all; return the group's (conductance, sum of E_j / r_j)."""
    soc_a, vrc_a, vrc2_a, r_scale, sl = state.soc, state.v_rc, state.v_rc2, p.r_scale, w.segment_lines
    conductance = 0.0
    current_sum = 0.0
    for j in range(soc_a.shape[1]):
        s = soc_a[g, j]
        ocv, r0, r1, tau = _segment_tables(sl, g, j, s, r_scale[g, j])
        if two_rc:
            r2, tau2 = _segment_tables_rc2(sl, g, j, s, r_scale[g, j])
            e, inv_r = _store_equivalent_2rc(ocv, r0, r1, tau, r2, tau2, vrc_a[g, j], vrc2_a[g, j], dt, w, g, j)
        else:
            e, inv_r = _store_equivalent(ocv, r0, r1, tau, vrc_a[g, j], dt, w, g, j)
        conductance += inv_r
        current_sum += e * inv_r
    return conductance, current_sum


@inline_kernel
def _voltage_bounds(eg, rg, v_min, v_max, i_max, i_min):
    """(i_max, i_min) tightened by one group of equivalent (eg, rg): no group past v_min or v_max.

    Compared as products (rg > 0), so a division only where a bound tightens.
    """
    if eg - v_min < i_max * rg:
        i_max = (eg - v_min) / rg
    if eg - v_max > i_min * rg:
        i_min = (eg - v_max) / rg
    return i_max, i_min


@cell_kernel
def rest(state, p, dt, w, thermal_p):
    """The pack at t = 0, at rest: every cell's equivalent for the first step, and the record of the instant.

    Returns a PackStep with no current: the terminal voltage is the
    open-circuit one, and the losses are zero. Later steps get theirs from
    advance() (or advance_thermal(), thermal_p a thermal.ThermalParams).
    """
    soc_a, vrc_a, vrc2_a, r_scale, capacity = state.soc, state.v_rc, state.v_rc2, p.r_scale, p.capacity_c
    n_g, n_p = soc_a.shape
    gpm = p.groups_per_module
    e_pack = 0.0
    r_pack = p.r_wire_ohm
    q_all = 0.0
    i_max = math.inf
    i_min = -math.inf
    v_lo = math.inf
    v_hi = -math.inf
    t_lo = math.inf
    t_hi = -math.inf
    for m in range(p.n_modules):
        v_mod = 0.0
        q_mod = 0.0
        t_mod = 0.0
        for g in range(m * gpm, (m + 1) * gpm):
            conductance = 0.0
            current_sum = 0.0
            q_g = 0.0
            t_g = 0.0
            if not thermal_p.lumped:
                keep_segments(g, soc_a, p, w)
                conductance, current_sum = group_equivalents(g, state, p, dt, w, p.two_rc)
            for j in range(n_p):
                s = soc_a[g, j]
                if thermal_p.lumped:
                    temp = state.temperature[g, j]
                    k = thermal.segment(s, p.soc_bp)
                    thermal.read_tables(
                        k,
                        temp,
                        thermal_p.t_bp,
                        thermal_p.surface,
                        w.cell_lines,
                        w.line_segment,
                        w.line_temperature_k,
                        g,
                        j,
                    )
                    if p.two_rc:
                        thermal.read_tables_rc2(k, temp, thermal_p.t_bp, thermal_p.surface_rc2, w.cell_lines_rc2, g, j)
                        e, inv_r = _equivalent_lines_2rc(
                            s, vrc_a[g, j], vrc2_a[g, j], r_scale[g, j], dt, w.cell_lines, w.cell_lines_rc2, w, g, j
                        )
                    else:
                        e, inv_r = _equivalent_lines(s, vrc_a[g, j], r_scale[g, j], dt, w.cell_lines, w, g, j)
                    t_g += temp
                    t_lo = min(t_lo, temp)
                    t_hi = max(t_hi, temp)
                    conductance += inv_r
                    current_sum += e * inv_r
                q_g += s * capacity[g, j]
                w.i[g, j] = 0.0
            rg = 1.0 / conductance
            eg = current_sum / conductance
            w.r_group[g] = rg
            w.e_group[g] = eg
            w.v_group[g] = eg
            w.charge_group[g] = q_g  # advance() carries it on from the group current
            e_pack += eg
            r_pack += rg
            v_mod += eg
            q_mod += q_g
            v_lo = min(v_lo, eg)
            v_hi = max(v_hi, eg)
            i_max, i_min = _voltage_bounds(eg, rg, p.v_min_v, p.v_max_v, i_max, i_min)
            w.t_group[g] = t_g / n_p if thermal_p.lumped else math.nan
            t_mod += t_g
        w.v_module[m] = v_mod
        w.charge_module[m] = q_mod
        w.t_module[m] = t_mod / (gpm * n_p) if thermal_p.lumped else math.nan
        q_all += q_mod
    if not thermal_p.lumped:
        t_lo = t_hi = math.nan
    return PackStep(
        e_pack,
        e_pack,
        r_pack,
        q_all / p.pack_capacity_c,
        0.0,
        0.0,
        0.0,
        i_max,
        i_min,
        v_lo,
        v_hi,
        0.0,
        0.0,
        0.0,
        0.0,
        t_lo,
        t_hi,
    )


@kernel
def current_for_power(power, e_pack, r_pack):
    """Eq. (12)-(13): I with (E - r I) I = P; the smaller root, in a form stable as P -> 0.

    A power above the pack's maximum E^2/4r returns the current of that maximum.
    """
    disc = e_pack * e_pack - 4.0 * r_pack * power
    if disc <= 0.0:
        return e_pack / (2.0 * r_pack)
    return 2.0 * power / (e_pack + math.sqrt(disc))


@kernel
def current_limits(e_pack, r_pack, i_max_voltage, i_min_voltage, regen_allowed, derate):
    """Range [i_min, i_max] of pack current the cells' voltages allow this step, and why i_max binds.

    Discharge: no group below v_min; charge: none above v_max (the bounds
    that rest() and advance() found with the step's equivalents); and never
    past the pack's maximum power; derate (0 to 1, thermal.derating) scales
    what discharge is left for the hottest cell. The cell SOC bounds are
    added by soc_limits, only in the steps that can meet one.
    """
    i_max = e_pack / (2.0 * r_pack)
    why = LIMIT_POWER
    if i_max_voltage < i_max:
        i_max = i_max_voltage
        why = LIMIT_VOLTAGE
    if derate < 1.0:
        i_max *= derate
        why = LIMIT_TEMPERATURE
    i_min = max(i_min_voltage, -1e12 if regen_allowed else 0.0)
    return min(i_min, 0.0), max(i_max, 0.0), why


# IEEE 754 doubles compare as integers once the magnitude bits of the
# negative ones are flipped: x ^ ((x >> 63) & _MAGNITUDE) is monotonic in the
# value, and its own inverse. Integer extremes vectorise where float ones do not.
_MAGNITUDE = np.int64(0x7FFFFFFFFFFFFFFF)


@kernel
def soc_extremes(soc_flat):
    """(lowest, highest) of the cell SOCs, exactly, in one vectorised pass.

    Flat: over (G, P) the pass vectorises per row of P cells, three times slower.
    """
    bits = soc_flat.view(np.int64)
    lo = _MAGNITUDE
    hi = -_MAGNITUDE - 1
    for k in range(bits.size):
        key = bits[k] ^ ((bits[k] >> 63) & _MAGNITUDE)
        lo = min(lo, key)
        hi = max(hi, key)
    return as_float(lo ^ ((lo >> 63) & _MAGNITUDE)), as_float(hi ^ ((hi >> 63) & _MAGNITUDE))


@kernel
def near_soc_limit(soc_low, soc_high, current, soc_min, soc_guard):
    """Whether a step of this pack current can take a cell past a SOC limit.

    No cell carries more current than soc_guard allows for (params), so a
    discharge further than that above soc_min, or a charge further than that
    below 1, cannot meet a SOC bound and the per-cell pass is skipped.
    """
    if current > 0.0:
        return soc_low < soc_min + soc_guard
    return current < 0.0 and soc_high > 1.0 - soc_guard


@kernel
def soc_limits(state, p, dt, w, i_min, i_max, why):
    """(i_min, i_max, why) tightened so that no cell passes soc_min or SOC 1 in the step.

    A cell's current is i_j = (E_j - E_g)/r_j + (r_g/r_j) I, so each cell's
    SOC room is a bound on the pack current I.
    """
    n_g, n_p = state.soc.shape
    for g in range(n_g):
        eg = w.e_group[g]
        rg = w.r_group[g]
        for j in range(n_p):
            offset = (w.e[g, j] - eg) * w.inv_r[g, j]
            gain = rg * w.inv_r[g, j]
            room_down = (state.soc[g, j] - p.soc_min) * p.capacity_c[g, j] / dt
            room_up = (1.0 - state.soc[g, j]) * p.capacity_c[g, j] / dt
            isoc = (room_down - offset) / gain
            if isoc < i_max:
                i_max = isoc
                why = LIMIT_SOC
            i_min = max(i_min, (-room_up - offset) / gain)
    return min(i_min, 0.0), max(i_max, 0.0), why


def _pack_step(lumped, two_rc):
    """The pack's step, advance() (isothermal, the paper's) or advance_thermal() (lumped: lumped=True), and
    each for a cell with a second RC branch (two_rc=True): advance_2rc(), advance_thermal_2rc().

    One source compiled four times: lumped and two_rc are constants of each
    compiled function, so the isothermal first-order one has none of the
    thermal or second-branch lines, not even a branch, and runs as fast as it did alone. Each is named for what it is
    before it is compiled: numba files a cached function by its name and
    line, and two entries of one index written by two processes at once can
    pair one's key with the other's code.
    """

    def step(state, p, dt, w, current, track_cells, thermal_p):
        soc_a, vrc_a, thr_a, temp_a = state.soc, state.v_rc, state.throughput, state.temperature
        vrc2_a, r2_a, a2_a, cl2 = state.v_rc2, w.r2, w.a2, w.cell_lines_rc2
        surface2 = thermal_p.surface_rc2
        e_a, inv_r_a, r0_a, r1_a, a_a, ocv_a, i_a = w.e, w.inv_r, w.r0, w.r1, w.a, w.ocv, w.i
        cl, seg_a, t_ref_a = w.cell_lines, w.line_segment, w.line_temperature_k
        inv_cap, r_scale, soc_bp = p.inv_capacity_per_c, p.r_scale, p.soc_bp
        sl, low, high = w.segment_lines, w.segment_low, w.segment_high
        e_g, r_g, v_g, q_g, x_g, t_grp = w.e_group, w.r_group, w.v_group, w.charge_group, w.x_group, w.t_group
        t_bp, surface, tolerance, reversible = (
            thermal_p.t_bp,
            thermal_p.surface,
            thermal_p.tolerance_k,
            thermal_p.reversible,
        )
        coolant, decay, gain, k_cell = (
            thermal_p.coolant_k,
            thermal_p.decay,
            thermal_p.gain_k_per_w,
            thermal_p.conductance_cell_w_per_k,
        )
        n_p = soc_a.shape[1]
        gpm = p.groups_per_module
        v_cells = 0.0
        e_next = 0.0
        r_next = p.r_wire_ohm
        q_all = 0.0
        ohmic = 0.0
        chem = 0.0
        balancing = 0.0
        heat = 0.0
        rev = 0.0
        warming = 0.0
        i_max = math.inf
        i_min = -math.inf
        v_lo = math.inf
        v_hi = -math.inf
        t_lo = math.inf
        t_hi = -math.inf
        m = 0  # the module of group g; one loop over the groups, g from 0, so that no index can be negative
        k = 0  # g's place in its module
        v_mod = 0.0
        q_mod = 0.0
        t_mod = 0.0
        for g in range(e_g.size):
            i_group = current + x_g[g]
            vg = e_g[g] - r_g[g] * i_group
            v_g[g] = vg
            v_cells += vg
            v_mod += vg
            v_lo = min(v_lo, vg)
            v_hi = max(v_hi, vg)
            balancing += vg * x_g[g]
            t_mean = t_grp[g]
            conductance = 0.0
            current_sum = 0.0
            t_sum = 0.0
            moved = 0  # cells whose SOC left their kept segment (isothermal)
            inexact = 0  # and RC branches too fast for the series
            for j in range(n_p):
                i = (e_a[g, j] - vg) * inv_r_a[g, j]
                v_inf = r1_a[g, j] * i
                v1 = v_inf + (vrc_a[g, j] - v_inf) * a_a[g, j]  # Eq. (9), exact for constant i
                ohmic += r0_a[g, j] * i * i
                chem += ocv_a[g, j] * i
                vrc_a[g, j] = v1
                if two_rc:
                    v_inf2 = r2_a[g, j] * i
                    v2 = v_inf2 + (vrc2_a[g, j] - v_inf2) * a2_a[g, j]
                    vrc2_a[g, j] = v2
                s0 = soc_a[g, j]
                s = s0 - i * dt * inv_cap[g, j]  # Eq. (11)
                soc_a[g, j] = s
                if track_cells:
                    i_a[g, j] = i
                if lumped:
                    t0 = temp_a[g, j]
                    q = (ocv_a[g, j] - vg) * i  # the cell's loss: R0 i^2 and what enters its RC branch
                    if reversible:  # dU/dT where the step's OCV was read
                        q_rev = -i * t0 * (cl[g, j, 8] + cl[g, j, 9] * s0)
                        rev += q_rev
                        q += q_rev
                    t1 = thermal.step(t0, q + k_cell * (t_mean - t0), coolant, decay, gain)
                    temp_a[g, j] = t1
                    heat += q
                    t_sum += t1
                    t_lo = min(t_lo, t1)
                    t_hi = max(t_hi, t1)
                    k_s = thermal.segment(s, soc_bp)
                    if k_s != seg_a[g, j] or abs(t1 - t_ref_a[g, j]) > tolerance:
                        thermal.read_tables(k_s, t1, t_bp, surface, cl, seg_a, t_ref_a, g, j)
                        if two_rc:
                            thermal.read_tables_rc2(k_s, t1, t_bp, surface2, cl2, g, j)
                    if two_rc:
                        e, inv_r = _equivalent_lines_2rc(s, v1, v2, r_scale[g, j], dt, cl, cl2, w, g, j)
                    else:
                        e, inv_r = _equivalent_lines(s, v1, r_scale[g, j], dt, cl, w, g, j)
                else:
                    # The equivalent from the cell's kept segment and the series of the RC average, with no
                    # branch or call, so that LLVM vectorises this loop over the group's cells; a cell that
                    # left its segment, or an RC branch fast enough for the series to be inexact, has the
                    # group done again below, exactly.
                    moved += (s <= low[g, j]) | (s > high[g, j])
                    ocv, r0, r1, tau = _segment_tables(sl, g, j, s, r_scale[g, j])
                    x = dt / tau
                    gamma = _gamma_series(x)
                    inexact += not (x < SERIES_LIMIT)
                    e = ocv - gamma * v1  # as _store_equivalent (and its _2rc) write it
                    r_eq = r0 + r1 * (1.0 - gamma)
                    if two_rc:
                        r2, tau2 = _segment_tables_rc2(sl, g, j, s, r_scale[g, j])
                        x2 = dt / tau2
                        gamma2 = _gamma_series(x2)
                        inexact += not (x2 < SERIES_LIMIT)
                        e -= gamma2 * v2
                        r_eq += r2 * (1.0 - gamma2)
                        r2_a[g, j] = r2
                        a2_a[g, j] = 1.0 - x2 * gamma2
                    inv_r = 1.0 / r_eq
                    e_a[g, j] = e
                    inv_r_a[g, j] = inv_r
                    r0_a[g, j] = r0
                    r1_a[g, j] = r1
                    a_a[g, j] = 1.0 - x * gamma
                    ocv_a[g, j] = ocv
                conductance += inv_r
                current_sum += e * inv_r
            if track_cells:
                for j in range(n_p):
                    thr_a[g, j] += abs(i_a[g, j]) * dt
            if not lumped and (moved or inexact):
                if moved:
                    keep_segments(g, soc_a, p, w)
                conductance, current_sum = group_equivalents(g, state, p, dt, w, two_rc)
            if lumped:
                # what the group's cells warmed; t_mean is the mean they started from, so their conduction
                # flows, k (t_mean - t0), sum to zero and move no heat in or out of the group
                warming += t_sum - t_mean * n_p
                t_grp[g] = t_sum / n_p
                t_mod += t_sum
            charge = q_g[g] - i_group * dt
            q_g[g] = charge
            q_mod += charge
            rg = 1.0 / conductance
            eg = current_sum / conductance
            r_g[g] = rg
            e_g[g] = eg
            e_next += eg
            r_next += rg
            i_max, i_min = _voltage_bounds(eg, rg, p.v_min_v, p.v_max_v, i_max, i_min)
            k += 1
            if k == gpm:
                w.v_module[m] = v_mod
                w.charge_module[m] = q_mod
                if lumped:
                    w.t_module[m] = t_mod / (gpm * n_p)
                q_all += q_mod
                v_mod = 0.0
                q_mod = 0.0
                t_mod = 0.0
                k = 0
                m += 1
        if not lumped:
            t_lo = t_hi = math.nan
        return PackStep(
            v_cells - current * p.r_wire_ohm,
            e_next,
            r_next,
            q_all / p.pack_capacity_c,
            ohmic * dt,
            (chem - current * v_cells - balancing - ohmic) * dt,
            chem * dt,
            i_max,
            i_min,
            v_lo,
            v_hi,
            balancing * dt,
            (heat - rev) * dt,
            rev * dt,
            # C dT = (sources) dt - what the coolant took, exactly for the exponential step
            heat * dt - thermal_p.heat_capacity_j_per_k * warming,
            t_lo,
            t_hi,
        )

    name = ("advance_thermal" if lumped else "advance") + ("_2rc" if two_rc else "")
    step.__name__ = step.__qualname__ = name
    step.__doc__ = (ADVANCE_THERMAL_DOC if lumped else ADVANCE_DOC) + (ADVANCE_2RC_DOC if two_rc else "")
    return cell_kernel(step)


ADVANCE_DOC = """Apply pack current for one step, then prepare every cell's equivalent for the next.

Returns a PackStep: the terminal voltage of this step, the pack's
equivalent, SOC and voltage bounds for the next, the step's energies and
its extreme group voltages. Group and module voltages and charges of the
step are left in w, and with track_cells each cell's current and its
charge throughput (what only the record of every cell needs). A group
carries the pack current plus what the balancing draws from it, w.x_group
(zero without balancing). thermal_p, a thermal.ThermalParams, is not used.

Advancing and preparing in one pass reads each cell's state once, and
what the record and the next step's limits need of each group is summed
in the same pass, while the group is at hand. Only what needs each cell
stays in the cell loop: the polarisation is what the cells release less
what reaches their groups' terminals and less R0 i^2, which the exact RC
step makes equal to int v_rc i dt; a group's charge follows from its
current alone, since its cells' currents add up to it.

The isothermal cells read their tables from the segment each keeps
(w.segment_lines, keep_segments), so that the loop over a group's cells
has no branch and no call and runs four cells at a time (model/jit.py,
"Vectorised cell loops"); a group where a cell left its segment, or where
dt/tau is too large for the series of the RC average, is done again
exactly (group_equivalents).
"""

ADVANCE_THERMAL_DOC = """advance() with a temperature per cell (battery.thermal.model=lumped; see model/thermal.py).

Each cell's loss over the step heats its thermal mass, exactly
integrated with the coolant's pull and the conduction to its group's
mean at the start of the step, and its equivalent for the next step is
read from its lines: its 2-D tables at its temperature, read again when
that moves more than the tolerance or the SOC leaves the lines' segment
(thermal.read_tables).
"""

ADVANCE_2RC_DOC = """
The cells have a second RC branch (PackParams.two_rc), advanced exactly as
the first; the polarisation is what both took.
"""

advance = _pack_step(False, False)
advance_thermal = _pack_step(True, False)
advance_2rc = _pack_step(False, True)
advance_thermal_2rc = _pack_step(True, True)


def pack_step_for(lumped: bool, two_rc: bool):
    """The compiled step of a pack, isothermal or lumped, with one RC branch or two: advance, advance_thermal,
    or their _2rc."""
    if lumped:
        return advance_thermal_2rc if two_rc else advance_thermal
    return advance_2rc if two_rc else advance


def pack_step(p: PackParams, thermal_p: thermal.ThermalParams):
    """The compiled step of this pack."""
    return pack_step_for(thermal_p.lumped, p.two_rc)


def rc_stored_j(state: PackState, p: PackParams, thermal_p: thermal.ThermalParams, w: StepCoefficients) -> float:
    """Energy held in the RC branches: the sum over cells of (1/2) (tau1 / R1) v_rc^2 at their SOC (J), and
    (1/2) (tau2 / R2) v_rc2^2 of a second branch.

    R1 and tau1 as the run's last step left them: a lumped cell's from its lines (w.cell_lines, its tables at
    the temperature they were read at), the isothermal cell's from the pack's tables.
    """
    soc = state.soc
    if thermal_p.lumped:
        lines = w.cell_lines
        r1 = p.r_scale * (lines[..., 4] + lines[..., 5] * soc)
        tau = lines[..., 6] + lines[..., 7] * soc
    else:
        k = np.sum(soc[..., None] > p.soc_bp[1:-1], axis=-1)  # table segment, as _equivalent finds it
        r1 = p.r_scale * (p.lines[4, k] + p.lines[5, k] * soc)
        tau = p.lines[6, k] + p.lines[7, k] * soc
    stored = float(np.sum(0.5 * tau / r1 * state.v_rc**2))
    if p.two_rc:
        if thermal_p.lumped:
            lines2 = w.cell_lines_rc2
            r2 = p.r_scale * (lines2[..., 0] + lines2[..., 1] * soc)
            tau2 = lines2[..., 2] + lines2[..., 3] * soc
        else:
            r2 = p.r_scale * (p.lines_rc2[0, k] + p.lines_rc2[1, k] * soc)
            tau2 = p.lines_rc2[2, k] + p.lines_rc2[3, k] * soc
        stored += float(np.sum(0.5 * tau2 / r2 * state.v_rc2**2))
    return stored
