"""Writing results so that an interrupted run never leaves a half-written file."""

from __future__ import annotations

import json
import math
import os
import re
import secrets
import socket
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import pandas as pd

# pandas and pyarrow are imported where a table is written or read: the Snakefile imports this module to
# clear stale temporaries, and a Snakemake call that writes no table should not pay for them.

TEMP_SUFFIX = ".tmp"
# A temporary's name: .<output name>.<host>.<pid>.<random>.tmp. The host makes the pid meaningful on a
# shared filesystem: a cluster's nodes write into one results/, and a pid is only unique on its own host.
_TEMP_NAME = re.compile(
    r"^\.(?P<name>.+)\.(?P<host>[A-Za-z0-9_-]+)\.(?P<pid>[0-9]+)\.(?P<token>[0-9a-f]+)" + re.escape(TEMP_SUFFIX) + "$"
)
PROJECT_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def data_path(path: str) -> str:
    """A data file a config names (a cycle, a motor map): absolute, relative to the working directory, or
    else to the project root, so that the committed conf/ files work from anywhere."""
    return path if os.path.isabs(path) or os.path.exists(path) else os.path.join(PROJECT_ROOT, path)


def host_tag() -> str:
    """This host's name as it goes into a temporary's name: its first label, letters, digits, '_' and '-' only."""
    name = socket.gethostname().split(".")[0]
    return re.sub(r"[^A-Za-z0-9_-]", "_", name) or "unknown-host"


def temporary_name(name: str, pid: int | None = None, host: str | None = None) -> str:
    """The hidden name a temporary of output `name` gets: ``.<name>.<host>.<pid>.<random>.tmp``."""
    pid = os.getpid() if pid is None else pid
    return f".{name}.{host or host_tag()}.{pid}.{secrets.token_hex(4)}{TEMP_SUFFIX}"


def _new_temporary(directory: str, name: str) -> str:
    """Create an empty, unique temporary file; its mode is 0666 less the umask, as open() would give.

    (tempfile.mkstemp creates files 0600 whatever the umask, so teammates could
    not read the results.)
    """
    while True:
        tmp = os.path.join(directory, temporary_name(name))
        try:
            os.close(os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666))
            return tmp
        except FileExistsError:
            continue


@contextmanager
def atomic_path(path: str) -> Iterator[str]:
    """A temporary path beside `path`, renamed onto it only if the block succeeds.

    The temporary name is hidden, carries the writer's host and process id and
    ends in ``.tmp``, never in the output's own extension, so a glob for
    ``*.parquet`` cannot pick up a file that a killed process left half-written.
    """
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    tmp = _new_temporary(directory, os.path.basename(path))
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def _writer_gone(pid: int) -> bool:
    """Whether the process `pid` of this host no longer runs."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except PermissionError:  # someone else's live process
        return False
    return False


def remove_stale_temporaries(
    directories: Iterable[str], host: str | None = None, foreign: list[str] | None = None
) -> list[str]:
    """Delete what SIGKILL left of atomic_path's temporaries (no `finally` runs then); the paths removed.

    Only a temporary written on this host whose writer no longer runs goes. One whose writer still runs
    belongs to a live job, and one of another host (a cluster node writing into the shared results/), or
    whose name does not say its host, is left alone whatever its pid: those are appended to `foreign`
    when it is given, for the caller to name.
    """
    host = host or host_tag()
    removed = []
    for directory in directories:
        for root, _, files in os.walk(directory):
            for name in files:
                if not (name.startswith(".") and name.endswith(TEMP_SUFFIX)):
                    continue
                m = _TEMP_NAME.match(name)
                if m is None or m["host"] != host:
                    if foreign is not None:
                        foreign.append(os.path.join(root, name))
                elif _writer_gone(int(m["pid"])):
                    os.remove(os.path.join(root, name))
                    removed.append(os.path.join(root, name))
    if foreign is not None:
        foreign.sort()
    return sorted(removed)


def write_parquet(df: pd.DataFrame, path: str, metadata: dict[str, str] | None = None) -> None:
    """Parquet with extra key-value metadata in the schema (e.g. the resolved config)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pa.Table.from_pandas(df, preserve_index=False)
    meta = dict(table.schema.metadata or {})
    meta.update({k.encode(): v.encode() for k, v in (metadata or {}).items()})
    table = table.replace_schema_metadata(meta)
    with atomic_path(path) as tmp:
        pq.write_table(table, tmp)


def read_metadata(path: str) -> dict[str, str]:
    import pyarrow.parquet as pq

    meta = pq.read_schema(path).metadata or {}
    return {k.decode(): v.decode() for k, v in meta.items() if not k.startswith(b"pandas")}


def _strict(value: Any) -> Any:
    """NaN and inf become null: standard JSON, which DuckDB and jq read too."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def write_json(data: dict[str, Any], path: str) -> None:
    write_text(json.dumps({k: _strict(v) for k, v in data.items()}, indent=2, allow_nan=False) + "\n", path)


# Ten significant digits: far below any tolerance of the reproducibility check,
# and a fixed text for the same number on every platform and pandas version.
CSV_FLOAT_FORMAT = "%.10g"


def write_csv(df: pd.DataFrame, path: str) -> None:
    """A CSV with a fixed float format and Unix line ends: the same table gives the same bytes."""
    with atomic_path(path) as tmp:
        df.to_csv(tmp, index=False, float_format=CSV_FLOAT_FORMAT, lineterminator="\n")


def write_text(text: str, path: str) -> None:
    with atomic_path(path) as tmp, open(tmp, "w") as fh:
        fh.write(text)
