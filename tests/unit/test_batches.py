"""Points into batches: stable groups as a study grows, sizes from the scenario's cost, the study's override."""

import hashlib
import os
import shutil

import pytest

from pipelines.core import progress
from pipelines.planning import batches, plan
from pipelines.planning.meter import Meter
from pipelines.studies.study import Point, Study
from tests.helpers import ROOT


def study(n, batch_size=None, outputs="summary"):
    points = tuple(Point(id=f"vehicle.mass_kg={200 + i}", values={"vehicle.mass_kg": 200 + i}) for i in range(n))
    return Study(
        name="grid",
        path="conf/study/grid.yaml",
        description="",
        scenario="reference",
        mode="product",
        axes={"vehicle.mass_kg": [p.values["vehicle.mass_kg"] for p in points]},
        points=points,
        outputs=outputs,
        batch_size=batch_size,
    )


def test_the_prefix_bits_change_only_by_2x_jumps_of_the_study():
    assert [batches.prefix_bits(n, 100) for n in (1, 100, 101, 200, 201, 1600, 1601)] == [0, 0, 1, 1, 2, 4, 5]


def test_a_batch_is_named_by_the_hex_digits_its_hash_bits_start():
    ids = [f"vehicle.mass_kg={m}" for m in range(200, 300)]
    digests = {p: hashlib.sha256(p.encode()).hexdigest() for p in ids}
    assert {batches.batch_of(p, 0) for p in ids} == {"all"}
    assert all(batches.batch_of(p, 1) == ("8" if int(digests[p][0], 16) >= 8 else "0") for p in ids)
    assert all(batches.batch_of(p, 4) == digests[p][0] for p in ids)  # whole hex digits: the digits themselves
    assert all(batches.batch_of(p, 8) == digests[p][:2] for p in ids)
    assert {batches.batch_of(p, 5) for p in ids} <= {f"{d:x}{e}" for d in range(16) for e in "08"}


def test_each_batch_of_the_next_jump_holds_points_of_one_batch_of_the_last():
    s = study(300)
    coarse, fine = batches.group(s, 100), batches.group(s, 50)
    where = {p: b for b, ids in coarse.items() for p in ids}
    assert len(fine) == 2 * len(coarse)
    assert all(len({where[p] for p in ids}) == 1 for ids in fine.values())


def test_batch_grouping_is_stable_when_points_are_added():
    before = batches.group(study(1000), 100)
    after = batches.group(study(1500), 100)  # same prefix length: 1000 and 1500 are both within 16 x 100
    where = {p: b for b, ids in after.items() for p in ids}
    assert all(where[p] == b for b, ids in before.items() for p in ids)
    # only batches that gained a point differ
    assert {b for b in after if after[b] != before.get(b)} == {where[p.id] for p in study(1500).points[1000:]}


def test_every_point_is_in_exactly_one_batch_and_batches_keep_study_order():
    s = study(500)
    groups = batches.group(s, 50)
    flat = [p for ids in groups.values() for p in ids]
    assert sorted(flat) == sorted(p.id for p in s.points) and len(flat) == len(set(flat))
    order = {p.id: i for i, p in enumerate(s.points)}
    assert all([order[p] for p in ids] == sorted(order[p] for p in ids) for ids in groups.values())


SETTINGS = {
    "target_job_s": 60.0,
    "share_cores": 2,
    "min_split_s": 20.0,
    "point_fixed_s": 0.02,
    "cost_per_simulated_s": 6e-5,
    "timeseries_cost_per_row_s": 2e-6,
}


def test_the_batch_size_comes_from_the_target_job_time_unless_the_study_sets_it():
    settings = SETTINGS
    assert batches.batch_size(study(2000), 1000.0, 0.1, settings) == int(60 / (0.02 + 0.06))
    assert batches.batch_size(study(10), 14400.0, 1.0, settings) < batches.batch_size(study(10), 1000.0, 0.1, settings)
    assert batches.batch_size(study(10, outputs="timeseries"), 1000.0, 0.1, settings) < batches.batch_size(
        study(10), 1000.0, 0.1, settings
    )
    assert batches.batch_size(study(10, batch_size=7), 1000.0, 0.1, settings) == 7


def test_a_long_study_is_split_over_the_share_cores():
    # 57 points of 4 h at about 0.9 s each: 50 s of work, two batches of at most 29 points, not one
    assert batches.batch_size(study(57), 14400.0, 1.0, SETTINGS) == 29
    assert len(batches.group(study(57), 29)) == 2


def test_a_study_cheaper_than_min_split_s_stays_one_batch():
    # 5 points of 0.08 s: a second job's start-up would cost more than the 0.2 s it takes off the first
    assert len(batches.group(study(5), batches.batch_size(study(5), 1000.0, 0.1, SETTINGS))) == 1


def test_a_scenarios_measured_point_cost_replaces_the_estimate_from_its_duration():
    measured = {**SETTINGS, "scenario_point_s": {"reference": 5.0}}
    assert batches.point_cost_s(1000.0, 0.1, "summary", measured, "reference") == 5.0
    assert batches.point_cost_s(1000.0, 0.1, "summary", measured, "to_cutoff") == 0.02 + 0.06


@pytest.mark.project  # plans every study of the paper
def test_the_projects_studies_plan_without_composing_a_point(monkeypatch):
    calls = []
    monkeypatch.setattr(plan.Resolver, "resolve", lambda self, s, p: calls.append(s.name))
    the_plan = plan.Plan.load(os.path.join(ROOT, "conf"))
    assert {n: len(the_plan.batches(n)) for n in the_plan.studies} == {
        "battery_config": 1,
        "gear_ratio": 1,
        "reference": 1,
        "vehicle_mass": 1,
        "sensitivity_vehicle": 2,
        "soc_estimation": 1,
        "soc_estimation_trace": 1,
        "balancing_rest": 1,
        "balancing_to_cutoff": 1,
        "thermal_pack_size": 1,
        "acceleration_surfaces": 1,
        "gear_acceleration": 1,
        "gear_endurance": 2,
        "gear_hill_climb": 2,
        "gear_operating_points": 1,
        "gear_acceleration_tc": 1,
        "gear_endurance_tc": 2,
        "gear_hill_climb_tc": 2,
        "track_lap": 1,
        "track_gear_endurance": 2,
        "track_gear_lap": 1,
        "track_mass_endurance": 1,
        "track_modules_endurance": 1,
        "track_pace_endurance": 1,
    }
    assert the_plan.point_files("reference") == [
        "results/reference/base/timeseries.parquet",
        "results/reference/base/config.yaml",
    ]
    assert calls == []


def test_planning_one_study_composes_only_its_points(tmp_path):
    conf = tmp_path / "conf"
    shutil.copytree(os.path.join(ROOT, "conf"), conf)
    the_plan = plan.Plan.load(str(conf))
    resolved = []
    real = the_plan._resolver.resolve
    the_plan._resolver.resolve = lambda s, p: resolved.append(s.name) or real(s, p)
    the_plan.batch_digest("vehicle_mass", "all")
    assert resolved == ["vehicle_mass"] * 5


def test_progress_names_points_done_the_rate_and_the_time_left(tmp_path, caplog):
    now = [0.0]
    caplog.set_level("INFO", logger="progress")
    meter = progress.Progress("grid", "a", 10, 20, ["a", "b"], every_s=5.0, results=str(tmp_path), clock=lambda: now[0])
    now[0] = 10.0
    meter.step(5)
    assert (
        "5/10 points of batch a, 0.50 points/s, ETA 10s; study grid: 5/20 points, 0.50 points/s, ETA 30s" in caplog.text
    )


def test_the_study_rate_counts_a_batch_at_its_last_point(tmp_path, caplog):
    now = [0.0]
    caplog.set_level("INFO", logger="progress")
    meter = progress.Progress("grid", "a", 10, 20, ["a", "b"], every_s=5.0, results=str(tmp_path), clock=lambda: now[0])
    now[0] = 10.0
    meter.step(10)
    assert (
        "10/10 points of batch a, 1.00 points/s, ETA 0s; study grid: 10/20 points, 1.00 points/s, ETA 10s"
        in caplog.text
    )


@pytest.mark.project  # plans every study of the paper
def test_a_batchs_priority_is_its_estimated_cpu_time_so_the_longest_start_first():
    the_plan = plan.Plan.load(os.path.join(ROOT, "conf"))
    groups = the_plan.batches("gear_endurance")  # 57 points of 4 h on the hilly lap, in two batches
    endurance = the_plan.batch_priority("gear_endurance", max(groups, key=lambda b: len(groups[b])))
    cost = the_plan.settings["scenario_point_s"]["endurance_lap_4h"]  # conf/sweep.yaml's measured cost of a point
    assert endurance == round(max(len(ids) for ids in groups.values()) * cost)
    assert all(
        endurance > the_plan.batch_priority("sensitivity_vehicle", b) for b in the_plan.batches("sensitivity_vehicle")
    )
    assert the_plan.batch_priority("reference", "all") >= 1


def test_a_batch_jobs_request_is_sized_from_its_points_and_scenario_unless_the_study_sets_it(tmp_path):
    settings = plan.Plan.load(os.path.join(ROOT, "conf")).settings
    jobs = settings["jobs"]
    small = batches.job_resources(study(10), 10, 1000.0, 0.1, settings)
    assert small == {"runtime": jobs["min_runtime_min"], "mem_mb": small["mem_mb"]}
    assert jobs["batch_mem_mb"] < small["mem_mb"] < jobs["batch_mem_mb"] + 20  # 10,001 recorded rows
    big = batches.job_resources(study(2000), 2000, 14400.0, 0.1, settings)  # 2000 four-hour runs
    assert big["runtime"] > small["runtime"] and big["mem_mb"] > small["mem_mb"]
    estimate = jobs["startup_s"] + 2000 * batches.point_cost_s(14400.0, 0.1, "summary", settings)
    assert big["runtime"] * 60 >= jobs["runtime_factor"] * estimate  # asked with the factor's margin
    cells = batches.job_resources(study(10, outputs="cells"), 10, 1000.0, 0.1, settings)
    assert cells["mem_mb"] > small["mem_mb"] + 500  # every cell of 10,001 rows
    own = study(10)
    own.resources.update(runtime_min=90, mem_mb=4000)
    assert batches.job_resources(own, 10, 1000.0, 0.1, settings) == {"runtime": 90, "mem_mb": 4000}


def test_a_study_file_sets_its_batch_jobs_resources_and_a_bad_one_is_refused(tmp_path):
    from pipelines.studies.reader import read_study
    from pipelines.studies.study import StudyError

    conf = tmp_path / "conf"
    shutil.copytree(os.path.join(ROOT, "conf"), conf)
    path = conf / "study" / "big.yaml"
    path.write_text("scenario: reference\nresources:\n  mem_mb: 3000\naxes:\n  vehicle.mass_kg: 250, 290\n")
    the_plan = plan.Plan.load(str(conf))
    assert the_plan.studies["big"].resources == {"mem_mb": 3000}
    request = the_plan.batch_resources("big", "all")
    assert request["mem_mb"](None) == 3000 and request["runtime"](None) == the_plan.settings["jobs"]["min_runtime_min"]
    for text, message in (
        ("resources:\n  mem_mb: 0\n", "resources.mem_mb=0: expected a value >= 1"),
        ("resources:\n  memory_mb: 10\n", "resources.memory_mb: not a config key"),
    ):
        path.write_text(f"scenario: reference\n{text}axes:\n  vehicle.mass_kg: 250\n")
        with pytest.raises(StudyError, match=message.replace(".", r"\.").replace("(", r"\(")):
            read_study(str(path), str(conf))


def test_a_target_naming_no_study_is_refused_naming_it_with_a_did_you_mean_and_the_studies():
    the_plan = plan.Plan.load(os.path.join(ROOT, "conf"))
    refused = []
    the_plan.on_error = refused.append  # the Snakefile's: it exits with the message
    with pytest.raises(plan.StudyError) as err:
        the_plan.batch_files("gear_ratoi")  # results/gear_ratoi/summary.parquet's input function
    assert refused == [err.value]
    assert str(err.value).startswith(
        "no study 'gear_ratoi': no file conf/study/gear_ratoi.yaml (did you mean gear_ratio?); expected one of "
        "['acceleration_surfaces', "
    ), err.value
    assert "gear_ratoi" not in the_plan.studies and the_plan.studies.get("gear_ratoi") is None


def test_the_study_rate_holds_when_one_batch_ends_and_the_next_has_done_no_point_yet(tmp_path, caplog):
    now = [1000.0]
    caplog.set_level("INFO", logger="progress")
    first = progress.Progress("grid", "a", 10, 20, ["a", "b"], every_s=5.0, results=str(tmp_path), clock=lambda: now[0])
    now[0] = 1010.0
    first.step(10)  # batch a: 1 point/s, done
    caplog.clear()
    now[0] = 1011.0
    progress.Progress("grid", "b", 10, 20, ["a", "b"], every_s=5.0, results=str(tmp_path), clock=lambda: now[0])
    assert "study grid: 10/20 points, 1.00 points/s, ETA 10s" in caplog.text  # not 0 points/s, ETA ?


def _batch_file(path, digest, points):
    import json

    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pa.table({"point": [p for p, _ in points], "config_digest": [d for _, d in points]})
    meta = {batches.META_DIGEST: digest, batches.META_BASES: json.dumps({}), batches.META_CODE: "code"}
    pq.write_table(table.replace_schema_metadata({k.encode(): v.encode() for k, v in meta.items()}), str(path))


def test_an_unchanged_batch_is_judged_from_its_footer_without_reading_its_points(tmp_path, monkeypatch):
    import pyarrow.parquet as pq

    s = study(2, batch_size=2)
    groups = batches.group(s, 2)
    ((bid, ids),) = groups.items()
    _batch_file(tmp_path / "b.parquet", "d1", [(p, "c") for p in ids])
    monkeypatch.setattr(pq, "read_table", lambda *a, **k: pytest.fail("read the points of an unchanged batch"))
    recorded = {bid: batches.read_recorded(str(tmp_path / "b.parquet"))}
    assert batches.changes(s, groups, {bid: "d1"}, {}, "code", recorded) is None


def test_a_changed_batch_names_the_points_added_since_its_outputs(tmp_path):
    s = study(2, batch_size=2)
    groups = batches.group(s, 2)
    ((bid, ids),) = groups.items()
    _batch_file(tmp_path / "b.parquet", "d1", [(ids[0], "c")])
    recorded = {bid: batches.read_recorded(str(tmp_path / "b.parquet"))}
    line = batches.changes(s, groups, {bid: "d2"}, {}, "code", recorded)
    assert line == "study grid: 1 of 1 batches rerun, changed since their outputs: 1 point(s) added, 0 dropped"


def test_composing_first_asks_for_the_scenario_and_each_point_base_of_the_studies_not_planned(tmp_path, monkeypatch):
    from model import composition

    conf = tmp_path / "conf"
    shutil.copytree(os.path.join(ROOT, "conf"), conf)
    the_plan = plan.Plan.load(str(conf))
    asked = []
    monkeypatch.setattr(composition, "compose_bases", lambda conf_dir, bases, workers: asked.append(bases) or 0)
    the_plan.compose_bases(2, studies=["acceleration_surfaces"])
    the_plan.compose_bases(2, studies=["acceleration_surfaces"], points=False)
    surfaces = ["paper", "dry_asphalt", "wet_asphalt", "dry_dirt", "loose_gravel", "sand", "mud", "snow", "ice"]
    assert asked[0] == [["scenario=acceleration"]] + [["scenario=acceleration", f"surface={s}"] for s in surfaces]
    assert asked[1] == [["scenario=acceleration"]]


def test_the_hook_before_planning_is_asked_again_until_it_answers_anything_but_false(tmp_path):
    conf = tmp_path / "conf"
    shutil.copytree(os.path.join(ROOT, "conf"), conf)
    the_plan = plan.Plan.load(str(conf))
    answers = [False, None]
    the_plan.before_planning = lambda: answers.pop(0)
    the_plan.batch_digest("vehicle_mass", "all")  # its scenario's timing, then its points: asked twice
    the_plan.batch_digest("gear_ratio", "all")  # answered: not asked again
    assert answers == [] and the_plan.before_planning is None


def test_a_footer_found_up_to_date_is_not_read_again_until_its_file_changes(tmp_path, monkeypatch):
    record, path = str(tmp_path / "footers.json"), str(tmp_path / "b.parquet")
    _batch_file(path, "d1", [("p", "c")])
    first = batches.Footers(record)
    assert first.recorded(path, "d1", "code").digest == "d1"
    first.save()
    read = batches.read_recorded
    monkeypatch.setattr(batches, "read_recorded", lambda p: pytest.fail("read a footer kept unchanged"))
    kept = batches.Footers(record).recorded(path, "d1", "code")
    assert (kept.digest, kept.code_digest) == ("d1", "code")
    monkeypatch.setattr(batches, "read_recorded", read)
    _batch_file(path, "d2", [("p", "c")])  # written again: another size or time
    os.utime(path, ns=(1, 1))
    assert batches.Footers(record).recorded(path, "d2", "code").digest == "d2"


def test_a_footer_planned_with_another_digest_or_code_is_read_whole(tmp_path, monkeypatch):
    record, path = str(tmp_path / "footers.json"), str(tmp_path / "b.parquet")
    _batch_file(path, "d1", [("p", "c")])
    footers = batches.Footers(record)
    footers.recorded(path, "d1", "code")
    footers.save()
    calls = []
    read = batches.read_recorded
    monkeypatch.setattr(batches, "read_recorded", lambda p: calls.append(p) or read(p))
    assert batches.Footers(record).recorded(path, "d2", "code").points == {"p": "c"}  # the points, to name them
    assert batches.Footers(record).recorded(path, "d1", "other-code").code_digest == "code"
    assert calls == [path, path]


def test_a_damaged_footer_record_reads_every_footer(tmp_path):
    record, path = tmp_path / "footers.json", str(tmp_path / "b.parquet")
    _batch_file(path, "d1", [("p", "c")])
    record.write_text("{not json")
    assert batches.Footers(str(record)).recorded(path, "d1", "code").digest == "d1"
    assert batches.Footers(str(record)).recorded(str(tmp_path / "absent.parquet"), "d1", "code") is None


def test_the_planner_meter_says_nothing_of_work_shorter_than_its_first_interval(capsys):
    now = [0.0]
    meter = Meter("planning study grid: points checked", 1000, clock=lambda: now[0])
    for done in range(0, 1001, 100):
        now[0] = done / 1000  # 1 s in all, the first line due at 2 s
        meter.step(done)
    meter.end()
    assert capsys.readouterr().err == ""


def test_the_planner_meter_names_the_count_the_rate_and_the_time_left_then_the_time_taken(capsys):
    now = [0.0]
    meter = Meter("planning study grid: points checked", 10_000, clock=lambda: now[0])
    for done in range(0, 10_001, 500):
        now[0] = done / 1000  # 1000 points/s: 10 s
        meter.step(done)
    meter.end()
    lines = capsys.readouterr().err.splitlines()
    assert lines[0] == "planning study grid: points checked: 2000/10000, 1000/s, ETA 8s"
    assert lines[1].startswith("planning study grid: points checked: 4000/10000")  # every 2 s
    assert lines[-1] == "planning study grid: points checked: 10000/10000 in 10.0 s"
