"""Where the model keeps what a machine computes once: numba's compiled kernels, Hydra's composed bases.

Each kind of cache has a folder per version of what produced it (the model's code, the schema and
Hydra's release), ``model/__pycache__/<kind>/<version>/`` beside the code, or
``~/.cache/ebaja-powertrain/<kind>/<version>/`` where the checkout is read-only. A version is named
``<prefix>-<digest>``; a new one prunes all but the newest few of its kind, so switching branches keeps
a few versions and an old checkout's caches do not pile up.
"""

from __future__ import annotations

import contextlib
import os
import shutil

MODEL_DIR = os.path.dirname(os.path.abspath(__file__))
HOME = os.path.join(os.path.expanduser("~"), ".cache", "ebaja-powertrain")


def versioned_folder(kind: str, version: str, keep: int) -> str:
    """The folder of `version` of a cache of `kind` (a relative path), made if it is new: in the first root
    that can be written (the module's docstring), else the last one tried."""
    tree = ""
    for root in (os.path.join(MODEL_DIR, "__pycache__"), HOME):
        parent = os.path.join(root, kind)
        tree = os.path.join(parent, version)
        try:
            fresh = not os.path.isdir(tree)
            os.makedirs(tree, exist_ok=True)
            if not os.access(tree, os.W_OK):
                continue
        except OSError:
            continue
        if fresh:
            prune(parent, version, keep)
        else:
            with contextlib.suppress(OSError):  # newest = last used, not last made: a branch switched back to stays
                os.utime(tree)
        return tree
    return tree


def prune(parent: str, keep: str, count: int) -> None:
    """Remove all but the newest `count` version folders in `parent` of `keep`'s prefix (keep is kept)."""
    prefix = keep.split("-", 1)[0] + "-"
    try:
        versions = [e for e in os.scandir(parent) if e.is_dir() and e.name.startswith(prefix) and e.name != keep]
        versions.sort(key=lambda e: e.stat().st_mtime, reverse=True)
    except OSError:
        return
    for old in versions[count - 1 :]:
        shutil.rmtree(old.path, ignore_errors=True)
