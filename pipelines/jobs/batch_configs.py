"""The configs of a batch job's points: from the batch's plan file, or resolved here and checked against the
batch's digest.

The only way the job (pipelines/jobs/simulate_batch.py) reaches the planner (the study file's reader, the
resolver, the plan files, the batching). What it gives the job is what the batch's digest holds: the configs
the main process planned, which that digest names. So the job's code digest (its rerun trigger,
pipelines/core/provenance.py, CONFIG_BUILDERS) holds neither this module nor the planner code only it
imports: an edit of the planner reruns no simulation whose configs it leaves as they were, and one that moves
a config moves the batch's digest.
"""

from __future__ import annotations

import logging
import os
from dataclasses import dataclass
from typing import Any

from model.configure import from_plan
from pipelines.planning import batches
from pipelines.planning.handoff import Handoff
from pipelines.studies.reader import read_study
from pipelines.studies.study import Resolved, Resolver, Study, flatten, sweep_settings

log = logging.getLogger("simulate_batch")


@dataclass(frozen=True)
class BatchConfigs:
    study: Study
    resolved: list[Resolved]  # the batch's points, in the order asked, each with its config and digest
    groups: dict[str, tuple[str, ...]]  # the study's batches (id -> point ids), for the progress meter
    bases: dict[str, dict[str, Any]]  # the points' bases, flattened: the batch file's footer
    group_axes: tuple[str, ...]  # the axes that choose a group's file (their columns hold the option)


def batch_configs(
    conf_dir: str, study_name: str, batch: str, points: list[str], digest: str, code: str | None
) -> BatchConfigs:
    """The batch's points' configs: the plan file's, if it plans this batch with these points and this digest
    (`code`: the job's code digest, the plan files' key; None: none read), else resolved here from conf/."""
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
        groups, composed = handed["batches"], handed["bases"]
        log.info("batch %s: %d points' configs from the plan file", batch, len(points))
    else:
        resolved, groups = resolve_batch(study, batch, points, digest, resolver, conf_dir)
        composed = {key: flatten(obj) for key, obj in resolver.bases().items()}
    used = {r.base for r in resolved}
    return BatchConfigs(
        study,
        resolved,
        groups,
        {key: fields for key, fields in composed.items() if key in used},
        tuple(k for k in study.axes if resolver.is_group(k)),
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
