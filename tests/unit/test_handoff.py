"""The plan composed once and handed to the jobs (pipelines/planning/handoff.py, Handoff): a job's own Snakemake (on a
cluster node) reads its study's batches and digests from the main process's plan file instead of composing
every point again; a conf/ that changed since gives another key, and the job then plans the study itself."""

import os
import shutil

import pytest

from pipelines.planning import plan
from pipelines.studies.study import Resolver
from tests.helpers import ROOT

CODE = "code-digest"
STUDY = "scenario: reference\nbatch_size: 1\naxes:\n  vehicle.mass_kg: 250, 270, 290\n"


@pytest.fixture
def conf(tmp_path):
    target = tmp_path / "conf"
    shutil.copytree(os.path.join(ROOT, "conf"), target)
    (target / "study" / "tiny.yaml").write_text(STUDY)
    return str(target)


def main_plan(conf, folder):
    p = plan.Plan.load(conf)
    p.handoff = plan.Handoff(conf, CODE, write=True, folder=folder)
    return p


def plan_files(p, study):
    """The plan files a main process writes for a study: the study's and one per batch."""
    names = [p.handoff.path(study)] + [p.handoff.batch_path(study, b) for b in p.batches(study)]
    return sorted(os.path.basename(n) for n in names)


def job_plan(conf, folder):
    p = plan.Plan.load(conf, validate=False)
    p.handoff = plan.Handoff(conf, CODE, write=False, folder=folder)
    return p


def test_a_job_reads_the_main_process_plan_and_composes_no_point(conf, tmp_path, monkeypatch):
    folder = str(tmp_path / "handoff")
    main = main_plan(conf, folder)
    digests = {b: main.batch_digest("tiny", b) for b in main.batches("tiny")}
    assert len(digests) == 3 and sorted(os.listdir(folder)) == plan_files(main, "tiny")

    def no_composing(*args, **kwargs):
        raise AssertionError("a job with the plan handed to it composed a point")

    monkeypatch.setattr(Resolver, "resolve", no_composing)
    monkeypatch.setattr(Resolver, "composed", no_composing)
    job = job_plan(conf, folder)
    assert job.batches("tiny") == main.batches("tiny")
    assert {b: job.batch_digest("tiny", b) for b in job.batches("tiny")} == digests


def test_a_conf_changed_since_gives_another_key_and_the_job_plans_the_study_itself(conf, tmp_path):
    folder = str(tmp_path / "handoff")
    main = main_plan(conf, folder)
    before = {b: main.batch_digest("tiny", b) for b in main.batches("tiny")}
    vehicle = os.path.join(conf, "vehicle", "ebaja_atv.yaml")
    with open(vehicle) as fh:
        text = fh.read()
    with open(vehicle, "w") as fh:
        fh.write(text.replace("drag_coefficient: ", "drag_coefficient: 0.1 #", 1))
    job = job_plan(conf, folder)
    assert job.handoff.key != main.handoff.key and job.handoff.read("tiny") is None
    after = {b: job.batch_digest("tiny", b) for b in job.batches("tiny")}  # composed: the new values
    assert after.keys() == before.keys() and all(after[b] != before[b] for b in before)
    assert not os.path.exists(job.handoff.path("tiny"))  # a job never writes a plan file


def test_a_damaged_or_foreign_plan_file_is_as_if_absent(conf, tmp_path):
    folder = str(tmp_path / "handoff")
    main = main_plan(conf, folder)
    main.planned("tiny")
    path = main.handoff.path("tiny")
    with open(path, "w") as fh:
        fh.write('{"study": "tiny", "key": "')
    assert job_plan(conf, folder).handoff.read("tiny") is None
    with open(path, "w") as fh:
        fh.write('{"study": "other", "key": "x", "batches": {}, "digests": {}}')
    assert job_plan(conf, folder).handoff.read("tiny") is None


def test_a_new_plan_replaces_the_study_plan_files_of_other_keys(conf, tmp_path):
    folder = str(tmp_path / "handoff")
    main_plan(conf, folder).planned("tiny")
    with open(os.path.join(conf, "sweep.yaml"), "a") as fh:
        fh.write("# a comment changes the key\n")
    again = main_plan(conf, folder)
    again.planned("tiny")
    assert sorted(os.listdir(folder)) == plan_files(again, "tiny")


def test_a_batch_job_is_handed_its_own_points_from_its_batchs_file_and_the_study_file_holds_none(conf, tmp_path):
    import json

    folder = str(tmp_path / "handoff")
    main = main_plan(conf, folder)
    main.planned("tiny")
    groups = {b: list(ids) for b, ids in main.batches("tiny").items()}
    with open(main.handoff.path("tiny")) as fh:
        assert set(json.load(fh)["configs"]) == {"bases"}
    job = job_plan(conf, folder)
    for batch, points in groups.items():
        handed = job.handoff.configs("tiny", batch, points, main.batch_digest("tiny", batch))
        assert sorted(handed["points"]) == sorted(points) == sorted(handed["point_digests"])


@pytest.mark.parametrize("damage", ["gone", "cut", "another batch's"])
def test_a_batch_whose_file_is_gone_or_damaged_is_handed_nothing(conf, tmp_path, damage):
    folder = str(tmp_path / "handoff")
    main = main_plan(conf, folder)
    main.planned("tiny")
    first, second = list(main.batches("tiny"))[:2]
    path = main.handoff.batch_path("tiny", first)
    if damage == "gone":
        os.remove(path)
    elif damage == "cut":
        with open(path, "r+") as fh:
            fh.truncate(10)
    else:
        shutil.copyfile(main.handoff.batch_path("tiny", second), path)
    points = list(main.batches("tiny")[first])
    assert job_plan(conf, folder).handoff.configs("tiny", first, points, main.batch_digest("tiny", first)) is None


def cached_main_plan(conf, folder, cache):
    p = plan.Plan.load(conf, cache=plan.PlanCache(conf, cache, key="key"))
    p.handoff = plan.Handoff(conf, CODE, write=True, folder=folder)
    return p


def test_a_plan_reused_from_the_cache_leaves_its_plan_file_as_written(conf, tmp_path):
    folder, cache = str(tmp_path / "handoff"), str(tmp_path / "cache")
    cached_main_plan(conf, folder, cache).planned("tiny")
    path = cached_main_plan(conf, folder, cache).handoff.path("tiny")
    os.utime(path, (1.0, 1.0))
    cached_main_plan(conf, folder, cache).planned("tiny")
    assert os.stat(path).st_mtime == 1.0  # not written again


def test_a_plan_reused_from_the_cache_writes_its_plan_file_when_it_is_gone(conf, tmp_path):
    folder, cache = str(tmp_path / "handoff"), str(tmp_path / "cache")
    first = cached_main_plan(conf, folder, cache)
    first.planned("tiny")
    path = first.handoff.path("tiny")
    with open(path) as fh:
        written = fh.read()
    os.remove(path)
    cached_main_plan(conf, folder, cache).planned("tiny")
    with open(path) as fh:
        assert fh.read() == written


def test_a_plan_reused_with_its_plan_file_in_place_reads_no_point_of_it(conf, tmp_path, monkeypatch):
    folder, cache = str(tmp_path / "handoff"), str(tmp_path / "cache")
    cached_main_plan(conf, folder, cache).planned("tiny")
    read = []
    get = plan.PlanCache.get

    def recorded(self, study, kind="plan"):
        read.append(kind)
        return get(self, study, kind)

    monkeypatch.setattr(plan.PlanCache, "get", recorded)
    again = cached_main_plan(conf, folder, cache)
    assert again.planned("tiny").digests and plan.CACHE_POINTS not in read


def test_a_plan_whose_points_part_is_gone_is_planned_again_for_its_plan_file(conf, tmp_path):
    folder, cache = str(tmp_path / "handoff"), str(tmp_path / "cache")
    first = cached_main_plan(conf, folder, cache)
    first.planned("tiny")
    with open(first.handoff.path("tiny")) as fh:
        written = fh.read()
    os.remove(first.handoff.path("tiny"))
    os.remove(os.path.join(cache, plan.CACHE_POINTS, "tiny.pickle"))
    cached_main_plan(conf, folder, cache).planned("tiny")
    with open(first.handoff.path("tiny")) as fh:
        assert fh.read() == written


# ---- the batch job runs the configs the plan file hands it

SHORT = "scenario: reference\nbatch_size: 1\nfixed:\n  sim.duration_s: 5\naxes:\n  driveline.gear_ratio: 6, 9\n"


def planned_study(conf, tmp_path, monkeypatch, text=SHORT, name="gears"):
    """A study planned by a main process whose plan file a job in tmp_path/work finds."""
    with open(os.path.join(conf, "study", f"{name}.yaml"), "w") as fh:
        fh.write(text)
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    main = plan.Plan.load(conf)
    main.handoff = plan.Handoff(conf, CODE, write=True)  # its folder under the working directory, as a job's
    return main, {b: main.batch_digest(name, b) for b in main.batches(name)}


def test_each_point_rebuilt_from_the_plan_file_is_the_config_the_planner_validated(conf, tmp_path, monkeypatch):
    from model.configure import from_plan

    text = "scenario: reference\naxes:\n  driveline.gear_ratio: 6, 9\n  motor: pmsm_8p4kw, pmsm_8p4kw_map\n"
    main, _ = planned_study(conf, tmp_path, monkeypatch, text)
    batch = next(iter(main.batches("gears")))
    points = list(main.batches("gears")[batch])
    handed = plan.Handoff(conf, CODE, write=False).configs("gears", batch, points, main.batch_digest("gears", batch))
    resolver, study = Resolver(conf), main.studies["gears"]
    built = {}
    for p in study.points:
        rebuilt = from_plan(handed["bases"], handed["points"][p.id], built).config
        assert rebuilt == resolver.resolve(study, p).config, p.id


def test_a_batch_job_runs_the_plan_files_configs_composing_and_validating_none(conf, tmp_path, monkeypatch):
    import pandas as pd

    import model.configure
    from pipelines.jobs import simulate_batch

    main, digests = planned_study(conf, tmp_path, monkeypatch)

    def refused(*args, **kwargs):
        raise AssertionError("a batch job with its plan file composed or validated a point")

    for name in ("resolve", "composed"):
        monkeypatch.setattr(Resolver, name, refused)
    monkeypatch.setattr(model.configure, "validate", refused)
    for batch, digest in digests.items():
        out = str(tmp_path / f"{batch}.parquet")
        simulate_batch.run(conf, "gears", batch, list(main.batches("gears")[batch]), digest, out, code=CODE)
        assert len(pd.read_parquet(out)) == 1


def test_a_batch_job_records_its_axis_columns_from_the_config_that_ran(conf, tmp_path, monkeypatch):
    import pandas as pd

    from pipelines.jobs import simulate_batch

    main, digests = planned_study(conf, tmp_path, monkeypatch)
    batch = next(b for b, ids in main.batches("gears").items() if ids == ("driveline.gear_ratio=6",))
    out = str(tmp_path / "b.parquet")
    simulate_batch.run(conf, "gears", batch, ["driveline.gear_ratio=6"], digests[batch], out, code=CODE)
    value = pd.read_parquet(out)["driveline.gear_ratio"].iloc[0]
    assert (value, type(value).__name__) == (6.0, "float64")  # the study file says 6 (int); the config holds 6.0


def test_a_batch_job_without_its_plan_file_resolves_its_points_and_runs_the_same(conf, tmp_path, monkeypatch):
    import pandas as pd

    from pipelines.jobs import simulate_batch

    main, digests = planned_study(conf, tmp_path, monkeypatch)
    batch, digest = next(iter(digests.items()))
    points = list(main.batches("gears")[batch])
    handed, resolved = str(tmp_path / "handed.parquet"), str(tmp_path / "resolved.parquet")
    simulate_batch.run(conf, "gears", batch, points, digest, handed, code=CODE)
    simulate_batch.run(conf, "gears", batch, points, digest, resolved, code="another-code")  # no such plan file
    pd.testing.assert_frame_equal(pd.read_parquet(handed), pd.read_parquet(resolved))
