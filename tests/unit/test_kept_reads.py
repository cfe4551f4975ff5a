"""A conf/ file's parse and check are kept per process by its text (model/schema.py): the same text is checked once,
an edited file is read afresh, an error is raised every time, and no caller can change what the next one gets."""

import pathlib

import pytest
from omegaconf import OmegaConf

from model import schema
from model.schema import ConfigError
from pipelines.schemas.settings import SweepSettings
from tests.helpers import ROOT

SWEEP = pathlib.Path(ROOT, "conf", "sweep.yaml")


@pytest.fixture
def sweep(tmp_path):
    """A copy of conf/sweep.yaml, read afresh by this test (the kept reads emptied)."""
    for kept in (schema._PARSED, schema._TYPED, schema._PASSED):
        kept.clear()
    path = tmp_path / "conf" / "sweep.yaml"
    path.parent.mkdir()
    path.write_text(SWEEP.read_text())
    return path


def test_the_same_text_is_checked_once(sweep, monkeypatch):
    merges = []
    merge = OmegaConf.merge
    monkeypatch.setattr(OmegaConf, "merge", lambda *a, **k: merges.append(1) or merge(*a, **k))
    first = schema.load_yaml(str(sweep), SweepSettings)
    again = schema.load_yaml(str(sweep), SweepSettings)
    assert again == first and len(merges) == 1


def test_an_edited_file_is_read_afresh(sweep):
    before = schema.load_yaml(str(sweep), SweepSettings)
    sweep.write_text(sweep.read_text().replace(f"max_points: {before.max_points}", "max_points: 7", 1))
    assert schema.load_yaml(str(sweep), SweepSettings).max_points == 7


def test_a_refused_file_is_refused_every_time(sweep):
    text = sweep.read_text()
    sweep.write_text(text.replace("\nmax_points:", "\nmax_points: -1 #", 1))
    for _ in range(2):
        with pytest.raises(ConfigError, match=r"conf/sweep.yaml: max_points=-1"):
            schema.load_yaml(str(sweep), SweepSettings)


def test_a_caller_changing_its_copy_leaves_the_next_ones_alone(sweep):
    first = schema.load_yaml(str(sweep), SweepSettings)
    expected = first.max_points
    first.max_points = 1
    first.jobs.batch_mem_mb = 1
    again = schema.load_yaml(str(sweep), SweepSettings)
    assert again.max_points == expected and again.jobs.batch_mem_mb != 1
    data = schema.read_yaml(str(sweep))
    data["max_points"] = "changed"
    assert schema.read_yaml(str(sweep))["max_points"] == expected


def test_a_partial_file_that_checked_is_checked_again_after_an_edit():
    from model.config import Config

    doc = {"vehicle": {"mass_kg": 270.0}}
    schema.check_partial(doc, Config, "conf/scenario/x.yaml")
    with pytest.raises(ConfigError, match=r"conf/scenario/x.yaml: vehicle.mass_kg=-1"):
        schema.check_partial({"vehicle": {"mass_kg": -1.0}}, Config, "conf/scenario/x.yaml")
