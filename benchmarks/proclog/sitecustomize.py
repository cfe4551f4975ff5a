"""Per-process accounting for benchmarks/paper_from_clean.py: imported by every Python process of a run whose
PYTHONPATH starts with this folder (Python imports ``sitecustomize`` at start-up), when ``EBAJA_PROCLOG`` names a
folder. At exit a process writes ``<pid>.json`` there: its command line, parent, start and end (wall clock), its
CPU time, the CPU its top-level imports took, and in a batch job the CPU of its points (model.simulate), the
first one apart (numba's compile or its cache load). Measures only; changes nothing a job computes.
"""

import os

OUT = os.environ.get("EBAJA_PROCLOG")

if OUT:
    import atexit
    import importlib.abc
    import json
    import sys
    import time

    _clock = time.process_time
    _state = {"depth": 0, "import_s": 0.0, "marks": {}, "points": []}

    def _started() -> float:
        """The process's start, wall clock: /proc/self/stat's starttime after boot."""
        try:
            with open("/proc/self/stat") as fh:
                ticks = int(fh.read().rsplit(")", 1)[1].split()[19])
            with open("/proc/uptime") as fh:
                up = float(fh.read().split()[0])
            return time.time() - up + ticks / os.sysconf("SC_CLK_TCK")
        except (OSError, ValueError, IndexError):
            return time.time()

    _start = _started()

    class _Timed(importlib.abc.Loader):
        def __init__(self, loader, name):
            self._loader, self._name = loader, name

        def create_module(self, spec):
            return self._loader.create_module(spec)

        def exec_module(self, module):
            outer = _state["depth"] == 0
            t0 = _clock()
            _state["depth"] += 1
            try:
                self._loader.exec_module(module)
            finally:
                _state["depth"] -= 1
                if outer:
                    _state["import_s"] += _clock() - t0
            if self._name == "pipelines.jobs.simulate_batch":
                _wrap_batch(module)

        def __getattr__(self, item):
            return getattr(self._loader, item)

    class _Finder(importlib.abc.MetaPathFinder):
        def find_spec(self, name, path, target=None):
            for finder in sys.meta_path:
                if finder is self or not hasattr(finder, "find_spec"):
                    continue
                spec = finder.find_spec(name, path, target)
                if spec is not None:
                    if spec.loader is not None and hasattr(spec.loader, "exec_module"):
                        spec.loader = _Timed(spec.loader, name)
                    return spec
            return None

    sys.meta_path.insert(0, _Finder())

    def _wrap_batch(module) -> None:
        run, model = module.run, module.model
        simulate = model.simulate

        def timed_simulate(*args, **kwargs):
            t0 = _clock()
            try:
                return simulate(*args, **kwargs)
            finally:
                _state["points"].append(_clock() - t0)

        def timed_run(conf_dir, study, batch, *args, **kwargs):
            _state["marks"]["run_start"] = _clock()
            _state["batch"] = f"{study}/{batch}"
            model.simulate = timed_simulate
            try:
                return run(conf_dir, study, batch, *args, **kwargs)
            finally:
                model.simulate = simulate
                _state["marks"]["run_end"] = _clock()

        module.run = timed_run

    def _write() -> None:
        times = os.times()
        doc = {
            "pid": os.getpid(),
            "ppid": os.getppid(),
            "argv": sys.argv,
            "start": _start,
            "end": time.time(),
            "cpu_s": times.user + times.system,
            "import_s": _state["import_s"],
            "marks": _state["marks"],
            "points": _state["points"],
            "batch": _state.get("batch"),
        }
        path = os.path.join(OUT, f"{os.getpid()}.json")
        with open(path + ".tmp", "w") as fh:
            json.dump(doc, fh)
        os.replace(path + ".tmp", path)

    atexit.register(_write)
