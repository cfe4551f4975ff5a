"""A tiny Morris sensitivity study through the workflow, from its study file to its indices table."""

import os
import shutil

import pandas as pd
import pytest

from pipelines.repro.check import read_baseline_studies, write_baseline_studies
from tests.helpers import ROOT, planned_jobs, snakemake


@pytest.mark.project  # plans the whole paper's DAG
def test_a_tiny_morris_study_runs_from_its_file_to_its_table(tmp_path):
    conf = tmp_path / "conf"
    shutil.copytree(os.path.join(ROOT, "conf"), conf)
    (conf / "study" / "sensitivity_vehicle.yaml").unlink()
    # its baseline_studies must name study files (Plan.load checks)
    baseline = [s for s in read_baseline_studies(str(conf)) if s != "sensitivity_vehicle"]
    write_baseline_studies(str(conf), baseline)
    (conf / "study" / "tiny.yaml").write_text(
        "description: Tiny screening\nscenario: reference\nin_report: false\n"
        "sensitivity: {method: morris, n: 2, seed: 3, outputs: [energy_kwh, top_speed_kmh]}\n"
        "fixed:\n  sim.duration_s: 60.0\n"
        "bounds:\n  vehicle.mass_kg: [240, 300]\n  driveline.gear_ratio: [6, 10]\n"
    )
    work = tmp_path / "work"
    # Out of the report: the paper rebuild plans none of its jobs.
    everything = planned_jobs(snakemake(work, "-n", conf=conf).stdout)
    # every study of conf/study/ in the report: not tiny, nor any other with in_report: false
    reported = sum("in_report: false" not in p.read_text() for p in (conf / "study").glob("*.yaml"))
    assert "sensitivity_report" not in everything and everything["study_report"] == reported

    run = snakemake(work, "sensitivity", conf=conf)
    assert run.returncode == 0, run.stderr
    table = pd.read_csv(work / "report" / "tables" / "sensitivity_tiny.csv")
    # the indices, then whether the sample resolves them and the n that would (pipelines/analysis/sensitivity.py)
    assert list(table.columns) == ["output", "axis", "mu_star", "mu_star_conf", "sigma", "mu", "resolved", "n_needed"]
    assert list(zip(table["output"], table["axis"], strict=True)) == [
        ("energy_kwh", "vehicle.mass_kg"),
        ("energy_kwh", "driveline.gear_ratio"),
        ("top_speed_kmh", "vehicle.mass_kg"),
        ("top_speed_kmh", "driveline.gear_ratio"),
    ]
    top = table[table["output"] == "top_speed_kmh"].set_index("axis")["mu_star"]
    assert top["driveline.gear_ratio"] > top["vehicle.mass_kg"]  # the gear sets the top speed at the speed limit
    summary = pd.read_parquet(work / "results" / "tiny" / "summary.parquet")
    assert list(summary["point"]) == [f"i={i:04d}" for i in range(6)]
    assert (summary["duration_s"] == 60.0).all()  # the fixed block reached every point
    assert (work / "report" / "figures" / "sensitivity_tiny.png").stat().st_size > 10_000
    assert "| energy_kwh | vehicle.mass_kg |" in (work / "report" / "tables" / "sensitivity_tiny.md").read_text()

    # In the report (the default), rule all builds its indices too.
    text = (conf / "study" / "tiny.yaml").read_text().replace("in_report: false\n", "")
    (conf / "study" / "tiny.yaml").write_text(text)
    # a fresh working folder with the plan cache of the first (pipelines/planning/cache.py: keyed by the files'
    # contents, so it replans tiny alone), not every study of the paper composed again
    shutil.copytree(work / ".cache", tmp_path / "fresh" / ".cache")
    jobs = planned_jobs(snakemake(tmp_path / "fresh", "-n", conf=conf).stdout)
    assert jobs["study_report"] == reported + 1 and jobs["sensitivity_report"] == 1
