# One table per study: a row per point, a column per axis (named by its config key).


rule aggregate_study:
    input:
        lambda w: PLAN.batch_files(w.study),
    output:
        "results/{study}/summary.parquet",
    log:
        "results/logs/aggregate_study/{study}.log",
    conda:
        ENV
    threads: 1
    resources:
        **RULE_RESOURCES,
    params:
        # the point ids in a file named by their digest (pipelines/core/handed.py): 768 of a sampled study
        points=lambda w: hand_over(
            f"aggregate_study.{w.study}", PLAN.point_ids(w.study), write=workflow.is_main_process
        ),
        axes=lambda w: list(PLAN.studies[w.study].axes),
        scenario=lambda w: PLAN.studies[w.study].scenario,
        description=lambda w: PLAN.studies[w.study].description,
        code=CODE["aggregate_study"],
    script:
        "../scripts/aggregate_study.py"
