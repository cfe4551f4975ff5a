"""Bad input stops before any work, naming the key, the value and what was expected."""

import pytest

import model
from model import ConfigError, to_config
from tests.helpers import app, cfg


def test_default_config_holds_the_papers_modified_values():
    c = to_config(cfg())
    assert (c.vehicle.mass_kg, c.vehicle.tire_radius_m, c.driveline.gear_ratio) == (270.0, 0.30, 8.0)
    assert (c.motor.torque_max_nm, c.motor.power_max_w, c.motor.efficiency) == (79.22, 8400.0, 0.92)
    assert (c.battery.modules_in_series, c.battery.cells_in_series, c.battery.cells_in_parallel) == (5, 4, 16)
    assert (c.battery.cell.capacity_ah, c.battery.wiring_resistance_ohm) == (5.0, 0.05)
    assert c.sim.duration_s == 1000.0


@pytest.mark.parametrize(
    "override",
    [
        "vehicle.mass_kg=285",
        "vehicle.tire_radius_m=0.28",
        "driveline.gear_ratio=9",
        "battery.modules_in_series=6",
        "cycle.grade_deg=5",
        "sim.duration_s=50",
    ],
)
def test_the_study_override_keys_exist(override):
    key, value = override.split("=")
    section, name = key.split(".")
    assert float(getattr(getattr(to_config(cfg(override)), section), name)) == float(value)


@pytest.mark.parametrize(
    "override, message",
    [
        ("vehicle.mass_kg=0", r"vehicle.mass_kg=0.0: expected a value > 0"),
        ("vehicle.mass_kg=-5", r"vehicle.mass_kg=-5.0: expected a value > 0"),
        ("driveline.gear_ratio=0", r"driveline.gear_ratio=0.0: expected a value > 0"),
        ("battery.soc_initial=1.2", r"battery.soc_initial=1.2: expected a value <= 1"),
        ("battery.soc_initial=-0.1", r"battery.soc_initial=-0.1: expected a value >= 0"),
        ("battery.modules_in_series=0", r"battery.modules_in_series=0: expected a value >= 1"),
        ("motor.loss_model=magic", r"motor.loss_model='magic': expected one of"),
        ("sim.output_dt_s=0.15", r"sim.output_dt_s=0.15: expected a whole multiple of sim.dt_s"),
        ("sim.duration_s=1000.05", r"sim.duration_s=1000.05: expected a whole multiple of sim.dt_s=0.1"),
        ("sim.duration_s=0.01", r"sim.duration_s=0.01: expected a whole multiple of sim.dt_s=0.1"),
        ("battery.cell.ocv_v=[3.5,3.6]", r"battery.cell.ocv_v: has 2 values, expected 7"),
        ("cycle.breakpoints=[[0,0],[10,-3]]", r"cycle.breakpoints=.*expected speeds >= 0"),
        ("cycle.breakpoints=[[0,0],[10,5],[5,5]]", r"expected increasing values"),
    ],
)
def test_out_of_range_value_names_key_value_and_expectation(override, message):
    with pytest.raises(ConfigError, match=message):
        to_config(cfg(override))


def test_wrong_type_names_the_key():
    with pytest.raises(Exception, match=r"vehicle.mass_kg"):
        to_config(cfg("vehicle.mass_kg=heavy"))


def test_unknown_key_is_refused():
    with pytest.raises(Exception, match=r"mass_lb"):
        to_config(cfg("vehicle.mass_lb=600"))


def test_cycle_file_that_is_missing_is_named(tmp_path):
    with pytest.raises(ConfigError, match=r"cycle.path=.*no such file"):
        model.simulate(cfg("cycle=csv_file", f"cycle.path={tmp_path / 'nope.csv'}"))


def test_cycle_file_with_missing_columns_is_named(tmp_path):
    path = tmp_path / "c.csv"
    path.write_text("t,v\n0,0\n1,1\n")
    with pytest.raises(ConfigError, match=r"missing column"):
        model.simulate(cfg("cycle=csv_file", f"cycle.path={path}"))


def test_app_exits_with_the_error_before_writing_anything(tmp_path):
    out = tmp_path / "run"
    proc = app(out, "vehicle.mass_kg=-1")
    assert proc.returncode == 2
    assert "vehicle.mass_kg=-1.0: expected a value > 0" in proc.stderr + proc.stdout
    assert not (out / "timeseries.parquet").exists() and not (out / "summary.json").exists()


def test_the_apps_help_offers_only_the_groups_and_options_a_run_can_choose():
    from model.__main__ import help_text, run_groups

    groups = run_groups()
    assert {"vehicle", "surface", "motor", "cycle", "scenario", "battery/cell"} <= set(groups)
    assert not {"study", "decision", "calibration", "validation", "measured", "motor/common"} & set(groups)
    assert not any(o.startswith("schema_") for options in groups.values() for o in options)
    assert "  surface: dry_asphalt, dry_dirt" in help_text()


def test_a_value_set_on_a_config_is_a_copy_that_shares_the_untouched_blocks():
    import dataclasses

    from model.configure import with_value

    base = to_config(cfg())
    point = with_value(base, "vehicle.mass_kg", 300.0)
    assert point == dataclasses.replace(base, vehicle=dataclasses.replace(base.vehicle, mass_kg=300.0))
    assert (base.vehicle.mass_kg, point.vehicle.mass_kg) == (270.0, 300.0)
    assert point.battery is base.battery and point.vehicle is not base.vehicle


def test_a_point_whose_values_break_a_block_rule_is_refused_after_points_that_shared_the_block_passed():
    from model.configure import validate, with_value

    base = to_config(cfg())
    validate(with_value(base, "vehicle.mass_kg", 280.0), changed=["vehicle.mass_kg"])  # the base's cell passes
    soc = list(reversed(base.battery.cell.soc))
    for _ in range(2):  # a block that failed is checked again, never kept as passed
        with pytest.raises(ConfigError, match=r"battery.cell.soc=.*expected increasing values"):
            validate(with_value(base, "battery.cell.soc", soc), changed=["battery.cell.soc"])
