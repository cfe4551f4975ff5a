"""Writing results so that an interrupted run never leaves a half-written file."""

from __future__ import annotations

import json
import math
import os
import tempfile
import time
from contextlib import contextmanager
from typing import Any, Dict, Iterable, Iterator, List, Optional

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

TEMP_SUFFIX = ".tmp"


@contextmanager
def atomic_path(path: str) -> Iterator[str]:
    """A temporary path beside `path`, renamed onto it only if the block succeeds.

    The temporary name is hidden and ends in ``.tmp``, never in the output's
    own extension, so a glob for ``*.parquet`` cannot pick up a file that a
    killed process left half-written.
    """
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{os.path.basename(path)}.", suffix=TEMP_SUFFIX, dir=directory)
    os.close(fd)
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def remove_stale_temporaries(directories: Iterable[str], older_than_s: float) -> List[str]:
    """Delete what SIGKILL left of atomic_path's temporaries (no `finally` runs then).

    Only files older than `older_than_s` go: a younger one may belong to a run
    still writing it.
    """
    removed = []
    cutoff = time.time() - older_than_s
    for directory in directories:
        for root, _, files in os.walk(directory):
            for name in files:
                path = os.path.join(root, name)
                if name.startswith(".") and name.endswith(TEMP_SUFFIX) and os.path.getmtime(path) < cutoff:
                    os.remove(path)
                    removed.append(path)
    return sorted(removed)


def write_parquet(df: pd.DataFrame, path: str, metadata: Optional[Dict[str, str]] = None) -> None:
    """Parquet with extra key-value metadata in the schema (e.g. the resolved config)."""
    table = pa.Table.from_pandas(df, preserve_index=False)
    meta = dict(table.schema.metadata or {})
    meta.update({k.encode(): v.encode() for k, v in (metadata or {}).items()})
    table = table.replace_schema_metadata(meta)
    with atomic_path(path) as tmp:
        pq.write_table(table, tmp)


def read_metadata(path: str) -> Dict[str, str]:
    meta = pq.read_schema(path).metadata or {}
    return {k.decode(): v.decode() for k, v in meta.items() if not k.startswith(b"pandas")}


def _strict(value: Any) -> Any:
    """NaN and inf become null: standard JSON, which DuckDB and jq read too."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def write_json(data: Dict[str, Any], path: str) -> None:
    with atomic_path(path) as tmp:
        with open(tmp, "w") as fh:
            json.dump({k: _strict(v) for k, v in data.items()}, fh, indent=2, allow_nan=False)
            fh.write("\n")


# Ten significant digits: far below any tolerance of the reproducibility check,
# and a fixed text for the same number on every platform and pandas version.
CSV_FLOAT_FORMAT = "%.10g"


def write_csv(df: pd.DataFrame, path: str) -> None:
    """A CSV with a fixed float format and Unix line ends: the same table gives the same bytes."""
    with atomic_path(path) as tmp:
        df.to_csv(tmp, index=False, float_format=CSV_FLOAT_FORMAT, lineterminator="\n")


def write_text(text: str, path: str) -> None:
    with atomic_path(path) as tmp:
        with open(tmp, "w") as fh:
            fh.write(text)
