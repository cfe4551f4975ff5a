"""Rule calibrate_cell: a cell parameter set fitted from HPPC tests, written where battery.cell=<name> finds it.

A calibration file (conf/calibration/<name>.yaml) names the HPPC files and their format, the test
temperatures, the SOC grid of the tables, and the cycler and thermocouple files the heat is fitted
from. The rule writes conf/battery/cell/<name>.yaml (the 2-D tables, SOC x T, that the lumped thermal
model reads; the capacity), conf/battery/thermal/<name>.yaml (heat capacity, conductance to ambient)
and results/calibration/<name>/fit.json (every pulse's parameters with their 95 % confidence intervals,
residuals and the 2-RC alternative, and the files and pulses they came from); the fit: model/calibration.py.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import asdict, dataclass

import numpy as np

from model import calibration, measured
from model.io import write_text
from model.schema import load_yaml, required, schema_field
from pipelines.core.checkout import ROOT


@dataclass
class HppcFile:
    path: str = required("the HPPC file, relative to the project root")
    temperature_k: float = required("its chamber temperature: the tables' temperature breakpoint", gt=200, lt=400)


@dataclass
class MeasuredFile:
    path: str = required("the file, relative to the project root")
    format: str = required("its format, a file of conf/measured/format/")


@dataclass
class ThermalSource:
    cycler: MeasuredFile = required("the cycler record of the test (current, voltage)")
    thermocouples: MeasuredFile = required("its thermocouples (cell surface channels, ambient)")


@dataclass
class CalibrationSettings:
    name: str = required("the cell parameter set written: conf/battery/cell/<name>.yaml")
    description: str = required("what cell, from what tests")
    source: str = required("the data's citation")
    format: str = required("the HPPC files' format, a file of conf/measured/format/")
    hppc: list[HppcFile] = required("the HPPC files, one per temperature")
    capacity_temperature_k: float = required("capacity_ah is the one the HPPC at this temperature delivers")
    window: str = required(
        "sequence: each pulse to the next (pulse, regen, the rest after the low-current discharge) | "
        "relaxation: the pulse and its own rest only",
        choices=("sequence", "relaxation"),
    )
    pulse_current_a: float = required("a discharge of at least this current is a pulse", gt=0)
    pulse_max_s: float = required("... lasting at most this", gt=0)
    rest_min_s: float = required("... after a rest of at least this (its end: an OCV point)", gt=0)
    soc_grid: list[float] = required("SOC breakpoints of the written tables, 0 to 1")
    voltage_nominal_v: float = required("the cell's nominal voltage (datasheet)", gt=0)
    mass_kg: float = required("the cell's mass (datasheet)", gt=0)
    thermal: ThermalSource = required("the test the heat capacity and conductance are fitted from")
    rc_branches: int = schema_field(
        1,
        "RC branches of the written cell: 1 (R1, tau1) or 2 (also R2, tau2: the pulses' second-order fits)",
        choices=(1, 2),
    )
    rc2_pays_rel: float = required(
        "a second RC branch is offered where it cuts the pulses' median residual by more than this share", gt=0, lt=1
    )


def load(path: str) -> CalibrationSettings:
    return load_yaml(path, CalibrationSettings)


def _abs(path: str) -> str:
    return path if os.path.isabs(path) else os.path.join(ROOT, path)


def _format(name: str) -> measured.MeasuredFormat:
    return measured.load_format(os.path.join(ROOT, "conf", "measured", "format", f"{name}.yaml"))


def fit(c: CalibrationSettings) -> dict:
    """Every number of the cell set and its provenance, from the files c names."""
    fmt = _format(c.format)
    fits = []
    for h in sorted(c.hppc, key=lambda h: h.temperature_k):
        test = measured.read(_abs(h.path), fmt)
        fits.append(
            calibration.fit_temperature(
                test,
                h.temperature_k,
                c.window,
                c.pulse_current_a,
                c.pulse_max_s,
                c.rest_min_s,
                h.path,
                c.rc_branches,
            )
        )
    tables = calibration.tables_on_grid(fits, c.soc_grid, c.rc_branches)
    temps = [f.temperature_k for f in fits]
    at = min(range(len(temps)), key=lambda m: abs(temps[m] - c.capacity_temperature_k))
    thermal = fit_heat(c, fits, tables, at)
    pulses = [asdict(p) for f in fits for p in f.pulses]
    med_1 = float(np.median([p["residual_rms_mv"] for p in pulses]))
    med_2 = float(np.median([p["rms_2rc_mv"] for p in pulses]))
    return {
        "name": c.name,
        "capacity_ah": fits[at].capacity_ah,
        "capacity_ah_by_temperature": {f"{f.temperature_k:g}": f.capacity_ah for f in fits},
        "temperature_k": temps,
        "soc": list(c.soc_grid),
        "tables": {k: v.tolist() for k, v in tables.items()},
        "column": at,
        "thermal": asdict(thermal),
        "pulses": pulses,
        "second_rc": {
            "median_rms_1rc_mv": med_1,
            "median_rms_2rc_mv": med_2,
            "pays": bool(med_2 < (1.0 - c.rc2_pays_rel) * med_1),
            "threshold_rel": c.rc2_pays_rel,
        },
        "files": [h.path for h in c.hppc] + [c.thermal.cycler.path, c.thermal.thermocouples.path],
        "window": c.window,
        "rc_branches": c.rc_branches,
    }


def fit_heat(c: CalibrationSettings, fits, tables, column: int) -> calibration.ThermalFit:
    """C and h from the thermal test: q = i (OCV - v) on the thermocouples' clock, SOC counted from full."""
    cyc = measured.read(_abs(c.thermal.cycler.path), _format(c.thermal.cycler.format))
    tc = measured.read(_abs(c.thermal.thermocouples.path), _format(c.thermal.thermocouples.format))
    q = calibration.discharged_ah(cyc)
    cap = fits[column].capacity_ah
    # SOC 1 at the end of each charge; before the first, from the first rest voltage on the OCV table
    ocv = calibration.ocv_curve(np.asarray(c.soc_grid), tables["ocv_v"][:, column])
    soc = np.empty(q.size)
    ref_q, ref_soc = 0.0, float(np.clip(np.interp(cyc.voltage_v[0], ocv(c.soc_grid), c.soc_grid), 0, 1))
    for n in range(q.size):
        if n and cyc.mode[n - 1] == -1 and cyc.mode[n] != -1:
            ref_q, ref_soc = q[n - 1], 1.0
        soc[n] = ref_soc - (q[n] - ref_q) / cap
    heat = cyc.current_a * (ocv(np.clip(soc, 0, 1)) - cyc.voltage_v)
    t = tc.time_s[tc.time_s <= cyc.time_s[-1]]
    k = np.clip(np.searchsorted(cyc.time_s, t, side="left"), 0, cyc.time_s.size - 1)  # the row that ends there
    return calibration.fit_thermal(
        t, heat[k], tc.temperature_k[: t.size].mean(axis=1), tc.ambient_k[: t.size], c.thermal.thermocouples.path
    )


def _num(v: float) -> str:
    """Six significant digits, always a float to YAML (1025 would be read as an int)."""
    text = f"{v:.6g}"
    return text if any(c in text for c in ".en") else text + ".0"


def _rows(table) -> str:
    return "\n".join(f"  - [{', '.join(_num(v) for v in row)}]" for row in table)


def cell_yaml(c: CalibrationSettings, r: dict, calibration_path: str) -> str:
    col = r["column"]
    t = r["tables"]
    cap = "\n".join(f"#   {k} K: {v:.3f} Ah" for k, v in r["capacity_ah_by_temperature"].items())

    def one(name):
        return "[" + ", ".join(_num(row[col]) for row in t[name]) + "]"

    rc2_1d = rc2_2d = rc2_note = ""
    if r["rc_branches"] == 2:
        rc2_note = (
            "# Two RC branches (rc_branches: 2): R1, tau1 the fast one, R2, tau2 the slow one, of each pulse's\n"
            "# second-order fit; where a pulse's window cannot identify the slow branch, the nearest that does.\n"
        )
        rc2_1d = f"r2_ohm: {one('r2_ohm')}\ntau2_s: {one('tau2_s')}\n"
        rc2_2d = f"r2_ohm_by_temperature:\n{_rows(t['r2_ohm'])}\ntau2_s_by_temperature:\n{_rows(t['tau2_s'])}\n"

    return f"""# GENERATED by the rule calibrate_cell from {calibration_path}: do not edit, rerun
#     snakemake --cores 1 conf/battery/cell/{c.name}.yaml
# {c.description}
# Data: {c.source}
# The fit (model/calibration.py): {len(r["pulses"])} pulses, window {r["window"]}; every pulse's
# parameters, 95 % confidence intervals and residuals: results/calibration/{c.name}/fit.json.
{rc2_note}# capacity_ah: what the cell delivers from full (CC-CV, rest) to the cut-off in the HPPC at
# {r["temperature_k"][col]:g} K (rated 33.1 Ah); at each temperature:
{cap}
# The 1-D tables are the {r["temperature_k"][col]:g} K column of the 2-D ones.
name: {c.name}
capacity_ah: {r["capacity_ah"]:.4f}
soc:    [{", ".join(_num(s) for s in r["soc"])}]
ocv_v:  {one("ocv_v")}
r0_ohm: {one("r0_ohm")}
r1_ohm: {one("r1_ohm")}
tau1_s: {one("tau1_s")}
{rc2_1d}voltage_nominal_v: {c.voltage_nominal_v:g}
mass_kg: {c.mass_kg:g}
temperature_k: [{", ".join(_num(v) for v in r["temperature_k"])}]
ocv_v_by_temperature:
{_rows(t["ocv_v"])}
r0_ohm_by_temperature:
{_rows(t["r0_ohm"])}
r1_ohm_by_temperature:
{_rows(t["r1_ohm"])}
tau1_s_by_temperature:
{_rows(t["tau1_s"])}
{rc2_2d}"""


def thermal_yaml(c: CalibrationSettings, r: dict, calibration_path: str) -> str:
    th = r["thermal"]
    return f"""# GENERATED by the rule calibrate_cell from {calibration_path}: do not edit, rerun
#     snakemake --cores 1 conf/battery/thermal/{c.name}.yaml
# The cell's heat capacity and conductance to ambient, fitted (model/calibration.py fit_thermal) to
# {c.thermal.thermocouples.path} (mean of the cell's surface channels against the ambient one) with the
# heat i (OCV - v) of {c.thermal.cycler.path}: C {th["heat_capacity_j_per_k"]:.1f} +- {th["ci95"][0]:.1f} J/K,
# h {th["conductance_w_per_k"]:.4f} +- {th["ci95"][1]:.4f} W/K (95 %), residual {th["residual_rms_k"]:.3f} K rms.
# The cell in a chamber, cooled by its air: a pack's cell sees another h.
model: lumped
heat_capacity_j_per_k: {th["heat_capacity_j_per_k"]:.2f}
initial_temperature_k: 298.15
coolant_temperature_k: 298.15
coolant_conductance_w_per_k: {th["conductance_w_per_k"]:.5f}
cell_to_cell_conductance_w_per_k: 0.0
reversible_heat: false
table_tolerance_k: 0.001
derate_start_k: 318.15
derate_end_k: 333.15
"""


def run(calibration_path: str, cell_out: str, thermal_out: str, fit_out: str) -> None:
    c = load(calibration_path)
    r = fit(c)
    shown = os.path.relpath(calibration_path, ROOT)
    write_text(json.dumps(rounded(r), indent=1, sort_keys=True, default=_plain) + "\n", fit_out)
    write_text(cell_yaml(c, r, shown), cell_out)
    write_text(thermal_yaml(c, r, shown), thermal_out)


def rounded(x):
    """Ten significant digits, as every table of the project (model/io.py): the fit's last bits vary with
    the order of BLAS's sums, its printed figures do not."""
    if isinstance(x, dict):
        return {k: rounded(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [rounded(v) for v in x]
    if isinstance(x, (float, np.floating)) and math.isfinite(x):
        return float(f"{float(x):.10g}")
    return x


def _plain(x):
    if isinstance(x, (np.floating, np.integer)):
        return x.item()
    if isinstance(x, float) and not math.isfinite(x):
        return None
    raise TypeError(type(x))
