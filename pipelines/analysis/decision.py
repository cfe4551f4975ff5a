"""Decisions: one design chosen from the studies of the events it must serve (``conf/decision/*.yaml``).

A decision names a design axis (``driveline.gear_ratio``), the axes that are
conditions rather than choices (``per: [surface]``), and two or more
objectives, each a column of a study's summary to minimise or maximise::

    description: "Gear ratio for the Baja SAE events"
    design: driveline.gear_ratio
    per: [surface]
    objectives:
      - {study: gear_acceleration, column: time_to_45_72m_s, direction: minimize, label: "45.72 m (s)"}
      - {study: gear_endurance, column: specific_energy_wh_per_km, direction: minimize, label: "endurance (Wh/km)"}
      - {study: gear_hill_climb, column: climbable_grade_deg, direction: maximize, label: "climbable grade (deg)"}
    rule: minimax_shortfall
    paper: 8.0

Each study must have exactly the axes ``design`` and ``per``, with the same
values; their summaries are joined on them (:func:`join`), a row per design
and condition. For each condition (a value of ``per``) the table marks the
non-dominated designs, the Pareto front (:func:`non_dominated`: no other
design is as good on every objective and better on one; an objective a run
did not reach, NaN, counts as the worst), and each design's shortfall from
the best value of every objective there, relative to it (:func:`shortfalls`).

The rule ``minimax_shortfall`` picks the design whose largest shortfall is
least: per condition among its front, and over every condition at once
(``recommended_overall``: the design that falls least short anywhere). It
needs no weights and no scaling by the grid's range, so adding a design far
off the front does not move the choice. Ties go to the smaller sum of
shortfalls, then to the design that comes first in the study's order.

The file's schema and its checks against the studies: pipelines/schemas/decision.py.
Rule ``decision_report`` (pipelines/rules/decision.smk) writes the table
(``report/tables/decision_<name>.csv`` and ``.md``), the figure (the
objectives against the first, a column of panels per condition, the front
marked; ``report/figures/decision_<name>.png`` and its data) and the report
states the recommendation from the table (:func:`decision_text`).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pandas as pd

from pipelines.schemas.decision import Decision, DecisionError, Objective

# --------------------------------------------------------------------------
# the decision itself


def join(summaries: dict[str, pd.DataFrame], d: Decision) -> pd.DataFrame:
    """The objectives of every design and condition, a row each, in the first study's order."""
    out = None
    for o in d.objectives:
        df = summaries[o.study]
        missing = [c for c in [*d.axes, o.column] if c not in df.columns]
        if missing:
            raise DecisionError(
                f"{d.path}: objectives: study {o.study}'s summary has no column {missing[0]!r}; expected one of "
                f"{sorted(c for c in df.columns if c != 'point')}"
            )
        part = df[[*d.axes, o.column]]
        if part.duplicated(d.axes).any():
            raise DecisionError(f"{d.path}: study {o.study} has two points at one value of {d.axes}")
        if out is None:
            out = part.reset_index(drop=True)
            continue
        merged = out.merge(part, on=d.axes, how="left", validate="one_to_one", indicator=True)
        if (merged["_merge"] != "both").any() or len(part) != len(out):
            raise DecisionError(
                f"{d.path}: study {o.study}'s points are not those of {d.objectives[0].study} on {d.axes}; "
                "expected the same designs and conditions in every study (run them again)"
            )
        out = merged.drop(columns="_merge")
    return out


def _as_minimised(values: np.ndarray, maximize: list[bool]) -> np.ndarray:
    """Every objective turned into one to minimise; a NaN (a run that never got there) is the worst."""
    m = np.where(np.array(maximize)[None, :], -values, values).astype(float)
    return np.where(np.isnan(m), np.inf, m)


def non_dominated(values: np.ndarray, maximize: list[bool]) -> np.ndarray:
    """Which rows of (designs x objectives) no other row dominates (as good on all, better on one).

    Equal rows do not dominate each other: both stay on the front.
    """
    m = _as_minimised(np.asarray(values, dtype=float), maximize)
    n = len(m)
    keep = np.ones(n, dtype=bool)
    for i in range(n):
        better_or_equal = np.all(m <= m[i], axis=1)
        strictly = np.any(m < m[i], axis=1)
        keep[i] = not np.any(better_or_equal & strictly)
    return keep


def dominators(values: np.ndarray, maximize: list[bool], i: int) -> np.ndarray:
    """The rows that dominate row i."""
    m = _as_minimised(np.asarray(values, dtype=float), maximize)
    return np.flatnonzero(np.all(m <= m[i], axis=1) & np.any(m < m[i], axis=1))


def shortfalls(values: np.ndarray, maximize: list[bool]) -> np.ndarray:
    """Each design's shortfall from the best value of each objective, relative to that value (0.02: 2 %).

    The best is the least (minimize) or the greatest (maximize) finite value
    among the rows; a NaN is infinitely short, and so is any other value when
    the best is 0 (a shortfall relative to nothing).
    """
    v = np.asarray(values, dtype=float)
    out = np.full(v.shape, np.inf)
    for k, up in enumerate(maximize):
        col = v[:, k]
        finite = np.isfinite(col)
        if not finite.any():
            continue
        best = col[finite].max() if up else col[finite].min()
        gap = (best - col) if up else (col - best)
        if best != 0.0:
            out[finite, k] = gap[finite] / abs(best)
        else:
            out[finite, k] = np.where(gap[finite] == 0.0, 0.0, np.inf)
    return out


def _pick(worst: np.ndarray, total: np.ndarray, candidates: np.ndarray) -> int:
    """The candidate whose largest shortfall is least; ties to the smaller sum, then the first."""
    idx = np.flatnonzero(candidates)
    order = sorted(idx, key=lambda i: (worst[i], total[i], i))
    return int(order[0])


def decide(joined: pd.DataFrame, d: Decision) -> pd.DataFrame:
    """The decision table: the joined objectives, the front and the shortfalls per condition, the picks."""
    from pipelines.core.point_ids import format_value

    table = joined.reset_index(drop=True).copy()
    columns = [o.column for o in d.objectives]
    maximize = [o.maximize for o in d.objectives]
    labels = [o.label for o in d.objectives]
    n = len(table)
    front = np.zeros(n, dtype=bool)
    worst = np.full(n, np.inf)
    total = np.full(n, np.inf)
    worst_of = [""] * n
    beaten_by = [""] * n
    picked = np.zeros(n, dtype=bool)
    groups = table.groupby(list(d.per), sort=False).indices if d.per else {(): np.arange(n)}
    for rows in groups.values():
        rows = np.asarray(rows)
        values = table.loc[rows, columns].to_numpy(dtype=float)
        nd = non_dominated(values, maximize)
        short = shortfalls(values, maximize)
        front[rows] = nd
        worst[rows] = short.max(axis=1)
        total[rows] = short.sum(axis=1)
        for local, row in enumerate(rows):
            worst_of[row] = labels[int(np.argmax(short[local]))] if np.isfinite(short[local]).any() else labels[0]
            beaten_by[row] = ", ".join(
                format_value(_item(table.at[rows[j], d.design])) for j in dominators(values, maximize, local)
            )
        picked[rows[_pick(worst[rows], total[rows], nd)]] = True
    # over every condition at once: a design's largest shortfall on any of them
    by_design = table.groupby(d.design, sort=False).indices
    design_worst = {k: float(worst[list(v)].max()) for k, v in by_design.items()}
    design_total = {k: float(total[list(v)].sum()) for k, v in by_design.items()}
    keys = list(by_design)
    best = min(range(len(keys)), key=lambda i: (design_worst[keys[i]], design_total[keys[i]], i))
    table["non_dominated"] = front
    table["dominated_by"] = beaten_by
    table["shortfall_max_pct"] = 100.0 * worst
    table["shortfall_max_of"] = worst_of
    table["recommended"] = picked
    table["shortfall_max_overall_pct"] = [100.0 * design_worst[k] for k in table[d.design]]
    table["recommended_overall"] = [k == keys[best] for k in table[d.design]]
    return table


def _item(v: Any) -> Any:
    return v.item() if hasattr(v, "item") else v


# --------------------------------------------------------------------------
# what the report says


def _fmt(v: float) -> str:
    return "–" if v is None or (isinstance(v, float) and not math.isfinite(v)) else f"{v:.4g}"


def _condition(d: Decision, row: pd.Series) -> str:
    from pipelines.core.point_ids import format_value

    return ", ".join(f"{k} = {format_value(_item(row[k]))}" for k in d.per) or "all"


def decision_text(table: pd.DataFrame, d: Decision) -> list[str]:
    """The recommendation and why, in Markdown lines, read from the decision table (:func:`decide`)."""
    from pipelines.core.point_ids import format_value

    design = d.design
    columns = [o.column for o in d.objectives]
    overall = table[table["recommended_overall"]]
    chosen = _item(overall[design].iloc[0])
    n_designs = table[design].nunique()
    groups = list(table.groupby(list(d.per), sort=False)) if d.per else [((), table)]
    if len(d.per) == 1:
        conditions = f"{d.per[0]} = " + ", ".join(format_value(_item(g[d.per[0]].iloc[0])) for _, g in groups)
    else:
        conditions = "; ".join(_condition(d, g.iloc[0]) for _, g in groups)
    worst = overall.loc[overall["shortfall_max_pct"].idxmax()]
    lines = [
        f"**The model recommends {design} = {format_value(chosen)}**"
        + (f" (the paper: {format_value(d.paper)})." if d.paper is not None else "."),
        "",
        f"Of {n_designs} values of `{design}`, it is the one that falls least short of the best on any objective "
        f"({', '.join(o.label for o in d.objectives)}) in any condition ({conditions}): at most "
        f"{worst['shortfall_max_pct']:.2f} % ({worst['shortfall_max_of']}, {_condition(d, worst)}), "
        f"where each condition's best is the best any {design} gives there (rule `{d.rule}`, "
        f"`pipelines/analysis/decision.py`).",
    ]
    lines[-1] += " " + _others_text(table, d, chosen)
    if d.paper is not None:
        paper_rows = table[table[design] == d.paper]
        if len(paper_rows):
            p_worst = paper_rows.loc[paper_rows["shortfall_max_pct"].idxmax()]
            on = int(paper_rows["non_dominated"].sum())
            lines[-1] += (
                f" The paper's {format_value(d.paper)} falls short by up to {p_worst['shortfall_max_pct']:.2f} % "
                f"({p_worst['shortfall_max_of']}, {_condition(d, p_worst)}) and is on the front in {on} of "
                f"{len(paper_rows)} condition(s)."
            )
            lines[-1] += " " + _against_paper_text(against_paper(table, d), d, chosen)
    lines += ["", "Per condition:", ""]
    for _, g in groups:
        on_front = g[g["non_dominated"]]
        pick = g[g["recommended"]].iloc[0]
        best = {
            o.label: (g[o.column].max() if o.maximize else g[o.column].min())
            for o in d.objectives
            if g[o.column].notna().any()
        }
        text = (
            f"- {_condition(d, g.iloc[0])}: {len(on_front)} of {len(g)} non-dominated "
            f"({', '.join(format_value(_item(v)) for v in on_front[design])}); best "
            + ", ".join(f"{label} {_fmt(v)}" for label, v in best.items())
            + f"; on its own it picks {format_value(_item(pick[design]))} (short by at most "
            f"{pick['shortfall_max_pct']:.2f} %, {pick['shortfall_max_of']})"
        )
        if d.paper is not None and (g[design] == d.paper).any():
            p = g[g[design] == d.paper].iloc[0]
            values = ", ".join(f"{o.label} {_fmt(p[c])}" for o, c in zip(d.objectives, columns, strict=True))
            text += f"; the paper's {format_value(d.paper)}: {values}, " + (
                "on the front" if p["non_dominated"] else f"dominated by {p['dominated_by']}"
            )
        lines.append(text + ".")
    return lines


def _against_paper_text(cmp: pd.DataFrame, d: Decision, chosen: Any) -> str:
    """How the recommended design compares with the paper's, objective by objective over the conditions."""
    from pipelines.core.point_ids import format_value

    if cmp.empty or chosen == d.paper:
        return ""
    ours, theirs = [c for c in cmp.columns if c.endswith(", short (%)")]
    parts = []
    for o in d.objectives:
        rows = cmp[cmp["objective"] == o.label]
        better = int((rows[ours] < rows[theirs]).sum())
        worse = int((rows[ours] > rows[theirs]).sum())
        same = len(rows) - better - worse
        parts.append(f"{o.label}: better in {better}, worse in {worse}" + (f", the same in {same}" if same else ""))
    return (
        f"Against the paper's {format_value(d.paper)}, {d.design} = {format_value(chosen)} is, condition by "
        f"condition, " + "; ".join(parts) + " (the values: the table below)."
    )


def _others_text(table: pd.DataFrame, d: Decision, chosen: Any) -> str:
    """What the designs beside the chosen one (its neighbours and the ends of the range) fall short on."""
    from pipelines.core.point_ids import format_value

    order = list(dict.fromkeys(table[d.design].tolist()))
    k = order.index(chosen)
    picks = [order[i] for i in sorted({0, k - 1, k + 1, len(order) - 1}) if 0 <= i < len(order) and i != k]
    parts = []
    for v in picks:
        rows = table[table[d.design] == v]
        w = rows.loc[rows["shortfall_max_pct"].idxmax()]
        parts.append(
            f"{format_value(_item(v))} by {w['shortfall_max_pct']:.2f} % ({w['shortfall_max_of']}, {_condition(d, w)})"
        )
    return "Its neighbours and the ends of the range fall short by up to: " + "; ".join(parts) + "." if parts else ""


def against_paper(table: pd.DataFrame, d: Decision) -> pd.DataFrame:
    """The recommended design (overall) beside the paper's on every objective in every condition: a row per
    condition and objective, each design's value and its shortfall from that condition's best (%).

    Empty without a paper design among the table's."""
    from pipelines.core.point_ids import format_value

    if d.paper is None or not (table[d.design] == d.paper).any():
        return pd.DataFrame()
    chosen = _item(table.loc[table["recommended_overall"], d.design].iloc[0])
    ours, theirs = f"{d.design} = {format_value(chosen)}", f"paper, {format_value(d.paper)}"
    maximize = [o.maximize for o in d.objectives]
    rows = []
    groups = list(table.groupby(list(d.per), sort=False)) if d.per else [((), table)]
    for _, g in groups:
        short = shortfalls(g[[o.column for o in d.objectives]].to_numpy(dtype=float), maximize)
        at = {v: int(np.flatnonzero((g[d.design] == v).to_numpy())[0]) for v in (chosen, d.paper)}
        for k, o in enumerate(d.objectives):
            rows.append(
                {
                    **{a: _item(g[a].iloc[0]) for a in d.per},
                    "objective": o.label,
                    "best": g[o.column].max() if o.maximize else g[o.column].min(),
                    ours: _item(g[o.column].iloc[at[chosen]]),
                    f"{ours}, short (%)": round(100.0 * short[at[chosen], k], 2),
                    theirs: _item(g[o.column].iloc[at[d.paper]]),
                    f"{theirs}, short (%)": round(100.0 * short[at[d.paper], k], 2),
                }
            )
    return pd.DataFrame(rows)


def front_table(table: pd.DataFrame, d: Decision) -> pd.DataFrame:
    """The rows of the front (and the paper's design), for the report: conditions, design, objectives, picks."""
    keep = table["non_dominated"] | (table[d.design] == d.paper if d.paper is not None else False)
    cols = [
        *d.axes,
        *(o.column for o in d.objectives),
        "non_dominated",
        "shortfall_max_pct",
        "recommended",
        "recommended_overall",
    ]
    out = table.loc[keep, cols]
    if d.per:  # condition by condition, each in the study's order of designs
        out = pd.concat([g for _, g in out.groupby(list(d.per), sort=False)])
    return out.rename(columns={o.column: o.label for o in d.objectives}).reset_index(drop=True)


# --------------------------------------------------------------------------
# the figure


def frame_limits(core: np.ndarray, others: np.ndarray, widen: float = 1.0, pad: float = 0.08) -> tuple[float, float]:
    """An axis's limits that frame `core` (the front, the pick, the paper's design): their extent, widened
    to take in `others` (dominated designs) by at most `widen` times the core's span on each side, padded.

    A design far off the front no longer squeezes the front into a corner: it is left beyond the frame.
    A flat core (every design of the front alike) gets a window of 5 % of its magnitude.
    """
    core = core[np.isfinite(core)]
    others = others[np.isfinite(others)]
    if not len(core):
        core = others if len(others) else np.array([0.0])
    lo, hi = float(core.min()), float(core.max())
    span = hi - lo
    if span <= 1e-9 * max(abs(lo), abs(hi), 1.0):
        span = 0.05 * max(abs(lo), abs(hi), 1.0)
        lo, hi = lo - span / 2, hi + span / 2
    if len(others):
        lo = max(min(lo, float(others.min())), lo - widen * span)
        hi = min(max(hi, float(others.max())), hi + widen * span)
    width = hi - lo
    return lo - pad * width, hi + pad * width


def decision_figure(table: pd.DataFrame, d: Decision, path: str, render) -> None:
    """Each objective after the first against the first, a column of panels per condition, the front marked.

    Any number of objectives: a row of panels per objective after the first. Each panel frames the front
    (:func:`frame_limits`; designs beyond the frame are counted in its corner), every design is labelled
    with its value where the label collides with nothing (pipelines/reporting/labels.py): the front's
    always, in its colour, the dominated designs' lighter where there is room.
    """
    import matplotlib.pyplot as plt

    from pipelines.core.point_ids import format_value
    from pipelines.reporting.figures import OURS_COLOR, PAPER_COLOR, STYLE, save
    from pipelines.reporting.labels import annotate_points

    first, others = d.objectives[0], d.objectives[1:]
    groups = list(table.groupby(list(d.per), sort=False)) if d.per else [((), table)]

    def axis_label(o: Objective) -> str:
        return f"{o.label}, {'higher' if o.maximize else 'lower'} is better"

    with plt.rc_context(STYLE):
        fig, grid = plt.subplots(
            len(others),
            len(groups),
            figsize=(max(5.0, 3.6 * len(groups)), 2.9 * len(others) + 1.0),
            squeeze=False,
            layout="constrained",
        )
        panels = []
        for col, (_, g) in enumerate(groups):
            front = g[g["non_dominated"]].sort_values(first.column, kind="stable")
            off = g[~g["non_dominated"]]
            pick = g[g["recommended_overall"]]
            paper = g[g[d.design] == d.paper] if d.paper is not None else g.iloc[0:0]
            for row, o in enumerate(others):
                ax = grid[row, col]
                # a front in more than two objectives is no curve in a pair of them: points, not a line
                ax.plot(off[first.column], off[o.column], "o", color="0.7", ms=4, ls="none", label="dominated")
                ax.plot(front[first.column], front[o.column], "o", color=OURS_COLOR, ms=5, label="non-dominated")
                ax.plot(
                    pick[first.column],
                    pick[o.column],
                    "*",
                    color="tab:red",
                    ms=11,
                    ls="none",
                    label=f"recommended, {d.design} = {format_value(_item(pick[d.design].iloc[0]))}",
                )
                if len(paper):
                    ax.plot(
                        paper[first.column],
                        paper[o.column],
                        "x",
                        color=PAPER_COLOR,
                        ms=8,
                        mew=1.6,
                        ls="none",
                        label=f"paper, {d.design} = {format_value(d.paper)}",
                    )
                core = pd.concat([front, pick, paper])
                xlim = frame_limits(core[first.column].to_numpy(float), off[first.column].to_numpy(float))
                ylim = frame_limits(core[o.column].to_numpy(float), off[o.column].to_numpy(float))
                ax.set_xlim(*xlim)
                ax.set_ylim(*ylim)
                x, y = g[first.column].to_numpy(float), g[o.column].to_numpy(float)
                beyond = int((~((x >= xlim[0]) & (x <= xlim[1]) & (y >= ylim[0]) & (y <= ylim[1]))).sum())
                note = f"{beyond} dominated beyond the frame"
                kw = {"transform": ax.transAxes, "ha": "right", "va": "top", "fontsize": 6.5, "color": "0.45"}
                notes = [ax.text(0.99, 0.99, note, **kw)] if beyond else []
                ax.set_xlabel(axis_label(first))
                ax.set_ylabel(axis_label(o))
                if row == 0:
                    ax.set_title(_condition(d, g.iloc[0]))
                # every marker the labels keep clear of, with its size in points
                marks = [(r[first.column], r[o.column], 5) for _, r in g.iterrows()]
                marks += [(r[first.column], r[o.column], 11) for _, r in pick.iterrows()]
                marks += [(r[first.column], r[o.column], 9) for _, r in paper.iterrows()]
                panels.append((ax, front, off, o, marks, notes))
        handles: dict[str, Any] = {}
        for ax in grid.flat:
            for h, label in zip(*ax.get_legend_handles_labels(), strict=True):
                handles.setdefault(label, h)
        fig.legend(list(handles.values()), list(handles), loc="outside lower center", ncol=4, fontsize=8)
        fig.suptitle(f"{d.description}: the Pareto front per condition (labels: {d.design})", fontsize=10)
        fig.canvas.draw()  # the layout first: the labels are placed in the panels' final pixels
        for ax, front, off, o, marks, notes in panels:
            inside = off[off[first.column].between(*ax.get_xlim()) & off[o.column].between(*ax.get_ylim())]
            rows = pd.concat([front, inside])
            annotate_points(
                ax,
                rows[first.column].to_numpy(float),
                rows[o.column].to_numpy(float),
                [format_value(_item(v)) for v in rows[d.design]],
                required=[True] * len(front) + [False] * len(inside),
                colors=[OURS_COLOR] * len(front) + ["0.5"] * len(inside),
                fontsize=6.5,
                markers=marks,
                avoid=notes,
            )
        save(fig, path, render)


# --------------------------------------------------------------------------
# rule decision_report


def run(
    summary_paths: list[str],
    studies: list[str],
    decision: dict[str, Any],
    report_conf_path: str,
    figure_path: str,
    csv_path: str,
    md_path: str,
) -> None:
    """Rule decision_report: the decision's table (CSV and Markdown) and its figure, from its studies' summaries.

    summary_paths: results/<study>/summary.parquet of each of `studies`, in that order.
    """
    from pipelines.reporting.figures import Render
    from pipelines.reporting.tables import write_table
    from pipelines.schemas.settings import load_report

    d = Decision.from_params(decision)
    summaries = {s: pd.read_parquet(p) for s, p in zip(studies, summary_paths, strict=True)}
    table = decide(join(summaries, d), d)
    write_table(table, csv_path, md_path, f"{d.description}: every design and condition ({d.path})")
    decision_figure(table, d, figure_path, Render.from_conf(load_report(report_conf_path)))


__all__ = [
    "against_paper",
    "decide",
    "decision_figure",
    "decision_text",
    "dominators",
    "frame_limits",
    "front_table",
    "join",
    "non_dominated",
    "run",
    "shortfalls",
]
