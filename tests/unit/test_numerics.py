"""numpy's SIMD kernels held to one level for the workflow's jobs (pipelines/core/numerics.py)."""

import json
import os
import subprocess
import sys

import pytest

from model.schema import ConfigError, read_yaml
from pipelines.core import numerics
from tests.helpers import ROOT

pytestmark = pytest.mark.unit

DISPATCH, BASELINE = numerics._targets()
CONFIGURED = read_yaml(os.path.join(ROOT, "conf", "repro.yaml"))[numerics.KEY]


def numpy_features_under(environ: dict[str, str]) -> dict[str, bool]:
    code = "import json; from numpy._core._multiarray_umath import __cpu_features__ as f; print(json.dumps(f))"
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=environ, check=True)
    return json.loads(run.stdout)


def test_the_pin_names_the_configured_targets_numpy_dispatches():
    env = {}
    value = numerics.pin_numpy_simd(CONFIGURED, environ=env)
    assert env[numerics.ENV] == value == " ".join(t for t in CONFIGURED if t in DISPATCH)


@pytest.mark.skipif(not DISPATCH, reason="this numpy dispatches no target")
def test_the_pin_leaves_out_another_architectures_names():
    env = {}
    numerics.pin_numpy_simd(["ASIMDHP_NOT_HERE", *DISPATCH[-1:]], environ=env)
    assert env[numerics.ENV] == DISPATCH[-1]


def test_the_pin_replaces_a_value_the_environment_had():
    env = {numerics.ENV: "X86_V3"}
    numerics.pin_numpy_simd([], environ=env)
    assert env[numerics.ENV] == ""


def test_the_pin_clears_numpys_enable_variable_which_would_stop_every_import():
    env = {numerics.ENABLE_ENV: "X86_V3"}
    numerics.pin_numpy_simd(CONFIGURED, environ=env)
    assert numerics.ENABLE_ENV not in env


@pytest.mark.skipif(not BASELINE, reason="this numpy has no baseline targets")
def test_a_baseline_target_is_refused_naming_the_key_and_value():
    with pytest.raises(ConfigError, match=rf"conf/repro.yaml: numpy_disabled_simd=.*{BASELINE[0]!r} is part of"):
        numerics.pin_numpy_simd([BASELINE[0]], environ={})


def test_a_process_started_under_the_pin_runs_none_of_the_disabled_targets():
    env = dict(os.environ)
    disabled = numerics.pin_numpy_simd(CONFIGURED, environ=env).split()
    features = numpy_features_under(env)
    assert not any(features.get(t) for t in disabled)


def test_the_active_targets_are_part_of_the_cpu_a_result_records():
    from pipelines.core import provenance

    assert provenance.cpu()["numpy_simd"] == numerics.active_simd()
    assert set(numerics.active_simd().split()) <= {*DISPATCH, "baseline"}


@pytest.mark.skipif(not DISPATCH, reason="this numpy dispatches no target")
def test_the_targets_a_pinned_job_runs_leave_out_the_disabled_ones():
    disabled = [t for t in DISPATCH if t != DISPATCH[0]]
    assert set(numerics.active_simd(disabled).split()) <= {DISPATCH[0], "baseline"}


def test_the_repro_check_judges_the_environment_its_jobs_run_in():
    from pipelines.repro import check

    settings = check.Settings.load()
    assert tuple(CONFIGURED) == settings.numpy_disabled
    assert not set(CONFIGURED) & set(settings.environment()["numpy_simd"].split())
