"""The group fit (pipelines/measurement/groups.py) on a synthetic module test of known group differences."""

import os
import pathlib
import textwrap

import numpy as np
import pytest

from model.replay import replay
from pipelines.measurement import groups, validation
from tests.helpers import ROOT

CONF = os.path.join(ROOT, "conf")
CAPACITY = [0.97, 1.0, 1.02, 0.95, 1.0, 0.99]
RESISTANCE = [1.2, 1.0, 0.9, 1.3, 1.0, 1.1]
SOC = [0.90, 0.95, 0.95, 0.92, 0.95, 0.94]


def _synthetic_test(tmp, noise_v: float = 0.0, seed: int = 0, resistance=RESISTANCE):
    """A 6S2P module of the fitted cell with known groups, at 19.5 A for 4000 s after a rest, as a Bitrode file;
    noise_v: the rms of white noise on each group's voltage under load (the rest, which sets the SOC, is clean);
    resistance: each group's resistance scale."""
    import dataclasses

    v = validation.load(os.path.join(CONF, "validation", "module_0_3c.yaml"))
    b = validation.battery_config(v, None, CONF)
    b = dataclasses.replace(
        b,
        soc_initial=0.0,
        spread=dataclasses.replace(
            b.spread, group_capacity_scale=CAPACITY, group_resistance_scale=resistance, group_soc_offset=SOC
        ),
        thermal=dataclasses.replace(b.thermal, initial_temperature_k=296.0, coolant_temperature_k=296.0),
    )
    t = np.arange(0.0, 4010.0, 10.0)
    current = np.where(t > 20.0, 19.5, 0.0)
    r = replay(b, t, current)
    noise = np.random.default_rng(seed).standard_normal(r.group_voltage_v.shape) * noise_v * (current > 0)[:, None]
    group_v = r.group_voltage_v + noise
    header = (
        "Total Time,Step,Current,Voltage,Cell Voltage A1,Cell Voltage A2,Cell Voltage A3,Cell Voltage A4,"
        "Cell Voltage A5,Cell Voltage A6,Temperature A1,Temperature A2,Temperature A3,Mode\n"
    )
    rows = [
        f"{t[k] + 1:.1f},{1 if current[k] == 0 else 2},{-current[k]:.2f},{r.pack_voltage_v[k]:.6f},"
        + ",".join(f"{g:.6f}" for g in group_v[k])
        + f",{r.temperature_k[k] - 273.15:.3f}" * 3
        + f",{'REST' if current[k] == 0 else 'DCHG'}\n"
        for k in range(t.size)
    ]
    data = tmp / "module.csv"
    data.write_text("meta\n" * 17 + header + "".join(rows))
    settings = tmp / "synthetic.yaml"
    settings.write_text(
        textwrap.dedent(f"""\
        name: synthetic
        description: a synthetic 6S2P module test
        data: {{path: {data}, format: bitrode_module}}
        cell: nissan_leaf_2013
        thermal: nissan_leaf_2013
        arrangement: {{modules_in_series: 3, cells_in_series: 2, cells_in_parallel: 2}}
        groups: synthetic
        fits_groups: true
        cutoff_v: 3.0
        rest_min_s: 15.0
        overrun_s: 0.0
        """)
    )
    return validation.load(str(settings))


@pytest.fixture(scope="module")
def synthetic(tmp_path_factory):
    return _synthetic_test(tmp_path_factory.mktemp("groups"))


@pytest.fixture(scope="module")
def fitted(synthetic):
    return groups.fit(synthetic, CONF)


def test_each_groups_capacity_and_resistance_are_recovered_within_two_percent(fitted):
    assert fitted["group_capacity_scale"] == pytest.approx(CAPACITY, rel=0.02)
    assert fitted["group_resistance_scale"] == pytest.approx(RESISTANCE, rel=0.02)


def test_each_groups_initial_soc_is_read_from_its_rested_voltage(fitted):
    assert fitted["group_soc_offset"] == pytest.approx(list(np.array(SOC) - np.mean(SOC)), abs=2e-3)


def test_a_resistance_prior_pulls_each_scale_toward_the_hppc_cells_and_not_past_it(synthetic, fitted):
    import dataclasses

    held = groups.fit(dataclasses.replace(synthetic, resistance_prior_mv=20.0), CONF)
    free = np.log(fitted["group_resistance_scale"])
    pulled = np.log(held["group_resistance_scale"])
    moved = np.abs(free) > 0.05
    assert np.all(np.abs(pulled[moved]) < np.abs(free[moved]))
    assert np.all(np.sign(pulled[moved]) == np.sign(free[moved]))


def test_with_the_cell_as_capacity_reference_the_scales_keep_their_ratios_and_the_cells_mean(synthetic):
    import dataclasses

    r = groups.fit(dataclasses.replace(synthetic, capacity_reference="cell"), CONF)
    assert np.mean(r["group_capacity_scale"]) == pytest.approx(1.0, abs=1e-12)
    assert r["group_capacity_scale"] == pytest.approx(list(np.array(CAPACITY) / np.mean(CAPACITY)), rel=0.02)
    assert r["test_capacity_level"] == pytest.approx(np.mean(CAPACITY), rel=0.02)
    assert r["group_resistance_scale"] == pytest.approx(RESISTANCE, rel=0.02)


def test_a_capacity_reference_other_than_test_or_cell_is_refused_naming_the_key(synthetic, tmp_path):
    from model.schema import ConfigError

    path = tmp_path / "bad.yaml"
    good = pathlib.Path(synthetic.data.path).with_name("synthetic.yaml").read_text()
    path.write_text(good + "capacity_reference: day\n")
    with pytest.raises(ConfigError, match="capacity_reference"):
        validation.load(str(path))


def test_a_group_resistance_other_than_per_group_or_common_is_refused_naming_the_key(synthetic, tmp_path):
    from model.schema import ConfigError

    path = tmp_path / "bad.yaml"
    good = pathlib.Path(synthetic.data.path).with_name("synthetic.yaml").read_text()
    path.write_text(good + "group_resistance: each\n")
    with pytest.raises(ConfigError, match="group_resistance='each'.*per_group"):
        validation.load(str(path))


COMMON_RESISTANCE = 1.15


@pytest.fixture(scope="module")
def common_fit(tmp_path_factory):
    """The common-resistance fit of a synthetic test whose groups share one resistance scale."""
    import dataclasses

    test = _synthetic_test(tmp_path_factory.mktemp("common"), resistance=[COMMON_RESISTANCE] * len(CAPACITY))
    return groups.fit(dataclasses.replace(test, group_resistance="common"), CONF)


def test_a_common_resistance_fit_gives_every_group_the_same_scale_and_recovers_it(common_fit):
    assert common_fit["group_resistance_scale"] == pytest.approx([COMMON_RESISTANCE] * len(CAPACITY), rel=0.01)
    assert len(set(common_fit["group_resistance_scale"])) == 1


def test_a_common_resistance_fit_still_recovers_each_groups_capacity(common_fit):
    assert common_fit["group_capacity_scale"] == pytest.approx(CAPACITY, rel=0.01)


def test_a_common_resistance_fit_is_recorded_in_the_groups_file(common_fit):
    import yaml

    text = groups.groups_yaml(common_fit, "conf/validation/synthetic.yaml")
    assert "group_resistance: common" in text
    assert yaml.safe_load(text)["group_resistance_scale"] == pytest.approx(common_fit["group_resistance_scale"])


@pytest.fixture(scope="module")
def noisy_fits(tmp_path_factory):
    """The group fit of one synthetic test with white noise of 2 mV and of the same draw at 4 mV."""
    return [
        groups.fit(_synthetic_test(tmp_path_factory.mktemp(f"noisy{k}"), noise_v=k * 1e-3, seed=7), CONF)
        for k in (2, 4)
    ]


def test_each_scale_lies_within_twice_its_95_percent_interval_of_the_truth_under_white_noise(noisy_fits):
    r = noisy_fits[0]
    for key, truth in (("group_capacity_scale", CAPACITY), ("group_resistance_scale", RESISTANCE)):
        error = np.abs(np.array(r[key]) - truth)
        ci = np.array(r[f"{key}_ci95"])
        assert np.all(ci > 0)
        assert np.all(error <= 2 * ci), (key, error, ci)


def test_the_intervals_grow_in_proportion_to_the_noise(noisy_fits):
    low, high = noisy_fits
    for key in ("group_capacity_scale_ci95", "group_resistance_scale_ci95"):
        assert np.array(high[key]) / np.array(low[key]) == pytest.approx(2.0, rel=0.05)


def test_the_groups_file_records_the_tests_own_capacity_level_beside_the_scales(synthetic, tmp_path):
    import dataclasses

    import yaml

    r = groups.fit(dataclasses.replace(synthetic, capacity_reference="cell"), CONF)
    written = yaml.safe_load(groups.groups_yaml(r, "conf/validation/synthetic.yaml"))
    assert written["test_capacity_level"] == pytest.approx(np.mean(CAPACITY), rel=0.02)
    assert np.mean(written["group_capacity_scale"]) == pytest.approx(1.0, abs=1e-6)
