"""Validation against measured tests (pipelines/measurement/validation.py, model/replay.py): the replay against a closed
form, the error measures on synthetic runs, and the per-group spread a fit hands the pack."""

import dataclasses
import math
import os

import numpy as np
import pytest

from model import ConfigError, battery, thermal, to_config
from model.replay import replay
from pipelines.measurement import validation
from tests.helpers import ROOT, cfg

OCV, R0, R1, TAU = 3.7, 2.0e-3, 1.0e-3, 50.0


@pytest.fixture(scope="module")
def flat_cell():
    """One cell, isothermal, of flat tables: its voltage under a constant current has a closed form."""
    b = to_config(
        cfg("battery.modules_in_series=1", "battery.cells_in_series=1", "battery.cells_in_parallel=1")
    ).battery
    soc = [0.0, 1.0]
    cell = dataclasses.replace(
        b.cell, soc=soc, ocv_v=[OCV, OCV], r0_ohm=[R0, R0], r1_ohm=[R1, R1], tau1_s=[TAU, TAU], capacity_ah=10.0
    )
    return dataclasses.replace(b, cell=cell, wiring_resistance_ohm=0.0, soc_initial=1.0)


def test_a_replayed_constant_current_gives_the_first_order_cells_closed_form(flat_cell):
    t = np.arange(0.0, 601.0, 1.0)
    r = replay(flat_cell, t, np.full(t.size, 20.0))
    # the step's voltage averages its RC voltage over the step: the mean of the closed form over (t - 1, t]
    v1_mean = 20.0 * R1 * (1.0 - TAU * (np.exp(-(t[1:] - 1.0) / TAU) - np.exp(-t[1:] / TAU)))
    assert np.abs(r.pack_voltage_v[1:] - (OCV - 20.0 * R0 - v1_mean)).max() < 1e-9


def test_a_replayed_constant_current_gives_the_second_order_cells_closed_form(flat_cell):
    r2, tau2 = 1.5e-3, 900.0
    cell = dataclasses.replace(flat_cell.cell, r2_ohm=[r2, r2], tau2_s=[tau2, tau2])
    t = np.arange(0.0, 601.0, 1.0)
    r = replay(dataclasses.replace(flat_cell, cell=cell), t, np.full(t.size, 20.0))
    v1_mean = 20.0 * R1 * (1.0 - TAU * (np.exp(-(t[1:] - 1.0) / TAU) - np.exp(-t[1:] / TAU)))
    v2_mean = 20.0 * r2 * (1.0 - tau2 * (np.exp(-(t[1:] - 1.0) / tau2) - np.exp(-t[1:] / tau2)))
    assert np.abs(r.pack_voltage_v[1:] - (OCV - 20.0 * R0 - v1_mean - v2_mean)).max() < 1e-9


def test_the_shipped_two_branch_cell_steps_with_its_second_branch():
    v = validation.load(os.path.join(ROOT, "conf", "validation", "cell_1c_2rc.yaml"))
    b = validation.battery_config(v, None)
    p = battery.params(b, 1.0)
    assert p.two_rc and np.all(np.asarray(b.cell.tau1_s) < np.asarray(b.cell.tau2_s))


@pytest.mark.parametrize("extra", [-1, 1])
def test_a_replay_with_a_current_for_other_than_each_time_is_refused(flat_cell, extra):
    t = np.arange(0.0, 11.0, 1.0)
    with pytest.raises(ValueError, match=rf"expected a current for each time, got \({11 + extra},\) for \(11,\)"):
        replay(flat_cell, t, np.full(t.size + extra, 10.0))


def test_a_replay_counts_the_charge_it_delivers(flat_cell):
    t = np.arange(0.0, 361.0, 1.0)
    r = replay(flat_cell, t, np.full(t.size, 10.0))
    assert r.charge_ah[-1] == pytest.approx(1.0) and r.soc[-1] == pytest.approx(0.9)


@pytest.mark.parametrize("name", ["cell_1c", "cell_1c_2rc", "module_1c", "module_1c_2rc"])
@pytest.mark.parametrize("lumped", [True, False])
def test_a_replay_is_the_packs_own_step_taken_once_a_step_to_the_last_bit(name, lumped):
    v = validation.load(os.path.join(ROOT, "conf", "validation", f"{name}.yaml"))
    b = validation.battery_config(v, None)
    b = dataclasses.replace(b, thermal=dataclasses.replace(b.thermal, model="lumped" if lumped else "isothermal"))
    t = np.arange(0.0, 1201.0, 2.0)
    current = np.where(t < 600.0, 30.0, -12.0) * b.cells_in_parallel / 2
    r = replay(b, t, current)
    p, thermal_p = battery.params(b, 2.0), thermal.params(b, 2.0)
    state, w = battery.initial_state(b, p), battery.work_arrays(p)
    battery.rest(state, p, 2.0, w, thermal_p)
    step = battery.pack_step(p, thermal_p)
    for k in range(1, t.size):
        out = step(state, p, 2.0, w, float(current[k]), False, thermal_p)
        assert (out.terminal_v, out.soc_pack) == (r.pack_voltage_v[k], r.soc[k]), k
        assert np.array_equal(w.v_group, r.group_voltage_v[k]) and state.temperature.mean() == r.temperature_k[k], k


def test_the_time_weighted_rmse_of_a_constant_error_is_that_error():
    assert validation.time_weighted_rmse(np.arange(10.0), np.full(10, 0.003)) == pytest.approx(0.003)


def synthetic_run(error_v, q_model, q_measured, groups=None):
    t = np.arange(0.0, 100.0)
    run = {
        "time_s": t,
        "measured_v": np.full(t.size, 3.7),
        "model_v": 3.7 + error_v(t),
        "q_model_ah": q_model,
        "q_measured_ah": q_measured,
        "model_temperature_k": np.full(t.size, 300.5),
        "measured_temperature_k": np.full(t.size, 300.0),
    }
    if groups is not None:
        run["measured_groups_v"] = np.full((t.size, len(groups)), 3.7)
        run["model_groups_v"] = 3.7 + np.asarray(groups)[None, :] * np.ones((t.size, 1))
        run["first_model_group"] = run["first_measured_group"] = 0
    return run


def test_the_summary_averages_the_rmse_over_discharges_and_keeps_the_largest_error():
    runs = [
        synthetic_run(lambda t: np.full(t.size, 0.01), 30.0, 30.2),
        synthetic_run(lambda t: 0.02 * (t == 50), 30.1, 30.2),
    ]
    s = validation.summarise(runs, is_module=False, has_temperature=True)
    assert s["voltage_rmse_mv"] == pytest.approx((10.0 + 20.0 / math.sqrt(100)) / 2)
    assert s["voltage_max_error_mv"] == pytest.approx(20.0)
    assert s["capacity_error_ah"] == pytest.approx(-0.15)
    assert s["temperature_rmse_k"] == pytest.approx(0.5)


def test_a_module_summary_gives_each_groups_rmse_and_the_first_to_cut_off():
    s = validation.summarise([synthetic_run(lambda t: np.zeros(t.size), 1, 1, [0.001, -0.002])], True, False)
    assert s["group_voltage_rmse_mv"] == pytest.approx([1.0, 2.0])
    assert s["first_group_to_cutoff_model"] == s["first_group_to_cutoff_measured"] == "A1"
    assert "temperature_rmse_k" not in s


def test_the_1c_file_has_four_rested_discharges():
    v = validation.load(os.path.join(ROOT, "conf", "validation", "cell_1c.yaml"))
    assert len(validation.rested_discharges(validation.read_measured(v.data), v.rest_min_s)) == 4


def test_a_group_capacity_scale_shrinks_that_groups_cells_only():
    b = to_config(cfg("battery.spread.group_capacity_scale=[" + ",".join(["0.9"] + ["1.0"] * 19) + "]")).battery
    p = battery.params(b, 0.1)
    assert p.capacity_c[0, 0] == pytest.approx(0.9 * p.capacity_c[1, 0])


def test_a_group_list_of_the_wrong_length_is_refused_naming_the_key():
    with pytest.raises(
        ConfigError, match=r"battery.spread.group_soc_offset=\[0.1\]: 1 values; expected one per series group"
    ):
        to_config(cfg("battery.spread.group_soc_offset=[0.1]"))


def sloped_cell_test(b, capacity_scale, cutoff_v):
    """A 'measured' test made by the model: a rest, then 20 A to the cut-off, from a cell capacity_scale
    times b's (a cell older or younger than the fitted one)."""
    from model.measured import MeasuredTest

    t = np.arange(0.0, 4000.0, 1.0)
    current = np.where(t < 20.0, 0.0, 20.0)
    r = replay(validation.with_capacity_scale(b, capacity_scale), t, current)
    end = int(np.flatnonzero(r.pack_voltage_v <= cutoff_v)[0])
    n = end + 1
    return MeasuredTest(
        path="made-by-the-model.csv",
        time_s=t[:n],
        current_a=current[:n],
        voltage_v=r.pack_voltage_v[:n],
        step=np.where(t[:n] < 20.0, 1, 2),
        mode=np.where(t[:n] < 20.0, 0, 1),
        group_voltage_v=None,
        temperature_k=None,
        ambient_k=None,
        lines=np.arange(n) + 2,
    )


def test_the_capacity_matched_diagnostic_finds_the_capacity_a_test_was_made_with(sloped_cell):
    b, v = sloped_cell, made_settings()
    test = sloped_cell_test(b, 1.03, v.cutoff_v)
    found = validation.rested_discharges(test, v.rest_min_s)
    unmatched = validation.summarise([validation.replay_discharge(b, test, *found[0], v, None)], False, False)
    m = validation.capacity_matched(b, test, found, v, None, None, False)
    assert unmatched["capacity_error_ah"] < -0.2  # 3 % of 10 Ah short
    assert m["scale"] == pytest.approx(1.03, abs=2e-3)  # the 1 s grid quantises the charge to 20 A s
    assert m["voltage_rmse_mv"] < 0.1 * unmatched["voltage_rmse_mv"]


def test_the_report_gives_each_tests_capacity_matched_errors_as_a_diagnostic():
    from pipelines.reporting.validation_report import capacity_matched_table

    md = capacity_matched_table(
        {
            "cell": {"capacity_matched": {"scale": 1.0016, "voltage_rmse_mv": 9.3, "voltage_max_error_mv": 21.6}},
            "module": {
                "capacity_matched": {
                    "scale": 1.0189,
                    "voltage_rmse_mv": 40.3,
                    "voltage_max_error_mv": 111.9,
                    "group_voltage_rmse_mv": [12.3, 8.4],
                }
            },
        }
    )
    assert "| `cell` | 1.0016 | 9.3 | 22 | - |" in md
    assert "| `module` | 1.0189 | 40.3 | 112 | 12, 8 |" in md
    assert any("not a validation" in line for line in md)


def unrested_cell_test(b, cutoff_v):
    """A 'measured' test made by the model that starts in its first discharge (20 A from SOC 1), its rest
    before not logged, as the Leaf cell's 2C and 3C files do."""
    from model.measured import MeasuredTest

    t = np.arange(0.0, 4000.0, 1.0)
    current = np.full(t.size, 20.0)
    r = replay(b, t, current)
    end = int(np.flatnonzero(r.pack_voltage_v <= cutoff_v)[0])
    rows = slice(1, end + 1)  # row 0 is the rest before the first step: not logged
    n = end
    return MeasuredTest(
        path="made-by-the-model.csv",
        time_s=t[rows],
        current_a=current[rows],
        voltage_v=r.pack_voltage_v[rows],
        step=np.full(n, 1),
        mode=np.full(n, 1),
        group_voltage_v=None,
        temperature_k=None,
        ambient_k=None,
        lines=np.arange(n) + 1,
    )


def made_settings(**over):
    return validation.ValidationSettings(
        name="made",
        description="made by the model",
        data=validation.MeasuredFile(path="made-by-the-model.csv", format="none"),
        cell="flat",
        thermal="isothermal",
        arrangement=validation.Arrangement(modules_in_series=1, cells_in_series=1, cells_in_parallel=1),
        cutoff_v=3.3,
        rest_min_s=10.0,
        overrun_s=600.0,
        **over,
    )


@pytest.fixture
def sloped_cell(flat_cell):
    return dataclasses.replace(flat_cell, cell=dataclasses.replace(flat_cell.cell, ocv_v=[3.0, 4.2]), soc_initial=1.0)


def test_a_first_discharge_with_no_logged_rest_replays_from_the_given_soc_to_the_tests_own_voltage(sloped_cell):
    v = made_settings(first_discharge_soc=1.0)
    test, found = validation.discharges(unrested_cell_test(sloped_cell, v.cutoff_v), v)
    s = validation.summarise([validation.replay_discharge(sloped_cell, test, *found[0], v, None)], False, False)
    # the model's own test: no error but the grid point before the first logged row, which is not compared
    assert found == [(0, test.time_s.size - 1)] and test.time_s[0] == 0.0 and math.isnan(test.voltage_v[0])
    assert s["voltage_rmse_mv"] < 1e-6 and s["voltage_max_error_mv"] < 1e-6
    assert abs(s["capacity_error_ah"]) < 1e-9


def test_a_first_discharge_with_no_logged_rest_is_not_a_rested_one(sloped_cell):
    v = made_settings()
    _, found = validation.discharges(unrested_cell_test(sloped_cell, v.cutoff_v), v)
    assert found == []


def test_first_discharge_soc_on_a_file_that_starts_at_rest_is_refused_naming_the_line(sloped_cell):
    v = made_settings(first_discharge_soc=1.0)
    test = sloped_cell_test(sloped_cell, 1.0, v.cutoff_v)
    with pytest.raises(ConfigError, match=r"made-by-the-model.csv: line 2 is not a discharge.*first_discharge_soc"):
        validation.discharges(test, v)


def test_the_rmse_leaves_out_grid_points_with_no_measurement():
    t = np.arange(4.0)
    assert validation.time_weighted_rmse(t, np.array([np.nan, 0.003, -0.003, 0.003])) == pytest.approx(0.003)
