"""The events converge in the step, inside the drive's limits (issue 20).

At the default sim.dt_s=0.1 every event figure agrees with the 10x finer
step within 0.5 %, and the peak pack current within 3 %; the shaft never
passes the motor's speed limit and the mechanical drive power never its
rating, at either step.
"""

import math

import pytest

import model

FINE = ["sim.dt_s=0.01", "sim.output_dt_s=0.01"]
CASES = {
    "acceleration_wet_asphalt_map_6_5": [
        "scenario=acceleration",
        "surface=wet_asphalt",
        "motor=pmsm_8p4kw_map",
        "driveline.gear_ratio=6.5",
    ],
    "acceleration_dry_dirt": ["scenario=acceleration", "surface=dry_dirt"],
    "acceleration_ice": ["scenario=acceleration", "surface=ice"],
    "hill_climb_dry_dirt": ["scenario=hill_climb", "surface=dry_dirt"],
    "hill_climb_wet_asphalt": ["scenario=hill_climb", "surface=wet_asphalt"],
    "acceleration_dry_dirt_traction_control": [
        "scenario=acceleration",
        "surface=dry_dirt",
        "driver.traction_control=true",
    ],
    "hill_climb_wet_asphalt_traction_control": [
        "scenario=hill_climb",
        "surface=wet_asphalt",
        "driver.traction_control=true",
    ],
    "hill_climb_wet_asphalt_map_6_5": [
        "scenario=hill_climb",
        "surface=wet_asphalt",
        "motor=pmsm_8p4kw_map",
        "driveline.gear_ratio=6.5",
    ],
}
EVENT_FIGURES = ("time_to_30_48m_s", "time_to_45_72m_s", "time_up_slope_s", "climbable_grade_deg")
_RUNS: dict = {}


def summary(name, fine):
    key = (name, fine)
    if key not in _RUNS:
        _RUNS[key] = model.simulate(model.compose(CASES[name] + (FINE if fine else []))).summary
    return _RUNS[key]


@pytest.mark.parametrize("name", sorted(CASES))
def test_each_event_figure_at_the_default_step_is_within_half_a_percent_of_the_10x_finer_step(name):
    coarse, fine = summary(name, False), summary(name, True)
    figures = [k for k in EVENT_FIGURES if k in coarse]
    assert figures
    for k in figures:
        assert math.isfinite(fine[k]), k
        assert coarse[k] == pytest.approx(fine[k], rel=0.005), k


@pytest.mark.parametrize("name", sorted(CASES))
def test_the_peak_pack_current_at_the_default_step_is_within_3_percent_of_the_10x_finer_step(name):
    assert summary(name, False)["pack_current_peak_a"] == pytest.approx(
        summary(name, True)["pack_current_peak_a"], rel=0.03
    )


@pytest.mark.parametrize("name", sorted(CASES))
@pytest.mark.parametrize("fine", [False, True])
def test_the_shaft_never_passes_the_speed_limit_and_the_drive_never_its_power_rating(name, fine):
    c = model.to_config(model.compose(CASES[name]))
    s = summary(name, fine)
    assert s["shaft_speed_peak_rpm"] <= c.motor.speed_max_rpm
    assert s["drive_power_peak_w"] <= c.motor.power_max_w * (1 + 1e-9)


def test_the_speed_limiter_holds_the_spinning_wheel_on_ice_below_its_limit_in_every_recorded_step():
    r = model.simulate(model.compose(CASES["acceleration_ice"]))
    rpm = r.timeseries["motor_speed_rpm"].to_numpy()
    limit = r.raw.config.motor.speed_max_rpm
    held = rpm[rpm > limit - r.raw.config.motor.speed_limit_band_rpm]
    assert held.size > 10  # the wheel does spin up into the limiter's band
    assert held.max() <= limit
    assert held.max() - held.min() < 0.5 * r.raw.config.motor.speed_limit_band_rpm  # held, not swinging
