"""Rule simulate_batch: run every point of one batch (pipelines/planning/batches.py) in one process.

The points' configs are the planner's: the main Snakemake process composed and validated every point and
wrote them to the batch's plan file (pipelines/planning/handoff.py), so the job rebuilds each from there
(model.configure.from_plan) and runs it without composing or validating it again. Only a job without that
file (another conf/ since the plan, a call outside Snakemake) resolves its points itself, and checks them
against the batch's digest. Imports, numba's compiled loop and the provenance are paid once per batch; each
point then costs its run and its summary. The axis columns are read from the config that ran.

Writes the batch's table (a row per point: its axis values, its
summary figures, its config's digest; the base configs and the provenance in
the Parquet metadata) and, where the study asks (``outputs:``), each point's
timeseries (its whole config in the metadata, key ``model.config``), its
config as YAML and every cell's states.
"""

import json
import logging
import math
import os
import resource
from typing import Any

import numpy as np
import pandas as pd
from omegaconf import OmegaConf

import model
from model import closed_form
from model.configure import Validated, from_plan
from model.io import write_parquet, write_text
from pipelines.core import progress, provenance
from pipelines.planning import batches
from pipelines.planning.handoff import Handoff
from pipelines.studies.reader import read_study
from pipelines.studies.study import Resolved, Resolver, Study, axis_values, flatten, sweep_settings

log = logging.getLogger("simulate_batch")


def point_summary(result: model.Result) -> dict[str, Any]:
    s = dict(result.summary)
    s.update(closed_form.figures(result.raw.config))
    # Only a run that reached the pack's cut-off measures the range.
    s[batches.RANGE_TO_CUTOFF] = s["distance_km"] if s["cutoff"] else math.nan
    return s


def downsample(df: pd.DataFrame, every: int) -> pd.DataFrame:
    """Every `every`-th row from the first, and the last (the run's end state) always."""
    if every <= 1 or len(df) == 0:
        return df
    rows = np.unique(np.r_[np.arange(0, len(df), every), len(df) - 1])
    return df.iloc[rows].reset_index(drop=True)


def run(
    conf_dir: str,
    study_name: str,
    batch: str,
    points: list[str],
    digest: str,
    output: str,
    results: str = "results",
    code: str | None = None,
) -> None:
    study = read_study(os.path.join(conf_dir, "study", f"{study_name}.yaml"), conf_dir)
    by_id = {p.id: p for p in study.points}
    resolver = Resolver(conf_dir)
    handed = Handoff(conf_dir, code, write=False).configs(study_name, batch, points, digest) if code else None
    if handed is not None and all(p in by_id for p in points):
        built: dict[str, Any] = {}
        resolved = [
            Resolved(
                by_id[p],
                from_plan(handed["bases"], handed["points"][p], built).config,
                handed["points"][p]["base"],
                handed["point_digests"][p],
            )
            for p in points
        ]
        groups = handed["batches"]
        composed = handed["bases"]
        log.info("batch %s: %d points' configs from the plan file", batch, len(points))
    else:
        resolved, groups = resolve_batch(study, batch, points, digest, resolver, conf_dir)
        composed = {key: flatten(obj) for key, obj in resolver.bases().items()}
    meter = progress.Progress(study.name, batch, len(points), len(study.points), groups, results=results)
    meta = provenance.as_metadata()  # git and package versions: once per batch
    rows = []
    for i, r in enumerate(resolved):
        try:
            result = model.simulate(Validated(r.config))  # the planner's, validated: run as it is
        except Exception as exc:  # the whole batch fails, as one job did: say which point
            log.error("%s: point %s failed: %s", study.path, r.point.id, exc)
            raise
        rows.append(
            {
                **axis_values(r.point, result.raw.config, resolver.is_group),
                "point": r.point.id,
                **point_summary(result),
                "config_base": r.base,
                "config_digest": r.digest,
            }
        )
        if study.outputs != "summary":
            write_point_files(study, r, result, os.path.join(results, study.name, r.point.id), meta)
        meter.step(i + 1)
    bases = {key: fields for key, fields in composed.items() if key in {r.base for r in resolved}}
    write_parquet(
        pd.DataFrame(rows),
        output,
        {
            "study": study.name,
            "batch": batch,
            batches.META_DIGEST: digest,
            **({batches.META_CODE: code} if code else {}),
            batches.META_BASES: json.dumps(bases, sort_keys=True),
            **meta,
        },
    )
    # The job's own peak: benchmarks/sweep_scale.py reads it from the log.
    log.info(
        "batch %s done: %d points, peak memory %.0f MB",
        batch,
        len(points),
        resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
    )


def resolve_batch(
    study: Study, batch: str, points: list[str], digest: str, resolver: Resolver, conf_dir: str
) -> tuple[list[Resolved], dict[str, tuple[str, ...]]]:
    """A batch's points resolved here (no plan file for them), checked against the batch's digest: the
    configs its plan was made from, or RuntimeError; and the study's batches, for the progress meter."""
    by_id = {p.id: p for p in study.points}
    missing = [p for p in points if p not in by_id]
    resolved = [] if missing else [resolver.resolve(study, by_id[p]) for p in points]
    if missing or batches.batch_digest([[r.point.id, r.digest] for r in resolved], study) != digest:
        raise RuntimeError(
            f"{study.path}: the study or conf/ changed after this run planned batch {batch} "
            "(its configs no longer match); run snakemake again, which plans it anew"
        )
    base = resolver.composed((f"scenario={study.scenario}",))
    size = batches.batch_size(study, float(base.sim.duration_s), float(base.sim.output_dt_s), sweep_settings(conf_dir))
    return resolved, batches.group(study, size)


def write_point_files(study, r, result: model.Result, folder: str, meta: dict[str, str]) -> None:
    config_yaml = OmegaConf.to_yaml(OmegaConf.structured(r.config))
    every = 1 if study.timeseries_dt_s is None else round(study.timeseries_dt_s / r.config.sim.output_dt_s)
    ts = downsample(result.timeseries, every)
    info = {"model.config": config_yaml, "study": study.name, "point": r.point.id, **meta}
    write_parquet(ts, os.path.join(folder, "timeseries.parquet"), info)
    write_text(config_yaml, os.path.join(folder, "config.yaml"))
    if study.outputs == "cells":
        cells = result.cells if every == 1 else result.cells[result.cells["time_s"].isin(ts["time_s"])]
        write_parquet(cells.reset_index(drop=True), os.path.join(folder, "cells.parquet"), info)
