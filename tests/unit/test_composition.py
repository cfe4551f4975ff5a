"""A compose from a kept base (model/composition.py) is node for node the config of one whole Hydra call."""

import os
import shutil

import pytest
from hydra.errors import ConfigCompositionException, OverrideParseException
from omegaconf import OmegaConf

from model import composition
from model.configure import compose
from model.schema import ConfigError
from tests.helpers import ROOT, nodes

CONF = os.path.join(ROOT, "conf")
compose = getattr(compose, "uncached", compose)  # the product's compose, not the tests' memo of it


def assert_as_hydra(overrides, config_dir=CONF):
    composed = compose(overrides, config_dir)
    hydra, _ = composition.hydra_compose(config_dir, overrides)
    assert nodes(composed) == nodes(hydra), overrides
    assert OmegaConf.to_yaml(composed) == OmegaConf.to_yaml(hydra)
    return composed


def study_bases() -> list[tuple[str, ...]]:
    """The base of every point of every study of conf/, as the planner composes it (the Resolver's)."""
    from pipelines.studies.reader import read_study
    from pipelines.studies.study import Resolver, available

    resolver, bases = Resolver(CONF), set()
    for name in available(CONF, "study"):
        study = read_study(os.path.join(CONF, "study", f"{name}.yaml"), CONF)
        bases |= {resolver._split(study, point)[0] for point in study.points}
    return sorted(bases)


SCENARIOS = sorted(os.path.splitext(f)[0] for f in os.listdir(os.path.join(CONF, "scenario")))


# one of each kind: the default cycle, a track, an estimator and a cut-off, a bisection over runs
@pytest.mark.parametrize("scenario", ["reference", "lap", "soc_estimation_4h", "hill_climb"])
def test_a_scenario_composes_as_hydra_does_with_values_on_top(scenario):
    assert_as_hydra([f"scenario={scenario}", "vehicle.mass_kg=285", "sim.duration_s=20"])


@pytest.mark.project  # every study of conf/ (about 70 s of CPU)
def test_every_scenario_and_every_base_of_every_study_composes_as_hydra_does():
    for scenario in SCENARIOS:
        assert_as_hydra([f"scenario={scenario}", "vehicle.mass_kg=285"])
    for overrides in study_bases():
        assert_as_hydra(list(overrides))


def test_values_of_every_kind_compose_as_hydra_does():
    cfg = assert_as_hydra(
        [
            "vehicle.mass_kg=285",  # an int on a float key
            "sim.duration_s=20.5",
            "sim.record_cells=true",
            "cycle.name='a b'",
            "driver.kp_n_per_mps=${driver.ki_n_per_m}",  # an interpolation, kept as such
            "battery/cell=nissan_leaf_2013",  # a nested group among the values
            "motor=pmsm_8p4kw_losses",
            "+vehicle.extra_key=1",  # added (the check of the keys refuses it later, not the compose)
            "++sim.output_dt_s=0.5",
        ]
    )
    assert cfg.vehicle.mass_kg == 285.0 and OmegaConf.is_interpolation(cfg.driver, "kp_n_per_mps")


def test_a_dict_on_a_group_is_a_value_merged_as_hydra_merges_it():
    cfg = assert_as_hydra(["vehicle={mass_kg: 300}", "driveline.gear_ratio=9"])
    assert cfg.vehicle.mass_kg == 300.0


@pytest.mark.parametrize(
    "overrides, error",
    [
        (["vehicle.mass_kg=heavy"], ConfigCompositionException),  # not a float
        (["+vehicle.mass_kg=285"], ConfigCompositionException),  # added where a key is
        (["vehicle.mass_kg=[1,"], OverrideParseException),
        (["~objective.direction"], ConfigCompositionException),  # a schema's key cannot be deleted
        (["vehicle.mass_kg=1,2"], ConfigCompositionException),  # a sweep: Hydra alone refuses it
    ],
)
def test_a_bad_override_raises_what_hydra_raises(overrides, error):
    with pytest.raises(error) as ours:
        compose(overrides)
    with pytest.raises(error) as hydra:
        composition.hydra_compose(CONF, overrides)
    assert str(ours.value) == str(hydra.value)


@pytest.mark.parametrize(
    "overrides, message",
    [
        (["vehicle.mas_kg=285"], "vehicle.mas_kg: not a config key (did you mean vehicle.mass_kg?); expected one of"),
        (["battery.cel.capacity_ah=3"], "battery.cel: not a config key (did you mean battery.cell?)"),
        (["motor=no_such_motor"], "motor=no_such_motor: no file conf/motor/no_such_motor.yaml; expected one of"),
        (["cycle.path=a.csv"], "cycle.path: not a config key of this cycle; a key of cycle=csv_file, cycle=ece15,"),
    ],
)
def test_an_unknown_key_or_option_is_named_with_the_closest_known_one(overrides, message):
    with pytest.raises(ConfigError) as err:
        compose(overrides)
    assert message in str(err.value), str(err.value)
    assert "schema_" not in str(err.value) and "+" not in str(err.value)  # nor Hydra's advice to add the typo


def test_a_key_typo_is_named_though_the_group_choice_leaves_another_value_missing():
    with pytest.raises(ConfigError, match=r"cycle.pth: not a config key \(did you mean cycle.path\?\)"):
        compose(["cycle=csv_file", "cycle.pth=a.csv"])


def test_a_groups_schema_file_is_refused_as_an_option_naming_the_options():
    with pytest.raises(ConfigError, match=r"cycle=schema_csv: schema_csv is the cycle group's schema, not an option"):
        compose(["cycle=schema_csv"])


def test_a_changed_file_of_the_tree_is_composed_again(tmp_path):
    conf = tmp_path / "conf"
    shutil.copytree(CONF, conf)
    assert compose([], str(conf)).vehicle.mass_kg == compose([]).vehicle.mass_kg
    vehicle = conf / "vehicle" / "ebaja_atv.yaml"
    text = vehicle.read_text()
    assert "mass_kg: 270.0" in text
    vehicle.write_text(text.replace("mass_kg: 270.0", "mass_kg: 271.0"))
    assert_as_hydra([], str(conf))
    assert compose([], str(conf)).vehicle.mass_kg == 271.0


def test_a_new_option_of_a_group_is_found_in_a_copy_of_the_tree(tmp_path):
    conf = tmp_path / "conf"
    shutil.copytree(CONF, conf)
    with pytest.raises(ConfigError, match="motor=copied: no file conf/motor/copied.yaml"):
        compose(["motor=copied"], str(conf))
    shutil.copy(conf / "motor" / "pmsm_8p4kw_losses.yaml", conf / "motor" / "copied.yaml")
    assert_as_hydra(["motor=copied"], str(conf))


def test_copies_of_the_tree_with_other_studies_and_report_settings_find_the_kept_base(tmp_path):
    copies = []
    for name, study in (("one", "gear_ratio"), ("two", "vehicle_mass")):
        conf = tmp_path / name
        shutil.copytree(CONF, conf)
        (conf / "study" / f"{study}.yaml").unlink()
        (conf / "study" / "mine.yaml").write_text(f"scenario: reference\naxes:\n  vehicle.mass_kg: 250\n# {name}\n")
        (conf / "report.yaml").write_text((conf / "report.yaml").read_text() + f"# {name}\n")
        copies.append(str(conf))
    compose(["vehicle.mass_kg=285"])
    assert_as_hydra(["vehicle.mass_kg=290"], copies[0])  # the base again, on other bytes: kept by its reads
    kept = dict(composition._bases)
    assert_as_hydra(["vehicle.mass_kg=295"], copies[1])
    assert dict(composition._bases) == kept  # no file a config reads changed: the same base


def test_a_base_whose_files_name_an_optional_default_follows_every_file_of_the_tree(tmp_path):
    conf = tmp_path / "conf"
    shutil.copytree(CONF, conf)
    primary = conf / "config.yaml"
    primary.write_text(primary.read_text().replace("  - _self_\n", "  - optional extra: more\n  - _self_\n"))
    (conf / "extra").mkdir()
    assert "extra" not in compose([], str(conf))
    (conf / "extra" / "more.yaml").write_text("# @package _global_\nvehicle:\n  mass_kg: 301.0\n")
    assert assert_as_hydra([], str(conf)).vehicle.mass_kg == 301.0  # the optional file, there now, is read


def test_the_digest_follows_the_yaml_files_and_folders_of_the_tree(tmp_path):
    conf = tmp_path / "conf"
    shutil.copytree(CONF, conf)
    digest = composition.tree_digest(str(conf))
    assert digest == composition.tree_digest(CONF)  # a copy elsewhere: the same tree
    (conf / "cycle" / "data" / "notes.txt").write_text("not read by Hydra")
    assert composition.tree_digest(str(conf)) == digest
    (conf / "new_group").mkdir()
    assert composition.tree_digest(str(conf)) != digest  # a folder is a group Hydra can find
    (conf / "new_group").rmdir()
    (conf / "sim" / "reference.yaml").write_text((conf / "sim" / "reference.yaml").read_text() + "\n")
    assert composition.tree_digest(str(conf)) != digest


def test_a_tree_with_a_link_is_composed_by_hydra_alone(tmp_path):
    conf = tmp_path / "conf"
    shutil.copytree(CONF, conf)
    (conf / "sim" / "linked.yaml").symlink_to(conf / "sim" / "reference.yaml")
    assert composition.tree_digest(str(conf)) is None
    assert_as_hydra(["sim=linked"], str(conf))


def test_a_config_returned_is_the_callers_own():
    first = compose(["vehicle.mass_kg=285"])
    first.vehicle.mass_kg = 1.0
    assert compose(["vehicle.mass_kg=285"]).vehicle.mass_kg == 285.0
    assert compose([]).vehicle.mass_kg != 1.0
