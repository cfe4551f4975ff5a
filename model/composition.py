"""Hydra's composition of a conf/ tree, each base once per process: the group files merged, then the values.

Hydra reads, merges and type-checks every file of a config on each call (0.3 to 0.5 s of CPU), and a
process that composes many configs (the planner's bases, the validations, the tests) asks for the same
few bases again and again with other values on top. Hydra composes in two steps: the defaults list, the
group options (``scenario=lap``, ``battery/cell=...``), whose files it loads and merges; then the
overrides of values (``vehicle.mass_kg=285``), which it applies one by one to the merged config with
``ConfigLoaderImpl._apply_overrides_to_config``. So the first step's result is kept here, and the
second step is Hydra's own function on a deep copy of it: node for node the config of one Hydra call
(tests/unit/test_composition.py compares them over every scenario, study base and override form).

A kept base is keyed by its group overrides and the bytes of every YAML file and the name of every folder
of the tree. The second time a process composes a base, on a tree of other bytes (a copy of conf/ with
other studies, decisions or report settings, none of which a config reads), it is keyed by the bytes of the
files its defaults list read instead (Hydra's own ``compute_defaults_list``, asked then, once: a process
that composes each base once pays nothing for it; a config of Hydra's or of the ConfigStore, which a file
of the tree would shadow, counts as a file that is not there), and further copies find it. A base whose
files name an ``optional`` default, whose absence is not in that list, keeps the whole tree's key.

A base is also stored on disk (model/base_store.py) with the key it was kept by, so a process finds
what another composed on a tree whose files have the same bytes: the planner's bases serve the jobs it
starts, one test worker's serve the other, and a script's second call of ``model.compose`` composes nothing.

An override is a group's exactly as Hydra tells it (``group_exists`` of its own config repository, a
value that is not a dict). Hydra composes the whole call itself, keeping nothing, for a sweep, an
override of Hydra's own config, a tree with a symbolic link in it, or a search path with a plugin's
source (what these read is not in the key). A compose that raises is never kept, so each call raises
as Hydra does. What the ConfigStore holds is the schema of model/config.py (``register``), the same for
the life of the process.
"""

from __future__ import annotations

import collections
import hashlib
import os
import pickle
from typing import Any

from omegaconf import DictConfig, open_dict

from . import base_store
from .config import register

SIZE = 32  # bases kept: a planner composes one per scenario and group choice, 10 to 30 for the paper
_bases: collections.OrderedDict = collections.OrderedDict()
_repositories: dict[str, Any] = {}


def compose(config_dir: str, overrides: list[str]) -> tuple[DictConfig, dict[str, Any]]:
    """conf/config.yaml of `config_dir` composed with `overrides`, without Hydra's own node, and the group
    choices that Hydra made (``hydra.runtime.choices``)."""
    split = _split(config_dir, overrides)
    if split is None or _has_link(config_dir):
        return hydra_compose(config_dir, overrides)
    groups, values = split
    digests: dict = {}  # this call's digests of the tree and of read lists, each made once
    name = tuple(groups)
    kept = _kept(config_dir, name, digests)
    if kept is None:
        stored = base_store.versions(name)  # what other processes composed (model/base_store.py)
        found = _current(config_dir, stored, digests)
        if found is None:
            if stored or any(key[0] == name for key in _bases):  # composed before, on another tree: key it by its reads
                cfg, choices, reads = _hydra_compose_reading(config_dir, groups)
            else:  # a base composed for the first time pays nothing for keeping it
                (cfg, choices), reads = hydra_compose(config_dir, groups), None
            # kept pickled, here and on disk: each call's copy is a load of it, a fifth of a deepcopy's time
            pickled = pickle.dumps(cfg, protocol=pickle.HIGHEST_PROTOCOL)
            found = (reads, _digest(config_dir, reads, digests), pickled, choices)
            base_store.store(name, found, stored)
        reads, digest, pickled, choices = found
        _bases[(name, reads, digest)] = kept = (pickled, choices)
        if len(_bases) > SIZE:
            _bases.popitem(last=False)
    base, choices = kept
    cfg = pickle.loads(base)
    if values:
        from hydra._internal.config_loader_impl import ConfigLoaderImpl

        ConfigLoaderImpl._apply_overrides_to_config(values, cfg)
    return cfg, dict(choices)


def compose_bases(config_dir: str, bases: list[list[str]], workers: int) -> int:
    """Compose the bases (each a list of group overrides) that no process has kept or stored, in up to
    `workers` processes of their own at once; each stores what it composed (model/base_store.py), where
    this process's compose then finds it. A fresh clone's first plan of the paper composes some 40 bases,
    0.3 to 0.5 s of Hydra each, on every core instead of one. A base that fails to compose is left to
    the caller's own compose, which raises as Hydra does. Returns how many processes were started."""
    if _has_link(config_dir):
        return 0  # a tree Hydra composes whole, every call
    missing = []
    digests: dict = {}
    for groups in dict.fromkeys(tuple(b) for b in bases):
        split = _split(config_dir, list(groups))
        if split is None or split[1]:
            continue  # not a base this module keeps (Hydra composes such a call whole, every time)
        if (
            _kept(config_dir, groups, digests) is None
            and _current(config_dir, base_store.versions(groups), digests) is None
        ):
            missing.append(list(groups))
    count = min(workers, len(missing))
    if count < 2:
        return 0  # one base, or one core: composed where it is asked for, as before
    import json
    import subprocess
    import sys

    shares = [missing[i::count] for i in range(count)]
    start = "from model.composition import compose_given; compose_given()"
    # run from the folder that holds this model package, so that each process imports this one
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    procs = [subprocess.Popen([sys.executable, "-c", start], stdin=subprocess.PIPE, cwd=here) for _ in shares]
    for proc, share in zip(procs, shares, strict=True):
        try:
            proc.stdin.write(json.dumps([config_dir, share, base_store.folder()]).encode())
            proc.stdin.close()
        except OSError:  # a process that could not start composing: this one composes its share
            pass
    for proc in procs:
        proc.wait()
    return count


def compose_given() -> None:
    """A process of compose_bases: composes each base of the ``[config_dir, bases, store folder]`` on its
    stdin into that folder; a base that raises is left to the process that asked, which raises as Hydra does."""
    import json
    import sys

    config_dir, bases, folder = json.loads(sys.stdin.read())
    base_store.GIVEN_FOLDER = folder
    for groups in bases:
        try:
            compose(config_dir, groups)
        except Exception:  # the asking process composes it again, and its error names it
            continue


def _current(config_dir: str, stored: list, digests: dict):
    """The stored version whose files have, in this tree, the bytes it was keyed by; or None."""
    return next((v for v in stored if v[1] == _digest(config_dir, v[0], digests)), None)


def _kept(config_dir: str, groups: tuple[str, ...], digests: dict):
    """The kept base of these group overrides whose files have the bytes they had, or None."""
    for key in reversed(_bases):
        if key[0] == groups and key[2] == _digest(config_dir, key[1], digests):
            _bases.move_to_end(key)
            return _bases[key]
    return None


def _digest(config_dir: str, reads: tuple[str, ...] | None, digests: dict) -> str:
    """The sha256 of the files a base read (None: of the whole tree), as they are now."""
    if reads not in digests:
        digests[reads] = tree_digest(config_dir) if reads is None else _files_digest(config_dir, reads)
    return digests[reads]


def _files_digest(config_dir: str, reads: tuple[str, ...]) -> str:
    digest = hashlib.sha256()
    for path in reads:
        try:
            with open(os.path.join(config_dir, path + ".yaml"), "rb") as fh:
                data = fh.read()
        except FileNotFoundError:
            data = None
        size = b"absent" if data is None else len(data).to_bytes(8, "little") + data
        digest.update(path.encode() + b"\0" + size)
    return digest.hexdigest()


def _hydra_compose_reading(config_dir: str, groups: list[str]):
    """Hydra's compose of the group overrides, its choices and the configs its defaults list read (their
    paths in the tree, without .yaml; None if one names an optional default)."""
    from hydra.core.global_hydra import GlobalHydra
    from hydra.types import RunMode

    try:
        cfg, choices = hydra_compose(config_dir, groups, keep=True)
        found = GlobalHydra.instance().config_loader().compute_defaults_list("config", list(groups), RunMode.RUN)
    finally:
        GlobalHydra.instance().clear()
    reads = tuple(sorted({"config", *(d.config_path for d in found.defaults if d.config_path)}))
    if any(_names_an_optional(os.path.join(config_dir, path + ".yaml")) for path in reads):
        return cfg, choices, None
    return cfg, choices, reads


def hydra_compose(config_dir: str, overrides: list[str], keep: bool = False) -> tuple[DictConfig, dict[str, Any]]:
    """One call of Hydra's compose, as ``python -m model`` composes: the config without Hydra's node, and
    the group choices. keep: leave Hydra initialized on `config_dir` (the caller clears it)."""
    from hydra import compose as _compose
    from hydra import initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    register()
    if GlobalHydra.instance().is_initialized():
        GlobalHydra.instance().clear()
    context = initialize_config_dir(config_dir=config_dir, version_base=None)
    try:
        cfg = _compose(config_name="config", overrides=list(overrides), return_hydra_config=True)
    finally:
        if not keep:
            context.__exit__(None, None, None)
    choices = dict(cfg.hydra.runtime.choices)
    with open_dict(cfg):
        del cfg["hydra"]
    return cfg, choices


def _split(config_dir: str, overrides: list[str]) -> tuple[list[str], list[Any]] | None:
    """The group overrides (as written) and the parsed overrides of values, as Hydra sorts them (its
    ``Overrides``: a group that exists and a value that is not a dict); None where Hydra must do it all."""
    from hydra.core.override_parser.overrides_parser import OverridesParser

    parsed = OverridesParser.create().parse_overrides(overrides=list(overrides))
    repository = _repository(config_dir)
    if repository is None:
        return None
    groups, values = [], []
    for override in parsed:
        if override.is_sweep_override() or override.is_hydra_override():
            return None
        if not isinstance(override.value(), dict) and repository.group_exists(override.key_or_group):
            groups.append(override.input_line)
        else:
            values.append(override)
    return groups, values


def _repository(config_dir: str):
    """Hydra's config repository for `config_dir`, as ``initialize_config_dir`` makes it; None if a plugin
    adds a source to the search path."""
    if config_dir not in _repositories:
        from hydra._internal.config_repository import ConfigRepository
        from hydra._internal.utils import create_config_search_path

        register()
        path = create_config_search_path(search_path_dir=config_dir)
        sources = [(e.provider, e.path) for e in path.get_path()]
        plain = sources == [("hydra", "pkg://hydra.conf"), ("main", config_dir), ("schema", "structured://")]
        _repositories[config_dir] = ConfigRepository(config_search_path=path) if plain else None
    return _repositories[config_dir]


def _names_an_optional(path: str) -> bool:
    """Whether a config file's defaults list has an ``optional`` entry (whose file may be absent)."""
    import yaml

    try:
        with open(path, "rb") as fh:
            doc = yaml.load(fh, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    except FileNotFoundError:
        return False
    defaults = doc.get("defaults") if isinstance(doc, dict) else None
    entries = defaults if isinstance(defaults, list) else []
    return any(
        "optional" in str(key).split() for entry in entries if isinstance(entry, dict) for key in entry
    ) or not isinstance(defaults, (list, type(None)))


def _has_link(config_dir: str) -> bool:
    return any(
        os.path.islink(os.path.join(folder, name))
        for folder, dirs, files in os.walk(config_dir)
        for name in dirs + files
    )


def tree_digest(config_dir: str) -> str | None:
    """The sha256 of a conf/ tree as Hydra can read it: every folder's path and every YAML file's path and
    bytes, relative to the tree (a copy of the tree has the same digest); None if a link is in the tree."""
    digest = hashlib.sha256()
    for folder, dirs, files in os.walk(config_dir):
        dirs.sort()
        relative = os.path.relpath(folder, config_dir)
        digest.update(b"d\0" + relative.encode() + b"\0")
        for name in sorted(files) + dirs:
            path = os.path.join(folder, name)
            if os.path.islink(path):
                return None
            if name.endswith(".yaml") and name in files:
                with open(path, "rb") as fh:
                    data = fh.read()
                digest.update(b"f\0" + name.encode() + b"\0" + len(data).to_bytes(8, "little") + data)
    return digest.hexdigest()
