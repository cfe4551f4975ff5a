"""The plan of the last Snakemake call, kept for the next: a study is composed again only when its inputs changed.

Composing a study's points (Hydra, once per base, then every point checked)
is most of what a Snakemake call of this workflow costs, and the next call
would compose the same points from the same files. So the main process keeps
what it planned of each study (its batches, their digests and resources, each
point's config digest, the bases' configs, the summary's columns) in
``.cache/ebaja-plan/<study>.pickle`` under the working directory, with the
content digest of every file the plan was made from: the study file,
conf/sweep.yaml, every conf/ file its bases compose (:func:`composed_files`)
and the data files its points name. A later call reuses the plan while every
one of those files has the same bytes; otherwise it plans the study again.

The whole cache is keyed by the planning code (every source file of model/
and pipelines/ that pipelines/planning/plan.py imports), the packages that
compose and sample (Hydra, OmegaConf, SALib, SciPy, NumPy), Python's version
and the conf/ folder: a change to any of them plans every study again. A
file that is truncated, of another version or key, or whose payload does not
match the digest in its header is never unpickled: the study is planned
again and the file rewritten (whole, by a rename).
"""

from __future__ import annotations

import hashlib
import json
import os
import pickle
import platform
from typing import Any

FOLDER = os.path.join(".cache", "ebaja-plan")
MAGIC = b"ebaja-plan-cache"
VERSION = b"2"  # 2: a plan's per-point part in a file of its own (plan.CACHE_POINTS)
SUFFIX = ".pickle"
# The key of the one entry that is not keyed by the planning code: the list of that code's files.
SOURCES_KEY = b"planning-sources"
# What composes, samples and digests the points besides the project's own code.
PACKAGES = ("hydra-core", "omegaconf", "SALib", "scipy", "numpy")


def file_digest(path: str) -> str | None:
    """The sha256 of a file's bytes; None for a file that is not there (or cannot be read)."""
    try:
        with open(path, "rb") as fh:
            return hashlib.sha256(fh.read()).hexdigest()
    except OSError:
        return None


def read_record(path: str | None) -> dict[str, Any]:
    """A JSON record kept beside the plan cache (what a call found, for the next), or {} when there is none
    or it is damaged: the caller then reads everything the record would have spared it."""
    if path is None:
        return {}
    try:
        with open(path) as fh:
            record = json.load(fh)
    except (OSError, ValueError):
        return {}
    return record if isinstance(record, dict) else {}


def write_record(record: dict[str, Any], path: str) -> None:
    """Write a record for read_record (whole, by a rename); one that cannot be written costs the next call only
    the reads it would have spared."""
    from model.io import write_text

    try:
        os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
        write_text(json.dumps(record, sort_keys=True), path)
    except OSError:
        pass


def code_key(conf_dir: str, root: str | None = None, sources: list[str] | None = None) -> str:
    """What every cached plan depends on beside its own files: the planning code (of the checkout `root`, by
    default this one; `sources`, if known: what plan.py imports), the packages, conf/'s place."""
    from importlib import metadata

    from pipelines.core.checkout import ROOT
    from pipelines.core.provenance import imported_sources, source_digest

    root = root or ROOT
    sources = sources or imported_sources(os.path.join(root, "pipelines", "planning", "plan.py"), root)
    versions = []
    for name in PACKAGES:
        try:
            versions.append(f"{name}={metadata.version(name)}")
        except metadata.PackageNotFoundError:
            versions.append(f"{name}=none")
    text = "\n".join([source_digest(sources, root), *versions, platform.python_version(), os.path.abspath(conf_dir)])
    return hashlib.sha256(text.encode()).hexdigest()


def _load_yaml(path: str) -> Any:
    import yaml

    with open(path, "rb") as fh:
        return yaml.load(fh, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


def composed_files(conf_dir: str, overrides: tuple[str, ...]) -> list[str] | None:
    """Every file of `conf_dir` that composing conf/config.yaml with these group overrides can read, sorted.

    Read from the defaults lists (config.yaml's, then each file's it reaches): a group's option named anywhere
    (a default, an override of a scenario, one of `overrides`) and every config a defaults list includes
    (``common/pmsm_8p4kw@_here_``). A group named with two options gives both files, so this is a superset of
    what Hydra reads (tests/unit/test_plan_cache.py checks it against Hydra's own defaults list). None for a
    defaults list of a form this does not read: the caller then depends on every file of conf/.
    """
    conf_dir = os.path.abspath(conf_dir)
    todo = [os.path.join(conf_dir, "config.yaml")]

    def option(group: str, value: Any) -> bool:
        for v in value if isinstance(value, list) else [value]:
            if v is None:
                continue
            if not isinstance(v, str):
                return False
            todo.append(os.path.join(conf_dir, group, f"{v}.yaml"))
        return True

    for text in overrides:
        key, _, value = text.partition("=")
        option(key.lstrip("+~").split("@")[0].replace(".", "/"), value)
    seen: set[str] = set()
    while todo:
        path = os.path.normpath(todo.pop())
        if path in seen:
            continue
        seen.add(path)
        if not os.path.isfile(path):
            continue  # a schema of the ConfigStore (code), or an option that does not exist (Hydra says so)
        try:
            doc = _load_yaml(path)
        except Exception:
            return None
        defaults = doc.get("defaults") if isinstance(doc, dict) else None
        folder = os.path.dirname(os.path.relpath(path, conf_dir))
        for entry in defaults if isinstance(defaults, list) else ([] if defaults is None else None):
            if isinstance(entry, str):
                if entry != "_self_":
                    name = entry.split("@")[0].strip()
                    target = name[1:] if name.startswith("/") else os.path.join(folder, name)
                    todo.append(os.path.join(conf_dir, f"{target}.yaml"))
                continue
            if not isinstance(entry, dict) or len(entry) != 1:
                return None
            ((key, value),) = entry.items()
            key = str(key).split("@")[0].strip()
            for word in ("override ", "optional "):
                key = key[len(word) :].strip() if key.startswith(word) else key
            group = key[1:] if key.startswith("/") else os.path.join(folder, key)
            if not option(group, value):
                return None
    return sorted(p for p in seen if os.path.isfile(p))


def conf_files(conf_dir: str) -> list[str]:
    """Every file of a conf/ tree (what a plan depends on when its bases' files cannot be told)."""
    return sorted(os.path.join(d, f) for d, _, files in os.walk(os.path.abspath(conf_dir)) for f in files)


class PlanCache:
    """The cached plans of one conf/ tree and planning code, a file per study under `folder`.

    ``get(study)`` is the plan saved by ``put`` while each file it was made from has the bytes it had then, else
    None; ``why[study, kind]`` says why a file found was not used (damaged, another key, a changed input).
    ``memo`` keeps the other steps of a parse the same way: a study file read (kind ``study``), conf/'s
    settings and scenarios checked, the rules' code digests. A job's own Snakemake reads the cache the main
    process wrote before any job started (``read_only``): a job parses the workflow in a fraction of a second
    instead of reading conf/ and digesting the code again."""

    def __init__(self, conf_dir: str, folder: str = FOLDER, key: str | None = None, read_only: bool = False):
        self.conf_dir, self.folder, self.read_only = os.path.abspath(conf_dir), folder, read_only
        self._digests: dict[str, str | None] = {}
        self.why: dict[tuple[str, str], str] = {}
        self.key = (key or self._code_key()).encode()

    def _code_key(self) -> str:
        """code_key, with the list of the planning code's sources (a parse of each) kept like a code digest."""
        from pipelines.core.checkout import ROOT
        from pipelines.core.provenance import PROJECT_PACKAGES, imported_sources

        self.key = SOURCES_KEY
        found = self.get("planning", "sources")
        if found is not None:
            return code_key(self.conf_dir, sources=found["value"])
        sources = imported_sources(os.path.join(ROOT, "pipelines", "planning", "plan.py"))
        trees = [os.path.join(ROOT, p) + os.sep for p in PROJECT_PACKAGES]
        self.put("planning", {"value": sources}, [*sources, *trees], "sources")
        return code_key(self.conf_dir, sources=sources)

    def path(self, study: str, kind: str = "plan") -> str:
        return os.path.join(self.folder, kind, study + SUFFIX)

    def digest(self, path: str) -> str | None:
        """A file's content digest, read once per call however many plans name it; of a folder (a path ending
        in a separator): the names of every file and folder under it."""
        if path not in self._digests:
            if path.endswith(os.sep):
                names = sorted(
                    os.path.relpath(os.path.join(d, n), path)
                    for d, ds, fs in os.walk(path)
                    for n in ds + fs
                    if "__pycache__" not in d and n != "__pycache__"
                )
                self._digests[path] = hashlib.sha256("\0".join(names).encode()).hexdigest()
            else:
                self._digests[path] = file_digest(path)
        return self._digests[path]

    def memo(self, kind: str, name: str, deps: list[str], compute: Any) -> Any:
        """compute(), or its value kept from a call when `deps` had the bytes they have now (an error is not kept)."""
        found = self.get(name, kind)
        if found is not None:
            return found["value"]
        value = compute()
        self.put(name, {"value": value}, deps, kind)
        return value

    def code_digest(self, script: str) -> str:
        """provenance.code_digest of a rule's script, kept while the sources it reads and the packages' file
        names (a module added) are unchanged."""
        from pipelines.core.checkout import ROOT
        from pipelines.core.provenance import PROJECT_PACKAGES, code_digest, imported_sources

        name = os.path.splitext(os.path.basename(script))[0]
        found = self.get(name, "code")
        if found is not None:
            return found["value"]
        digest = code_digest(script)
        trees = [os.path.join(ROOT, p) + os.sep for p in PROJECT_PACKAGES]
        self.put(name, {"value": digest}, [*imported_sources(script), *trees], "code")
        return digest

    def get(self, study: str, kind: str = "plan") -> dict[str, Any] | None:
        study_kind = (study, kind)
        try:
            with open(self.path(study, kind), "rb") as fh:
                data = fh.read()
        except OSError:
            return None
        parts = data.split(b"\n", 4)
        if len(parts) != 5 or parts[0] != MAGIC or parts[1] != VERSION:
            self.why[study_kind] = "damaged or of another version"
            return None
        _, _, key, digest, payload = parts
        if key != self.key:
            self.why[study_kind] = "planned by other code or for another conf/"
            return None
        if hashlib.sha256(payload).hexdigest().encode() != digest:
            self.why[study_kind] = "damaged (its payload does not match its digest)"
            return None
        try:
            entry = pickle.loads(payload)
        except Exception:
            self.why[study_kind] = "damaged (unreadable)"
            return None
        if not isinstance(entry, dict) or entry.get("study") != study or not isinstance(entry.get("deps"), dict):
            self.why[study_kind] = "damaged (not a plan of this study)"
            return None
        changed = [p for p, d in entry["deps"].items() if self.digest(p) != d]
        if changed:
            self.why[study_kind] = f"{os.path.relpath(changed[0])} changed"
            return None
        return entry["plan"]

    def put(self, study: str, plan: dict[str, Any], deps: list[str], kind: str = "plan") -> None:
        """Keep a study's plan with the digests of the files it was made from (written whole, by a rename); a
        read-only cache (a job's: the main process wrote what it reads) keeps nothing."""
        from model.io import atomic_path

        if self.read_only:
            return
        entry = {"study": study, "deps": {p: self.digest(p) for p in sorted(set(deps))}, "plan": plan}
        payload = pickle.dumps(entry, protocol=pickle.HIGHEST_PROTOCOL)
        header = b"\n".join([MAGIC, VERSION, self.key, hashlib.sha256(payload).hexdigest().encode()])
        try:
            with atomic_path(self.path(study, kind)) as tmp, open(tmp, "wb") as fh:
                fh.write(header + b"\n" + payload)
        except OSError:
            pass  # a cache that cannot be written only costs the next call the composing
