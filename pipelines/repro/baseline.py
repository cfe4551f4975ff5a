"""Which studies the committed baseline covers: conf/repro.yaml's ``baseline_studies``, read and written.

Its own module, apart from the check (pipelines/repro/check.py) that compares a rebuild with the baseline:
the workflow reads the list on every call to sort the report's sections, and that should not import the
check's pandas.
"""

from __future__ import annotations

import os
import re

from model.io import write_text
from model.schema import load_yaml
from pipelines.core.names import NAME as STUDY_NAME
from pipelines.schemas.settings import ReproSettings

__all__ = ["checked_baseline_studies", "read_baseline_studies", "write_baseline_studies"]


def read_baseline_studies(conf_dir: str) -> list[str] | None:
    """The studies the baseline covers (conf/repro.yaml, baseline_studies); None if the key is absent (all)."""
    path = os.path.join(conf_dir, "repro.yaml")
    value = load_yaml(path, ReproSettings, shown=path).baseline_studies if os.path.exists(path) else None
    return checked_baseline_studies(value, path)


def checked_baseline_studies(value: object, path: str) -> list[str] | None:
    """conf/repro.yaml's baseline_studies as read (`value`), checked: a list of study names, or None (all)."""
    if value is None:
        return None
    if not isinstance(value, list) or not all(isinstance(s, str) and STUDY_NAME.fullmatch(s) for s in value):
        raise ValueError(
            f"{path}: baseline_studies={value!r}: expected a list of study names (files of conf/study/ without .yaml)"
        )
    return list(value)


def write_baseline_studies(conf_dir: str, studies: list[str]) -> None:
    """Set conf/repro.yaml's baseline_studies, keeping every other line (and comment) of the file."""
    path = os.path.join(conf_dir, "repro.yaml")
    with open(path) as fh:
        lines = fh.read().splitlines()
    new = f"baseline_studies: [{', '.join(studies)}]"
    for i, line in enumerate(lines):
        if re.match(r"baseline_studies\s*:", line):
            end = i + 1
            while end < len(lines) and re.match(r"\s+-\s", lines[end]):  # a block list under the key
                end += 1
            comment = re.search(r"\s+#.*$", line)
            lines[i:end] = [new + (comment.group(0) if comment else "")]
            break
    else:
        lines.append(new)
    write_text("\n".join(lines) + "\n", path)
