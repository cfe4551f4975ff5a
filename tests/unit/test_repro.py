"""The reproducibility check: manifests, what it says moved, its scratch folders, users' studies beside the
baseline (tests/workflow/test_repro_rebuild.py: the same on whole rebuilds of a short paper)."""

import dataclasses
import json
import os
import pathlib
import re
import shutil

import matplotlib
import pytest

from tests.helpers import ROOT

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from pipelines.core import provenance
from pipelines.reporting import figures  # noqa: E402
from pipelines.repro import check as repro

RENDER = figures.Render(svg_hashsalt="test", source_date_epoch=0, data_max_points=300)


def settings(tmp_path, conf_dir=None):
    return repro.Settings(
        baseline=str(tmp_path / "report"),
        build=str(tmp_path / "build"),
        diff=str(tmp_path / "diff"),
        skip=("provenance.md",),
        figure_tol=(1e-6, 1e-9),
        table_tol=(1e-6, 1e-12),
        max_listed=8,
        conf_dir=str(conf_dir or tmp_path / "conf"),
    )


def tiny_report(folder, energy_end=0.118, cell="1.5385"):
    """A report of one figure (with its data) and one table."""
    fig, ax = plt.subplots()
    ax.plot([0.0, 500.0, 1000.0], [0.0, 0.06, energy_end], label="energy")
    ax.set_ylabel("energy (kWh)")
    figures.save(fig, str(folder / "figures" / "fig7_energy.png"), RENDER)
    (folder / "tables").mkdir(parents=True, exist_ok=True)
    (folder / "tables" / "table4.csv").write_text(f"G_r,E_total (kWh) ours\n6,{cell}\n8,1.5385\n")
    (folder / "tables" / "table4.md").write_text(f"| G_r | E |\n|---|---|\n| 6 | {cell} |\n")
    (folder / "README.md").write_text(f"# Report\n\nEnergy {cell} kWh.\n")
    (folder / "provenance.md").write_text("commit abc\n")


@pytest.fixture
def baseline(tmp_path):
    folder = tmp_path / "report"
    tiny_report(folder)
    repro.write_manifest(str(folder), ("provenance.md",))
    return folder


def test_the_manifest_lists_every_file_but_itself_and_the_skipped_ones(baseline):
    files = json.loads((baseline / "manifest.json").read_text())["files"]
    assert sorted(files) == [
        "README.md",
        "figures/data/fig7_energy.csv",
        "figures/fig7_energy.png",
        "tables/table4.csv",
        "tables/table4.md",
    ]
    assert files["README.md"] == repro.sha256(str(baseline / "README.md"))


def test_the_manifest_records_the_packages_and_cpu_that_built_the_baseline(baseline):
    env = json.loads((baseline / "manifest.json").read_text())["environment"]
    assert env == provenance.environment()
    assert {"numpy", "matplotlib", "python", "cpu", "llvm_cpu"} <= set(env)


def test_the_check_judges_the_rebuild_by_the_environment_its_jobs_ran_in(tmp_path, baseline, monkeypatch):
    jobs = {**provenance.environment(), "numpy_simd": "the jobs' own"}
    monkeypatch.setattr(repro.Settings, "environment", lambda self: jobs)
    tiny_report(tmp_path / "new")
    result = repro.compare(str(baseline), str(tmp_path / "new"), settings(tmp_path))
    assert result.environment == jobs and not result.same_environment
    assert "numpy_simd" in repro.summary(result, 8).split("\n")[0]


def test_a_key_the_baseline_environment_lacks_is_named_as_what_differs(tmp_path, baseline):
    manifest = json.loads((baseline / "manifest.json").read_text())
    del manifest["environment"]["numpy_simd"]
    (baseline / "manifest.json").write_text(json.dumps(manifest))
    tiny_report(tmp_path / "new")
    result = repro.compare(str(baseline), str(tmp_path / "new"), settings(tmp_path))
    assert not result.same_environment
    assert f"numpy_simd None -> {provenance.cpu()['numpy_simd']}" in repro.summary(result, 8)


def test_an_identical_rebuild_passes_with_no_findings(tmp_path, baseline):
    tiny_report(tmp_path / "new")
    result = repro.compare(str(baseline), str(tmp_path / "new"), settings(tmp_path))
    assert result.passed and result.findings == []


def test_a_moved_table_cell_is_named_by_its_row_column_and_change(tmp_path, baseline):
    tiny_report(tmp_path / "new", cell="1.5443")
    result = repro.compare(str(baseline), str(tmp_path / "new"), settings(tmp_path))
    table = next(f for f in result.findings if f.name == "table table4")
    assert table.fails
    assert table.details == ["row 1 (G_r=6), E_total (kWh) ours: 1.5385 -> 1.5443 (+0.377%)"]
    assert not result.passed


def test_a_table_cell_that_moves_within_tolerance_is_reported_but_does_not_move(tmp_path):
    old, new = tmp_path / "a.csv", tmp_path / "b.csv"
    old.write_text("x,y\n1,2.0\n")
    new.write_text("x,y\n1,2.000000001\n")
    assert repro.compare_table(str(old), str(new), (1e-6, 0.0)) == []
    assert repro.compare_table(str(old), str(new), (1e-12, 0.0)) != []


def test_a_moved_series_is_named_by_panel_and_series_with_its_largest_change(tmp_path, baseline):
    tiny_report(tmp_path / "new", energy_end=0.12)
    result = repro.compare(str(baseline), str(tmp_path / "new"), settings(tmp_path), str(tmp_path / "diff"))
    fig = next(f for f in result.findings if f.name == "figure fig7_energy")
    assert fig.fails
    assert fig.details[0] == (
        "panel 0 'energy (kWh)', series 'energy': y moved at 1 of 3 points, most at x=1000: 0.118 -> 0.12 (+1.695%)"
    )


def test_a_moved_figure_gets_a_difference_image(tmp_path, baseline):
    tiny_report(tmp_path / "new", energy_end=0.12)
    repro.compare(str(baseline), str(tmp_path / "new"), settings(tmp_path), str(tmp_path / "diff"))
    image = tmp_path / "diff" / "figures" / "fig7_energy.png"
    assert image.stat().st_size > 10_000


def test_under_other_package_versions_a_figure_whose_data_agree_passes(tmp_path, baseline):
    manifest = json.loads((baseline / "manifest.json").read_text())
    manifest["environment"]["matplotlib"] = "0.0"
    manifest["files"]["figures/fig7_energy.png"] = "0" * 64  # as if rendered differently
    (baseline / "manifest.json").write_text(json.dumps(manifest))
    tiny_report(tmp_path / "new")
    result = repro.compare(str(baseline), str(tmp_path / "new"), settings(tmp_path))
    assert [f.name for f in result.findings] == ["figure fig7_energy"]
    assert result.passed
    assert "matplotlib 0.0 ->" in repro.summary(result, 8)


def test_in_the_baselines_own_environment_different_bytes_fail_even_if_the_data_agree(tmp_path, baseline):
    manifest = json.loads((baseline / "manifest.json").read_text())
    manifest["files"]["figures/fig7_energy.png"] = "0" * 64
    (baseline / "manifest.json").write_text(json.dumps(manifest))
    tiny_report(tmp_path / "new")
    assert not repro.compare(str(baseline), str(tmp_path / "new"), settings(tmp_path)).passed


def test_a_file_missing_from_the_rebuild_fails(tmp_path, baseline):
    tiny_report(tmp_path / "new")
    os.remove(tmp_path / "new" / "tables" / "table4.md")
    result = repro.compare(str(baseline), str(tmp_path / "new"), settings(tmp_path))
    assert not result.passed
    assert "tables/table4.md: not built" in result.findings[0].details


def test_a_baseline_edited_after_it_was_accepted_is_refused_before_rebuilding(tmp_path, baseline):
    (baseline / "tables" / "table4.csv").write_text("G_r,E\n6,9\n")
    with pytest.raises(RuntimeError, match="no longer matches its manifest.json .*tables/table4.csv"):
        repro.check(settings(tmp_path))


def test_a_truncated_manifest_is_reported_naming_it_without_a_traceback(tmp_path, baseline, capsys):
    manifest = baseline / "manifest.json"
    manifest.write_text(manifest.read_text()[:100])
    conf = repro_conf(tmp_path)
    assert repro.main(["check", "--no-rebuild", "--conf", str(conf)]) == 2
    err = capsys.readouterr().err
    assert f"repro: {manifest}: not valid JSON" in err and "Traceback" not in err, err


def test_a_manifest_without_its_file_list_is_reported_naming_it(tmp_path, baseline):
    (baseline / "manifest.json").write_text("{}")
    with pytest.raises(repro.UnreadableFile, match=f"{baseline / 'manifest.json'}: expected a JSON object with"):
        repro.read_manifest(str(baseline))


@pytest.mark.parametrize("damage", [lambda b: b[: len(b) // 2], lambda b: b"not a png"], ids=["truncated", "garbage"])
def test_a_corrupt_png_in_the_rebuild_fails_the_check_naming_the_file(tmp_path, baseline, damage):
    tiny_report(tmp_path / "new", energy_end=0.12)
    png = tmp_path / "new" / "figures" / "fig7_energy.png"
    png.write_bytes(damage(png.read_bytes()))
    result = repro.compare(str(baseline), str(tmp_path / "new"), settings(tmp_path), str(tmp_path / "diff"))
    fig = next(f for f in result.findings if f.name == "figure fig7_energy")
    assert fig.fails and not result.passed
    assert any(d.startswith(f"cannot compare: {png}: not a readable PNG") for d in fig.details), fig.details


def test_a_garbled_figure_data_file_in_the_rebuild_fails_the_check_naming_the_file(tmp_path, baseline):
    tiny_report(tmp_path / "new", energy_end=0.12)
    data = tmp_path / "new" / "figures" / "data" / "fig7_energy.csv"
    data.write_text("panel,x\n0,1\n")
    result = repro.compare(str(baseline), str(tmp_path / "new"), settings(tmp_path))
    fig = next(f for f in result.findings if f.name == "figure fig7_energy")
    assert fig.fails
    assert fig.details[0].startswith(
        f"cannot compare: {data}: columns ['panel_title', 'series', 'point', 'y'] are missing"
    ), fig.details


# --------------------------------------------------------------------------
# repro deletes only the scratch folders it made


def repro_conf(tmp_path, **folders):
    """A conf dir holding only repro.yaml, with the project's settings and `folders` replaced."""
    conf = tmp_path / "conf"
    conf.mkdir(exist_ok=True)
    text = pathlib.Path(ROOT, "conf", "repro.yaml").read_text()
    text = text.replace("baseline: report ", f"baseline: {tmp_path / 'report'} ")
    for key, value in {"build": str(tmp_path / "build"), "diff": str(tmp_path / "diff"), **folders}.items():
        text = re.sub(rf"^{key}: \S+", f"{key}: {value}", text, flags=re.M)
    (conf / "repro.yaml").write_text(text)
    return conf


@pytest.mark.parametrize("key", ["build", "diff"])
@pytest.mark.parametrize(
    "value, reason",
    [
        (".", "is the checkout or a folder above it"),
        ("..", "is the checkout or a folder above it"),
        ("results", "is inside"),
        ("report", "is inside"),
        ("conf/study", "is inside"),
        ("mine", "exists and was not made by repro (no .pipelines-repro in it"),
    ],
)
def test_a_scratch_folder_repro_did_not_make_is_refused_naming_the_key(tmp_path, key, value, reason):
    checkout = tmp_path / "checkout"
    for folder in ("results", "report", "conf/study", "mine"):
        (checkout / folder).mkdir(parents=True)
        (checkout / folder / "keep.txt").write_text("a teammate's file")
    conf = repro_conf(tmp_path, **{key: value})
    with pytest.raises(ValueError) as err:
        repro.Settings.load(str(conf), root=str(checkout))
    assert f"repro.yaml: {key}={value!r}" in str(err.value) and reason in str(err.value), str(err.value)
    assert all((checkout / f / "keep.txt").exists() for f in ("results", "report", "conf/study", "mine"))


def test_the_scratch_folders_are_made_and_marked_by_repro_then_reused(tmp_path):
    s = repro.Settings.load(str(repro_conf(tmp_path)), root=str(tmp_path))
    repro.fresh_scratch(s.diff, "diff")
    assert os.listdir(s.diff) == [repro.MARKER]
    (tmp_path / "diff" / "old.png").write_text("from the last check")
    repro.Settings.load(str(repro_conf(tmp_path)), root=str(tmp_path))  # its own folder: accepted
    repro.fresh_scratch(s.diff, "diff")
    assert os.listdir(s.diff) == [repro.MARKER]


def test_the_check_never_empties_a_folder_without_the_marker(tmp_path, baseline):
    (tmp_path / "diff").mkdir()
    (tmp_path / "diff" / "keep.txt").write_text("not repro's")
    with pytest.raises(RuntimeError, match="diff: .* was not made by repro .*refusing to delete it"):
        repro.check(settings(tmp_path), rebuild=False)
    assert (tmp_path / "diff" / "keep.txt").exists()


def test_build_and_diff_inside_one_another_are_refused(tmp_path):
    conf = repro_conf(tmp_path, diff=str(tmp_path / "build" / "diff"))
    with pytest.raises(ValueError, match="expected two folders apart"):
        repro.Settings.load(str(conf), root=str(tmp_path))


def test_a_repro_config_without_a_tolerance_is_refused_naming_the_key(tmp_path):
    (tmp_path / "repro.yaml").write_text(
        "baseline: report\nbuild: b\ndiff: d\nmax_listed: 3\ntolerance:\n  figure_data: {rel: 1.0e-6, abs: 0}\n"
    )
    with pytest.raises(
        ValueError, match="repro.yaml: tolerance.table_cells is missing; expected a value: numbers as printed"
    ):
        repro.Settings.load(str(tmp_path))


# --------------------------------------------------------------------------
# users' studies beside the paper's baseline


def study_files(folder, study, value="1.0"):
    """The report files the workflow writes for one study (a table and a figure with its data)."""
    fig, ax = plt.subplots()
    ax.plot([1.0, 2.0], [float(value), 2.0], label="ours")
    figures.save(fig, str(folder / "figures" / f"study_{study}.png"), RENDER)
    (folder / "tables").mkdir(parents=True, exist_ok=True)
    (folder / "tables" / f"study_{study}.csv").write_text(f"x,y\n1,{value}\n")
    (folder / "tables" / f"study_{study}.md").write_text(f"| x | y |\n|---|---|\n| 1 | {value} |\n")


@pytest.fixture
def study_baseline(tmp_path):
    """A baseline covering study `paper`, accepted with conf/repro.yaml listing it."""
    folder = tmp_path / "report"
    tiny_report(folder)
    study_files(folder, "paper")
    (folder / "user_studies.md").write_text("None\n")
    repro.write_manifest(str(folder), ("provenance.md",), ["paper"])
    return folder


def test_the_manifest_records_the_studies_it_covers_and_only_their_files(study_baseline):
    study_files(study_baseline, "mine")
    manifest = repro.write_manifest(str(study_baseline), ("provenance.md",), ["paper"])
    assert manifest["studies"] == ["paper"]
    assert "tables/study_paper.csv" in manifest["files"] and "figures/study_paper.png" in manifest["files"]
    assert not any("mine" in f for f in manifest["files"]) and "user_studies.md" not in manifest["files"]


def test_a_manifest_from_before_it_named_its_studies_covers_those_it_has_files_of():
    assert repro.covered_studies(
        {"files": {"figures/study_gear_ratio.png": "", "tables/table4.csv": "", "tables/study_reference.md": ""}}
    ) == ["gear_ratio", "reference"]


def test_a_study_outside_the_baseline_is_listed_as_such_and_does_not_fail(tmp_path, study_baseline):
    new = tmp_path / "new"
    tiny_report(new)
    study_files(new, "paper")
    study_files(new, "mine")
    (new / "user_studies.md").write_text("## mine\n")
    result = repro.compare(str(study_baseline), str(new), settings(tmp_path))
    assert result.passed
    (mine,) = result.findings
    assert mine.name == "study mine" and mine.outside and not mine.fails
    assert sorted(mine.files) == [
        "figures/data/study_mine.csv",
        "figures/study_mine.png",
        "tables/study_mine.csv",
        "tables/study_mine.md",
    ]
    assert "not in the baseline" in mine.details[0] and "accept --add mine" in mine.details[0]
    text = repro.summary(result, 8)
    assert "extra study mine" in text and "PASS" in text and "1 study outside the baseline" in text


def test_a_baseline_study_missing_from_the_rebuild_still_fails(tmp_path, study_baseline):
    new = tmp_path / "new"
    tiny_report(new)
    result = repro.compare(str(study_baseline), str(new), settings(tmp_path))
    assert not result.passed
    assert {f.name for f in result.findings if f.fails} == {"figure study_paper", "table study_paper"}


def test_a_users_study_written_into_the_baseline_folder_is_not_drift(tmp_path, study_baseline):
    s = dataclasses.replace(settings(tmp_path), studies=("paper",))
    study_files(study_baseline, "mine")  # what a run in the checkout writes
    (study_baseline / "user_studies.md").write_text("## mine\n")
    assert repro.baseline_drift(s) == []
    study_files(study_baseline, "paper", value="9.0")  # a baseline study edited: drift
    assert "tables/study_paper.csv" in repro.baseline_drift(s)


def test_a_check_whose_conf_lists_other_studies_than_the_baseline_covers_says_to_accept(tmp_path, study_baseline):
    s = dataclasses.replace(settings(tmp_path), studies=("paper", "mine"))
    with pytest.raises(RuntimeError, match=r"baseline_studies=\['paper', 'mine'\], but .* covers \['paper'\]"):
        repro.check(s, rebuild=False)


def test_accept_keeps_the_baseline_to_its_own_studies(tmp_path):
    s = dataclasses.replace(settings(tmp_path), studies=("paper",))
    build = pathlib.Path(s.build) / "report"
    tiny_report(build)
    study_files(build, "paper")
    study_files(build, "mine")
    (build / "user_studies.md").write_text("## mine\n")
    (build.parent / repro.BUILT).write_text("a finished rebuild")
    manifest = repro.accept(s, rebuild=False)
    assert manifest["studies"] == ["paper"]
    kept = repro.hashes(s.baseline, ())
    assert "tables/study_paper.csv" in kept and not any("study_mine" in f for f in kept)
    assert "user_studies.md" in kept and "user_studies.md" not in manifest["files"]


def test_baseline_studies_are_rewritten_in_place_keeping_the_rest_of_repro_yaml(tmp_path):
    conf = repro_conf(tmp_path)
    before = (conf / "repro.yaml").read_text()
    repro.write_baseline_studies(str(conf), ["reference", "gear_ratio", "mine"])
    after = (conf / "repro.yaml").read_text()
    assert repro.read_baseline_studies(str(conf)) == ["reference", "gear_ratio", "mine"]
    assert [line for line in before.splitlines() if not line.startswith("baseline_studies")] == [
        line for line in after.splitlines() if not line.startswith("baseline_studies")
    ]


def test_accept_add_refuses_a_study_without_a_study_file(tmp_path):
    conf = repro_conf(tmp_path)
    (conf / "study").mkdir()
    s = repro.Settings.load(str(conf), root=str(tmp_path))
    with pytest.raises(ValueError, match="--add nosuch: no study file"):
        repro.accept(s, add=("nosuch",))
    with pytest.raises(ValueError, match="need a rebuild"):
        repro.accept(s, rebuild=False, add=("reference",))


def test_clean_deletes_a_users_study_outputs_and_nothing_else_and_refuses_a_baseline_study(tmp_path):
    from pipelines import clean

    conf = repro_conf(tmp_path)  # the project's baseline_studies
    work = tmp_path / "work"
    for study in ("mine", "mine2", "gear_ratio"):
        (work / "results" / study / "p=1").mkdir(parents=True)
        (work / "results" / study / "summary.parquet").write_text("x")
        (work / "results" / "logs" / "simulate_point" / study).mkdir(parents=True)
        (work / "results" / "logs" / "study_report").mkdir(parents=True, exist_ok=True)
        (work / "results" / "logs" / "study_report" / f"{study}.log").write_text("log")
        (work / "report" / "tables").mkdir(parents=True, exist_ok=True)
        study_files(work / "report", study)
    assert clean.main(["mine", "-d", str(work), "--conf", str(conf)]) == 0
    assert not (work / "results" / "mine").exists()
    assert not (work / "results" / "logs" / "simulate_point" / "mine").exists()
    assert not (work / "results" / "logs" / "study_report" / "mine.log").exists()
    assert not list((work / "report").rglob("study_mine.*"))
    assert len(list((work / "report").rglob("study_mine2.*"))) == 4 and (work / "results" / "mine2").exists()
    with pytest.raises(ValueError, match="gear_ratio: a study of the baseline"):
        clean.clean("gear_ratio", str(work), str(conf))
    assert (work / "results" / "gear_ratio").exists()
    assert clean.clean("gear_ratio", str(work), str(conf), force=True)
    assert not (work / "results" / "gear_ratio").exists()
    with pytest.raises(ValueError, match="not a study name"):
        clean.clean("../conf", str(work), str(conf))


def test_a_studys_further_figure_named_study_s_dot_what_belongs_to_the_study_and_is_not_drift(tmp_path, study_baseline):
    assert repro.study_of("figures/study_mine.errors.png") == "mine"
    assert repro.study_of("figures/data/study_mine.errors.csv") == "mine"
    s = dataclasses.replace(settings(tmp_path), studies=("paper",))
    (study_baseline / "figures" / "study_mine.errors.png").write_bytes(b"a user's study's own figure")
    assert repro.baseline_drift(s) == []


@pytest.mark.parametrize(
    "rel, owner",
    [
        ("figures/study_gear_ratio.png", "gear_ratio"),
        ("figures/data/study_gear_ratio.csv", "gear_ratio"),
        ("tables/study_gear_ratio.md", "gear_ratio"),
        ("figures/study_acceleration_surfaces.runs.png", "acceleration_surfaces"),  # a study's extra figure
        ("figures/data/study_gear_operating_points.motor_map.csv", "gear_operating_points"),
        ("figures/decision_gear.png", "gear"),  # a decision's files are its own
        ("tables/decision_gear.csv", "gear"),
        ("figures/tyre_force_slip.png", None),
        ("README.md", None),
    ],
)
def test_each_report_file_belongs_to_its_study_or_decision(rel, owner):
    assert repro.study_of(rel) == owner


def test_a_decision_file_may_be_added_to_the_baseline(tmp_path):
    conf = repro_conf(tmp_path)
    (conf / "decision").mkdir()
    (conf / "decision" / "gear.yaml").write_text("{}\n")
    settings = repro.Settings.load(str(conf))
    without = repro.baseline_change(settings, [], ["gear"])
    assert "gear" not in without
    assert repro.baseline_change(dataclasses.replace(settings, studies=tuple(without)), ["gear"], [])[-1] == "gear"
    with pytest.raises(ValueError, match="no study file .* nor decision file"):
        repro.baseline_change(settings, ["nothing"], [])


def test_clean_deletes_a_studys_extra_figures_and_their_logs(tmp_path):
    from pipelines import clean

    conf = repro_conf(tmp_path)
    work = tmp_path / "work"
    figures = work / "report" / "figures"
    (figures / "data").mkdir(parents=True)
    (figures / "study_mine.runs.png").write_text("png")
    (figures / "data" / "study_mine.runs.csv").write_text("csv")
    (figures / "study_mine2.runs.png").write_text("png")
    logs = work / "results" / "logs" / "study_extra_figure"
    logs.mkdir(parents=True)
    (logs / "mine.runs.log").write_text("log")
    clean.clean("mine", str(work), str(conf))
    assert sorted(p.name for p in figures.rglob("*.*")) == ["study_mine2.runs.png"]
    assert not (logs / "mine.runs.log").exists()


def test_clean_deletes_a_studys_cached_plan_and_reading_and_no_other(tmp_path):
    from pipelines import clean

    conf = repro_conf(tmp_path)
    work = tmp_path / "work"
    kept = []
    for kind in ("plan", "study"):
        folder = work / ".cache" / "ebaja-plan" / kind
        folder.mkdir(parents=True)
        (folder / "mine.pickle").write_bytes(b"plan")
        (folder / "mine2.pickle").write_bytes(b"plan")
        kept.append(folder / "mine2.pickle")
    (work / "results" / "mine" / "batches").mkdir(parents=True)
    assert os.path.join(".cache", "ebaja-plan", "plan", "mine.pickle") in clean.clean("mine", str(work), str(conf))
    assert sorted(work.joinpath(".cache").rglob("*.pickle")) == sorted(kept)


def test_clean_deletes_a_studys_rule_figures_too(tmp_path):
    from pipelines import clean

    figures = tmp_path / "report" / "figures"
    (figures / "data").mkdir(parents=True)
    (figures / "study_mine.errors.png").write_text("png")
    (figures / "data" / "study_mine.errors.csv").write_text("csv")
    (figures / "study_mine2.png").write_text("another study's")
    found = clean.study_outputs("mine", str(tmp_path))  # every file named study_mine.*: the study's (repro.study_of)
    assert sorted(found) == ["report/figures/data/study_mine.errors.csv", "report/figures/study_mine.errors.png"]


# --------------------------------------------------------------------------
# accept replaces only a baseline it made; clean deletes only a study's outputs


@pytest.mark.parametrize("value", [".git", "../victim", "results", "victim_inside"])
def test_accept_refuses_a_baseline_folder_it_did_not_make_and_deletes_nothing(tmp_path, value):
    checkout = tmp_path / "checkout"
    for folder in (".git", "results", "victim_inside", "../victim"):
        (checkout / folder).mkdir(parents=True)
        (checkout / folder / "precious.txt").write_text("precious")
    conf = repro_conf(tmp_path, baseline=value, build=str(checkout / ".repro" / "build"))
    with pytest.raises(ValueError) as err:
        repro.Settings.load(str(conf), root=str(checkout))
    assert f"repro.yaml: baseline={value!r}" in str(err.value), str(err.value)
    for folder in (".git", "results", "victim_inside", "../victim"):
        assert (checkout / folder / "precious.txt").read_text() == "precious"


def test_a_baseline_folder_holding_a_manifest_or_absent_is_accepted(tmp_path):
    (tmp_path / "report").mkdir()
    (tmp_path / "report" / repro.MANIFEST).write_text("{}")
    assert repro.Settings.load(str(repro_conf(tmp_path)), root=str(tmp_path)).baseline == str(tmp_path / "report")
    conf = repro_conf(tmp_path, baseline=str(tmp_path / "new_report"))
    assert repro.Settings.load(str(conf), root=str(tmp_path)).baseline == str(tmp_path / "new_report")


def test_accept_refuses_a_staging_folder_beside_the_baseline_that_it_did_not_make(tmp_path):
    (tmp_path / "report.replaced").mkdir()
    (tmp_path / "report.replaced" / "precious.txt").write_text("precious")
    with pytest.raises(ValueError, match=r"accept stages the new baseline in .*report\.replaced, which exists and was"):
        repro.Settings.load(str(repro_conf(tmp_path)), root=str(tmp_path))
    assert (tmp_path / "report.replaced" / "precious.txt").exists()


def test_no_rebuild_without_a_finished_rebuild_is_refused_not_reported_as_moved(tmp_path, baseline):
    s = settings(tmp_path)
    repro.fresh_scratch(s.build, "build")
    shutil.copytree(s.baseline, pathlib.Path(s.build) / "report")  # a rebuild that never finished
    with pytest.raises(RuntimeError, match="--no-rebuild: .* holds no finished rebuild"):
        repro.check(s, rebuild=False)
    with pytest.raises(RuntimeError, match="--no-rebuild: .* holds no finished rebuild"):
        repro.accept(s, rebuild=False)
    assert repro.read_manifest(s.baseline)  # the baseline is untouched


@pytest.mark.parametrize("name", ["runs", "logs", "validation", "batches"])
def test_clean_refuses_a_results_folder_that_is_no_study(tmp_path, name):
    from pipelines import clean

    conf = repro_conf(tmp_path)
    work = tmp_path / "work"
    (work / "results" / name / "2026-01-01_00-00-00").mkdir(parents=True)
    (work / "results" / name / "2026-01-01_00-00-00" / "summary.json").write_text("{}")
    assert clean.main([name, "-d", str(work), "--conf", str(conf)]) == 2
    with pytest.raises(ValueError, match=f"the study name '{name}' is taken: results/{name}/ holds"):
        clean.clean(name, str(work), str(conf))
    assert (work / "results" / name / "2026-01-01_00-00-00" / "summary.json").exists()


def test_clean_refuses_a_name_that_is_no_study_nor_decision_naming_the_known_ones(tmp_path):
    from pipelines import clean

    conf = repro_conf(tmp_path)
    (conf / "study").mkdir()
    (conf / "study" / "mine.yaml").write_text("axes: {}\n")
    (tmp_path / "work" / "results" / "notes").mkdir(parents=True)
    (tmp_path / "work" / "results" / "notes" / "todo.txt").write_text("mine")
    with pytest.raises(ValueError, match=r"notes: not a study or a decision: .*expected one of \['mine'\]"):
        clean.clean("notes", str(tmp_path / "work"), str(conf))
    assert (tmp_path / "work" / "results" / "notes" / "todo.txt").exists()


def test_clean_checks_every_name_before_deleting_any(tmp_path):
    from pipelines import clean

    conf = repro_conf(tmp_path)
    work = tmp_path / "work"
    (work / "results" / "mine" / "batches").mkdir(parents=True)
    assert clean.main(["mine", "logs", "-d", str(work), "--conf", str(conf)]) == 2
    assert (work / "results" / "mine" / "batches").exists()


def test_clean_deletes_a_decisions_report_files_and_log(tmp_path):
    from pipelines import clean

    conf = repro_conf(tmp_path)
    (conf / "decision").mkdir()
    (conf / "decision" / "mine.yaml").write_text("studies: []\n")
    work = tmp_path / "work"
    for rel in (
        "report/figures/decision_mine.png",
        "report/figures/data/decision_mine.csv",
        "report/tables/decision_mine.csv",
        "report/tables/decision_mine.md",
        "results/logs/decision_report/mine.log",
        "report/tables/decision_mine2.md",
    ):
        (work / rel).parent.mkdir(parents=True, exist_ok=True)
        (work / rel).write_text("x")
    deleted = clean.clean("mine", str(work), str(conf))
    assert len(deleted) == 5 and (work / "report/tables/decision_mine2.md").exists()


# ---- ignore rules for the report files of studies outside the baseline


def _git_ignores(paths: list[str]) -> set[str]:
    """Those of `paths` (relative to the project) that git's ignore rules cover, tracked or not."""
    import subprocess

    if shutil.which("git") is None or not os.path.exists(os.path.join(ROOT, ".git")):
        pytest.skip("not a git checkout")
    done = subprocess.run(
        ["git", "check-ignore", "--no-index", *paths], cwd=ROOT, capture_output=True, text=True, check=False
    )
    assert done.returncode in (0, 1), done.stderr
    return set(done.stdout.split())


def test_the_gitignore_block_is_the_one_conf_repro_yaml_gives():
    from pipelines.repro import ignore

    lines = pathlib.Path(ROOT, ".gitignore").read_text().splitlines()
    block = lines[lines.index(ignore.BEGIN) : lines.index(ignore.END) + 1]
    assert block == ignore.rules(repro.read_baseline_studies(os.path.join(ROOT, "conf")))


def test_a_new_studys_report_files_are_ignored_by_git():
    new = [
        "report/figures/study_my_new_study.png",
        "report/figures/study_my_new_study.runs.png",
        "report/figures/data/study_my_new_study.csv",
        "report/tables/study_my_new_study.md",
        "report/tables/sensitivity_my_new_study.csv",
        "report/figures/decision_my_new_study.png",
        "report/figures/study_reference_mine.png",  # a name that starts as a baseline study's
    ]
    assert _git_ignores(new) == set(new)


def test_the_baselines_report_files_are_not_ignored_by_git():
    with open(os.path.join(ROOT, "report", "manifest.json")) as fh:
        baseline = json.load(fh)["files"]
    assert _git_ignores([f"report/{f}" for f in baseline]) == set()


def test_the_ignore_block_is_rewritten_in_place_keeping_the_rest_of_gitignore(tmp_path):
    from pipelines.repro import ignore

    path = tmp_path / ".gitignore"
    path.write_text("/results/*\n")
    ignore.write(str(path), ["reference"])
    ignore.write(str(path), ["reference", "mine"])
    lines = path.read_text().splitlines()
    assert lines[0] == "/results/*" and lines.count(ignore.BEGIN) == 1
    assert "!/report/**/study_mine.*" in lines


def test_clean_keeps_a_users_own_files_in_a_studys_results_folder_and_names_them(tmp_path, capsys):
    from model.io import temporary_name
    from pipelines import clean

    conf = repro_conf(tmp_path)
    work = tmp_path / "work"
    top = work / "results" / "mine"
    (top / "batches").mkdir(parents=True)
    (top / "summary.parquet").write_text("x")
    (top / temporary_name("summary.parquet")).write_text("half")
    (top / "batches" / "0.parquet").write_text("x")
    (top / "batches" / "notes.txt").write_text("a user's")
    (top / "p=1").mkdir()
    (top / "p=1" / "timeseries.parquet").write_text("x")
    (top / "p=1" / "config.yaml").write_text("x")
    (top / "my_analysis.csv").write_text("a user's")
    (top / "my_dir").mkdir()
    (top / "my_dir" / "a.txt").write_text("a user's")
    assert clean.main(["mine", "-d", str(work), "--conf", str(conf)]) == 0
    left = sorted(str(p.relative_to(top)) for p in top.rglob("*"))
    assert left == ["batches", "batches/notes.txt", "my_analysis.csv", "my_dir", "my_dir/a.txt"]
    out = capsys.readouterr().out
    assert "kept results/mine/my_analysis.csv: not a file the workflow writes" in out
    assert "kept results/mine/batches/notes.txt" in out and "deleted results/mine/summary.parquet" in out


def test_clean_dry_run_says_what_it_would_keep_and_deletes_nothing(tmp_path, capsys):
    from pipelines import clean

    conf = repro_conf(tmp_path)
    top = tmp_path / "work" / "results" / "mine"
    top.mkdir(parents=True)
    (top / "summary.parquet").write_text("x")
    (top / "my_analysis.csv").write_text("a user's")
    assert clean.main(["mine", "-n", "-d", str(tmp_path / "work"), "--conf", str(conf)]) == 0
    out = capsys.readouterr().out
    assert "would delete results/mine/summary.parquet" in out
    assert "would keep results/mine/my_analysis.csv" in out
    assert (top / "summary.parquet").exists()


def test_no_study_may_take_the_examples_folder_of_the_docs_notebook():
    from pipelines.core.names import name_problem

    assert "is taken: results/examples/" in name_problem("examples")


def test_clean_takes_a_study_whose_file_is_gone_and_whose_failed_run_left_only_logs(tmp_path):
    from pipelines import clean

    conf = repro_conf(tmp_path)
    work = tmp_path / "work"
    (work / "results" / "logs" / "simulate_batch" / "gone").mkdir(parents=True)
    (work / "results" / "logs" / "simulate_batch" / "gone" / "all.log").write_text("Traceback ...")
    assert clean.main(["gone", "-d", str(work), "--conf", str(conf)]) == 0
    assert not (work / "results" / "logs" / "simulate_batch" / "gone").exists()


def test_clean_keeps_a_users_folder_and_parquet_named_like_the_workflows_files(tmp_path):
    from pipelines import clean

    conf = repro_conf(tmp_path)
    top = tmp_path / "work" / "results" / "mine"
    (top / "batches").mkdir(parents=True)
    (top / "summary.parquet").write_text("x")
    (top / "batches" / "a3.parquet").write_text("x")
    (top / "batches" / "my_compare.parquet").write_text("a user's")
    (top / "my analysis").mkdir()
    (top / "my analysis" / "config.yaml").write_text("a user's")
    (top / "empty of mine").mkdir()
    assert clean.main(["mine", "-d", str(tmp_path / "work"), "--conf", str(conf)]) == 0
    left = sorted(str(p.relative_to(top)) for p in top.rglob("*"))
    assert left == ["batches", "batches/my_compare.parquet", "empty of mine", "my analysis", "my analysis/config.yaml"]


def test_clean_refuses_a_name_whose_only_logs_are_of_no_study(tmp_path):
    from pipelines import clean

    conf = repro_conf(tmp_path)
    work = tmp_path / "work"
    (work / "results" / "logs" / "calibrate_cell").mkdir(parents=True)
    (work / "results" / "logs" / "calibrate_cell" / "nissan_leaf_2013.log").write_text("a calibration's log")
    with pytest.raises(ValueError, match="nissan_leaf_2013: not a study or a decision"):
        clean.clean("nissan_leaf_2013", str(work), str(conf))
    assert (work / "results" / "logs" / "calibrate_cell" / "nissan_leaf_2013.log").exists()
