"""The Snakemake workflow: its DAG, a tiny study end to end, reruns, and refusal of bad study files."""

import json
import os
import platform
import re
import shutil
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
from conftest import ROOT

import pyarrow.parquet as pq

from model.io import read_metadata
from pipelines import aggregate, plan, provenance, studies
from pipelines.plan import PAPER_TABLES, SCOPE_FIGURES


def snakemake(workdir, *args, conf=None):
    cmd = [sys.executable, "-m", "snakemake", "-s", os.path.join(ROOT, "Snakefile"), "-d", str(workdir),
           "--cores", "2", *args]
    if conf is not None:
        cmd += ["--config", f"conf={conf}"]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600)


def planned_jobs(stdout):
    """rule -> count from the job stats table of a dry run."""
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)$", stdout, re.M)}


@pytest.fixture
def conf(tmp_path):
    target = tmp_path / "conf"
    shutil.copytree(os.path.join(ROOT, "conf"), target)
    return target


def test_dry_run_plans_one_simulation_per_study_point(tmp_path):
    run = snakemake(tmp_path / "work", "-n")
    assert run.returncode == 0, run.stderr
    all_studies, _ = studies.load(os.path.join(ROOT, "conf"))
    reported = {n: s for n, s in all_studies.items() if s.in_report}   # in_report: false runs only when named
    jobs = planned_jobs(run.stdout)
    assert jobs["simulate_point"] == sum(len(s.points) for s in reported.values())
    assert jobs["aggregate_study"] == jobs["study_report"] == len(reported)
    assert jobs["scope_figures"] == jobs["paper_tables"] == jobs["report"] == 1


def test_the_workflow_builds_every_table_and_figure_of_the_paper(tmp_path):
    summary = snakemake(tmp_path / "work", "--summary")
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


def test_a_tiny_study_runs_end_to_end_and_reruns_only_what_changed(tmp_path, conf):
    (conf / "study" / "tiny.yaml").write_text(
        "description: Two masses\nscenario: reference\naxes:\n  vehicle.mass_kg: 250, 290\n")
    work = tmp_path / "work"
    targets = ["results/tiny/summary.parquet", "report/figures/study_tiny.png", "report/tables/study_tiny.csv"]
    run = snakemake(work, *targets, conf=conf)
    assert run.returncode == 0, run.stderr

    summary = pd.read_parquet(work / "results" / "tiny" / "summary.parquet")
    assert list(summary["vehicle.mass_kg"]) == [250, 290]
    assert summary["vehicle.mass_kg"].dtype.kind == "i"
    assert list(summary["point"]) == ["vehicle.mass_kg=250", "vehicle.mass_kg=290"]
    assert summary["energy_kwh"].iloc[1] > summary["energy_kwh"].iloc[0]   # heavier costs more
    assert summary["grade_force_15deg_n"].iloc[1] > summary["grade_force_15deg_n"].iloc[0]
    point = work / "results" / "tiny" / "vehicle.mass_kg=290"
    assert "mass_kg: 290.0" in read_metadata(str(point / "timeseries.parquet"))["model.config"]
    assert json.loads((point / "summary.json").read_text())["point"] == "vehicle.mass_kg=290"
    assert (work / "report" / "figures" / "study_tiny.png").stat().st_size > 10_000

    again = snakemake(work, "-n", *targets, conf=conf)
    assert "Nothing to be done" in again.stdout, again.stdout

    (conf / "study" / "tiny.yaml").write_text(
        "description: Two masses\nscenario: reference\naxes:\n  vehicle.mass_kg: 250, 295\n")
    changed = planned_jobs(snakemake(work, "-n", *targets, conf=conf).stdout)
    assert changed["simulate_point"] == 1   # the new point only; 250 kg is kept
    assert changed["aggregate_study"] == changed["study_report"] == 1


def test_changing_a_config_value_reruns_exactly_the_points_that_use_it(tmp_path, conf):
    (conf / "study" / "tiny.yaml").write_text("scenario: reference\naxes:\n  vehicle.mass_kg: 250, 290\n")
    work = tmp_path / "work"
    target = "results/tiny/summary.parquet"
    assert snakemake(work, target, conf=conf).returncode == 0
    # endurance_4h is used by no point of this study: changing it reruns nothing here.
    scenario = conf / "scenario" / "endurance_4h.yaml"
    scenario.write_text(scenario.read_text().replace("duration_s: 14400.0", "duration_s: 7200.0"))
    assert "Nothing to be done" in snakemake(work, "-n", target, conf=conf).stdout
    # the cell table is used by every point: both rerun.
    cell = conf / "battery" / "cell" / "simscape_default.yaml"
    cell.write_text(cell.read_text().replace("capacity_ah: 5.0", "capacity_ah: 5.5"))
    assert planned_jobs(snakemake(work, "-n", target, conf=conf).stdout)["simulate_point"] == 2


def test_every_parquet_output_carries_its_provenance(tmp_path, conf):
    (conf / "study" / "tiny.yaml").write_text("scenario: reference\naxes:\n  vehicle.mass_kg: 250\n")
    work = tmp_path / "work"
    assert snakemake(work, "results/tiny/summary.parquet", conf=conf).returncode == 0
    for path in [work / "results" / "tiny" / "vehicle.mass_kg=250" / "timeseries.parquet",
                 work / "results" / "tiny" / "summary.parquet"]:
        p = json.loads(read_metadata(str(path))["provenance"])
        assert re.fullmatch(r"[0-9a-f]{40}", p["code"]["git_commit"])
        assert isinstance(p["code"]["git_dirty"], bool)
        assert p["code"]["model_digest"] == provenance.model_digest()
        assert p["packages"]["numpy"] == np.__version__ and p["packages"]["python"] == platform.python_version()
    assert (work / "results" / "logs" / "simulate_point" / "tiny" / "vehicle.mass_kg=250.log").exists()


def test_the_workflow_refuses_to_run_jobs_that_would_import_another_copy_of_the_model(tmp_path):
    other = tmp_path / "other_checkout"
    (other / "model").mkdir(parents=True)
    (other / "model" / "__init__.py").write_text("")
    run = subprocess.run([sys.executable, "-m", "snakemake", "-s", os.path.join(ROOT, "Snakefile"),
                          "-d", str(tmp_path / "work"), "-n"], capture_output=True, text=True,
                         env={**os.environ, "PYTHONPATH": str(other)})
    assert run.returncode != 0
    assert f"imports the project from {other}, not from {ROOT}" in run.stdout + run.stderr


# --------------------------------------------------------------------------
# damaged outputs


@pytest.fixture
def short_tiny(conf):
    """conf/ with a one-point study in a 60 s reference scenario."""
    scenario = conf / "scenario" / "reference.yaml"
    scenario.write_text(re.sub(r"duration_s: [0-9.]+", "duration_s: 60.0", scenario.read_text()))
    (conf / "study" / "tiny.yaml").write_text("scenario: reference\naxes:\n  vehicle.mass_kg: 250\n")
    return conf


def test_a_damaged_output_is_removed_and_rebuilt_by_the_next_run(tmp_path, short_tiny):
    work = tmp_path / "work"
    assert snakemake(work, "results/tiny/summary.parquet", conf=short_tiny).returncode == 0
    point = work / "results" / "tiny" / "vehicle.mass_kg=250"
    damaged = [point / "timeseries.parquet", point / "summary.json", work / "results" / "tiny" / "summary.parquet"]
    for path in damaged:
        path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])   # as a full disk or a cut copy leaves it

    rerun = snakemake(work, "results/tiny/summary.parquet", conf=short_tiny)
    assert rerun.returncode == 0, rerun.stderr
    for path in damaged:
        assert f"removed a damaged output, its job reruns: {path.relative_to(work)} (" in rerun.stderr, rerun.stderr
    pq.read_metadata(point / "timeseries.parquet")
    assert json.loads((point / "summary.json").read_text())["point"] == "vehicle.mass_kg=250"
    assert list(pd.read_parquet(work / "results" / "tiny" / "summary.parquet")["vehicle.mass_kg"]) == [250]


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


def test_a_point_summary_damaged_during_a_run_is_named_with_the_fix_where_it_is_read(tmp_path):
    summary = tmp_path / "summary.json"
    summary.write_text('{"point": "vehicle.mass_kg=2')
    with pytest.raises(ValueError, match=re.escape(f"{summary}: not valid JSON (") + ".*"
                       + "delete it and run snakemake again, which rebuilds it"):
        aggregate.summary_table([str(summary)], {"vehicle.mass_kg=250": {"vehicle.mass_kg": 250}})
