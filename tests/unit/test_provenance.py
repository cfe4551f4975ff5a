"""Provenance: which code and packages computed a result, and how the report shows it."""

import copy
import os

from pipelines.core import provenance
from pipelines.reporting import provenance_report
from tests.helpers import ROOT

# What plans the DAG (pipelines/planning/) and the batch jobs' way to it: no rule's job runs them.
PLANNER = ("pipelines/planning/", "pipelines/jobs/batch_configs.py")


def test_the_code_version_of_this_checkout_is_its_git_commit():
    code = provenance.code_version(ROOT)
    assert len(code["git_commit"]) == 40 and isinstance(code["git_dirty"], bool)


def test_outside_a_git_checkout_the_commit_is_unknown_but_the_model_digest_is_not(tmp_path):
    (tmp_path / "model").mkdir()
    (tmp_path / "model" / "vehicle.py").write_text("G = 9.81\n")
    code = provenance.code_version(str(tmp_path))
    assert code["git_commit"] is None and code["git_dirty"] is None
    assert len(code["model_digest"]) == 64


def test_the_model_digest_follows_the_sources_content(tmp_path):
    (tmp_path / "model").mkdir()
    source = tmp_path / "model" / "vehicle.py"
    source.write_text("G = 9.81\n")
    before = provenance.model_digest(str(tmp_path))
    source.write_text("G = 9.80665\n")
    assert provenance.model_digest(str(tmp_path)) != before


def test_the_provenance_report_lists_every_commit_that_computed_a_result():
    old = provenance.collect()
    new = copy.deepcopy(old)
    new["code"]["git_commit"] = "f" * 40
    text = provenance_report.build({"results/a/timeseries.parquet": old, "results/b/timeseries.parquet": new})
    assert f"`{old['code']['git_commit'][:12]}`" in text and "`ffffffffffff`" in text
    assert "## Per output" in text and "| `results/b/timeseries.parquet` | `ffffffffffff` | set 1 |" in text


# --------------------------------------------------------------------------
# the code digest: the one rerun trigger for code (the Snakefile's CODE, a `code` param per rule)


def _script(name):
    import os

    return os.path.join(ROOT, "pipelines", "scripts", f"{name}.py")


def _relative(paths):
    import os

    return {os.path.relpath(p, ROOT) for p in paths}


def test_a_rule_scripts_sources_are_the_script_and_the_project_code_it_imports():
    simulate = _relative(provenance.imported_sources(_script("simulate_batch")))
    assert {
        "pipelines/scripts/simulate_batch.py",
        "pipelines/jobs/simulate_batch.py",
        "pipelines/core/batch_file.py",
        "model/__init__.py",
        "model/timeloop.py",
    } <= simulate
    assert (
        not {"pipelines/reporting/figures.py", "pipelines/reporting/report.py", "pipelines/reporting/tables.py"}
        & simulate
    )  # report code
    study = _relative(provenance.imported_sources(_script("study_report")))
    assert {
        "pipelines/reporting/figures.py",
        "pipelines/reporting/tables.py",
        "pipelines/schemas/settings.py",
    } <= study  # tables: in a function
    assert not any(p.startswith(("tests/", "benchmarks/")) for p in simulate | study)


def test_a_simulation_reruns_for_neither_planner_nor_report_decision_or_command_line_code():
    simulate = _relative(provenance.imported_sources(_script("simulate_batch")))
    elsewhere = [
        p
        for p in simulate
        if p.startswith(
            (
                "pipelines/planning/",
                "pipelines/studies/",
                "pipelines/schemas/",
                "pipelines/jobs/batch_configs.py",
                "pipelines/core/paths.py",  # the report's output paths
                "pipelines/reporting/",
                "pipelines/analysis/",
                "pipelines/schemas/decision.py",
                "pipelines/repro/",
                "pipelines/clean.py",
                "pipelines/studies/__main__.py",
                "pipelines/captions/",
                "model/__main__.py",
            )
        )
    ]
    assert not elsewhere, f"the simulations' code digest follows {elsewhere}: an edit there would rerun them all"


def test_no_rule_reruns_for_the_planners_code():
    import glob

    following = {
        os.path.basename(script): sorted(
            p for p in _relative(provenance.imported_sources(script)) if p.startswith(PLANNER)
        )
        for script in glob.glob(os.path.join(ROOT, "pipelines", "scripts", "*.py"))
    }
    assert len(following) > 10 and not any(following.values()), following


def test_a_studys_aggregate_table_and_figures_rerun_for_neither_the_study_reader_nor_the_resolver():
    scripts = ("aggregate_study", "study_report", "study_extra_figure", "scope_figures", "paper_tables")
    following = {
        name: sorted(
            p for p in _relative(provenance.imported_sources(_script(name))) if p.startswith("pipelines/studies/")
        )
        for name in scripts
    }
    assert not any(following.values()), following


def test_a_config_builder_and_what_only_it_imports_are_outside_the_code_digest(tmp_path, monkeypatch):
    script = _tree(tmp_path)
    (tmp_path / "pipelines" / "builder.py").write_text("from pipelines import other, late\n")
    script.write_text("import numpy\nfrom pipelines import lib, builder\n")
    monkeypatch.setattr(provenance, "CONFIG_BUILDERS", ("pipelines/builder.py",))
    sources = {
        p.relative_to(tmp_path).as_posix()
        for p in map(__import__("pathlib").Path, provenance.imported_sources(str(script), str(tmp_path)))
    }
    # late.py: also imported by lib.py, through helper.py, so still followed
    assert "pipelines/builder.py" not in sources and "pipelines/other.py" not in sources
    assert "pipelines/late.py" in sources
    before = provenance.code_digest(str(script), str(tmp_path))
    (tmp_path / "pipelines" / "builder.py").write_text("from pipelines import other, late  # edited\n")
    (tmp_path / "pipelines" / "other.py").write_text("Y = 2\n")
    assert provenance.code_digest(str(script), str(tmp_path)) == before


def _tree(tmp_path):
    (tmp_path / "pipelines" / "scripts").mkdir(parents=True)
    (tmp_path / "model").mkdir()
    (tmp_path / "pipelines" / "__init__.py").write_text("")
    (tmp_path / "model" / "__init__.py").write_text("from .physics import G\n")
    (tmp_path / "model" / "physics.py").write_text("G = 9.81\n")
    (tmp_path / "pipelines" / "lib.py").write_text("from . import helper\nimport model\n")
    (tmp_path / "pipelines" / "helper.py").write_text("def f():\n    from pipelines import late\n")
    (tmp_path / "pipelines" / "late.py").write_text("X = 1\n")
    (tmp_path / "pipelines" / "other.py").write_text("Y = 1\n")
    script = tmp_path / "pipelines" / "scripts" / "job.py"
    script.write_text("import numpy\nfrom pipelines import lib\n")
    return script


def test_the_code_digest_follows_every_imported_file_and_no_other(tmp_path):
    script = _tree(tmp_path)
    sources = {
        p.relative_to(tmp_path).as_posix()
        for p in map(__import__("pathlib").Path, provenance.imported_sources(str(script), str(tmp_path)))
    }
    assert sources == {
        "pipelines/scripts/job.py",
        "pipelines/__init__.py",
        "pipelines/lib.py",
        "pipelines/helper.py",
        "pipelines/late.py",
        "model/__init__.py",
        "model/physics.py",
    }
    before = provenance.code_digest(str(script), str(tmp_path))
    (tmp_path / "pipelines" / "other.py").write_text("Y = 2\n")  # not imported: no rerun
    assert provenance.code_digest(str(script), str(tmp_path)) == before
    (tmp_path / "pipelines" / "late.py").write_text("X = 2\n")  # imported inside a function: a rerun
    after = provenance.code_digest(str(script), str(tmp_path))
    assert after != before
    (tmp_path / "model" / "physics.py").write_text("G = 9.80665\n")  # the model, through model/__init__.py
    assert provenance.code_digest(str(script), str(tmp_path)) != after


def test_a_job_ended_from_outside_says_so_in_its_log(tmp_path):
    import subprocess
    import sys
    import textwrap

    log = tmp_path / "job.log"
    script = textwrap.dedent(
        f"""
        import os, signal, time, types
        from pipelines.core import joblog
        joblog.start(types.SimpleNamespace(log=[{str(log)!r}], wildcards=["study", "b000"], rule="r"))
        joblog.log.info("point 1 of 9 done")
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(5)
        """
    )
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert run.returncode == 128 + 15
    text = log.read_text()
    assert "point 1 of 9 done" in text and "job ended by SIGTERM: from outside" in text, text
