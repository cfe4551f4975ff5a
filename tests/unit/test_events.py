"""The Baja SAE events against what can be known without a simulation."""

import math

import numpy as np
import pandas as pd
import pytest

import model
from model import events, tyre

FULL_DEMAND = ["cycle.breakpoints=[[0,100],[60,100]]", "cycle.repeat=false", "sim.duration_s=30", "sim.output_dt_s=0.1"]


def config(*overrides):
    return model.to_config(model.compose(list(overrides)))


def test_the_time_to_a_distance_is_interpolated_between_rows():
    ts = pd.DataFrame({"time_s": [0.0, 1.0, 2.0, 3.0], "distance_km": [0.0, 0.001, 0.004, 0.009]})
    assert events.time_to_distance_s(ts, 2.5) == pytest.approx(1.5)
    assert math.isnan(events.time_to_distance_s(ts, 10.0))


def test_with_rigid_tyres_the_climbable_grade_is_where_the_peak_wheel_force_meets_grade_and_rolling():
    c = config()
    mu, mg = c.surface.rolling_resistance, c.vehicle.mass_kg * c.vehicle.gravity_m_s2
    x = events.wheel_force_max_n(c) / mg
    closed = math.asin(x / math.sqrt(1 + mu**2)) - math.atan(mu)  # sin + mu cos = x
    assert events.climbable_grade_static_deg(c) == pytest.approx(math.degrees(closed), rel=1e-9)


def test_grip_not_the_motor_limits_the_climb_on_ice():
    ice = config("tyre=magic_formula", "surface=ice")
    assert events.climbable_grade_static_deg(ice) < 6.0  # D = 0.1 on the rear axle's share of the weight
    assert events.climbable_grade_static_deg(ice) < events.climbable_grade_static_deg(config("tyre=magic_formula"))


def test_with_all_wheels_driven_the_traction_bound_is_the_closed_form():
    c = config("tyre=magic_formula", "surface=dry_dirt", "vehicle.driven_axle=all")
    tp = tyre.params(c)
    m, g = c.vehicle.mass_kg, c.vehicle.gravity_m_s2
    a = (tp.d * m * g - c.surface.rolling_resistance * m * g) / m  # no free wheels: nothing added to m
    assert events.traction_bound_time_s(c, 45.72) == pytest.approx(math.sqrt(2 * 45.72 / a), rel=1e-9)


@pytest.mark.parametrize("surface", ["dry_dirt", "ice", "paper"])
def test_a_full_demand_launch_is_never_quicker_than_the_traction_bound(surface):
    c = config("tyre=magic_formula", f"surface={surface}", *FULL_DEMAND)
    ts = model.simulate(c).timeseries
    for d in (30.48, 45.72):
        assert events.time_to_distance_s(ts, d) > events.traction_bound_time_s(c, d)


def test_the_acceleration_scenario_times_both_distances_against_their_bounds():
    s = model.simulate(model.compose(["scenario=acceleration", "surface=dry_dirt"])).summary
    for key in ("30_48m", "45_72m"):
        assert s[f"traction_bound_{key}_s"] < s[f"time_to_{key}_s"] < 2 * s[f"traction_bound_{key}_s"]
    assert s["time_to_30_48m_s"] < s["time_to_45_72m_s"]


def test_on_ice_the_acceleration_run_is_within_a_tenth_of_its_traction_bound():
    # grip, not the motor, is all there is: the launch is as good as the bound allows
    s = model.simulate(model.compose(["scenario=acceleration", "surface=ice"])).summary
    assert s["time_to_45_72m_s"] == pytest.approx(s["traction_bound_45_72m_s"], rel=0.1)


def test_the_hill_climb_gives_the_steepest_grade_and_the_time_up_the_slope():
    dirt = model.simulate(model.compose(["scenario=hill_climb", "surface=dry_dirt"])).summary
    assert dirt["climbable_grade_deg"] > 15.0 and 0.0 < dirt["time_up_slope_s"] < 30.0
    ice = model.simulate(model.compose(["scenario=hill_climb", "surface=ice", "sim.duration_s=5"])).summary
    assert ice["climbable_grade_deg"] < 15.0 and math.isnan(ice["time_up_slope_s"])  # it cannot climb 15 deg


CLIMBS = [
    ["surface=loose_gravel"],
    ["surface=dry_asphalt", "motor=pmsm_8p4kw_map", "driveline.gear_ratio=11"],
    ["surface=mud", "driveline.gear_ratio=5"],
    ["surface=dry_dirt", "motor=pmsm_8p4kw_map", "driveline.gear_ratio=13", "driver.traction_control=true"],
    ["surface=wet_asphalt", "driveline.gear_ratio=6.5", "driver.traction_control=true"],
]


@pytest.mark.parametrize("overrides", CLIMBS, ids=lambda o: "-".join(x.split("=")[1] for x in o))
def test_the_climbable_grade_is_climbed_half_a_degree_below_it_and_not_a_degree_above(overrides):
    c = config("scenario=hill_climb", *overrides)
    grade = events.climbable_grade_deg(c)
    assert 0.5 < grade <= events.climbable_grade_static_deg(c)
    assert events.climbs(c, grade - 0.5)
    assert not events.climbs(c, grade + 1.0)


def test_at_full_demand_the_spinning_tyre_climbs_less_than_its_static_bound_on_dry_dirt():
    # past its peak slip the dry-dirt tyre keeps 0.81 of its peak force: the ideal throttle's bound is not reached
    c = config("scenario=hill_climb", "surface=dry_dirt")
    assert events.climbable_grade_deg(c) < events.climbable_grade_static_deg(c) - 4.0
    assert not events.climbs(c, 20.0)


def test_traction_control_climbs_within_a_degree_of_the_static_bound_on_dry_dirt():
    c = config("scenario=hill_climb", "surface=dry_dirt", "driver.traction_control=true")
    assert (
        events.climbable_grade_static_deg(c) - 1.0
        < events.climbable_grade_deg(c)
        <= (events.climbable_grade_static_deg(c))
    )


@pytest.mark.parametrize("surface", ["dry_dirt", "wet_asphalt", "ice"])
def test_traction_control_launches_quicker_than_full_throttle(surface):
    full = model.simulate(model.compose(["scenario=acceleration", f"surface={surface}"])).summary
    tc = model.simulate(model.compose(["scenario=acceleration", f"surface={surface}", "driver.traction_control=true"]))
    assert tc.summary["time_to_45_72m_s"] < full["time_to_45_72m_s"]


def test_traction_control_holds_the_slip_at_most_at_the_tyres_peak():
    r = model.simulate(model.compose(["scenario=acceleration", "surface=dry_dirt", "driver.traction_control=true"]))
    c = r.raw.config
    ts = r.timeseries
    wheel = ts["motor_speed_rpm"].to_numpy() * (2 * math.pi / 60) / c.driveline.gear_ratio * c.vehicle.tire_radius_m
    v = ts["velocity_kmh"].to_numpy() / 3.6
    slip = (wheel - v) / pd.Series(abs(v)).clip(lower=c.tyre.slip_speed_min_mps).to_numpy()
    assert slip.max() <= tyre.params(c).slip_peak * (1 + 1e-6)
    assert slip.max() > 0.9 * tyre.params(c).slip_peak  # it does hold it there at the launch


def test_a_drive_scenario_adds_no_event_columns():
    s = model.simulate(model.compose(["sim.duration_s=20"])).summary
    assert not [k for k in s if k.startswith(("time_to_", "climbable", "pack_lasts", "top_speed_reached"))]


@pytest.mark.parametrize(
    "overrides, expected",
    [
        (["scenario=acceleration", "scenario.event_distances_m=[]"], "scenario.event_distances_m=[]: expected"),
        (["scenario=acceleration", "scenario.event_distances_m=[30,-5]"], "expected finite distances > 0"),
        (["scenario.event_distances_m=[30]"], "timed by events acceleration and hill_climb only"),
        (["scenario.event=drag_race"], "scenario.event='drag_race': expected one of"),
    ],
)
def test_an_event_without_its_distances_or_with_a_wrong_name_is_refused(overrides, expected):
    with pytest.raises(model.ConfigError, match=expected.replace("[", r"\[").replace("]", r"\]")):
        model.to_config(model.compose(overrides))


def test_the_endurance_lap_repeats_its_hills_and_says_whether_the_pack_lasts():
    from model import cycle

    c = config("scenario=endurance_lap_4h")
    x, y = cycle.grade_table(c.cycle)
    assert x[-1] > 20 * 2950.0 and y.max() == pytest.approx(math.radians(4.57392))
    s = model.simulate(model.compose(["scenario=endurance_lap_4h", "sim.duration_s=600"])).summary
    assert s["pack_lasts"] is True


def test_the_objective_is_the_summary_figure_negated_to_maximise():
    from model.analytics import objective_value

    summary = {"energy_kwh": 0.12, "time_to_45_72m_s": 5.5, "cutoff": "", "pack_lasts": True}
    assert objective_value(summary, "time_to_45_72m_s", "minimize") == 5.5
    assert objective_value(summary, "energy_kwh", "maximize") == -0.12


@pytest.mark.parametrize(
    "key, expected", [("energy_kw", "did you mean energy_kwh?"), ("cutoff", "not a numeric figure")]
)
def test_an_objective_that_is_not_a_numeric_figure_is_refused_naming_it(key, expected):
    from model.analytics import objective_value

    with pytest.raises(model.ConfigError, match=f"objective.key='{key}'.*{expected}"):
        objective_value({"energy_kwh": 0.12, "cutoff": ""}, key, "minimize")


def test_a_run_stopped_at_a_distance_is_the_full_run_up_to_the_first_step_that_reaches_it():
    from model.timeloop import run

    c = config("scenario=hill_climb", "surface=dry_dirt", "driver.traction_control=true")
    full, stopped = run(c), run(c, stop_distance_m=30.0)
    d = stopped.signals["distance_m"]
    assert stopped.cutoff == "stop_distance" and d[-1] >= 30.0 > d[-2]
    for name, values in stopped.signals.items():
        np.testing.assert_array_equal(values, full.signals[name][: values.size], err_msg=name)


@pytest.mark.parametrize("grade", [0.0, 14.0, 20.0, 40.0])
def test_climbs_answers_as_the_whole_run_up_the_slope_does(grade):
    from model.timeloop import run

    c = config("scenario=hill_climb", "surface=loose_gravel", "driver.traction_control=true")
    trial = config(
        "scenario=hill_climb", "surface=loose_gravel", "driver.traction_control=true", f"cycle.grade_deg={grade}"
    )
    assert events.climbs(c, grade) == (run(trial).signals["distance_m"][-1] >= c.scenario.event_distances_m[0])
