"""Rule simulate_point: run the core model on one point's resolved config.

Writes the point's timeseries (its config in the Parquet metadata, key
``model.config``, and its provenance, key ``provenance``), its summary (the core's headline figures, the analytic
design figures and the range to cut-off) and the config as YAML.
"""

import math
from typing import Any, Dict

from omegaconf import OmegaConf

import model
from model import design
from model.io import write_json, write_parquet, write_text
from pipelines import joblog, provenance


def point_summary(result: model.Result) -> Dict[str, Any]:
    s = dict(result.summary)
    s.update(design.figures(result.raw.config))
    # Only a run that reached the pack's cut-off measures the range.
    s["range_to_cutoff_km"] = s["distance_km"] if s["cutoff"] else math.nan
    return s


def run(config_yaml: str, timeseries: str, summary: str, config: str, study: str, point: str) -> None:
    result = model.simulate(OmegaConf.create(config_yaml))
    write_parquet(result.timeseries, timeseries, {"model.config": config_yaml, "study": study, "point": point,
                                                  **provenance.as_metadata()})
    write_json({"study": study, "point": point, **point_summary(result)}, summary)
    write_text(config_yaml, config)


if __name__ == "__main__":
    sm = globals()["snakemake"]
    joblog.start(sm)
    run(sm.params.config, sm.output.timeseries, sm.output.summary, sm.output.config,
        sm.wildcards.study, sm.wildcards.point)
