"""Where numba caches the compiled kernels: a folder per CPU (model/jit.py), so nodes of a cluster that
share the checkout but not a CPU never share a cache index."""

import os
import shutil
import subprocess
import sys

import pytest

from model import cache_folders, jit, timeloop
from tests.helpers import ROOT


def test_the_kernels_are_cached_in_a_folder_named_by_the_cpu_numba_compiles_for():
    from llvmlite import binding

    key = jit.cpu_key()
    assert key.startswith(binding.get_host_cpu_name() + "-") and os.sep not in key
    assert jit.config.CACHE_DIR.endswith(os.path.join(key, jit.sources_key())) or os.environ.get("NUMBA_CACHE_DIR")
    path = timeloop.loop_for(False, False)._cache._cache_path  # the folder numba chose when the kernel was defined
    assert path.startswith(jit.config.CACHE_DIR + os.sep)


def _cache_dir(**env):
    code = "import model.jit as j; print(j.config.CACHE_DIR)"
    run = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, env={**os.environ, **env}, check=True
    )
    return run.stdout.strip()


def test_another_cpu_gets_another_cache_folder_and_numba_cache_dir_is_used_with_the_sources_subfolder(tmp_path):
    mine = _cache_dir()
    other = _cache_dir(NUMBA_CPU_NAME="generic")  # numba then compiles for a generic x86-64 / aarch64 CPU
    assert other != mine and os.path.basename(os.path.dirname(other)).startswith("generic-")
    assert _cache_dir(NUMBA_CACHE_DIR=str(tmp_path)) == str(tmp_path / jit.sources_key())


def _model_copy(tmp_path, monkeypatch):
    for name in os.listdir(jit.MODEL_DIR):
        if name.endswith(".py"):
            with open(os.path.join(jit.MODEL_DIR, name), "rb") as f:
                (tmp_path / name).write_bytes(f.read())
    monkeypatch.setattr(jit, "MODEL_DIR", str(tmp_path))


def test_an_edit_to_any_model_module_gets_the_kernels_a_new_cache_folder(tmp_path, monkeypatch):
    # numba checks a cached kernel against its own file only, and the loop compiles battery.py's into itself
    _model_copy(tmp_path, monkeypatch)
    before = jit.sources_key()
    assert jit.sources_key() == before
    battery = tmp_path / "battery.py"
    battery.write_bytes(battery.read_bytes() + b"\n# an edit\n")
    assert jit.sources_key() != before


def test_only_the_newest_source_versions_are_kept_in_a_cpu_folder(tmp_path):
    for n in range(jit.KEEP_SOURCE_VERSIONS + 3):
        folder = tmp_path / f"src-{n:012d}"
        folder.mkdir()
        os.utime(folder, (1_000_000 + n, 1_000_000 + n))
    (tmp_path / "unrelated").mkdir()
    cache_folders.prune(str(tmp_path), "src-000000000000", jit.KEEP_SOURCE_VERSIONS)
    left = sorted(p.name for p in tmp_path.iterdir())
    newest = [f"src-{n:012d}" for n in range(4, jit.KEEP_SOURCE_VERSIONS + 3)]
    assert left == ["src-000000000000", *newest, "unrelated"]


KERNEL = "from model.jit import kernel\n\n\n@kernel\ndef twice(x):\n    return 2.0 * x\n"


def _run_kernel(folder, cache):
    """A fresh process that calls a cached kernel of model.jit's (module kmod in folder): its stderr."""
    run = subprocess.run(
        [sys.executable, "-c", "import kmod; assert kmod.twice(3.0) == 6.0"],
        capture_output=True,
        text=True,
        cwd=folder,
        env={**os.environ, "NUMBA_CACHE_DIR": str(cache)},
    )
    assert run.returncode == 0, run.stderr
    return run.stderr


@pytest.fixture(scope="module")
def compiled_kernel(tmp_path_factory):
    """A folder with kmod.py and a cache its kernel was compiled into (each test damages a copy of the cache:
    numba finds a cached kernel by its source file's path, which the copies share)."""
    folder = tmp_path_factory.mktemp("kernel")
    (folder / "kmod.py").write_text(KERNEL)
    assert _run_kernel(folder, folder / "cache") == ""  # compiles and caches
    return folder


@pytest.mark.parametrize("suffix", [".nbi", ".nbc"])
def test_a_truncated_cache_file_is_compiled_again_with_a_warning_and_rewritten(compiled_kernel, tmp_path, suffix):
    cache = tmp_path / "cache"
    shutil.copytree(compiled_kernel / "cache", cache)
    (entry,) = [p for p in cache.rglob("kmod.twice-*") if p.suffix == suffix]
    size = entry.stat().st_size
    entry.write_bytes(entry.read_bytes()[:20])  # a full disk, a killed copy
    warned = _run_kernel(compiled_kernel, cache)
    assert warned.count(f"numba cache: {entry} is damaged (") == 1, warned
    assert "compiling the kernel again, which rewrites it" in warned, warned
    assert entry.stat().st_size == size  # rewritten whole
    assert _run_kernel(compiled_kernel, cache) == ""  # read from the cache again


def _held_lock():
    import fcntl

    from numba import config

    handle = open(os.path.join(config.CACHE_DIR, jit.COMPILE_LOCK), "a")  # noqa: SIM115
    fcntl.flock(handle, fcntl.LOCK_EX)
    return handle


def test_a_kernels_first_call_waits_for_another_process_compiling_into_the_cache():
    import threading

    import numba

    fresh = numba.njit(lambda x: x + 1.0)  # never compiled: its first call takes the lock
    held = _held_lock()  # another open file description: it excludes this process's first_call as another's
    done = []
    worker = threading.Thread(target=lambda: done.append(jit.first_call(fresh, 1.0)))
    worker.start()
    worker.join(0.5)
    waited = not done
    held.close()
    worker.join(60)
    assert waited and done == [2.0]


def test_a_kernel_already_compiled_here_is_called_without_the_lock():
    import numba

    compiled = numba.njit(lambda x: x * 2.0)
    compiled(1.0)
    import threading

    held = _held_lock()
    done = []
    worker = threading.Thread(target=lambda: done.append(jit.first_call(compiled, 3.0)))
    worker.start()
    worker.join(10)
    before_release = list(done)
    held.close()
    worker.join(60)
    assert before_release == [6.0]


@pytest.mark.parametrize("lumped", [False, True])
@pytest.mark.parametrize("two_rc", [False, True])
def test_each_kind_of_pack_gets_a_loop_of_its_own_with_only_its_step(lumped, two_rc):
    from model import battery

    loop = timeloop.loop_for(lumped, two_rc)
    names = {timeloop.loop_for(a, b).py_func.__name__ for a in (False, True) for b in (False, True)}
    assert len(names) == 4  # four cache entries, never one overwritten by another variant
    assert loop.py_func.__globals__["PACK_STEP"] is battery.pack_step_for(lumped, two_rc)
    assert loop.py_func.__globals__["LUMPED"] is lumped
    assert loop.py_func.__code__ is timeloop._loop.__code__  # one source
