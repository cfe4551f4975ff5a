"""The check for damaged outputs at the start of each call reads only what changed since a call found it whole."""

import json
import os

import pandas as pd
import pytest

from model.io import write_parquet
from pipelines.planning import plan


@pytest.fixture
def outputs(tmp_path):
    paths = []
    for name in ("a", "b"):
        path = tmp_path / f"{name}.parquet"
        write_parquet(pd.DataFrame({"x": [1.0, 2.0]}), str(path))
        paths.append(str(path))
    return paths


@pytest.fixture
def reads(monkeypatch):
    read = []
    damage = plan.damage

    def counted(path):
        read.append(path)
        return damage(path)

    monkeypatch.setattr(plan, "damage", counted)
    return read


def test_an_output_unchanged_since_a_call_found_it_readable_is_not_read_again(outputs, reads, tmp_path):
    record = str(tmp_path / "cache" / "readable.json")
    assert plan.remove_damaged(outputs, record=record) == []
    assert reads == outputs
    reads.clear()
    assert plan.remove_damaged(outputs, record=record) == []
    assert reads == []


def test_an_output_cut_after_it_was_found_readable_is_read_again_and_removed(outputs, reads, tmp_path):
    record = str(tmp_path / "readable.json")
    plan.remove_damaged(outputs, record=record)
    with open(outputs[0], "rb") as fh:
        data = fh.read()
    with open(outputs[0], "wb") as fh:
        fh.write(data[: len(data) // 2])  # as a full disk or a cut copy leaves it
    reads.clear()
    removed = plan.remove_damaged(outputs, record=record)
    assert [path for path, _ in removed] == [outputs[0]] and reads == [outputs[0]]
    assert not os.path.exists(outputs[0])
    with open(record) as fh:
        assert list(json.load(fh)) == [outputs[1]]


def test_a_damaged_record_of_readable_outputs_is_ignored_and_every_output_read(outputs, reads, tmp_path):
    record = tmp_path / "readable.json"
    record.write_text('{"cut')
    assert plan.remove_damaged(outputs, record=str(record)) == []
    assert reads == outputs
    with open(record) as fh:
        assert sorted(json.load(fh)) == outputs


def test_without_a_record_every_output_is_read_on_every_call(outputs, reads):
    plan.remove_damaged(outputs)
    plan.remove_damaged(outputs)
    assert reads == outputs + outputs


def test_rule_alls_rebuild_input_names_what_the_call_rebuilds_once_and_only_when_evaluated(capsys):
    from pipelines.planning.plan import rebuilt_by_all

    inputs = rebuilt_by_all(["results/a/summary.parquet", "b", "c", "d"])
    assert capsys.readouterr().err == ""  # a call with targets never evaluates it: it says nothing
    assert inputs(None) == inputs(None) == ["results/a/summary.parquet", "b", "c", "d"]
    assert (
        capsys.readouterr().err
        == "missing or removed, this call rebuilds them: results/a/summary.parquet, b, c and 1 more\n"
    )
