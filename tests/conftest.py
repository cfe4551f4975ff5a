"""Fixtures shared by the tests, and the hook that marks each test by its folder.

Helpers that are plain functions live in ``tests/helpers.py``.
"""

import functools
import importlib.util
import os
import pathlib
import re
import shutil
import subprocess

import pytest

import model
import model.configure
from tests.helpers import ROOT, paper_subset, published_studies, snakemake

TESTS = pathlib.Path(__file__).resolve().parent
PARTS = ("unit", "workflow")  # tests/unit/, tests/workflow/: registered as markers in pyproject.toml


@pytest.hookimpl(tryfirst=True)  # before `-m` deselects and before xdist reads the groups
def pytest_collection_modifyitems(config, items):
    """Mark each test `unit` or `workflow` by its folder (a `project` test neither: it is in neither fast part),
    the doctests of the public API `unit`, and keep each file of tests/unit/ on one xdist worker (--dist loadgroup)."""
    for item in items:
        path = pathlib.Path(item.path).resolve()
        if TESTS not in path.parents:  # a doctest of model/ or pipelines/studies/study.py: fast, in-process
            item.add_marker(pytest.mark.unit)
            continue
        part = path.relative_to(TESTS).parts[0]
        if part not in PARTS:
            raise pytest.UsageError(f"{path}: a test belongs in tests/unit/ or tests/workflow/, not {part}")
        if not item.get_closest_marker("project"):
            item.add_marker(getattr(pytest.mark, part))
        if part == "unit" or shares_a_fixture(item):
            # one worker computes the file's module fixtures and caches once; a workflow test that shares
            # none is dealt out on its own, so the long ones of one file run side by side
            item.add_marker(pytest.mark.xdist_group(str(path.relative_to(TESTS))))
        if item.get_closest_marker("slurm") and no_slurm():
            if os.environ.get("EBAJA_REQUIRE_SLURM"):  # CI's cluster step: a cluster that is not up fails it
                raise pytest.UsageError(f"EBAJA_REQUIRE_SLURM is set, but {no_slurm()}")
            item.add_marker(pytest.mark.skip(reason=no_slurm()))


def shares_a_fixture(item) -> bool:
    """Whether the test uses a fixture of module or wider scope of its own file (computed once per worker)."""
    defs = getattr(item, "_fixtureinfo", None)
    if defs is None:
        return False
    return any(
        d.scope in ("module", "class") and d.baseid.split("::")[0] == item.nodeid.split("::")[0]
        for fixture in defs.name2fixturedefs.values()
        for d in fixture
    )


@functools.cache
def no_slurm() -> str | None:
    """Why the `slurm` tests cannot run here, or None: they need the executor plugin and a node up in sinfo."""
    if importlib.util.find_spec("snakemake_executor_plugin_slurm") is None:
        return "no SLURM executor plugin: pip install -c requirements.lock -e '.[slurm]'"
    if shutil.which("sinfo") is None:
        return "no SLURM here (no sinfo): scripts/slurm_single_node.sh start"
    try:
        run = subprocess.run(["sinfo", "-h", "-N", "-o", "%t"], capture_output=True, text=True, timeout=30)
    except subprocess.TimeoutExpired:
        return "sinfo did not answer within 30 s"
    up = [s for s in run.stdout.split() if s.rstrip("*~#$@^-!%") in ("idle", "mix", "alloc", "comp")]
    if run.returncode != 0 or not up:
        return f"no SLURM node up (sinfo: {(run.stdout + run.stderr).strip()[:120] or 'nothing'})"
    return None


@pytest.fixture(scope="session")
def reference():
    """The paper's 1000 s reference run (default config)."""
    return model.simulate(model.compose([]))


@pytest.fixture
def conf(tmp_path):
    """A copy of conf/ without its studies (nor the decisions, nor the rule figures, on them), to drop study
    files into."""
    target = tmp_path / "conf"
    shutil.copytree(os.path.join(ROOT, "conf"), target)
    for folder in ("study", "decision"):
        shutil.rmtree(target / folder)
        (target / folder).mkdir()
    report = target / "report.yaml"
    report.write_text(re.sub(r"\nrule_figures:\n(?:[ #].*\n)+", "\nrule_figures: {}\n", report.read_text()))
    return target


@pytest.fixture
def tiny_conf(tmp_path):
    """A copy of conf/ whose studies are only the four that conf/published.yaml compares with the paper (14
    points) and the baseline those: the paper's rules over a small plan, for the studies a test writes. Its
    Snakefile parse plans them alone, not the paper's twenty studies and two decisions."""
    return paper_subset(tmp_path / "conf", published_studies())


@pytest.fixture(scope="session")
def paper_plan_cache(tmp_path_factory):
    """The plan cache of the paper's conf/ (.cache/ebaja-plan/, pipelines/planning/cache.py), made once per test
    process by a dry run of the whole paper; a function to copy it into a working folder. A test that dry-runs
    the paper there plans from it, as a second call in a checkout does (the cache is keyed by the files'
    contents and the planning code), instead of composing every point of the paper again."""
    work = tmp_path_factory.mktemp("paper_plan")
    run = snakemake(work, "-n")
    assert run.returncode == 0, run.stderr
    cache = work / ".cache"

    def into(workdir):
        shutil.copytree(cache, pathlib.Path(workdir) / ".cache")
        return workdir

    return into
