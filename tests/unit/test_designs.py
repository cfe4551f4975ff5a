"""Sampled studies (lhs, sobol, halton, sensitivity) and the fixed block: their points, ids and refusals."""

import os
import shutil
import textwrap

import pytest
from omegaconf import OmegaConf

from pipelines.core import paths
from pipelines.planning import plan
from pipelines.studies import designs
from tests.helpers import ROOT, refused, write_study
from tests.helpers import load_studies as load

BOUNDS = """
    bounds:
      vehicle.mass_kg: [240, 300]
      vehicle.drag_coefficient: [0.5, 0.9]
"""


@pytest.mark.parametrize("mode", designs.DESIGN_MODES)
def test_the_same_seed_and_n_give_the_same_ids_and_values_on_every_load(conf, mode):
    write_study(conf, "s", f"mode: {mode}\nn: 8\nseed: 3\n" + textwrap.dedent(BOUNDS))
    first, configs_first = load(conf)
    second, configs_second = load(conf)
    assert [(p.id, p.values) for p in first["s"].points] == [(p.id, p.values) for p in second["s"].points]
    assert {n: c.objects() for n, c in configs_first.items()} == {n: c.objects() for n, c in configs_second.items()}


def test_another_seed_places_other_points(conf):
    write_study(conf, "a", "mode: lhs\nn: 8\nseed: 1\n" + textwrap.dedent(BOUNDS))
    write_study(conf, "b", "mode: lhs\nn: 8\nseed: 2\n" + textwrap.dedent(BOUNDS))
    s, _ = load(conf)
    assert [p.values for p in s["a"].points] != [p.values for p in s["b"].points]


def test_sampled_point_ids_are_the_zero_padded_index_in_the_design(conf):
    write_study(conf, "s", "mode: halton\nn: 12\nseed: 0\n" + textwrap.dedent(BOUNDS))
    s, _ = load(conf)
    assert [p.id for p in s["s"].points] == [f"i={i:04d}" for i in range(12)]


@pytest.mark.parametrize(
    "head",
    [
        "mode: lhs\nn: 64\nseed: 5\n",
        "mode: sobol\nn: 64\nseed: 5\n",
        "mode: halton\nn: 64\nseed: 5\n",
        "sensitivity: {method: sobol, n: 8, seed: 5, outputs: [energy_kwh]}\n",
        "sensitivity: {method: morris, n: 8, seed: 5, outputs: [energy_kwh]}\n",
    ],
)
def test_sampled_values_lie_within_their_bounds_and_spread_over_them(conf, head):
    write_study(conf, "s", head + textwrap.dedent(BOUNDS))
    s, _ = load(conf)
    for key, (low, high) in {"vehicle.mass_kg": (240, 300), "vehicle.drag_coefficient": (0.5, 0.9)}.items():
        values = s["s"].axes[key]
        assert all(isinstance(v, float) and low <= v <= high for v in values), (key, values)
        assert max(values) - min(values) > 0.5 * (high - low)


def test_latin_hypercube_puts_one_point_in_each_stratum_of_each_axis(conf):
    write_study(conf, "s", "mode: lhs\nn: 10\nseed: 9\n" + textwrap.dedent(BOUNDS))
    s, _ = load(conf)
    strata = sorted(int((v - 240) / 6) for v in s["s"].axes["vehicle.mass_kg"])
    assert strata == list(range(10))


def test_sampled_values_are_rounded_to_six_digits_of_the_axis_width(conf):
    write_study(conf, "s", "mode: sobol\nn: 16\nseed: 2\n" + textwrap.dedent(BOUNDS))
    s, _ = load(conf)
    assert all(round(v, 4) == v for v in s["s"].axes["vehicle.mass_kg"])  # width 60: 1e-4 kg
    assert all(round(v, 6) == v for v in s["s"].axes["vehicle.drag_coefficient"])  # width 0.4: 1e-6


def test_an_integer_axis_samples_whole_numbers_over_its_whole_range(conf):
    write_study(
        conf,
        "s",
        """
        mode: lhs
        n: 30
        seed: 4
        integer: [battery.modules_in_series]
        bounds:
          battery.modules_in_series: [4, 6]
          vehicle.mass_kg: [240, 300]
    """,
    )
    s, configs = load(conf)
    values = s["s"].axes["battery.modules_in_series"]
    assert all(type(v) is int for v in values) and sorted(set(values)) == [4, 5, 6]
    first = s["s"].points[0]
    resolved = OmegaConf.create(configs["s"][first.id])
    assert resolved.battery.modules_in_series == first.values["battery.modules_in_series"]


def test_the_sampled_values_are_the_axis_columns_of_the_summary_table(conf):
    write_study(conf, "s", "mode: lhs\nn: 4\nseed: 1\n" + textwrap.dedent(BOUNDS))
    s, configs = load(conf)
    study = s["s"]
    axes = {pt.id: dict(pt.values) for pt in study.points}  # what plan.Plan.axes gives aggregate.py
    assert list(axes) == ["i=0000", "i=0001", "i=0002", "i=0003"]
    assert list(axes["i=0002"]) == ["vehicle.mass_kg", "vehicle.drag_coefficient"]
    resolved = OmegaConf.create(configs["s"]["i=0002"])
    assert resolved.vehicle.mass_kg == axes["i=0002"]["vehicle.mass_kg"]
    assert resolved.vehicle.drag_coefficient == axes["i=0002"]["vehicle.drag_coefficient"]


def test_a_sensitivity_study_runs_the_points_salib_places(conf):
    write_study(
        conf, "sob", "sensitivity: {method: sobol, n: 4, seed: 1, outputs: [energy_kwh]}\n" + textwrap.dedent(BOUNDS)
    )
    write_study(
        conf, "mor", "sensitivity: {method: morris, n: 3, seed: 1, outputs: [energy_kwh]}\n" + textwrap.dedent(BOUNDS)
    )
    s, _ = load(conf)
    assert s["sob"].mode == "sensitivity" and len(s["sob"].points) == 4 * (2 + 2)  # N (D + 2)
    assert len(s["mor"].points) == 3 * (2 + 1)  # N trajectories of D + 1
    # Saltelli's rows per base sample: A, then A with column i from B, then B.
    a, ab0, ab1, b = (s["sob"].points[i].values for i in range(4))
    assert (
        ab0["vehicle.mass_kg"] == b["vehicle.mass_kg"]
        and ab0["vehicle.drag_coefficient"] == a["vehicle.drag_coefficient"]
    )
    assert ab1["vehicle.drag_coefficient"] == b["vehicle.drag_coefficient"]


def test_the_fixed_block_applies_to_every_point_and_stays_out_of_the_ids(conf):
    write_study(
        conf,
        "grid",
        """
        axes:
          vehicle.mass_kg: 250, 290
        fixed:
          driveline.gear_ratio: 9.0
          motor: pmsm_8p4kw_losses
    """,
    )
    write_study(
        conf, "sampled", "mode: lhs\nn: 3\nseed: 1\nfixed:\n  sim.duration_s: 200.0\n" + textwrap.dedent(BOUNDS)
    )
    s, configs = load(conf)
    assert [p.id for p in s["grid"].points] == ["vehicle.mass_kg=250", "vehicle.mass_kg=290"]
    assert all("driveline.gear_ratio" not in p.values for p in s["grid"].points)
    for text in configs["grid"].values():
        resolved = OmegaConf.create(text)
        assert (resolved.driveline.gear_ratio, resolved.motor.loss_model) == (9.0, "rated_point")
    assert [OmegaConf.create(t).sim.duration_s for t in configs["sampled"].values()] == [200.0] * 3
    assert [p.id for p in s["sampled"].points] == ["i=0000", "i=0001", "i=0002"]


@pytest.mark.parametrize(
    "text, expected",
    [
        ("mode: lhs\nn: 8\nseed: 1\n", "bounds is missing; expected a value: config key -> [low, high]"),
        (
            "mode: lhs\nn: 8\nseed: 1\nbounds:\n  vehicle.mass_kg: [300, 240]\n",
            "bounds.vehicle.mass_kg=[300, 240]: expected low < high",
        ),
        ("mode: lhs\nn: 8\nseed: 1\nbounds:\n  vehicle.mass_kg: [240, 240]\n", "expected low < high"),
        (
            "mode: lhs\nn: 8\nseed: 1\nbounds:\n  vehicle.mass_kg: [240]\n",
            "bounds.vehicle.mass_kg=[240]; expected [low, high]",
        ),
        ("mode: lhs\nn: 1\nseed: 1\nbounds:\n  vehicle.mass_kg: [240, 300]\n", "n=1: expected a value >= 2"),
        (
            "mode: lhs\nn: 4.5\nseed: 1\nbounds:\n  vehicle.mass_kg: [240, 300]\n",
            "n=4.5: Value '4.5' of type 'float' could not be converted to Integer",
        ),
        ("mode: lhs\nseed: 1\nbounds:\n  vehicle.mass_kg: [240, 300]\n", "n is missing"),
        ("mode: lhs\nn: 8\nbounds:\n  vehicle.mass_kg: [240, 300]\n", "seed is missing"),
        (
            "mode: sobol\nn: 12\nseed: 1\nbounds:\n  vehicle.mass_kg: [240, 300]\n",
            "n=12: a Sobol' sequence is balanced only in powers of two; expected e.g. 8 or 16",
        ),
        (
            "mode: random\nn: 8\nseed: 1\nbounds:\n  vehicle.mass_kg: [240, 300]\n",
            "mode='random': expected one of ['product', 'zip', 'lhs', 'sobol', 'halton', 'sensitivity']",
        ),
        (
            "mode: lhs\nn: 8\nseed: 1\nbounds:\n  vehicle.mass_kg: [light, heavy]\n",
            "bounds.vehicle.mass_kg: low='light'; expected a number",
        ),
        ("mode: lhs\nn: 8\nseed: 1\nbounds:\n  motor: [1, 2]\n", "bounds.motor: motor is a config group"),
        ("mode: lhs\nn: 8\nseed: 1\nbounds:\n  battery.cutoff_action: [0, 1]\n", "battery.cutoff_action"),
        ("mode: lhs\nn: 8\nseed: 1\nbounds:\n  vehicle.mass: [240, 300]\n", "bounds.vehicle.mass: not a config key"),
        (
            "mode: lhs\nn: 8\nseed: 1\nbounds:\n  vehicle.mass_kg: [240, 300]\naxes:\n  driveline.gear_ratio: 6, 8\n",
            "axes: mode lhs samples its axes from bounds",
        ),
        (
            "axes:\n  vehicle.mass_kg: 240, 300\nbounds:\n  vehicle.mass_kg: [240, 300]\n",
            "bounds: mode product is a grid of its axes' values",
        ),
        ("mode: zip\naxes:\n  vehicle.mass_kg: 240, 300\nn: 4\n", "n: mode zip is a grid of its axes' values"),
        (
            "mode: lhs\nn: 8\nseed: 1\ninteger: [vehicle.mass_kg]\nbounds:\n  vehicle.mass_kg: [240.5, 300]\n",
            "an integer axis needs whole-number bounds",
        ),
        (
            "mode: lhs\nn: 8\nseed: 1\ninteger: [driveline.gear_ratio]\nbounds:\n  vehicle.mass_kg: [240, 300]\n",
            "integer=['driveline.gear_ratio']; expected a list of keys of bounds",
        ),
        ("mode: lhs\nn: 20000\nseed: 1\nbounds:\n  vehicle.mass_kg: [240, 300]\n", "20000 points; expected at most"),
        (
            "sensitivity: {method: fast, n: 8, seed: 1, outputs: [energy_kwh]}"
            "\nbounds:\n  vehicle.mass_kg: [240, 300]\n",
            "sensitivity.method='fast': expected one of ['sobol', 'morris']",
        ),
        (
            "sensitivity: {method: sobol, n: 8, seed: 0, outputs: [energy_kwh]}"
            "\nbounds:\n  vehicle.mass_kg: [240, 300]\n",
            "sensitivity.seed=0: expected a value >= 1 (SALib takes a seed of 0 as no seed",
        ),
        (
            "sensitivity: {method: sobol, n: 6, seed: 1, outputs: [energy_kwh]}"
            "\nbounds:\n  vehicle.mass_kg: [240, 300]\n",
            "sensitivity.n=6: a Sobol' sequence is balanced only in powers of two",
        ),
        (
            "sensitivity: {method: sobol, n: 8, seed: 1}\nbounds:\n  vehicle.mass_kg: [240, 300]\n",
            "sensitivity.outputs is missing; expected a value: columns of results/<study>/summary.parquet",
        ),
        (
            "sensitivity: {method: sobol, n: 8, seed: 1, outputs: [energy_kwh], levels: 4}\n"
            "bounds:\n  vehicle.mass_kg: [240, 300]\n",
            "sensitivity.levels: method sobol (Sobol' indices) places N x (axes + 2) points by Saltelli's scheme; "
            "levels is a key of method morris",
        ),
        (
            "sensitivity: {method: sobol, n: 8, seed: 1, outputs: [energy_kwh], resamples: 9}\n"
            "bounds:\n  vehicle.mass_kg: [240, 300]\n",
            "sensitivity.resamples: not a config key; expected one of ['sensitivity.method'",
        ),
        (
            "n: 8\nsensitivity: {method: sobol, n: 8, seed: 1, outputs: [energy_kwh]}\n"
            "bounds:\n  vehicle.mass_kg: [240, 300]\n",
            "n: mode sensitivity lets SALib place the points of its sensitivity block; n is a key of mode lhs, "
            "sobol, halton (did you mean sensitivity.n?)",
        ),
        (
            "mode: lhs\nn: 8\nseed: 1\nsensitivity: {method: sobol, n: 8, seed: 1, outputs: [energy_kwh]}\n"
            "bounds:\n  vehicle.mass_kg: [240, 300]\n",
            "sensitivity: mode lhs samples its axes from bounds, n points of a space-filling design; sensitivity "
            "is a key of mode sensitivity",
        ),
        (
            "mode: lhs\nn: 8\nseed: 1\nbounds:\n  vehicle.mass_kg: [240, 300]\nfixed:\n  vehicle.mass_kg: 270\n",
            "fixed.vehicle.mass_kg: vehicle.mass_kg is also an axis of the study",
        ),
        (
            "axes:\n  driveline.gear_ratio: 6, 8\nfixed:\n  driveline.gear_ratio: 7\n",
            "fixed.driveline.gear_ratio: driveline.gear_ratio is also an axis",
        ),
        ("axes: {}\nfixed:\n  vehicle.mass: 270\n", "fixed.vehicle.mass: not a config key"),
        ("axes: {}\nfixed:\n  driveline.gear_ratio: six\n", "fixed.driveline.gear_ratio='six': wrong type"),
        (
            "axes: {}\nfixed:\n  vehicle.mass_kg: -5\n",
            "(fixed.vehicle.mass_kg): vehicle.mass_kg=-5.0: expected a value > 0",
        ),
        ("axes: {}\nfixed:\n  motor: nope\n", "fixed.motor='nope': no file conf/motor/nope.yaml"),
        ("axes: {}\nfixed:\n  vehicle.mass_kg: [240, 300]\n", "fixed.vehicle.mass_kg=[240, 300]: expected one scalar"),
        (
            "axes: {}\nfixed:\n  scenario.name: '${now:%S}'\n",
            "fixed.scenario.name: value '${now:%S}' is an interpolation",
        ),
        ("axes: {}\nfixed:\n  scenario: endurance_4h\n", "fixed.scenario: the scenario is the study's own key"),
        ("axes: {}\nfixed: 3\n", "fixed=3: Cannot assign int to Dict[str, Any]"),
        ("axes: {}\nin_report: maybe\n", "in_report='maybe': Value 'maybe' is not a valid bool"),
    ],
)
def test_a_bad_sampled_or_fixed_study_is_refused_naming_the_file_and_key(conf, text, expected):
    message = refused(conf, text)
    assert expected in message, message


def test_a_float_sampled_into_an_integer_key_is_refused_as_the_wrong_type(conf):
    message = refused(conf, "mode: lhs\nn: 4\nseed: 1\nbounds:\n  battery.modules_in_series: [4, 6]\n")
    assert "bounds.battery.modules_in_series=" in message and "wrong type" in message, message


def test_a_study_out_of_the_report_is_planned_but_not_reported(conf):
    for name in ("reference", "gear_ratio", "vehicle_mass", "battery_config"):  # the report's own studies
        shutil.copy(os.path.join(ROOT, "conf", "study", f"{name}.yaml"), conf / "study" / f"{name}.yaml")
    from pipelines.repro.check import write_baseline_studies

    # its baseline_studies must be study files (Plan.load checks)
    write_baseline_studies(str(conf), ["reference", "gear_ratio", "vehicle_mass", "battery_config"])
    write_study(
        conf,
        "extra",
        "in_report: false\nsensitivity: {method: morris, n: 2, seed: 1, outputs: [energy_kwh]}\n"
        + textwrap.dedent(BOUNDS),
    )
    p = plan.Plan.load(str(conf))
    assert "extra" in p.studies and "extra" not in p.reported
    assert p.sensitivity_studies() == ["extra"] and p.sensitivity_studies(reported_only=True) == []


def test_the_study_figure_of_a_sampled_study_draws_one_cloud_of_points(tmp_path):
    import numpy as np
    import pandas as pd

    from pipelines.reporting import figures
    from pipelines.schemas.settings import load_report

    rng = np.random.default_rng(0)
    df = pd.DataFrame(
        {"vehicle.mass_kg": rng.uniform(240, 300, 40), "vehicle.drag_coefficient": rng.uniform(0.5, 0.9, 40)}
    )
    df["energy_kwh"] = df["vehicle.mass_kg"] / 1000 + df["vehicle.drag_coefficient"] / 10
    report_conf = load_report(os.path.join(ROOT, "conf", "report.yaml"))
    path = str(tmp_path / "study_s.png")
    figures.study_figure(
        df,
        list(df.columns[:2]),
        ["energy_kwh"],
        {},
        {},
        "s",
        "a sampled study",
        path,
        figures.Render.from_conf(report_conf),
        mode="lhs",
    )
    data = pd.read_csv(paths.figure_data_path(path))
    assert set(data["series"]) == {"ours"} and len(data) == 40
    assert list(data["x"]) == sorted(data["x"])


def test_a_designs_sample_is_kept_and_read_back_to_the_bit(tmp_path, monkeypatch):
    monkeypatch.setenv("EBAJA_DESIGN_CACHE", str(tmp_path))
    design = designs.Design(
        mode="sensitivity",
        n=8,
        seed=3,
        method="sobol",
        bounds=(designs.Bound("vehicle.mass_kg", 240.0, 300.0), designs.Bound("driveline.gear_ratio", 6.0, 10.0)),
    )
    first = designs.unit_sample(design)
    assert len(list(tmp_path.iterdir())) == 1
    again = designs.unit_sample(design)
    assert again.tobytes() == first.tobytes() == designs._sample(design).tobytes()
