"""The plan handed from the main Snakemake process to its jobs' processes, a file per study.

A job that runs elsewhere (a cluster node) starts a Snakemake of its own, which parses the workflow again
and asks its job's params: composing the job's study anew, every point of it, in every job. So the main
process writes what it planned of each study (pipelines/planning/plan.py: its batches and their digests) to
``.snakemake/ebaja-plan/<study>.<key>.json``, ``key`` a digest of every file of conf/ and of the batch
code, and a job's process reads it instead. A job whose conf/ no longer gives the same key finds no file:
it plans the study itself.

The file also holds every point's config as the planner validated it (its base's fields, flattened, and the
values the point sets on it), so a batch job runs those (:meth:`Handoff.configs`, model.configure.from_plan)
instead of composing and validating its points again.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
from collections.abc import Callable
from typing import Any


def conf_digest(conf_dir: str) -> str:
    """A digest of every file of a conf/ tree, names and bytes (its study files, groups, scenarios, data)."""
    h = hashlib.sha256()
    for root, dirs, files in os.walk(conf_dir):
        dirs.sort()
        for name in sorted(files):
            path = os.path.join(root, name)
            h.update(os.path.relpath(path, conf_dir).encode() + b"\0")
            with open(path, "rb") as fh:
                h.update(hashlib.sha256(fh.read()).digest())
    return h.hexdigest()


class Handoff:
    """The plan files of one conf/ tree and code: written by the main Snakemake process, read by the jobs'.

    ``write``: the main process (it plans); otherwise a job's process, which reads. A plan file that is
    missing, unreadable or of another study is as if absent: the reader plans the study itself.
    """

    FOLDER = os.path.join(".snakemake", "ebaja-plan")

    def __init__(self, conf_dir: str, code: str | None, write: bool, folder: str = FOLDER):
        self.folder, self.write = folder, write
        self.key = hashlib.sha256(f"{conf_digest(conf_dir)} {code}".encode()).hexdigest()[:20]

    def path(self, study: str) -> str:
        return os.path.join(self.folder, f"{study}.{self.key}.json")

    def read(self, study: str) -> dict[str, Any] | None:
        if self.write:
            return None
        try:
            with open(self.path(study)) as fh:
                doc = json.load(fh)
        except (OSError, ValueError):
            return None
        if (
            not isinstance(doc, dict)
            or doc.get("study") != study
            or doc.get("key") != self.key
            or "resources" not in doc
            or "point_cost_s" not in doc
            or not isinstance(doc.get("configs"), dict)
        ):
            return None
        return doc

    def configs(self, study: str, batch: str, points: list[str], digest: str) -> dict[str, Any] | None:
        """What the plan file hands a batch job: ``points`` (id -> its config's base and values, as
        model.configure.from_plan takes them), ``point_digests``, ``bases`` (flattened) and ``batches`` (the
        study's, id -> point ids); None unless the file plans this batch with these points and this digest."""
        doc = self.read(study)
        if doc is None or doc["digests"].get(batch) != digest or doc["batches"].get(batch) != list(points):
            return None
        configs = doc["configs"]
        if not all(p in configs.get("points", {}) and p in configs.get("point_digests", {}) for p in points):
            return None
        return {**configs, "batches": doc["batches"]}

    def save(
        self,
        study: str,
        groups: dict[str, tuple[str, ...]],
        digests: dict[str, str],
        resources: dict[str, dict[str, int]],
        point_cost_s: float,
        configs: Callable[[], dict[str, Any]] | None = None,
        reused: bool = False,
    ) -> None:
        """Write the study's plan (main process only), and drop its plan files of other keys. configs: its
        points' (``points``, ``point_digests``) and their bases' (``bases``), for the batch jobs (configs), a
        function that gives them: read only if the file is written.
        reused: the plan is the plan cache's, made from the same conf/ and code as this key says, so a plan
        file of this key already holds it and is not written again (some 40 MB of JSON at 10^5 points; one
        damaged since is as if absent, and its jobs plan the study themselves)."""
        from model.io import write_text

        if not self.write or (reused and os.path.exists(self.path(study))):
            return
        doc = {"study": study, "key": self.key, "batches": {b: list(ids) for b, ids in groups.items()}}
        handed = configs() if configs is not None else {}
        doc.update(digests=digests, resources=resources, point_cost_s=point_cost_s, configs=handed)
        # compact: a 10,000-point study's configs; NaN and inf kept (a job's Python reads them back)
        write_text(json.dumps(doc, separators=(",", ":")), self.path(study))
        prefix = f"{study}."
        for name in os.listdir(self.folder):
            if name.startswith(prefix) and name.endswith(".json") and name != os.path.basename(self.path(study)):
                with contextlib.suppress(OSError):  # another run's, already gone
                    os.remove(os.path.join(self.folder, name))
