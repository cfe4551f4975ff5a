"""Where an output came from: the code that made it and the packages it ran on.

Every Parquet file of the pipeline carries this under the key ``provenance``
(JSON), and report/provenance.md shows it. It is read when a job runs, never
passed as a rule param: a new commit that changes no model source must not
rerun the simulations, and the model's own digest already does that when it
should.
"""

import ast
import functools
import glob
import hashlib
import json
import os
import platform
import subprocess
from collections.abc import Iterable
from importlib import metadata
from typing import Any

from pipelines.core import numerics
from pipelines.core.checkout import ROOT

CORE_PACKAGES = ("numpy", "scipy", "pandas", "pyarrow", "numba", "hydra-core", "omegaconf", "matplotlib", "snakemake")
# The pipeline's outputs: rebuilding them does not make the code "dirty".
GENERATED = ("results", "report")
KEY = "provenance"


def source_digest(paths: list[str], root: str = ROOT) -> str:
    """SHA-256 over the paths (from the checkout's root, so that packages' files of one name differ) and contents
    of source files: changes with the code, not with mtimes or the checkout's folder."""
    h = hashlib.sha256()
    for path in paths:
        with open(path, "rb") as fh:
            name = os.path.relpath(os.path.abspath(path), root).replace(os.sep, "/")
            h.update(name.encode() + b"\0" + fh.read() + b"\0")
    return h.hexdigest()


def model_digest(root: str = ROOT) -> str:
    return source_digest(sorted(glob.glob(os.path.join(root, "model", "**", "*.py"), recursive=True)), root)


# The project's own packages: the sources a rule's code digest follows (site-packages are pinned, see the lock).
PROJECT_PACKAGES = ("model", "pipelines")


def _module_files(module: str, root: str) -> list[str]:
    """The files that importing `module` runs from this checkout: each package's __init__.py and the module."""
    parts = module.split(".")
    if parts[0] not in PROJECT_PACKAGES:
        return []
    out = []
    for i in range(1, len(parts) + 1):
        base = os.path.join(root, *parts[:i])
        if os.path.isfile(os.path.join(base, "__init__.py")):
            out.append(os.path.join(base, "__init__.py"))
        elif os.path.isfile(base + ".py"):
            out.append(base + ".py")
            break
        else:
            break
    return out


@functools.cache
def _imports(path: str, root: str) -> tuple[str, ...]:
    """Module names a source file imports anywhere (also inside functions), relative imports resolved.

    Cached: the Snakefile digests every rule's script at parse time, and the scripts share most of their
    imports (a parse of each file once, not once per script; the sources do not change while it runs)."""
    with open(path, "rb") as fh:
        tree = ast.parse(fh.read(), filename=path)
    package = os.path.relpath(os.path.dirname(path), root).replace(os.sep, ".")
    names = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                up = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                base = ".".join(up + ([node.module] if node.module else []))
            else:
                base = node.module or ""
            names.append(base)
            names += [f"{base}.{a.name}" for a in node.names]  # `from pipelines import plan` imports a module
    return tuple(names)


# Modules that only build the configs a job runs, checked against its batch's digest, which names the configs
# the main process planned: what they compute is in that digest, so neither they nor the code only they import
# are in the job's code digest (a planner edit that moves no config reruns nothing; one that moves a config
# moves the digest). Relative to the project's root.
CONFIG_BUILDERS = ("pipelines/jobs/batch_configs.py",)


def imported_sources(script: str, root: str = ROOT) -> list[str]:
    """A script and every source file of model/ and pipelines/ it imports, directly or not, sorted; not the
    CONFIG_BUILDERS nor what is imported through them alone.

    Read from the import statements (not by running them), so it costs a parse
    of each file, and an import inside a function counts as much as one at the top.
    """
    builders = {os.path.join(os.path.abspath(root), *b.split("/")) for b in CONFIG_BUILDERS}
    seen, todo = set(), [os.path.abspath(script)]
    while todo:
        path = todo.pop()
        if path in seen:
            continue
        seen.add(path)
        for name in _imports(path, root):
            todo += [f for f in _module_files(name, root) if f not in seen and f not in builders]
    return sorted(seen)


def code_digest(script: str, root: str = ROOT) -> str:
    """SHA-256 over the paths and contents of imported_sources(script): what a rule's `code` param holds."""
    h = hashlib.sha256()
    for path in imported_sources(script, root):
        with open(path, "rb") as fh:
            h.update(os.path.relpath(path, root).encode() + b"\0" + fh.read() + b"\0")
    return h.hexdigest()


def _git(root: str, *args: str) -> str | None:
    try:
        run = subprocess.run(["git", "-C", root, *args], capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return run.stdout if run.returncode == 0 else None


def code_version(root: str = ROOT) -> dict[str, Any]:
    """The git commit and whether tracked code differs from it (None outside a git checkout)."""
    commit = _git(root, "rev-parse", "HEAD")
    status = (
        _git(root, "status", "--porcelain", "--untracked-files=no", "--", ".", *(f":(exclude){d}" for d in GENERATED))
        if commit
        else None
    )
    return {
        "git_commit": commit.strip() if commit else None,
        "git_dirty": bool(status.strip()) if status is not None else None,
        "model_digest": model_digest(root),
    }


def packages() -> dict[str, str | None]:
    out: dict[str, str | None] = {"python": platform.python_version()}
    for name in CORE_PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = None
    return out


def cpu(numpy_disabled: Iterable[str] = ()) -> dict[str, str]:
    """The processor, as far as it can change a result's last bits.

    numba compiles the time loop for the host CPU (``llvm_cpu``) and NumPy
    picks SIMD kernels by CPU features (``numpy_simd``: the ones in use, held
    to one level in the workflow's jobs, pipelines/core/numerics.py), so the
    same packages on another CPU may round differently; bytes are only
    promised for the same CPU.
    """
    model = platform.processor()
    try:
        with open("/proc/cpuinfo") as fh:
            model = next((line.split(":", 1)[1].strip() for line in fh if line.startswith("model name")), model)
    except OSError:
        pass
    try:
        import llvmlite.binding

        llvm_cpu = llvmlite.binding.get_host_cpu_name()
    except ImportError:
        llvm_cpu = None
    return {
        "machine": platform.machine(),
        "cpu": model,
        "llvm_cpu": llvm_cpu,
        "numpy_simd": numerics.active_simd(numpy_disabled),
    }


def environment(numpy_disabled: Iterable[str] = ()) -> dict[str, str | None]:
    """What must be equal for byte-identical outputs: Python, the core packages and the CPU, with the numpy
    targets of jobs started under the pin `numpy_disabled` (conf/repro.yaml, pipelines/core/numerics.py)."""
    return {**packages(), **cpu(numpy_disabled)}


def collect(root: str = ROOT) -> dict[str, Any]:
    return {
        "code": code_version(root),
        "packages": packages(),
        "cpu": cpu(),
        "platform": platform.platform(),
        # the pin this process started under (the Snakefile's, pipelines/core/numerics.py), None outside it
        "numpy_disabled_cpu_features": os.environ.get(numerics.ENV),
    }


def as_metadata(root: str = ROOT) -> dict[str, str]:
    """The key-value pair to add to a Parquet file's metadata."""
    return {KEY: json.dumps(collect(root), sort_keys=True)}
