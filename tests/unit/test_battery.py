"""The pack against what is known exactly: closed forms at constant current."""

import math

import numpy as np
import pytest

import model
from model import battery, thermal, to_config
from tests.helpers import cfg

FLAT = (
    "battery.cell.r0_ohm=[0.01,0.01,0.01,0.01,0.01,0.01,0.01]",
    "battery.cell.r1_ohm=[0.002,0.002,0.002,0.002,0.002,0.002,0.002]",
    "battery.cell.tau1_s=[40,40,40,40,40,40,40]",
)
ISO = thermal.params(to_config(cfg()).battery, 0.1)  # the paper's isothermal cells

ONE_CELL = (
    "battery.modules_in_series=1",
    "battery.cells_in_series=1",
    "battery.cells_in_parallel=1",
    "battery.wiring_resistance_ohm=0",
)


def pack(*overrides, dt=0.1):
    c = to_config(cfg(*overrides)).battery
    p = battery.params(c, dt)
    return c, p, battery.initial_state(c, p), battery.work_arrays(p)


def discharge(p, state, w, current, seconds, dt=0.1):
    """Hold a pack current; return times and terminal voltages (step ends)."""
    battery.rest(state, p, dt, w, ISO)[1:4]
    t, v = [], []
    for n in range(int(round(seconds / dt))):
        t.append((n + 1) * dt)
        v.append(battery.advance(state, p, dt, w, current, True, ISO).terminal_v)
    return np.array(t), np.array(v)


def test_constant_current_cell_discharge_follows_the_closed_form():
    _, p, state, w = pack(*ONE_CELL, *FLAT, "battery.soc_initial=0.8")
    i = 5.0  # 1C
    t, v = discharge(p, state, w, i, 600.0)
    soc = 0.8 - i * t / (5.0 * 3600.0)  # Eq. (11)
    assert state.soc[0, 0] == pytest.approx(soc[-1], abs=1e-12)
    # the step's terminal voltage uses the step-average RC voltage and the OCV at the step start
    t0 = t - 0.1
    v_rc_avg = 0.002 * i * (1.0 - 40.0 / 0.1 * (np.exp(-t0 / 40.0) - np.exp(-t / 40.0)))
    expected = battery.cell_ocv(soc + i * 0.1 / 18000.0, p) - 0.01 * i - v_rc_avg  # Eq. (8)
    assert np.max(np.abs(v - expected)) < 1e-9


def test_constant_current_pack_discharge_follows_the_closed_form():
    c, p, state, w = pack(*FLAT, "battery.soc_initial=0.9")
    i = 40.0
    t, v = discharge(p, state, w, i, 300.0)
    soc = 0.9 - i * t / (80.0 * 3600.0)
    assert battery.pack_soc(state.soc, p) == pytest.approx(soc[-1], abs=1e-12)
    i_cell = i / 16.0
    v_rc_end = 0.002 * i_cell * (1.0 - math.exp(-t[-1] / 40.0))
    v_cell_end = battery.cell_ocv(soc[-1], p) - 0.01 * i_cell - v_rc_end
    # Eq. (12): the 20 series groups and the wiring resistance; within the O(dt) of the step average
    assert v[-1] == pytest.approx(20 * v_cell_end - 0.05 * i, abs=2e-3)


def test_rc_branch_step_response_is_exact():
    _, p, state, w = pack(*ONE_CELL, *FLAT, "battery.soc_initial=0.5")
    discharge(p, state, w, 10.0, 40.0)  # one time constant
    assert state.v_rc[0, 0] == pytest.approx(0.002 * 10.0 * (1.0 - math.exp(-1.0)), rel=1e-12)


def test_rc_branch_relaxes_after_the_current_stops():
    _, p, state, w = pack(*ONE_CELL, *FLAT, "battery.soc_initial=0.5")
    discharge(p, state, w, 10.0, 40.0)
    v1 = state.v_rc[0, 0]
    discharge(p, state, w, 0.0, 80.0)
    assert state.v_rc[0, 0] == pytest.approx(v1 * math.exp(-2.0), rel=1e-12)


@pytest.mark.parametrize("soc", [0.05, 0.3, 0.6, 0.95])
def test_pack_ocv_is_modules_times_series_cells_times_cell_ocv(soc):
    _, p, state, w = pack(f"battery.soc_initial={soc}")
    e_pack, _, _ = battery.rest(state, p, 0.1, w, ISO)[1:4]
    assert e_pack == pytest.approx(5 * 4 * battery.cell_ocv(soc, p), rel=1e-12)


def test_pack_current_delivers_the_asked_power():
    _, p, state, w = pack()
    e, r, _ = battery.rest(state, p, 0.1, w, ISO)[1:4]
    for power in (-3000.0, 0.0, 50.0, 8000.0):
        i = battery.current_for_power(power, e, r)
        assert (e - r * i) * i == pytest.approx(power, abs=1e-7)


def test_pack_resistance_is_groups_in_series_plus_wiring():
    _, p, state, w = pack(*FLAT)
    _, r, _ = battery.rest(state, p, 0.1, w, ISO)[1:4]
    gamma = (1 - math.exp(-0.1 / 40)) * 40 / 0.1
    r_cell = 0.01 + 0.002 * (1 - gamma)
    assert r == pytest.approx(20 * r_cell / 16 + 0.05, rel=1e-12)


def test_parallel_cells_share_current_by_their_own_resistance():
    _, p, state, w = pack(*FLAT, "battery.spread.resistance_rel_std=0.1", "battery.spread.seed=3")
    e, r, _ = battery.rest(state, p, 0.1, w, ISO)[1:4]
    battery.advance(state, p, 0.1, w, 80.0, True, ISO)
    i = w.i[0]
    assert i.sum() == pytest.approx(80.0, rel=1e-12)
    # same OCV and RC state: currents inversely proportional to each cell's resistance
    assert np.allclose(i * p.r_scale[0], i[0] * p.r_scale[0, 0], rtol=1e-9)
    assert i.std() > 0.0


def test_cell_spread_is_seeded_and_off_by_default():
    _, p0, s0, _ = pack()
    assert np.all(p0.capacity_c == p0.capacity_c[0, 0]) and np.all(s0.soc == s0.soc[0, 0])
    spread = ("battery.spread.capacity_rel_std=0.02", "battery.spread.soc_std=0.01")
    _, pa, sa, _ = pack(*spread, "battery.spread.seed=7")
    _, pb, sb, _ = pack(*spread, "battery.spread.seed=7")
    _, pc, _, _ = pack(*spread, "battery.spread.seed=8")
    assert np.array_equal(pa.capacity_c, pb.capacity_c) and np.array_equal(sa.soc, sb.soc)
    assert not np.array_equal(pa.capacity_c, pc.capacity_c)


def test_every_cell_keeps_its_own_state_under_spread():
    res = model.simulate(
        cfg(
            "battery.spread.capacity_rel_std=0.03",
            "battery.spread.soc_std=0.005",
            "sim.duration_s=200",
            "sim.record_cells=true",
            "sim.output_dt_s=1.0",
        )
    )
    cells = res.cells
    last = cells[cells.time_s == cells.time_s.max()]
    assert len(last) == 320
    assert last.soc.nunique() == 320
    # the cells of a group share its voltage; their currents add to the pack current
    group = last[(last.module == 1) & (last.group == 1)]
    assert group.voltage_v.nunique() == 1
    i_pack = res.timeseries.current_a.iloc[-1]
    assert group.current_a.sum() == pytest.approx(i_pack, rel=1e-9, abs=1e-9)


def test_ocv_integral_is_exact_for_the_piecewise_linear_table():
    _, p, _, _ = pack()
    s = np.linspace(0, 1, 200001)
    v = battery.cell_ocv(s, p)
    numeric = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(s))])
    assert np.allclose(battery.ocv_integral(s, p), numeric, atol=1e-9)


def test_rc_branch_dissipation_and_storage_follow_the_closed_form():
    # a 1C step from rest: v_rc = R1 I (1 - e^(-t/tau)); stored (1/2)(tau/R1) v_rc^2, dissipated int v_rc^2/R1
    _, p, state, w = pack(*ONE_CELL, *FLAT, "battery.soc_initial=0.8")
    battery.rest(state, p, 0.1, w, ISO)[1:4]
    ohmic = polarisation = 0.0
    for _ in range(600):
        step = battery.advance(state, p, 0.1, w, 5.0, False, ISO)
        ohmic += step.cell_ohmic_loss_j
        polarisation += step.cell_polarisation_j
    t, tau, r1, i = 60.0, 40.0, 0.002, 5.0
    v = r1 * i * (1 - math.exp(-t / tau))
    stored = 0.5 * tau / r1 * v**2
    dissipated = r1 * i**2 * (t - 2 * tau * (1 - math.exp(-t / tau)) + tau / 2 * (1 - math.exp(-2 * t / tau)))
    assert battery.rc_stored_j(state, p, ISO, w) == pytest.approx(stored, rel=1e-9)
    assert polarisation - battery.rc_stored_j(state, p, ISO, w) == pytest.approx(dissipated, rel=1e-9)
    assert ohmic == pytest.approx(0.01 * i**2 * t, rel=1e-12)


def test_a_groups_charge_carried_by_its_current_is_the_sum_of_its_cells_charge():
    _, p, state, w = pack(
        *FLAT,
        "battery.spread.capacity_rel_std=0.05",
        "battery.spread.resistance_rel_std=0.1",
        "battery.spread.soc_std=0.02",
    )
    battery.rest(state, p, 0.1, w, ISO)[1:4]
    for n in range(3000):
        battery.advance(state, p, 0.1, w, 120.0 if n % 50 < 30 else -40.0, False, ISO)
    weighted = (state.soc * p.capacity_c).sum(axis=1) / p.group_capacity_c
    assert np.allclose(w.charge_group / p.group_capacity_c, weighted, rtol=0, atol=1e-12)


@pytest.mark.parametrize("parallel", [16, 5, 1])
def test_the_soc_extremes_are_the_lowest_and_highest_cell_soc(parallel):
    _, p, state, w = pack(
        f"battery.cells_in_parallel={parallel}",
        "battery.spread.soc_std=0.05",
        "battery.soc_initial=0.7",
        "battery.spread.seed=11",
    )
    assert battery.soc_extremes(state.soc_flat) == (state.soc.min(), state.soc.max())


def test_the_soc_extremes_order_negative_and_signed_zero_socs_as_numbers():
    _, p, state, w = pack()
    values = np.array([0.3, -1e-17, -0.2, 0.0, -0.0, 1.0 + 1e-15, 5e-324, -0.19999999])
    state.soc[:] = 0.5
    state.soc.flat[[3, 40, 77, 100, 200, 250, 300, 319][: values.size]] = values
    lo, hi = battery.soc_extremes(state.soc_flat)
    assert (lo, hi) == (-0.2, 1.0 + 1e-15)


def test_the_cell_soc_bounds_are_sought_only_in_the_direction_of_the_current():
    _, p, _, _ = pack()
    near_empty, near_full = p.soc_min + 0.5 * p.soc_guard, 1.0 - 0.5 * p.soc_guard
    assert battery.near_soc_limit(near_empty, 0.5, 10.0, p.soc_min, p.soc_guard)
    assert not battery.near_soc_limit(near_empty, 0.5, -10.0, p.soc_min, p.soc_guard)
    assert battery.near_soc_limit(0.5, near_full, -10.0, p.soc_min, p.soc_guard)
    assert not battery.near_soc_limit(0.5, near_full, 10.0, p.soc_min, p.soc_guard)
    assert not battery.near_soc_limit(near_empty, near_full, 0.0, p.soc_min, p.soc_guard)


def test_a_cell_soc_bound_keeps_every_cell_above_its_minimum():
    _, p, state, w = pack(
        "battery.soc_initial=0.00002", "battery.soc_min=0.0", "battery.spread.soc_std=0.000005", "battery.spread.seed=2"
    )
    step = battery.rest(state, p, 0.1, w, ISO)
    i_min, i_max, why = battery.current_limits(
        step.e_pack_v, step.r_pack_ohm, step.i_max_voltage_a, step.i_min_voltage_a, True, 1.0
    )
    i_min, i_max, why = battery.soc_limits(state, p, 0.1, w, i_min, i_max, why)
    assert why == battery.LIMIT_SOC
    battery.advance(state, p, 0.1, w, i_max, False, ISO)
    assert state.soc.min() == pytest.approx(0.0, abs=1e-12)


def _spread_pack():
    return pack(
        "battery.spread.capacity_rel_std=0.05",
        "battery.spread.resistance_rel_std=0.1",
        "battery.spread.soc_std=0.02",
        "battery.soc_initial=0.6",
    )


@pytest.mark.parametrize("current", [0.0, 150.0, -60.0])
def test_a_steps_module_sums_and_group_extremes_are_those_of_its_groups(current):
    _, p, state, w = _spread_pack()
    battery.rest(state, p, 0.1, w, ISO)
    step = battery.advance(state, p, 0.1, w, current, False, ISO)
    modules = (p.n_modules, p.groups_per_module)
    assert np.allclose(w.v_module, w.v_group.reshape(modules).sum(axis=1), rtol=1e-14)
    assert np.allclose(w.charge_module, w.charge_group.reshape(modules).sum(axis=1), rtol=1e-14)
    assert (step.v_group_min_v, step.v_group_max_v) == (w.v_group.min(), w.v_group.max())
    assert step.soc_pack == pytest.approx(w.charge_group.sum() / p.pack_capacity_c, rel=1e-14)


def test_the_voltage_bounds_of_the_next_step_keep_every_group_within_its_voltage_limits():
    _, p, state, w = _spread_pack()
    battery.rest(state, p, 0.1, w, ISO)
    step = battery.advance(state, p, 0.1, w, 100.0, False, ISO)
    # no group below v_min at i_max, none above v_max at i_min, and one group at each
    v_at_max = w.e_group - w.r_group * step.i_max_voltage_a
    v_at_min = w.e_group - w.r_group * step.i_min_voltage_a
    assert v_at_max.min() == pytest.approx(p.v_min_v, abs=1e-12)
    assert v_at_min.max() == pytest.approx(p.v_max_v, abs=1e-12)


def test_a_pack_at_rest_reads_its_open_circuit_voltage_and_carries_no_losses():
    _, p, state, w = _spread_pack()
    step = battery.rest(state, p, 0.1, w, ISO)
    assert step.terminal_v == step.e_pack_v == pytest.approx(w.e_group.sum(), rel=1e-14)
    assert (step.cell_ohmic_loss_j, step.cell_polarisation_j, step.chemical_flow_j) == (0.0, 0.0, 0.0)
    assert np.array_equal(w.v_group, w.e_group)
