"""The same DAG on a SLURM cluster (profiles/slurm/): a shortened paper with a tiny study of two batches,
run through the SLURM executor plugin and with --cores 2, gives the same summaries and report tables, cell
for cell; a job that fails on the cluster fails the run, naming its logs.

Marked ``slurm``: skipped unless the executor plugin is installed and sinfo shows a node up
(tests/conftest.py). CI starts a single-node SLURM for them (scripts/slurm_single_node.sh; .ci/run).
They print what they ran (run pytest with -s to see it as it goes).
"""

import os
import re
import shutil
import signal
import subprocess
import sys
import time

import pandas as pd
import pytest

from tests.helpers import ROOT, snakemake

pytestmark = [pytest.mark.slurm, pytest.mark.slow]

PROFILE = os.path.join(ROOT, "profiles", "slurm")
TINY = "description: Two masses, a batch each\nscenario: reference\nbatch_size: 1\naxes:\n  vehicle.mass_kg: 250, 290\n"


def on_slurm(workdir, *targets, conf, timeout=1800):
    """Snakemake through profiles/slurm; stopped with SIGINT on time-out (it then cancels its SLURM jobs)."""
    cmd = [sys.executable, "-m", "snakemake", "-s", os.path.join(ROOT, "Snakefile"), "-d", str(workdir)]
    cmd += ["--profile", PROFILE, *targets, "--config", f"conf={conf}"]
    t0 = time.monotonic()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=120)
        pytest.fail(f"the cluster run took over {timeout} s and was stopped:\n{err[-3000:]}")
    return subprocess.CompletedProcess(cmd, proc.returncode, out, err), time.monotonic() - t0


@pytest.fixture
def short_paper(tmp_path):
    """conf/ with every scenario cut to 20 s, the sensitivity study to N = 16 (96 runs, one batch), the
    validations with one RC branch only, and a tiny study of two batches: the paper's DAG, every rule, in a few
    minutes on a 2-core node. (The 2-RC validations and their cell's calibration are the same rules again, on
    another cell file.)"""
    conf = tmp_path / "conf"
    shutil.copytree(os.path.join(ROOT, "conf"), conf)
    for path in [*(conf / "validation").glob("*_2rc.yaml"), *(conf / "calibration").glob("*_2rc.yaml")]:
        path.unlink()
    for path in (conf / "scenario").glob("*.yaml"):
        path.write_text(re.sub(r"duration_s: [0-9.]+", "duration_s: 20.0", path.read_text()))
    sensitivity = conf / "study" / "sensitivity_vehicle.yaml"
    sensitivity.write_text(re.sub(r"\n  n: \d+", "\n  n: 16", sensitivity.read_text()))
    (conf / "study" / "tiny.yaml").write_text(TINY)
    return conf


def compare(local, cluster) -> tuple[int, int]:
    """Every study summary and report table of two builds, cell for cell; (summaries, tables) compared."""
    summaries = sorted(p.relative_to(local) for p in local.glob("results/*/summary.parquet"))
    assert summaries == sorted(p.relative_to(cluster) for p in cluster.glob("results/*/summary.parquet"))
    for rel in summaries:
        pd.testing.assert_frame_equal(pd.read_parquet(cluster / rel), pd.read_parquet(local / rel), check_exact=True)
    tables = sorted(p.relative_to(local) for p in local.glob("report/tables/*"))
    assert tables == sorted(p.relative_to(cluster) for p in cluster.glob("report/tables/*"))
    for rel in tables:
        if rel.suffix == ".csv":
            a, b = pd.read_csv(cluster / rel), pd.read_csv(local / rel)
            pd.testing.assert_frame_equal(a, b, check_exact=True)
        assert (cluster / rel).read_bytes() == (local / rel).read_bytes(), rel
    return len(summaries), len(tables)


def test_a_short_paper_on_slurm_gives_the_local_runs_summaries_and_tables_cell_for_cell(tmp_path, short_paper):
    cluster, local = tmp_path / "cluster", tmp_path / "local"
    run, cluster_s = on_slurm(cluster, conf=short_paper)
    assert run.returncode == 0, run.stderr[-5000:]
    log = run.stderr
    submitted = re.findall(r"^Job \d+ has been submitted with SLURM jobid (\d+)", log, re.M)
    done = re.findall(r"^(\d+) of (\d+) steps \(100%\) done", log, re.M)
    # every job but the local target rule `all` went to SLURM, each once, and all completed
    assert done and done[-1][0] == done[-1][1], log[-3000:]
    assert len(submitted) == len(set(submitted)) == int(done[-1][1]) - 1, log[-3000:]
    # batch_size 1: a batch per point, by its hash's first bit (250's starts 9: batch 8; 290's 1: batch 0)
    assert sorted(os.listdir(cluster / "results" / "tiny" / "batches")) == ["0.parquet", "8.parquet"]

    t0 = time.monotonic()
    ran = snakemake(local, conf=short_paper)
    local_s = time.monotonic() - t0
    assert ran.returncode == 0, ran.stderr[-5000:]
    summaries, tables = compare(local, cluster)
    points = sum(len(pd.read_parquet(p)) for p in cluster.glob("results/*/summary.parquet"))
    print(
        f"\ncluster run (profiles/slurm): {len(submitted)} jobs submitted to SLURM, {done[-1][0]} of {done[-1][1]} "
        f"steps done, {cluster_s:.0f} s; local run (--cores 2): {local_s:.0f} s; {points} points\n"
        f"compared with the local run, cell for cell: {summaries} summaries (results/*/summary.parquet), "
        f"{tables} report tables (report/tables/*): equal"
    )


def test_a_job_that_fails_on_the_cluster_fails_the_run_naming_its_logs(tmp_path, short_paper):
    # a run check that every run fails (0.01 C), found only when the job runs its point
    (short_paper / "study" / "broken.yaml").write_text("scenario: reference\naxes:\n  sim.checks.c_rate_max: 0.01\n")
    run, _ = on_slurm(tmp_path / "cluster", "results/broken/summary.parquet", conf=short_paper)
    assert run.returncode != 0
    log = run.stdout + run.stderr
    assert "Error in rule simulate_batch:" in log, log[-3000:]
    job_log = "results/logs/simulate_batch/broken/all.log"
    slurm_log = re.search(r"\S*\.snakemake/slurm_logs/rule_simulate_batch/broken_all/\d+\.log", log)
    assert job_log in log and slurm_log, log[-3000:]
    assert "beyond sim.checks.c_rate_max=0.01" in (tmp_path / "cluster" / job_log).read_text()
    assert os.path.exists(slurm_log.group(0))  # a failed job's SLURM log is kept
    print(f"\nfailed job on the cluster, named: {job_log}, {slurm_log.group(0)}")
