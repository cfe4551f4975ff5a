"""The torque a wheel sub-step is brought down to: the largest the drive's limit and traction control allow."""

import math

import pytest

import model
from model import driveline, driver, motor, timeloop, tyre, vehicle

STEP_S = 0.005  # a sub-step near the tyre's peak (conf/tyre/magic_formula.yaml near_peak_step_s)
NO_HINT = -1.0


def setup(grade_deg, *overrides):
    c = model.to_config(
        model.compose(["tyre=magic_formula", "motor=pmsm_8p4kw_map", "driver.traction_control=true", *overrides])
    )
    vp = vehicle.params(c.vehicle, c.surface, c.battery)
    grade = math.radians(grade_deg)
    forces = (vehicle.grade_force(grade, vp), vehicle.rolling_force(grade, vp), grade)
    return forces, (vp, driveline.params(c.driveline), motor.params(c.motor), driver.params(c.driver), tyre.params(c))


def margin(torque, speed, wheel, forces, p):
    """_margin of the contact at this torque, with slip weighed by the torque limit at rest."""
    f_grade, f_roll, grade = forces
    r = timeloop._contact(torque, 1e9, speed, wheel, 0.0, f_grade, f_roll, grade, STEP_S, *p)
    scale = motor.torque_limit_motoring(0.0, p[2]) / p[4].slip_peak
    return timeloop._margin(torque, r[1], r[3], scale, *p)


# (grade deg, speed m/s, the driven wheels' slip): held at rest on a slope too steep, the wheel spinning at
# the peak slip; pulling away on it; rolling past the motor's base speed on the flat, where the limit falls
# with the speed the torque brings
STATES = [(25.0, 0.0, 0.186), (15.0, 0.5, 0.3), (0.0, 12.0, 0.0)]


@pytest.mark.parametrize("hint", [NO_HINT, 20.0, 79.0])
@pytest.mark.parametrize("state", STATES, ids=["stalled", "pulling_away", "past_base_speed"])
def test_the_torque_kept_is_allowed_and_one_bisection_width_more_is_not(state, hint):
    grade_deg, speed, slip = state
    forces, p = setup(grade_deg, "surface=dry_dirt")
    wheel = (speed + slip * max(speed, p[4].slip_speed_min_mps)) / p[0].wheel_radius_m
    f_grade, f_roll, grade = forces
    asked = motor.torque_limit_motoring(wheel * p[1].gear_ratio, p[2])
    r, _free, _gripping = timeloop._wheel_substep(
        asked, 1e9, speed, wheel, 0.0, f_grade, f_roll, grade, STEP_S, *p, hint
    )
    kept = r[5]
    assert 0.0 < kept < asked
    assert margin(kept, speed, wheel, forces, p) >= 0.0
    assert margin(kept + math.ldexp(asked, -timeloop._LIMIT_HALVINGS), speed, wheel, forces, p) < 0.0


def test_a_torque_the_limits_allow_is_kept_as_asked():
    forces, p = setup(0.0, "surface=dry_asphalt")
    f_grade, f_roll, grade = forces
    r, _free, gripping = timeloop._wheel_substep(5.0, 1e9, 10.0, 31.0, 0.0, f_grade, f_roll, grade, STEP_S, *p, NO_HINT)
    assert r[5] == 5.0 and not gripping
