"""Helpers shared by the tests: the project root, composed configs, study files, Snakemake runs.

Plain functions, imported as ``from tests.helpers import ...``; the fixtures are in ``tests/conftest.py``.
"""

import collections
import collections.abc
import os
import pathlib
import re
import shutil
import subprocess
import sys
import textwrap

import pytest

import model

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONFIGS = os.path.join(ROOT, "tests", "configs")  # the tests' own settings of what a copy of conf/ keeps


def cfg(*overrides):
    """The primary config, composed as `python -m model` would, with overrides."""
    return model.compose(list(overrides))


def write_study(conf, name, text):
    """Write study `name` into the conf tree `conf` (a copy, see the `conf` fixture); its path."""
    path = conf / "study" / f"{name}.yaml"
    path.write_text(textwrap.dedent(text))
    return str(path)


class _Configs(collections.abc.Mapping):
    """A study's point ids to their resolved configs as YAML text, each written when it is read."""

    def __init__(self, resolver, study):
        self._resolver, self._study = resolver, study
        self._points = {p.id: p for p in study.points}

    def __getitem__(self, point_id):
        return self._resolver.yaml(self._study, self._points[point_id])

    def __iter__(self):
        return iter(self._points)

    def __len__(self):
        return len(self._points)

    def objects(self) -> dict:
        """The point ids to their validated configs (model.config.Config): what the YAML is written from,
        compared without writing it."""
        return {pid: self._resolver.resolve(self._study, p).config for pid, p in self._points.items()}


def load_studies(conf):
    """Every study of the conf tree `conf` and their points' configs, as pipelines.studies.reader.load gives them:
    each point composed and checked here, in load's order (a bad one raises its StudyError), and its YAML
    written when a test reads it (OmegaConf's structured copy and YAML of a whole config, 0.1 s a point)."""
    from pipelines.studies.reader import read_study
    from pipelines.studies.study import Resolver, available

    conf = str(conf)
    resolver = Resolver(conf)
    found, configs = {}, {}
    for name in available(conf, "study"):
        study = read_study(os.path.join(conf, "study", f"{name}.yaml"), conf)
        found[name] = study
        for point in study.points:
            resolver.resolve(study, point)
        configs[name] = _Configs(resolver, study)
    return found, configs


def refused(conf, text):
    """The message of the StudyError that a study file "bad.yaml" with this text gives."""
    from pipelines.studies.study import StudyError

    write_study(conf, "bad", text)
    with pytest.raises(StudyError) as err:
        load_studies(conf)
    message = str(err.value)
    assert message.startswith(os.path.join("conf", "study", "bad.yaml") + ":"), message
    return message


def app(run_dir, *overrides, check: bool = False) -> subprocess.CompletedProcess:
    """``python -m model`` as a user runs it, writing into run_dir (hydra.run.dir), its output as text."""
    return subprocess.run(
        [sys.executable, "-m", "model", f"hydra.run.dir={run_dir}", *overrides],
        cwd=ROOT,
        check=check,
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": ROOT},
    )


def snakemake(workdir, *args, conf=None):
    """Run the project's Snakefile in `workdir` on 2 cores (with another conf tree if given)."""
    cmd = [
        sys.executable,
        "-m",
        "snakemake",
        "-s",
        os.path.join(ROOT, "Snakefile"),
        "-d",
        str(workdir),
        "--cores",
        "2",
        *args,
    ]
    if conf is not None:
        cmd += ["--config", f"conf={conf}"]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=1800)


def planned_jobs(stdout):
    """rule -> count from the job stats table of a dry run."""
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)$", stdout, re.M)}


def batch_jobs(stdout):
    """Batch jobs in a dry run: the wildcard rule and the rules of studies that write files per point."""
    return sum(n for rule, n in planned_jobs(stdout).items() if rule.startswith("simulate_batch"))


def published_studies() -> list[str]:
    """The studies that conf/published.yaml compares with the paper (the reference run among them)."""
    with open(os.path.join(ROOT, "conf", "published.yaml")) as fh:
        return sorted(set(re.findall(r"^\s*study: (\w+)", fh.read(), re.M)))


def paper_subset(target, studies, duration_s: float | None = None, measured: bool = True):
    """A copy of conf/ at `target` whose studies are `studies` alone, and the baseline those: no decisions,
    no rule figures (they are drawn from studies left out); without the validations and the calibrations
    unless `measured`; every scenario cut to `duration_s` if given. The paper's rules over a small plan."""
    from pipelines.repro.check import write_baseline_studies

    target = pathlib.Path(target)
    shutil.copytree(os.path.join(ROOT, "conf"), target)
    for path in (target / "study").glob("*.yaml"):
        if path.stem not in studies:
            path.unlink()
    shutil.rmtree(target / "decision")
    (target / "decision").mkdir()
    if not measured:
        for folder in ("validation", "calibration"):
            for path in (target / folder).glob("*.yaml"):
                path.unlink()
    if duration_s is not None:
        for path in (target / "scenario").glob("*.yaml"):
            path.write_text(re.sub(r"duration_s: [0-9.]+", f"duration_s: {duration_s!r}", path.read_text()))
    report = target / "report.yaml"
    report.write_text(re.sub(r"\nrule_figures:\n(?:[ #].*\n)+", "\nrule_figures: {}\n", report.read_text()))
    write_baseline_studies(str(target), list(studies))
    return target


def short_paper(target):
    """The short paper of the clean-rebuild tests, at `target`: conf/ as tests/configs/short_paper.yaml keeps it."""
    from model.schema import read_yaml

    spec = read_yaml(os.path.join(CONFIGS, "short_paper.yaml"))
    return paper_subset(target, spec["studies"], duration_s=float(spec["duration_s"]), measured=False)


def nodes(cfg, path="") -> list:
    """Every node of a config, depth first in key order: its path, class, metadata, flags and raw value."""
    from omegaconf import DictConfig, ListConfig

    meta = cfg._metadata
    row = [
        (
            path,
            type(cfg).__name__,
            meta.object_type,
            meta.ref_type,
            meta.optional,
            meta.key_type if isinstance(cfg, DictConfig) else None,
            meta.element_type if isinstance(cfg, (DictConfig, ListConfig)) else None,
            dict(meta.flags),
            cfg._is_missing(),
            cfg._is_interpolation(),
            None if isinstance(cfg, (DictConfig, ListConfig)) else (type(cfg._value()), cfg._value()),
        )
    ]
    if isinstance(cfg, DictConfig) and not cfg._is_none() and not cfg._is_missing() and not cfg._is_interpolation():
        for key in cfg:
            row += nodes(cfg._get_node(key), f"{path}.{key}")
    if isinstance(cfg, ListConfig) and not cfg._is_none() and not cfg._is_missing() and not cfg._is_interpolation():
        for i in range(len(cfg)):
            row += nodes(cfg._get_node(i), f"{path}[{i}]")
    return row
