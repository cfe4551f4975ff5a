"""What the Snakefile builds: the studies, their resolved points, and the report's inputs.

Everything is read and checked once, when Snakemake parses the workflow, so
a bad study file stops the run before any job starts.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Tuple

from .studies import Study, StudyError, load, read_yaml

__all__ = ["Plan", "StudyError", "SCOPE_FIGURES", "PAPER_TABLES", "by_stem", "figure_data_path", "damage",
           "remove_damaged", "DamagedOutput", "DAMAGED_FIX"]

# The paper's seven scopes (Fig. 1 to 7) and the two extra views of the pack.
SCOPE_FIGURES = (
    "fig1_cycle", "fig2_velocity", "fig3_soc_distance", "fig4_range", "fig5_voltage",
    "fig6_torque", "fig7_energy", "current", "modules",
)
PAPER_TABLES = ("table2", "table3", "table4", "table5", "table6", "paper_comparison")


def figure_data_path(figure_path: str) -> str:
    """Where a figure's plotted data go: figures/<name>.png -> figures/data/<name>.csv"""
    folder, name = os.path.split(figure_path)
    return os.path.join(folder, "data", os.path.splitext(name)[0] + ".csv")


def by_stem(paths: List[str], prefix: str = "") -> Dict[str, str]:
    """Output files keyed by their name without folder, extension and prefix ("study_")."""
    return {os.path.splitext(os.path.basename(p))[0][len(prefix):]: p for p in paths}


# --------------------------------------------------------------------------
# damaged outputs
#
# Outputs are renamed into place whole (model/io.py), but a full disk, a copy
# or a restore can still leave a truncated file. Snakemake judges a file by
# its existence and age, so it would keep it, and every run would fail where
# it is read. The Snakefile removes damaged outputs at parse time instead,
# so their jobs run again.

POINT_OUTPUTS = ("timeseries.parquet", "summary.json", "config.yaml")
DAMAGED_FIX = "delete it and run snakemake again, which rebuilds it"


class DamagedOutput(RuntimeError):
    """A damaged output that could not be removed; the message names it and the fix."""


def damage(path: str) -> Optional[str]:
    """Why an output cannot be read, or None. Cheap: a Parquet footer, a JSON or YAML parse."""
    import pyarrow.parquet as pq
    import yaml

    try:
        if path.endswith(".parquet"):
            pq.read_metadata(path)
            return None
        with open(path) as fh:
            doc = json.load(fh) if path.endswith(".json") else yaml.safe_load(fh)
    except (OSError, ValueError, yaml.YAMLError) as exc:   # ArrowInvalid and JSONDecodeError are ValueErrors
        return str(exc).splitlines()[0] if str(exc) else type(exc).__name__
    return None if isinstance(doc, dict) else f"expected a mapping, found {type(doc).__name__}"


def remove_damaged(paths: List[str]) -> List[Tuple[str, str]]:
    """Delete the existing outputs among `paths` that cannot be read; (path, why) of each."""
    removed = []
    for path in paths:
        why = damage(path) if os.path.isfile(path) else None
        if why is None:
            continue
        try:
            os.remove(path)
        except OSError as exc:
            raise DamagedOutput(f"{path}: a damaged output ({why}) that cannot be removed ({exc.strerror}); "
                             "delete it by hand and run snakemake again") from None
        removed.append((path, why))
    return removed


def _read(path: str) -> Dict[str, Any]:
    return read_yaml(path) or {}


@dataclass(frozen=True)
class Plan:
    conf_dir: str
    studies: Dict[str, Study]
    configs: Dict[str, Dict[str, str]]   # study -> point id -> resolved config YAML
    published: Dict[str, Any]
    report: Dict[str, Any]

    @classmethod
    def load(cls, conf_dir: str) -> "Plan":
        studies, configs = load(conf_dir)
        published_path = os.path.join(conf_dir, "published.yaml")
        report_path = os.path.join(conf_dir, "report.yaml")
        published, report = _read(published_path), _read(report_path)
        ref = report.get("reference_study")
        if ref not in studies:
            raise StudyError(f"{report_path}: reference_study={ref!r} is not a study in conf/study/")
        if studies[ref].axes:
            raise StudyError(f"{report_path}: reference_study={ref!r} must have no axes (one point)")
        for name, table in published.get("tables", {}).items():
            if table["study"] not in studies:
                raise StudyError(
                    f"{published_path}: tables.{name}.study={table['study']!r} is not a study in conf/study/"
                )
            if table["axis"] not in studies[table["study"]].axes:
                raise StudyError(
                    f"{published_path}: tables.{name}.axis={table['axis']!r} is not an axis of "
                    f"conf/study/{table['study']}.yaml"
                )
        return cls(conf_dir, studies, configs, published, report)

    # ---- paths -------------------------------------------------------------

    def point_files(self, study: str, filename: str) -> List[str]:
        return [f"results/{study}/{p.id}/{filename}" for p in self.studies[study].points]

    def results(self) -> List[str]:
        """Every point output and study summary the plan builds (relative to the working directory)."""
        out = []
        for name in self.studies:
            out += [f for filename in POINT_OUTPUTS for f in self.point_files(name, filename)]
            out.append(f"results/{name}/summary.parquet")
        return out

    @property
    def reference(self) -> str:
        return self.report["reference_study"]

    def scenarios(self) -> Dict[str, str]:
        """Scenario name -> its description, for the scenarios the studies use."""
        out = {}
        for name in sorted({s.scenario for s in self.studies.values()}):
            doc = _read(os.path.join(self.conf_dir, "scenario", f"{name}.yaml"))
            out[name] = (doc.get("scenario") or {}).get("description", "")
        return out

    def paper_table_inputs(self) -> Dict[str, str]:
        """The study summaries behind Tables 2 to 6 and the headline comparison."""
        names = {t["study"] for t in self.published["tables"].values()}
        names |= {h["study"] for h in self.published["headline"]} | {self.reference}
        return {n: f"results/{n}/summary.parquet" for n in sorted(names)}

    def axes(self, study: str) -> Dict[str, Dict[str, Any]]:
        """Point id -> axis values, for a study's summary table."""
        return {p.id: dict(p.values) for p in self.studies[study].points}

    # ---- sampled and sensitivity studies (pipelines/designs.py) --------------

    @property
    def reported(self) -> Dict[str, Study]:
        """The studies of the paper rebuild (rule all, report/); `in_report: false` ones run when named."""
        return {n: s for n, s in self.studies.items() if s.in_report}

    def sensitivity_studies(self, reported_only: bool = False) -> List[str]:
        pool = self.reported if reported_only else self.studies
        return [n for n, s in pool.items() if s.design is not None and s.design.method is not None]
