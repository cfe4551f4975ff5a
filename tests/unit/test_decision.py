"""Decisions (pipelines/analysis/decision.py, pipelines/schemas/decision.py): the Pareto front, the shortfalls,
the pick, the file."""

import math
import os
import shutil

import numpy as np
import pandas as pd
import pytest

from pipelines.analysis import decision
from pipelines.schemas.decision import Decision, DecisionError, Objective, read_decision
from tests.helpers import ROOT

D = Decision(
    name="d",
    path="conf/decision/d.yaml",
    description="Gear",
    design="g",
    per=("surface",),
    objectives=(
        Objective("acc", "time_s", "minimize", "time (s)"),
        Objective("end", "wh_km", "minimize", "energy (Wh/km)"),
        Objective("hill", "grade_deg", "maximize", "grade (deg)"),
    ),
    rule="minimax_shortfall",
    paper=8.0,
)


def _summaries(rows):
    """Three studies' summaries from rows (surface, g, time_s, wh_km, grade_deg)."""
    df = pd.DataFrame(rows, columns=["surface", "g", "time_s", "wh_km", "grade_deg"])
    df["point"] = [f"g={g},surface={s}" for s, g in zip(df["surface"], df["g"], strict=True)]
    keys = ["point", "g", "surface"]
    return {"acc": df[[*keys, "time_s"]], "end": df[[*keys, "wh_km"]], "hill": df[[*keys, "grade_deg"]]}


ROWS = [
    ("dirt", 5.0, 5.0, 60.0, 20.0),
    ("dirt", 6.5, 5.2, 56.0, 20.0),
    ("dirt", 8.0, 5.3, 57.0, 20.0),
    ("wet", 5.0, 5.6, 41.0, 25.0),
    ("wet", 6.5, 5.1, 40.5, 30.0),
    ("wet", 8.0, 5.0, 42.0, 30.0),
]


# ---- the front


def test_a_row_better_or_equal_on_every_objective_and_better_on_one_dominates():
    front = decision.non_dominated(np.array([[1.0, 2.0], [2.0, 1.0], [2.0, 2.0]]), [False, False])
    assert list(front) == [True, True, False]


def test_a_maximised_objective_dominates_by_the_larger_value():
    front = decision.non_dominated(np.array([[1.0, 10.0], [1.0, 12.0]]), [False, True])
    assert list(front) == [False, True]


def test_equal_rows_do_not_dominate_each_other():
    assert list(decision.non_dominated(np.array([[1.0, 1.0], [1.0, 1.0]]), [False, False])) == [True, True]


def test_an_objective_a_run_never_reached_counts_as_the_worst():
    front = decision.non_dominated(np.array([[math.nan, 2.0], [1.0, 1.0]]), [False, False])
    assert list(front) == [False, True]


def test_the_dominators_of_a_row_are_the_rows_that_dominate_it():
    values = np.array([[1.0, 1.0], [2.0, 2.0], [3.0, 3.0]])
    assert list(decision.dominators(values, [False, False], 2)) == [0, 1]


# ---- shortfalls


def test_a_shortfall_is_relative_to_the_best_value_of_its_objective():
    short = decision.shortfalls(np.array([[10.0, 10.0], [11.0, 8.0]]), [False, True])
    assert short[0].tolist() == [0.0, 0.0]
    assert short[1] == pytest.approx([0.1, 0.2])


def test_a_nan_is_infinitely_short_and_so_is_any_other_value_beside_a_best_of_zero():
    short = decision.shortfalls(np.array([[math.nan, 0.0], [1.0, 0.5]]), [False, False])
    assert short[0, 0] == math.inf and short[1, 0] == 0.0
    assert short[0, 1] == 0.0 and short[1, 1] == math.inf


# ---- the decision table


def test_the_join_gives_a_row_per_design_and_condition_with_every_objective():
    joined = decision.join(_summaries(ROWS), D)
    assert list(joined.columns) == ["surface", "g", "time_s", "wh_km", "grade_deg"]
    assert len(joined) == 6


def test_a_study_without_a_point_of_the_others_is_refused_naming_it():
    summaries = _summaries(ROWS)
    summaries["end"] = summaries["end"].iloc[:-1]
    with pytest.raises(DecisionError, match="study end's points are not those of acc"):
        decision.join(summaries, D)


def test_a_study_without_its_objectives_column_is_refused_naming_the_column():
    summaries = _summaries(ROWS)
    summaries["hill"] = summaries["hill"].drop(columns="grade_deg")
    with pytest.raises(DecisionError, match="study hill's summary has no column 'grade_deg'"):
        decision.join(summaries, D)


def test_each_condition_gets_its_own_front():
    table = decision.decide(decision.join(_summaries(ROWS), D), D)
    front = table[table["non_dominated"]]
    assert sorted(front[front["surface"] == "dirt"]["g"]) == [5.0, 6.5]  # 8.0 is beaten by 6.5 on dirt
    assert sorted(front[front["surface"] == "wet"]["g"]) == [6.5, 8.0]
    assert table.set_index(["surface", "g"]).at[("dirt", 8.0), "dominated_by"] == "6.5"


def test_the_pick_of_a_condition_is_the_design_of_its_front_that_falls_least_short():
    table = decision.decide(decision.join(_summaries(ROWS), D), D).set_index(["surface", "g"])
    # dirt: 5.0 is 7.1 % short on energy, 6.5 is 4 % short on time
    assert table.at[("dirt", 6.5), "shortfall_max_pct"] == pytest.approx(4.0)
    assert table.at[("dirt", 6.5), "shortfall_max_of"] == "time (s)"
    assert table["recommended"].groupby("surface").sum().tolist() == [1, 1]
    assert table.at[("dirt", 6.5), "recommended"] and table.at[("wet", 6.5), "recommended"]
    assert table.at[("wet", 8.0), "shortfall_max_pct"] == pytest.approx(100 * 1.5 / 40.5)  # short on energy


def test_the_overall_pick_falls_least_short_on_any_condition():
    table = decision.decide(decision.join(_summaries(ROWS), D), D)
    overall = table[table["recommended_overall"]]
    assert set(overall["g"]) == {6.5}  # at most 4 % short (dirt time); 8.0 is 6 % short (dirt time)
    assert overall["shortfall_max_overall_pct"].iloc[0] == pytest.approx(4.0)


def test_a_tie_goes_to_the_smaller_sum_of_shortfalls_then_to_the_first_design():
    worst = np.array([0.1, 0.1, 0.1])
    assert decision._pick(worst, np.array([0.3, 0.2, 0.2]), np.array([True, True, True])) == 1


LAPS = Decision(
    name="laps",
    path="conf/decision/laps.yaml",
    description="Gear",
    design="g",
    per=("surface",),
    objectives=(
        Objective("acc", "time_s", "minimize", "time (s)"),
        Objective("end", "laps", "maximize", "laps (-)"),
    ),
    rule="minimax_shortfall",
    paper=7.0,
)


def _laps_table(rows):
    df = pd.DataFrame(rows, columns=["surface", "g", "time_s", "laps"])
    df["point"] = [f"g={g},surface={s}" for s, g in zip(df["surface"], df["g"], strict=True)]
    summaries = {"acc": df[["point", "g", "surface", "time_s"]], "end": df[["point", "g", "surface", "laps"]]}
    return decision.decide(decision.join(summaries, LAPS), LAPS)


def test_designs_a_whole_lap_short_tie_exactly_and_the_tie_goes_to_the_smaller_sum_of_shortfalls():
    # On "a" 5 and 6 both complete 11 of the best 12 laps (8.33 % short, their largest shortfall); on "b"
    # 5 is 2 % slower than 6: the overall pick is 6, though 5 comes first.
    table = _laps_table(
        [
            ("a", 5.0, 5.0, 11),
            ("a", 6.0, 5.0, 11),
            ("a", 7.0, 6.0, 12),
            ("b", 5.0, 5.1, 12),
            ("b", 6.0, 5.0, 12),
            ("b", 7.0, 5.3, 12),
        ]
    ).set_index(["surface", "g"])
    assert table.at[("a", 5.0), "shortfall_max_pct"] == table.at[("a", 6.0), "shortfall_max_pct"]
    assert table.at[("a", 5.0), "shortfall_max_pct"] == pytest.approx(100.0 / 12.0)
    assert table.at[("a", 5.0), "shortfall_max_overall_pct"] == table.at[("a", 6.0), "shortfall_max_overall_pct"]
    assert set(table.index[table["recommended_overall"]].get_level_values("g")) == {6.0}


def test_equal_designs_on_whole_laps_both_stay_on_the_front_and_the_first_is_picked():
    table = _laps_table([("a", 5.0, 5.0, 11), ("a", 6.0, 5.0, 11), ("a", 7.0, 6.0, 12)])
    assert table["non_dominated"].tolist() == [True, True, True]
    assert table["recommended"].tolist() == [True, False, False]


def test_the_pick_is_set_beside_the_papers_design_on_every_objective_and_condition():
    table = decision.decide(decision.join(_summaries(ROWS), D), D)
    cmp = decision.against_paper(table, D).set_index(["surface", "objective"])
    assert list(cmp.columns) == ["best", "g = 6.5", "g = 6.5, short (%)", "paper, 8.0", "paper, 8.0, short (%)"]
    assert len(cmp) == 6  # two surfaces, three objectives
    dirt_time = cmp.loc[("dirt", "time (s)")]
    assert (dirt_time["best"], dirt_time["g = 6.5"], dirt_time["paper, 8.0"]) == (5.0, 5.2, 5.3)
    assert dirt_time["g = 6.5, short (%)"] == pytest.approx(4.0) and dirt_time["paper, 8.0, short (%)"] == 6.0
    assert cmp.loc[("wet", "grade (deg)"), "g = 6.5, short (%)"] == 0.0


def test_the_text_counts_the_objectives_on_which_the_pick_beats_the_papers_design():
    table = decision.decide(decision.join(_summaries(ROWS), D), D)
    text = "\n".join(decision.decision_text(table, D))
    # time: 6.5 better on dirt (5.2 < 5.3), worse on wet (5.1 > 5.0); energy better on both; grade the same on both
    assert (
        "Against the paper's 8.0, g = 6.5 is, condition by condition, time (s): better in 1, worse in 1; "
        "energy (Wh/km): better in 2, worse in 0; grade (deg): better in 0, worse in 0, the same in 2"
    ) in text


def test_the_front_table_keeps_the_front_and_the_papers_design():
    table = decision.decide(decision.join(_summaries(ROWS), D), D)
    front = decision.front_table(table, D)
    assert list(zip(front["surface"], front["g"], strict=True)) == [
        ("dirt", 5.0),
        ("dirt", 6.5),
        ("dirt", 8.0),
        ("wet", 6.5),
        ("wet", 8.0),
    ]
    assert "time (s)" in front.columns  # the objectives by their labels


def test_the_text_states_the_recommended_design_beside_the_papers_from_the_table():
    table = decision.decide(decision.join(_summaries(ROWS), D), D)
    text = "\n".join(decision.decision_text(table, D))
    assert "**The model recommends g = 6.5** (the paper: 8.0)." in text
    assert "at most 4.00 % (time (s), surface = dirt)" in text
    assert "The paper's 8.0 falls short by up to 6.00 % (time (s), surface = dirt)" in text
    assert "surface = dirt: 2 of 3 non-dominated (5.0, 6.5)" in text
    assert "dominated by 6.5" in text


def test_the_decision_writes_its_table_and_a_byte_identical_figure_with_its_data(tmp_path):
    summaries = _summaries(ROWS)
    paths = []
    for s, df in summaries.items():
        paths.append(str(tmp_path / f"{s}.parquet"))
        df.to_parquet(paths[-1])
    report_conf = os.path.join(ROOT, "conf", "report.yaml")
    out = tmp_path / "report"
    for k in (1, 2):
        decision.run(
            paths,
            list(summaries),
            D.as_params(),
            report_conf,
            str(out / "figures" / f"d{k}.png"),
            str(out / "tables" / "d.csv"),
            str(out / "tables" / "d.md"),
        )
    assert (out / "figures" / "d1.png").read_bytes() == (out / "figures" / "d2.png").read_bytes()
    assert len(pd.read_csv(out / "tables" / "d.csv")) == 6
    data = pd.read_csv(out / "figures" / "data" / "d1.csv")
    assert {"dominated", "non-dominated", "recommended, g = 6.5", "paper, g = 8.0"} <= set(data["series"])
    assert data["panel"].nunique() == 4  # two objectives against the first, two conditions


def test_the_frame_of_a_panel_leaves_a_design_far_off_the_front_beyond_it():
    front = np.array([5.0, 5.1, 5.2])
    lo, hi = decision.frame_limits(front, np.array([5.15, 9.0]))
    assert lo < 5.0 and hi > 5.2  # the front inside, with a margin
    assert hi < 5.5  # not stretched to 9.0: at most the front's span again on each side, padded


def test_the_frame_of_a_panel_takes_in_dominated_designs_close_to_the_front():
    lo, hi = decision.frame_limits(np.array([5.0, 5.2]), np.array([5.3]))
    assert lo < 5.0 and hi > 5.3


def test_a_flat_front_gets_a_window_of_its_magnitude_not_a_point():
    lo, hi = decision.frame_limits(np.array([15.17, 15.17]), np.array([]))
    assert lo < 15.17 < hi and hi - lo == pytest.approx((1 + 2 * 0.08) * 0.05 * 15.17)


def _five_objectives():
    """D with two more objectives (lap time, laps in 4 h), as conf/decision/gear.yaml may have."""
    d = Decision(
        **{
            **{k: getattr(D, k) for k in ("name", "path", "description", "design", "per", "rule", "paper")},
            "objectives": (
                *D.objectives,
                Objective("lap", "lap_s", "minimize", "lap time (s)"),
                Objective("laps", "laps", "maximize", "laps in 4 h"),
            ),
        }
    )
    summaries = _summaries(ROWS)
    keys = ["point", "g", "surface"]
    base = summaries["acc"][keys].copy()
    summaries["lap"] = base.assign(lap_s=[100.0 + 3 * k for k in range(len(base))])
    summaries["laps"] = base.assign(laps=[140 - 2 * k for k in range(len(base))])
    return d, summaries


def test_the_decision_figure_draws_a_row_of_panels_per_objective_after_the_first(tmp_path):
    d, summaries = _five_objectives()
    table = decision.decide(decision.join(summaries, d), d)
    decision.decision_figure(table, d, str(tmp_path / "d.png"), _render())
    data = pd.read_csv(tmp_path / "data" / "d.csv")
    assert data["panel"].nunique() == 4 * 2  # four objectives against the first, two conditions


def test_every_design_of_the_front_is_labelled_and_no_two_labels_overlap(tmp_path, monkeypatch):
    import matplotlib.pyplot as plt

    from pipelines.reporting import figures

    d, summaries = _five_objectives()
    table = decision.decide(decision.join(summaries, d), d)
    drawn = {}
    monkeypatch.setattr(figures, "save", lambda fig, path, render: drawn.setdefault("fig", fig))
    decision.decision_figure(table, d, str(tmp_path / "d.png"), _render())
    fig = drawn["fig"]
    renderer = fig.canvas.get_renderer()
    for ax in fig.axes:
        labels = [t for t in ax.texts if t.get_text() in {"5.0", "6.5", "8.0"}]
        boxes = [t.get_window_extent(renderer) for t in labels]
        assert not any(a.overlaps(b) for i, a in enumerate(boxes) for b in boxes[i + 1 :])
        assert len(labels) >= 1
    n_front = int(table["non_dominated"].sum())
    front_labels = [t for ax in fig.axes for t in ax.texts if t.get_color() == figures.OURS_COLOR]
    assert len(front_labels) == n_front * 4  # each design of the front, in each of the four panels of its condition
    plt.close(fig)


def _render():
    from pipelines.reporting.figures import Render

    return Render("x", 0, 1000)


def test_a_decisions_params_give_back_the_same_decision():
    assert Decision.from_params(D.as_params()) == D


# ---- the file


@pytest.fixture
def project_conf(tmp_path):
    target = tmp_path / "conf"
    shutil.copytree(os.path.join(ROOT, "conf"), target)
    return target


def _studies(conf):
    from pipelines.planning.plan import Plan

    return Plan.load(str(conf)).studies


def _write(conf, text, name="mine"):
    path = conf / "decision" / f"{name}.yaml"
    path.write_text(text)
    return str(path)


GOOD = """\
description: "mine"
design: driveline.gear_ratio
per: [surface]
objectives:
  - {study: gear_acceleration, column: time_to_45_72m_s, direction: minimize, label: "t (s)"}
  - {study: gear_endurance, column: specific_energy_wh_per_km, direction: minimize, label: "e (Wh/km)"}
rule: minimax_shortfall
"""


def test_the_projects_gear_decision_reads_its_five_studies(project_conf):
    d = read_decision(str(project_conf / "decision" / "gear.yaml"), _studies(project_conf))
    assert d.studies == [
        "gear_acceleration",
        "gear_endurance",
        "gear_hill_climb",
        "track_gear_lap",
        "track_gear_endurance",
    ]
    assert [o.column for o in d.objectives][3:] == ["lap_time_s", "laps_completed"]
    assert [o.direction for o in d.objectives][3:] == ["minimize", "maximize"]
    assert d.axes == ["surface", "driveline.gear_ratio"] and d.paper == 8.0


def test_the_projects_traction_control_decision_reads_its_three_studies(project_conf):
    d = read_decision(str(project_conf / "decision" / "gear_tc.yaml"), _studies(project_conf))
    assert d.studies == ["gear_acceleration_tc", "gear_endurance_tc", "gear_hill_climb_tc"]


@pytest.mark.parametrize(
    "edit, message",
    [
        (("study: gear_acceleration,", "study: gear_acceleration_tc,"), "its studies set the driver differently"),
        (("rule: minimax_shortfall", "rule: best"), "rule='best': expected one of ['minimax_shortfall']"),
        (('direction: minimize, label: "t', 'direction: least, label: "t'), "direction='least': expected one of"),
        (
            ("design: driveline.gear_ratio", "desgn: driveline.gear_ratio"),
            "desgn: not a config key (did you mean design?)",
        ),
        (("per: [surface]", "per: []"), "its axes are ['driveline.gear_ratio', 'surface']; expected exactly"),
        (("study: gear_endurance", "study: gear_ratio"), "objectives.1.study='gear_ratio': its axes are"),
        (("study: gear_endurance", "study: gear_endurancee"), "no file conf/study/gear_endurancee.yaml"),
        (("column: specific_energy_wh_per_km", "column: time_to_45_72m_s"), "the column names"),
        (("rule: minimax_shortfall", "rule: minimax_shortfall\npaper: 8.25"), "paper=8.25: not a value of"),
    ],
)
def test_a_bad_decision_file_is_refused_naming_the_key(project_conf, edit, message):
    path = _write(project_conf, GOOD.replace(*edit))
    with pytest.raises(DecisionError) as err:
        read_decision(path, _studies(project_conf))
    assert "conf/decision/mine.yaml: " in str(err.value) and message in str(err.value), str(err.value)


def test_a_decision_of_one_objective_is_refused(tmp_path):
    path = tmp_path / "one.yaml"
    path.write_text(GOOD.split("  - {study: gear_endurance")[0] + "rule: minimax_shortfall\n")
    with pytest.raises(DecisionError, match="objectives: 1 given; expected two or more"):
        read_decision(str(path), {})


def test_a_decision_named_as_a_study_is_refused(project_conf):
    path = _write(project_conf, GOOD, name="gear_ratio")
    with pytest.raises(DecisionError, match="'gear_ratio' is also a study"):
        read_decision(path, _studies(project_conf))


def test_a_baseline_decision_needs_its_studies_in_the_baseline(project_conf):
    from model.schema import ConfigError
    from pipelines.planning.plan import Plan
    from pipelines.repro.check import write_baseline_studies

    write_baseline_studies(str(project_conf), ["reference", "gear"])  # the decision, without its studies
    with pytest.raises(ConfigError, match="the decision's studies .* are not in baseline_studies"):
        Plan.load(str(project_conf))


def test_a_decision_column_that_is_its_design_axis_is_refused_when_the_file_is_read(project_conf):
    path = _write(project_conf, GOOD.replace("column: specific_energy_wh_per_km", "column: driveline.gear_ratio"))
    with pytest.raises(DecisionError) as err:
        read_decision(path, _studies(project_conf))
    assert str(err.value).startswith(
        "conf/decision/mine.yaml: objectives.1.column='driveline.gear_ratio': an axis of the decision (design or per)"
    ), err.value


@pytest.mark.project  # composes the paper's three gear studies
def test_a_typo_in_a_decision_column_stops_the_plan_before_any_job_with_a_did_you_mean(project_conf):
    from pipelines.planning.plan import Plan, StudyError

    _write(project_conf, GOOD.replace("column: specific_energy_wh_per_km", "column: specific_energy_wh_per_kmh"))
    plan = Plan.load(str(project_conf))  # the file's own keys are fine: its columns need the studies' configs
    with pytest.raises(StudyError) as err:
        plan.decision_summaries("mine")  # rule decision_report's input, evaluated as the DAG is built
    assert str(err.value).startswith(
        "conf/decision/mine.yaml: objectives.1.column='specific_energy_wh_per_kmh': not a column of "
        "results/gear_endurance/summary.parquet (did you mean specific_energy_wh_per_km?); expected one of ["
    ), err.value
    assert "'pack_lasts'" in str(err.value) and "'driveline.gear_ratio'" not in str(err.value)


@pytest.mark.project  # composes the paper's three gear studies
def test_the_projects_gear_decision_names_columns_its_studies_summaries_will_have(project_conf):
    from pipelines.planning.plan import Plan

    summaries = Plan.load(str(project_conf)).decision_summaries("gear")
    studies = ("gear_acceleration", "gear_endurance", "gear_hill_climb", "track_gear_lap", "track_gear_endurance")
    assert summaries == [f"results/{s}/summary.parquet" for s in studies]
