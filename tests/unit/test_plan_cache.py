"""The last call's plan reused (pipelines/planning/cache.py): equal to a fresh plan, a study composed again when
its file, a file its bases compose or the planning code changed, and a damaged cache file never trusted."""

import os
import shutil

import pytest

from pipelines.planning import cache as plan_cache
from pipelines.planning import plan
from pipelines.studies.study import Resolver
from tests.helpers import ROOT

TINY = "scenario: reference\nbatch_size: 1\naxes:\n  vehicle.mass_kg: 250, 270, 290\n"
OTHER = "scenario: reference\naxes:\n  driveline.gear_ratio: 8, 9\n"


@pytest.fixture
def conf(tmp_path):
    target = tmp_path / "conf"
    shutil.copytree(os.path.join(ROOT, "conf"), target)
    (target / "study" / "tiny.yaml").write_text(TINY)
    (target / "study" / "other.yaml").write_text(OTHER)
    return str(target)


@pytest.fixture
def folder(tmp_path):
    return str(tmp_path / "cache")


def cached_plan(conf, folder, key="key"):
    return plan.Plan.load(conf, cache=plan_cache.PlanCache(conf, folder, key=key))


def composed_studies(monkeypatch):
    """The studies whose points are resolved from here on, in order."""
    seen = []
    resolve = Resolver.resolve

    def recorded(self, study, point):
        seen.append(study.name)
        return resolve(self, study, point)

    monkeypatch.setattr(Resolver, "resolve", recorded)
    return seen


def plan_of(p, study):
    """Everything a call takes from a study's plan."""
    s = p.planned(study)
    return {
        "batches": s.batches,
        "point_digests": s.point_digests,
        "digests": s.digests,
        "bases": s.bases,
        "columns": s.columns,
        "configs": s.configs,  # what the plan file hands the batch jobs
        "resources": p._resources[study],
        "point_cost_s": p._point_cost_s[study],
        "summary_columns": p.summary_columns(study),
    }


def test_a_reused_plan_equals_a_fresh_plan_and_composes_nothing(conf, folder, monkeypatch):
    fresh = plan_of(cached_plan(conf, folder), "tiny")
    assert os.listdir(os.path.join(folder, "plan")) == ["tiny.pickle"]

    def no_composing(*args, **kwargs):
        raise AssertionError("a plan reused from the cache composed")

    monkeypatch.setattr(Resolver, "resolve", no_composing)
    monkeypatch.setattr(Resolver, "composed", no_composing)
    assert plan_of(cached_plan(conf, folder), "tiny") == fresh


def test_the_batches_of_a_study_never_planned_are_named_again_without_composing(conf, folder, monkeypatch):
    fresh = cached_plan(conf, folder).batches("other")  # only named (a call that plans another study)
    assert not os.path.exists(os.path.join(folder, "plan", "other.pickle"))

    def no_composing(*args, **kwargs):
        raise AssertionError("naming a study's batches composed its scenario again")

    monkeypatch.setattr(Resolver, "composed", no_composing)
    assert cached_plan(conf, folder).batches("other") == fresh


def test_a_scenario_file_changed_sizes_the_batches_from_a_new_compose(conf, folder, monkeypatch):
    cached_plan(conf, folder).batches("other")
    scenario = os.path.join(conf, "scenario", "reference.yaml")
    with open(scenario, "a") as fh:
        fh.write("\n# edited\n")
    composed = []
    compose = Resolver.composed

    def recorded(self, overrides):
        composed.append(overrides)
        return compose(self, overrides)

    monkeypatch.setattr(Resolver, "composed", recorded)
    cached_plan(conf, folder).batches("other")
    assert ("scenario=reference",) in composed


def test_the_study_files_and_settings_read_back_equal_a_fresh_read(conf, folder):
    first, fresh = cached_plan(conf, folder), plan.Plan.load(conf)
    again = cached_plan(conf, folder)
    assert again.cache.get("sensitivity_vehicle", "study") is not None  # a sampled study, read back
    assert again.studies == fresh.studies == first.studies
    assert again.settings == fresh.settings and again.published == fresh.published and again.report == fresh.report


def test_editing_one_study_file_plans_that_study_again_and_no_other(conf, folder, monkeypatch):
    first = cached_plan(conf, folder)
    first.planned("tiny"), first.planned("other")
    with open(os.path.join(conf, "study", "other.yaml"), "w") as fh:
        fh.write(OTHER.replace("8, 9", "8, 9, 10"))
    seen = composed_studies(monkeypatch)
    again = cached_plan(conf, folder)
    again.planned("tiny"), again.planned("other")
    assert set(seen) == {"other"} and len(seen) == 3
    assert len(again.planned("other").point_digests) == 3
    assert plan_of(again, "other") == plan_of(plan.Plan.load(conf, validate=False), "other")


def test_editing_a_group_file_a_study_composes_plans_it_again(conf, folder, monkeypatch):
    before = plan_of(cached_plan(conf, folder), "tiny")
    vehicle = os.path.join(conf, "vehicle", "ebaja_atv.yaml")
    with open(vehicle) as fh:
        text = fh.read()
    with open(vehicle, "w") as fh:
        fh.write(text.replace("drag_coefficient: ", "drag_coefficient: 0.1 #", 1))
    seen = composed_studies(monkeypatch)
    after = plan_of(cached_plan(conf, folder), "tiny")
    assert seen == ["tiny"] * 3
    assert all(after["digests"][b] != before["digests"][b] for b in before["digests"])
    assert after == plan_of(plan.Plan.load(conf, validate=False), "tiny")


def test_editing_a_group_option_the_study_does_not_choose_reuses_its_plan(conf, folder, monkeypatch):
    cached_plan(conf, folder).planned("tiny")
    unused = os.path.join(conf, "cycle", "ece15.yaml")  # the reference scenario drives atv_competition
    with open(unused, "a") as fh:
        fh.write("# an edit of a cycle no point drives\n")
    seen = composed_studies(monkeypatch)
    cached_plan(conf, folder).planned("tiny")
    assert seen == []


@pytest.mark.parametrize(
    "damage",
    [
        lambda data: data[: len(data) // 2],  # truncated
        lambda data: data.replace(plan_cache.VERSION, b"0", 1),  # another version
        lambda data: data[:-3] + bytes([data[-3] ^ 1]) + data[-2:],  # a byte of the payload flipped
        lambda data: b"",
    ],
    ids=["truncated", "another-version", "flipped-byte", "empty"],
)
def test_a_damaged_cache_file_is_planned_again_and_rewritten(conf, folder, monkeypatch, damage):
    fresh = plan_of(cached_plan(conf, folder), "tiny")
    path = os.path.join(folder, "plan", "tiny.pickle")
    with open(path, "rb") as fh:
        data = fh.read()
    with open(path, "wb") as fh:
        fh.write(damage(data))
    seen = composed_studies(monkeypatch)
    rebuilt = cached_plan(conf, folder)
    assert plan_of(rebuilt, "tiny") == fresh and seen == ["tiny"] * 3
    assert "damaged" in rebuilt.cache.why["tiny", "plan"]
    assert cached_plan(conf, folder).cache.get("tiny") is not None  # whole again


def test_a_cache_of_other_planning_code_is_not_used(conf, folder, monkeypatch):
    cached_plan(conf, folder).planned("tiny")
    seen = composed_studies(monkeypatch)
    other = cached_plan(conf, folder, key="another key")
    other.planned("tiny")
    assert seen == ["tiny"] * 3 and "other code" in other.cache.why["tiny", "plan"]


@pytest.fixture(scope="module")
def checkout(tmp_path_factory):
    """A copy of the project's code, to edit."""
    root = tmp_path_factory.mktemp("checkout")
    for package in ("model", "pipelines"):
        shutil.copytree(os.path.join(ROOT, package), root / package, ignore=shutil.ignore_patterns("__pycache__"))
    return root


@pytest.mark.parametrize(
    "source, keyed",
    [
        ("pipelines/planning/plan.py", True),
        ("pipelines/studies/study.py", True),
        ("model/config.py", True),
        ("pipelines/reporting/report.py", False),
        ("pipelines/reporting/figures.py", False),
    ],
)
def test_the_cache_key_follows_the_planning_code_and_not_the_report(checkout, source, keyed):
    before = plan_cache.code_key("conf", str(checkout))
    path = checkout / source
    text = path.read_text()
    try:
        path.write_text(text.replace('"""', '"""An edited message. ', 1))
        assert (plan_cache.code_key("conf", str(checkout)) != before) is keyed
    finally:
        path.write_text(text)


@pytest.mark.parametrize(
    "scenario", sorted(os.path.splitext(f)[0] for f in os.listdir(os.path.join(ROOT, "conf", "scenario")))
)
def test_the_files_a_base_composes_include_every_file_hydra_reads(scenario):
    from hydra import initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra
    from hydra.types import RunMode

    from model.config import register

    conf = os.path.join(ROOT, "conf")
    overrides = [f"scenario={scenario}", "motor=pmsm_8p4kw_losses"]
    register()
    GlobalHydra.instance().clear()
    with initialize_config_dir(config_dir=conf, version_base=None):
        found = GlobalHydra.instance().config_loader().compute_defaults_list("config", overrides, RunMode.RUN)
    read = {os.path.join(conf, f"{d.config_path}.yaml") for d in found.defaults}
    read = {p for p in read if os.path.isfile(p)}
    files = set(plan_cache.composed_files(conf, tuple(overrides)))
    assert read <= files, sorted(read - files)
    assert os.path.join(conf, "motor", "common", "pmsm_8p4kw.yaml") in files  # a config a defaults list includes
    assert not any(f.startswith(os.path.join(conf, "study")) for f in files)


def test_the_planning_code_key_read_back_equals_a_fresh_one(folder):
    first = plan_cache.PlanCache("conf", folder)
    assert os.listdir(os.path.join(folder, "sources")) == ["planning.pickle"]
    assert plan_cache.PlanCache("conf", folder).key == first.key == plan_cache.code_key("conf").encode()


def test_a_read_only_cache_uses_what_is_kept_and_writes_nothing(folder):
    kept = plan_cache.PlanCache("conf", folder, key="key")
    kept.memo("measurement", "plan", [], lambda: {"kept": 1})
    job = plan_cache.PlanCache("conf", folder, key="key", read_only=True)
    assert job.memo("measurement", "plan", [], lambda: {"computed": 1}) == {"kept": 1}
    assert job.memo("study", "new", [], lambda: "computed") == "computed"
    assert not os.path.exists(job.path("new", "study"))


def test_the_measurement_plan_is_planned_again_when_a_validation_file_is_added(conf, folder):
    cache = plan_cache.PlanCache(conf, folder, key="key")
    first = plan.measurement_plan(conf, cache)
    src = os.path.join(conf, "validation", "cell_1c.yaml")
    with open(src) as fh, open(os.path.join(conf, "validation", "cell_1c_again.yaml"), "w") as out:
        out.write(fh.read())
    again = plan.measurement_plan(conf, plan_cache.PlanCache(conf, folder, key="key"))
    assert set(again["validations"]) - set(first["validations"]) == {"cell_1c_again"}


def test_the_decisions_read_back_equal_a_fresh_read_and_an_edit_is_read_again(conf, folder, monkeypatch):
    from pipelines.schemas import decision

    first, fresh = cached_plan(conf, folder), plan.Plan.load(conf)
    monkeypatch.setattr(decision, "read_decision", lambda *a: pytest.fail("read a decision file kept unchanged"))
    again = cached_plan(conf, folder)
    assert again.decisions == first.decisions == fresh.decisions
    monkeypatch.undo()
    path = os.path.join(conf, "decision", "gear.yaml")
    with open(path) as fh:
        text = fh.read()
    with open(path, "w") as fh:
        fh.write(text.replace('label: "45.72 m time (s)"', 'label: "45.72 m (s)"'))
    edited = cached_plan(conf, folder)
    assert edited.decisions["gear"].objectives[0].label == "45.72 m (s)"


def test_a_study_the_decisions_name_changed_is_checked_again(conf, folder):
    cached_plan(conf, folder)
    os.remove(os.path.join(conf, "study", "gear_acceleration.yaml"))
    with pytest.raises(Exception, match="gear_acceleration"):
        cached_plan(conf, folder)


def test_the_baseline_studies_are_repro_yamls_or_every_study_when_it_names_none(conf, folder):
    named = cached_plan(conf, folder).baseline_studies
    assert named[:3] == ["reference", "gear_ratio", "vehicle_mass"] and "tiny" not in named
    path = os.path.join(conf, "repro.yaml")
    with open(path) as fh:
        lines = [line for line in fh.read().splitlines() if not line.startswith("baseline_studies:")]
    with open(path, "w") as fh:
        fh.write("\n".join(lines) + "\n")
    p = cached_plan(conf, folder)
    assert p.baseline_studies == list(p.studies) and "tiny" in p.baseline_studies
