"""The HPPC fit (model/calibration.py) on a synthetic test of known parameters, and what it refuses."""

import numpy as np
import pytest

from model import calibration
from model.measured import MeasuredTest

CAPACITY_AH = 20.0
R0, R1, TAU = 2.0e-3, 1.5e-3, 80.0


def ocv(soc):
    return 3.4 + 0.8 * soc


def synthetic_hppc(pulses=5, ocv=ocv, branches=((R1, TAU),)):
    """A CC charge, 1 h rest, then per pulse: 30 s at 30 A, 40 s rest, 10 s at -20 A, 10 A for a step of
    SOC, 1 h rest; finally 10 A to SOC 0. Voltage from the exact cell of these RC branches (R, tau), current
    held since the row before."""
    steps = [(-1, 1, 1.0, 60.0, -10.0), (0, 2, 60.0, 3600.0, 0.0)]
    step_ah = 0.9 / pulses * CAPACITY_AH
    for _ in range(pulses):
        low_s = (step_ah - (30 * 30 - 10 * 20) / 3600) / 10 * 3600
        steps += [(1, 6, 0.5, 30.0, 30.0), (0, 7, 1.0, 40.0, 0.0), (-1, 8, 0.1, 10.0, -20.0)]
        steps += [(1, 9, 1.0, low_s, 10.0), (0, 10, 60.0, 3600.0, 0.0)]
    t, cur, step, mode = [0.0], [0.0], [2], [0]
    for m, number, dt, length, current in steps:
        n = int(round(length / dt))
        t += (t[-1] + dt * np.arange(1, n + 1)).tolist()
        cur += [current] * n
        step += [number] * n
        mode += [m] * n
    t, cur = np.array(t), np.array(cur)
    q = np.cumsum(np.r_[0.0, np.diff(t) * cur[1:]]) / 3600.0
    full = q[np.flatnonzero(np.array(step) == 2)[-1]]
    # the last step: 10 A to SOC 0
    left = CAPACITY_AH - (q[-1] - full)
    n = int(left / 10 * 3600)
    t = np.r_[t, t[-1] + np.arange(1, n + 1)]
    cur = np.r_[cur, np.full(n, 10.0)]
    step += [9] * n
    mode += [1] * n
    q = np.cumsum(np.r_[0.0, np.diff(t) * cur[1:]]) / 3600.0
    soc = 1.0 - (q - full) / (q[-1] - full)
    v = ocv(soc) - R0 * cur - sum(calibration.rc_voltage(t, cur, r, tau) for r, tau in branches)
    return MeasuredTest(
        "synthetic.csv", t, cur, v, np.array(step, float), np.array(mode), None, None, None, np.arange(t.size) + 1
    )


@pytest.fixture(scope="module")
def fitted():
    return calibration.fit_temperature(synthetic_hppc(), 298.15, "sequence", 20.0, 60.0, 1800.0, "synthetic.csv")


def test_the_capacity_is_the_charge_from_full_to_the_end(fitted):
    assert fitted.capacity_ah == pytest.approx(CAPACITY_AH, rel=1e-9)


def test_r0_r1_and_tau1_are_recovered_within_one_percent(fitted):
    for p in fitted.pulses:
        assert p.r0_ohm == pytest.approx(R0, rel=0.01)
        assert p.r1_ohm == pytest.approx(R1, rel=0.01)
        assert p.tau1_s == pytest.approx(TAU, rel=0.01)


def test_the_confidence_intervals_are_small_on_noise_free_data(fitted):
    assert all(p.ci95[0] < 1e-3 * R0 for p in fitted.pulses)


def test_the_ocv_points_lie_on_the_true_ocv(fitted):
    assert np.abs(fitted.ocv_v - ocv(fitted.ocv_soc)).max() < 1e-4


def test_on_a_first_order_cell_the_first_order_fit_leaves_no_residual_for_a_second_branch(fitted):
    assert all(p.residual_rms_mv < 1e-3 and p.rms_2rc_mv < 1e-3 for p in fitted.pulses)


def test_an_ocv_that_falls_with_soc_is_refused_naming_file_and_soc(fitted):
    bent = calibration.TemperatureFit(
        "bent.csv", 298.15, CAPACITY_AH, np.array([0.0, 0.5, 1.0]), np.array([3.5, 3.9, 3.8]), fitted.pulses
    )
    with pytest.raises(calibration.CalibrationError, match=r"bent\.csv: OCV .* at SOC 1 is not above .* at SOC 0\.5"):
        calibration.tables_on_grid([bent], [0.0, 0.5, 1.0])


def test_a_test_without_a_rest_after_its_charge_is_refused():
    t = synthetic_hppc()
    bare = MeasuredTest(
        t.path, t.time_s, t.current_a, t.voltage_v, t.step, np.where(t.mode == 0, 1, t.mode), None, None, None, t.lines
    )
    with pytest.raises(calibration.CalibrationError, match="synthetic.csv: no rest of 1800 s after a charge"):
        calibration.fit_temperature(bare, 298.15, "sequence", 20.0, 60.0, 1800.0, "synthetic.csv")


def test_the_heat_fit_recovers_capacity_and_conductance():
    t = np.arange(0.0, 20000.0, 3.0)
    heat = np.where((t % 8000) < 3600, 3.0, 0.0)
    c, h = 900.0, 1.2
    temp = np.empty(t.size)
    temp[0] = 298.0
    for n in range(t.size - 1):
        a = np.exp(-h * 3.0 / c)
        temp[n + 1] = 298.0 + (temp[n] - 298.0) * a + heat[n + 1] * (1 - a) / h
    fit = calibration.fit_thermal(t, heat, temp, np.full(t.size, 298.0), "synthetic.lvm")
    assert fit.heat_capacity_j_per_k == pytest.approx(c, rel=1e-4)
    assert fit.conductance_w_per_k == pytest.approx(h, rel=1e-4)


def test_a_fit_that_does_not_converge_is_refused_naming_file_pulse_and_soc(monkeypatch):
    class Failed:
        success = False
        message = "the maximum number of function evaluations is exceeded"

    monkeypatch.setattr(calibration, "least_squares", lambda *a, **k: Failed())
    with pytest.raises(
        calibration.CalibrationError, match=r"synthetic.csv: pulse 1 \(line \d+, SOC 1.000\): .*not converge"
    ):
        calibration.fit_temperature(synthetic_hppc(), 298.15, "sequence", 20.0, 60.0, 1800.0, "synthetic.csv")


FAST, SLOW = (1.0e-3, 30.0), (1.5e-3, 600.0)  # a two-branch cell: the fast and the slow polarisation


@pytest.fixture(scope="module")
def fitted_2rc():
    test = synthetic_hppc(branches=(FAST, SLOW))
    return calibration.fit_temperature(test, 298.15, "sequence", 20.0, 60.0, 1800.0, "synthetic.csv", branches=2)


def test_on_a_two_branch_cell_both_branches_are_recovered_where_the_window_holds_the_long_rest(fitted_2rc):
    relaxed = [p for p in fitted_2rc.pulses if p.slow_identified]
    assert len(relaxed) >= 4
    for p in relaxed:
        assert p.r0_2rc_ohm == pytest.approx(R0, rel=0.01)
        assert (p.r1_2rc_ohm, p.tau1_2rc_s) == pytest.approx(FAST, rel=0.02)
        assert (p.r2_ohm, p.tau2_s) == pytest.approx(SLOW, rel=0.02)
        assert p.rms_2rc_mv < 0.05 < p.residual_rms_mv  # the first-order fit cannot follow both


def test_the_two_branch_tables_hold_r2_and_tau2_with_tau1_below_tau2(fitted_2rc):
    grid = [0.0, 0.25, 0.5, 0.75, 1.0]
    tables = calibration.tables_on_grid([fitted_2rc], grid, branches=2)
    assert set(tables) == {"ocv_v", "r0_ohm", "r1_ohm", "tau1_s", "r2_ohm", "tau2_s"}
    assert np.all(tables["tau1_s"] < calibration.TAU_SPLIT_S)
    assert np.all(tables["tau2_s"] > calibration.TAU_SPLIT_S)
    np.testing.assert_allclose(tables["tau2_s"][:, 0], SLOW[1], rtol=0.02)
    np.testing.assert_allclose(tables["r2_ohm"][:, 0], SLOW[0], rtol=0.02)


def test_the_one_branch_tables_have_no_second_branch(fitted):
    assert set(calibration.tables_on_grid([fitted], [0.0, 0.5, 1.0])) == {"ocv_v", "r0_ohm", "r1_ohm", "tau1_s"}
