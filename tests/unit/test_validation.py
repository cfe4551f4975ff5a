"""Validation against measured tests (pipelines/measurement/validation.py, model/replay.py): the replay against a closed
form, the error measures on synthetic runs, and the per-group spread a fit hands the pack."""

import dataclasses
import math
import os

import numpy as np
import pytest

from model import ConfigError, battery, to_config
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


def test_a_replay_counts_the_charge_it_delivers(flat_cell):
    t = np.arange(0.0, 361.0, 1.0)
    r = replay(flat_cell, t, np.full(t.size, 10.0))
    assert r.charge_ah[-1] == pytest.approx(1.0) and r.soc[-1] == pytest.approx(0.9)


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
