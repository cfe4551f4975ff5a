"""The reproducibility check: rebuild the paper from scratch and prove it unchanged.

    python -m pipelines.repro check     # rebuild from a clean results/, compare with report/
    python -m pipelines.repro accept    # rebuild, make that the new report/ and manifest
    python -m pipelines.repro accept --add mine   # and make study `mine` part of the baseline

The committed ``report/`` is the reference and ``report/manifest.json`` holds
the sha256 of each of its files and the environment that built them (Python,
the core packages, the CPU: see provenance.environment).
The check runs the whole workflow in a scratch folder (conf/repro.yaml,
``build``) and compares file by file:

* equal bytes: nothing moved;
* different bytes: the data say what moved. A table is compared cell by
  cell (``tables/*.csv``), a figure series by series (``figures/data/*.csv``,
  the plotted data), and a side-by-side difference image is written for a
  figure (conf/repro.yaml, ``diff``).

In the baseline's own environment any difference in bytes fails the check;
in another (other package versions, another CPU) a file passes when its data
agree within the stated tolerances, since a renderer update may move pixels
and another CPU the last bits of a number, but neither may move a result.

The baseline covers the studies of conf/repro.yaml (``baseline_studies``),
recorded in the manifest. A study of conf/study/ outside it (a user's own) is
built and reported all the same (``report/user_studies.md``), but its files
are listed as not in the baseline and never fail the check, nor do they make
report/ drift from its manifest; ``accept --add <study>`` makes one part of
the baseline on purpose, ``accept --remove <study>`` takes one out.
"""

import argparse
import dataclasses
import difflib
import hashlib
import json
import math
import os
import shutil
import subprocess
import sys
from dataclasses import dataclass, field

import pandas as pd

from model.io import write_text
from model.schema import load_yaml, plain
from pipelines.core import provenance
from pipelines.core.checkout import ROOT
from pipelines.core.names import NAME as STUDY_NAME
from pipelines.core.paths import figure_data_path
from pipelines.repro import ignore
from pipelines.repro.baseline import read_baseline_studies, write_baseline_studies
from pipelines.schemas.settings import ReproSettings

MANIFEST = "manifest.json"
USER_STUDIES = "user_studies.md"  # pipelines/reporting/report.py: the studies outside the baseline, never compared
KINDS = ("study", "decision")  # what baseline_studies may name: files of conf/study/ and conf/decision/


def study_of(rel: str) -> str | None:
    """The study (or decision) a report file belongs to, or None: figures/study_<s>.png, its data,
    tables/study_<s>.*, a study's extra figures figures/study_<s>.<kind>.png (a study name has no '.'),
    and a decision's files figures/decision_<d>.png, tables/decision_<d>.* (names are unique across both)."""
    parts = rel.split("/")
    stem = os.path.splitext(parts[-1])[0].split(".")[0]
    if parts[0] not in ("figures", "tables"):
        return None
    for prefix in ("study_", "decision_"):
        if stem.startswith(prefix) and len(stem) > len(prefix):
            return stem[len(prefix) :]
    return None


def outside(rel: str, covered) -> bool:
    """Whether a report file is outside a baseline covering the studies `covered`."""
    study = study_of(rel)
    return rel == USER_STUDIES or (study is not None and study not in covered)


def covered_studies(manifest: dict) -> list[str]:
    """The studies a manifest covers; for one written before it said so, those it has files of."""
    if isinstance(manifest.get("studies"), list):
        return list(manifest["studies"])
    return sorted({s for s in map(study_of, manifest["files"]) if s})


class UnreadableFile(ValueError):
    """A file of the baseline or the rebuild that cannot be read as what it should be; names the file."""


@dataclass(frozen=True)
class Settings:
    """conf/repro.yaml, paths resolved against the project root."""

    baseline: str
    build: str
    diff: str
    skip: tuple[str, ...]
    figure_tol: tuple[float, float]  # (rel, abs)
    table_tol: tuple[float, float]
    max_listed: int
    conf_dir: str
    studies: tuple[str, ...] | None = None  # conf/repro.yaml baseline_studies (None: every study)
    numpy_disabled: tuple[str, ...] = ()  # conf/repro.yaml numpy_disabled_simd: the jobs' numpy runs without them

    def environment(self) -> dict[str, str | None]:
        """The environment the rebuild's jobs run in (this process imported numpy before the pin)."""
        return provenance.environment(self.numpy_disabled)

    @classmethod
    def load(cls, conf_dir: str = os.path.join(ROOT, "conf"), root: str = ROOT) -> "Settings":
        path = os.path.join(conf_dir, "repro.yaml")
        c = plain(load_yaml(path, ReproSettings, shown=path))  # types, bounds, unknown and missing keys

        def get(key: str):
            node = c
            for part in key.split("."):
                if not isinstance(node, dict) or part not in node:
                    raise ValueError(f"{path}: {key} is missing; expected it as in the project's conf/repro.yaml")
                node = node[part]
            return node

        def tol(key: str) -> tuple[float, float]:
            rel, abs_ = float(get(f"tolerance.{key}.rel")), float(get(f"tolerance.{key}.abs"))
            if not (rel >= 0 and abs_ >= 0):
                raise ValueError(f"{path}: tolerance.{key}={get(f'tolerance.{key}')}: expected rel >= 0 and abs >= 0")
            return rel, abs_

        def folder(key: str) -> str:
            value = get(key)
            if not isinstance(value, str) or not value:
                raise ValueError(f"{path}: {key}={value!r}: expected a folder path")
            return os.path.abspath(os.path.join(root, value))

        baseline, build, diff = folder("baseline"), folder("build"), folder("diff")
        protected = protected_folders(root, conf_dir)
        for key, where in (("baseline", baseline), ("build", build), ("diff", diff)):
            # accept replaces the baseline: it alone may be report/
            reason = misplaced(where, root, protected[2:] if key == "baseline" else [baseline, *protected])
            if reason is None:
                reason = not_a_baseline(where) if key == "baseline" else not_ours(where)
            if reason:
                raise ValueError(
                    f"{path}: {key}={get(key)!r} ({where}) {reason}; expected "
                    + (BASELINE_EXPECTED if key == "baseline" else SCRATCH_EXPECTED)
                )
        for sibling in staging_folders(baseline):
            reason = not_ours(sibling, allow_manifest=True)
            if reason:
                raise ValueError(
                    f"{path}: baseline={get('baseline')!r}: accept stages the new baseline in {sibling}, "
                    f"which {reason}; expected it absent"
                )
        if _inside(build, diff) or _inside(diff, build):
            raise ValueError(
                f"{path}: build={get('build')!r} and diff={get('diff')!r}: expected two folders "
                "apart (clearing one would delete the other)"
            )
        studies = read_baseline_studies(conf_dir)
        return cls(
            baseline,
            build,
            diff,
            tuple(c.get("skip", [])),
            tol("figure_data"),
            tol("table_cells"),
            int(get("max_listed")),
            os.path.abspath(conf_dir),
            None if studies is None else tuple(studies),
            tuple(c.get("numpy_disabled_simd", [])),
        )


# --------------------------------------------------------------------------
# scratch folders: repro deletes only what it made
#
# `build` and `diff` are emptied on every check. A path typed by mistake
# (`diff: results`, `build: .`) must not delete a teammate's results or the
# checkout, so repro clears only folders that carry its marker, which it
# writes when it creates them.

MARKER = ".pipelines-repro"
BUILT = ".pipelines-repro-built"  # written into `build` when a rebuild has finished
SCRATCH_EXPECTED = (
    f"a folder that repro creates itself (absent, or made by repro: it holds {MARKER}), "
    "outside report/, results/ and conf/, and neither the checkout nor a folder above it"
)


def _inside(path: str, folder: str) -> bool:
    """Whether `path` is `folder` or below it."""
    path, folder = os.path.realpath(path), os.path.realpath(folder)
    return path == folder or path.startswith(folder.rstrip(os.sep) + os.sep)


def protected_folders(root: str, conf_dir: str) -> list[str]:
    """Folders repro never uses as scratch: first report/ (which `accept` replaces), then results/ and conf/."""
    return (
        [os.path.join(r, "report") for r in (root, ROOT)]
        + [os.path.join(r, d) for r in (root, ROOT) for d in ("results", "conf")]
        + [os.path.abspath(conf_dir)]
    )


def misplaced(path: str, root: str, protected: list[str]) -> str | None:
    """Why `path` may not be a folder repro replaces, or None."""
    for checkout in {root, ROOT}:
        if _inside(checkout, path):
            return "is the checkout or a folder above it"
    for folder in protected:
        if _inside(path, folder):
            return f"is inside {folder}"
    return None


def not_ours(path: str, allow_manifest: bool = False) -> str | None:
    """Why an existing `path` is not a scratch folder of repro's, or None; allow_manifest: a former
    baseline (it holds a manifest) is repro's too."""
    if not os.path.lexists(path):
        return None
    if not os.path.isdir(path) or os.path.islink(path):
        return "exists and is not a folder"
    if allow_manifest and os.path.isfile(os.path.join(path, MANIFEST)):
        return None
    if not os.path.isfile(os.path.join(path, MARKER)):
        return f"exists and was not made by repro (no {MARKER} in it; delete it yourself if it is scratch)"
    return None


# `accept` replaces the baseline folder whole. A path typed by mistake (`baseline: ../victim`,
# `baseline: .git`) must not be deleted, so only a folder that is absent or holds the manifest an
# accept writes may be the baseline.
BASELINE_EXPECTED = (
    f"a report folder that `accept` made (it holds {MANIFEST}) or that does not exist yet, "
    "outside results/ and conf/, and neither the checkout nor a folder above it"
)


def not_a_baseline(path: str) -> str | None:
    """Why an existing `path` is not a baseline folder that accept may replace, or None."""
    if not os.path.lexists(path):
        return None
    if not os.path.isdir(path) or os.path.islink(path):
        return "exists and is not a folder"
    if not os.path.isfile(os.path.join(path, MANIFEST)):
        return f"exists and holds no {MANIFEST}, so it is no baseline that accept made; refusing to replace it"
    return None


def staging_folders(baseline: str) -> tuple[str, str]:
    """The folders beside the baseline that accept writes the new one into and moves the old one to."""
    stem = baseline.rstrip(os.sep)
    return stem + ".accepting", stem + ".replaced"


def fresh_scratch(path: str, key: str) -> None:
    """Empty a scratch folder repro made (or make it), marked as repro's; refuse any other folder."""
    reason = not_ours(path)
    if reason:
        raise RuntimeError(f"conf/repro.yaml: {key}: {path} {reason}; refusing to delete it")
    if os.path.exists(path):
        shutil.rmtree(path)
    os.makedirs(path)
    with open(os.path.join(path, MARKER), "w") as fh:
        fh.write("made by `python -m pipelines.repro`, which deletes and rewrites this folder\n")


# --------------------------------------------------------------------------
# manifest


def sha256(path: str) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def hashes(report_dir: str, skip: tuple[str, ...]) -> dict[str, str]:
    """Relative path -> sha256 of every file of a report folder but the manifest and `skip`."""
    out = {}
    for folder, dirs, files in os.walk(report_dir):
        dirs[:] = sorted(d for d in dirs if not d.startswith("."))
        for name in sorted(files):
            rel = os.path.relpath(os.path.join(folder, name), report_dir)
            if name.startswith(".") or rel == MANIFEST or rel in skip:
                continue
            out[rel] = sha256(os.path.join(folder, name))
    return dict(sorted(out.items()))


def differing(listed: dict[str, str], found: dict[str, str]) -> list[str]:
    """Files whose hash differs between two path -> sha256 maps, or that only one has."""
    return sorted(p for p in set(listed) | set(found) if listed.get(p) != found.get(p))


def read_manifest(report_dir: str) -> dict:
    path = os.path.join(report_dir, MANIFEST)
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no baseline manifest; create one with: python -m pipelines.repro accept")
    fix = f"restore it with `git checkout {os.path.relpath(path, ROOT)}`, or accept a new baseline"
    try:
        with open(path) as fh:
            manifest = json.load(fh)
    except (ValueError, UnicodeDecodeError) as exc:  # e.g. a truncated file
        raise UnreadableFile(f"{path}: not valid JSON ({exc}); {fix}") from None
    if not isinstance(manifest, dict) or not isinstance(manifest.get("files"), dict):
        raise UnreadableFile(f"{path}: expected a JSON object with a 'files' mapping of path to sha256; {fix}")
    return manifest


def write_manifest(
    report_dir: str, skip: tuple[str, ...], studies: list[str] | None = None, environment: dict | None = None
) -> dict:
    """The manifest of a report folder covering `studies` (default: every study it has files of), built in
    `environment` (default: this process's, provenance.environment)."""
    files = hashes(report_dir, skip)
    if studies is None:
        studies = sorted({s for s in map(study_of, files) if s})
    manifest = {
        "about": "sha256 of every table, figure, figure-data file and the report document of this folder, "
        "and the environment (packages, CPU) that built them, for the studies it covers; written by "
        "`python -m pipelines.repro accept`",
        "environment": environment or provenance.environment(),
        "built_from": provenance.code_version(),
        "studies": list(studies),
        "files": {rel: h for rel, h in files.items() if not outside(rel, studies)},
    }
    write_text(json.dumps(manifest, indent=1) + "\n", os.path.join(report_dir, MANIFEST))
    return manifest


# --------------------------------------------------------------------------
# comparing the data behind a file


def _moved(new: float, old: float, tol: tuple[float, float]) -> bool:
    if math.isnan(new) and math.isnan(old):
        return False
    rel, abs_ = tol
    return not abs(new - old) <= abs_ + rel * abs(old)


def _relative(new: float, old: float) -> str:
    return f" ({(new - old) / abs(old):+.3%})" if old and math.isfinite(old) and math.isfinite(new) else ""


def _number(text: str) -> float | None:
    try:
        return float(text) if text.strip() not in ("", "–") else math.nan
    except ValueError:
        return None


def read_csv(path: str, columns: tuple[str, ...] = (), **kwargs) -> pd.DataFrame:
    """A CSV of a report, or UnreadableFile naming it (a truncated or garbled file, missing columns)."""
    try:
        df = pd.read_csv(path, **kwargs)
    except (ValueError, UnicodeDecodeError, OSError) as exc:  # pandas' ParserError and EmptyDataError too
        raise UnreadableFile(f"{path}: not a readable CSV ({str(exc).strip()})") from None
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise UnreadableFile(f"{path}: columns {missing} are missing; expected {list(columns)}")
    return df


def read_image(path: str):
    """A PNG's RGB pixels, or UnreadableFile naming it (a truncated or corrupt file)."""
    import matplotlib.image as mpimg

    try:
        return mpimg.imread(path)[..., :3]
    except (OSError, ValueError, SyntaxError) as exc:  # PIL: "image file is truncated", "not a PNG file"
        raise UnreadableFile(f"{path}: not a readable PNG ({exc})") from None


def compare_table(old_csv: str, new_csv: str, tol: tuple[float, float]) -> list[str]:
    """One line per moved cell, named by its row (first column) and column."""
    old = read_csv(old_csv, dtype=str, keep_default_na=False)
    new = read_csv(new_csv, dtype=str, keep_default_na=False)
    if list(old.columns) != list(new.columns) or len(old) != len(new):
        return [f"shape changed: {len(old)} rows x {list(old.columns)} -> {len(new)} rows x {list(new.columns)}"]
    out = []
    for i in range(len(old)):
        row = f"row {i + 1} ({old.columns[0]}={old.iat[i, 0]})"
        for j, col in enumerate(old.columns):
            a, b = old.iat[i, j], new.iat[i, j]
            if a == b:
                continue
            x, y = _number(a), _number(b)
            if x is not None and y is not None:
                if _moved(y, x, tol):
                    out.append(f"{row}, {col}: {a or 'NaN'} -> {b or 'NaN'}{_relative(y, x)}")
            else:
                out.append(f"{row}, {col}: {a!r} -> {b!r}")
    return out


def compare_figure_data(old_csv: str, new_csv: str, tol: tuple[float, float]) -> list[str]:
    """One line per moved series: its panel, largest change and where."""
    key = ["panel", "panel_title", "series", "point"]
    old, new = (
        read_csv(p, columns=key + ["x", "y"]).fillna({"panel_title": "", "series": ""}) for p in (old_csv, new_csv)
    )
    both = old.merge(new, on=key, how="outer", suffixes=("_old", "_new"), indicator=True)
    out = []
    for (panel, title, series), g in both.groupby(key[:3], sort=False):
        where = f"panel {panel} '{title}', series '{series}'"
        if (g["_merge"] != "both").any():
            out.append(f"{where}: {(g['_merge'] != 'right_only').sum()} -> {(g['_merge'] != 'left_only').sum()} points")
            continue
        for axis in ("y", "x"):
            a, b = g[f"{axis}_old"].to_numpy(float), g[f"{axis}_new"].to_numpy(float)
            moved = [k for k in range(len(a)) if _moved(b[k], a[k], tol)]
            if moved:
                k = max(moved, key=lambda m: abs(b[m] - a[m]))
                at = f"x={g['x_old'].iat[k]:.6g}" if axis == "y" else f"point {g['point'].iat[k]}"
                out.append(
                    f"{where}: {axis} moved at {len(moved)} of {len(a)} points, most at {at}: "
                    f"{a[k]:.6g} -> {b[k]:.6g}{_relative(b[k], a[k])}"
                )
                break  # a moved x moves every y with it: say it once
    return out


def difference_image(old_png: str, new_png: str, out_png: str) -> None:
    """Baseline, rebuild and the changed pixels (red on a faded baseline), side by side."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    a, b = read_image(old_png), read_image(new_png)
    panels = [("baseline (report/)", a), ("rebuild", b)]
    if a.shape == b.shape:
        changed = np.abs(a - b).max(axis=2) > 0
        faded = 0.75 + 0.25 * a.mean(axis=2, keepdims=True).repeat(3, axis=2)
        faded[changed] = (0.85, 0.1, 0.1)
        panels.append((f"changed pixels: {changed.mean():.2%}", faded))
    fig, axes = plt.subplots(1, len(panels), figsize=(6.0 * len(panels), 6.0 * a.shape[0] / a.shape[1] + 0.6))
    for ax, (title, img) in zip(axes, panels, strict=False):
        ax.imshow(img)
        ax.set_title(title, fontsize=11)
        ax.axis("off")
    fig.suptitle(os.path.basename(old_png))
    fig.tight_layout()
    os.makedirs(os.path.dirname(out_png), exist_ok=True)
    fig.savefig(out_png, metadata={"Software": None})
    plt.close(fig)


# --------------------------------------------------------------------------
# the check


@dataclass
class Finding:
    """One figure, table or document that moved (or was only re-rendered)."""

    name: str  # "figure fig7_energy", "table table4", "README.md"
    files: list[str]
    details: list[str] = field(default_factory=list)
    fails: bool = True
    outside: bool = False  # a study the baseline does not cover: listed, never compared


@dataclass
class Comparison:
    findings: list[Finding]
    same_environment: bool
    baseline_environment: dict[str, str | None]
    n_files: int
    environment: dict[str, str | None]  # the rebuild's jobs' (Settings.environment), not this process's

    @property
    def passed(self) -> bool:
        return not any(f.fails for f in self.findings)


def artifact(rel: str) -> tuple[str, str | None]:
    """A report file's figure or table, and the file that holds its data."""
    parts = rel.split("/")
    stem = os.path.splitext(parts[-1])[0]
    if parts[0] == "figures":
        return f"figure {stem}", figure_data_path(f"figures/{stem}.png")
    if parts[0] == "tables":
        return f"table {stem}", f"tables/{stem}.csv"
    return rel, None


def changed_lines(old_path: str, new_path: str) -> list[str]:
    """The -/+ lines of a text file's diff, without context."""
    texts = []
    for path in (old_path, new_path):
        try:
            with open(path) as fh:
                texts.append(fh.read().splitlines())
        except UnicodeDecodeError as exc:
            raise UnreadableFile(f"{path}: not UTF-8 text ({exc})") from None
    diff = difflib.unified_diff(*texts, n=0, lineterm="")
    return [line for line in diff if line[:1] in "+-" and line[:3] not in ("+++", "---")]


def _data_moves(data: str, old_path: str, new_path: str, settings: Settings) -> list[str]:
    if data.startswith("figures/"):
        return compare_figure_data(old_path, new_path, settings.figure_tol)
    return compare_table(old_path, new_path, settings.table_tol)


def compare(baseline_dir: str, new_dir: str, settings: Settings, diff_dir: str | None = None) -> Comparison:
    """Every figure and table whose files differ from the manifest, and what moved in its data."""
    manifest = read_manifest(baseline_dir)
    covered = covered_studies(manifest)
    old, new = manifest["files"], hashes(new_dir, settings.skip)
    extra: dict[str, list[str]] = {}
    for rel in [r for r in new if outside(r, covered) and r not in old]:
        extra.setdefault(study_of(rel) or "", []).append(rel)
        del new[rel]
    now = settings.environment()
    same_environment = manifest.get("environment") == now
    groups: dict[str, list[str]] = {}
    for rel in differing(old, new):
        groups.setdefault(artifact(rel)[0], []).append(rel)
    findings = [
        Finding(
            f"{'decision' if all('/decision_' in f for f in files) else 'study'} {s}",
            files,
            [
                f"not in the baseline, not compared: the baseline covers {', '.join(covered) or 'no study'} "
                f"(conf/repro.yaml baseline_studies); python -m pipelines.repro accept --add {s} makes it part of it"
            ],
            fails=False,
            outside=True,
        )
        for s, files in sorted(extra.items())
        if s
    ]
    for name, files in groups.items():
        details, data_moved = [], False
        data = artifact(files[0])[1]
        for rel in files:
            if rel not in new or rel not in old:
                details.append(f"{rel}: {'not built' if rel not in new else 'not in the baseline'}")
                data_moved = True
        if data in files and data in old and data in new:
            try:
                moves = _data_moves(data, os.path.join(baseline_dir, data), os.path.join(new_dir, data), settings)
            except UnreadableFile as exc:
                moves = [f"cannot compare: {exc}"]
            details += moves or [f"bytes differ, every value of {data} within tolerance"]
            data_moved |= bool(moves)
        elif data is not None and data not in files:
            details.append(f"bytes differ, its data ({data}) are identical")
        if data is None and files[0] in old and files[0] in new:  # README.md: the tables' numbers, as text
            try:
                lines = changed_lines(os.path.join(baseline_dir, files[0]), os.path.join(new_dir, files[0]))
                details += [f"{len(lines)} changed line(s) (see the tables for the numbers)", *lines]
            except UnreadableFile as exc:
                details.append(f"cannot compare: {exc}")
                data_moved = True
        for rel in files:
            if diff_dir and rel.endswith(".png") and rel in old and rel in new:
                out = os.path.join(diff_dir, rel)
                try:
                    difference_image(os.path.join(baseline_dir, rel), os.path.join(new_dir, rel), out)
                except UnreadableFile as exc:  # a damaged image moved, whatever its data say
                    details.append(f"cannot compare: {exc}")
                    data_moved = True
                    continue
                details.append(f"difference image: {os.path.relpath(out, ROOT) if out.startswith(ROOT) else out}")
        findings.append(Finding(name, files, details, fails=data_moved or same_environment))
    if not same_environment and any(f.fails for f in findings):
        for f in findings:  # the report document repeats the tables: it moved if they did
            f.fails |= f.name == "README.md"
    order = {"figure": 0, "table": 1}
    findings.sort(key=lambda f: (f.outside, order.get(f.name.split()[0], 2), f.name))
    return Comparison(findings, same_environment, manifest.get("environment", {}), len(old), now)


def summary(c: Comparison, max_listed: int, width: int = 160) -> str:
    now = c.environment
    pkgs = (
        "the baseline's environment"
        if c.same_environment
        else (
            "another environment than the baseline's ("
            + ", ".join(
                f"{k} {c.baseline_environment.get(k)} -> {now.get(k)}"
                for k in dict.fromkeys([*c.baseline_environment, *now])
                if now.get(k) != c.baseline_environment.get(k)
            )
            + "), so files are judged on their data"
        )
    )
    lines = [f"Compared the {c.n_files} files of the baseline's manifest under {pkgs}."]
    if not c.findings:
        return "\n".join(lines + ["Every figure, table and the report are byte-identical to the baseline: PASS"])
    for f in c.findings:
        shown = f.details[:max_listed] + (
            [f"... and {len(f.details) - max_listed} more"] if len(f.details) > max_listed else []
        )
        lines.append(f"{'MOVED' if f.fails else 'extra' if f.outside else 'same '} {f.name}  [{', '.join(f.files)}]")
        lines += [f"        {d if len(d) <= width else d[: width - 3] + '...'}" for d in shown]
    failing = [f.name for f in c.findings if f.fails]
    if failing:
        lines += [
            f"FAIL: {len(failing)} of the report's figures, tables and documents moved: {', '.join(failing)}",
            "If the change is deliberate, accept it: python -m pipelines.repro accept",
        ]
    elif any(not f.outside for f in c.findings):
        lines.append("PASS: bytes differ in another environment, every value within tolerance")
    else:
        lines.append("PASS: every file of the baseline is byte-identical")
    outside_ = [f.name.split(" ", 1)[1] for f in c.findings if f.outside]
    if outside_:
        lines.append(
            f"({len(outside_)} stud{'y' if len(outside_) == 1 else 'ies'} outside the baseline, "
            f"built but not compared: {', '.join(outside_)})"
        )
    return "\n".join(lines)


def build(settings: Settings, cores: int, quiet: bool = False) -> str:
    """The whole workflow in the scratch folder from a clean results/; returns the new report folder."""
    fresh_scratch(settings.build, "build")
    cmd = [
        sys.executable,
        "-m",
        "snakemake",
        "-s",
        os.path.join(ROOT, "Snakefile"),
        "-d",
        settings.build,
        "--cores",
        str(cores),
        "--config",
        f"conf={settings.conf_dir}",
    ]
    run = subprocess.run(cmd, capture_output=quiet, text=True)
    if run.returncode != 0:
        raise RuntimeError(f"the rebuild failed (exit {run.returncode}): {' '.join(cmd)}\n{run.stderr or ''}")
    write_text(f"{' '.join(cmd)}\n", os.path.join(settings.build, BUILT))
    return os.path.join(settings.build, "report")


def last_build(settings: Settings) -> str:
    """The report folder of the last rebuild in the scratch folder (--no-rebuild); refused unless a rebuild
    finished there (a failed or interrupted one leaves a part of the report)."""
    if not os.path.isfile(os.path.join(settings.build, BUILT)):
        raise RuntimeError(
            f"--no-rebuild: {settings.build} holds no finished rebuild (no {BUILT} in it); "
            "run without --no-rebuild first"
        )
    return os.path.join(settings.build, "report")


def check(settings: Settings, cores: int = 2, rebuild: bool = True, quiet: bool = False) -> Comparison:
    covered = covered_studies(read_manifest(settings.baseline))
    if settings.studies is not None and sorted(settings.studies) != sorted(covered):
        raise RuntimeError(
            f"{os.path.join(settings.conf_dir, 'repro.yaml')}: baseline_studies={list(settings.studies)}, but "
            f"{os.path.join(settings.baseline, MANIFEST)} covers {covered}; make the baseline cover them: "
            "python -m pipelines.repro accept (or accept --add/--remove <study>)"
        )
    stale = baseline_drift(settings)
    if stale:
        raise RuntimeError(
            f"{settings.baseline} no longer matches its {MANIFEST} ({', '.join(stale[:5])}"
            f"{' ...' if len(stale) > 5 else ''}): it was rebuilt after the baseline was accepted. Restore it "
            f"with `git checkout {os.path.relpath(settings.baseline, ROOT)}`, or accept it: "
            "python -m pipelines.repro accept"
        )
    fresh_scratch(settings.diff, "diff")
    new_dir = build(settings, cores, quiet) if rebuild else last_build(settings)
    result = compare(settings.baseline, new_dir, settings, settings.diff)
    write_text(summary(result, max_listed=10**6, width=10**6) + "\n", os.path.join(settings.diff, "summary.txt"))
    return result


def baseline_drift(settings: Settings) -> list[str]:
    """Files of the baseline folder whose bytes no longer match its manifest.

    A run of the workflow in the checkout writes its studies' files into report/ too: those of a
    study the baseline does not cover (and user_studies.md) are not the baseline's, so not drift.
    """
    manifest = read_manifest(settings.baseline)
    covered = covered_studies(manifest)
    found = {
        rel: h
        for rel, h in hashes(settings.baseline, settings.skip).items()
        if rel in manifest["files"] or not outside(rel, covered)
    }
    return differing(manifest["files"], found)


def baseline_change(settings: Settings, add: list[str], remove: list[str]) -> list[str]:
    """The baseline's studies once `add` and `remove` are applied (checked against conf/study/)."""
    if settings.studies is not None:
        current = list(settings.studies)
    elif os.path.exists(os.path.join(settings.baseline, MANIFEST)):
        current = covered_studies(read_manifest(settings.baseline))
    else:
        current = []
    for name in [*add, *remove]:
        if not STUDY_NAME.fullmatch(name):
            raise ValueError(f"{name!r}: not a study name (letters, digits, _ and -)")
    for name in add:
        if not any(os.path.isfile(os.path.join(settings.conf_dir, kind, f"{name}.yaml")) for kind in KINDS):
            raise ValueError(
                f"--add {name}: no study file {os.path.join(settings.conf_dir, 'study', name + '.yaml')} nor "
                f"decision file {os.path.join(settings.conf_dir, 'decision', name + '.yaml')}"
            )
    for name in remove:
        if name not in current:
            raise ValueError(f"--remove {name}: not a study of the baseline ({', '.join(current)})")
    return [s for s in dict.fromkeys([*current, *add]) if s not in remove]


def accept(
    settings: Settings,
    cores: int = 2,
    rebuild: bool = True,
    quiet: bool = False,
    add: tuple[str, ...] = (),
    remove: tuple[str, ...] = (),
) -> dict:
    """The rebuild becomes the baseline: report/ replaced by it, and a new manifest.

    add / remove: studies the baseline is to cover from now on, or no longer: conf/repro.yaml's
    baseline_studies is rewritten first (and restored if the rebuild fails), then the rebuild
    has their README sections and the manifest their files.
    """
    repro_yaml = os.path.join(settings.conf_dir, "repro.yaml")
    if add or remove:
        if not rebuild:
            raise ValueError("--add/--remove change what the report holds: they need a rebuild (drop --no-rebuild)")
        studies = baseline_change(settings, list(add), list(remove))
        with open(repro_yaml) as fh:
            before = fh.read()
        write_baseline_studies(settings.conf_dir, studies)
        settings = dataclasses.replace(settings, studies=tuple(studies))
        try:
            new_dir = build(settings, cores, quiet)
        except BaseException:
            write_text(before, repro_yaml)
            raise
    else:
        new_dir = build(settings, cores, quiet) if rebuild else last_build(settings)
    studies = list(settings.studies) if settings.studies is not None else None
    gitignore = os.path.join(os.path.dirname(settings.baseline), ".gitignore")
    if os.path.exists(gitignore):  # a checkout: the baseline's files tracked, a user's own ignored
        ignore.write(gitignore, studies, os.path.basename(settings.baseline))
    staged, old = staging_folders(settings.baseline)
    for folder, reason in ((f, not_ours(f, allow_manifest=True)) for f in (settings.baseline, staged, old)):
        if reason and folder != settings.baseline:
            raise RuntimeError(f"{folder} {reason}; refusing to delete it")
    if not_a_baseline(settings.baseline):  # checked by Settings.load; again, as the folder may have changed since
        raise RuntimeError(f"{settings.baseline} {not_a_baseline(settings.baseline)}")
    fresh_scratch(staged, "baseline (staged)")  # marked, so that an interrupted accept leaves a folder it may clear
    shutil.copytree(new_dir, staged, dirs_exist_ok=True)
    if studies is not None:  # the baseline holds its own studies only (the next run writes the others back)
        for rel in hashes(staged, settings.skip):
            if outside(rel, studies) and rel != USER_STUDIES:
                os.remove(os.path.join(staged, rel))
    manifest = write_manifest(staged, settings.skip, studies, settings.environment())
    os.remove(os.path.join(staged, MARKER))  # its manifest marks it from now on
    # Swap by renames, so that an interruption leaves either the old or the new baseline in place.
    if os.path.exists(old):
        shutil.rmtree(old)
    replaced = os.path.exists(settings.baseline)
    if replaced:
        os.replace(settings.baseline, old)
    os.replace(staged, settings.baseline)
    if replaced:
        shutil.rmtree(old)  # the former baseline: it held a manifest (checked above)
    return manifest


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m pipelines.repro", description=__doc__.split("\n\n")[0])
    parser.add_argument("command", choices=["check", "accept"])
    parser.add_argument("--cores", type=int, default=2)
    parser.add_argument(
        "--no-rebuild", action="store_true", help="use the last rebuild in the scratch folder instead of building again"
    )
    parser.add_argument("--conf", default=os.path.join(ROOT, "conf"), help="config tree (default: conf/)")
    parser.add_argument(
        "--add",
        action="append",
        default=[],
        metavar="STUDY",
        help="accept: make this study of conf/study/ part of the baseline (repeatable)",
    )
    parser.add_argument(
        "--remove",
        action="append",
        default=[],
        metavar="STUDY",
        help="accept: take this study out of the baseline (repeatable)",
    )
    args = parser.parse_args(argv)
    if args.command == "check" and (args.add or args.remove):
        parser.error("--add and --remove go with accept")
    try:
        settings = Settings.load(args.conf)
        if args.command == "accept":
            manifest = accept(
                settings, args.cores, rebuild=not args.no_rebuild, add=tuple(args.add), remove=tuple(args.remove)
            )
            print(
                f"accepted: {len(manifest['files'])} files of {settings.baseline} and its {MANIFEST}, covering "
                f"the studies {', '.join(manifest['studies'])}; commit them"
                + (f", {os.path.join(args.conf, 'repro.yaml')} and .gitignore" if args.add or args.remove else "")
            )
            return 0
        result = check(settings, args.cores, rebuild=not args.no_rebuild)
    except (RuntimeError, FileNotFoundError, ValueError) as exc:
        print(f"repro: {exc}", file=sys.stderr)
        return 2
    print(summary(result, settings.max_listed))
    print(f"(full list: {os.path.join(settings.diff, 'summary.txt')})")
    return 0 if result.passed else 1


if __name__ == "__main__":
    sys.exit(main())
