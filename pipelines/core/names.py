"""The names of studies and decisions: what they may be, and which are taken by folders of another kind.

A study's (or a decision's) name names its folder ``results/<name>/`` and its files of ``report/``.
``results/`` also holds folders that are no study's: every ``python -m model`` run, every job's log,
the validations. A study of such a name would mix its outputs with theirs, and ``python -m
pipelines.clean <name>`` would delete them, so those names are refused for a study, a decision and
``clean`` alike. Leaf module: imports nothing of the project.
"""

import re

NAME = re.compile(r"[A-Za-z0-9_-]+")  # the Snakefile's wildcard constraint on {study}

# Folders of results/ that are not a study's, each with what it holds.
RESERVED = {
    "runs": "every `python -m model` run (results/runs/<date>_<time>/)",
    "logs": "every job's log (results/logs/<rule>/)",
    "validation": "the validations against measured tests (results/validation/<name>/)",
    "batches": "a study's batch tables (results/<study>/batches/)",
    "examples": "the figures of docs/examples/first_look.py (results/examples/)",
}


def name_problem(name: str, kind: str = "study") -> str | None:
    """Why `name` cannot name a study or a decision (`kind`), or None."""
    if not NAME.fullmatch(name):
        return f"the {kind} name {name!r} must be letters, digits, '_' or '-'"
    if name in RESERVED:
        return f"the {kind} name {name!r} is taken: results/{name}/ holds {RESERVED[name]}; expected another name"
    return None
