"""Every YAML file of conf/ is checked by its schema: a deleted line, a typo'd key or a wrong type is named.

The model's groups are composed by Hydra on model/config.py's schemas; the
pipeline's own files (published, report, repro, sweep) are loaded by their
schemas (pipelines/schemas/settings.py) when the Snakefile is parsed (Plan.load).
"""

import os
import re
import shutil

import pytest

import model
from model import ConfigError
from tests.helpers import ROOT, load_studies, write_study


@pytest.fixture
def conf_copy(tmp_path):
    target = tmp_path / "conf"
    shutil.copytree(os.path.join(ROOT, "conf"), target)
    return target


def without_line(conf, rel, key):
    path = conf / rel
    text = path.read_text()
    kept = re.sub(rf"^{re.escape(key)}:.*\n", "", text, count=1, flags=re.M)
    assert kept != text, f"no line {key}: in {rel}"
    path.write_text(kept)


@pytest.mark.parametrize(
    "rel, key, named",
    [
        ("vehicle/ebaja_atv.yaml", "mass_kg", "vehicle.mass_kg: missing in conf/vehicle/ebaja_atv.yaml"),
        (
            "battery/cell/simscape_default.yaml",
            "r0_ohm",
            "battery.cell.r0_ohm: missing in conf/battery/cell/simscape_default.yaml",
        ),
        ("motor/common/pmsm_8p4kw.yaml", "torque_max_nm", "motor.torque_max_nm: missing in conf/motor/pmsm_8p4kw.yaml"),
        ("sim/reference.yaml", "dt_s", "sim.dt_s: missing in conf/sim/reference.yaml"),
    ],
)
def test_a_deleted_line_of_a_model_group_is_refused_naming_the_key_and_file(conf_copy, rel, key, named):
    without_line(conf_copy, rel, key)
    with pytest.raises(ConfigError) as err:
        model.compose([], config_dir=str(conf_copy))
    assert named in str(err.value), str(err.value)


def test_the_missing_keys_are_the_ones_omegaconf_names_in_its_own_dotted_form():
    from omegaconf import OmegaConf

    from model.configure import missing_keys

    cfg = model.compose([])
    assert missing_keys(cfg) == set()
    cfg.vehicle.mass_kg = "???"
    cfg.battery.cell.ocv_v[1] = "???"
    cfg.sim.checks = "???"  # a whole block
    expected = {"vehicle.mass_kg", "battery.cell.ocv_v[1]", "sim.checks"}
    assert missing_keys(cfg) == OmegaConf.missing_keys(cfg) == expected


def test_a_rated_point_motor_without_its_rated_block_is_refused(conf_copy):
    path = conf_copy / "motor" / "pmsm_8p4kw_losses.yaml"
    path.write_text(path.read_text().split("rated:")[0])
    with pytest.raises(ConfigError, match=r"motor.rated: missing in conf/motor/pmsm_8p4kw_losses.yaml"):
        model.compose(["motor=pmsm_8p4kw_losses"], config_dir=str(conf_copy))


def test_a_constant_efficiency_motor_refuses_a_rated_block():
    with pytest.raises(ConfigError, match=r"motor.rated: not a config key; expected one of \[.*'motor.efficiency'"):
        model.to_config(model.compose(["+motor.rated.efficiency=0.9"]))


def test_each_loss_model_has_its_own_schema():
    constant = model.to_config(model.compose([])).motor
    rated = model.to_config(model.compose(["motor=pmsm_8p4kw_losses"])).motor
    assert type(constant).__name__ == "ConstantLossMotorConfig" and not hasattr(constant, "rated")
    assert type(rated).__name__ == "RatedPointMotorConfig" and not hasattr(rated, "efficiency")
    assert (rated.torque_max_nm, rated.rated.speed_rpm) == (constant.torque_max_nm, 3000.0)


def test_a_config_as_plain_data_is_typed_by_its_loss_model():
    from omegaconf import OmegaConf

    data = OmegaConf.to_container(model.compose(["motor=pmsm_8p4kw_losses"]))
    assert type(model.to_config(data).motor).__name__ == "RatedPointMotorConfig"


def test_no_schema_default_repeats_a_value_of_conf():
    """One source for each default: a field with a default is one that no file of conf/ sets to that value."""
    import dataclasses

    import yaml

    from model import config as mc

    def defaults(cls, prefix=""):
        for f in dataclasses.fields(cls):
            if f.default is not dataclasses.MISSING and f.default != "???":
                yield prefix + f.name, f.default
            elif f.default_factory is not dataclasses.MISSING:
                value = f.default_factory()
                if dataclasses.is_dataclass(value):
                    yield from defaults(type(value), prefix + f.name + ".")
                else:
                    yield prefix + f.name, value

    def flat(doc, prefix=""):
        for k, v in (doc or {}).items():
            if isinstance(v, dict):
                yield from flat(v, f"{prefix}{k}.")
            elif k != "defaults":
                yield prefix + str(k), v

    schema = dict(defaults(mc.Config))
    clashes = []
    for folder, _, files in os.walk(os.path.join(ROOT, "conf")):
        rel = os.path.relpath(folder, os.path.join(ROOT, "conf"))
        group = rel.split(os.sep)
        if group[0] in (".", "study") or group[0] == "motor" and group[-1] == "common":
            prefix = "motor." if group[-1] == "common" else None
        else:
            prefix = ".".join(group) + "." if group[0] != "scenario" else ""
        if prefix is None:
            continue
        for name in files:
            if name.endswith(".yaml"):
                with open(os.path.join(folder, name)) as fh:
                    doc = yaml.safe_load(fh)
                clashes += [(name, k) for k, v in flat(doc, prefix) if k in schema and schema[k] == v]
    assert clashes == []


# --------------------------------------------------------------------------
# the pipeline's files, at parse time


def plan_error(conf):
    """The message with which Plan.load (the Snakefile, at parse time) refuses this conf/ tree."""
    from pipelines.planning.plan import Plan, StudyError

    with pytest.raises((ConfigError, StudyError)) as err:
        Plan.load(str(conf))
    return str(err.value)


@pytest.mark.parametrize(
    "name, old, new, expected",
    [
        (
            "published.yaml",
            "tolerance_rel:\n  analytic:",
            "tolerance_rel:\n  analytc:",
            "published.yaml: tolerance_rel.analytc: not a config key (did you mean tolerance_rel.analytic?)",
        ),
        (
            "report.yaml",
            "  widen_max: 4.0",
            "  widen_maxx: 4.0",
            "report.yaml: study_figure.widen_maxx: not a config key (did you mean study_figure.widen_max?)",
        ),
        (
            "repro.yaml",
            "max_listed: 8",
            "max_listd: 8",
            "repro.yaml: max_listd: not a config key (did you mean max_listed?)",
        ),
        (
            "sweep.yaml",
            "target_job_s: 60",
            "target_jobs: 60",
            "sweep.yaml: target_jobs: not a config key (did you mean target_job_s?)",
        ),
    ],
)
def test_a_typo_in_a_pipeline_file_is_refused_at_parse_time(conf_copy, name, old, new, expected):
    path = conf_copy / name
    path.write_text(path.read_text().replace(old, new, 1))
    message = plan_error(conf_copy)
    assert os.path.join("conf", name) in message and expected in message, message


@pytest.mark.parametrize(
    "name, old, new, expected",
    [
        (
            "published.yaml",
            "    paper: 0.149",
            "    paper: lots",
            "published.yaml: headline.0.paper='lots': Value 'lots' of type 'str' could not be converted to Float",
        ),
        (
            "report.yaml",
            "  widen_max: 4.0",
            "  widen_max: wide",
            "report.yaml: study_figure.widen_max='wide': Value 'wide' of type 'str' could not be converted to Float",
        ),
        (
            "repro.yaml",
            "max_listed: 8",
            "max_listed: many",
            "repro.yaml: max_listed='many': Value 'many' of type 'str' could not be converted to Integer",
        ),
        ("sweep.yaml", "max_points: 2000", "max_points: -1", "sweep.yaml: max_points=-1: expected a value > 0"),
        (
            "sweep.yaml",
            "  hill_climb: 0.8 ",
            "  hill_climb: -0.8 ",
            "sweep.yaml: scenario_point_s.hill_climb=-0.8: expected a value > 0",
        ),
    ],
)
def test_a_wrong_value_in_a_pipeline_file_is_refused_at_parse_time(conf_copy, name, old, new, expected):
    path = conf_copy / name
    assert old in path.read_text()
    path.write_text(path.read_text().replace(old, new, 1))
    message = plan_error(conf_copy)
    assert expected in message, message


def test_a_deleted_line_of_a_pipeline_file_is_refused_naming_the_key(conf_copy):
    without_line(conf_copy, "report.yaml", "reference_study")
    assert "report.yaml: reference_study is missing; expected a value" in plan_error(conf_copy)


def test_a_paper_table_row_with_too_few_values_is_refused(conf_copy):
    path = conf_copy / "published.yaml"
    path.write_text(path.read_text().replace("      4: [57.6, 80, 4.61, 77]", "      4: [57.6, 80, 4.61]"))
    assert "published.yaml: tables.table6.rows.4=[57.6, 80, 4.61]: expected 4 values" in plan_error(conf_copy)


def test_the_projects_pipeline_files_load():
    from pipelines.planning.plan import Plan

    plan = Plan.load(os.path.join(ROOT, "conf"))
    assert plan.reference == "reference" and plan.settings["max_points"] == 2000
    assert "tolerance_abs" not in plan.published["headline"][0]  # an optional key left out stays out


# cross-file and scenario checks at parse time (Plan.load)


def test_baseline_studies_naming_a_missing_study_is_refused_at_parse_time(conf_copy):
    path = conf_copy / "repro.yaml"
    text = path.read_text()
    assert "gear_ratio," in text
    path.write_text(text.replace("gear_ratio,", "gear_ratios,", 1))
    message = plan_error(conf_copy)
    assert os.path.join("conf", "repro.yaml") in message, message
    assert (
        "baseline_studies.1='gear_ratios': no file conf/study/gear_ratios.yaml nor conf/decision/gear_ratios.yaml "
        "(did you mean gear_ratio?)" in message
    ), message


def test_a_baseline_study_whose_file_was_deleted_is_refused_at_parse_time(conf_copy):
    (conf_copy / "study" / "battery_config.yaml").unlink()
    assert "baseline_studies.3='battery_config': no file conf/study/battery_config.yaml" in plan_error(conf_copy)


def test_a_report_without_a_scope_figures_caption_is_refused_at_parse_time(conf_copy):
    without_line(conf_copy, "report.yaml", "  fig5_voltage")
    assert "report.yaml: figures.fig5_voltage is missing; expected a caption for each figure of" in plan_error(
        conf_copy
    )


def test_a_rule_figure_of_a_study_that_does_not_exist_is_refused_at_parse_time(conf_copy):
    path = conf_copy / "report.yaml"
    path.write_text(path.read_text().replace("  soc_estimation:   #", "  soc_estimations:   #", 1))
    message = plan_error(conf_copy)
    assert "report.yaml: rule_figures.soc_estimations: no file conf/study/soc_estimations.yaml" in message, message
    assert "(did you mean soc_estimation?)" in message


def test_a_rule_figure_named_as_a_study_extra_figure_is_refused_at_parse_time(conf_copy):
    path = conf_copy / "report.yaml"
    path.write_text(path.read_text().replace("    errors: ", "    pack: ", 1))
    message = plan_error(conf_copy)
    assert "report.yaml: rule_figures.soc_estimation.pack: 'pack' is a figure rule study_extra_figure draws" in message


def test_a_typo_in_a_scenario_file_is_refused_at_parse_time_with_a_did_you_mean(conf_copy):
    path = conf_copy / "scenario" / "to_cutoff.yaml"
    path.write_text(path.read_text().replace("  output_dt_s:", "  output_dts:", 1))
    message = plan_error(conf_copy)
    assert (
        os.path.join("conf", "scenario", "to_cutoff.yaml") + ": sim.output_dts: not a config key "
        "(did you mean sim.output_dt_s?)" in message
    ), message


def test_a_wrong_value_in_a_scenario_file_is_refused_at_parse_time(conf_copy):
    path = conf_copy / "scenario" / "reference.yaml"
    path.write_text(path.read_text().replace("  duration_s: 1000.0", "  duration_s: -1000.0", 1))
    assert os.path.join(
        "conf", "scenario", "reference.yaml"
    ) + ": sim.duration_s=-1000.0: expected a value > 0" in plan_error(conf_copy)


def test_a_scenario_that_chooses_an_unknown_option_is_refused_at_parse_time(tmp_path):
    from pipelines.planning.plan import Plan

    conf = tmp_path / "conf"
    shutil.copytree(os.path.join(ROOT, "conf"), conf)
    path = conf / "scenario" / "acceleration.yaml"
    path.write_text(path.read_text().replace("override /tyre: magic_formula", "override /tyre: magic_formul"))
    with pytest.raises(
        ConfigError, match=r"acceleration.yaml: defaults.1: override /tyre='magic_formul': expected one of"
    ):
        Plan.load(str(conf))


# encodings: every conf/ file is read as UTF-8, and one that is not is named with its first bad byte


@pytest.mark.parametrize("rel", ["study/gear_ratio.yaml", "decision/gear.yaml", "surface/ice.yaml"])
def test_a_conf_file_that_is_not_utf8_is_refused_at_parse_time_naming_the_file_and_the_byte(conf_copy, rel):
    path = conf_copy / rel
    size = len(path.read_bytes())
    path.write_bytes(path.read_bytes() + b"# caf\xe9\n")  # Latin-1, as an editor on another locale saves it
    message = plan_error(conf_copy)
    assert message.startswith(os.path.join("conf", *rel.split("/")) + f": byte {size + 5} (line "), message
    assert "is 0xe9, not UTF-8; expected a UTF-8 text file" in message, message


def test_a_group_file_that_is_not_utf8_is_named_when_hydra_composes_it(conf_copy):
    path = conf_copy / "surface" / "ice.yaml"
    path.write_bytes(path.read_bytes() + b"# caf\xe9\n")
    with pytest.raises(ConfigError, match=r"^conf/surface/ice.yaml: byte \d+ \(line \d+, column 6\) is 0xe9"):
        model.compose(["surface=ice"], config_dir=str(conf_copy))


def test_an_unknown_key_in_a_group_file_is_refused_naming_the_file_the_key_and_a_did_you_mean(conf_copy):
    path = conf_copy / "surface" / "ice.yaml"
    path.write_text(path.read_text() + "rolling_resistence: 0.03\n")
    with pytest.raises(ConfigError) as err:
        model.compose(["surface=ice"], config_dir=str(conf_copy))
    assert str(err.value).startswith(
        "conf/surface/ice.yaml: surface.rolling_resistence: not a config key "
        "(did you mean surface.rolling_resistance?); expected one of ['surface.b', "
    ), err.value


def test_an_unknown_key_in_a_surface_file_stops_the_study_that_uses_it_naming_the_file_and_the_key(conf):
    from pipelines.studies.study import StudyError

    write_study(conf, "icy", "scenario: acceleration\naxes:\n  surface: ice\n")
    path = conf / "surface" / "ice.yaml"
    path.write_text(path.read_text() + "rolling_resistence: 0.03\n")
    with pytest.raises(StudyError) as err:
        load_studies(conf)
    assert str(err.value).startswith(
        "conf/study/icy.yaml: composing ['scenario=acceleration', 'surface=ice']: conf/surface/ice.yaml: "
        "surface.rolling_resistence: not a config key (did you mean surface.rolling_resistance?)"
    ), err.value


# summary columns a study file names: checked when its points are composed, before any job


@pytest.mark.parametrize("key", ["figure_columns", "table_columns"])
def test_a_typo_in_a_studys_columns_stops_the_plan_before_any_job_with_a_did_you_mean(conf_copy, key):
    from pipelines.planning.plan import Plan, StudyError

    path = conf_copy / "study" / "balancing_rest.yaml"
    text = path.read_text()
    line = next(x for x in text.splitlines() if x.startswith(f"{key}: [time_to_balance_s,"))
    path.write_text(text.replace(line, line.replace("time_to_balance_s", "time_to_balanse_s"), 1))
    plan = Plan.load(str(conf_copy))  # a column is known from the points' configs, composed when planned
    with pytest.raises(StudyError) as err:
        plan.planned("balancing_rest")
    assert str(err.value).startswith(
        f"conf/study/balancing_rest.yaml: {key}.0='time_to_balanse_s': not a column of the study's summary "
        "(did you mean time_to_balance_s?); expected one of ["
    ), err.value
    assert "'battery.balancing.mode'" in str(err.value) and "'balancing_energy_kwh'" in str(err.value)


def test_a_column_of_another_kind_of_run_is_refused_for_a_study_whose_runs_lack_it(conf_copy):
    from pipelines.planning.plan import Plan, StudyError

    path = conf_copy / "study" / "balancing_rest.yaml"
    path.write_text(path.read_text().replace("figure_columns: [", "figure_columns: [soc_error_rms_ekf, ", 1))
    with pytest.raises(StudyError, match=r"figure_columns.0='soc_error_rms_ekf': not a column of the study's"):
        Plan.load(str(conf_copy)).planned("balancing_rest")


@pytest.mark.project  # composes the 768 points of the paper's Sobol' study
def test_a_typo_in_a_sensitivity_output_stops_the_plan_before_any_job_with_a_did_you_mean(conf_copy):
    from pipelines.planning.plan import Plan, StudyError

    path = conf_copy / "study" / "sensitivity_vehicle.yaml"
    path.write_text(path.read_text().replace("outputs: [energy_kwh,", "outputs: [energy_kwhh,", 1))
    with pytest.raises(StudyError) as err:
        Plan.load(str(conf_copy)).planned("sensitivity_vehicle")
    assert str(err.value).startswith(
        "conf/study/sensitivity_vehicle.yaml: sensitivity.outputs.0='energy_kwhh': not a column of the study's "
        "summary (did you mean energy_kwh?)"
    ), err.value
