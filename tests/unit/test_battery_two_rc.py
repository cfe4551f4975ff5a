"""A cell with a second RC branch against what is known exactly: closed forms at constant current."""

import math

import numpy as np
import pytest

import model
from model import ConfigError, battery, thermal, to_config
from tests.helpers import cfg

ROWS = 7  # the SOC breakpoints of the default cell
R0, R1, TAU1, R2, TAU2 = 0.01, 0.002, 40.0, 0.003, 400.0


def _flat(value):
    return "[" + ",".join([str(value)] * ROWS) + "]"


def _flat_2d(value, columns=2):
    return "[" + ",".join(["[" + ",".join([str(value)] * columns) + "]"] * ROWS) + "]"


FLAT_2RC = (
    f"battery.cell.r0_ohm={_flat(R0)}",
    f"battery.cell.r1_ohm={_flat(R1)}",
    f"battery.cell.tau1_s={_flat(TAU1)}",
    f"+battery.cell.r2_ohm={_flat(R2)}",
    f"+battery.cell.tau2_s={_flat(TAU2)}",
)
ONE_CELL = (
    "battery.modules_in_series=1",
    "battery.cells_in_series=1",
    "battery.cells_in_parallel=1",
    "battery.wiring_resistance_ohm=0",
)
LUMPED_FLAT_2RC = (
    "battery.thermal.model=lumped",
    "battery.cell.temperature_k=[250,350]",
    f"battery.cell.ocv_v_by_temperature={_flat_2d(3.7)}",
    f"battery.cell.r0_ohm_by_temperature={_flat_2d(R0)}",
    f"battery.cell.r1_ohm_by_temperature={_flat_2d(R1)}",
    f"battery.cell.tau1_s_by_temperature={_flat_2d(TAU1)}",
    f"+battery.cell.r2_ohm_by_temperature={_flat_2d(R2)}",
    f"+battery.cell.tau2_s_by_temperature={_flat_2d(TAU2)}",
)


def pack(*overrides, dt=0.1):
    c = to_config(cfg(*overrides)).battery
    p = battery.params(c, dt)
    tp = thermal.params(c, dt)
    state = battery.initial_state(c, p)
    w = battery.work_arrays(p)
    battery.rest(state, p, dt, w, tp)
    return c, p, tp, state, w


def hold(p, tp, state, w, current, seconds, dt=0.1):
    """Hold a pack current; return times, terminal voltages and the summed step records."""
    step = battery.pack_step(p, tp)
    t, v = [], []
    ohmic = polarisation = chemical = terminal = 0.0
    for n in range(int(round(seconds / dt))):
        out = step(state, p, dt, w, current, False, tp)
        t.append((n + 1) * dt)
        v.append(out.terminal_v)
        ohmic += out.cell_ohmic_loss_j
        polarisation += out.cell_polarisation_j
        chemical += out.chemical_flow_j
        terminal += out.terminal_v * current * dt
    return np.array(t), np.array(v), (ohmic, polarisation, chemical, terminal)


def _branch_average(r, tau, i, t, dt=0.1):
    """The step average of R i (1 - e^(-t/tau)) over each step (t - dt, t], from rest at t = 0."""
    return r * i * (1.0 - tau / dt * (np.exp(-(t - dt) / tau) - np.exp(-t / tau)))


def test_a_cell_with_r2_and_tau2_steps_with_the_second_branch():
    _, p, tp, _, _ = pack(*ONE_CELL, *FLAT_2RC)
    assert p.two_rc
    assert battery.pack_step(p, tp) is battery.advance_2rc
    _, p1, tp1, _, _ = pack(*ONE_CELL)
    assert not p1.two_rc
    assert battery.pack_step(p1, tp1) is battery.advance


def test_two_branch_step_response_from_rest_follows_the_closed_form():
    # v = OCV(SOC) - R0 i - R1 i (1 - e^(-t/tau1)) - R2 i (1 - e^(-t/tau2)), each branch averaged over the step
    _, p, tp, state, w = pack(*ONE_CELL, *FLAT_2RC, "battery.soc_initial=0.8")
    i = 5.0
    t, v, _ = hold(p, tp, state, w, i, 600.0)
    soc = 0.8 - i * t / (5.0 * 3600.0)
    assert state.soc[0, 0] == pytest.approx(soc[-1], abs=1e-12)
    ocv_at_step_start = battery.cell_ocv(soc + i * 0.1 / 18000.0, p)
    expected = ocv_at_step_start - R0 * i - _branch_average(R1, TAU1, i, t) - _branch_average(R2, TAU2, i, t)
    assert np.max(np.abs(v - expected)) < 1e-9


def test_each_branch_voltage_is_exact_after_a_constant_current():
    _, p, tp, state, w = pack(*ONE_CELL, *FLAT_2RC, "battery.soc_initial=0.5")
    hold(p, tp, state, w, 10.0, 40.0)
    assert state.v_rc[0, 0] == pytest.approx(R1 * 10.0 * (1.0 - math.exp(-40.0 / TAU1)), rel=1e-12)
    assert state.v_rc2[0, 0] == pytest.approx(R2 * 10.0 * (1.0 - math.exp(-40.0 / TAU2)), rel=1e-12)


def test_each_branch_relaxes_with_its_own_time_constant_after_the_current_stops():
    _, p, tp, state, w = pack(*ONE_CELL, *FLAT_2RC, "battery.soc_initial=0.5")
    hold(p, tp, state, w, 10.0, 40.0)
    v1, v2 = state.v_rc[0, 0], state.v_rc2[0, 0]
    ocv = battery.cell_ocv(state.soc[0, 0], p)
    t, v, _ = hold(p, tp, state, w, 0.0, 80.0)
    assert state.v_rc[0, 0] == pytest.approx(v1 * math.exp(-80.0 / TAU1), rel=1e-12)
    assert state.v_rc2[0, 0] == pytest.approx(v2 * math.exp(-80.0 / TAU2), rel=1e-12)
    # at rest the terminal voltage recovers towards the OCV by both branches' step-average decay
    decay1 = v1 * TAU1 / 0.1 * (np.exp(-(t - 0.1) / TAU1) - np.exp(-t / TAU1))
    decay2 = v2 * TAU2 / 0.1 * (np.exp(-(t - 0.1) / TAU2) - np.exp(-t / TAU2))
    assert np.max(np.abs(v - (ocv - decay1 - decay2))) < 1e-12


def test_two_branch_dissipation_and_storage_follow_the_closed_form():
    # from rest at 1C: each branch stores (1/2)(tau/R) v^2 and has dissipated int v^2/R dt
    _, p, tp, state, w = pack(*ONE_CELL, *FLAT_2RC, "battery.soc_initial=0.8")
    t, i = 60.0, 5.0
    _, _, (ohmic, polarisation, _, _) = hold(p, tp, state, w, i, t)
    stored = dissipated = 0.0
    for r, tau in ((R1, TAU1), (R2, TAU2)):
        v = r * i * (1 - math.exp(-t / tau))
        stored += 0.5 * tau / r * v**2
        dissipated += r * i**2 * (t - 2 * tau * (1 - math.exp(-t / tau)) + tau / 2 * (1 - math.exp(-2 * t / tau)))
    assert battery.rc_stored_j(state, p, tp, w) == pytest.approx(stored, rel=1e-9)
    assert polarisation - battery.rc_stored_j(state, p, tp, w) == pytest.approx(dissipated, rel=1e-9)
    assert ohmic == pytest.approx(R0 * i**2 * t, rel=1e-12)


def test_branches_that_share_a_time_constant_are_one_branch_of_their_summed_resistance():
    split = (f"+battery.cell.r2_ohm={_flat(R1 / 2)}", f"+battery.cell.tau2_s={_flat(TAU1)}")
    _, p2, tp2, s2, w2 = pack(*ONE_CELL, *FLAT_2RC[:2], f"battery.cell.r1_ohm={_flat(R1 / 2)}", *FLAT_2RC[2:3], *split)
    _, p1, tp1, s1, w1 = pack(*ONE_CELL, *FLAT_2RC[:3])
    _, v2, _ = hold(p2, tp2, s2, w2, 5.0, 200.0)
    _, v1, _ = hold(p1, tp1, s1, w1, 5.0, 200.0)
    assert np.max(np.abs(v2 - v1)) < 1e-12


def test_a_lumped_two_branch_cell_steps_as_the_isothermal_one_with_flat_tables():
    _, p, tp, state, w = pack(*ONE_CELL, *FLAT_2RC, "battery.soc_initial=0.8")
    _, pl, tpl, sl, wl = pack(*ONE_CELL, *FLAT_2RC, *LUMPED_FLAT_2RC, "battery.soc_initial=0.8")
    assert battery.pack_step(pl, tpl) is battery.advance_thermal_2rc
    hold(p, tp, state, w, 5.0, 300.0)
    hold(pl, tpl, sl, wl, 5.0, 300.0)
    assert sl.v_rc2[0, 0] == pytest.approx(state.v_rc2[0, 0], rel=1e-12)
    assert battery.rc_stored_j(sl, pl, tpl, wl) == pytest.approx(battery.rc_stored_j(state, p, tp, w), rel=1e-12)


def test_a_lumped_two_branch_run_closes_its_energy_and_heat_balances():
    s = model.simulate(cfg(*LUMPED_FLAT_2RC, *FLAT_2RC, "sim.duration_s=300")).summary
    assert abs(s["balance_residual_rel"]) < 1e-9
    assert abs(s["balance_thermal_residual_rel"]) < 1e-9
    assert s["balance_cell_rc_stored_j"] > 0.0


def test_an_isothermal_two_branch_run_closes_its_energy_balance():
    # the released energy is the OCV integrated over the SOC lost, the loop books OCV i dt at each step's start:
    # the paper's first-order run closes to 4.6e-7 the same way
    s = model.simulate(cfg(*FLAT_2RC, "sim.duration_s=300")).summary
    assert abs(s["balance_residual_rel"]) < 1e-6
    assert s["balance_cell_rc_stored_j"] > 0.0


def test_a_second_branch_with_only_one_of_its_tables_is_refused_naming_both():
    with pytest.raises(ConfigError, match=r"battery.cell.r2_ohm is given but battery.cell.tau2_s is empty"):
        to_config(cfg(f"+battery.cell.r2_ohm={_flat(R2)}"))


def test_a_second_branch_table_of_the_wrong_length_is_refused_naming_it():
    with pytest.raises(ConfigError, match=r"battery.cell.tau2_s: has 2 values, expected 7"):
        to_config(cfg(f"+battery.cell.r2_ohm={_flat(R2)}", "+battery.cell.tau2_s=[400,400]"))


def test_a_lumped_two_branch_cell_needs_its_tables_over_temperature():
    with pytest.raises(ConfigError, match=r"battery.cell.r2_ohm_by_temperature: expected 7 rows"):
        to_config(cfg(*LUMPED_FLAT_2RC[:6], *FLAT_2RC))


def test_second_branch_tables_over_temperature_without_its_1d_tables_are_refused():
    with pytest.raises(ConfigError, match=r"battery.cell.r2_ohm_by_temperature is given but battery.cell.r2_ohm"):
        to_config(cfg(*LUMPED_FLAT_2RC))
