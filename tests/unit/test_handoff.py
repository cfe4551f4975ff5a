"""The plan composed once and handed to the jobs (pipelines/planning/handoff.py, Handoff): a job's own Snakemake (on a
cluster node) reads its study's batches and digests from the main process's plan file instead of composing
every point again; a conf/ that changed since gives another key, and the job then plans the study itself."""

import os
import shutil

import pytest

from pipelines.planning import plan
from pipelines.studies.study import Resolver
from tests.helpers import ROOT

CODE = "code-digest"
STUDY = "scenario: reference\nbatch_size: 1\naxes:\n  vehicle.mass_kg: 250, 270, 290\n"


@pytest.fixture
def conf(tmp_path):
    target = tmp_path / "conf"
    shutil.copytree(os.path.join(ROOT, "conf"), target)
    (target / "study" / "tiny.yaml").write_text(STUDY)
    return str(target)


def main_plan(conf, folder):
    p = plan.Plan.load(conf)
    p.handoff = plan.Handoff(conf, CODE, write=True, folder=folder)
    return p


def job_plan(conf, folder):
    p = plan.Plan.load(conf, validate=False)
    p.handoff = plan.Handoff(conf, CODE, write=False, folder=folder)
    return p


def test_a_job_reads_the_main_process_plan_and_composes_no_point(conf, tmp_path, monkeypatch):
    folder = str(tmp_path / "handoff")
    main = main_plan(conf, folder)
    digests = {b: main.batch_digest("tiny", b) for b in main.batches("tiny")}
    assert len(digests) == 3 and os.listdir(folder) == [os.path.basename(main.handoff.path("tiny"))]

    def no_composing(*args, **kwargs):
        raise AssertionError("a job with the plan handed to it composed a point")

    monkeypatch.setattr(Resolver, "resolve", no_composing)
    monkeypatch.setattr(Resolver, "composed", no_composing)
    job = job_plan(conf, folder)
    assert job.batches("tiny") == main.batches("tiny")
    assert {b: job.batch_digest("tiny", b) for b in job.batches("tiny")} == digests


def test_a_conf_changed_since_gives_another_key_and_the_job_plans_the_study_itself(conf, tmp_path):
    folder = str(tmp_path / "handoff")
    main = main_plan(conf, folder)
    before = {b: main.batch_digest("tiny", b) for b in main.batches("tiny")}
    vehicle = os.path.join(conf, "vehicle", "ebaja_atv.yaml")
    with open(vehicle) as fh:
        text = fh.read()
    with open(vehicle, "w") as fh:
        fh.write(text.replace("drag_coefficient: ", "drag_coefficient: 0.1 #", 1))
    job = job_plan(conf, folder)
    assert job.handoff.key != main.handoff.key and job.handoff.read("tiny") is None
    after = {b: job.batch_digest("tiny", b) for b in job.batches("tiny")}  # composed: the new values
    assert after.keys() == before.keys() and all(after[b] != before[b] for b in before)
    assert not os.path.exists(job.handoff.path("tiny"))  # a job never writes a plan file


def test_a_damaged_or_foreign_plan_file_is_as_if_absent(conf, tmp_path):
    folder = str(tmp_path / "handoff")
    main = main_plan(conf, folder)
    main.planned("tiny")
    path = main.handoff.path("tiny")
    with open(path, "w") as fh:
        fh.write('{"study": "tiny", "key": "')
    assert job_plan(conf, folder).handoff.read("tiny") is None
    with open(path, "w") as fh:
        fh.write('{"study": "other", "key": "x", "batches": {}, "digests": {}}')
    assert job_plan(conf, folder).handoff.read("tiny") is None


def test_a_new_plan_replaces_the_study_plan_files_of_other_keys(conf, tmp_path):
    folder = str(tmp_path / "handoff")
    main_plan(conf, folder).planned("tiny")
    with open(os.path.join(conf, "sweep.yaml"), "a") as fh:
        fh.write("# a comment changes the key\n")
    again = main_plan(conf, folder)
    again.planned("tiny")
    assert os.listdir(folder) == [os.path.basename(again.handoff.path("tiny"))]
