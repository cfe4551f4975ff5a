"""What a batch job writes beside the model's figures, read back by the planner: a row's axis columns, the
range column, and the footer's keys (the batch's digest, the job's code digest, its bases' configs).

Its own module, apart from the planner (pipelines/planning/batches.py): the batch jobs' code digest, their
rerun trigger, holds the code that computes and writes their rows and not the code that plans them.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Mapping
from typing import Any

# A run that reached the pack's cut-off measures the range: simulate_batch.point_summary's figure, after the model's.
RANGE_TO_CUTOFF = "range_to_cutoff_km"
# The Parquet metadata keys of a batch file (besides provenance).
META_DIGEST = "sweep.digest"
META_CODE = "sweep.code_digest"  # the batch job's code digest (pipelines/core/provenance.code_digest)
META_BASES = "sweep.bases"


def axis_values(values: Mapping[str, Any], config: Any, groups: Iterable[str] = ()) -> dict[str, Any]:
    """A point's axis columns (`values`: axis key -> value as the study file gives it), from the config that ran:
    a key's value as the config holds it (6.0 of a float key written 6 in the study file); a group's option
    (``surface: dry_dirt``, `groups`: the axes that choose a group's file), as given."""
    groups = set(groups)
    out = {}
    for key, value in values.items():
        if key not in groups:
            value = config
            for part in key.split("."):
                value = getattr(value, part)
        out[key] = value
    return out


def flatten(obj: Any, prefix: str = "") -> dict[str, Any]:
    """A config dataclass as {dotted key: value}, lists kept whole (what a study axis or a diff names)."""
    out: dict[str, Any] = {}
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        if dataclasses.is_dataclass(value):
            out.update(flatten(value, f"{prefix}{f.name}."))
        else:
            out[f"{prefix}{f.name}"] = value
    return out
