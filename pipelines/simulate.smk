# One job per study point. The point's whole resolved config is a param, so
# Snakemake reruns exactly the points whose config changed (a value in any
# conf/ file they use); the model's sources are inputs, so a model change
# reruns them all.

MODEL_SOURCES = sorted(glob.glob(os.path.join(ROOT, "model", "*.py")))


rule simulate_point:
    input:
        MODEL_SOURCES,
        script=os.path.join(ROOT, "pipelines", "simulate_point.py"),
    output:
        timeseries="results/{study}/{point}/timeseries.parquet",
        summary="results/{study}/{point}/summary.json",
        config="results/{study}/{point}/config.yaml",
    params:
        config=lambda w: PLAN.configs[w.study][w.point],
    script:
        "simulate_point.py"
