"""The Snakemake workflow: its DAG, a tiny study end to end, reruns, and refusal of bad study files."""

import base64
import json
import os
import platform
import re
import shutil
import subprocess
import sys

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest

from model.io import read_metadata
from model.schema import read_yaml
from pipelines.core import numerics, provenance
from pipelines.jobs import aggregate
from pipelines.planning import plan
from pipelines.planning.plan import PAPER_TABLES, SCOPE_FIGURES
from tests.helpers import CONFIGS, ROOT, batch_jobs, paper_subset, planned_jobs, published_studies, snakemake

PROJECT = os.path.join(CONFIGS, "tiny_project")  # the built project's studies (README.md there)
BUILT = [
    *(f"results/{name}/summary.parquet" for name in ("tiny", "motors", "many", "sums", "series", "cells")),
    "report/figures/study_tiny.png",
    "report/tables/study_tiny.csv",
]


@pytest.fixture
def conf(tiny_conf):
    """conf/ with only the studies a test writes (tests/conftest.py): the same rules over a small plan."""
    return tiny_conf


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """The tiny project (tests/configs/tiny_project/), built by one Snakemake call once per test process; a
    function that puts it back as built (every file's bytes and modification time) and gives its work and
    conf folders. Always at the same place: Snakemake records the conf/ files a job read by their paths."""
    root = tmp_path_factory.mktemp("tiny_project")
    place, pristine = root / "project", root / "pristine"
    conf = paper_subset(place / "conf", published_studies())
    scenario = conf / "scenario" / "reference.yaml"
    duration = float(read_yaml(os.path.join(PROJECT, "project.yaml"))["duration_s"])
    scenario.write_text(re.sub(r"duration_s: [0-9.]+", f"duration_s: {duration!r}", scenario.read_text()))
    for study in os.listdir(os.path.join(PROJECT, "study")):
        shutil.copy(os.path.join(PROJECT, "study", study), conf / "study" / study)
    run = snakemake(place / "work", *BUILT, conf=conf)
    assert run.returncode == 0, run.stderr
    shutil.copytree(place, pristine, symlinks=True)  # copy2: the modification times too

    def restore():
        shutil.rmtree(place)
        shutil.copytree(pristine, place, symlinks=True)
        return place / "work", place / "conf"

    return restore


def edit(path, old, new):
    """Replace `old` by `new` in a file, which must hold `old`."""
    text = path.read_text()
    assert old in text, (path, old)
    path.write_text(text.replace(old, new))


@pytest.mark.project  # the whole paper's DAG
def test_dry_run_plans_one_simulation_per_batch_covering_every_study_point(tmp_path, paper_plan_cache):
    run = snakemake(paper_plan_cache(tmp_path / "work"), "-n")
    assert run.returncode == 0, run.stderr
    the_plan = plan.Plan.load(os.path.join(ROOT, "conf"))
    reported = the_plan.reported  # in_report: false runs only when named
    jobs = planned_jobs(run.stdout)
    assert batch_jobs(run.stdout) == sum(len(the_plan.batches(s)) for s in reported)
    for name, study in the_plan.studies.items():
        in_batches = [p for ids in the_plan.batches(name).values() for p in ids]
        assert sorted(in_batches) == sorted(p.id for p in study.points)
    assert jobs["aggregate_study"] == jobs["study_report"] == len(reported)
    assert jobs["scope_figures"] == jobs["paper_tables"] == jobs["report"] == 1


@pytest.mark.project  # the whole paper's DAG
def test_the_workflow_builds_every_table_and_figure_of_the_paper(tmp_path, paper_plan_cache):
    summary = snakemake(paper_plan_cache(tmp_path / "work"), "--summary")
    assert summary.returncode == 0, summary.stderr
    paths = set(re.findall(r"^(\S+)\t", summary.stdout, re.M))
    for name in SCOPE_FIGURES:
        assert f"report/figures/{name}.png" in paths
    for name in PAPER_TABLES:
        assert {f"report/tables/{name}.csv", f"report/tables/{name}.md"} <= paths
    assert "report/README.md" in paths


def test_a_bad_study_file_stops_the_workflow_before_any_job(tmp_path, conf):
    (conf / "study" / "broken.yaml").write_text("axes:\n  vehicle.mass: 240, 300\n")
    run = snakemake(tmp_path / "work", conf=conf)
    assert run.returncode != 0
    assert "Study error: conf/study/broken.yaml: axes.vehicle.mass: not a config key" in run.stdout + run.stderr
    assert not (tmp_path / "work" / "results").exists()


def test_a_tiny_study_runs_end_to_end_and_reruns_only_what_changed(built):
    work, conf = built()
    summary = pd.read_parquet(work / "results" / "tiny" / "summary.parquet")
    assert list(summary["vehicle.mass_kg"]) == [250, 290]
    assert summary["vehicle.mass_kg"].dtype.kind == "f"  # the config's float that ran, not the file's int
    assert list(summary["point"]) == ["vehicle.mass_kg=250", "vehicle.mass_kg=290"]
    assert summary["energy_kwh"].iloc[1] > summary["energy_kwh"].iloc[0]  # heavier costs more
    assert summary["grade_force_15deg_n"].iloc[1] > summary["grade_force_15deg_n"].iloc[0]
    # batch_size 1: each point in its own batch, by its hash's first bit (250's starts 9, batch 8; 290's 1, batch 0;
    # 295's 7, batch 0)
    batch = pd.read_parquet(work / "results" / "tiny" / "batches" / "0.parquet")
    assert list(batch["point"]) == ["vehicle.mass_kg=290"]
    bases = json.loads(read_metadata(str(work / "results" / "tiny" / "batches" / "0.parquet"))["sweep.bases"])
    assert bases["scenario=reference"]["vehicle.mass_kg"] == 270.0  # the base; the point sets 290
    assert not (work / "results" / "tiny" / "vehicle.mass_kg=290").exists()  # outputs: summary
    assert (work / "report" / "figures" / "study_tiny.png").stat().st_size > 10_000

    targets = ["results/tiny/summary.parquet", "report/figures/study_tiny.png", "report/tables/study_tiny.csv"]
    again = snakemake(work, "-n", *targets, conf=conf)
    assert "Nothing to be done" in again.stdout, again.stdout

    edit(conf / "study" / "tiny.yaml", "250, 290", "250, 295")
    dry = snakemake(work, "-n", *targets, conf=conf).stdout
    changed = planned_jobs(dry)
    assert batch_jobs(dry) == changed["simulate_batch"] == 1  # the new point's batch only; 250 kg is kept
    assert re.findall(r"output: (results/tiny/batches/\w+\.parquet)$", dry, re.M) == ["results/tiny/batches/0.parquet"]
    assert changed["aggregate_study"] == changed["study_report"] == 1


def test_a_changed_list_of_points_reruns_its_aggregate_with_a_short_reason_line(built):
    # 40 point ids as a param would make a reason line of 900 characters; they are handed over in a file
    work, conf = built()
    target = "results/many/summary.parquet"
    assert len(pd.read_parquet(work / target)) == 40
    # A param changed since the summary was made, and nothing else: the record loses its longest param.
    metadata = work / ".snakemake" / "metadata"
    record = next(p for p in metadata.iterdir() if base64.b64decode(p.name).decode() == target)
    doc = json.loads(record.read_text())
    doc["params"].remove(max(doc["params"], key=len))
    record.write_text(json.dumps(doc))
    dry = snakemake(work, "-n", target, conf=conf)
    assert planned_jobs(dry.stdout)["aggregate_study"] == 1, dry.stdout  # the changed param reruns it
    block = re.search(r"^rule aggregate_study:\n((?:    .*\n)+)", dry.stdout, re.M).group(1)
    reason = next(line for line in block.splitlines() if line.strip().startswith("reason:"))
    assert "Params have changed" in reason and len(reason) < 500, reason


def test_changing_a_config_value_reruns_exactly_the_points_that_use_it(built):
    work, conf = built()
    target = "results/tiny/summary.parquet"
    # endurance_4h is used by no point of this study: changing it reruns nothing here.
    edit(conf / "scenario" / "endurance_4h.yaml", "duration_s: 14400.0", "duration_s: 7200.0")
    assert "Nothing to be done" in snakemake(work, "-n", target, conf=conf).stdout
    # the cell table is used by every point: both rerun.
    edit(conf / "battery" / "cell" / "simscape_default.yaml", "capacity_ah: 5.0", "capacity_ah: 5.5")
    assert batch_jobs(snakemake(work, "-n", target, conf=conf).stdout) == 2


def test_a_changed_point_reruns_only_its_batch(built):
    work, conf = built()
    target = "results/motors/summary.parquet"
    losses = conf / "motor" / "pmsm_8p4kw_losses.yaml"  # the second point's motor only
    losses.write_text(losses.read_text() + "rotor_inertia_kg_m2: 0.009\n")
    dry = snakemake(work, "-n", target, conf=conf).stdout
    assert batch_jobs(dry) == 1, dry
    assert re.findall(r"output: (results/motors/batches/\w+\.parquet)$", dry, re.M) == [
        "results/motors/batches/8.parquet"  # the hash of motor=pmsm_8p4kw_losses starts b: its first bit is 1
    ]


def test_a_dry_run_names_the_config_key_that_changed_since_the_outputs(built):
    work, conf = built()
    target = "results/tiny/summary.parquet"
    edit(conf / "battery" / "cell" / "simscape_default.yaml", "capacity_ah: 5.0", "capacity_ah: 5.5")
    vehicle = conf / "vehicle" / "ebaja_atv.yaml"  # the axis' own key: every point sets it, so no change
    vehicle.write_text(re.sub(r"mass_kg: [0-9.]+", "mass_kg: 271.0", vehicle.read_text()))
    dry = snakemake(work, "-n", target, conf=conf)
    assert (
        "study tiny: 2 of 2 batches rerun, changed since their outputs: battery.cell.capacity_ah 5.0 -> 5.5"
        in dry.stderr
    ), dry.stderr
    assert "vehicle.mass_kg" not in dry.stderr
    assert len(dry.stdout) + len(dry.stderr) < 20_000  # no config dumps


def test_a_target_of_one_study_does_not_compose_another(built):
    work, conf = built()
    # Its study file reads well; only composing its points would find the bad value.
    (conf / "study" / "other.yaml").write_text("scenario: reference\naxes:\n  vehicle.mass_kg: -5, 10\n")
    assert snakemake(work, "-n", "results/tiny/summary.parquet", conf=conf).returncode == 0
    whole = snakemake(work, "-n", conf=conf)
    assert whole.returncode != 0
    assert "Study error: conf/study/other.yaml: point vehicle.mass_kg=-5" in whole.stdout + whole.stderr


def test_every_parquet_output_carries_its_provenance(built):
    work, _ = built()
    for path in [
        work / "results" / "series" / "vehicle.mass_kg=250" / "timeseries.parquet",
        work / "results" / "series" / "batches" / "all.parquet",
        work / "results" / "series" / "summary.parquet",
    ]:
        p = json.loads(read_metadata(str(path))["provenance"])
        assert re.fullmatch(r"[0-9a-f]{40}", p["code"]["git_commit"])
        assert isinstance(p["code"]["git_dirty"], bool)
        assert p["code"]["model_digest"] == provenance.model_digest()
        assert p["packages"]["numpy"] == np.__version__ and p["packages"]["python"] == platform.python_version()
    log = work / "results" / "logs" / "simulate_batch" / "series" / "all.log"
    assert "1/1 points of batch all" in log.read_text()


def test_the_jobs_run_numpy_without_the_simd_targets_conf_repro_disables(built):
    work, conf = built()
    configured = read_yaml(str(conf / "repro.yaml"))["numpy_disabled_simd"]
    p = json.loads(read_metadata(str(work / "results" / "series" / "batches" / "all.parquet"))["provenance"])
    assert p["numpy_disabled_cpu_features"] == " ".join(numerics.disabled_for_numpy(configured))
    assert p["cpu"]["numpy_simd"] and not set(configured) & set(p["cpu"]["numpy_simd"].split())


def test_the_workflow_refuses_to_run_jobs_that_would_import_another_copy_of_the_model(tmp_path):
    other = tmp_path / "other_checkout"
    (other / "model").mkdir(parents=True)
    (other / "model" / "__init__.py").write_text("")
    run = subprocess.run(
        [sys.executable, "-m", "snakemake", "-s", os.path.join(ROOT, "Snakefile"), "-d", str(tmp_path / "work"), "-n"],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": str(other)},
    )
    assert run.returncode != 0
    assert f"imports the project from {other}, not from {ROOT}" in run.stdout + run.stderr


# --------------------------------------------------------------------------
# what a study writes (outputs:)


def test_each_outputs_choice_writes_what_it_says(built):
    work, _ = built()
    files = {
        n: sorted(str(p.relative_to(work / "results" / n)) for p in (work / "results" / n).rglob("*") if p.is_file())
        for n in ("sums", "series", "cells")
    }
    point = "vehicle.mass_kg=250"
    assert files["sums"] == ["batches/all.parquet", "summary.parquet"]
    assert files["series"] == [
        "batches/all.parquet",
        "summary.parquet",
        f"{point}/config.yaml",
        f"{point}/timeseries.parquet",
    ]
    assert files["cells"] == [
        "batches/all.parquet",
        "summary.parquet",
        f"{point}/cells.parquet",
        f"{point}/config.yaml",
        f"{point}/timeseries.parquet",
    ]
    series = pd.read_parquet(work / "results" / "series" / point / "timeseries.parquet")
    assert list(series["time_s"]) == pytest.approx(np.arange(0.0, 61.0, 1.0))  # every 1 s, not 0.1 s
    cells = pd.read_parquet(work / "results" / "cells" / point / "cells.parquet")
    assert len(cells) == 601 * 320  # every cell at every output step
    assert pd.read_parquet(work / "results" / "sums" / "summary.parquet")["energy_kwh"].iloc[0] == pytest.approx(
        pd.read_parquet(work / "results" / "series" / "summary.parquet")["energy_kwh"].iloc[0]
    )


# --------------------------------------------------------------------------
# damaged outputs


def test_a_damaged_output_is_removed_and_rebuilt_by_the_next_run(built):
    work, conf = built()
    point = work / "results" / "series" / "vehicle.mass_kg=250"
    damaged = [
        point / "timeseries.parquet",
        work / "results" / "series" / "batches" / "all.parquet",
        work / "results" / "series" / "summary.parquet",
    ]
    for path in damaged:
        path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])  # as a full disk or a cut copy leaves it

    rerun = snakemake(work, "results/series/summary.parquet", conf=conf)
    assert rerun.returncode == 0, rerun.stderr
    for path in damaged:
        assert f"removed a damaged output: {path.relative_to(work)} (" in rerun.stderr, rerun.stderr
    assert "this call rebuilds" not in rerun.stderr  # a call with a target has no rule all to rebuild all
    pq.read_metadata(point / "timeseries.parquet")
    assert "mass_kg: 250.0" in (point / "config.yaml").read_text()
    assert list(pd.read_parquet(work / "results" / "series" / "summary.parquet")["vehicle.mass_kg"]) == [250]


def test_a_damaged_output_that_cannot_be_removed_stops_the_run_naming_it_and_the_fix(tmp_path, monkeypatch):
    summary = tmp_path / "summary.json"
    summary.write_text('{"point": "vehicle.mass_kg=2')

    def refuse(path):
        raise PermissionError(13, "Permission denied", path)

    monkeypatch.setattr(os, "remove", refuse)
    with pytest.raises(plan.DamagedOutput) as err:
        plan.remove_damaged([str(summary)])
    assert str(err.value).startswith(f"{summary}: a damaged output (")
    assert "cannot be removed (Permission denied); delete it by hand and run snakemake again" in str(err.value)


def test_a_batch_table_damaged_during_a_run_is_named_with_the_fix_where_it_is_read(tmp_path):
    batch = tmp_path / "all.parquet"
    batch.write_bytes(b"PAR1 cut short")
    with pytest.raises(
        ValueError,
        match=re.escape(f"{batch}: not a readable batch table (")
        + ".*"
        + "delete it and run snakemake again, which rebuilds it",
    ):
        aggregate.summary_table([str(batch)], ["vehicle.mass_kg=250"], ["vehicle.mass_kg"])
