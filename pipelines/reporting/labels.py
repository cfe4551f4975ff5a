"""Point labels that do not collide: each label put beside its point where it overlaps no other label,
no drawn marker and stays inside its panel (a greedy search over offsets, nearest first).

Pure geometry in display pixels, so it is tested without a figure; :func:`annotate_points` measures the
texts with the figure's renderer and writes them. Deterministic: the same points give the same places.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

# Where a label's box goes relative to its point, in steps of (its width, its height) from the point's edge:
# beside first (right, left, above, below and the four corners), then the same a ring farther out, and so on.
_DIRECTIONS = ((1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (-1, 1), (1, -1), (-1, -1))
LEADER_GAP = 4.0  # pixels between a label and its point, and between rings
RINGS = 10  # the farthest a label goes: 10 gaps; beyond the first ring a leader line ties it to its point


@dataclass(frozen=True)
class Box:
    x0: float
    y0: float
    x1: float
    y1: float

    def overlaps(self, other: Box) -> bool:
        return self.x0 < other.x1 and other.x0 < self.x1 and self.y0 < other.y1 and other.y0 < self.y1

    def inside(self, frame: Box) -> bool:
        return self.x0 >= frame.x0 and self.x1 <= frame.x1 and self.y0 >= frame.y0 and self.y1 <= frame.y1


def _candidate(x: float, y: float, w: float, h: float, d: tuple[int, int], ring: int, gap: float) -> Box:
    """The box of a w x h label in direction d from a point at (x, y), `ring` gaps away (its centre)."""
    reach = gap * ring
    cx = x + d[0] * (w / 2 + reach)
    cy = y + d[1] * (h / 2 + reach)
    return Box(cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)


def place_labels(
    anchors: Sequence[tuple[float, float]],
    sizes: Sequence[tuple[float, float]],
    markers: Sequence[tuple[float, float]],
    frame: Box,
    marker_radius: float = 4.0,
    gap: float = 4.0,
    required: Sequence[bool] | None = None,
    obstacles: Sequence[Box] = (),
) -> list[Box | None]:
    """A box per label (in the order given, which is the priority), or None where a label has no free place.

    anchors: each label's point; sizes: each label's (width, height); markers: every drawn point, (x, y) or
    (x, y, its radius) (a square of that radius, else `marker_radius`, around each is kept clear); frame: the
    panel; obstacles: other boxes to keep clear (a note's). A label marked `required` is never dropped: with no
    free place it goes where it overlaps fewest others.
    """
    required = list(required) if required is not None else [True] * len(anchors)
    blocked = []
    for m in markers:
        mx, my, r = (*m, marker_radius) if len(m) == 2 else m
        blocked.append(Box(mx - r, my - r, mx + r, my + r))
    blocked += list(obstacles)
    placed: list[Box] = []
    out: list[Box | None] = []
    for (x, y), (w, h), must in zip(anchors, sizes, required, strict=True):
        candidates = [_candidate(x, y, w, h, d, ring, gap) for ring in range(1, RINGS + 1) for d in _DIRECTIONS]
        inside = [c for c in candidates if c.inside(frame)]
        free = next((c for c in inside if not any(c.overlaps(b) for b in (*placed, *blocked))), None)
        if free is None and must:
            free = min(inside or candidates, key=lambda c: sum(c.overlaps(b) for b in (*placed, *blocked)))
        if free is not None:
            placed.append(free)
        out.append(free)
    return out


def annotate_points(ax, xs, ys, texts, required, colors, fontsize: float, markers, avoid=()) -> int:
    """Write each text beside its point (data coordinates) where place_labels puts it; the number left out.

    markers: (x, y, size in points) of every drawn marker, in data coordinates; avoid: other artists of the
    panel (a note in its corner) the labels keep clear of. Call after the panel's limits are set and the
    figure laid out (``fig.canvas.draw()``): the search runs in display pixels. The labels take no part in
    the layout, so writing them moves no panel.
    """
    from matplotlib.font_manager import FontProperties

    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    to_px = ax.transData.transform
    prop = FontProperties(size=fontsize)
    anchors = [tuple(p) for p in to_px(np.column_stack([xs, ys]))] if len(xs) else []
    sizes = []
    for t in texts:
        w, h, _ = renderer.get_text_width_height_descent(t, prop, ismath=False)
        sizes.append((w + 2.0, h + 2.0))
    px_per_pt = fig.dpi / 72.0
    markers = np.asarray(markers, dtype=float).reshape(-1, 3)
    marks = [(*to_px(m[:2]), m[2] * px_per_pt / 2) for m in markers]
    notes = [Box(e.x0, e.y0, e.x1, e.y1) for e in (a.get_window_extent(renderer) for a in avoid)]
    bb = ax.get_window_extent(renderer)
    frame = Box(bb.x0, bb.y0, bb.x1, bb.y1)
    left_out = 0
    boxes = place_labels(anchors, sizes, marks, frame, gap=LEADER_GAP, required=required, obstacles=notes)
    for (x, y), data_xy, box, text, color in zip(anchors, zip(xs, ys, strict=True), boxes, texts, colors, strict=True):
        if box is None:
            left_out += 1
            continue
        cx, cy = (box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2
        w, h = box.x1 - box.x0, box.y1 - box.y0
        far = abs(cx - x) > w / 2 + 1.5 * LEADER_GAP or abs(cy - y) > h / 2 + 1.5 * LEADER_GAP
        a = ax.annotate(
            text,
            data_xy,
            xytext=((cx - x) / px_per_pt, (cy - y) / px_per_pt),
            textcoords="offset points",
            ha="center",
            va="center",
            fontsize=fontsize,
            color=color,
            annotation_clip=True,
            arrowprops={"arrowstyle": "-", "lw": 0.4, "color": color, "shrinkA": 0, "shrinkB": 3} if far else None,
        )
        a.set_in_layout(False)
    return left_out


__all__ = ["Box", "annotate_points", "place_labels"]
