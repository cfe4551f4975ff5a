"""Figures of the tyres, the events and the motor map (pipelines/reporting/event_figures.py)."""

import glob
import os
import pathlib

import numpy as np
import pandas as pd
import pytest

from model import to_config, tyre
from model.schema import ConfigError
from pipelines.reporting import event_figures
from pipelines.reporting.figures import Render
from tests.helpers import ROOT, cfg

RENDER = Render("ebaja-powertrain", 0, 300)
SURFACES = sorted(glob.glob(os.path.join(ROOT, "conf", "surface", "*.yaml")))


@pytest.fixture(scope="module")
def c():
    return to_config(cfg())


def test_every_surface_file_is_read_by_its_schema():
    surfaces = event_figures.read_surfaces(SURFACES)
    assert {"dry_dirt", "ice", "mud", "paper"} <= set(surfaces)
    assert surfaces["ice"].d == pytest.approx(0.1)


def test_a_bad_surface_file_is_refused_naming_the_key(tmp_path):
    bad = tmp_path / "surface" / "slick.yaml"
    bad.parent.mkdir()
    text = pathlib.Path(ROOT, "conf", "surface", "ice.yaml").read_text().replace("d: 0.1", "d: 3.0")
    bad.write_text(text)
    with pytest.raises(ConfigError, match=r"slick.yaml: d=3.0: expected a value <= 2"):
        event_figures.read_surfaces([str(bad)])


def test_the_static_driven_load_is_the_rear_axles_share_of_the_weight(c):
    share = c.vehicle.cg_to_front_axle_m / c.vehicle.wheelbase_m  # 0.6 on the rear
    assert event_figures.static_driven_load_n(c) == pytest.approx(share * 270.0 * 9.81)


def test_a_surfaces_curve_peaks_at_d_times_the_load_at_its_peak_slip(c):
    dirt = event_figures.read_surfaces(SURFACES)["dry_dirt"]
    p = event_figures.tyre_params_on(c, dirt)
    assert (p.model, p.b, p.d) == (tyre.MODEL_MAGIC_FORMULA, dirt.b, dirt.d)
    slip = np.linspace(0.0, 1.0, 2001)
    force = event_figures.tyre_curve(slip, 1000.0, p)
    assert force.max() == pytest.approx(dirt.d * 1000.0, rel=1e-6)
    assert slip[np.argmax(force)] == pytest.approx(tyre.peak_slip(p), abs=1e-3)


def test_the_tyre_figure_draws_a_line_per_surface_and_is_byte_identical(tmp_path, c):
    surfaces = event_figures.read_surfaces(SURFACES)
    for name in ("a.png", "b.png"):
        event_figures.tyre_curves(c, surfaces, 1.0, 101, str(tmp_path / name), RENDER)
    assert (tmp_path / "a.png").read_bytes() == (tmp_path / "b.png").read_bytes()
    series = set(pd.read_csv(tmp_path / "data" / "a.csv")["series"])
    assert len(series) == len(surfaces) + 1  # and the peaks
    assert "paper (= dry_asphalt)" in series  # the same B, C, D, E: dashed over it, named as such


def _run(t_end, a):
    t = np.linspace(0.0, t_end, 101)
    return pd.DataFrame(
        {
            "time_s": t,
            "velocity_kmh": 3.6 * a * t,
            "distance_km": 0.5 * a * t**2 / 1000.0,
            "motor_speed_rpm": 100.0 * t,
            "motor_torque_nm": np.full_like(t, 20.0),
        }
    )


def test_the_runs_figure_marks_where_each_run_passes_the_event_distances(tmp_path):
    runs = {"grippy": _run(10.0, 4.0), "slippery": _run(10.0, 1.0)}
    event_figures.runs_figure(runs, [30.48, 45.72], "launch", str(tmp_path / "runs.png"), RENDER)
    data = pd.read_csv(tmp_path / "data" / "runs.csv")
    passes = data[data["series"] == "grippy, passes"]
    assert passes["y"].tolist() == [30.48, 45.72]
    assert passes["x"].tolist() == pytest.approx([np.sqrt(2 * d / 4.0) for d in (30.48, 45.72)], rel=1e-3)


def test_the_efficiency_map_is_blank_outside_the_envelope_and_the_constant_efficiency_inside(c):
    from model import motor

    mp = motor.params(c.motor)  # the paper's motor: 92 % both ways
    eta = event_figures.efficiency_map(mp, np.array([500.0, 4000.0]), np.array([-70.0, 10.0, 70.0]))
    # eta[torque, speed]
    assert eta[1, 0] == pytest.approx(0.92) and eta[1, 1] == pytest.approx(0.92)  # 10 N m, motoring
    assert eta[0, 0] == pytest.approx(0.92)  # -70 N m at 500 rpm, generating: 92 % of the shaft power
    assert np.isnan(eta[2, 1])  # 70 N m at 4000 rpm: beyond P_max / omega


def test_a_motor_map_figure_refuses_points_whose_motors_differ_beyond_the_gear():
    a, b = to_config(cfg("driveline.gear_ratio=6")), to_config(cfg("driveline.gear_ratio=9"))
    event_figures.same_motor({"a": a, "b": b})  # the gear may differ
    other = to_config(cfg("motor.torque_max_nm=60"))
    with pytest.raises(ValueError, match=r"point b: its motor differs from point a's in \['torque_max_nm'\]"):
        event_figures.same_motor({"a": a, "b": other})


def test_the_motor_map_figure_draws_each_runs_points_and_the_envelope(tmp_path):
    c = to_config(cfg("motor=pmsm_8p4kw_map"))
    runs = {"G 5": _run(10.0, 1.0), "G 8": _run(10.0, 2.0)}
    event_figures.motor_map_figure(c, runs, "map", str(tmp_path / "map.png"), RENDER)
    data = pd.read_csv(tmp_path / "data" / "map.csv")
    assert {"envelope", "G 5", "G 8"} <= set(data["series"])
    assert data[data["series"] == "G 5"]["y"].tolist() == pytest.approx([20.0] * 101)


def _pack_run(soc_spread, temperature=None):
    t = np.linspace(0.0, 3600.0, 61)
    columns = {"time_s": t, "cell_voltage_min_v": np.full_like(t, 3.7), "cell_voltage_max_v": 3.7 + 0.5 * soc_spread}
    for m, offset in enumerate((-0.5, 0.0, 0.5)):
        columns[f"module_{m + 1}_soc"] = 0.8 + offset * soc_spread * np.exp(-t / 1000.0)
    if temperature is not None:
        columns["cell_temperature_max_k"] = temperature + t / 3600.0
    return pd.DataFrame(columns)


def test_the_module_soc_spread_is_the_highest_less_the_lowest_module():
    ts = _pack_run(0.2)
    assert event_figures.module_soc_spread(ts) == pytest.approx(0.2 * np.exp(-ts["time_s"] / 1000.0))


def test_the_pack_figure_draws_the_spreads_of_a_balancing_study_with_short_labels(tmp_path):
    runs = {"battery.balancing.mode=none": _pack_run(0.2), "battery.balancing.mode=active": _pack_run(0.0)}
    event_figures.pack_figure(runs, "balancing", str(tmp_path / "pack.png"), RENDER)
    data = pd.read_csv(tmp_path / "data" / "pack.csv")
    assert set(data["series"]) >= {"mode=none", "mode=active"}
    none = data[(data["series"] == "mode=none")]
    assert sorted(set(none["panel"])) == [0, 1]  # the SOC spread and the voltage spread; no temperatures, no third
    assert none[none["panel"] == 0]["y"].iloc[0] == pytest.approx(20.0)  # per cent, at t = 0
    assert none[none["panel"] == 1]["y"].iloc[0] == pytest.approx(100.0)  # mV


def test_the_pack_figure_of_a_thermal_study_without_spreads_draws_the_hottest_cell_alone(tmp_path):
    runs = {"battery.cells_in_parallel=4": _pack_run(0.0, 294.0), "battery.cells_in_parallel=16": _pack_run(0.0, 293.0)}
    event_figures.pack_figure(runs, "thermal", str(tmp_path / "pack.png"), RENDER)
    data = pd.read_csv(tmp_path / "data" / "pack.csv")
    hot = data[data["series"] == "cells_in_parallel=4"]
    assert len(hot) == 61 and hot["y"].tolist() == pytest.approx(294.0 + np.linspace(0.0, 1.0, 61))
