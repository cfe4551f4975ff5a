"""How the workflow scales with a study's size: a 2-axis grid of summaries, timed in a scratch folder.

    .venv/bin/python benchmarks/sweep_scale.py            # 10,000 points (several minutes)
    .venv/bin/python benchmarks/sweep_scale.py 400        # while developing

Builds a copy of conf/ with one more study, ``scale`` (vehicle.mass_kg x
vehicle.drag_coefficient, reference scenario, outputs: summary), and in a
scratch folder times: ``snakemake -n`` of its summary from clean, the full
run from clean with ``--cores 2``, and a no-op rerun; measures the kernel
floor (the median time of the compiled loop on the reference config, times
the points, over the cores), the ratio of the run's wall time to it, the
peak memory of a job, and the bytes on disk per point. Prints each figure
beside its target and asserts nothing: on a shared machine times move.
``--legacy`` leaves out the study keys an older checkout does not know, to
measure it the same way (``-C`` that checkout).
"""

import argparse
import math
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TARGET = "results/scale/summary.parquet"


def grid(n: int):
    """Axis lengths a x b = n, as square as n allows."""
    a = max(d for d in range(1, int(math.isqrt(n)) + 1) if n % d == 0)
    return n // a, a


def values(lo: float, hi: float, k: int):
    return ", ".join(repr(round(lo + (hi - lo) * i / max(k - 1, 1), 6)) for i in range(k))


def study_text(n: int, legacy: bool) -> str:
    a, b = grid(n)
    lines = ["description: Sweep-scale benchmark", "scenario: reference"]
    if not legacy:
        lines += ["outputs: summary", f"max_points: {n}"]
    lines += [
        "axes:",
        f"  vehicle.mass_kg: {values(240.0, 300.0, a)}",
        f"  vehicle.drag_coefficient: {values(0.5, 0.9, b)}",
    ]
    return "\n".join(lines) + "\n"


def timed(cmd, cwd):
    """Wall time, exit code, output, and the peak RSS of the largest process (/usr/bin/time -v)."""
    t0 = time.perf_counter()
    run = subprocess.run(["/usr/bin/time", "-v", *cmd], cwd=cwd, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    rss = [int(m) for m in re.findall(r"Maximum resident set size \(kbytes\): (\d+)", run.stderr)]
    return wall, run, (rss[-1] / 1024 if rss else float("nan"))


def kernel_median_s(root: str, repeats: int = 5) -> float:
    """The compiled loop alone on the reference config, in a fresh interpreter of that checkout."""
    code = (
        "import time, statistics, model\nfrom model.timeloop import run\n"
        "cfg = model.to_config(model.compose([]))\nrun(cfg)\nts = []\n"
        f"for _ in range({repeats}):\n    t = time.perf_counter(); run(cfg); ts.append(time.perf_counter() - t)\n"
        "print(statistics.median(ts))"
    )
    out = subprocess.run([sys.executable, "-c", code], cwd=root, capture_output=True, text=True, check=True)
    return float(out.stdout.strip().splitlines()[-1])


def tree_bytes(path: str) -> int:
    total = 0
    for folder, _, files in os.walk(path):
        total += sum(os.path.getsize(os.path.join(folder, f)) for f in files)
    return total


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("points", nargs="?", type=int, default=10_000)
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("-C", "--checkout", default=HERE, help="the checkout to measure (default: this one)")
    ap.add_argument("--legacy", action="store_true", help="no outputs:/max_points: keys (a checkout before them)")
    ap.add_argument("--keep", action="store_true", help="keep the scratch folder")
    args = ap.parse_args()
    root = os.path.abspath(args.checkout)
    scratch = tempfile.mkdtemp(prefix="sweep_scale_")
    conf, work = os.path.join(scratch, "conf"), os.path.join(scratch, "work")
    shutil.copytree(os.path.join(root, "conf"), conf)
    with open(os.path.join(conf, "study", "scale.yaml"), "w") as fh:
        fh.write(study_text(args.points, args.legacy))
    smk = [
        sys.executable,
        "-m",
        "snakemake",
        "-s",
        os.path.join(root, "Snakefile"),
        "-d",
        work,
        "--config",
        f"conf={conf}",
        "--cores",
        str(args.cores),
    ]
    print(
        f"sweep_scale: {args.points} points ({' x '.join(map(str, grid(args.points)))}), {args.cores} cores, "
        f"checkout {root}, scratch {scratch}",
        flush=True,
    )

    dry_s, dry, dry_rss = timed([*smk, "-n", TARGET], scratch)
    if dry.returncode != 0:
        print(dry.stdout[-3000:], dry.stderr[-3000:])
        return 1
    print(f"  snakemake -n from clean: {dry_s:.1f} s", flush=True)
    dry2_s, *_ = timed([*smk, "-n", TARGET], scratch)
    print(f"  snakemake -n again (the plan kept): {dry2_s:.1f} s; now the run from clean ...", flush=True)
    run_s, run, rss_max = timed([*smk, TARGET], scratch)
    if run.returncode != 0:
        print(run.stdout[-3000:], run.stderr[-3000:])
        return 1
    noop_s, noop, noop_rss = timed([*smk, TARGET], scratch)
    progress_lines = len(re.findall(r"points/s, ETA", run.stdout + run.stderr))
    kernel = kernel_median_s(root)
    floor = kernel * args.points / args.cores
    job_peaks = [
        float(m)
        for log_dir, _, files in os.walk(os.path.join(work, "results", "logs"))
        for f in files
        if f.endswith(".log")
        for m in re.findall(r"peak memory (\d+) MB", pathlib.Path(log_dir, f).read_text())
    ]
    peak = max(job_peaks) if job_peaks else rss_max
    disk = tree_bytes(os.path.join(work, "results", "scale"))
    logs = tree_bytes(os.path.join(work, "results", "logs"))
    meta = tree_bytes(os.path.join(work, ".snakemake"))
    jobs = len(re.findall(r"^Finished jobid", run.stdout + run.stderr, re.M)) or len(
        re.findall(r"Finished job \d+", run.stdout + run.stderr)
    )

    large = args.points >= 100_000  # issue 23's targets for 10^5 points; below, those of 10^4
    rows = [
        ("snakemake -n (from clean)", f"{dry_s:.1f} s", "<= 5 s" if large else "<= 10 s"),
        ("snakemake -n again (the plan kept)", f"{dry2_s:.1f} s", "<= 5 s" if large else ""),
        (
            "full run from clean",
            f"{run_s:.0f} s ({run_s / 60:.1f} min, {jobs} jobs)",
            "<= 45 min" if large else "<= 15 min",
        ),
        ("  progress lines shown during it", f"{progress_lines}", ""),
        ("no-op rerun", f"{noop_s:.1f} s", "<= 5 s"),
        (
            "main process peak memory (-n, no-op)",
            f"{dry_rss:.0f} MB, {noop_rss:.0f} MB ({noop_rss * 1024 / args.points:.1f} KB per point)",
            "",
        ),
        ("kernel median (reference config)", f"{kernel * 1000:.0f} ms", ""),
        ("kernel floor (median x points / cores)", f"{floor:.0f} s", ""),
        ("wall / floor", f"{run_s / floor:.2f}", "<= 2"),
        ("peak memory per job", f"{peak:.0f} MB" + (" (from job logs)" if job_peaks else " (largest process)"), ""),
        ("disk per point, results/scale", f"{disk / args.points / 1024:.2f} KB", "<= 5 KB"),
        ("  + logs and .snakemake metadata", f"{(logs + meta) / args.points / 1024:.2f} KB", ""),
    ]
    width = max(len(r[0]) for r in rows)
    for name, value, target in rows:
        print(f"{name:<{width}}  {value:<34} {('target ' + target) if target else ''}")
    print("(on a shared machine: times are upper bounds)")
    if args.keep:
        print(f"kept {scratch}")
    else:
        shutil.rmtree(scratch)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
