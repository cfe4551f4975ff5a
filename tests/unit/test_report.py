"""Tables and figures of the report: verdicts against the paper, paper tables, byte-stable figures."""

import dataclasses
import math

import numpy as np
import pandas as pd
import pytest

from pipelines.reporting import figures, tables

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
    return pd.DataFrame(
        {"vehicle.mass_kg": [240, 270, 300], "energy_kwh": [0.9, 1.0, 1.1], "rolling_force_n": [35.3, 39.7, 44.1]}
    )


def test_a_paper_table_pairs_each_published_row_with_our_point_of_the_same_axis_value(mass_study):
    spec = {
        "axis": "vehicle.mass_kg",
        "axis_label": "Mass (kg)",
        "columns": [{"column": "rolling_force_n", "label": "F_roll", "kind": "analytic"}],
        "rows": {300: [44.1], 240: [35.3]},
    }
    table, rows = tables.paper_table(spec, mass_study, 270, DEFAULTS, "Table 5")
    assert list(table["Mass (kg)"]) == [300, 240]
    assert list(table["F_roll ours"]) == [44.1, 35.3]
    assert [r["verdict"] for r in rows] == ["agrees", "agrees"]


def test_relative_to_base_divides_by_the_base_configurations_point(mass_study):
    col = {"column": "energy_kwh", "relative_to_base": True}
    rel = tables.ours_column(mass_study, col, "vehicle.mass_kg", 270)
    assert list(rel.round(12)) == [-0.1, 0.0, 0.1]


def test_a_published_row_without_our_point_is_not_computed(mass_study):
    spec = {
        "axis": "vehicle.mass_kg",
        "axis_label": "m",
        "columns": [{"column": "rolling_force_n", "label": "F_roll", "kind": "analytic"}],
        "rows": {285: [41.9]},
    }
    _, rows = tables.paper_table(spec, mass_study, 270, DEFAULTS, "Table 5")
    assert rows[0]["verdict"] == "not computed"


def test_markdown_cells_show_five_significant_digits_and_a_dash_for_nan():
    md = tables.markdown(pd.DataFrame({"a": [2006.906666, math.nan], "b": ["x|y", None]}))
    assert "| 2006.9 | x\\|y |" in md
    assert "| – | – |" in md


RENDER = figures.Render(svg_hashsalt="test", source_date_epoch=0, data_max_points=500)


def draw_mass_study(mass_study, path, render=RENDER):
    figures.study_figure(
        mass_study, ["vehicle.mass_kg"], ["energy_kwh"], {}, {"tables": {}}, "mass", "Mass", str(path), render
    )


def test_a_study_figure_is_byte_identical_when_drawn_twice(tmp_path, mass_study):
    paths = [tmp_path / "a.png", tmp_path / "b.png"]
    for p in paths:
        draw_mass_study(mass_study, p)
    assert paths[0].read_bytes() == paths[1].read_bytes()


@pytest.mark.parametrize("fmt, stamp", [("svg", b"<dc:date>"), ("pdf", b"/CreationDate"), ("png", b"Software")])
def test_a_figure_carries_no_date_or_version_and_is_byte_identical_at_another_date(tmp_path, mass_study, fmt, stamp):
    first, second = tmp_path / f"a.{fmt}", tmp_path / f"b.{fmt}"
    draw_mass_study(mass_study, first)
    # matplotlib dates a file by SOURCE_DATE_EPOCH, which the render sets: a date, had one been written, differs
    draw_mass_study(mass_study, second, dataclasses.replace(RENDER, source_date_epoch=1_000_000_000))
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


# --------------------------------------------------------------------------
# study figures for larger studies: heat maps, the x axis, legends, paper values off scale


def grid_study():
    """A product of two numeric axes (5 x 4 values) and a one-value axis."""
    mass, drag = np.meshgrid([240, 255, 270, 285, 300], [0.5, 0.7, 0.9, 1.1])
    df = pd.DataFrame(
        {"vehicle.drag_coefficient": drag.ravel(), "driveline.gear_ratio": 8, "vehicle.mass_kg": mass.ravel()}
    )
    df["energy_kwh"] = 0.1 + 0.0002 * df["vehicle.mass_kg"] + 0.03 * df["vehicle.drag_coefficient"]
    df["soc_final"] = 1.0 - df["energy_kwh"] / 6.0
    return df


GRID_AXES = ["vehicle.drag_coefficient", "driveline.gear_ratio", "vehicle.mass_kg"]
LABELS = {"energy_kwh": "Energy (kWh)", "soc_final": "Final SOC (-)", "top_speed_kmh": "Top speed (km/h)"}


def draw(df, axes, columns, published=None, study="s", mode="product", widen_max=4.0):
    import matplotlib.pyplot as plt

    with plt.rc_context(figures.STYLE):
        fig = figures.draw_study_figure(
            df, axes, columns, LABELS, published or {"tables": {}}, study, "S", mode, widen_max
        )
        fig.canvas.draw()
    return fig


def panels(fig):
    return [ax for ax in fig.axes if not hasattr(ax, "_colorbar")]


def test_a_grid_of_two_numeric_axes_gets_a_heat_map_per_quantity_with_a_colour_bar_in_its_units():
    from matplotlib.collections import QuadMesh

    fig = draw(grid_study(), GRID_AXES, ["energy_kwh", "soc_final"])
    heat = panels(fig)
    assert len(heat) == 2 and all(any(isinstance(c, QuadMesh) for c in ax.collections) for ax in heat)
    bars = [ax for ax in fig.axes if hasattr(ax, "_colorbar")]
    assert sorted(b.get_ylabel() for b in bars) == ["Energy (kWh)", "Final SOC (-)"]
    # the axis with more values is x; both are labelled by their config keys
    assert [(ax.get_xlabel(), ax.get_ylabel()) for ax in heat] == [("vehicle.mass_kg", "vehicle.drag_coefficient")] * 2
    assert [t.get_text() for t in heat[0].get_xticklabels()] == ["240", "255", "270", "285", "300"]
    assert "driveline.gear_ratio = 8" in fig._suptitle.get_text()  # the one-value axis is named, not drawn


def test_a_heat_maps_data_hold_every_cell_by_its_row_and_column_values(tmp_path):
    df = grid_study()
    figures.study_figure(
        df, GRID_AXES, ["energy_kwh"], LABELS, {"tables": {}}, "grid", "Grid", str(tmp_path / "study_grid.png"), RENDER
    )
    data = pd.read_csv(tmp_path / "data" / "study_grid.csv")
    assert len(data) == 20 and set(data["panel_title"]) == {"Energy (kWh)"}
    cell = data[(data["series"] == "vehicle.drag_coefficient=0.9") & (data["x"] == 285)]
    want = df[(df["vehicle.drag_coefficient"] == 0.9) & (df["vehicle.mass_kg"] == 285)]["energy_kwh"].iloc[0]
    assert cell["y"].tolist() == pytest.approx([want], rel=1e-9)


def test_a_heat_map_is_byte_identical_when_drawn_twice(tmp_path):
    for name in ("a", "b"):
        figures.study_figure(
            grid_study(),
            GRID_AXES,
            ["energy_kwh", "soc_final"],
            LABELS,
            {"tables": {}},
            "g",
            "Grid",
            str(tmp_path / f"{name}.png"),
            RENDER,
        )
    assert (tmp_path / "a.png").read_bytes() == (tmp_path / "b.png").read_bytes()
    assert (tmp_path / "data" / "a.csv").read_bytes() == (tmp_path / "data" / "b.csv").read_bytes()


@pytest.mark.parametrize(
    "values, mode, want",
    [
        ({}, "product", ("ratio", None, None, ())),
        ({"a": [1], "b": [1, 2, 3]}, "product", ("lines", "b", None, ())),
        ({"a": [1, 2], "b": [1, 2, 3], "c": [7]}, "product", ("lines", "b", None, ("a",))),
        ({"a": [1, 2, 3], "b": [4, 5, 6, 7]}, "product", ("heatmap", "b", "a", ())),
        ({"a": [1, 2, 3], "b": ["x", "y", "z"]}, "product", ("lines", "a", None, ("b",))),  # not numeric
        ({"a": [1, 2, 3], "b": [4, 5, 6, 7]}, "zip", ("lines", "b", None, ())),  # zip: one line
        ({"a": [1, 2, 3], "b": [4, 5, 6], "c": [1, 2]}, "product", ("lines", "a", None, ("b", "c"))),
    ],
)
def test_the_layout_takes_the_axis_with_the_most_values_as_x_and_never_one_of_one_value(values, mode, want):
    layout = figures.study_layout(values, mode)
    assert (layout.kind, layout.x, layout.y, layout.groups) == want
    assert layout.x is None or len(values[layout.x]) > 1


def test_a_study_whose_first_axis_has_one_value_is_drawn_against_its_longest_axis():
    df = pd.DataFrame(
        {
            "driveline.gear_ratio": [8] * 6,
            "vehicle.mass_kg": [240, 270, 300] * 2,
            "motor": ["pmsm_8p4kw"] * 3 + ["pmsm_8p4kw_losses"] * 3,
            "energy_kwh": [1.0, 1.1, 1.2, 1.3, 1.4, 1.5],
        }
    )
    fig = draw(df, ["driveline.gear_ratio", "vehicle.mass_kg", "motor"], ["energy_kwh"])
    (ax,) = panels(fig)
    assert ax.get_xlabel() == "vehicle.mass_kg"
    assert [line.get_label() for line in ax.get_lines()] == ["motor=pmsm_8p4kw", "motor=pmsm_8p4kw_losses"]
    assert [list(line.get_xdata()) for line in ax.get_lines()] == [[240, 270, 300]] * 2


def _overlaps(a, b) -> bool:
    return a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1


@pytest.mark.parametrize("groups", [1, 4, 12])
def test_the_legend_sits_in_a_strip_of_its_own_clear_of_every_panel_and_its_tick_labels(groups):
    rows = [
        {
            "vehicle.mass_kg": m,
            "cycle": f"cycle_{g}",
            "energy_kwh": 0.001 * m + g,
            "soc_final": 0.5 + 0.01 * g + 0.0001 * m,
            "top_speed_kmh": 60 + g,
        }
        for g in range(groups)
        for m in (240, 255, 270, 285, 300)
    ]
    published = {
        "tables": {
            "t": {
                "study": "s",
                "axis": "vehicle.mass_kg",
                "columns": [{"column": "energy_kwh"}],
                "rows": {240: [0.3], 300: [900.0]},
            }
        }
    }
    fig = draw(
        pd.DataFrame(rows), ["vehicle.mass_kg", "cycle"], ["energy_kwh", "soc_final", "top_speed_kmh"], published
    )
    renderer = fig.canvas.get_renderer()
    assert all(ax.get_legend() is None for ax in fig.axes)  # no legend inside a panel
    (legend,) = fig.legends
    box = legend.get_window_extent(renderer)
    for ax in fig.axes:
        assert not _overlaps(box, ax.get_tightbbox(renderer)), ax.get_title()
    assert box.x0 >= 0 and box.x1 <= fig.bbox.x1 and box.y0 >= 0  # and inside the figure


def test_a_paper_value_far_beyond_a_varying_panel_is_marked_at_its_edge_within_the_limits_with_its_value():
    df = pd.DataFrame({"driveline.gear_ratio": [6, 7, 8, 9, 10], "energy_kwh": [1.50, 1.55, 1.60, 1.66, 1.70]})
    published = {
        "tables": {
            "t4": {
                "study": "g",
                "axis": "driveline.gear_ratio",
                "columns": [{"column": "energy_kwh"}],
                "rows": {6: [5.12], 8: [1.61], 10: [0.2]},
            }
        }
    }
    fig = draw(df, ["driveline.gear_ratio"], ["energy_kwh"], published, study="g")
    (ax,) = panels(fig)
    lo, hi = ax.get_ylim()
    assert hi < 2.0  # our range kept: widening to 5.12 would flatten ours
    lines = {line.get_label(): line for line in ax.get_lines() if line.get_marker() in ("^", "v", "x")}
    assert list(lines["paper"].get_ydata()) == [1.61]
    off = [line for line in ax.get_lines() if line.get_label() == figures.OFF_SCALE]
    assert sorted(float(x) for line in off for x in line.get_xdata()) == [6.0, 10.0]
    for line in off:
        assert all(lo < y < hi for y in line.get_ydata())
    texts = [t.get_text() for t in ax.texts]
    assert "5.12" in texts and "0.2" in texts
    # and its value stays clear of our line: the marker sits above (below) every point of ours
    top = next(line for line in off if line.get_marker() == "^")
    assert top.get_ydata()[0] > 1.70


def test_a_paper_value_beyond_a_flat_panel_widens_it_so_the_value_is_drawn():
    """The gear study: our energy does not depend on G_r, the paper's 4.5 to 5.1 kWh do."""
    df = pd.DataFrame({"driveline.gear_ratio": [6, 7, 8, 9, 10], "energy_kwh": [1.54] * 5, "soc_final": [0.76] * 5})
    published = {
        "tables": {
            "t4": {
                "study": "g",
                "axis": "driveline.gear_ratio",
                "columns": [{"column": "energy_kwh"}, {"column": "soc_final"}],
                "rows": {6: [5.12, 0.112], 8: [4.51, 0.217], 10: [4.95, 0.141]},
            }
        }
    }
    fig = draw(df, ["driveline.gear_ratio"], ["energy_kwh", "soc_final"], published, study="g")
    for ax, ours, want in zip(panels(fig), (1.54, 0.76), ([5.12, 4.51, 4.95], [0.112, 0.217, 0.141]), strict=True):
        lo, hi = ax.get_ylim()
        paper = next(line for line in ax.get_lines() if line.get_label() == "paper")
        assert list(paper.get_ydata()) == want
        assert all(lo < y < hi for y in [*want, ours])


@pytest.mark.parametrize(
    "ours, paper, widen",
    [
        ([1.0, 2.0], [2.5], True),  # just beyond: widen
        ([1.0, 2.0], [50.0], False),  # far beyond a varying column: off scale
        ([1.54, 1.54], [5.12], True),  # a flat column always widens
        ([1.0, 2.0], [1.5], True),  # inside: nothing to do
    ],
)
def test_y_limits_widen_up_to_widen_max_times_our_range_then_mark_off_scale(ours, paper, widen):
    (lo, hi), off = figures.y_limits(np.array(ours), np.array(paper), widen_max=4.0)
    assert (not off.any()) == widen
    assert all(lo < p < hi for p in paper) == widen


def _section(tmp_path, points, sensitivity=False):
    from pipelines.reporting import report

    tables = tmp_path / "report" / "tables"
    tables.mkdir(parents=True, exist_ok=True)
    (tables / "study_s.md").write_text("| point |\n|---|\n" + "".join(f"| {i} |\n" for i in range(points)))
    (tables / "sensitivity_s.md").write_text("| output | axis | S1 |\n")
    info = {
        "description": "a study",
        "scenario": "reference",
        "mode": "lhs",
        "axes": ["vehicle.mass_kg"],
        "points": points,
        "values": {"vehicle.mass_kg": list(range(points))},
        "sensitivity": sensitivity,
    }
    return "\n".join(
        report.study_sections(
            {"s": info}, {"s": str(tables / "study_s.md")}, {"s": str(tmp_path / "report" / "figures" / "study_s.png")}
        )
    )


def test_a_study_table_of_a_few_points_is_written_into_the_report(tmp_path):
    assert "| 49 |" in _section(tmp_path, 50)


def test_a_study_of_hundreds_of_points_is_linked_from_the_report_not_written_into_it(tmp_path):
    text = _section(tmp_path, 768)
    assert "| 1 |" not in text
    assert "Its 768 points, a row each:" in text and ".csv" in text


def test_a_sensitivity_study_shows_its_indices_and_their_figure(tmp_path):
    text = _section(tmp_path, 768, sensitivity=True)
    assert "| output | axis | S1 |" in text
    assert "figures/sensitivity_s.png" in text


def test_the_readme_lists_the_baselines_scenarios_not_those_a_users_study_adds(tmp_path):
    import os
    import shutil

    from pipelines.planning.plan import Plan
    from tests.helpers import ROOT, write_study

    conf = tmp_path / "conf"
    shutil.copytree(os.path.join(ROOT, "conf"), conf)
    write_study(conf, "launch", "scenario: acceleration\naxes:\n  surface: dry_dirt, ice\n")
    plan = Plan.load(str(conf))
    baseline = ["reference", "gear_ratio", "vehicle_mass", "battery_config", "sensitivity_vehicle"]
    assert "acceleration" in plan.scenarios()
    assert sorted(plan.scenarios(baseline)) == ["endurance_4h", "reference", "to_cutoff"]


def _one_point_section(tmp_path, info, extra_captions):
    """The report's section of a one-point study s of `info` (study_info's fields), as text."""
    from pipelines.reporting import report

    tables = tmp_path / "report" / "tables"
    tables.mkdir(parents=True)
    (tables / "study_s.md").write_text("| point |\n|---|\n| 1 |\n")
    return "\n".join(
        report.study_sections(
            {"s": info},
            {"s": str(tables / "study_s.md")},
            {"s": str(tmp_path / "report" / "figures" / "study_s.png")},
            extra_captions=extra_captions,
        )
    )


def test_a_study_section_shows_the_figures_its_file_asks_for_with_their_captions(tmp_path):
    info = {
        "description": "launch",
        "scenario": "acceleration",
        "mode": "product",
        "axes": ["surface"],
        "points": 1,
        "values": {"surface": ["ice"]},
        "extra_figures": ["runs"],
    }
    text = _one_point_section(tmp_path, info, {"runs": "Speed and distance."})
    assert "![study s, runs](figures/study_s.runs.png)" in text
    assert "*launch: Speed and distance.*" in text


def test_a_rule_figures_caption_is_its_studys_own(tmp_path):
    from pipelines.reporting.report import study_info

    class Study:
        description, scenario, mode, axes, points, extra_figures = "d", "reference", "product", {}, [1], ("pack",)

    info = study_info(Study(), {"errors": "its own caption"})
    assert info["extra_figures"] == ["pack", "errors"]
    text = _one_point_section(tmp_path, info, {"pack": "the pack", "errors": "another study's"})
    assert "*d: the pack*" in text and "*d: its own caption*" in text and "another study's" not in text


def test_a_paper_tables_notes_go_under_its_markdown_not_into_its_csv(tmp_path):
    df = pd.DataFrame({"a": [1.0]})
    tables.write_table(df, str(tmp_path / "t.csv"), str(tmp_path / "t.md"), "T", ["Why a moved.", "Why b did."])
    assert (tmp_path / "t.md").read_text().endswith("| 1 |\n\nWhy a moved.\n\nWhy b did.\n")
    assert list(pd.read_csv(tmp_path / "t.csv").columns) == ["a"]


def test_a_column_a_study_file_names_must_be_in_its_summary():
    summary = pd.DataFrame({"point": ["p"], "energy_kwh": [1.0]})
    figures.check_study_columns("s", summary, figure_columns=["energy_kwh"])
    with pytest.raises(ValueError, match=r"conf/study/s.yaml: table_columns: \['time_s'\] not a column"):
        figures.check_study_columns("s", summary, table_columns=["energy_kwh", "time_s"])


def test_a_decision_section_states_the_pick_and_shows_its_figure_and_front(tmp_path):
    from pipelines.analysis import decision
    from pipelines.reporting import report
    from tests.unit.test_decision import ROWS, D, _summaries

    table = decision.decide(decision.join(_summaries(ROWS), D), D)
    path = tmp_path / "report" / "tables" / "decision_d.csv"
    path.parent.mkdir(parents=True)
    table.to_csv(path, index=False)
    text = "\n".join(report.decision_sections({"d": D.as_params()}, {"d": str(path)}))
    assert text.startswith("### d: Gear")
    assert "**The model recommends g = 6.5** (the paper: 8.0)." in text
    assert "![decision d](figures/decision_d.png)" in text
    assert "**The front per condition, and the paper's design**" in text
    assert "[tables/decision_d.md](tables/decision_d.md)" in text


def test_a_heat_maps_cells_are_written_with_the_digits_that_tell_them_apart():
    df = grid_study()
    df["cell_temperature_peak_k"] = (
        293.1 + 0.9 * (df["vehicle.mass_kg"] - 240) / 60 * df["vehicle.drag_coefficient"] / 1.1
    )
    fig = draw(df, GRID_AXES, ["cell_temperature_peak_k"])
    texts = sorted({t.get_text() for t in panels(fig)[0].texts})
    assert len(texts) > 5 and texts[0] == "293.1" and texts[-1] == "294.0", texts  # not "293" in every cell


def test_a_categorical_axis_is_drawn_as_points_not_joined_by_lines():
    df = pd.DataFrame({"surface": ["dry_dirt", "ice", "wet_asphalt"], "energy_kwh": [0.07, 0.05, 0.06]})
    fig = draw(df, ["surface"], ["energy_kwh"])
    (line,) = panels(fig)[0].get_lines()
    assert line.get_linestyle() == "None" and line.get_marker() == "o"
    assert [t.get_text() for t in panels(fig)[0].get_xticklabels()] == ["dry_dirt", "ice", "wet_asphalt"]


@pytest.mark.parametrize("n", [8, 64])
def test_a_sampled_axis_gets_round_ticks_not_one_per_sampled_value(n):
    rng = np.random.default_rng(1)
    df = pd.DataFrame({"vehicle.mass_kg": 240.0 + 60.0 * rng.random(n)})
    df["energy_kwh"] = 0.1 + 0.0002 * df["vehicle.mass_kg"]
    fig = draw(df, ["vehicle.mass_kg"], ["energy_kwh"], mode="lhs")
    ticks = panels(fig)[0].get_xticks()
    assert len(ticks) <= 10  # the locator's, with one either side of the view
    assert all(float(t) == round(float(t)) for t in ticks)  # 240, 250, ...: the locator's, not 243.17


def test_a_grid_axis_of_few_values_gets_a_tick_per_value():
    df = pd.DataFrame({"driveline.gear_ratio": [6.0, 7.5, 9.0], "energy_kwh": [0.07, 0.05, 0.06]})
    fig = draw(df, ["driveline.gear_ratio"], ["energy_kwh"])
    assert [t.get_text() for t in panels(fig)[0].get_xticklabels()] == ["6.0", "7.5", "9.0"]


def _tick_rotations(fig):
    return {t.get_rotation() for t in panels(fig)[0].get_xticklabels()}


def test_a_grid_axis_whose_neighbouring_labels_would_overlap_stands_its_labels_upright():
    values = [0.0, 0.0025, 0.005, 0.01, 0.02]  # unevenly spaced: the first three labels would run together
    columns = ["energy_kwh", "distance_km", "soc_final", "time_s"]  # four panels, three to a row, as the study's
    df = pd.DataFrame(
        {"battery.sensors.current_offset_c_rate": values, **{c: [0.1, 0.2, 0.3, 0.4, 0.5] for c in columns}}
    )
    fig = draw(df, ["battery.sensors.current_offset_c_rate"], columns)
    assert _tick_rotations(fig) == {90.0}
    assert [t.get_text() for t in panels(fig)[0].get_xticklabels()] == ["0.0", "0.0025", "0.005", "0.01", "0.02"]


def test_a_grid_axis_whose_labels_fit_keeps_them_level():
    columns = ["energy_kwh", "distance_km", "soc_final", "time_s"]
    df = pd.DataFrame(
        {"driveline.gear_ratio": [6.0, 7.0, 8.0, 9.0, 10.0], **{c: [0.1, 0.2, 0.3, 0.4, 0.5] for c in columns}}
    )
    assert _tick_rotations(draw(df, ["driveline.gear_ratio"], columns)) == {0.0}


def test_a_grid_axis_is_labelled_as_its_study_file_writes_it_not_as_the_config_holds_it():
    from pipelines.reporting.figures import grid_labels

    df = pd.DataFrame(
        {"vehicle.mass_kg": [255.0, 240.0], "point": ["vehicle.mass_kg=255", "vehicle.mass_kg=240"]}
    )  # the summary holds the config's 240.0; the study file and the ids say 240
    assert grid_labels(df, "vehicle.mass_kg") == ["240", "255"]
    assert grid_labels(df.drop(columns="point"), "vehicle.mass_kg") == ["240.0", "255.0"]
