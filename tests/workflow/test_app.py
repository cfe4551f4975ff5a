"""The Hydra app writes Parquet and JSON that any pandas or DuckDB user can open."""

import json
import os
import subprocess
import sys

import pandas as pd
import pytest
import yaml

from model.io import TEMP_SUFFIX, read_metadata
from tests.helpers import ROOT, app

SUMMARY_KEYS = [
    "energy_kwh",
    "energy_traction_kwh",
    "energy_regen_kwh",
    "charge_ah",
    "distance_km",
    "specific_energy_wh_per_km",
    "soc_initial",
    "soc_final",
    "range_linear_km_final",
    "range_energy_km_final",
    "speed_error_rms_kmh",
    "speed_error_max_kmh",
    "pack_voltage_min_v",
    "pack_current_max_a",
    "motor_torque_max_nm",
]


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("app") / "run"
    app(out, "sim.duration_s=120", "sim.record_cells=true", "sim.output_dt_s=1.0", "vehicle.mass_kg=285", check=True)
    return out


def test_app_writes_timeseries_with_units_in_column_names(run_dir):
    ts = pd.read_parquet(run_dir / "timeseries.parquet")
    assert len(ts) == 121
    assert {"time_s", "velocity_kmh", "voltage_v", "current_a", "energy_kwh", "module_3_soc"} <= set(ts.columns)


def test_app_stores_the_resolved_config_in_the_parquet_metadata(run_dir):
    meta = read_metadata(str(run_dir / "timeseries.parquet"))
    config = yaml.safe_load(meta["model.config"])
    assert config["vehicle"]["mass_kg"] == 285.0
    assert config["battery"]["cell"]["capacity_ah"] == 5.0


def test_app_writes_the_summary_keys(run_dir):
    summary = json.loads((run_dir / "summary.json").read_text())
    assert set(SUMMARY_KEYS) <= set(summary)


def test_app_writes_cell_states_on_request(run_dir):
    cells = pd.read_parquet(run_dir / "cells.parquet")
    assert len(cells) == 121 * 320
    assert {
        "module",
        "group",
        "cell",
        "current_a",
        "voltage_v",
        "soc",
        "throughput_ah",
        "group_voltage_v",
        "group_soc",
    } <= set(cells.columns)


def test_app_leaves_no_temporary_files(run_dir):
    assert not [p for p in os.listdir(run_dir) if p.endswith(TEMP_SUFFIX)]


def test_app_refuses_an_objective_that_is_not_a_figure_before_it_runs(tmp_path):
    proc = app(tmp_path / "run", "objective.key=energy_kw")
    assert proc.returncode == 2
    assert "objective.key='energy_kw': not a numeric figure of this run's summary (did you mean energy_kwh?)" in (
        proc.stdout + proc.stderr
    )
    assert not (tmp_path / "run" / "summary.json").exists()


def test_app_refuses_the_motors_old_gear_key_naming_the_drivelines(tmp_path):
    proc = app(tmp_path / "run", "motor.gear_ratio=9")
    assert proc.returncode != 0 and "Traceback" not in proc.stderr
    assert "override motor.gear_ratio=9: " in proc.stderr and "expected driveline.gear_ratio=9" in proc.stderr
    assert not (tmp_path / "run").exists()


def test_an_event_run_logs_its_event_figures_and_no_tracking_error(tmp_path):
    proc = app(tmp_path / "run", "scenario=acceleration")
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert "acceleration: time_to_30_48m_s" in out
    assert "tracking rms" not in out


def test_the_example_notebook_runs_and_writes_its_figures(tmp_path):
    proc = subprocess.run(
        [sys.executable, os.path.join(ROOT, "docs", "examples", "first_look.py")],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": ROOT},
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "45.72 m in" in proc.stdout
    assert sorted(p.name for p in (tmp_path / "results" / "examples").iterdir()) == [
        "acceleration.png",
        "reference.png",
    ]


@pytest.mark.parametrize(
    "override, message",
    [
        ("cycle=csv_file", "invalid configuration: cycle.path: missing in conf/cycle/csv_file.yaml"),
        ("vehicle.mass=250", "invalid configuration: vehicle.mass: not a config key (did you mean vehicle.mass_kg?)"),
        ("cycle=wltp", "invalid configuration: cycle=wltp: no file conf/cycle/wltp.yaml; expected one of"),
        ("vehicle.mass_kg=heavy", "invalid configuration: Error merging override vehicle.mass_kg=heavy"),
    ],
)
def test_a_bad_run_is_refused_naming_the_key_without_a_traceback(tmp_path, override, message):
    proc = app(tmp_path / "run", override)
    assert proc.returncode == 2
    assert message in proc.stderr, proc.stderr
    assert "Traceback" not in proc.stderr and "HYDRA_FULL_ERROR" not in proc.stderr, proc.stderr
