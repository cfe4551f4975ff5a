"""Rule aggregate_study: one row per point, a column per axis, then every summary figure."""

import json

import pandas as pd

from model.io import write_parquet
from pipelines.core import provenance
from pipelines.core.paths import DAMAGED_FIX

# Columns of a batch file that say how a row was computed, not what: kept in the batch files.
BATCH_ONLY = ("config_base", "config_digest")


def read_batch(path: str) -> pd.DataFrame:
    try:
        return pd.read_parquet(path)
    except (OSError, ValueError) as exc:  # damaged after this run's start (see plan.remove_damaged)
        raise ValueError(f"{path}: not a readable batch table ({str(exc).splitlines()[0]}); {DAMAGED_FIX}") from None


def summary_table(batch_paths: list[str], points: list[str], axes: list[str]) -> pd.DataFrame:
    """Rows in the study's point order; axis columns first, keeping the type of the values as written."""
    frames = [read_batch(p) for p in batch_paths]
    df = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame({"point": []})
    missing = sorted(set(points) - set(df["point"]))
    if missing:
        raise ValueError(
            f"{batch_paths[0] if batch_paths else 'no batch'}...: the batches hold no row for point "
            f"{missing[0]} (of {len(missing)} missing); {DAMAGED_FIX}"
        )
    df = df.set_index("point").loc[points].reset_index()
    first = [a for a in axes if a in df.columns] + ["point"]
    df = df[first + [c for c in df.columns if c not in first and c not in BATCH_ONLY]]
    # A column of nulls only (e.g. no run reached cut-off) is a float column, not objects.
    for col in df.columns:
        if df[col].isna().all():
            df[col] = df[col].astype(float)
    return df


def run(
    inputs: list[str], output: str, points: list[str], axes: list[str], study: str, scenario: str, description: str
) -> None:
    df = summary_table(inputs, points, axes)
    write_parquet(
        df,
        output,
        {
            "study": study,
            "scenario": scenario,
            "description": description,
            "axes": json.dumps(axes),
            **provenance.as_metadata(),
        },
    )
