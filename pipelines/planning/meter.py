"""The planner's progress on a large study: a line on stderr every few seconds while it checks the points.

A 10^5-point study's points take the main process several seconds to check before Snakemake shows its DAG;
a study that takes less than the first interval says nothing. (A batch job's progress is
pipelines/core/progress.py: the planner's code stays out of the jobs' code digest.)
"""

from __future__ import annotations

import sys
import time

from pipelines.core.progress import duration


class Meter:
    """A line every every_s while a count rises, the first once first_s has passed, and a closing one
    with the time taken if it said anything."""

    def __init__(self, label: str, total: int, every_s: float = 2.0, first_s: float = 2.0, clock=time.perf_counter):
        self.label, self.total, self.every_s, self.clock = label, total, every_s, clock
        self.start = clock()
        self.next = self.start + first_s
        self.spoke = False

    def _say(self, line: str) -> None:
        print(f"{self.label}: {line}", file=sys.stderr, flush=True)

    def step(self, done: int) -> None:
        now = self.clock()
        if now < self.next:
            return
        self.next = now + self.every_s
        self.spoke = True
        rate = done / (now - self.start)
        eta = duration((self.total - done) / rate) if rate > 0 else "?"
        self._say(f"{done}/{self.total}, {rate:.0f}/s, ETA {eta}")

    def end(self) -> None:
        if self.spoke:
            self._say(f"{self.total}/{self.total} in {self.clock() - self.start:.1f} s")
