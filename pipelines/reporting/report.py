"""Rule report: report/README.md, every table and figure with its caption and how to rerun it."""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Any

from model.io import write_text

if TYPE_CHECKING:
    import pandas as pd

# pandas is imported where a table is read: the Snakefile imports this module for the captions, on every call.

RERUN = """\
```bash
python3 -m venv .venv && .venv/bin/pip install -c requirements.lock -e .
.venv/bin/snakemake --cores 2            # everything below; reruns only what changed
.venv/bin/snakemake --cores 2 -n         # what would run, without running it
.venv/bin/python -m pipelines.repro check   # rebuild from scratch, compare with this report
```
Add a study: drop a YAML file into `conf/study/` (see the project README); the
next run simulates its points and adds its table and figure to
[user_studies.md](user_studies.md). `python -m pipelines.repro accept --add <study>`
makes it part of the baseline (a section here); `python -m pipelines.clean <study>`
deletes its results and report files."""

# The document of the studies outside the baseline (conf/repro.yaml, baseline_studies): the
# check does not compare it, so a study of one's own never moves the baseline.
USER_STUDIES = "user_studies.md"


def _read(path: str) -> str:
    with open(path) as fh:
        return fh.read().strip()


def _rel(path: str) -> str:
    return os.path.relpath(path, "report")


# A study table longer than this is linked from the report, not written into it.
MAX_INLINE_ROWS = 50


def study_info(study, rule_figures: dict[str, str] | None = None) -> dict[str, Any]:
    """What the report says of a study (a pipelines.studies.study.Study), as plain data for a rule's params;
    rule_figures: the figures rules of their own draw for it, kind -> caption (conf/report.yaml)."""
    design = getattr(study, "design", None)
    return {
        "description": study.description,
        "scenario": study.scenario,
        "mode": study.mode,
        "axes": list(study.axes),
        "points": len(study.points),
        "values": {a: list(v) for a, v in study.axes.items()},
        "sensitivity": design is not None and design.method is not None,
        "extra_figures": [*getattr(study, "extra_figures", ()), *(rule_figures or {})],
        "figure_captions": dict(rule_figures or {}),  # its own captions of those, over conf/report.yaml's by kind
    }


def table_title(published: dict[str, Any], name: str) -> str:
    """A paper table's caption (conf/published.yaml titles) for `snakemake --report`."""
    if name == "paper_comparison":
        return "Every published number of the paper beside ours, with its tolerance, verdict and the reason it differs."
    spec = published[name] if name in ("table2", "table3") else published["tables"][name]
    return spec["title"] + ": the paper's values and ours side by side."


def study_caption(study: dict[str, Any]) -> str:
    """What a study's figure shows (also its caption in `snakemake --report`)."""
    from pipelines.reporting.layout import study_layout

    return study_layout(study["values"], study["mode"]).caption(study["description"])


def study_sections(
    studies: dict[str, dict[str, Any]],
    study_tables: dict[str, str],
    study_figures: dict[str, str],
    level: str = "###",
    extra_captions: dict[str, str] | None = None,
) -> list[str]:
    """A section per study: what it is, its figure with its caption, the figures it asks for beside it
    (extra_figures, captioned by conf/report.yaml's extra_figures), its table."""
    out: list[str] = []
    for name, s in studies.items():
        axes_text = ", ".join(f"`{a}`" for a in s["axes"]) or "none (one point)"
        out += [
            f"{level} {name}: {s['description']}",
            "",
            f"Scenario `{s['scenario']}`, {s['mode']} of axes {axes_text}: {s['points']} point(s). "
            f"Study file `conf/study/{name}.yaml`; results in `results/{name}/summary.parquet`.",
            "",
            f"![study {name}]({_rel(study_figures[name])})",
            "",
            f"*{study_caption(s)}*",
            "",
        ]
        for kind in s.get("extra_figures", ()):
            caption = s.get("figure_captions", {}).get(kind) or (extra_captions or {}).get(kind, kind)
            out += [
                f"![study {name}, {kind}](figures/study_{name}.{kind}.png)",
                "",
                f"*{s['description']}: {caption}*",
                "",
            ]
        if s.get("sensitivity"):  # what a sensitivity study is for: its indices (pipelines/analysis/sensitivity.py)
            out += [
                f"![sensitivity {name}](figures/sensitivity_{name}.png)",
                "",
                _read(os.path.join(os.path.dirname(study_tables[name]), f"sensitivity_{name}.md")),
                "",
            ]
        if s["points"] <= MAX_INLINE_ROWS:
            out += [_read(study_tables[name]), ""]
        else:  # a sweep of hundreds of points is a file to open, not a page to scroll
            table = _rel(study_tables[name])
            out += [
                f"Its {s['points']} points, a row each: [{table}]({table}), [{table[:-3]}.csv]({table[:-3]}.csv).",
                "",
            ]
    return out


def decision_sections(decisions: dict[str, dict[str, Any]], tables: dict[str, str], level: str = "###") -> list[str]:
    """A section per decision: what it decides, the recommendation and why (from its table), its figure, its
    front (the non-dominated rows and the paper's design) and a link to the whole table."""
    import pandas as pd

    from pipelines.analysis.decision import Decision, against_paper, decision_text, front_table
    from pipelines.reporting.tables import markdown

    out: list[str] = []
    for name, params in decisions.items():
        d = Decision.from_params(params)
        table = pd.read_csv(tables[name])
        csv = f"tables/decision_{name}.csv"
        out += [
            f"{level} {name}: {d.description}",
            "",
            f"Decision file `{d.path}`: `{d.design}` chosen on {', '.join(f'`{o.study}`' for o in d.objectives)}"
            + (f", per {', '.join(f'`{k}`' for k in d.per)}" if d.per else "")
            + ".",
            "",
            *decision_text(table, d),
            "",
        ]
        cmp = against_paper(table, d)
        if not cmp.empty:
            out += [
                markdown(
                    cmp,
                    "The recommended design beside the paper's on every objective: the value, and how far "
                    "short of the condition's best",
                ).rstrip(),
                "",
            ]
        out += [
            f"![decision {name}](figures/decision_{name}.png)",
            "",
            f"*{d.description}: each objective against the first, a column per condition; the Pareto front "
            f"joined and labelled by `{d.design}`, the dominated designs grey, the recommended one a star, "
            "the paper's a cross.*",
            "",
            markdown(front_table(table, d), "The front per condition, and the paper's design").rstrip(),
            "",
            f"Every design and condition: [{csv[:-4]}.md]({csv[:-4]}.md), [{csv}]({csv}).",
            "",
        ]
    return out


def user_studies(
    studies: dict[str, dict[str, Any]],
    study_tables: dict[str, str],
    study_figures: dict[str, str],
    extra_captions: dict[str, str] | None = None,
    decisions: dict[str, dict[str, Any]] | None = None,
    decision_tables: dict[str, str] | None = None,
) -> str:
    """report/user_studies.md: the studies of conf/study/ that the baseline does not cover."""
    out = [
        "# Studies outside the baseline",
        "",
        "Generated by the Snakemake pipeline; not compared by `python -m pipelines.repro check`, which "
        "covers the studies of `conf/repro.yaml` (`baseline_studies`). Make one part of the baseline "
        "on purpose with `python -m pipelines.repro accept --add <study>`; remove one with "
        "`python -m pipelines.clean <study>` (its results and report files) and by deleting its "
        "`conf/study/<study>.yaml`. The paper's report: [README.md](README.md).",
        "",
    ]
    out += (
        study_sections(studies, study_tables, study_figures, "##", extra_captions)
        if studies
        else ["None: every study of `conf/study/` is in the baseline.", ""]
    )
    if decisions:
        out += ["## Decisions outside the baseline", ""]
        out += decision_sections(decisions, decision_tables or {}, "###")
    return "\n".join(out).rstrip() + "\n"


def build(
    tables: dict[str, str],
    figures: dict[str, str],
    captions: dict[str, str],
    study_tables: dict[str, str],
    study_figures: dict[str, str],
    studies: dict[str, dict[str, Any]],
    scenarios: dict[str, str],
    comparison: pd.DataFrame,
    tyre_figure: tuple[str, str] | None = None,
    extra_captions: dict[str, str] | None = None,
    decisions: dict[str, dict[str, Any]] | None = None,
    decision_tables: dict[str, str] | None = None,
    validation: tuple[str, list[str]] | None = None,
) -> str:
    """report/README.md, with a section for each of `studies` and `decisions` (the baseline's).

    validation: (its table, its figures), the section on validation against measured tests.

    tyre_figure: (its path, its caption), the force-slip figure of every surface."""
    counts = comparison["verdict"].value_counts()
    differs = comparison[comparison["verdict"] != "agrees"]
    out: list[str] = [
        "# The eBAJA eATV powertrain paper, reproduced",
        "",
        "Generated by the Snakemake pipeline from `conf/`; do not edit by hand. Every number "
        "marked *ours* is computed by `model/` on the configs in `conf/`; the paper's numbers "
        "come from `conf/published.yaml` and are shown beside ours, never used by it. "
        "The code and package versions behind every result are in [provenance.md](provenance.md), "
        "written by each build and not committed; the sha256 of every file here, and the packages and "
        "commit the committed copy was built from, are in [manifest.json](manifest.json).",
        "",
        "## How to rerun",
        "",
        RERUN,
        "",
        "## Paper vs. ours at a glance",
        "",
        f"Of {len(comparison)} published numbers, "
        + ", ".join(f"**{n} {v}**" for v, n in counts.items())
        + ". Closed-form (analytic) figures are held to the paper's rounding; simulated figures "
        "to a stated tolerance (column *tolerance*). Where they differ, the reason says why; "
        "where the paper's printed arithmetic contradicts its own equations, ours follows the equations.",
        "",
    ]
    if len(differs):
        out += ["Numbers that differ, and why:", ""]
        for (source, quantity), rows in differs.groupby(["source", "quantity"], sort=False):
            pairs = "; ".join(
                (f"{r.at}: " if source != "headline" else "") + f"paper {r.paper:g}, ours {r.ours:.4g}"
                for r in rows.itertuples(index=False)
            )
            out.append(f"- **{source}, {quantity}**: {pairs}. {rows['reason'].iloc[0]}")
        out.append("")
    out += ["Scenarios (run definitions, `conf/scenario/`):", ""]
    out += [f"- `{name}`: {text}" for name, text in scenarios.items()]
    out += ["", "## The reference run: the paper's scopes", ""]
    for name, path in figures.items():
        out += [f"![{name}]({_rel(path)})", "", f"*{captions.get(name, name)}*", ""]
    if tyre_figure is not None:
        out += [
            "## The tyres on every surface",
            "",
            "Beyond the paper: the Magic Formula tyres (`tyre=magic_formula`, `model/tyre.py`) that the event "
            "studies below run on, on each surface of `conf/surface/`; the paper's own runs roll on rigid "
            "wheels (`tyre=rigid`).",
            "",
            f"![tyre force against slip]({_rel(tyre_figure[0])})",
            "",
            f"*{tyre_figure[1]}*",
            "",
        ]
    out += ["## The paper's tables, with ours beside them", ""]
    for name, path in tables.items():
        if name != "paper_comparison":
            out += [_read(path), "", f"CSV: [`tables/{name}.csv`](tables/{name}.csv)", ""]
    out += [
        "## Every published number, compared",
        "",
        _read(tables["paper_comparison"]),
        "",
        "CSV: [`tables/paper_comparison.csv`](tables/paper_comparison.csv)",
        "",
    ]
    out += ["## Studies", ""]
    out += study_sections(studies, study_tables, study_figures, "###", extra_captions)
    if decisions:
        out += ["## Decisions", ""]
        out += decision_sections(decisions, decision_tables or {})
    if validation is not None:
        out += validation_section(*validation)
    out += [
        f"Studies of `conf/study/` outside the baseline (`conf/repro.yaml`, `baseline_studies`) are "
        f"built and reported the same way in [{USER_STUDIES}]({USER_STUDIES}), which the "
        "reproducibility check does not compare.",
        "",
    ]
    return "\n".join(out).rstrip() + "\n"


def validation_section(table: str, figures: list[str]) -> list[str]:
    """The validation against measured tests (issue 21; pipelines/reporting/validation_report.py)."""
    out = [
        "## Validation against measurement",
        "",
        "Beyond the paper, which names it as future work: a 2013 Nissan Leaf cell and three of its modules "
        "(6S2P) measured at ORNL (doi:10.5281/zenodo.2580327; `conf/measured/data/nissan_leaf/`). The cell's "
        "tables are fitted from its HPPC tests alone (`conf/calibration/nissan_leaf_2013.yaml`, rule "
        "`calibrate_cell`), its heat from the 1C test's thermocouples, the modules' group differences from "
        "their 0.3C test only (rule `fit_groups`; their mean capacity the calibrated cell's, "
        "`capacity_reference` in docs/calibration.md); each `conf/validation/<name>.yaml` replays a measured "
        "current through the pack's own cell step (rule `validate`). The error: the time-weighted RMSE of "
        "terminal voltage on a 1 s grid, from the start of each discharge to the measured 3.0 V cut-off, "
        "averaged over the file's rested discharges. The reference figures on the same data "
        "(`conf/measured/reference_figures.yaml`) are shown beside ours, never used by it.",
        "",
        _read(table),
        "",
        "CSV: [`tables/validation.csv`](tables/validation.csv)",
        "",
    ]
    for path in figures:
        name = os.path.splitext(os.path.basename(path))[0].removeprefix("validation_")
        out += [f"![validation {name}]({_rel(path)})", "", f"*Validation `{name}`: measured against modelled.*", ""]
    return out


def run(
    tables: list[str],
    comparison: str,
    figures: list[str],
    study_tables: list[str],
    study_figures: list[str],
    report_conf_path: str,
    studies: dict[str, dict[str, Any]],
    baseline_names: list[str],
    scenarios: dict[str, str],
    readme: str,
    user_studies_path: str,
    tyre_figure: str | None = None,
    decisions: dict[str, dict[str, Any]] | None = None,
    decision_tables: list[str] = (),
    validation_table: str | None = None,
    validation_figures: list[str] = (),
) -> None:
    """Rule report: README.md with the paper's part and the baseline's studies and decisions, user_studies.md
    with the others. decision_tables: report/tables/decision_<name>.csv of each of `decisions`."""
    import pandas as pd

    from pipelines.core.paths import by_stem
    from pipelines.schemas.settings import load_report

    report_conf = load_report(report_conf_path)
    tables_by_name = by_stem(tables)
    comparison_df = pd.read_csv(comparison)
    study_tables_by, study_figures_by = by_stem(study_tables, "study_"), by_stem(study_figures, "study_")
    decision_tables_by = by_stem(list(decision_tables), "decision_")
    studies = dict(studies)
    decisions = dict(decisions or {})
    baseline = {n: s for n, s in studies.items() if n in baseline_names}
    others = {n: s for n, s in studies.items() if n not in baseline_names}
    extra_captions = report_conf["extra_figures"]
    text = build(
        tables_by_name,
        by_stem(figures),
        report_conf["figures"],
        study_tables_by,
        study_figures_by,
        baseline,
        scenarios,
        comparison_df,
        tyre_figure=(tyre_figure, report_conf["tyre_figure"]["caption"]) if tyre_figure else None,
        extra_captions=extra_captions,
        decisions={n: d for n, d in decisions.items() if n in baseline_names},
        decision_tables=decision_tables_by,
        validation=(validation_table, list(validation_figures)) if validation_table else None,
    )
    write_text(text, readme)
    write_text(
        user_studies(
            others,
            study_tables_by,
            study_figures_by,
            extra_captions,
            {n: d for n, d in decisions.items() if n not in baseline_names},
            decision_tables_by,
        ),
        user_studies_path,
    )
