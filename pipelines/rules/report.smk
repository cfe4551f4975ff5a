# The paper's tables and figures, one table and figure per study, and the report.
# Each figure's plotted data goes beside it, in report/figures/data/<name>.csv.
# Each rule's `code` param is the digest of its script and the code it imports (the Snakefile's CODE).
#
# `snakemake --report report.html` shows every figure and table flagged report() below, with
# its caption (captions/*.rst, Jinja templates filled from the rule's params: the captions of
# conf/report.yaml, the paper's table titles, each study's description and figure layout).

from pipelines.core.handed import hand_over  # noqa: E402
from pipelines.core.paths import TYRE_FIGURE, decision_files  # noqa: E402
from pipelines.reporting.report import USER_STUDIES, study_caption, study_info, table_title  # noqa: E402

# The studies the committed baseline covers (conf/repro.yaml; absent: every study): README.md
# has a section for each; the others are in report/user_studies.md, which the check does not compare.
BASELINE_STUDIES = PLAN.baseline_studies
STUDY_CATEGORY = lambda w: "3. Studies (baseline)" if w.study in BASELINE_STUDIES else "4. Studies outside the baseline"


report: "../captions/workflow.rst"


rule scope_figures:
    """Fig. 1 to 7 of the paper, the current scope and the per-module view, from the reference run."""
    input:
        timeseries=f"results/{PLAN.reference}/base/timeseries.parquet",
        report_conf=os.path.join(CONF, "report.yaml"),
    output:
        figures=[
            report(f"report/figures/{name}.png", caption=f"../captions/{name}.rst", category="1. Paper figures")
            for name in SCOPE_FIGURES
        ],
        data=[figure_data_path(f"report/figures/{name}.png") for name in SCOPE_FIGURES],
    log:
        "results/logs/scope_figures.log",
    conda:
        ENV
    threads: 1
    resources:
        **RULE_RESOURCES,
    params:
        captions={name: PLAN.report["figures"][name] for name in SCOPE_FIGURES},
        code=CODE["scope_figures"],
    script:
        "../scripts/scope_figures.py"


rule study_report:
    """A study's headline figures against its axis (the paper's values marked) and its table."""
    input:
        summary="results/{study}/summary.parquet",
        published=os.path.join(CONF, "published.yaml"),
        report_conf=os.path.join(CONF, "report.yaml"),
    output:
        figure=report(
            "report/figures/study_{study}.png",
            caption="../captions/study_figure.rst",
            category=STUDY_CATEGORY,
            subcategory="{study}",
        ),
        data=figure_data_path("report/figures/study_{study}.png"),
        csv=report(
            "report/tables/study_{study}.csv",
            caption="../captions/study_table.rst",
            category=STUDY_CATEGORY,
            subcategory="{study}",
        ),
        md="report/tables/study_{study}.md",
    log:
        "results/logs/study_report/{study}.log",
    conda:
        ENV
    threads: 1
    resources:
        **RULE_RESOURCES,
    params:
        axes=lambda w: list(PLAN.studies[w.study].axes),
        description=lambda w: PLAN.studies[w.study].description,
        mode=lambda w: PLAN.studies[w.study].mode,
        caption=lambda w: study_caption(study_info(PLAN.studies[w.study])),
        figure_columns=lambda w: PLAN.studies[w.study].figure_columns,
        table_columns=lambda w: PLAN.studies[w.study].table_columns,
        code=CODE["study_report"],
    script:
        "../scripts/study_report.py"


rule paper_tables:
    """Tables 2 to 6 with the paper's values beside ours, and the number-by-number comparison."""
    input:
        **PLAN.paper_table_inputs(),
        reference_config=f"results/{PLAN.reference}/base/config.yaml",
        published=os.path.join(CONF, "published.yaml"),
    output:
        **{
            f"{name}_csv": report(
                f"report/tables/{name}.csv", caption=f"../captions/{name}.rst", category="2. Paper tables"
            )
            for name in PAPER_TABLES
        },
        **{f"{name}_md": f"report/tables/{name}.md" for name in PAPER_TABLES},
    log:
        "results/logs/paper_tables.log",
    conda:
        ENV
    threads: 1
    resources:
        **RULE_RESOURCES,
    params:
        reference=PLAN.reference,
        titles={name: table_title(PLAN.published, name) for name in PAPER_TABLES},
        code=CODE["paper_tables"],
    script:
        "../scripts/paper_tables.py"


rule report:
    """report/README.md: the paper's tables and figures with their captions, the comparison, the baseline's
    studies, how to rerun; report/user_studies.md: the studies outside the baseline."""
    input:
        **PLAN.report_inputs(),
        report_conf=os.path.join(CONF, "report.yaml"),
        # the validation against measured tests (pipelines/rules/validation.smk)
        validation_table=["report/tables/validation.md"] if VALIDATIONS else [],
        validation_figures=[f"report/figures/validation_{n}.png" for n in VALIDATIONS],
    output:
        readme="report/README.md",
        user_studies=f"report/{USER_STUDIES}",
    log:
        "results/logs/report.log",
    conda:
        ENV
    threads: 1
    resources:
        **RULE_RESOURCES,
    params:
        # the studies (every axis value), decisions, baseline and scenarios, in a file named by their digest
        # (pipelines/core/handed.py): a changed value reruns the report, and its reason line names the file
        info=hand_over(
            "report",
            dict(
                studies={n: study_info(s, PLAN.report["rule_figures"].get(n)) for n, s in PLAN.reported.items()},
                decisions={n: d.as_params() for n, d in PLAN.reported_decisions.items()},
                baseline=[s for s in [*PLAN.reported, *PLAN.reported_decisions] if s in BASELINE_STUDIES],
                # the README lists the baseline's scenarios: a user's study must not move it (user_studies.md names its own)
                scenarios=PLAN.scenarios(BASELINE_STUDIES),
            ),
            write=workflow.is_main_process,
        ),
        code=CODE["report"],
    script:
        "../scripts/report.py"


rule provenance:
    """report/provenance.md: the commit and packages behind every result (from the Parquet metadata).

    Kept out of README.md on purpose: a commit id differs from build to build,
    while README.md and every table and figure must not.
    """
    input:
        batches=lambda w: [f for s in PLAN.reported for f in PLAN.batch_files(s)],
        summaries=[f"results/{s}/summary.parquet" for s in PLAN.reported],
    output:
        "report/provenance.md",
    log:
        "results/logs/provenance.log",
    conda:
        ENV
    threads: 1
    resources:
        **RULE_RESOURCES,
    params:
        code=CODE["provenance"],
    script:
        "../scripts/provenance.py"
