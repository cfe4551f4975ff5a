"""The plan handed from the main Snakemake process to its jobs' processes, a file per study.

A job that runs elsewhere (a cluster node) starts a Snakemake of its own, which parses the workflow again
and asks its job's params: composing the job's study anew, every point of it, in every job. So the main
process writes what it planned of each study (pipelines/planning/plan.py: its batches and their digests) to
``.snakemake/ebaja-plan/<study>.<key>.json``, ``key`` a digest of every file of conf/ and of the batch
code, and a job's process reads it instead. A job whose conf/ no longer gives the same key finds no file:
it plans the study itself.

Beside it, a file per batch (``<study>.<key>.batch-<batch>.json``) holds each of its points' config as the
planner validated it (the values the point sets on its base; the bases, flattened, are in the study's file),
so a batch job runs those (:meth:`Handoff.configs`, model.configure.from_plan) instead of composing and
validating its points again, and reads its own points only: at 10^5 points a study's configs are some 40 MB
of JSON, a batch's some 160 KB.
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

    def batch_path(self, study: str, batch: str) -> str:
        return os.path.join(self.folder, f"{study}.{self.key}.batch-{batch}.json")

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
        """What the plan files hand a batch job: ``points`` (id -> its config's base and values, as
        model.configure.from_plan takes them), ``point_digests``, ``bases`` (flattened) and ``batches`` (the
        study's, id -> point ids); None unless the study's file plans this batch with these points and this
        digest and the batch's file holds them."""
        doc = self.read(study)
        if doc is None or doc["digests"].get(batch) != digest or doc["batches"].get(batch) != list(points):
            return None
        try:
            with open(self.batch_path(study, batch)) as fh:
                part = json.load(fh)
        except (OSError, ValueError):
            return None
        owner = (part.get("study"), part.get("key"), part.get("batch")) if isinstance(part, dict) else None
        if owner != (study, self.key, batch):
            return None
        handed, digests = part.get("points"), part.get("point_digests")
        if (
            not isinstance(handed, dict)
            or not isinstance(digests, dict)
            or not all(p in handed and p in digests for p in points)
        ):
            return None
        return {
            "bases": doc["configs"].get("bases", {}),
            "points": handed,
            "point_digests": digests,
            "batches": doc["batches"],
        }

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
        """Write the study's plan and its batches' files (main process only), and drop its plan files of
        other keys. configs: its points' (``points``, ``point_digests``) and their bases' (``bases``), for the
        batch jobs (configs), a function that gives them: read only if the files are written.
        reused: the plan is the plan cache's, made from the same conf/ and code as this key says, so plan
        files of this key already hold it and are not written again (some 40 MB of JSON at 10^5 points; one
        damaged or gone since is as if absent, and its jobs plan the study themselves)."""
        from model.io import write_text

        if not self.write or (reused and os.path.exists(self.path(study))):
            return
        handed = configs() if configs is not None else {}
        points, point_digests = handed.get("points", {}), handed.get("point_digests", {})
        # compact; NaN and inf kept (a job's Python reads them back). The batches' files first: a study's
        # file is only ever beside the batch files it names.
        for batch, ids in groups.items():
            part = {
                "study": study,
                "key": self.key,
                "batch": batch,
                "points": {p: points[p] for p in ids if p in points},
                "point_digests": {p: point_digests[p] for p in ids if p in point_digests},
            }
            write_text(json.dumps(part, separators=(",", ":")), self.batch_path(study, batch))
        doc = {"study": study, "key": self.key, "batches": {b: list(ids) for b, ids in groups.items()}}
        doc.update(
            digests=digests, resources=resources, point_cost_s=point_cost_s, configs={"bases": handed.get("bases", {})}
        )
        write_text(json.dumps(doc, separators=(",", ":")), self.path(study))
        ours = f"{study}.{self.key}."
        for name in os.listdir(self.folder):
            if name.startswith(f"{study}.") and name.endswith(".json") and not name.startswith(ours):
                with contextlib.suppress(OSError):  # another run's, already gone
                    os.remove(os.path.join(self.folder, name))
