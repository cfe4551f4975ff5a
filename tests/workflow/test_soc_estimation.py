"""The SOC-estimation target (pipelines/rules/soc_estimation.smk): in the paper's rebuild, and built alone if named."""

import pandas as pd
import pytest

from tests.helpers import planned_jobs, snakemake


@pytest.fixture
def conf(tiny_conf):
    """conf/ with the studies of the paper's comparison only (tests/conftest.py): the SOC studies are written
    in, so that each call plans those and not the whole paper."""
    return tiny_conf


@pytest.mark.project  # the whole paper's DAG
def test_the_paper_rebuild_plans_the_soc_estimation_studies_and_their_rule_figure(tmp_path, paper_plan_cache):
    dry = snakemake(paper_plan_cache(tmp_path / "work"), "-n")
    assert dry.returncode == 0, dry.stderr
    jobs = planned_jobs(dry.stdout)
    assert jobs["soc_estimation_figure"] == jobs["simulate_batch_soc_estimation_trace_all"] == 1
    assert "results/soc_estimation/summary.parquet" in dry.stdout  # the grid's batches are the generic rule's


def test_the_soc_estimation_target_builds_its_studies_figure_and_table_end_to_end(tmp_path, conf):
    # the studies' own files, on 10 minutes of the scenario instead of 4 hours
    (conf / "study" / "soc_estimation.yaml").write_text(
        "scenario: soc_estimation_4h\nin_report: false\nfixed:\n  sim.duration_s: 600.0\naxes:\n"
        "  battery.sensors.current_offset_c_rate: 0, 0.02\n  battery.sensors.voltage_noise_std_v: 0.005\n"
        "  battery.estimator.soc_initial: 1.0, 0.8\n"
    )
    (conf / "study" / "soc_estimation_trace.yaml").write_text(
        "scenario: soc_estimation_4h\nin_report: false\noutputs: timeseries\nfixed:\n  sim.duration_s: 600.0\n"
        "axes:\n  battery.estimator.soc_initial: 1.0, 0.8\n"
    )
    work = tmp_path / "work"
    dry = snakemake(work, "-n", "soc_estimation", conf=conf)
    assert dry.returncode == 0, dry.stderr
    jobs = planned_jobs(dry.stdout)
    assert jobs["soc_estimation_figure"] == jobs["study_report"] == jobs["aggregate_study"] == 1
    assert "scope_figures" not in jobs and "report" not in jobs

    run = snakemake(work, "soc_estimation", conf=conf)
    assert run.returncode == 0, run.stderr
    summary = pd.read_parquet(work / "results" / "soc_estimation" / "summary.parquet")
    at_truth = summary[summary["battery.estimator.soc_initial"] == 1.0].set_index(
        "battery.sensors.current_offset_c_rate"
    )
    # 10 minutes at 2 % of 1C: Coulomb counting drifts 2 % x 600 s / 3600 s = 0.33 %; the EKF holds
    assert at_truth.loc[0.02, "soc_error_final_cc"] == pytest.approx(0.02 / 6, rel=0.05)
    assert at_truth.loc[0.02, "soc_error_final_ekf"] < 0.2 * at_truth.loc[0.02, "soc_error_final_cc"]
    data = pd.read_csv(work / "report" / "figures" / "data" / "study_soc_estimation.errors.csv")
    assert {"Coulomb counting", "EKF, voltage noise 5 mV"} <= set(data["series"])
    assert (work / "report" / "tables" / "study_soc_estimation.md").exists()
    assert "Nothing to be done" in snakemake(work, "-n", "soc_estimation", conf=conf).stdout
