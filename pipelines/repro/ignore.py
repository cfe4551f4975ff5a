"""Git ignore rules for the report files of studies outside the baseline, so a user's own are not committed
by accident: every study's, sensitivity's and decision's files under report/ are ignored, and those of the
studies and decisions the baseline covers (conf/repro.yaml, baseline_studies) are taken back in.

The rules are a block of the project's .gitignore between two marker lines, written from
baseline_studies by ``python -m pipelines.repro accept --add/--remove``; a test keeps the committed
block in step with conf/repro.yaml (tests/unit/test_repro.py).
"""

from __future__ import annotations

import os

from model.io import write_text

BEGIN = "# >>> report files of the studies outside the baseline: a user's own (pipelines/repro/ignore.py)"
END = "# <<< report files of the studies outside the baseline"
# What a study or decision writes under report/: study_<name>.*, sensitivity_<name>.*, decision_<name>.*
PREFIXES = ("study", "sensitivity", "decision")


def rules(studies: list[str] | None, report: str = "report") -> list[str]:
    """The block's lines for a baseline of these studies and decisions; None (every study in it): none ignored."""
    if studies is None:
        return [BEGIN, "# every study is in the baseline (conf/repro.yaml has no baseline_studies)", END]
    return [
        BEGIN,
        *(f"/{report}/**/{p}_*" for p in PREFIXES),
        # a study name has no dot (pipelines/studies/study.py), so <name>.* is its files and no other study's
        *(f"!/{report}/**/{p}_{s}.*" for s in studies for p in PREFIXES),
        END,
    ]


def replaced(text: str, block: list[str]) -> str:
    """The text of a .gitignore with its block (between BEGIN and END) replaced, or the block appended."""
    lines = text.splitlines()
    if BEGIN in lines and END in lines[lines.index(BEGIN) :]:
        start = lines.index(BEGIN)
        end = lines.index(END, start)
        lines[start : end + 1] = block
    else:
        lines += block
    return "\n".join(lines) + "\n"


def write(path: str, studies: list[str] | None, report: str = "report") -> None:
    """Rewrite the block of the .gitignore at `path` (created if absent), keeping every other line."""
    text = ""
    if os.path.exists(path):
        with open(path) as fh:
            text = fh.read()
    write_text(replaced(text, rules(studies, report)), path)


__all__ = ["BEGIN", "END", "PREFIXES", "replaced", "rules", "write"]
