"""No silent wrong result: inputs the step cannot resolve are refused, and every run checks itself."""

import os
import subprocess
import sys

import pytest

import model
from model import ConfigError, RunCheckError, checks
from tests.helpers import ROOT, cfg


@pytest.mark.parametrize("dt", ["0.5", "1.0"])
def test_a_step_too_coarse_for_the_driver_loop_is_refused_before_it_runs(dt):
    with pytest.raises(ConfigError, match=rf"sim.dt_s={dt}: expected at most 0.25 s; the driver loop"):
        model.simulate(cfg(f"sim.dt_s={dt}", "sim.output_dt_s=1"))


def test_a_vehicle_without_mass_is_refused_naming_the_mass():
    with pytest.raises(ConfigError, match=r"the vehicle without its pack weighs .* kg: .*vehicle.mass_kg=1e-09"):
        model.simulate(cfg("vehicle.mass_kg=1e-9"))


def test_an_unphysical_gear_is_refused_before_the_run_naming_the_gear_and_the_bound():
    with pytest.raises(ConfigError, match=r"driveline.gear_ratio=1000000000.0: expected a value <= 50.0 \(single"):
        model.simulate(cfg("driveline.gear_ratio=1e9", "sim.duration_s=60"))


def test_a_cell_share_of_the_pack_that_outweighs_the_vehicle_is_refused_naming_the_mass_keys():
    # issue 26: 0.008 for 0.8 with 4 modules gave a -282 kg vehicle; 0.35 passes the key's bound, not the budget
    with pytest.raises(
        ConfigError, match=r"the vehicle without its pack weighs -43.09 kg: .*cell_to_pack_mass_ratio=0.35"
    ):
        model.simulate(cfg("battery.modules_in_series=4", "battery.cell_to_pack_mass_ratio=0.35", "vehicle.mass_kg=20"))


def test_a_typo_in_the_cell_to_pack_mass_ratio_is_refused_naming_the_key():
    with pytest.raises(ConfigError, match=r"battery.cell_to_pack_mass_ratio=0.008: expected a value >= 0.3"):
        model.simulate(cfg("battery.modules_in_series=4", "battery.cell_to_pack_mass_ratio=0.008"))


def test_a_pack_heavier_than_any_vehicle_is_refused_naming_the_pack():
    with pytest.raises(ConfigError, match=r"the vehicle with its pack of 64000 cells weighs .* expected at most 5000"):
        model.simulate(cfg("battery.modules_in_series=200", "battery.cells_in_parallel=80"))


def test_a_centre_of_gravity_behind_the_rear_axle_is_refused():
    with pytest.raises(
        ConfigError, match=r"vehicle.cg_to_front_axle_m=2.0: expected a value below vehicle.wheelbase_m"
    ):
        model.simulate(cfg("vehicle.cg_to_front_axle_m=2.0"))


@pytest.mark.parametrize("offset", ["0.1", "nan"])
def test_a_module_soc_offset_the_pack_would_clamp_is_refused_naming_the_module(offset):
    with pytest.raises(ConfigError, match=r"battery.imbalance.module_soc_offsets.0="):
        model.simulate(cfg(f"battery.imbalance.module_soc_offsets=[{offset},0,0,0,0]"))


def test_a_pack_driven_beyond_its_c_rate_fails_the_run_checks():
    with pytest.raises(RunCheckError, match=r"beyond sim.checks.c_rate_max=10.0"):
        # the 40 km/h pull at 400 s, on the 270 kg vehicle (mass_includes_cells: the 1P pack keeps its mass)
        model.simulate(cfg("battery.cells_in_parallel=1", "vehicle.mass_includes_cells=20", "sim.duration_s=420"))


def test_a_shaft_driven_past_its_speed_limit_fails_the_run_checks_naming_the_limit():
    with pytest.raises(RunCheckError, match=r"the motor's shaft reached .* beyond motor.speed_max_rpm=4500.0"):
        model.simulate(
            cfg("cycle=full_demand", "sim.duration_s=30", "cycle.grade_deg=-12", "driver.brake_force_max_n=0")
        )


def test_a_drive_delivering_more_than_its_rating_within_a_step_fails_the_run_checks():
    c = model.to_config(cfg("sim.duration_s=20"))
    r = model.simulate(c)
    over = {**r.summary, "drive_power_peak_w": 1.05 * c.motor.power_max_w}
    found = checks.problems(c, r.raw.signals, over)
    assert len(found) == 1 and "beyond motor.power_max_w=8400.0" in found[0]


def test_a_rigid_full_demand_launch_at_a_coarse_step_stays_within_the_drive_rating():
    # the limit is read at the shaft speed the step ends at, not the 0.25 s step's start
    s = model.simulate(cfg("cycle=full_demand", "sim.duration_s=20", "sim.dt_s=0.25", "sim.output_dt_s=0.25")).summary
    assert s["drive_power_peak_w"] <= 8400.0 * (1 + 1e-9)


def test_a_run_that_does_not_move_has_no_energy_per_distance():
    s = model.simulate(cfg("scenario=hill_climb", "surface=dry_dirt", "cycle.grade_deg=30", "sim.duration_s=5")).summary
    assert s["moved"] is False
    assert s["distance_km"] * 1000 < 0.01
    assert s["specific_energy_wh_per_km"] != s["specific_energy_wh_per_km"]  # NaN, not energy / 1e-8 km


def test_a_run_that_moves_says_so():
    s = model.simulate(cfg("sim.duration_s=60")).summary
    assert s["moved"] is True
    assert s["specific_energy_wh_per_km"] > 0


def test_the_energy_balance_bound_is_the_configured_one():
    with pytest.raises(RunCheckError, match=r"beyond sim.checks.balance_residual_max=1e-12"):
        model.simulate(cfg("sim.checks.balance_residual_max=1e-12", "sim.duration_s=60"))


def test_the_residual_is_relative_to_the_energy_moved_not_to_the_net():
    # downhill: the cells take back nearly what they give, so the net released is near zero
    s = model.simulate(
        cfg("cycle.breakpoints=[[0,0],[10,30],[300,30]]", "cycle.grade_deg=-1.5", "sim.duration_s=300")
    ).summary
    moved = abs(s["balance_chemical_released_j"]) + sum(
        abs(s[f"balance_{k}"])
        for k in (
            "aero_j",
            "rolling_j",
            "grade_j",
            "kinetic_j",
            "brake_j",
            "gear_loss_j",
            "motor_loss_j",
            "wiring_loss_j",
            "cell_ohmic_loss_j",
            "cell_rc_loss_j",
            "cell_rc_stored_j",
        )
    )
    assert s["balance_residual_rel"] == pytest.approx(s["balance_residual_j"] / (0.5 * moved))
    assert abs(s["balance_residual_rel"]) < 5e-4


def test_a_key_unknown_to_the_schema_is_refused_with_the_likely_one():
    with pytest.raises(ConfigError, match=r"vehicle.mas_kg: not a config key \(did you mean vehicle.mass_kg\?\)"):
        model.simulate(cfg("+vehicle.mas_kg=300"))


def test_an_unknown_top_level_key_is_refused():
    with pytest.raises(ConfigError, match=r"vehicel: not a config key \(did you mean vehicle\?\)"):
        model.simulate(cfg("+vehicel.mass_kg=300"))


def run_app(*overrides, tmp):
    return subprocess.run(
        [sys.executable, "-m", "model", f"hydra.run.dir={tmp}", *overrides],
        cwd=ROOT,
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": ROOT},
    )


def test_the_app_exits_non_zero_on_a_failed_check_and_writes_nothing(tmp_path):
    out = tmp_path / "run"
    proc = run_app("sim.checks.balance_residual_max=1e-12", "sim.duration_s=30", tmp=out)
    assert proc.returncode == 3
    assert "the run fails its checks" in proc.stderr + proc.stdout
    assert not (out / "timeseries.parquet").exists()


def test_the_app_exits_non_zero_on_a_typo_that_hydra_suggests(tmp_path):
    proc = run_app("+vehicle.mas_kg=300", tmp=tmp_path / "run")
    assert proc.returncode == 2
    assert "did you mean vehicle.mass_kg" in proc.stderr + proc.stdout


def test_an_infinite_event_distance_is_refused():
    with pytest.raises(ConfigError, match=r"scenario.event_distances_m=\[30.48, inf\]: expected finite distances > 0"):
        model.simulate(cfg("scenario=acceleration", "scenario.event_distances_m=[30.48,inf]"))


def test_a_hill_climb_with_two_distances_is_refused_not_timed_to_the_first():
    with pytest.raises(ConfigError, match=r"a hill climb is timed up its one slope; expected one distance"):
        model.simulate(cfg("scenario=hill_climb", "scenario.event_distances_m=[30,60]"))


@pytest.mark.parametrize(
    "override, message",
    [
        ("battery.balancing.transfer_current_a=1e6", r"transfer_current_a=1000000.0: expected a value <= 100.0"),
        ("battery.balancing.bleed_resistance_ohm=1e-9", r"bleed_resistance_ohm=1e-09: expected a value >= 0.5"),
        ("vehicle.wheelbase_m=1e-6", r"vehicle.wheelbase_m=1e-06: expected a value >= 0.3"),
        ("vehicle.cg_height_m=100", r"vehicle.cg_height_m=100.0: expected a value <= 3.0"),
        ("surface.b=1e9", r"surface.b=1000000000.0: expected a value <= 50.0"),
    ],
)
def test_an_unphysical_value_is_refused_before_the_run_naming_the_key_and_the_bound(override, message):
    with pytest.raises(ConfigError, match=message):
        model.simulate(cfg(override))
