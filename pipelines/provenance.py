"""Where an output came from: the code that made it and the packages it ran on.

Every Parquet file of the pipeline carries this under the key ``provenance``
(JSON), and report/provenance.md shows it. It is read when a job runs, never
passed as a rule param: a new commit that changes no model source must not
rerun the simulations, and the model's own digest already does that when it
should.
"""

import glob
import hashlib
import json
import os
import platform
import subprocess
from importlib import metadata
from typing import Any, Dict, List, Optional

from pipelines import ROOT

CORE_PACKAGES = ("numpy", "scipy", "pandas", "pyarrow", "numba", "hydra-core", "omegaconf", "matplotlib",
                 "snakemake")
# The pipeline's outputs: rebuilding them does not make the code "dirty".
GENERATED = ("results", "report")
KEY = "provenance"


def source_digest(paths: List[str]) -> str:
    """SHA-256 over the names and contents of source files: changes with the code, not with mtimes."""
    h = hashlib.sha256()
    for path in paths:
        with open(path, "rb") as fh:
            h.update(os.path.basename(path).encode() + b"\0" + fh.read() + b"\0")
    return h.hexdigest()


def model_digest(root: str = ROOT) -> str:
    return source_digest(sorted(glob.glob(os.path.join(root, "model", "*.py"))))


def _git(root: str, *args: str) -> Optional[str]:
    try:
        run = subprocess.run(["git", "-C", root, *args], capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return run.stdout if run.returncode == 0 else None


def code_version(root: str = ROOT) -> Dict[str, Any]:
    """The git commit and whether tracked code differs from it (None outside a git checkout)."""
    commit = _git(root, "rev-parse", "HEAD")
    status = _git(root, "status", "--porcelain", "--untracked-files=no", "--", ".",
                  *(f":(exclude){d}" for d in GENERATED)) if commit else None
    return {
        "git_commit": commit.strip() if commit else None,
        "git_dirty": bool(status.strip()) if status is not None else None,
        "model_digest": model_digest(root),
    }


def packages() -> Dict[str, Optional[str]]:
    out: Dict[str, Optional[str]] = {"python": platform.python_version()}
    for name in CORE_PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = None
    return out


def cpu() -> Dict[str, str]:
    """The processor, as far as it can change a result's last bits.

    numba compiles the time loop for the host CPU (``llvm_cpu``) and NumPy
    picks SIMD kernels by CPU features, so the same packages on another CPU
    may round differently; bytes are only promised for the same CPU.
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
    return {"machine": platform.machine(), "cpu": model, "llvm_cpu": llvm_cpu}


def environment() -> Dict[str, Optional[str]]:
    """What must be equal for byte-identical outputs: Python, the core packages and the CPU."""
    return {**packages(), **cpu()}


def collect(root: str = ROOT) -> Dict[str, Any]:
    return {"code": code_version(root), "packages": packages(), "cpu": cpu(), "platform": platform.platform()}


def as_metadata(root: str = ROOT) -> Dict[str, str]:
    """The key-value pair to add to a Parquet file's metadata."""
    return {KEY: json.dumps(collect(root), sort_keys=True)}
