"""The project's import graph has no circles (tests/import_graph.py reads every import, in functions too)."""

from tests import import_graph


def test_no_module_of_model_or_pipelines_is_in_an_import_circle():
    g = import_graph.graph()
    found = [" -> ".join(import_graph.cycle_path(g, c)) for c in import_graph.circles(g)]
    assert not found, "import circles:\n" + "\n".join(found)


def test_the_graph_sees_imports_inside_functions(tmp_path):
    for package in import_graph.PACKAGES:
        (tmp_path / package).mkdir()
        (tmp_path / package / "__init__.py").write_text("")
    (tmp_path / "model" / "a.py").write_text("def f():\n    from . import b\n")
    (tmp_path / "model" / "b.py").write_text("from model.a import f\n")
    g = import_graph.graph(str(tmp_path))
    assert import_graph.circles(g) == [["model.a", "model.b"]]
    assert import_graph.cycle_path(g, ["model.a", "model.b"]) == ["model.a", "model.b", "model.a"]


def test_the_graph_resolves_relative_imports_in_subpackages(tmp_path):
    for folder in ("model", "pipelines", "pipelines/planning", "pipelines/studies"):
        (tmp_path / folder).mkdir(parents=True, exist_ok=True)
        (tmp_path / folder / "__init__.py").write_text("")
    (tmp_path / "pipelines" / "planning" / "plan.py").write_text("from ..studies import study\n")
    (tmp_path / "pipelines" / "studies" / "study.py").write_text("x = 1\n")
    g = import_graph.graph(str(tmp_path))
    assert g["pipelines.planning.plan"] == {"pipelines.studies.study"}


# What the Snakefile and its rules import as they parse, on every Snakemake call, must not pull in the
# libraries that only jobs need: each costs a no-op call a few tenths of a second.
JOB_ONLY = ("pandas", "pyarrow", "matplotlib", "scipy", "numba", "hydra", "SALib")


def _workflow_imports() -> list[str]:
    import glob
    import os
    import re

    from tests.helpers import ROOT

    names = set()
    for path in [os.path.join(ROOT, "Snakefile"), *glob.glob(os.path.join(ROOT, "pipelines", "rules", "*.smk"))]:
        with open(path) as fh:
            names |= set(re.findall(r"^from ((?:model|pipelines)[\w.]*) import", fh.read(), flags=re.M))
    return sorted(names)


def test_parsing_the_workflow_imports_none_of_the_libraries_only_jobs_need():
    import subprocess
    import sys

    from tests.helpers import ROOT

    modules = _workflow_imports()
    assert "pipelines.planning.plan" in modules, modules  # the scan found the Snakefile's imports
    code = (
        "import importlib, sys\n"
        f"for m in {modules!r}: importlib.import_module(m)\n"
        f"print(sorted({{n.split('.')[0] for n in sys.modules}} & set({JOB_ONLY!r})))"
    )
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", f"parsing the workflow imports {out.stdout.strip()}"


def test_checking_a_config_imports_none_of_the_libraries_only_runs_need():
    # the planner checks every point of a study in the Snakemake process: numba alone is 0.4 s of a call
    import subprocess
    import sys

    from tests.helpers import ROOT

    code = (
        "import sys, model\n"
        "model.to_config(model.compose(['scenario=hill_climb', 'vehicle.mass_kg=300']))\n"
        "print(sorted({n.split('.')[0] for n in sys.modules} & {'numba', 'scipy', 'pandas', 'pyarrow', 'matplotlib'}))"
    )
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", f"checking a config imports {out.stdout.strip()}"
