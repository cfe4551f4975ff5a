"""Benchmark: the whole paper from clean, where its time goes, and its simulation floor (issue 23, item 3).

    .venv/bin/python benchmarks/paper_from_clean.py [--checkout DIR] [--cores 2] [--keep]

Makes a fresh clone of this checkout's HEAD (or uses ``--checkout DIR``, a clone with its own ``.venv`` and
no ``results/``), installs it in its own venv as the README says (not timed), and runs the README's
``snakemake --cores 2`` there, timed: the numba cache is empty, as on a fresh machine. Every Python process of
the run records its CPU time, the CPU of its imports and, in a batch job, of each point
(benchmarks/proclog/sitecustomize.py). It prints:

- the run's wall time and CPU time, and the load average before and after;
- per rule: jobs, wall, CPU of the rule scripts, of their imports, and of the jobs' own Snakemake processes;
- the batch jobs: start-up (imports and planning before the first point), the first point (numba's compile,
  or its cache load), the other points, and the rest (writing);
- the simulation floor: the batch jobs' points' CPU time (the simulations themselves, the compile left out)
  divided by the cores, and the run's wall time against it and against 120 s;
- the critical path: the jobs still running in the last part of the run, and the core-seconds left idle.

Figures are printed, not asserted; the machine may be shared, so the load average is printed beside them.
"""

from __future__ import annotations

import argparse
import collections
import glob
import json
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PROCLOG = os.path.join(ROOT, "benchmarks", "proclog")
SCRIPT = re.compile(r"\.snakemake/scripts/tmp[^/]*?\.(\w+)\.py$")
TARGET_S = 120.0
TARGET_RATIO = 1.25


def load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def clone(dest: str) -> None:
    subprocess.run(["git", "clone", "-q", "--no-hardlinks", ROOT, dest], check=True)
    subprocess.run([sys.executable, "-m", "venv", os.path.join(dest, ".venv")], check=True)
    pip = os.path.join(dest, ".venv", "bin", "pip")
    subprocess.run([pip, "install", "-q", "-c", "requirements.lock", "-e", "."], cwd=dest, check=True)


def run(checkout: str, cores: int, logdir: str) -> tuple[float, float]:
    env = dict(os.environ, EBAJA_PROCLOG=logdir)
    env["PYTHONPATH"] = PROCLOG + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    env.pop("NUMBA_CACHE_DIR", None)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.time()
    with open(os.path.join(logdir, "snakemake.log"), "w") as out:
        code = subprocess.run(
            [os.path.join(checkout, ".venv", "bin", "snakemake"), "--cores", str(cores)],
            cwd=checkout,
            env=env,
            stdout=out,
            stderr=subprocess.STDOUT,
        ).returncode
    wall = time.time() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if code:
        raise SystemExit(f"snakemake failed ({code}); see {os.path.join(logdir, 'snakemake.log')}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def read(logdir: str) -> list[dict]:
    procs = []
    for path in glob.glob(os.path.join(logdir, "[0-9]*.json")):  # one per process, named by its pid
        with open(path) as fh:
            procs.append(json.load(fh))
    return procs


def classify(procs: list[dict]) -> None:
    """Each process's ``kind``: a rule script (``rule``), a job's own Snakemake, the main Snakemake, or other."""
    by_pid = {p["pid"]: p for p in procs}
    for p in procs:
        cmd = " ".join(p["argv"])
        m = next((SCRIPT.search(a) for a in p["argv"] if SCRIPT.search(a)), None)
        if m:
            p["kind"], p["rule"] = "script", m.group(1)
        elif "snakemake" in cmd and "--target-jobs" in cmd:
            p["kind"] = "job snakemake"
            rules = re.search(r"--target-jobs\s+'?([\w-]+):", cmd)
            p["rule"] = rules.group(1) if rules else "?"
        elif "snakemake" in cmd:
            p["kind"], p["rule"] = "main snakemake", "-"
        else:
            p["kind"], p["rule"] = "other", "-"
    for p in procs:  # a script's job: its parent's rule, when the parent is a job's Snakemake
        parent = by_pid.get(p["ppid"])
        if p["kind"] == "script" and parent is not None and parent["kind"] == "job snakemake":
            parent["rule"] = p["rule"]


def table(rows: list[list], header: list[str]) -> str:
    cells = [header, *[[f"{c:.1f}" if isinstance(c, float) else str(c) for c in r] for r in rows]]
    widths = [max(len(r[i]) for r in cells) for i in range(len(header))]
    fmt = lambda r: "  ".join(c.rjust(w) if i else c.ljust(w) for i, (c, w) in enumerate(zip(r, widths, strict=True)))  # noqa: E731
    return "\n".join([fmt(cells[0]), fmt(["-" * w for w in widths]), *map(fmt, cells[1:])])


def report(procs: list[dict], wall: float, cpu: float, cores: int, t0: float) -> None:
    classify(procs)
    per_rule = collections.defaultdict(lambda: collections.Counter())
    for p in procs:
        if p["kind"] == "script":
            c = per_rule[p["rule"]]
            c["jobs"] += 1
            c["script"] += p["cpu_s"]
            c["imports"] += p["import_s"]
            c["wall"] += p["end"] - p["start"]
        elif p["kind"] == "job snakemake":
            per_rule[p["rule"]]["snakemake"] += p["cpu_s"] - 0.0
    main = [p for p in procs if p["kind"] == "main snakemake"]
    rows = sorted(
        ([r, c["jobs"], c["wall"], c["script"], c["imports"], c["snakemake"]] for r, c in per_rule.items()),
        key=lambda r: -(r[3] + r[5]),
    )
    total = ["all rules", *[sum(r[i] for r in rows) for i in range(1, 6)]]
    print(table([*rows, total], ["rule", "jobs", "wall s", "script CPU s", "of it imports", "job Snakemake CPU s"]))
    # a job's own Snakemake's CPU includes its script's? no: os.times() counts the process itself only
    print(f"main Snakemake process: {sum(p['cpu_s'] for p in main):.1f} s CPU (planning, scheduling)")
    print()

    batches = [p for p in procs if p["kind"] == "script" and p["rule"].startswith("simulate_batch")]
    startup = sum(p["marks"].get("run_start", 0.0) for p in batches)
    first = sum(p["points"][0] for p in batches if p["points"])
    rest = sum(sum(p["points"][1:]) for p in batches)
    allcpu = sum(p["cpu_s"] for p in batches)
    npoints = sum(len(p["points"]) for p in batches)
    slowest_first = max((p["points"][0] for p in batches if p["points"]), default=0.0)
    print(f"batch jobs: {len(batches)}, {npoints} points, {allcpu:.1f} s CPU of their scripts:")
    print(f"  start-up before the first point (imports, plan file): {startup:.1f} s")
    print(f"  first point of each job (numba compile or cache load): {first:.1f} s (the longest {slowest_first:.1f} s)")
    print(f"  the other points: {rest:.1f} s")
    print(f"  after the points (writing) and exit: {allcpu - startup - first - rest:.1f} s")
    # a first point's own simulation is about the job's median point; the remainder is numba's
    medians = []
    for p in batches:
        if len(p["points"]) > 1:
            others = sorted(p["points"][1:])
            medians.append((p["points"][0], others[len(others) // 2]))
    floor_cpu = (
        rest
        + sum(min(f, m) for f, m in medians)
        + sum(p["points"][0] for p in batches if len(p["points"]) == 1 and p["points"][0] < 5.0)
    )
    print(f"  the simulations themselves (points' CPU, the first point counted at its job's median): {floor_cpu:.1f} s")
    print(f"  so numba's compile and cache loads, the first points' excess: {first + rest - floor_cpu:.1f} s")
    studies = collections.defaultdict(list)
    for p in batches:
        studies[(p.get("batch") or "?/?").split("/")[0]].append(p)
    print()
    rows = []
    for name, jobs in studies.items():
        pts = [t for p in jobs for t in p["points"][1:]] or [t for p in jobs for t in p["points"]]
        median = sorted(pts)[len(pts) // 2] if pts else 0.0
        longest = max(p["cpu_s"] for p in jobs)
        n = sum(len(p["points"]) for p in jobs)
        rows.append([name, len(jobs), n, sum(p["cpu_s"] for p in jobs), longest, median])
    rows.sort(key=lambda r: -r[3])
    print(table(rows, ["study", "batch jobs", "points", "CPU s", "longest job CPU s", "median point CPU s"]))
    floor = floor_cpu / cores
    print()
    print(f"whole paper from clean: {wall:.1f} s wall, {cpu:.1f} s CPU of all ({len(procs)} Python processes)")
    met = "met" if wall <= TARGET_S else "not met"
    print(f"  target: <= {TARGET_S:.0f} s wall                -> {wall:.1f} s ({met})")
    print(f"  simulation floor: {floor_cpu:.1f} s CPU / {cores} cores = {floor:.1f} s")
    ratio = wall / floor if floor else float("inf")
    met = "met" if ratio <= TARGET_RATIO else "not met"
    print(f"  target: <= {TARGET_RATIO}x the floor            -> {ratio:.2f}x ({met})")
    print()

    # what ran in the last part of the run, and the cores left idle
    jobs = [p for p in procs if p["kind"] == "script"]
    busy = sum(p["end"] - p["start"] for p in jobs)
    print(f"core-seconds: {cores * wall:.0f} available, {busy:.0f} in rule scripts, {cpu:.0f} CPU in all")
    tail = sorted(jobs, key=lambda p: p["end"])[-8:]
    print("the last jobs to end (start, end in s after the run started, rule):")
    for p in tail:
        name = os.path.basename(next(a for a in p["argv"] if SCRIPT.search(a)))
        print(f"  {p['start'] - t0:7.1f} {p['end'] - t0:7.1f}  {p['end'] - p['start']:6.1f} s  {p['rule']} ({name})")
    longest = sorted(jobs, key=lambda p: p["start"] - p["end"])[:6]
    print("the longest jobs (wall s, CPU s, rule, points):")
    for p in longest:
        print(f"  {p['end'] - p['start']:6.1f} {p['cpu_s']:6.1f}  {p['rule']}  {len(p['points']) or ''}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--checkout", help="a clone with its own .venv and no results/ (default: a fresh clone)")
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--keep", action="store_true", help="keep the fresh clone and the process logs")
    ap.add_argument("--logs", help="report on the process logs of an earlier run (its folder) instead of running")
    args = ap.parse_args()
    if args.logs:
        procs = read(args.logs)
        try:
            with open(os.path.join(args.logs, "run.json")) as fh:
                meta = json.load(fh)
        except FileNotFoundError:  # a run stopped before its end: its processes' records alone
            t0, t1 = min(p["start"] for p in procs), max(p["end"] for p in procs)
            print(f"no run.json: a partial run, {len(procs)} processes; wall and CPU from their records")
            meta = {"wall": t1 - t0, "cpu": sum(p["cpu_s"] for p in procs), "cores": args.cores, "t0": t0}
        report(procs, meta["wall"], meta["cpu"], meta["cores"], meta["t0"])
        return
    work = tempfile.mkdtemp(prefix="paper_from_clean.")
    try:
        checkout = args.checkout or os.path.join(work, "clone")
        if not args.checkout:
            print(f"cloning {ROOT} (HEAD) to {checkout} and installing its venv (not timed) ...", flush=True)
            clone(checkout)
        if os.path.isdir(os.path.join(checkout, "results")) and any(
            e != "README.md" for e in os.listdir(os.path.join(checkout, "results"))
        ):
            raise SystemExit(f"{checkout}/results/ holds results: the run would not be from clean")
        logdir = os.path.join(work, "proclog")
        os.makedirs(logdir)
        print(f"load average before: {load()}", flush=True)
        t0 = time.time()
        wall, cpu = run(checkout, args.cores, logdir)
        print(f"load average after:  {load()}")
        with open(os.path.join(logdir, "run.json"), "w") as fh:
            json.dump({"wall": wall, "cpu": cpu, "cores": args.cores, "t0": t0}, fh)
        report(read(logdir), wall, cpu, args.cores, t0)
    finally:
        if args.keep:
            print(f"kept: {work}")
        else:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
