"""Validation against a measured test: conf/validation/<name>.yaml -> results/validation/<name>/summary.json.

A validation file names a measured test (its file and format, a thermocouple file if there is one),
the cell parameter set and thermal set, and the arrangement (a cell: 1S1P; a module: its series
groups and cells in parallel). The measured current is replayed through the model (model/replay.py:
the pack's own cell step) from each rested discharge: the state at its start is the measured one
(each series group's SOC from its rested voltage on the cell's OCV table, the measured temperature),
the current on a 1 s grid is the measured one held between samples, and it runs on past the measured
end until the model reaches the cut-off, for the charge it delivers.

The error measure: the time-weighted RMSE of terminal voltage on a 1 s grid, from the start of each
discharge to the measured cut-off, averaged over the file's rested discharges; the largest error over
them; capacity_error_ah, the model's charge to the cut-off less the measured charge; the same RMSE of
the mean cell temperature against the mean of the cell's thermocouples; for modules, the pack voltage's
RMSE (through the test's pack channel: pipelines/measurement/groups.py) and each series group's.

A diagnostic beside them, ``capacity_matched``: the capacity scale at which the model delivers the measured
charge to the cut-off, and the same errors there. It fits nothing the other figures use; it splits the
error into what a capacity (a cell older or younger than the fitted one, a test started from another SOC
than its rested voltage reads) accounts for and what the dynamics leave.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.optimize import brentq

from model import calibration, measured, replay
from model.io import write_parquet, write_text
from model.schema import ConfigError, load_yaml, required, schema_field
from pipelines.core.checkout import ROOT

GRID_S = 1.0  # the error measure's grid
MATCH_SCALE_TOLERANCE = 1e-4  # capacity_matched: the scale to 0.01 %, 3 mAh of the Leaf cell's 30.5 Ah


@dataclass
class MeasuredFile:
    path: str = required("the file, relative to the project root")
    format: str = required("its format, a file of conf/measured/format/")


@dataclass
class Arrangement:
    modules_in_series: int = required("modules in series", ge=1)
    cells_in_series: int = required("series groups per module", ge=1)
    cells_in_parallel: int = required("cells per group", ge=1)


@dataclass
class ValidationSettings:
    name: str = required("label: results/validation/<name>/")
    description: str = required("what test this is")
    data: MeasuredFile = required("the measured test")
    thermocouples: MeasuredFile | None = schema_field(None, "its thermocouple file, if any")
    cell: str = required("the cell parameter set, a file of conf/battery/cell/")
    thermal: str = required("the thermal set, a file of conf/battery/thermal/")
    arrangement: Arrangement = required("series groups and cells in parallel")
    groups: str | None = schema_field(None, "the fitted group differences, a file of conf/validation/groups/ (modules)")
    cutoff_v: float = required("the test's discharge cut-off: a group's (a cell's) voltage", gt=0)
    rest_min_s: float = required("a discharge after a rest this long is a rested one, and compared", gt=0)
    overrun_s: float = required("the model runs on past the measured cut-off at most this long", ge=0)
    fits_groups: bool = schema_field(False, "this test is the one its groups file is fitted from (rule fit_groups)")
    resistance_prior_mv: float = schema_field(
        0.0,
        "the group fit's pull of each group's resistance scale toward the HPPC cell's (1): a deviation of"
        " e (in log of the scale) costs as much as e x this many mV of rms residual; 0 leaves it free",
        ge=0,
    )
    first_discharge_soc: float | None = schema_field(
        None,
        "replay the file's first discharge, which follows no logged rest, from this SOC (where the test's"
        " protocol left the cell), instead of its rested discharges; unset: the rested ones",
        ge=0,
        le=1,
    )
    group_resistance: str = schema_field(
        "per_group",
        "what the group fit gives each group's resistance scale: per_group (its own, fitted to its voltage) or"
        " common (one scale for the module's cells, fitted to every group at once: one slow test pins the level"
        " of the long-time polarisation, not how the groups differ in it)",
        choices=("per_group", "common"),
    )
    capacity_reference: str = schema_field(
        "test",
        "the level of the group fit's capacity scales: test (the fitted test's own, so it delivers its charge)"
        " or cell (their mean is the calibrated cell's: the test gives only how the groups differ, since one"
        " test cannot tell a group's capacity from the module's state on its day)",
        choices=("test", "cell"),
    )


def load(path: str) -> ValidationSettings:
    return load_yaml(path, ValidationSettings)


def _yaml_names(folder: str) -> list[str]:
    if not os.path.isdir(folder):
        return []
    return sorted(n[: -len(".yaml")] for n in os.listdir(folder) if n.endswith(".yaml"))


def plan(conf_dir: str) -> dict[str, dict]:
    """What the workflow builds of conf/validation/ and conf/calibration/: each file's inputs, read when the
    Snakefile is parsed (a bad file stops the run there, naming it). Data files and formats come back as
    absolute paths (data named relative to the project root), so the rules use them as they are."""
    from pipelines.measurement import calibration

    out = {"calibrations": {}, "validations": {}, "group_fits": {}}
    for name in _yaml_names(os.path.join(conf_dir, "calibration")):
        c = calibration.load(os.path.join(conf_dir, "calibration", f"{name}.yaml"))
        files = [h.path for h in c.hppc] + [c.thermal.cycler.path, c.thermal.thermocouples.path]
        formats = {c.format, c.thermal.cycler.format, c.thermal.thermocouples.format}
        out["calibrations"][c.name] = {"file": name, "data": _abs_all(files), "formats": _format_paths(formats)}
    for name in _yaml_names(os.path.join(conf_dir, "validation")):
        v = load(os.path.join(conf_dir, "validation", f"{name}.yaml"))
        files = [v.data.path] + ([v.thermocouples.path] if v.thermocouples else [])
        formats = {v.data.format} | ({v.thermocouples.format} if v.thermocouples else set())
        out["validations"][name] = {
            "data": _abs_all(files),
            "formats": _format_paths(formats),
            "cell": v.cell,
            "thermal": v.thermal,
            "groups": v.groups,
        }
        if v.fits_groups and v.groups:
            out["group_fits"][v.groups] = {
                "validation": name,
                "data": _abs_all(files),
                "formats": _format_paths(formats),
                "cell": v.cell,
            }
    return out


def _abs(path: str) -> str:
    return path if os.path.isabs(path) else os.path.join(ROOT, path)


def _abs_all(paths) -> list[str]:
    return [_abs(p) for p in paths]


def format_path(name: str) -> str:
    return os.path.join(ROOT, "conf", "measured", "format", f"{name}.yaml")


def _format_paths(names) -> list[str]:
    return [format_path(n) for n in sorted(names)]


def conf_dir_of(settings_path: str) -> str:
    """The config tree a conf/<kind>/<name>.yaml belongs to."""
    return os.path.dirname(os.path.dirname(os.path.abspath(settings_path)))


def read_measured(f: MeasuredFile) -> measured.MeasuredTest:
    fmt = measured.load_format(format_path(f.format))
    return measured.read(_abs(f.path), fmt)


def battery_config(v: ValidationSettings, groups: dict | None, conf_dir: str | None = None):
    """The validated BatteryConfig of the test's arrangement, cell and thermal sets, and group differences."""
    import model
    from model.configure import to_config

    a = v.arrangement
    over = [
        f"battery/cell={v.cell}",
        f"battery/thermal={v.thermal}",
        f"battery.modules_in_series={a.modules_in_series}",
        f"battery.cells_in_series={a.cells_in_series}",
        f"battery.cells_in_parallel={a.cells_in_parallel}",
        f"battery.wiring_resistance_ohm={groups['pack_series_resistance_ohm'] if groups else 0.0}",
        f"battery.cell_voltage_min_v={v.cutoff_v}",
        # a replay drives no vehicle: its mass budget counts the arrangement's cells, not the paper's 320
        f"vehicle.mass_includes_cells={a.modules_in_series * a.cells_in_series * a.cells_in_parallel}",
    ]
    if groups and groups.get("coolant_conductance_w_per_k") is not None:
        over.append(f"battery.thermal.coolant_conductance_w_per_k={float(groups['coolant_conductance_w_per_k'])!r}")
    if groups:
        for key in ("group_capacity_scale", "group_resistance_scale", "group_soc_offset"):
            over.append(f"battery.spread.{key}=[{','.join(repr(float(x)) for x in groups[key])}]")
    return to_config(model.compose(over, conf_dir)).battery


def rested_discharges(test: measured.MeasuredTest, rest_min_s: float) -> list[tuple[int, int]]:
    """(row before the discharge, its last row) of each discharge step that follows a rest of rest_min_s."""
    rr = calibration.runs(test)
    out = []
    for k in range(1, len(rr)):
        s, _e = rr[k]
        ps, pe = rr[k - 1]
        if test.mode[s] == 1 and test.mode[ps] == 0 and test.time_s[pe - 1] - test.time_s[ps] >= rest_min_s:
            out.append((s - 1, _e - 1))
    return out


def discharges(
    test: measured.MeasuredTest, v: ValidationSettings
) -> tuple[measured.MeasuredTest, list[tuple[int, int]]]:
    """The test and the (row before, last row) of each discharge v compares: its rested ones, or with
    first_discharge_soc its first, behind a rest row put where its current began (one sample interval before
    its first row: each row's current is the one since the row before), with no voltage (none was logged) and
    the first row's temperatures (a sample later)."""
    if v.first_discharge_soc is None:
        return test, rested_discharges(test, v.rest_min_s)
    if test.mode[0] != 1:
        raise ConfigError(
            f"{v.data.path}: line {test.lines[0]} is not a discharge; expected first_discharge_soc only for a file"
            " that starts in its first discharge"
        )

    def before(x, fill):
        """x behind one row of fill (None: a copy of its first row)."""
        if x is None:
            return None
        first = x[:1] if fill is None else np.full((1, *x.shape[1:]), fill, dtype=x.dtype)
        return np.concatenate([first, x])

    start_s = test.time_s[0] - (test.time_s[1] - test.time_s[0])
    padded = dataclasses.replace(
        test,
        time_s=np.r_[start_s, test.time_s],
        current_a=np.r_[0.0, test.current_a],
        voltage_v=before(test.voltage_v, np.nan),
        step=before(test.step, test.step[0] - 1),
        mode=np.r_[0, test.mode],
        group_voltage_v=before(test.group_voltage_v, np.nan),
        temperature_k=before(test.temperature_k, None),
        lines=np.r_[0, test.lines],
    )
    first_end = calibration.runs(test)[0][1]  # the first run's end; its last row is first_end in padded
    return padded, [(0, first_end)]


def ocv_table_at(b, temperature_k: float) -> tuple[np.ndarray, np.ndarray]:
    """(SOC breakpoints, OCV) the model's cell has at this temperature: its 2-D table read as the lumped
    model reads it (linear in T, held beyond the range), or its 1-D table when isothermal."""
    soc = np.asarray(b.cell.soc, float)
    if b.thermal.model != "lumped":
        return soc, np.asarray(b.cell.ocv_v, float)
    table = np.asarray(b.cell.ocv_v_by_temperature, float)
    t_bp = np.asarray(b.cell.temperature_k, float)
    return soc, np.array([np.interp(temperature_k, t_bp, row) for row in table])


def soc_from_rest(b, voltage_v: float, temperature_k: float) -> float:
    """The SOC at which the model's cell has this open-circuit voltage at this temperature (0 to 1)."""
    soc, ocv = ocv_table_at(b, temperature_k)
    return float(np.clip(np.interp(voltage_v, ocv, soc), 0.0, 1.0))


def time_weighted_rmse(t: np.ndarray, err: np.ndarray) -> float:
    """RMSE of err sampled on the uniform grid t (each sample stands for one grid step), over the samples
    where it is known (a grid point before a test's first logged row has no measurement)."""
    err = np.asarray(err)
    return math.sqrt(float(np.mean(err[np.isfinite(err)] ** 2)))


def replay_discharge(b, test, start: int, end: int, v: ValidationSettings, groups: dict | None, tc=None):
    """Model and measurement of one rested discharge on the 1 s grid, and its charges to the cut-off."""
    t0, t1 = test.time_s[start], test.time_s[end]
    grid = np.arange(t0, t1 + v.overrun_s + GRID_S / 2, GRID_S)
    inside = grid <= t1
    row = np.clip(np.searchsorted(test.time_s, grid, side="left"), start + 1, end)  # the sample that ends there
    current = test.current_a[row]
    th = b.thermal
    if tc is not None:
        window = (tc.time_s >= t0) & (tc.time_s <= t1)
        t_init = float(np.interp(t0, tc.time_s, tc.temperature_k.mean(axis=1)))
        coolant = float(tc.ambient_k[window].mean()) if tc.ambient_k is not None else t_init
    elif test.temperature_k is not None:
        t_init = coolant = float(test.temperature_k[start].mean())
    else:
        t_init, coolant = th.initial_temperature_k, th.coolant_temperature_k
    # the state at the start: each group's SOC from its rested voltage, each test's own (not the fit's)
    if v.first_discharge_soc is not None:
        socs = [v.first_discharge_soc] * (1 if test.group_voltage_v is None else test.group_voltage_v.shape[1])
    elif test.group_voltage_v is not None:
        socs = [soc_from_rest(b, vg, t_init) for vg in test.group_voltage_v[start]]
    else:
        socs = [soc_from_rest(b, test.voltage_v[start], t_init)]
    base = float(np.mean(socs))
    spread = b.spread
    if test.group_voltage_v is not None:
        spread = dataclasses.replace(spread, group_soc_offset=[float(x - base) for x in socs])
    bb = dataclasses.replace(
        b,
        soc_initial=base,
        spread=spread,
        thermal=dataclasses.replace(th, initial_temperature_k=t_init, coolant_temperature_k=coolant),
    )
    r = replay.replay(bb, grid, current)
    meas_v = np.interp(grid[inside], test.time_s[start : end + 1], test.voltage_v[start : end + 1])
    lowest = r.group_voltage_v.min(axis=1)
    hit = np.flatnonzero(lowest <= v.cutoff_v)
    q_model = float(r.charge_ah[hit[0]]) if hit.size else math.nan
    q_meas = float(np.sum(np.diff(test.time_s[start : end + 1]) * test.current_a[start + 1 : end + 1]) / 3600.0)
    out = {
        "time_s": grid[inside] - t0,
        "current_a": current[inside],
        "model_v": r.pack_voltage_v[inside],
        "measured_v": meas_v,
        "model_temperature_k": r.temperature_k[inside],
        "q_model_ah": q_model,
        "q_measured_ah": q_meas,
        "model_groups_v": r.group_voltage_v[inside],
        "first_model_group": int(np.argmin(r.group_voltage_v[hit[0]])) if hit.size else -1,
    }
    if test.group_voltage_v is not None:
        out["measured_groups_v"] = np.column_stack(
            [np.interp(grid[inside], test.time_s[start : end + 1], g) for g in test.group_voltage_v[start : end + 1].T]
        )
        out["first_measured_group"] = int(np.argmin(test.group_voltage_v[end]))
        if groups:  # the pack channel: the groups' sum less its offset (the interconnects are the wiring)
            out["model_v"] = out["model_v"] - groups["pack_offset_v"]
    if tc is not None:
        out["measured_temperature_k"] = np.interp(grid[inside], tc.time_s, tc.temperature_k.mean(axis=1))
    elif test.temperature_k is not None:
        out["measured_temperature_k"] = np.interp(grid[inside], test.time_s, test.temperature_k.mean(axis=1))
    return out


def summarise(runs: list[dict], is_module: bool, has_temperature: bool) -> dict:
    """The summary's figures from the replayed discharges (see the module doc)."""
    rmse = [time_weighted_rmse(r["time_s"], r["model_v"] - r["measured_v"]) for r in runs]
    out: dict = {
        "discharges": len(runs),
        "voltage_rmse_mv": 1e3 * float(np.mean(rmse)),
        "voltage_max_error_mv": 1e3 * max(float(np.nanmax(np.abs(r["model_v"] - r["measured_v"]))) for r in runs),
        "voltage_rmse_mv_per_discharge": [1e3 * x for x in rmse],
        "capacity_error_ah": float(np.mean([r["q_model_ah"] - r["q_measured_ah"] for r in runs])),
        "measured_capacity_ah": float(np.mean([r["q_measured_ah"] for r in runs])),
        "model_capacity_ah": float(np.mean([r["q_model_ah"] for r in runs])),
        "repeatability_mv": _repeatability(runs),
    }
    if has_temperature:
        out["temperature_rmse_k"] = float(
            np.mean(
                [time_weighted_rmse(r["time_s"], r["model_temperature_k"] - r["measured_temperature_k"]) for r in runs]
            )
        )
    if is_module:
        out["pack_voltage_rmse_mv"] = out["voltage_rmse_mv"]
        groups = np.mean(
            [
                [time_weighted_rmse(r["time_s"], d) for d in (r["model_groups_v"] - r["measured_groups_v"]).T]
                for r in runs
            ],
            axis=0,
        )
        out["group_voltage_rmse_mv"] = [1e3 * float(x) for x in groups]
        out["first_group_to_cutoff_model"] = f"A{runs[0]['first_model_group'] + 1}"
        out["first_group_to_cutoff_measured"] = f"A{runs[0]['first_measured_group'] + 1}"
    return out


def _repeatability(runs: list[dict]) -> float | None:
    """RMSE between each measured discharge and the first, on their common time (mV); None for one."""
    if len(runs) < 2:
        return None
    ref = runs[0]
    vals = []
    for r in runs[1:]:
        n = min(r["time_s"].size, ref["time_s"].size)
        vals.append(time_weighted_rmse(r["time_s"][:n], r["measured_v"][:n] - ref["measured_v"][:n]))
    return 1e3 * float(np.mean(vals))


def load_groups(v: ValidationSettings, conf_dir: str) -> dict | None:
    if not v.groups:
        return None
    from model.schema import read_yaml

    path = os.path.join(conf_dir, "validation", "groups", f"{v.groups}.yaml")
    if not os.path.isfile(path):
        raise ConfigError(f"groups={v.groups}: no file {path}; expected the rule fit_groups's output")
    return read_yaml(path)


def with_capacity_scale(b, scale: float):
    """b with every cell's capacity times scale (the spread, the tables and the rest as they are)."""
    return dataclasses.replace(b, cell=dataclasses.replace(b.cell, capacity_ah=b.cell.capacity_ah * scale))


def capacity_matched(b, test, found, v: ValidationSettings, groups: dict | None, tc, is_module: bool) -> dict:
    """The capacity scale whose replays deliver, on average, the measured charge to the cut-off, and the
    errors there (see the module doc). A model that does not reach the cut-off within overrun_s counts as
    delivering more than measured, so the root stays bracketed."""

    done: dict[float, list[dict]] = {}  # brentq evaluates the bracket's ends again, and the root is summarised

    def replays(scale):
        if scale not in done:
            done[scale] = [replay_discharge(with_capacity_scale(b, scale), test, s, e, v, groups, tc) for s, e in found]
        return done[scale]

    def excess_ah(scale):
        q = [r["q_model_ah"] - r["q_measured_ah"] for r in replays(scale)]
        return math.inf if any(math.isnan(x) for x in q) else float(np.mean(q))

    lo, hi = 0.97, 1.03
    for _ in range(8):  # widen until the measured charge is bracketed: +-3 %, then +-9 %, ... up to +-45 %
        if excess_ah(lo) < 0.0 < excess_ah(hi):
            break
        checked = (lo, hi)
        lo, hi = max(lo - 0.03 * 2, 0.5), min(hi + 0.03 * 2, 1.5)
    else:
        raise ConfigError(
            f"{v.data.path}: no capacity scale from {checked[0]:g} to {checked[1]:g} delivers the measured charge "
            f"to the cut-off {v.cutoff_v:g} V; expected a cell whose capacity is within 45 % of {v.cell}'s"
        )
    scale = brentq(excess_ah, lo, hi, xtol=MATCH_SCALE_TOLERANCE)
    s = summarise(replays(scale), is_module, False)
    out = {"scale": scale}
    for key in ("voltage_rmse_mv", "voltage_max_error_mv", "capacity_error_ah", "group_voltage_rmse_mv"):
        if key in s:
            out[key] = s[key]
    return out


def validate(v: ValidationSettings, conf_dir: str) -> tuple[dict, pd.DataFrame]:
    groups = load_groups(v, conf_dir)
    b = battery_config(v, groups, conf_dir)
    test = read_measured(v.data)
    tc = read_measured(v.thermocouples) if v.thermocouples else None
    test, found = discharges(test, v)
    if not found:
        raise ConfigError(f"{v.data.path}: no discharge after a rest of {v.rest_min_s:g} s to validate against")
    runs = [replay_discharge(b, test, s, e, v, groups, tc) for s, e in found]
    is_module = test.group_voltage_v is not None
    summary = summarise(runs, is_module, tc is not None or test.temperature_k is not None)
    summary["capacity_matched"] = capacity_matched(b, test, found, v, groups, tc, is_module)
    summary["name"] = v.name
    summary["data"] = v.data.path
    summary["cell"] = v.cell
    frames = []
    for k, r in enumerate(runs):
        df = pd.DataFrame(
            {
                "discharge": k + 1,
                "time_s": r["time_s"],
                "current_a": r["current_a"],
                "measured_v": r["measured_v"],
                "model_v": r["model_v"],
                "model_temperature_k": r["model_temperature_k"],
                "measured_temperature_k": r.get("measured_temperature_k", np.full(r["time_s"].size, np.nan)),
            }
        )
        if is_module:
            for g in range(r["model_groups_v"].shape[1]):
                df[f"model_group_{g + 1}_v"] = r["model_groups_v"][:, g]
                df[f"measured_group_{g + 1}_v"] = r["measured_groups_v"][:, g]
        frames.append(df)
    return summary, pd.concat(frames, ignore_index=True)


def calibration_rounded(x):
    from pipelines.measurement.calibration import rounded

    return rounded(x)


def run(validation_path: str, conf_dir: str, summary_out: str, traces_out: str) -> None:
    v = load(validation_path)
    summary, traces = validate(v, conf_dir)
    write_parquet(traces, traces_out)
    write_text(json.dumps(calibration_rounded(summary), indent=1, sort_keys=True) + "\n", summary_out)
