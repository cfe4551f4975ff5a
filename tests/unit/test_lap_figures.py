"""Figures of a lap of a track (pipelines/reporting/lap_figures.py), drawn from real laps of a small circle."""

import math

import numpy as np
import pandas as pd
import pytest

import model
from pipelines.reporting import event_figures, lap_figures
from pipelines.reporting.figures import Render

RENDER = Render("ebaja-powertrain", 0, 300)
RADIUS_M = 20.0


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Flying laps of a 20 m circle on two surfaces: label -> (timeseries, config)."""
    path = tmp_path_factory.mktemp("track") / "circle.csv"
    a = np.linspace(0.0, 2.0 * math.pi, 401)
    path.write_text("x_m,y_m\n" + "".join(f"{RADIUS_M * math.cos(t):.6f},{RADIUS_M * math.sin(t):.6f}\n" for t in a))
    out = {}
    for surface in ("dry_dirt", "wet_asphalt"):
        cfg = model.compose(["scenario=lap", "cycle/track=csv_file", f"cycle.track.path={path}", f"surface={surface}"])
        run = model.simulate(cfg)
        out[surface] = (run.timeseries, run.raw.config)
        COMPOSED[surface] = cfg
    return out


COMPOSED = {}  # surface -> the composed config of the runs' fixture, as a point's timeseries records it


def _data(tmp_path, kind, runs):
    path = tmp_path / f"{kind}.png"
    lap_figures.lap_figure(kind, runs, "circle", str(path), RENDER)
    return pd.read_csv(tmp_path / "data" / f"{kind}.csv")


@pytest.mark.parametrize("kind", lap_figures.KINDS)
def test_a_lap_figure_is_byte_identical_from_the_same_runs(tmp_path, runs, kind):
    for name in ("a.png", "b.png"):
        lap_figures.lap_figure(kind, runs, "circle", str(tmp_path / name), RENDER)
    assert (tmp_path / "a.png").read_bytes() == (tmp_path / "b.png").read_bytes()


def test_the_flying_lap_is_the_rows_between_one_and_two_lap_lengths(runs):
    ts, _ = runs["dry_dirt"]
    length = 2.0 * math.pi * RADIUS_M
    rows = lap_figures.flying(ts, length)
    d = rows["distance_km"].to_numpy() * 1000.0
    assert d.min() >= length and d.max() <= 2.0 * length
    assert d.max() - d.min() == pytest.approx(length, rel=0.01)


def test_the_speed_figure_draws_limit_profile_and_driven_speed_per_run_and_the_height(tmp_path, runs):
    data = _data(tmp_path, "lap_speed", runs)
    speeds = data[data["panel_title"] == "speed (km/h)"]
    assert speeds["panel"].nunique() == len(runs)
    assert set(speeds["series"]) == {
        "grip limit of the curvature",
        "profile (the driver's target)",
        "driven (full model)",
    }
    assert set(data.loc[data["panel_title"] == "height (m)", "series"]) == {"course height"}


def test_on_a_circle_the_driven_speed_holds_the_profile_under_the_grip_limit(tmp_path, runs):
    data = _data(tmp_path, "lap_speed", runs)
    for panel, part in data[data["panel_title"] == "speed (km/h)"].groupby("panel"):
        by = {s: g["y"].to_numpy() for s, g in part.groupby("series")}
        limit, driven = by["grip limit of the curvature"], by["driven (full model)"]
        assert np.all(by["profile (the driver's target)"] <= limit + 1e-9), panel
        assert np.median(driven) == pytest.approx(np.median(by["profile (the driver's target)"]), rel=0.01), panel


def test_the_gg_diagram_of_a_lap_stays_inside_its_surfaces_friction_ellipse(tmp_path, runs):
    data = _data(tmp_path, "lap_gg", runs)
    for panel, (label, (_, c)) in enumerate(runs.items()):
        part = data[data["panel"] == panel]
        lap = part[part["series"] == "flying lap (full model)"]
        ellipse = part[part["series"] == "friction ellipse, mu g"]
        mu_g = c.surface.d * c.vehicle.gravity_m_s2
        assert np.hypot(ellipse["x"], ellipse["y"]).to_numpy() == pytest.approx(mu_g), label
        reach = np.hypot(lap["x"], lap["y"]).to_numpy()
        # on a circle at steady speed: the lateral acceleration near the planned grip_share of mu g
        assert np.quantile(reach, 0.95) <= mu_g, label
        assert np.median(reach) == pytest.approx(c.cycle.grip_share * mu_g, rel=0.05), label


def test_the_track_figure_draws_the_course_of_each_run_and_its_start_line(tmp_path, runs):
    data = _data(tmp_path, "lap_track", runs)
    assert data["panel"].nunique() == len(runs)
    course = data[(data["panel"] == 0) & (data["series"] == "course")]
    assert np.hypot(course["x"], course["y"]).to_numpy() == pytest.approx(RADIUS_M, rel=0.01)
    assert set(data["series"]) == {"course", "start line"}


def test_a_lap_figure_of_a_run_that_is_no_lap_is_refused_naming_the_point(tmp_path, runs):
    ts, c = runs["dry_dirt"]
    other = model.compose(["scenario=acceleration"])
    with pytest.raises(ValueError, match=r"point mine: its timeseries has no speed_limit_kmh column .*scenario lap"):
        lap_figures.lap_figure(
            "lap_gg", {"mine": (ts.drop(columns=["speed_limit_kmh"]), c)}, "t", str(tmp_path / "x.png"), RENDER
        )
    with pytest.raises(ValueError, match=r"point mine: .*cycle.source="):
        lap_figures.lap_figure("lap_gg", {"mine": (ts, model.to_config(other))}, "t", str(tmp_path / "x.png"), RENDER)


def test_a_study_may_ask_for_the_lap_figures_and_the_rule_draws_them(tmp_path, runs):
    from omegaconf import OmegaConf

    from model.io import write_parquet
    from tests.helpers import ROOT

    paths, points, rows = [], [], []
    for label, (ts, _) in runs.items():
        path = tmp_path / label / "timeseries.parquet"
        path.parent.mkdir()
        write_parquet(ts, str(path), {"model.config": OmegaConf.to_yaml(COMPOSED[label], resolve=True)})
        paths.append(str(path))
        points.append(f"surface={label}")
        rows.append({"point": f"surface={label}", "surface": label})
    pd.DataFrame(rows).to_parquet(tmp_path / "summary.parquet")
    out = tmp_path / "figures" / "study_x.lap_gg.png"
    event_figures.run_study_extra_figure(
        "lap_gg",
        paths,
        points,
        ["surface"],
        str(tmp_path / "summary.parquet"),
        f"{ROOT}/conf/report.yaml",
        "x",
        str(out),
    )
    data = pd.read_csv(tmp_path / "figures" / "data" / "study_x.lap_gg.csv")
    assert data["panel"].nunique() == 2  # a panel per point, labelled by its surface
    assert out.exists()


@pytest.mark.parametrize("kind", lap_figures.KINDS)
def test_a_run_too_short_for_its_flying_lap_gets_an_empty_panel_that_says_so(tmp_path, runs, kind):
    short = {label: (ts.iloc[:20], c) for label, (ts, c) in runs.items()}  # 2 s: not even the out-lap
    lap_figures.lap_figure(kind, short, "circle", str(tmp_path / "short.png"), RENDER)
    assert (tmp_path / "short.png").stat().st_size > 0


def test_a_panel_without_a_flying_lap_says_how_far_the_run_drove():
    ts = pd.DataFrame({"distance_km": [0.0, 0.05]})
    assert lap_figures.panel_title("p", ts, 100.0) == "p: no flying lap (drove 50 m of the 200 m it needs)"
