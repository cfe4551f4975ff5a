"""Rule provenance: report/provenance.md, the code and packages behind every result.

Read from the ``provenance`` key that every Parquet output carries in its
metadata (a batch's table, pipelines/jobs/simulate_batch.py, carries its points'),
so it names the commit that computed each number, which need not be the commit
that last ran Snakemake (an unchanged point is not rerun).
"""

import json
from collections import defaultdict

from model.io import read_metadata, write_text
from pipelines.core import provenance
from pipelines.core.paths import DAMAGED_FIX

HEADER = """\
# Provenance

Which code and which packages computed the results behind this report, read
from the `provenance` key of each Parquet file's metadata:

```python
json.loads(pyarrow.parquet.read_schema(path).metadata[b"provenance"])
```

This is the one file of `report/` that the reproducibility check skips, and
the one not committed: a commit id differs from build to build, while every
table and figure must not.
"""


def read_provenance(path: str) -> dict:
    """The provenance of one Parquet output; a damaged file is named, with the fix."""
    try:
        return json.loads(read_metadata(path)[provenance.KEY])
    except (OSError, ValueError, KeyError) as exc:  # pyarrow's ArrowInvalid is a ValueError
        raise ValueError(f"{path}: no readable provenance ({exc}); {DAMAGED_FIX}") from None


def _short(commit) -> str:
    return commit[:12] if commit else "not a git checkout"


def build(records: dict[str, dict]) -> str:
    """records: output path -> its provenance."""
    by_code: dict[tuple, list[str]] = defaultdict(list)
    by_packages: dict[str, list[str]] = defaultdict(list)
    for path, p in sorted(records.items()):
        c = p["code"]
        tree = {True: "modified", False: "clean", None: "unknown"}[c["git_dirty"]]
        by_code[(_short(c["git_commit"]), tree, c["model_digest"][:12])].append(path)
        by_packages[json.dumps(p["packages"], sort_keys=True)].append(path)
    out = [HEADER, "## Code", "", "| git commit | tracked files | model/ digest | outputs |", "|---|---|---|---|"]
    out += [f"| `{commit}` | {tree} | `{digest}` | {len(paths)} |" for (commit, tree, digest), paths in by_code.items()]
    out += ["", "## Packages", ""]
    sets = [json.loads(k) for k in by_packages]
    names = list(sets[0]) if sets else []
    out += [
        "| package | "
        + " | ".join(f"set {i + 1} ({len(v)} outputs)" for i, v in enumerate(by_packages.values()))
        + " |",
        "|---|" + "---|" * len(sets),
    ]
    out += [f"| {name} | " + " | ".join(str(s.get(name)) for s in sets) + " |" for name in names]
    cpus = sorted({json.dumps(p.get("cpu", {}), sort_keys=True) for p in records.values()})
    out += ["", "## CPU", "", "| machine | model | numba target (llvm_cpu) |", "|---|---|---|"]
    out += [
        "| {machine} | {cpu} | {llvm_cpu} |".format(**{"machine": None, "cpu": None, "llvm_cpu": None, **json.loads(c)})
        for c in cpus
    ]
    if len(by_code) > 1 or len(sets) > 1:
        out += ["", "## Per output", "", "| output | git commit | packages |", "|---|---|---|"]
        keys = list(by_packages)
        for path, p in sorted(records.items()):
            key = json.dumps(p["packages"], sort_keys=True)
            out.append(f"| `{path}` | `{_short(p['code']['git_commit'])}` | set {keys.index(key) + 1} |")
    return "\n".join(out) + "\n"


def run(batches: list[str], summaries: list[str], output: str) -> None:
    """Rule provenance: report/provenance.md from the batch tables' and the summaries' metadata."""
    paths = [*batches, *summaries]
    write_text(build({p: read_provenance(p) for p in paths}), output)
