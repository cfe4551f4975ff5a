# One job per study point. The point's whole resolved config is a param, so
# Snakemake reruns exactly the points whose config changed (a value in any
# conf/ file they use); so is a digest of the model's sources, so a change to
# the model reruns them all (and a checkout of the same code reruns none).

MODEL_DIGEST = model_digest(ROOT)


rule simulate_point:
    output:
        timeseries="results/{study}/{point}/timeseries.parquet",
        summary="results/{study}/{point}/summary.json",
        config="results/{study}/{point}/config.yaml",
    params:
        config=lambda w: PLAN.configs[w.study][w.point],
        model=MODEL_DIGEST,
    log:
        "results/logs/simulate_point/{study}/{point}.log",
    conda:
        ENV
    script:
        "simulate_point.py"
