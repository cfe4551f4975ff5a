# The paper's tables and figures, one table and figure per study, and the report.
# Each figure's plotted data goes beside it, in report/figures/data/<name>.csv.
# (Snakemake reruns a job when its own script changes; `code` names a module it imports.)


rule scope_figures:
    """Fig. 1 to 7 of the paper, the current scope and the per-module view, from the reference run."""
    input:
        timeseries=f"results/{PLAN.reference}/base/timeseries.parquet",
        report_conf=os.path.join(CONF, "report.yaml"),
    output:
        figures=[f"report/figures/{name}.png" for name in SCOPE_FIGURES],
        data=[figure_data_path(f"report/figures/{name}.png") for name in SCOPE_FIGURES],
    log:
        "results/logs/scope_figures.log",
    conda:
        ENV
    script:
        "figures.py"


rule study_report:
    """A study's headline figures against its axis (the paper's values marked) and its table."""
    input:
        summary="results/{study}/summary.parquet",
        published=os.path.join(CONF, "published.yaml"),
        report_conf=os.path.join(CONF, "report.yaml"),
        code=os.path.join(ROOT, "pipelines", "tables.py"),
    output:
        figure="report/figures/study_{study}.png",
        data=figure_data_path("report/figures/study_{study}.png"),
        csv="report/tables/study_{study}.csv",
        md="report/tables/study_{study}.md",
    params:
        axes=lambda w: list(PLAN.studies[w.study].axes),
        description=lambda w: PLAN.studies[w.study].description,
    log:
        "results/logs/study_report/{study}.log",
    conda:
        ENV
    script:
        "figures.py"


rule paper_tables:
    """Tables 2 to 6 with the paper's values beside ours, and the number-by-number comparison."""
    input:
        **PLAN.paper_table_inputs(),
        reference_config=f"results/{PLAN.reference}/base/config.yaml",
        published=os.path.join(CONF, "published.yaml"),
    params:
        reference=PLAN.reference,
    output:
        **{f"{name}_{ext}": f"report/tables/{name}.{ext}" for name in PAPER_TABLES for ext in ("csv", "md")},
    log:
        "results/logs/paper_tables.log",
    conda:
        ENV
    script:
        "tables.py"


rule report:
    """report/README.md: every table and figure with its caption, the comparison, how to rerun."""
    input:
        tables=[f"report/tables/{name}.md" for name in PAPER_TABLES],
        comparison="report/tables/paper_comparison.csv",
        figures=[f"report/figures/{name}.png" for name in SCOPE_FIGURES],
        study_tables=[f"report/tables/study_{s}.md" for s in PLAN.reported],
        study_figures=[f"report/figures/study_{s}.png" for s in PLAN.reported],
        summaries=[f"results/{s}/summary.parquet" for s in PLAN.reported],
        report_conf=os.path.join(CONF, "report.yaml"),
    params:
        studies=lambda w: {n: (s.description, s.scenario, s.mode, list(s.axes), len(s.points))
                           for n, s in PLAN.reported.items()},
        scenarios=PLAN.scenarios(),
    output:
        "report/README.md",
    log:
        "results/logs/report.log",
    conda:
        ENV
    script:
        "report.py"


rule provenance:
    """report/provenance.md: the commit and packages behind every result (from the Parquet metadata).

    Kept out of README.md on purpose: a commit id differs from build to build,
    while README.md and every table and figure must not.
    """
    input:
        timeseries=[f for s in PLAN.reported for f in PLAN.point_files(s, "timeseries.parquet")],
        summaries=[f"results/{s}/summary.parquet" for s in PLAN.reported],
    output:
        "report/provenance.md",
    log:
        "results/logs/provenance.log",
    conda:
        ENV
    script:
        "provenance_report.py"
