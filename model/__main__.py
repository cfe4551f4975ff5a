"""Hydra app: ``python -m model [overrides]``.

Writes into Hydra's run directory (``hydra.run.dir=DIR`` sets it):
``timeseries.parquet`` (the resolved config in its metadata, key
``model.config``), ``summary.json`` and, with ``sim.record_cells=true``,
``cells.parquet``.
"""

from __future__ import annotations

import logging
import os
import sys

import hydra
from hydra.core.hydra_config import HydraConfig
from hydra.errors import HydraException
from omegaconf import DictConfig, OmegaConf

from . import ConfigError, RunCheckError, columns, simulate
from .analytics import objective_value
from .config import register
from .configure import compose, refuse_moved, to_config, with_value
from .io import write_json, write_parquet
from .schema import check_encoding

log = logging.getLogger("model")
CONF_DIR = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "conf")
# Folders of conf/ that are not groups of a run: the pipeline's studies, decisions and measured tests.
NOT_RUN_GROUPS = ("study", "decision", "calibration", "validation", "measured")


def run_groups(conf_dir: str = CONF_DIR) -> dict[str, list[str]]:
    """The config groups a single run chooses from, with their options: every folder of conf/ holding
    YAML files (battery/cell nested), less the pipeline's and the schemas' own (schema_*)."""
    out = {}
    for folder, dirs, files in os.walk(conf_dir):
        dirs[:] = sorted(d for d in dirs if d not in ("data", "common"))  # data files; bases other files include
        group = os.path.relpath(folder, conf_dir).replace(os.sep, "/")
        if group == "." or group.split("/")[0] in NOT_RUN_GROUPS:
            continue
        options = sorted(f[:-5] for f in files if f.endswith(".yaml") and not f.startswith("schema_"))
        if options:
            out[group] = options
    return out


def help_text(conf_dir: str = CONF_DIR) -> str:
    lines = [
        "python -m model [group=option ...] [key=value ...]: one run of the model (see docs/running.md).",
        "",
        "Config groups (choose with group=option; conf/config.yaml names the defaults):",
    ]
    lines += [f"  {g}: {', '.join(opts)}" for g, opts in run_groups(conf_dir).items()]
    lines += [
        "",
        "Any key: key=value (vehicle.mass_kg=285); the whole composed config: --cfg job;",
        "Hydra's own options (sweeps with -m, run dirs, logging): --hydra-help.",
    ]
    return "\n".join(lines)


@hydra.main(config_path=CONF_DIR, config_name="config", version_base=None)
def main(cfg: DictConfig) -> float:
    """Run one config; return its objective (a summary figure, conf/config.yaml objective), for a sweeper."""
    out = HydraConfig.get().runtime.output_dir
    try:
        c = to_config(cfg)  # a missing or bad value named first, before the probe below reads the config
        # the objective's key is checked on a one-step run first, so that a typo costs milliseconds, not the run
        probe = with_value(with_value(c, "sim.duration_s", c.sim.dt_s), "sim.output_dt_s", c.sim.dt_s)
        objective_value(simulate(probe).summary, cfg.objective.key, cfg.objective.direction)
        result = simulate(c)
    except ConfigError as exc:
        log.error("invalid configuration: %s", exc)
        sys.exit(2)
    except RunCheckError as exc:
        log.error("%s", exc)
        sys.exit(3)
    meta = {"model.config": OmegaConf.to_yaml(cfg, resolve=True)}
    write_parquet(result.timeseries, os.path.join(out, "timeseries.parquet"), meta)
    if result.cells is not None:
        write_parquet(result.cells, os.path.join(out, "cells.parquet"), meta)
    write_json(result.summary, os.path.join(out, "summary.json"))
    s = result.summary
    per_km = f"{s['specific_energy_wh_per_km']:.1f} Wh/km" if s["moved"] else "did not move"
    event = {k: s[k] for k in columns.event(result.raw.config)}
    # An event drives at full demand, not after a trace: its "tracking error" is the trace's speed, no failure.
    rms, top = s["speed_error_rms_kmh"], s["speed_error_max_kmh"]
    tracking = "" if event else f", tracking rms {rms:.2f} km/h (max {top:.2f})"
    log.info(
        "%.0f s, %.3f km: %.4f kWh (%s), SOC %.4f -> %.4f, linear range %.2f -> %.2f km%s",
        s["duration_s"],
        s["distance_km"],
        s["energy_kwh"],
        per_km,
        s["soc_initial"],
        s["soc_final"],
        s["range_linear_km_initial"],
        s["range_linear_km_final"],
        tracking,
    )
    if event:  # the scenario is an event: its figures
        log.info(
            "%s: %s",
            cfg.scenario.event,
            ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}" for k, v in event.items()),
        )
    if result.estimates is not None:  # battery/estimator=ekf: each estimator's SOC error, worst module
        log.info(
            "SOC estimation: Coulomb counting rms %.4f (max %.4f), EKF rms %.4f (max %.4f)",
            s["soc_error_rms_cc"],
            s["soc_error_max_cc"],
            s["soc_error_rms_ekf"],
            s["soc_error_max_ekf"],
        )
    log.info("wrote %s", out)
    value = objective_value(result.summary, cfg.objective.key, cfg.objective.direction)
    log.info("objective %s (%s): %.6g", cfg.objective.key, cfg.objective.direction, value)
    return value


if __name__ == "__main__":
    if "--help" in sys.argv[1:] or "-h" in sys.argv[1:]:  # Hydra's would offer schema_* and study files too
        print(help_text())
        sys.exit(0)
    register()
    try:
        refuse_moved(a for a in sys.argv[1:] if not a.startswith("-"))  # before Hydra's "Could not override"
        check_encoding(CONF_DIR)  # Hydra reads conf/ itself, and its UnicodeDecodeError names no file
        if not any(a.startswith("-") for a in sys.argv[1:]):  # one run, no sweep and no flag of Hydra's
            # a bad key or option named as the Python API names it, not by Hydra's "Could not override"
            compose([a for a in sys.argv[1:] if not a.lstrip("+~").startswith(("hydra.", "hydra/"))])
    except (ConfigError, HydraException) as exc:  # Hydra's own (a bad value's type, a sweep without -m)
        print(f"invalid configuration: {exc}", file=sys.stderr)
        sys.exit(2)  # as main() exits on a bad config, whichever check found it
    main()
