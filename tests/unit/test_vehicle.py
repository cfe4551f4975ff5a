import math

import numpy as np
import pytest

import model
from model import analytics, driveline, mass, motor, to_config, vehicle
from tests.helpers import cfg


@pytest.fixture(scope="module")
def c():
    return to_config(cfg())


@pytest.fixture(scope="module")
def vp(c):
    return vehicle.params(c.vehicle, c.surface, c.battery)


def test_grade_force_at_10_degrees_is_459_8_n(vp):
    # 270 * 9.81 * sin(10 deg) = 459.94 N; the paper prints 459.8 N (within 0.03 %)
    assert vehicle.grade_force(math.radians(10.0), vp) == pytest.approx(459.8, rel=5e-4)


def test_rolling_resistance_at_270_kg_is_39_7_n(vp):
    assert vehicle.rolling_force(0.0, vp) == pytest.approx(39.73, abs=0.01)


def test_aero_drag_follows_eq_3(vp):
    v = 10.0
    assert vehicle.aero_force(v, vp) == pytest.approx(0.5 * 1.2 * 0.7 * 0.9 * v**2)


def _power_limited_top_speed(c):
    """Closed form: P_max*eta_t = v*(mu*m*g + 0.5*rho*Cd*A*v^2), the real root of a cubic."""
    v = c.vehicle
    k = 0.5 * v.air_density_kg_m3 * v.drag_coefficient * v.frontal_area_m2
    f_roll = c.surface.rolling_resistance * v.mass_kg * v.gravity_m_s2
    roots = np.roots([k, 0.0, f_roll, -c.motor.power_max_w * c.driveline.gear_efficiency])
    return float(max(r.real for r in roots if abs(r.imag) < 1e-9))


def test_simulated_top_speed_matches_the_power_balance():
    overrides = (
        "motor.speed_max_rpm=20000",
        "cycle.breakpoints=[[0,150],[600,150]]",
        "sim.duration_s=600",
        "sim.output_dt_s=1.0",
    )
    c = to_config(cfg(*overrides))
    v_closed = _power_limited_top_speed(c)
    assert analytics.top_speed_mps(c) == pytest.approx(v_closed, rel=1e-9)
    res = model.simulate(cfg(*overrides))
    assert res.timeseries["velocity_kmh"].iloc[-1] / 3.6 == pytest.approx(v_closed, rel=2e-3)


def test_top_speed_is_capped_by_the_motor_speed_limit(c, vp):
    mp, dl = motor.params(c.motor), driveline.params(c.driveline)
    v_cap = mp.speed_max_rad_s * vp.wheel_radius_m / dl.gear_ratio
    v_band = mp.speed_band_rad_s * vp.wheel_radius_m / dl.gear_ratio
    v_top = analytics.top_speed_mps(c)
    assert v_cap - v_band < v_top < v_cap
    res = model.simulate(cfg("cycle.breakpoints=[[0,150],[600,150]]", "sim.duration_s=200", "sim.output_dt_s=1.0"))
    assert res.timeseries["velocity_kmh"].iloc[-1] / 3.6 == pytest.approx(v_top, rel=1e-3)


def test_steady_climb_needs_the_grade_force():
    res = model.simulate(cfg("cycle.breakpoints=[[0,0],[20,18],[300,18]]", "cycle.grade_deg=10", "sim.duration_s=300"))
    last = res.timeseries.iloc[-1]
    v = last.velocity_kmh / 3.6
    expected = 459.94 + 0.015 * 270 * 9.81 * math.cos(math.radians(10)) + 0.5 * 1.2 * 0.7 * 0.9 * v**2
    assert last.tractive_force_n == pytest.approx(expected, rel=2e-3)


@pytest.mark.parametrize(
    "v0, drive, resist",
    [
        (10.0, 300.0, 50.0),  # accelerating
        (10.0, -400.0, 150.0),  # slowing, still moving at the end of the step
        (0.5, -400.0, 3000.0),  # stops inside the step
        (0.0, 800.0, 40.0),  # standing start
        (0.0, 30.0, 40.0),  # held: the drive cannot overcome rolling resistance
    ],
)
def test_a_step_gains_the_kinetic_energy_its_net_force_does_over_the_distance(vp, v0, drive, resist):
    # Eq. (1) with forces held over the step: (1/2) m (v1^2 - v0^2) = (drive - resist) x distance, exactly
    v1, ds = vehicle.advance(v0, drive, resist, 0.1, vp.mass_kg)
    assert v1 >= 0.0 and ds >= 0.0
    assert 0.5 * vp.mass_kg * (v1**2 - v0**2) == pytest.approx((drive - resist) * ds, rel=1e-12, abs=1e-12)


def test_a_vehicle_that_stops_inside_a_step_travels_its_stopping_distance(vp):
    v1, ds = vehicle.advance(0.5, 0.0, 3000.0, 0.1, vp.mass_kg)
    assert v1 == 0.0
    assert ds == pytest.approx(0.5 * vp.mass_kg * 0.5**2 / 3000.0)  # v0^2 / (2 a)


# ---- the mass budget: the pack's cells feed the vehicle mass (model/mass.py, total_mass_kg)


def _budget(*overrides):
    c = to_config(cfg(*overrides))
    return c, mass.total_mass_kg(c.vehicle, c.battery)


def test_the_paper_pack_gives_exactly_the_paper_mass():
    c, total = _budget()
    assert mass.pack_cells(c.battery) == c.vehicle.mass_includes_cells == 320
    assert total == 270.0


def test_a_six_module_pack_is_heavier_by_its_extra_cells_times_each_cells_share_of_the_pack():
    c, total = _budget("battery.modules_in_series=6")
    extra_cells = 64  # one more module of 4S16P
    assert total == pytest.approx(270.0 + extra_cells * c.battery.cell.mass_kg / c.battery.cell_to_pack_mass_ratio)
    assert total == pytest.approx(275.52)  # 64 x 69 g / 0.8


def test_a_four_module_pack_is_lighter_by_the_cells_it_lacks():
    _, total = _budget("battery.modules_in_series=4")
    assert total == pytest.approx(270.0 - 64 * 0.069 / 0.8)


def test_a_heavier_cell_weighs_only_through_the_cells_beyond_those_the_mass_includes():
    _, same_count = _budget("battery.cell.mass_kg=0.1")
    _, six = _budget("battery.cell.mass_kg=0.1", "battery.modules_in_series=6")
    assert same_count == 270.0
    assert six == pytest.approx(270.0 + 64 * 0.1 / 0.8)


def test_the_vehicle_params_carry_the_budgets_mass(c):
    six = to_config(cfg("battery.modules_in_series=6"))
    assert vehicle.params(six.vehicle, six.surface, six.battery).mass_kg == mass.total_mass_kg(six.vehicle, six.battery)
    assert vehicle.params(c.vehicle, c.surface, c.battery).mass_kg == c.vehicle.mass_kg


def test_a_six_module_run_pulls_the_heavier_vehicle_and_its_energy_still_balances():
    five = model.simulate(cfg("sim.duration_s=120"))
    six = model.simulate(cfg("sim.duration_s=120", "battery.modules_in_series=6"))
    assert six.summary["balance_rolling_j"] / five.summary["balance_rolling_j"] == pytest.approx(275.52 / 270.0)
    assert abs(six.summary["balance_residual_rel"]) < 1e-5


@pytest.mark.parametrize(
    "override, message",
    [
        ("battery.cell.mass_kg=0", r"battery.cell.mass_kg=0.0: expected a value > 0"),
        ("battery.cell_to_pack_mass_ratio=1.5", r"battery.cell_to_pack_mass_ratio=1.5: expected a value <= 1"),
        ("vehicle.mass_includes_cells=-1", r"vehicle.mass_includes_cells=-1: expected a value >= 0"),
    ],
)
def test_a_bad_mass_budget_value_is_refused_naming_the_key(override, message):
    with pytest.raises(model.ConfigError, match=message):
        to_config(cfg(override))


def test_the_design_figures_give_the_vehicle_and_pack_mass_of_each_pack():
    from model import closed_form

    figures = closed_form.figures(to_config(cfg("battery.modules_in_series=6")))
    assert figures["vehicle_mass_kg"] == pytest.approx(275.52)
    assert figures["pack_mass_kg"] == pytest.approx(384 * 0.069 / 0.8)
