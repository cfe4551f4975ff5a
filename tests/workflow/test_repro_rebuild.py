"""The reproducibility check on the whole workflow: two clean builds of a short paper that agree byte for
byte, a changed value named, and a user's study added, removed and added to the baseline on purpose."""

import os
import pathlib
import shutil

import pandas as pd
import pytest

from pipelines.repro import check as repro
from tests.helpers import short_paper, snakemake

pytestmark = pytest.mark.project  # clean rebuilds of a short paper, each a few minutes


@pytest.fixture
def short_conf(tmp_path):
    """The short paper (tests/configs/short_paper.yaml): the reference run and the three studies compared with
    the paper, every scenario cut to 60 s; the paper's report rules over them, in a minute or two."""
    return short_paper(tmp_path / "conf")


@pytest.mark.slow
def test_a_clean_rebuild_reproduces_the_accepted_report_and_a_changed_value_is_named(tmp_path, short_conf):
    s = repro.Settings.load(str(short_conf), root=str(tmp_path))
    repro.accept(s, quiet=True)
    assert (tmp_path / "report" / "manifest.json").exists()

    again = repro.check(s, quiet=True)  # a second clean build, byte for byte
    assert again.passed and again.findings == [], repro.summary(again, 8)

    study = short_conf / "study" / "vehicle_mass.yaml"
    study.write_text(study.read_text().replace("285, 300", "285, 310"))
    run = snakemake(s.build, conf=short_conf)
    assert run.returncode == 0, run.stderr
    moved = repro.check(s, rebuild=False)
    assert not moved.passed
    names = {f.name for f in moved.findings if f.fails}
    assert {"figure study_vehicle_mass", "table table5", "table study_vehicle_mass"} <= names
    assert "figure fig7_energy" not in names  # the reference run did not change
    table5 = next(f for f in moved.findings if f.name == "table table5")
    assert any(d.startswith("row 5 (Mass (kg)=300)") for d in table5.details), table5.details
    assert os.path.exists(os.path.join(s.diff, "summary.txt"))
    assert pd.read_csv(tmp_path / "report" / "tables" / "table5.csv").shape[0] == 5


MINE = """description: "A user's own grid"
scenario: reference
mode: product
axes:
  vehicle.mass_kg: 250, 290
  vehicle.drag_coefficient: 0.6, 0.8
"""


def snakemake_in(workdir, conf):
    """The workflow run in a working directory, as a user runs it in the checkout (incremental)."""
    run = snakemake(workdir, conf=conf)
    assert run.returncode == 0, run.stderr


@pytest.mark.slow
def test_a_users_study_is_reported_without_moving_the_baseline_then_removed_then_added_on_purpose(tmp_path, short_conf):
    """Two clean builds (accept, accept --add); the user's runs in between are incremental, in the scratch build."""
    from pipelines import clean

    s = repro.Settings.load(str(short_conf), root=str(tmp_path))
    repro.accept(s, quiet=True)
    baseline, build = tmp_path / "report", pathlib.Path(s.build)
    readme = (baseline / "README.md").read_text()

    # a truncated summary (issue 26): the next plain run rebuilds it and what is built from it
    summary = build / "results" / "vehicle_mass" / "summary.parquet"
    summary.write_bytes(summary.read_bytes()[:300])
    rerun = snakemake(build, conf=short_conf)
    assert rerun.returncode == 0, rerun.stderr
    assert "removed a damaged output: results/vehicle_mass/summary.parquet" in rerun.stderr
    assert "missing or removed, this call rebuilds them: results/vehicle_mass/summary.parquet" in rerun.stderr
    assert pd.read_parquet(summary)["vehicle.mass_kg"].tolist() == [240, 255, 270, 285, 300]
    assert repro.check(s, rebuild=False).passed

    # added: built and reported beside the baseline, which does not move
    (short_conf / "study" / "mine.yaml").write_text(MINE)
    snakemake_in(build, short_conf)
    result = repro.check(s, rebuild=False)
    assert result.passed, repro.summary(result, 8)
    assert [f.name for f in result.findings] == ["study mine"] and result.findings[0].outside
    assert "## mine: A user's own grid" in (build / "report" / "user_studies.md").read_text()
    assert (build / "report" / "README.md").read_text() == readme
    assert "mine" not in readme
    # what a run in the checkout writes into report/: not drift, the check still passes
    for rel in ["user_studies.md", *result.findings[0].files]:
        shutil.copy(build / "report" / rel, baseline / rel)
    assert repro.check(s, rebuild=False).passed

    # removed: study file deleted, its outputs cleaned; the next run drops it from user_studies.md
    # cleaned while its study file is still there: the next plain run builds it again
    assert clean.main(["mine", "-d", str(build), "--conf", str(short_conf)]) == 0
    rerun = snakemake(build, conf=short_conf)
    assert rerun.returncode == 0, rerun.stderr
    assert "missing or removed, this call rebuilds them: report/tables/study_mine.md" in rerun.stderr
    assert (build / "results" / "mine" / "summary.parquet").exists()
    assert (build / "report" / "figures" / "study_mine.png").exists()

    os.remove(short_conf / "study" / "mine.yaml")
    for workdir in (tmp_path, build):
        assert clean.main(["mine", "-d", str(workdir), "--conf", str(short_conf)]) == 0
    assert not list(baseline.rglob("study_mine*")) and not (build / "results" / "mine").exists()
    snakemake_in(build, short_conf)
    result = repro.check(s, rebuild=False)
    assert result.passed and result.findings == [], repro.summary(result, 8)
    assert "None: every study" in (build / "report" / "user_studies.md").read_text()

    # added to the baseline on purpose: conf/repro.yaml lists it, the manifest covers its files, README has it
    (short_conf / "study" / "mine.yaml").write_text(MINE)
    manifest = repro.accept(s, quiet=True, add=("mine",))
    assert repro.read_baseline_studies(str(short_conf))[-1] == "mine"
    assert "mine" in manifest["studies"] and "figures/study_mine.png" in manifest["files"]
    assert "### mine: A user's own grid" in (baseline / "README.md").read_text()
    assert "None: every study" in (baseline / "user_studies.md").read_text()
    s = repro.Settings.load(str(short_conf), root=str(tmp_path))
    again = repro.check(s, rebuild=False)
    assert again.passed and again.findings == [], repro.summary(again, 8)
