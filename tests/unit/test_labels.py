"""Point labels that do not collide (pipelines/reporting/labels.py)."""

import itertools

import numpy as np

from pipelines.reporting.labels import Box, place_labels

FRAME = Box(0.0, 0.0, 400.0, 300.0)


def _crowd(n: int = 12) -> tuple[list[tuple[float, float]], list[tuple[float, float]]]:
    """n points a few pixels apart along a diagonal, each with a 20 x 9 px label: the decision's corner."""
    anchors = [(200.0 + 3.0 * k, 150.0 + 2.0 * k) for k in range(n)]
    return anchors, [(20.0, 9.0)] * n


def test_labels_of_crowded_points_do_not_overlap_each_other():
    anchors, sizes = _crowd()
    boxes = [b for b in place_labels(anchors, sizes, anchors, FRAME) if b is not None]
    assert len(boxes) == len(anchors)
    assert not any(a.overlaps(b) for a, b in itertools.combinations(boxes, 2))


def test_a_label_covers_no_drawn_marker():
    anchors, sizes = _crowd()
    radius = 4.0
    markers = [Box(x - radius, y - radius, x + radius, y + radius) for x, y in anchors]
    for box in place_labels(anchors, sizes, anchors, FRAME, marker_radius=radius):
        assert not any(box.overlaps(m) for m in markers)


def test_a_label_stays_inside_its_panel_at_the_panels_edge():
    (box,) = place_labels([(399.0, 299.0)], [(20.0, 9.0)], [(399.0, 299.0)], FRAME)
    assert box.inside(FRAME)


def test_a_label_with_no_free_place_is_left_out_unless_it_is_required():
    small = Box(0.0, 0.0, 40.0, 40.0)
    wide = [(50.0, 10.0)]  # wider than the panel: no place inside it
    assert place_labels([(20.0, 20.0)], wide, [], small, required=[False]) == [None]
    assert place_labels([(20.0, 20.0)], wide, [], small, required=[True])[0] is not None


def test_a_label_is_put_beside_its_point_where_there_is_room():
    (box,) = place_labels([(100.0, 100.0)], [(20.0, 9.0)], [(100.0, 100.0)], FRAME, gap=4.0)
    centre = np.array([(box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2])
    assert np.hypot(*(centre - (100.0, 100.0))) <= 20.0 / 2 + 4.0 + 1e-9


def test_the_same_points_give_the_same_places():
    anchors, sizes = _crowd()
    assert place_labels(anchors, sizes, anchors, FRAME) == place_labels(anchors, sizes, anchors, FRAME)
