# One table per study: a row per point, a column per axis (named by its config key).


rule aggregate_study:
    input:
        lambda w: PLAN.point_files(w.study, "summary.json"),
    output:
        "results/{study}/summary.parquet",
    params:
        axes=lambda w: PLAN.axes(w.study),
        scenario=lambda w: PLAN.studies[w.study].scenario,
        description=lambda w: PLAN.studies[w.study].description,
    log:
        "results/logs/aggregate_study/{study}.log",
    conda:
        ENV
    script:
        "aggregate.py"
