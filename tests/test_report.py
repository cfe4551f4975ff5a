"""Tables and figures of the report: verdicts against the paper, paper tables, byte-stable figures."""

import math
import time

import numpy as np
import pandas as pd
import pytest

from pipelines import figures, tables

DEFAULTS = {"analytic": 0.005, "simulated": 0.05}


def test_a_value_within_the_relative_tolerance_agrees():
    assert tables.verdict(100.0, 100.4, {"rel": 0.005}) == "agrees"


def test_a_value_outside_the_relative_tolerance_differs():
    assert tables.verdict(100.0, 100.6, {"rel": 0.005}) == "differs"


def test_an_absolute_tolerance_is_used_where_given():
    assert tables.verdict(0.0, 0.015, {"abs": 0.02}) == "agrees"
    assert tables.verdict(-0.11, -0.066, {"abs": 0.02}) == "differs"


def test_a_missing_value_is_not_computed_rather_than_agreeing():
    assert tables.verdict(95.0, math.nan, {"rel": 0.15}) == "not computed"


def test_the_reason_is_given_only_when_the_numbers_differ():
    spec = {"kind": "analytic", "reason": "arithmetic slip"}
    assert tables.comparison_row("t", "q", "", "N", 2006.2, 2006.9, spec, DEFAULTS)["reason"] == ""
    assert tables.comparison_row("t", "q", "", "N", 2006.2, 2100.0, spec, DEFAULTS)["reason"] == "arithmetic slip"


@pytest.fixture
def mass_study():
    return pd.DataFrame({"vehicle.mass_kg": [240, 270, 300], "energy_kwh": [0.9, 1.0, 1.1],
                         "rolling_force_n": [35.3, 39.7, 44.1]})


def test_a_paper_table_pairs_each_published_row_with_our_point_of_the_same_axis_value(mass_study):
    spec = {"axis": "vehicle.mass_kg", "axis_label": "Mass (kg)",
            "columns": [{"column": "rolling_force_n", "label": "F_roll", "kind": "analytic"}],
            "rows": {300: [44.1], 240: [35.3]}}
    table, rows = tables.paper_table(spec, mass_study, 270, DEFAULTS, "Table 5")
    assert list(table["Mass (kg)"]) == [300, 240]
    assert list(table["F_roll ours"]) == [44.1, 35.3]
    assert [r["verdict"] for r in rows] == ["agrees", "agrees"]


def test_relative_to_base_divides_by_the_base_configurations_point(mass_study):
    col = {"column": "energy_kwh", "relative_to_base": True}
    rel = tables.ours_column(mass_study, col, "vehicle.mass_kg", 270)
    assert list(rel.round(12)) == [-0.1, 0.0, 0.1]


def test_a_published_row_without_our_point_is_not_computed(mass_study):
    spec = {"axis": "vehicle.mass_kg", "axis_label": "m",
            "columns": [{"column": "rolling_force_n", "label": "F_roll", "kind": "analytic"}],
            "rows": {285: [41.9]}}
    _, rows = tables.paper_table(spec, mass_study, 270, DEFAULTS, "Table 5")
    assert rows[0]["verdict"] == "not computed"


def test_markdown_cells_show_five_significant_digits_and_a_dash_for_nan():
    md = tables.markdown(pd.DataFrame({"a": [2006.906666, math.nan], "b": ["x|y", None]}))
    assert "| 2006.9 | x\\|y |" in md
    assert "| – | – |" in md


RENDER = figures.Render(svg_hashsalt="test", source_date_epoch=0, data_max_points=500)


def draw_mass_study(mass_study, path, render=RENDER):
    figures.study_figure(mass_study, ["vehicle.mass_kg"], ["energy_kwh"], {}, {"tables": {}}, "mass",
                         "Mass", str(path), render)


def test_a_study_figure_is_byte_identical_when_drawn_twice(tmp_path, mass_study):
    paths = [tmp_path / "a.png", tmp_path / "b.png"]
    for p in paths:
        draw_mass_study(mass_study, p)
    assert paths[0].read_bytes() == paths[1].read_bytes()


@pytest.mark.parametrize("fmt, stamp", [("svg", b"<dc:date>"), ("pdf", b"/CreationDate"), ("png", b"Software")])
def test_a_figure_carries_no_date_or_version_and_is_byte_identical_a_second_later(tmp_path, mass_study, fmt,
                                                                                 stamp):
    first, second = tmp_path / f"a.{fmt}", tmp_path / f"b.{fmt}"
    draw_mass_study(mass_study, first)
    time.sleep(1.1)   # a date stamp, had one been written, would now differ
    draw_mass_study(mass_study, second)
    assert stamp not in first.read_bytes()
    assert first.read_bytes() == second.read_bytes()


def test_a_figure_writes_the_data_it_plots_beside_it(tmp_path, mass_study):
    draw_mass_study(mass_study, tmp_path / "study_mass.png")
    data = pd.read_csv(tmp_path / "data" / "study_mass.csv")
    energy = data[data["panel_title"] == "energy_kwh"]
    assert list(energy["x"]) == list(mass_study["vehicle.mass_kg"])
    assert list(energy["y"]) == pytest.approx(list(mass_study["energy_kwh"]), rel=1e-9)


def test_figure_data_decimates_a_long_series_keeping_its_last_point():
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    ax.plot(np.arange(10001.0), np.arange(10001.0) ** 2)
    data = figures.figure_data(fig, max_points=500)
    plt.close(fig)
    assert len(data) <= 501
    assert data["x"].iloc[-1] == 10000.0 and data["y"].iloc[-1] == 1e8
