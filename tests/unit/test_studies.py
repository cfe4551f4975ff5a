"""Studies as config: expansion of axes into points, their ids, and errors on bad study files."""

import os

import pytest
from omegaconf import OmegaConf

from pipelines.studies import study
from pipelines.studies.study import StudyError
from tests.helpers import ROOT, cfg, refused, write_study
from tests.helpers import load_studies as load


def test_product_mode_spans_the_grid_in_axis_order(conf):
    write_study(
        conf,
        "grid",
        """
        axes:
          driveline.gear_ratio: range(6, 8)
          vehicle.mass_kg: 240, 300
    """,
    )
    s, _ = load(conf)
    assert [p.id for p in s["grid"].points] == [
        "driveline.gear_ratio=6,vehicle.mass_kg=240",
        "driveline.gear_ratio=6,vehicle.mass_kg=300",
        "driveline.gear_ratio=7,vehicle.mass_kg=240",
        "driveline.gear_ratio=7,vehicle.mass_kg=300",
    ]


def test_zip_mode_pairs_values_side_by_side(conf):
    write_study(
        conf,
        "pairs",
        """
        mode: zip
        axes:
          driveline.gear_ratio: 6, 8
          vehicle.mass_kg: [240, 300]
    """,
    )
    s, _ = load(conf)
    assert [p.values for p in s["pairs"].points] == [
        {"driveline.gear_ratio": 6, "vehicle.mass_kg": 240},
        {"driveline.gear_ratio": 8, "vehicle.mass_kg": 300},
    ]


def test_zip_mode_accepts_distinct_pairs_that_repeat_one_axis_value(conf):
    write_study(
        conf,
        "pairs",
        """
        mode: zip
        axes:
          driveline.gear_ratio: 6, 6
          vehicle.mass_kg: 240, 300
    """,
    )
    s, _ = load(conf)
    assert [p.id for p in s["pairs"].points] == [
        "driveline.gear_ratio=6,vehicle.mass_kg=240",
        "driveline.gear_ratio=6,vehicle.mass_kg=300",
    ]


def test_zip_mode_refuses_a_repeated_pair(conf):
    message = refused(conf, "mode: zip\naxes:\n  driveline.gear_ratio: 6, 6\n  vehicle.mass_kg: 240, 240\n")
    assert "mode: zip: repeated pair(s) ['driveline.gear_ratio=6,vehicle.mass_kg=240']" in message, message


def test_point_ids_are_the_same_on_every_load(conf):
    write_study(
        conf,
        "grid",
        """
        axes:
          vehicle.mass_kg: choice(300, 240.5)
          motor: pmsm_8p4kw, pmsm_8p4kw_losses
    """,
    )
    first, configs_first = load(conf)
    second, configs_second = load(conf)
    assert [p.id for p in first["grid"].points] == [p.id for p in second["grid"].points]
    assert {n: c.objects() for n, c in configs_first.items()} == {n: c.objects() for n, c in configs_second.items()}


def test_int_and_float_values_keep_their_type(conf):
    write_study(
        conf,
        "types",
        """
        axes:
          driveline.gear_ratio: 6, 6.5, 7.0
    """,
    )
    s, _ = load(conf)
    values = [p.values["driveline.gear_ratio"] for p in s["types"].points]
    assert values == [6, 6.5, 7.0]
    assert [type(v) for v in values] == [int, float, float]
    assert [p.id for p in s["types"].points] == [
        "driveline.gear_ratio=6",
        "driveline.gear_ratio=6.5",
        "driveline.gear_ratio=7.0",
    ]


def test_a_quoted_value_in_a_sweep_is_its_text(conf):
    write_study(conf, "quoted", "axes:\n  motor: pmsm_8p4kw_losses, 'pmsm_8p4kw'\n")
    s, _ = load(conf)
    assert [p.values["motor"] for p in s["quoted"].points] == ["pmsm_8p4kw_losses", "pmsm_8p4kw"]


def test_a_study_without_axes_is_one_base_point(conf):
    write_study(conf, "ref", "scenario: reference\naxes: {}\n")
    s, _ = load(conf)
    assert [(p.id, p.values) for p in s["ref"].points] == [("base", {})]


def test_resolved_point_config_equals_hydras_own_composition(conf):
    write_study(
        conf,
        "gear",
        """
        scenario: endurance_4h
        axes:
          driveline.gear_ratio: 7
    """,
    )
    _, configs = load(conf)
    composed = cfg("scenario=endurance_4h", "driveline.gear_ratio=7")
    assert configs["gear"]["driveline.gear_ratio=7"] == OmegaConf.to_yaml(composed, resolve=True)


def test_a_group_axis_chooses_a_config_file(conf):
    write_study(conf, "motors", "axes:\n  motor: pmsm_8p4kw, pmsm_8p4kw_losses\n")
    _, configs = load(conf)
    loss_models = [OmegaConf.create(y).motor.loss_model for y in configs["motors"].values()]
    assert loss_models == ["constant", "rated_point"]


def test_a_nested_group_axis_is_written_with_dots(conf):
    write_study(conf, "cells", "axes:\n  battery.cell: simscape_default\n")
    s, configs = load(conf)
    assert [p.id for p in s["cells"].points] == ["battery.cell=simscape_default"]
    assert OmegaConf.create(configs["cells"]["battery.cell=simscape_default"]).battery.cell.capacity_ah == 5.0


def test_a_slash_in_an_axis_key_is_refused_naming_the_key_with_dots(conf):
    message = refused(conf, "axes:\n  battery/cell: simscape_default\n")
    assert (
        "axes.battery/cell: '/' in an axis key; expected a nested group written with dots, 'battery.cell'" in message
    ), message


def test_scenario_sets_the_run_definition(conf):
    write_study(conf, "endurance", "scenario: endurance_4h\naxes: {}\n")
    _, configs = load(conf)
    resolved = OmegaConf.create(configs["endurance"]["base"])
    assert (resolved.scenario.name, resolved.sim.duration_s) == ("endurance_4h", 14400.0)


def test_a_scenario_axis_runs_each_point_in_its_scenario(conf):
    write_study(conf, "two_scenarios", "axes:\n  scenario: reference, endurance_4h\n")
    _, configs = load(conf)
    durations = [OmegaConf.create(y).sim.duration_s for y in configs["two_scenarios"].values()]
    assert durations == [1000.0, 14400.0]


@pytest.mark.parametrize(
    "text, expected",
    [
        ("descripton: typo\naxes: {}\n", "descripton: not a config key (did you mean description?)"),
        ("axes:\n  vehicle.mass: 240, 300\n", "axes.vehicle.mass: not a config key"),
        ("axes:\n  +vehicle.extra: 1, 2\n", "axes.+vehicle.extra: not a config key"),
        ("axes:\n  vehicle.extra: 1, 2\n", "axes.vehicle.extra: not a config key"),
        ("axes:\n  vehicle.mass_kg: ''\n", "axes.vehicle.mass_kg: the axis has no values"),
        ("axes:\n  vehicle.mass_kg: []\n", "axes.vehicle.mass_kg: the axis has no values"),
        ("axes:\n  vehicle.mass_kg:\n", "axes.vehicle.mass_kg: the axis has no values"),
        ("scenario: endurance_8h\naxes: {}\n", "scenario='endurance_8h' is not in conf/scenario/"),
        ("axes:\n  driveline.gear_ratio: six, seven\n", "axes.driveline.gear_ratio='six': wrong type"),
        ("axes:\n  vehicle.mass_kg: -5, 10\n", "vehicle.mass_kg=-5.0: expected a value > 0"),
        ("axes:\n  motor: pmsm_8p4kw, nope\n", "axes.motor='nope': no file conf/motor/nope.yaml"),
        ("axes:\n  vehicle: 1, 2\n", "axes.vehicle=1: no file conf/vehicle/1.yaml"),
        ("axes:\n  vehicle.mass_kg: interval(200, 300)\n", "expected discrete values"),
        ("axes:\n  driveline.gear_ratio: range(6, 11, 0)\n", "a range() with a step of 0"),
        ("axes:\n  driveline.gear_ratio: range(6.0, 11.0, 0.0)\n", "a range() with a step of 0"),
        ("axes:\n  vehicle.mass_kg: nan, 260\n", "axes.vehicle.mass_kg: value nan; expected a finite number"),
        ("axes:\n  vehicle.mass_kg: [260, .inf]\n", "axes.vehicle.mass_kg: value inf; expected a finite number"),
        ("axes:\n  vehicle.mass_kg: 240, 240\n", "repeated value(s) ['240']"),
        (
            "mode: zip\naxes:\n  driveline.gear_ratio: 6, 7\n  vehicle.mass_kg: 1, 2, 3\n",
            "zip needs axes of equal length",
        ),
        ("mode: grid\naxes: {}\n", "mode='grid'"),
        ("axes:\n  battery: {modules_in_series: 4}\n", "not a mapping"),
        ("axes: {}\nfigure_columns: [energy_kwh, energy_kwh]\n", "figure_columns=['energy_kwh', 'energy_kwh']"),
        ("axes: {}\ntable_columns: []\n", "table_columns=[]: expected a list of summary columns"),
        ("axes: {}\noutputs: timeseries\nextra_figures: [movie]\n", "extra_figures.0='movie': expected one of"),
        ("axes: {}\noutputs: timeseries\nextra_figures: [runs, runs]\n", "expected each figure once"),
        ("axes: {}\nextra_figures: [runs]\n", "drawn from the points' timeseries; expected outputs: timeseries"),
    ],
)
def test_a_bad_study_file_is_refused_naming_the_file_and_key(conf, text, expected):
    write_study(conf, "bad", text)
    with pytest.raises(StudyError) as err:
        load(conf)
    message = str(err.value)
    assert message.startswith(os.path.join("conf", "study", "bad.yaml") + ":"), message
    assert expected in message, message


@pytest.mark.parametrize("value", ['"a{x}"', '"a\\0b"', '"a b"', '"x/y"', '""'])
def test_a_value_that_cannot_be_part_of_a_folder_name_is_refused_naming_the_allowed_characters(conf, value):
    message = refused(conf, f"axes:\n  scenario.name: [{value}]\n")
    assert "axes.scenario.name: value" in message, message
    assert f"expected only {study.SAFE_VALUE_CHARS}" in message, message


def test_a_point_id_longer_than_a_file_name_is_refused_naming_the_limit(conf):
    message = refused(conf, "axes:\n  scenario.name: " + "a" * 300 + "\n")
    assert "has an id of 314 bytes; expected at most 251" in message, message


@pytest.mark.parametrize("value", ["'${oc.env:HOME}'", "'${now:%S}'", "['${oc.env:HOME}']", "a, '${now:%S}'"])
def test_an_interpolation_in_a_study_value_is_refused(conf, value):
    message = refused(conf, f"axes:\n  scenario.name: {value}\n")
    assert "axes.scenario.name: value " in message and "${" in message, message
    assert "is an interpolation; expected a literal value" in message, message


def test_an_interpolation_in_the_description_is_refused(conf):
    message = refused(conf, "description: 'run at ${now:%H}'\naxes: {}\n")
    assert "description: value 'run at ${now:%H}' is an interpolation; expected a literal value" in message, message


def test_a_study_file_above_the_size_limit_is_refused(conf):
    message = refused(conf, "description: " + "x" * (64 * 1024) + "\naxes: {}\n")
    assert "bytes; expected a study file of at most 64 KiB" in message, message


def test_yaml_aliases_in_a_study_file_are_refused_before_they_expand(conf):
    bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
        f"a{i}: &a{i} [*a{i - 1}, *a{i - 1}, *a{i - 1}, *a{i - 1}, *a{i - 1}, *a{i - 1}, *a{i - 1}, *a{i - 1}]\n"
        for i in range(1, 9)
    )
    message = refused(conf, f"description: {{{bomb.replace(chr(10), ', ')}}}\naxes: {{}}\n")
    assert "line 1: alias *a0; expected no YAML aliases in a study file" in message, message


def test_a_study_file_named_yml_is_refused_not_left_out(conf):
    (conf / "study" / "mine.yml").write_text("description: x\nscenario: reference\naxes: {}\n")
    from pipelines.planning.plan import Plan

    with pytest.raises(StudyError, match=r"conf/study/mine.yml: a study file is read only as <name>.yaml; "):
        Plan.load(str(conf))


def test_a_study_file_named_yaml_in_capitals_is_refused_and_a_hidden_file_is_not(conf):
    from pipelines.studies.reader import load as read_all

    (conf / "study" / "._vehicle_mass.yml").write_text("")  # an archiver's shadow file: not a study
    (conf / "study" / "mine.YAML").write_text("description: x\nscenario: reference\naxes: {}\n")
    with pytest.raises(StudyError, match=r"study/mine.YAML: a study file is read only as <name>.yaml; expected mine"):
        read_all(str(conf))


def test_a_syntax_error_names_the_study_file_as_in_conf(conf):
    message = refused(conf, "axes: [\n")
    assert "not valid YAML" in message, message


def test_a_missing_cycle_file_is_refused_naming_the_point_and_key(conf):
    message = refused(conf, "axes:\n  cycle: csv_file\n  cycle.path: nope.csv\n")
    assert (
        "point cycle=csv_file,cycle.path=nope.csv: axes.cycle.path='nope.csv' (cycle.source=csv): "
        "no such file; expected a path that is absolute, relative to the working directory" in message
    ), message


def test_a_logged_drive_whose_time_goes_back_is_refused_before_any_job_naming_the_point_and_line(conf, tmp_path):
    (tmp_path / "good.csv").write_text("time_s,speed_kmh\n0,0\n1,5\n2,10\n")
    (tmp_path / "bad.csv").write_text("time_s,speed_kmh\n0,0\n2,5\n1,10\n")
    message = refused(conf, f"axes:\n  cycle: csv_file\n  cycle.path: [{tmp_path}/good.csv, {tmp_path}/bad.csv]\n")
    assert "point cycle=csv_file,cycle.path=bad.csv-" in message and "(axes.cycle.path)" in message, message
    assert "time must increase, but line 4 has time_s=1 after 2 on line 3" in message, message


def test_a_logged_drive_read_with_a_column_it_lacks_is_refused_though_another_reading_passed(conf, tmp_path):
    (tmp_path / "lap.csv").write_text("time_s,speed_kmh\n0,0\n1,5\n2,10\n")
    text = (
        f"fixed:\n  cycle: csv_file\n  cycle.path: {tmp_path}/lap.csv\naxes:\n  cycle.columns.speed: speed_kmh, nope\n"
    )
    message = refused(conf, text)
    assert "point cycle.columns.speed=nope" in message and "'nope'" in message, message


def test_a_missing_cycle_file_set_by_the_scenario_is_refused(conf):
    scenario = conf / "scenario" / "reference.yaml"
    scenario.write_text(
        scenario.read_text()
        + "defaults:\n  - override /cycle: mat_file\ncycle:\n  source: mat\n  path: data/nope.mat\n"
    )
    message = refused(conf, "scenario: reference\naxes: {}\n")
    assert "point base: cycle.path='data/nope.mat' (cycle.source=mat): no such file" in message, message


def test_a_cycle_file_is_found_relative_to_the_working_directory_or_the_project_root(conf, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "my_cycle.csv").write_text("time_s,speed_kmh\n0,0\n10,20\n")
    write_study(conf, "here", "axes:\n  cycle: csv_file\n  cycle.path: my_cycle.csv\n")
    scenario = conf / "scenario" / "reference.yaml"  # any file of the checkout, by its path from the root
    scenario.write_text(
        scenario.read_text()
        + "defaults:\n  - override /cycle: csv_file\ncycle:\n  source: csv\n  path: conf/cycle/data/ece15.csv\n"
    )
    write_study(conf, "in_checkout", "scenario: reference\naxes: {}\n")
    s, _ = load(conf)
    assert len(s["here"].points) == len(s["in_checkout"].points) == 1


def test_a_study_over_logged_drives_by_absolute_path_gets_a_safe_point_id_per_file(conf, tmp_path):
    drives = []
    for folder in ("monday", "tuesday"):  # one file name in two folders: two points
        (tmp_path / folder).mkdir()
        drive = tmp_path / folder / "lap 1.csv"
        drive.write_text("time_s,speed_kmh\n0,0\n10,20\n")
        drives.append(str(drive))
    write_study(conf, "laps", f"axes:\n  cycle: csv_file\n  cycle.path: [{drives[0]}, {drives[1]}]\n")
    s, configs = load(conf)
    ids = [p.id for p in s["laps"].points]
    assert len(set(ids)) == 2 and all(i.startswith("cycle=csv_file,cycle.path=lap_1.csv-") for i in ids), ids
    assert [p.values["cycle.path"] for p in s["laps"].points] == drives  # the point runs the path itself
    assert [OmegaConf.create(configs["laps"][i]).cycle.path for i in ids] == drives


def test_a_logged_drive_missing_from_a_study_over_files_is_refused_before_any_job(conf, tmp_path):
    message = refused(conf, f"axes:\n  cycle: csv_file\n  cycle.path: [{tmp_path / 'nope.csv'}]\n")
    assert f"axes.cycle.path='{tmp_path / 'nope.csv'}' (cycle.source=csv): no such file" in message, message


def test_a_study_above_the_point_limit_is_refused_unless_it_sets_max_points(conf):
    sweep = conf / "sweep.yaml"
    sweep.write_text(sweep.read_text().replace("max_points: 2000", "max_points: 3"))
    message = refused(conf, "axes:\n  vehicle.mass_kg: 240, 250\n  driveline.gear_ratio: 7, 8\n")
    assert (
        "4 points, above the limit of 3 points (max_points in conf/sweep.yaml); a study this big runs only "
        "with max_points: 4 (or more) in its study file" in message
    ), message
    write_study(conf, "bad", "max_points: 4\naxes:\n  vehicle.mass_kg: 240, 250\n  driveline.gear_ratio: 7, 8\n")
    s, _ = load(conf)
    assert len(s["bad"].points) == 4


def test_a_study_above_its_own_max_points_is_refused(conf):
    message = refused(conf, "max_points: 2\naxes:\n  vehicle.mass_kg: 240, 250, 260\n")
    assert "3 points, above the study's max_points: 2" in message, message


@pytest.mark.parametrize(
    "text, expected",
    [
        ("outputs: everything\naxes: {}\n", "outputs='everything': expected one of ['summary', 'timeseries', 'cells']"),
        ("timeseries_dt_s: 1.0\naxes: {}\n", "timeseries_dt_s=1.0: applies to written timeseries"),
        (
            "outputs: timeseries\ntimeseries_dt_s: 0.15\naxes: {}\n",
            "timeseries_dt_s=0.15: expected a whole multiple of sim.output_dt_s=0.1",
        ),
        ("batch_size: 0\naxes: {}\n", "batch_size=0: expected a value >= 1"),
    ],
)
def test_a_bad_output_or_batch_setting_is_refused_naming_the_key(conf, text, expected):
    assert expected in refused(conf, text)


@pytest.mark.project  # lists the paper's studies, composing their points
def test_the_study_listing_refuses_a_bad_study_naming_it_without_a_traceback(tmp_path):
    import shutil
    import subprocess
    import sys

    conf = tmp_path / "conf"
    shutil.copytree(os.path.join(ROOT, "conf"), conf)  # the paper's studies, and one bad one
    write_study(conf, "bad", "axes:\n  battery.cells_in_parallel: 0,16\n")
    proc = subprocess.run(
        [sys.executable, "-m", "pipelines.studies", "--conf", str(conf)], cwd=ROOT, capture_output=True, text=True
    )
    assert proc.returncode == 2
    assert "error: conf/study/bad.yaml: point battery.cells_in_parallel=0" in proc.stdout
    assert "Traceback" not in proc.stderr


# the study file's schema (pipelines/schemas/study.py)


def test_a_typo_in_a_study_key_is_refused_with_a_did_you_mean(conf):
    message = refused(conf, "outptus: timeseries\naxes: {}\n")
    assert "bad.yaml: outptus: not a config key (did you mean outputs?); expected one of [" in message, message


def test_a_typo_in_a_sensitivity_block_key_is_refused_with_a_did_you_mean(conf):
    message = refused(
        conf,
        "sensitivity: {method: sobol, n: 8, seed: 1, output: [energy_kwh]}\nbounds:\n  vehicle.mass_kg: [240, 300]\n",
    )
    assert "sensitivity.output: not a config key (did you mean sensitivity.outputs?)" in message, message


def test_a_wrong_typed_study_value_is_refused_naming_the_key_value_and_type(conf):
    message = refused(conf, "mode: lhs\nn: eight\nseed: 1\nbounds:\n  vehicle.mass_kg: [240, 300]\n")
    assert "bad.yaml: n='eight': Value 'eight' of type 'str' could not be converted to Integer" in message, message


def test_a_mapping_where_a_value_belongs_is_refused_as_the_wrong_type(conf):
    message = refused(conf, "max_points: {n: 5}\naxes: {}\n")
    assert "bad.yaml: max_points={'n': 5}:" in message, message


@pytest.mark.parametrize(
    "text, expected",
    [
        ("mode: lhs\nn: 0\nseed: 1\nbounds:\n  vehicle.mass_kg: [240, 300]\n", "n=0: expected a value >= 2"),
        ("mode: halton\nn: 8\nseed: -1\nbounds:\n  vehicle.mass_kg: [240, 300]\n", "seed=-1: expected a value >= 0"),
        ("max_points: 0\naxes: {}\n", "max_points=0: expected a value >= 1"),
        ("outputs: timeseries\ntimeseries_dt_s: -1.0\naxes: {}\n", "timeseries_dt_s=-1.0: expected a value > 0"),
        (
            "sensitivity: {method: morris, n: 4, seed: 1, outputs: [energy_kwh], levels: 1}\n"
            "bounds:\n  vehicle.mass_kg: [240, 300]\n",
            "sensitivity.levels=1: expected a value >= 2",
        ),
    ],
)
def test_an_out_of_range_study_value_is_refused_naming_the_bound(conf, text, expected):
    assert expected in refused(conf, text)


def test_a_key_of_a_sampled_mode_in_a_product_study_is_refused_naming_the_mode(conf):
    message = refused(conf, "mode: product\naxes:\n  vehicle.mass_kg: 240, 300\nseed: 3\n")
    assert (
        "bad.yaml: seed: mode product is a grid of its axes' values; seed is a key of mode lhs, sobol, "
        "halton; expected one of ['axes', " in message
    ), message


def test_a_grid_key_in_a_sampled_study_is_refused_naming_the_mode(conf):
    message = refused(conf, "mode: sobol\nn: 8\nseed: 1\nbounds:\n  vehicle.mass_kg: [240, 300]\naxes: {}\n")
    assert "bad.yaml: axes: mode sobol samples its axes from bounds" in message, message
    assert "axes is a key of mode product, zip" in message, message


def test_a_morris_key_in_a_sobol_sensitivity_block_is_refused_naming_the_method(conf):
    message = refused(
        conf,
        "sensitivity: {method: sobol, n: 8, seed: 1, outputs: [energy_kwh], levels: 4}\n"
        "bounds:\n  vehicle.mass_kg: [240, 300]\n",
    )
    assert "sensitivity.levels: method sobol" in message and "levels is a key of method morris" in message, message


def test_a_missing_required_key_of_the_mode_is_refused_naming_it_and_what_it_is(conf):
    message = refused(conf, "mode: lhs\nn: 8\nbounds:\n  vehicle.mass_kg: [240, 300]\n")
    assert "bad.yaml: seed is missing; expected a value: the design's seed" in message, message


def test_a_point_reruns_when_the_data_file_its_config_names_changes(conf, tmp_path, monkeypatch):
    from pipelines.studies.reader import read_study
    from pipelines.studies.study import Resolver

    monkeypatch.chdir(tmp_path)  # a data file's path is relative to the working directory, or to the project
    data = tmp_path / "drive.csv"
    data.write_text("time_s,speed_kmh\n0,0\n10,20\n20,0\n")
    text = "fixed:\n  cycle: csv_file\n  cycle.path: drive.csv\n  sim.duration_s: 20\naxes: {}\n"
    study = read_study(write_study(conf, "logged", text), str(conf))

    def digest():
        return Resolver(str(conf)).resolve(study, study.points[0]).digest

    before = digest()
    assert digest() == before
    data.write_text("time_s,speed_kmh\n0,0\n10,25\n20,0\n")
    assert digest() != before


def test_a_study_may_name_its_figure_and_table_columns_and_extra_figures(conf):
    write_study(
        conf,
        "launch",
        "scenario: acceleration\naxes:\n  surface: dry_dirt, ice\noutputs: timeseries\n"
        "figure_columns: [time_to_45_72m_s]\ntable_columns: [time_to_45_72m_s, energy_kwh]\n"
        "extra_figures: [runs]\n",
    )
    study = load(conf)[0]["launch"]
    assert study.figure_columns == ("time_to_45_72m_s",)
    assert study.table_columns == ("time_to_45_72m_s", "energy_kwh")
    assert study.extra_figures == ("runs",)


def test_a_sensitivity_study_draws_its_own_outputs_unless_it_names_figure_columns(conf):
    block = "sensitivity: {method: sobol, n: 8, seed: 1, outputs: [energy_kwh, top_speed_kmh]}\n"
    bounds = "bounds:\n  vehicle.mass_kg: [240, 300]\n  driveline.gear_ratio: [6, 10]\n"
    write_study(conf, "sens", block + bounds)
    write_study(conf, "sens_named", block + bounds + "figure_columns: [distance_km]\n")
    studies = load(conf)[0]
    assert studies["sens"].figure_columns == ("energy_kwh", "top_speed_kmh")
    assert studies["sens_named"].figure_columns == ("distance_km",)


@pytest.mark.parametrize("name", ["runs", "logs", "validation", "batches"])
def test_a_study_named_for_a_results_folder_of_another_kind_is_refused(conf, name):
    write_study(conf, name, "axes:\n  vehicle.mass_kg: 250\n")
    with pytest.raises(StudyError, match=f"the study name '{name}' is taken: results/{name}/ holds"):
        load(conf)


@pytest.mark.parametrize("sweep", ["range(1, 100000001)", "range(1, 1000000001)", "range(0, 1e9, 0.5)"])
def test_a_range_above_the_point_limit_is_refused_before_its_values_are_listed(conf, sweep):
    import time

    start = time.perf_counter()
    message = refused(conf, f"axes:\n  vehicle.mass_kg: {sweep}\n")
    assert "points, above the limit of 2000 points (max_points in conf/sweep.yaml)" in message
    assert time.perf_counter() - start < 10  # counted, not listed: listing 10^8 values took 82 s


@pytest.mark.parametrize("values", ["6, 6.0", "[6, 6.0]", "8, 8.0, 9"])
def test_the_same_number_written_twice_on_an_axis_is_refused(conf, values):
    message = refused(conf, f"axes:\n  driveline.gear_ratio: {values}\n")
    assert "axes.driveline.gear_ratio: repeated value(s) ['" in message and "expected each value once" in message


def test_a_zip_study_with_the_same_point_written_twice_is_refused(conf):
    message = refused(conf, "mode: zip\naxes:\n  driveline.gear_ratio: 6, 6.0\n  vehicle.mass_kg: 250, 250\n")
    assert (
        "mode: zip: repeated pair(s) ['driveline.gear_ratio=6,vehicle.mass_kg=250 and driveline.gear_ratio=6.0,"
        in message
    )


def test_a_key_given_twice_in_a_study_file_is_refused_naming_both_lines(conf):
    message = refused(conf, "axes:\n  vehicle.mass_kg: 250\n  vehicle.mass_kg: 300\n")
    assert message.endswith(
        "line 3: key 'vehicle.mass_kg' given again (first at line 2); expected each key once in a mapping"
    )


def test_an_axis_on_a_key_the_driveline_holds_now_names_its_key_now(conf):
    message = refused(conf, "axes:\n  motor.gear_ratio: 6, 8\n")
    assert "axes.motor.gear_ratio=6: motor.gear_ratio is no longer a key of motor" in message, message
    assert message.endswith("expected driveline.gear_ratio=6"), message
