"""A rule's long params handed to its job through a file, and its param the file's name.

Snakemake prints a changed param's old and new values in the job's ``reason:`` line: the report's
studies with every axis value (768 sampled ones among them) made one line of 74,000 characters. So
such a param is written, as JSON, to ``.snakemake/ebaja-params/<name>.<digest>.json`` by the main
Snakemake process when it parses the workflow, and the rule's param is that path: its digest of the
values changes when they do (so the job still reruns for a changed value), and the line names the file.
The job reads the values back (:func:`read`); the folder is the working directory's, as the plan's handoff
(pipelines/planning/plan.py), so that a cluster job finds it on the shared file system.
"""

import contextlib
import hashlib
import json
import os
from typing import Any

FOLDER = os.path.join(".snakemake", "ebaja-params")


def hand_over(name: str, value: Any, write: bool = True, folder: str = FOLDER) -> str:
    """The file holding `value` (JSON data) for the jobs, written when `write` (the main process) and absent;
    the files of `name` with other values are removed then."""
    text = json.dumps(value, allow_nan=False)
    path = os.path.join(folder, f"{name}.{hashlib.sha256(text.encode()).hexdigest()[:16]}.json")
    if write and not os.path.isfile(path):
        from model.io import write_text

        write_text(text, path)
        for other in os.listdir(folder):
            if other.startswith(f"{name}.") and other.endswith(".json") and other != os.path.basename(path):
                with contextlib.suppress(OSError):  # another call's, already gone
                    os.remove(os.path.join(folder, other))
    return path


def read(path: str) -> Any:
    """The values handed over in `path` (a job's side of :func:`hand_over`)."""
    with open(path) as fh:
        return json.load(fh)
