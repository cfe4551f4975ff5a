"""The one place that says how the physics is compiled.

``kernel``: a numba-compiled function, cached on disk (below).
Division follows IEEE (error_model="numpy") rather than raising
ZeroDivisionError: configs are validated before a run, and the check on every
division would cost more than the arithmetic in the cell loops.
``cell_kernel``: the same, also allowing floating-point reassociation for the
loops over cells (sums of currents and losses), which changes results only in
the last bits and identically from run to run.

**The cache, per CPU.** numba compiles for the host CPU, and its cache index
already keys each entry by the CPU's name and features (with the signature
and the code's hash), so a node never picks another CPU's machine code by its
key. But nodes of a cluster share the checkout, so their jobs would share one
index file per function: it is rewritten whole by whoever saves last, and two
nodes that compile at once (every batch job of a cold run starts together) may
each number their data file ``.1.nbc``, leaving an index entry of one CPU over
the data of another. So the cache has a folder per CPU, named by what the key
holds, ``model/__pycache__/numba/<cpu name>-<features digest>/`` (in
``~/.cache/ebaja-powertrain/numba/`` where the checkout is read-only); nodes of
one CPU kind share theirs, and whatever they race on is compiled for them.
``NUMBA_CACHE_DIR``, when set, is the folder used instead (no CPU subfolder).

**The cache, per version of the model's code.** numba checks a cached
function against its own file only: ``timeloop._loop`` (each of its variants, ``loop_for``) compiles the battery's,
the motor's and every other module's kernels into itself, and an edit to
``battery.py`` alone would leave the cached loop running the old cell step
(numba's documented limit). So the per-CPU folder has a subfolder per digest
of every ``model/*.py`` (under ``NUMBA_CACHE_DIR`` too); an edit anywhere in
the model compiles afresh, and only the last few used subfolders are kept.

**One compile per machine.** Every batch job of a cold run starts at once, and each would compile
the loop for itself (some 40 s of CPU each, on cores they share). So the first call of a kernel in a
process (``first_call``) holds a lock file in the cache folder: the first job compiles and saves, the
others wait and then load what it saved. The lock is the kernel's own process's (``flock``): a job
killed while holding it releases it, and where the folder cannot be locked (a filesystem without
``flock``) every job compiles as before.

**Vectorised cell loops.** The isothermal cell loop (battery.advance) is written without branches or
calls so that LLVM can run it on four cells at once (AVX2), but LLVM's cost model refuses it: numba
cannot tell LLVM that two arrays never overlap (C's ``restrict``), so every pair of the loop's dozen
arrays needs a check at run time, which the model prices above the gain. Measured, the vector loop
with its checks is about twice as fast (``benchmarks/reference_run.py``). So the model's kernels are
compiled with ``VECTOR_WIDTH`` forced on LLVM (``--force-vector-width``, set for their compiles only,
``_forced_width``): the width is forced, the legality is not, and a loop that cannot be vectorised
exactly (a call, a floating-point sum in a kernel without fastmath) is compiled as before. Only the cell
kernels, compiled with fastmath, sum in another order for it, in the last bits. LLVM reports each loop
it could not vectorise at the forced width on stderr; those lines are dropped, anything else it prints
is passed on.

**A damaged cache entry** (a file cut short by a full disk or a killed copy) is
read as missing, with a warning naming it: the kernel is compiled again and
numba rewrites the entry, where numba alone fails every run on it.
"""

import contextlib
import hashlib
import logging
import os
import pickle
from types import FunctionType

try:
    import fcntl
except ImportError:  # not POSIX: no lock, every process compiles for itself
    fcntl = None

import llvmlite.binding
from numba import config, njit, types
from numba.core.caching import FunctionCache, IndexDataCacheFile
from numba.extending import intrinsic

from . import cache_folders


def cpu_key() -> str:
    """The CPU numba compiles for, as a folder name: its name (NUMBA_CPU_NAME or the host's) and a digest of
    its features (NUMBA_CPU_FEATURES or the host's), what numba's cache index keys its entries by."""
    from llvmlite import binding

    name = config.CPU_NAME or binding.get_host_cpu_name()
    features = config.CPU_FEATURES or binding.get_host_cpu_features().flatten()
    safe = "".join(ch if ch.isalnum() or ch in "-_" else "_" for ch in name) or "cpu"
    return f"{safe}-{hashlib.sha256(features.encode()).hexdigest()[:8]}"


VECTOR_WIDTH = 4  # doubles in an AVX2 register

MODEL_DIR = cache_folders.MODEL_DIR
KEEP_SOURCE_VERSIONS = 4  # cache subfolders kept per CPU: a few checkouts' worth when switching branches


def sources_key() -> str:
    """A digest of every module of the model (name and bytes): the version of the code the kernels compile."""
    digest = hashlib.sha256()
    names = []
    for folder, dirs, files in os.walk(MODEL_DIR):
        dirs[:] = [d for d in dirs if d != "__pycache__"]
        names += [os.path.relpath(os.path.join(folder, n), MODEL_DIR) for n in files if n.endswith(".py")]
    for name in sorted(names):  # every module, in subpackages too
        with open(os.path.join(MODEL_DIR, name), "rb") as f:
            digest.update(name.replace(os.sep, "/").encode() + b"\0" + f.read() + b"\0")
    return "src-" + digest.hexdigest()[:12]


def cache_dir() -> str:
    """Where the compiled kernels of this CPU and this version of the model are cached (the module's docstring)."""
    return cache_folders.versioned_folder(os.path.join("numba", cpu_key()), sources_key(), KEEP_SOURCE_VERSIONS)


# Set before any kernel below is decorated: numba picks a function's cache folder when it is defined.
# A NUMBA_CACHE_DIR of the user's gets the sources' subfolder too (the same stale loop otherwise).
user_dir = os.environ.get("NUMBA_CACHE_DIR")
if user_dir and user_dir == config.CACHE_DIR:
    config.CACHE_DIR = os.path.join(config.CACHE_DIR, sources_key())
elif not config.CACHE_DIR:
    config.CACHE_DIR = cache_dir()

# What unpickling a truncated or overwritten cache file raises ("pickle data was truncated", "Ran out of input",
# an index whose tuple is cut short).
DAMAGED_CACHE = (pickle.UnpicklingError, EOFError, ValueError, TypeError)
log = logging.getLogger("model")


class _CheckedCacheFile(IndexDataCacheFile):
    """numba's index and data files of one kernel, a damaged one read as missing: the kernel is compiled
    again and numba rewrites the entry (whole, by rename), where numba itself would fail every run on it."""

    noted: set[str] = set()  # once per file and process: numba reads the index again to save the new entry

    def _damaged(self, path: str, exc: Exception) -> None:
        if path in self.noted:
            return
        self.noted.add(path)
        log.warning(
            "numba cache: %s is damaged (%s: %s); compiling the kernel again, which rewrites it",
            path,
            type(exc).__name__,
            exc,
        )

    def _load_index(self):
        try:
            return super()._load_index()
        except DAMAGED_CACHE as exc:
            self._damaged(self._index_path, exc)
            return {}

    def _load_data(self, name):
        try:
            return super()._load_data(name)
        except DAMAGED_CACHE as exc:
            self._damaged(self._data_path(name), exc)
            return None


class _CheckedCache(FunctionCache):
    def __init__(self, py_func):
        super().__init__(py_func)
        self._cache_file.__class__ = _CheckedCacheFile


_compiling = 0  # depth of the model's compiles in progress: a kernel compiles the kernels it calls


@contextlib.contextmanager
def _forced_width():
    """The vector width forced on LLVM while a kernel of the model compiles, and LLVM's remarks on the
    loops it could not vectorise dropped from stderr (the module's docstring)."""
    global _compiling
    if _compiling:
        _compiling += 1
        try:
            yield
        finally:
            _compiling -= 1
        return
    import tempfile

    saved = os.dup(2)
    with tempfile.TemporaryFile() as caught:
        os.dup2(caught.fileno(), 2)
        llvmlite.binding.set_option("ebaja", f"--force-vector-width={VECTOR_WIDTH}")
        _compiling = 1
        try:
            yield
        finally:
            _compiling = 0
            llvmlite.binding.set_option("ebaja", "--force-vector-width=0")  # 0: LLVM's own choice again
            os.dup2(saved, 2)
            os.close(saved)
            caught.seek(0)
            rest = [line for line in caught.read().splitlines(True) if not line.startswith(b"remark: ")]
            if rest:
                os.write(2, b"".join(rest))


def _cached(**options):
    """njit(cache=True, **options), whose cache reads a damaged entry as missing (_CheckedCacheFile), compiled
    with the vector width forced (_forced_width)."""
    compile_ = njit(**options)

    def decorate(fn):
        dispatcher = compile_(fn)
        if hasattr(dispatcher, "enable_caching"):  # not a plain function (NUMBA_DISABLE_JIT)
            dispatcher._cache = _CheckedCache(dispatcher.py_func)  # what enable_caching sets, with the check
            compile_sig = dispatcher.compile

            def compile_forced(sig):
                with _forced_width():
                    return compile_sig(sig)

            dispatcher.compile = compile_forced
        return dispatcher

    return decorate


kernel = _cached(error_model="numpy")
cell_kernel = _cached(error_model="numpy", fastmath=True)
inline_cell_kernel = _cached(error_model="numpy", fastmath=True, inline="always")
inline_kernel = _cached(error_model="numpy", inline="always")


@intrinsic
def as_float(typingctx, bits):
    """The float64 whose IEEE 754 bit pattern is the int64 `bits` (a bit cast, not a conversion)."""
    if not isinstance(bits, types.Integer) or bits.bitwidth != 64:
        return None

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], context.get_value_type(types.float64))

    return types.float64(bits), codegen


COMPILE_LOCK = ".compile.lock"


@contextlib.contextmanager
def compile_lock():
    """Hold the cache folder's lock file (the module doc's "one compile per machine"); a no-op where the
    folder or the system cannot lock."""
    handle = None
    try:
        if fcntl is not None:
            handle = open(os.path.join(config.CACHE_DIR, COMPILE_LOCK), "a")  # noqa: SIM115
            fcntl.flock(handle, fcntl.LOCK_EX)
    except OSError:
        if handle is not None:
            handle.close()
        handle = None
    try:
        yield
    finally:
        if handle is not None:
            handle.close()  # closing releases the flock


def variant(fn, name: str, **constants):
    """fn compiled as a kernel under its own name, with `constants` set among its globals: one source, a
    compiled function per set of constants (a pack's step, whether it derates), which numba files in its
    cache by that name."""
    namespace = dict(fn.__globals__, **constants)
    made = FunctionType(fn.__code__, namespace, name, fn.__defaults__)
    made.__qualname__ = name
    made.__doc__ = fn.__doc__
    return kernel(made)


def first_call(dispatcher, *args):
    """dispatcher(*args), under compile_lock when this process has not yet compiled or loaded it: a
    process then compiles only what no other has saved to the cache while it waited."""
    if getattr(dispatcher, "signatures", True):  # compiled or loaded here already (or NUMBA_DISABLE_JIT)
        return dispatcher(*args)
    with compile_lock():
        return dispatcher(*args)
