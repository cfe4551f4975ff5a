"""Rule simulate_batch: run every point of one batch (pipelines/planning/batches.py) in one process.

The points' configs are the planner's: the main Snakemake process composed and validated every point and
wrote them to the batch's plan file (pipelines/planning/handoff.py), so the job rebuilds each from there
(model.configure.from_plan) and runs it without composing or validating it again. Only a job without that
file (another conf/ since the plan, a call outside Snakemake) resolves its points itself, and checks them
against the batch's digest. Both ways are pipelines/jobs/batch_configs.py, the job's one way to the planner.
Imports, numba's compiled loop and the provenance are paid once per batch; each point then costs its run and
its summary. The axis columns are read from the config that ran.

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
from model.configure import Validated
from model.io import write_parquet, write_text
from pipelines.core import batch_file, progress, provenance
from pipelines.jobs.batch_configs import batch_configs

log = logging.getLogger("simulate_batch")


def point_summary(result: model.Result) -> dict[str, Any]:
    s = dict(result.summary)
    s.update(closed_form.figures(result.raw.config))
    # Only a run that reached the pack's cut-off measures the range.
    s[batch_file.RANGE_TO_CUTOFF] = s["distance_km"] if s["cutoff"] else math.nan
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
    planned = batch_configs(conf_dir, study_name, batch, points, digest, code)
    study = planned.study
    meter = progress.Progress(study.name, batch, len(points), len(study.points), planned.groups, results=results)
    meta = provenance.as_metadata()  # git and package versions: once per batch
    rows = []
    for i, r in enumerate(planned.resolved):
        try:
            result = model.simulate(Validated(r.config))  # the planner's, validated: run as it is
        except Exception as exc:  # the whole batch fails, as one job did: say which point
            log.error("%s: point %s failed: %s", study.path, r.point.id, exc)
            raise
        rows.append(
            {
                **batch_file.axis_values(r.point.values, result.raw.config, planned.group_axes),
                "point": r.point.id,
                **point_summary(result),
                "config_base": r.base,
                "config_digest": r.digest,
            }
        )
        if study.outputs != "summary":
            write_point_files(study, r, result, os.path.join(results, study.name, r.point.id), meta)
        meter.step(i + 1)
    write_parquet(
        pd.DataFrame(rows),
        output,
        {
            "study": study.name,
            "batch": batch,
            batch_file.META_DIGEST: digest,
            **({batch_file.META_CODE: code} if code else {}),
            batch_file.META_BASES: json.dumps(planned.bases, sort_keys=True),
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
