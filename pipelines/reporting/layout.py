"""How a study's figure is laid out, from its axes and their values alone: what its caption says before
any data exist (the Snakefile writes the captions while it plans, without drawing anything)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True)
class StudyLayout:
    """How a study's figure is laid out, from its axes and their values alone (no data needed).

    kind: "ratio" (no axes: each published number as ours / paper), "heatmap" (a product of
    exactly two numeric axes of 3 or more values: one heat map per quantity, x and y the two
    axes) or "lines" (a panel per quantity against `x`, a line per combination of `groups`).
    x is the axis with the most values (the first of them on a tie); an axis of one value is
    never x, nor a group: it is named in the title (`fixed`).
    """

    kind: str
    x: str | None = None
    y: str | None = None
    groups: tuple[str, ...] = ()
    fixed: tuple[str, ...] = ()

    def caption(self, description: str) -> str:
        """What the figure shows, for the report's captions."""
        fixed = f" ({', '.join(f'`{a}`' for a in self.fixed)} at one value throughout)" if self.fixed else ""
        if self.kind == "ratio":
            return f"{description}: each published number of this run as ours / paper (1 = the paper's value)."
        if self.kind == "heatmap":
            return (
                f"{description}: a heat map per headline quantity over `{self.x}` (x) and `{self.y}` (y), "
                f"each cell one point, its colour bar in the quantity's units{fixed}."
            )
        against = f"against `{self.x}`" if self.x else "at its one point"
        lines = f", a line per value of {', '.join(f'`{g}`' for g in self.groups)}" if self.groups else ""
        return (
            f"{description}: headline quantities {against}{lines}{fixed}; crosses mark the paper's values, "
            "triangles at a panel's edge a paper value beyond its range (the value written beside it)."
        )


def numeric_values(values: list[Any]) -> bool:
    return all(
        isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, (bool, np.bool_)) for v in values
    )


def study_layout(values: dict[str, list[Any]], mode: str = "product") -> StudyLayout:
    """The layout of a study's figure; values: axis -> its distinct values, in the study's order."""
    if not values:
        return StudyLayout("ratio")
    varying = sorted((a for a in values if len(values[a]) > 1), key=lambda a: -len(values[a]))  # stable
    fixed = tuple(a for a in values if len(values[a]) <= 1)
    if not varying:
        return StudyLayout("lines", fixed=fixed)
    x = varying[0]
    grid = mode == "product" and len(varying) == 2
    if grid and all(len(values[a]) >= 3 and numeric_values(values[a]) for a in varying):
        return StudyLayout("heatmap", x=x, y=varying[1], fixed=fixed)
    # zip: the other axes move with x, so each is one line already
    return StudyLayout("lines", x=x, groups=tuple(varying[1:]) if mode == "product" else (), fixed=fixed)
