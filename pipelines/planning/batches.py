"""Points into batches: many points per job, sized by their cost, grouped so that a study can grow without
reshuffling.

A job costs about 2.5 s before its first point (imports, numba's cache,
composing), while a 1000 s reference point costs about 0.07 s, so a study
runs its points in batches, one job each. A batch is every point whose id's
sha256 starts with the same ``bits`` bits (``all`` when bits is 0), named by
the hex digits those bits start, the bits after them zero: with 1 bit the
batches are ``0`` (hashes 0... to 7...) and ``8``; with 4, ``0`` to ``f``, one
per first hex digit; with 5, ``00``, ``08``, ``10``, ... The number of bits is
the smallest with points / 2**bits <= batch size: it depends only on the
study's size, and changes by 2x jumps, so adding points to a study leaves
every existing point in its batch until the study doubles past the next jump;
only the batches that gained a point rerun.

The batch size is the study's own ``batch_size:``, or what the points' estimated
cost allows (conf/sweep.yaml: a fixed cost per point plus a measured cost per
simulated second and per written row, or the scenario's measured cost per point):
at most ``target_job_s`` of work, and at most the study's share of the cores, its
cost over ``share_cores``, so that a long study runs on every core instead of
as one job while the others idle; a study too cheap to pay for another job's
start-up (``min_split_s``) stays whole.
"""

from __future__ import annotations

import functools
import hashlib
import json
import math
import os
from dataclasses import dataclass
from typing import Any

from pipelines.core.batch_file import META_BASES, META_CODE, META_DIGEST, RANGE_TO_CUTOFF
from pipelines.planning.cache import read_record, write_record
from pipelines.studies.study import Study

BATCH_DIR = "batches"
ALL = "all"  # the one batch of a study whose prefix length is 0


def prefix_bits(n_points: int, batch_size: int) -> int:
    """Bits of the point hash that name a batch: the smallest with points / 2**bits <= batch_size."""
    bits = 0
    while n_points > batch_size * 2**bits:
        bits += 1
    return bits


def batch_of(point_id: str, bits: int) -> str:
    """The batch of a point: its hash's first ``bits`` bits, as the hex digits they start (the rest zero)."""
    if not bits:
        return ALL
    digits = -(-bits // 4)
    drop = 4 * digits - bits
    value = int(hashlib.sha256(point_id.encode()).hexdigest()[:digits], 16) >> drop << drop
    return f"{value:0{digits}x}"


def point_cost_s(
    duration_s: float, output_dt_s: float, outputs: str, settings: dict[str, Any], scenario: str | None = None
) -> float:
    """The estimated CPU time of one point (conf/sweep.yaml), outside a job's start-up: the scenario's measured
    cost where conf/sweep.yaml states one (a run whose duration is a cap: to cut-off, a lap), else a fixed cost
    and a cost per simulated second."""
    measured = settings.get("scenario_point_s", {}).get(scenario)
    if measured is None:
        measured = settings["point_fixed_s"] + duration_s * settings["cost_per_simulated_s"]
    cost = measured
    if outputs != "summary":
        cost += duration_s / output_dt_s * settings["timeseries_cost_per_row_s"]
    return cost


def batch_size(study: Study, duration_s: float, output_dt_s: float, settings: dict[str, Any]) -> int:
    """Points per batch: the study's ``batch_size:``, else at most ``target_job_s`` of estimated work and, where
    each share would cost at least ``min_split_s`` (below it another job's start-up costs more than it saves),
    at most the study's share of the cores: its points over ``share_cores``, rounded up."""
    if study.batch_size is not None:
        return study.batch_size
    cost = point_cost_s(duration_s, output_dt_s, study.outputs, settings, study.scenario)
    size = max(1, int(settings["target_job_s"] / cost))
    share = math.ceil(len(study.points) / settings["share_cores"])
    if share * cost >= settings["min_split_s"]:
        size = min(size, share)
    return size


def job_resources(study: Study, n_points: int, duration_s: float, output_dt_s: float, settings: dict[str, Any]) -> dict:
    """What a batch job of `n_points` asks a cluster for: ``runtime`` (minutes) and ``mem_mb``.

    Sized from conf/sweep.yaml's measured figures: the wall time is ``runtime_factor`` times the job's
    start-up on a node and its points' estimated CPU time (point_cost_s), at least ``min_runtime_min``;
    the memory is a job's own (its Snakemake processes and the script) and what one run records, one row
    per ``output_dt_s`` (and every cell's with outputs: cells): the runs of a batch go one after another, so
    the batch's size does not add to it. The study's ``resources:`` replace either figure.
    """
    jobs = settings["jobs"]
    per_point = point_cost_s(duration_s, output_dt_s, study.outputs, settings, study.scenario)
    cpu_s = jobs["startup_s"] + n_points * per_point
    runtime = max(jobs["min_runtime_min"], math.ceil(jobs["runtime_factor"] * cpu_s / 60))
    krows = (duration_s / output_dt_s + 1) / 1000
    per_krow = jobs["mem_mb_per_krow"] + (jobs["cells_mb_per_krow"] if study.outputs == "cells" else 0.0)
    mem_mb = math.ceil(jobs["batch_mem_mb"] + krows * per_krow)
    own = study.resources
    return {"runtime": own.get("runtime_min", runtime), "mem_mb": own.get("mem_mb", mem_mb)}


def group(study: Study, size: int) -> dict[str, tuple[str, ...]]:
    """batch id -> its point ids in study order; batch ids sorted."""
    bits = prefix_bits(len(study.points), size)
    out: dict[str, list[str]] = {}
    for p in study.points:
        out.setdefault(batch_of(p.id, bits), []).append(p.id)
    return {b: tuple(out[b]) for b in sorted(out)}


def batch_path(study: str, batch: str) -> str:
    return f"results/{study}/{BATCH_DIR}/{batch}.parquet"


def batch_digest(point_digests: list[tuple[str, str]], study: Study) -> str:
    """What a batch job computes and writes: its points' configs and the study's output choices."""
    doc = {"points": point_digests, "outputs": study.outputs, "timeseries_dt_s": study.timeseries_dt_s}
    return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()[:16]


# --------------------------------------------------------------------------
# what changed since the outputs were written (printed by every Snakemake call that plans the study)


@dataclass(frozen=True)
class Recorded:
    path: str
    digest: str
    bases: dict[str, dict[str, Any]]  # base overrides -> flattened config of the base
    code_digest: str | None  # of the code that computed it (the batch job's `code` param)

    @functools.cached_property
    def points(self) -> dict[str, str]:
        """Point id -> its config digest: read from the table only when asked, for a batch that changed, since
        every call compares every batch and reading the column is most of what that costs."""
        import pyarrow.parquet as pq

        try:
            table = pq.read_table(self.path, columns=["point", "config_digest"]).to_pydict()
            return dict(zip(table["point"], table["config_digest"], strict=True))
        except (OSError, ValueError, KeyError):  # damaged since its footer was read: as if it had no points
            return {}


def read_recorded(path: str) -> Recorded | None:
    """What a batch file says it was computed from (its footer); None if there is none or it cannot be read."""
    import pyarrow.parquet as pq

    if not os.path.isfile(path):
        return None
    try:
        meta = {k.decode(): v.decode() for k, v in (pq.read_schema(path).metadata or {}).items()}
        return Recorded(path, meta[META_DIGEST], json.loads(meta[META_BASES]), meta.get(META_CODE))
    except (OSError, ValueError, KeyError):  # damaged or from an older layout: it reruns, nothing to name
        return None


class Footers:
    """read_recorded, kept across calls for the batch files found up to date: by each file's size and modification
    time, and the digest and code it was planned with, in a JSON file (`record`; None: nothing kept). A call reads
    the footers of the files written since, and of the batches whose digest or code moved, only: every call
    compares every batch of the paper, and reading 30 footers costs more than the rest of a no-op's planning."""

    def __init__(self, record: str | None):
        self.record = record
        self._seen: dict[str, list[Any]] | None = None
        self._dirty = False

    def _load(self) -> dict[str, list[Any]]:
        if self._seen is None:
            self._seen = read_record(self.record)  # none yet, or damaged: every footer is read
        return self._seen

    def recorded(self, path: str, digest: str, code_digest: str) -> Recorded | None:
        """The batch file's footer, as read_recorded; for a file unchanged since a call found it planned with this
        `digest` and `code_digest`, that footer (its bases and points unread: an up-to-date batch needs none)."""
        try:
            st = os.stat(path)
        except OSError:
            return None
        mark = [st.st_size, st.st_mtime_ns, digest, code_digest]
        seen = self._load()
        if seen.get(path) == mark:
            return Recorded(path, digest, {}, code_digest)
        rec = read_recorded(path)
        if rec is not None and rec.digest == digest and rec.code_digest in (None, code_digest):
            seen[path], self._dirty = mark, True
        return rec

    def save(self) -> None:
        """Write the record (whole, by a rename) if a footer was added; a record not written costs only a read."""
        if self.record is None or not self._dirty:
            return
        write_record({p: m for p, m in self._load().items() if os.path.isfile(p)}, self.record)
        self._dirty = False


def _show(value: Any) -> str:
    text = json.dumps(value) if not isinstance(value, str) else value
    return text if len(text) <= 40 else text[:37] + "..."


def changes(
    study: Study,
    batches: dict[str, tuple[str, ...]],
    digests: dict[str, str],
    bases: dict[str, dict[str, Any]],
    code_digest: str,
    recorded: dict[str, Recorded | None],
    max_keys: int = 6,
) -> str | None:
    """One line naming what changed for the study's existing batches, or None if none changed.

    Compares each existing batch's recorded digest with the planned one; for
    those that differ, the config keys whose values moved (in the bases, not
    counting the keys the study's axes set per point), the points added or
    dropped, and the code.
    """
    axis_keys = set(study.axes)
    stale, keys, added, dropped, code_changed, new = [], {}, 0, 0, False, 0
    for bid, points in batches.items():
        rec = recorded.get(bid)
        if rec is None:
            new += 1
            continue
        if rec.digest == digests[bid] and rec.code_digest in (None, code_digest):
            continue
        stale.append(bid)
        code_changed |= rec.code_digest not in (None, code_digest)
        added += len(set(points) - set(rec.points))
        dropped += len(set(rec.points) - set(points))
        for base, flat in bases.items():
            old = rec.bases.get(base)
            if old is None:
                continue
            for key in flat:
                if key not in axis_keys and key in old and old[key] != flat[key]:
                    keys.setdefault(key, (old[key], flat[key]))
    if not stale:
        return None
    what = [f"{k} {_show(a)} -> {_show(b)}" for k, (a, b) in list(keys.items())[:max_keys]]
    if len(keys) > max_keys:
        what.append(f"and {len(keys) - max_keys} more keys")
    if added or dropped:
        what.append(f"{added} point(s) added, {dropped} dropped")
    if code_changed:
        what.append("the code its script runs changed (model/ or pipelines/)")
    if not what:
        what.append("the study's outputs choice or a point's own value")
    tail = f" ({new} new)" if new else ""
    return (
        f"study {study.name}: {len(stale)} of {len(batches)} batches rerun{tail}, changed since their outputs: "
        + "; ".join(what)
    )


def point_columns(cfg: Any) -> list[str]:
    """The figures of a point's row, from its config without running it (model/columns.py): its run's summary,
    the design figures, the range to cut-off, in simulate_batch.point_summary's order."""
    from model import columns

    return [*columns.summary(cfg), *columns.DESIGN, RANGE_TO_CUTOFF]
