"""The SOC-estimation figure (pipelines/reporting/soc_estimation.py), on small synthetic tables."""

import os

import numpy as np
import pandas as pd
import pytest

from pipelines.reporting import figures, soc_estimation
from pipelines.reporting.soc_estimation import NOISE, OFFSET, START
from tests.helpers import ROOT

RENDER = figures.Render(svg_hashsalt="test", source_date_epoch=0, data_max_points=500)


def summary():
    """A grid of 3 offsets x 2 voltage noises x 2 starts; CC's error grows with the offset, the EKF's does not."""
    rows = []
    for offset in (0.0, 0.01, 0.02):
        for noise in (0.005, 0.1):
            for start in (1.0, 0.8):
                cc = 1e-4 + 4 * offset + (1.0 - start)
                ekf = 1e-4 + noise / 50
                rows.append(
                    {
                        OFFSET: offset,
                        NOISE: noise,
                        START: start,
                        "soc_error_rms_cc": cc,
                        "soc_error_max_cc": 2 * cc,
                        "soc_error_rms_ekf": ekf,
                        "soc_error_max_ekf": 2 * ekf,
                    }
                )
    return pd.DataFrame(rows)


def trace(start, n=50):
    """Two modules' true SOC and estimates, every other row sampled."""
    t = np.arange(n) * 10.0
    cols = {"time_s": t}
    for m in (1, 2):
        true = 1.0 - 1e-5 * t
        cols[f"module_{m}_soc"] = true
        cc = true + (start - 1.0) - 1e-6 * m * t
        ekf = true + 1e-4 * m
        cc[1::2] = np.nan
        ekf[1::2] = np.nan
        cols[f"module_{m}_soc_cc"] = cc
        cols[f"module_{m}_soc_ekf"] = ekf
    return pd.DataFrame(cols)


def draw(path):
    soc_estimation.figure(summary(), [(1.0, 0.01, trace(1.0)), (0.8, 0.01, trace(0.8))], str(path), RENDER)
    return pd.read_csv(path.parent / "data" / (path.stem + ".csv"))


def test_coulomb_counting_is_drawn_once_and_the_ekf_once_per_voltage_noise(tmp_path):
    data = draw(tmp_path / "soc.png")
    series = data[data["panel"] == 0].groupby("series")["x"].apply(list).to_dict()
    assert set(series) == {"Coulomb counting", "EKF, voltage noise 5 mV", "EKF, voltage noise 100 mV"}
    assert all(x == [0.0, 1.0, 2.0] for x in series.values())  # the offset in % of 1C
    cc = data[(data["panel"] == 0) & (data["series"] == "Coulomb counting")]["y"].to_numpy()
    assert cc == pytest.approx([1e-4, 1e-4 + 0.04, 1e-4 + 0.08])  # started at the truth


def test_the_panel_against_time_draws_each_estimator_from_each_start_at_the_sampled_rows(tmp_path):
    data = draw(tmp_path / "soc.png")
    last = data[data["panel"] == data["panel"].max()]
    assert set(last["series"]) == {f"{e}, started at {s}" for e in ("Coulomb counting", "EKF") for s in ("1", "0.8")}
    ekf = last[last["series"] == "EKF, started at 1"]
    assert ekf["x"].to_numpy() == pytest.approx(np.arange(0, 500, 20) / 3600.0)
    assert ekf["y"].to_numpy() == pytest.approx(2e-4)  # module 2's, the worse


def test_the_figure_is_byte_identical_when_drawn_twice(tmp_path):
    draw(tmp_path / "a.png")
    draw(tmp_path / "b.png")
    assert (tmp_path / "a.png").read_bytes() == (tmp_path / "b.png").read_bytes()


def test_a_summary_without_the_estimators_columns_is_refused_naming_the_file_and_the_column(tmp_path):
    path = tmp_path / "summary.parquet"
    summary().drop(columns=["soc_error_rms_ekf"]).to_parquet(path)
    with pytest.raises(soc_estimation.EstimationFigureError) as err:
        soc_estimation.run(str(path), [], os.path.join(ROOT, "conf", "report.yaml"), str(tmp_path / "soc.png"))
    assert f"{path}: no column soc_error_rms_ekf" in str(err.value)


def test_a_studys_soc_error_figure_draws_each_estimator_of_each_point_against_time(tmp_path):
    from pipelines.reporting import event_figures

    runs = {"battery.estimator.soc_initial=1.0": trace(1.0), "battery.estimator.soc_initial=0.8": trace(0.8)}
    event_figures.soc_error_figure(runs, "trace", str(tmp_path / "e.png"), RENDER)
    data = pd.read_csv(tmp_path / "data" / "e.csv")
    assert set(data["series"]) == {f"{e}, {label}" for e in ("Coulomb counting", "EKF") for label in runs}
    ekf = data[data["series"] == "EKF, battery.estimator.soc_initial=1.0"]
    assert ekf["x"].to_numpy() == pytest.approx(np.arange(0, 500, 20))  # seconds: a run shorter than 2 h
    assert ekf["y"].to_numpy() == pytest.approx(2e-4)


def test_a_soc_error_figure_of_runs_without_the_estimator_is_refused_naming_the_point(tmp_path):
    from pipelines.reporting import event_figures

    bare = trace(1.0).drop(columns=[c for c in trace(1.0).columns if c.endswith(("_cc", "_ekf"))])
    with pytest.raises(ValueError, match="point surface=dry_dirt: its timeseries has no estimator columns"):
        event_figures.soc_error_figure({"surface=dry_dirt": bare}, "t", str(tmp_path / "e.png"), RENDER)
