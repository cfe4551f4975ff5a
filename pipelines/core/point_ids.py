"""The text of a point's id: a value as an id and a Hydra override write it, and an id read back.

Its own module, apart from the study files' reader and resolver (pipelines/studies/study.py): the figures and
the decisions label their points with it, and their code digests, their rerun triggers, should hold the text
they draw and not the planner (pipelines/core/provenance.py).
"""

from __future__ import annotations

from typing import Any

BASE_POINT = "base"  # the id of the one point of a study without axes


def format_value(value: Any) -> str:
    """The text of a value in a point id and in a Hydra override; round-trips through Hydra's parser."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, float):
        return repr(value)  # 6.0 stays "6.0", so it parses back as a float
    return str(value)


def id_texts(point_id: str) -> dict[str, str]:
    """The inverse of a point id: each axis key's value as the id writes it, the study file's text
    (``vehicle.mass_kg=240`` gives 240 where the config that ran holds 240.0)."""
    if point_id == BASE_POINT:
        return {}
    return dict(part.partition("=")[::2] for part in point_id.split(","))
