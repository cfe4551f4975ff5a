"""numpy's SIMD kernels, held to one level for every job of the workflow.

numpy picks its kernels (exp, log, power, ...) by the CPU's features when it is
imported: AVX-512's on a CPU that has it (AMD since Zen 4, Intel's servers since
Skylake-SP), AVX2's elsewhere. The two round differently in the last bit, and
the cell fits amplify that: their parameters are ill-conditioned (tau1 against
R1), so a last bit moves a fitted parameter in its 6th digit, the written cell
files with it, and the validation's errors by up to 2e-4 of their value, more
than the reproducibility check allows (conf/repro.yaml, tolerance). With the
AVX-512 targets disabled, an x86-64 CPU with AVX2 runs numpy's AVX2 kernels
whether or not it has AVX-512; measured under numpy 2.4: on a Zen 5, the
rebuilt cell files and validation equal, byte for byte, those of the baseline
built on a Zen 3 (OpenBLAS, which picks its own kernels by CPU, moved nothing:
the fits are the same under OPENBLAS_CORETYPE=Haswell).

The Snakefile sets it for the processes it starts (the jobs read it when they
import numpy); its own process imported numpy before it could, and computes
no result.
"""

import os
from collections.abc import Iterable, MutableMapping

from model.schema import ConfigError

ENV = "NPY_DISABLE_CPU_FEATURES"
ENABLE_ENV = "NPY_ENABLE_CPU_FEATURES"  # numpy refuses to import with both set
KEY = "numpy_disabled_simd"  # conf/repro.yaml


def _targets() -> tuple[tuple[str, ...], tuple[str, ...]]:
    """numpy's dispatch targets (compiled in, whether this CPU has them or not) and its baseline."""
    from numpy._core._multiarray_umath import __cpu_baseline__, __cpu_dispatch__

    return tuple(__cpu_dispatch__), tuple(__cpu_baseline__)


def disabled_for_numpy(names: Iterable[str], shown: str = "conf/repro.yaml") -> list[str]:
    """The configured targets numpy can disable here: those it dispatches (another architecture's names
    are left out; numpy would only warn of them). A baseline target would make every numpy import fail."""
    dispatch, baseline = _targets()
    names = list(names)
    for name in names:
        if name in baseline:
            raise ConfigError(
                f"{shown}: {KEY}={names}: {name!r} is part of numpy's baseline here, which cannot be disabled "
                f"(numpy would refuse to import); expected targets it dispatches: {list(dispatch)}"
            )
    return [n for n in names if n in dispatch]


def pin_numpy_simd(names: Iterable[str], environ: MutableMapping[str, str] = os.environ, **kw) -> str:
    """Disable these numpy dispatch targets for the processes started from here; returns the value set.
    It replaces what the caller's environment said of numpy's targets (either variable): the configuration
    says what the results run on."""
    value = " ".join(disabled_for_numpy(names, **kw))
    environ[ENV] = value
    environ.pop(ENABLE_ENV, None)
    return value


def active_simd(disabled: Iterable[str] = ()) -> str:
    """The dispatch targets this process's numpy uses, less `disabled` (the pin, for a process that
    starts jobs under it but imported numpy before): "X86_V3" under the pin on an x86-64 CPU with
    AVX2. What a result's last bits depend on besides the packages and the CPU."""
    from numpy._core._multiarray_umath import __cpu_features__

    dispatch, _ = _targets()
    off = set(disabled)
    return " ".join(t for t in dispatch if __cpu_features__.get(t) and t not in off) or "baseline"
