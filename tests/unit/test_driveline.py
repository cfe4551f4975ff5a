import math

import pytest

import model
from model import ConfigError, driveline, to_config
from tests.helpers import cfg

RADIUS_M = 0.30  # vehicle.tire_radius_m of conf/vehicle/ebaja_atv.yaml


@pytest.fixture(scope="module")
def dl():
    return driveline.params(to_config(cfg()).driveline)


def test_the_default_driveline_is_table_3s_gear():
    c = to_config(cfg()).driveline
    assert (c.gear_ratio, c.gear_efficiency, c.torque_time_constant_s) == (8.0, 0.95, 0.02)


def test_peak_tractive_force_follows_eq_2a(dl):
    # 79.22 * 8 * 0.95 / 0.30 = 2006.906 N; the paper prints 2006.2 N.
    assert driveline.tractive_force(79.22, dl, RADIUS_M) == pytest.approx(2006.906, abs=1e-3)


def test_tractive_force_in_regeneration_carries_the_gear_loss_the_other_way(dl):
    # the wheel must supply tau*G/(r*eta) for the motor to receive tau
    assert driveline.tractive_force(-10.0, dl, RADIUS_M) == pytest.approx(-10.0 * 8.0 / (0.3 * 0.95))
    f = driveline.tractive_force(-10.0, dl, RADIUS_M)
    assert driveline.motor_torque_for_force(f, dl, RADIUS_M) == pytest.approx(-10.0)


def test_the_motor_turns_g_r_times_the_wheel(dl):
    # Eq. (6): 10 m/s on a 0.30 m wheel is 33.3 rad/s at the wheel, 8 times that at the shaft
    assert driveline.motor_speed(10.0, dl, RADIUS_M) == pytest.approx(10.0 / 0.30 * 8.0)


def test_the_lag_factors_are_the_exponential_and_its_exact_mean_over_the_step(dl):
    dt = 0.05
    lag, lag_mean = driveline.lag_factors(dt, dl)
    assert lag == pytest.approx(math.exp(-dt / 0.02))
    # the mean of exp(-t/tau) over [0, dt]: (tau / dt) (1 - exp(-dt/tau))
    assert lag_mean == pytest.approx(0.02 / dt * (1.0 - math.exp(-dt / 0.02)))


def test_no_lag_applies_the_command_at_once():
    dl = driveline.params(to_config(cfg("driveline.torque_time_constant_s=0")).driveline)
    assert driveline.lag_factors(0.1, dl) == (0.0, 0.0)


def test_a_gear_efficiency_above_one_is_refused_naming_the_key():
    with pytest.raises(ConfigError, match=r"driveline.gear_efficiency=1.5: expected a value <= 1"):
        to_config(cfg("driveline.gear_efficiency=1.5"))


@pytest.mark.parametrize(
    ("override", "expected"),
    [
        ("motor.gear_ratio=9", "expected driveline.gear_ratio=9"),
        ("motor.torque_time_constant_s=0.01", "expected driveline.torque_time_constant_s=0.01"),
        ("vehicle.transmission_efficiency=0.9", "expected driveline.gear_efficiency=0.9"),
        ("+motor.gear_ratio=9", "expected driveline.gear_ratio=9"),
    ],
)
def test_an_override_of_a_moved_key_names_its_key_now(override, expected):
    with pytest.raises(ConfigError, match="the driveline block") as err:
        model.compose([override])
    assert str(err.value).startswith(f"override {override}: ") and str(err.value).endswith(expected)


def test_a_plain_config_with_a_moved_key_names_its_key_now():
    from omegaconf import OmegaConf

    data = OmegaConf.to_container(model.compose([]))
    data["motor"]["gear_ratio"] = 9.0
    with pytest.raises(ConfigError, match=r"^motor.gear_ratio=9.0: .* expected driveline.gear_ratio=9.0$"):
        to_config(data)


def test_a_group_file_that_sets_a_moved_key_is_named_with_its_key_now(conf):
    losses = conf / "motor" / "pmsm_8p4kw_losses.yaml"
    losses.write_text(losses.read_text() + "gear_ratio: 8.5\n")
    with pytest.raises(
        ConfigError, match=r"pmsm_8p4kw_losses.yaml: motor.gear_ratio: .* expected driveline.gear_ratio"
    ):
        model.compose(["motor=pmsm_8p4kw_losses"], config_dir=str(conf))
