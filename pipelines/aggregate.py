"""Rule aggregate_study: one row per point, a column per axis, then every summary figure."""

import json
from typing import Any, Dict, List

import pandas as pd

from model.io import write_parquet
from pipelines import joblog, provenance
from pipelines.plan import DAMAGED_FIX


def summary_table(summary_paths: List[str], axes: Dict[str, Dict[str, Any]]) -> pd.DataFrame:
    """Rows in the study's point order; axis columns keep the type of the values as written."""
    by_point = {}
    for path in summary_paths:
        try:
            with open(path) as fh:
                s = json.load(fh)
        except ValueError as exc:   # damaged after this run's start (see plan.remove_damaged)
            raise ValueError(f"{path}: not valid JSON ({exc}); {DAMAGED_FIX}") from None
        by_point[s["point"]] = s
    rows = []
    for point_id, values in axes.items():
        s = by_point[point_id]
        rows.append({**values, "point": point_id, **{k: v for k, v in s.items() if k not in ("study", "point")}})
    df = pd.DataFrame(rows)
    # JSON null stands for NaN: a column of nulls only is a float column, not objects.
    for col in df.columns:
        if df[col].isna().all():
            df[col] = df[col].astype(float)
    return df


def run(inputs: List[str], output: str, axes: Dict[str, Dict[str, Any]], study: str, scenario: str,
        description: str) -> None:
    df = summary_table(inputs, axes)
    axis_keys = list(next(iter(axes.values()), {}))
    write_parquet(df, output, {"study": study, "scenario": scenario, "description": description,
                               "axes": json.dumps(axis_keys), **provenance.as_metadata()})


if __name__ == "__main__":
    sm = globals()["snakemake"]
    joblog.start(sm)
    run(list(sm.input), sm.output[0], sm.params.axes, sm.wildcards.study, sm.params.scenario,
        sm.params.description)
