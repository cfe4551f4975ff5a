"""The composed bases of model/composition.py kept on disk, so that a process finds what another composed.

Every process that composes (Snakemake's planner, each job, ``python -m model``, each test worker) would
otherwise pay Hydra's 0.3 to 0.5 s per base again. A base is stored under its group overrides, as the
list of its versions: for each, what it was keyed by in the process that composed it (the digest of the
files its defaults list read, or of the whole tree), the config pickled (as composition.py keeps it, so a
version is loaded only by the call that takes it) and Hydra's group choices. A process
takes a version whose files have the same bytes in its own tree, as it takes a base it kept itself.

The folder (model/cache_folders.py) is named by a digest of the schema's code (model/config.py,
model/schema.py), of this module and model/composition.py, and of the versions of Python, Hydra,
OmegaConf and PyYAML: what else shapes a composed config. A file that cannot be read back whole, or holds anything
but such a list, is composed again and rewritten, never trusted; each file is written to a temporary
name and renamed, so a reader sees a whole file or none.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import os
import pickle
import sys
import tempfile
from typing import Any

from . import cache_folders

KEEP_VERSIONS = 4  # store folders kept, as numba's cache keeps a few versions of the code
KEEP_PER_BASE = 8  # versions of one base kept: the trees a machine composes it on (checkouts, test copies)
MAGIC = b"ebaja-base-store-1\n"
_SHAPERS = ("config.py", "schema.py", "composition.py", "base_store.py")


# The folder another process reads from, in a process that composes for it (composition.compose_bases).
GIVEN_FOLDER: str | None = None


def folder() -> str:
    """This version's folder of the store."""
    return GIVEN_FOLDER or _folder()


@functools.cache
def _folder() -> str:
    import hydra
    import omegaconf
    import yaml

    versions = f"{sys.version_info[:2]} {hydra.__version__} {omegaconf.__version__} {yaml.__version__}"
    digest = hashlib.sha256(versions.encode())
    for name in _SHAPERS:
        with open(os.path.join(cache_folders.MODEL_DIR, name), "rb") as fh:
            digest.update(name.encode() + b"\0" + fh.read() + b"\0")
    return cache_folders.versioned_folder("composed", "env-" + digest.hexdigest()[:12], KEEP_VERSIONS)


def _path(groups: tuple[str, ...]) -> str:
    name = hashlib.sha256("\0".join(groups).encode()).hexdigest()[:24]
    return os.path.join(folder(), name + ".pickle")


def versions(groups: tuple[str, ...]) -> list[tuple[Any, str, bytes, dict]]:
    """The stored versions of a base, newest first: (reads, digest, pickled config, choices); none if the file
    is missing or damaged."""
    try:
        with open(_path(groups), "rb") as fh:
            data = fh.read()
    except OSError:
        return []
    if not data.startswith(MAGIC):
        return []
    try:
        stored = pickle.loads(data[len(MAGIC) :])
    except Exception:  # a file cut short or of another layout: composed again and rewritten
        return []
    if not (isinstance(stored, tuple) and len(stored) == 2 and stored[0] == groups and isinstance(stored[1], list)):
        return []
    return [v for v in stored[1] if _whole(v)]


def _whole(version: Any) -> bool:
    if not (isinstance(version, tuple) and len(version) == 4):
        return False
    reads, digest, config, choices = version
    return (
        (reads is None or (isinstance(reads, tuple) and all(isinstance(r, str) for r in reads)))
        and isinstance(digest, str)
        and isinstance(config, bytes)
        and isinstance(choices, dict)
    )


def store(groups: tuple[str, ...], version: tuple[Any, str, bytes, dict], older: list) -> None:
    """Keep `version` of a base first, before the `older` ones read with it (of other keys); a store that
    cannot be written is left as it is."""
    kept = [version, *(v for v in older if v[:2] != version[:2])][:KEEP_PER_BASE]
    path = _path(groups)
    try:
        data = MAGIC + pickle.dumps((groups, kept), protocol=pickle.HIGHEST_PROTOCOL)
        handle, tmp = tempfile.mkstemp(dir=os.path.dirname(path), prefix=".tmp-")
    except Exception:  # a folder that cannot be written: the base is not kept on disk, which is no error
        return
    try:
        with os.fdopen(handle, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except OSError:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
