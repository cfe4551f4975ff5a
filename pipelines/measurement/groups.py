"""Rule fit_groups: what sets each series group of a measured module apart, fitted from one test.

Each group of the test's module is replayed alone (its cells in parallel, model/replay.py) under the
measured current, from the SOC its rested voltage reads on the cell's OCV table (its initial SOC: not
fitted, since an offset to it trades against the resistance), and two numbers per group are fitted to its
measured voltage (scipy.optimize.least_squares on a 10 s grid): its cells' capacity and resistance (R0 and
R1) as multiples of the fitted cell's. One slow discharge barely determines the resistance: left free, it
trades against the module cells' OCV shape (which differs from the HPPC cell's) and comes out far below the
HPPC's, which underpredicts the drop at a higher rate. So the fit holds it toward the HPPC's with a prior
(resistance_prior_mv of the test's validation file): an extra residual, the log of the scale times that many
mV, beside the voltage's rms. With group_resistance: common the groups share one resistance scale, fitted to
all their voltages at once with each group's capacity: per group, the Leaf modules' scales follow each
group's starting SOC rather than the step at the discharge's onset, so what they fit there is the OCV shape
over the group's SOC window, which does not carry to another rate. The whole module's cells' conductance to
ambient is fitted to its temperature sensors. Written as conf/validation/groups/<name>.yaml, in the keys of
battery.spread (group_capacity_scale, group_resistance_scale, group_soc_offset): the hierarchical pack's
cell-to-cell spread from a fit, not from a seed. With them, the test's pack channel: the pack voltage it
logs is the groups' sum less an offset and less R I through the string's interconnects (model/measured.py),
fitted by linear least squares over the same test.

Each scale comes with a 95 % interval from the Jacobian of the fit (the residual's variance, the prior's row
among them). The grid's residuals are not independent (the model's OCV shape against the cells' leaves a
smooth error), so the intervals say how well the test pins each scale given its residual, not what another
test would give.

What one test cannot tell apart: a group's capacity and the module's state on that test's day (its cells
older, or a rest too short for its voltage to read the SOC it holds). The Leaf modules' 0.3C test, three
weeks after the others, needs capacities 1.9 % below what the 1C and 2C tests deliver. With
capacity_reference: cell the groups' scales are divided by their mean, so the module holds the calibrated
cell's capacity and the test gives only how its groups differ; the test's own level is recorded beside them
(test_capacity_level). capacity_reference: test keeps the test's level.
"""

from __future__ import annotations

import dataclasses
import math
import os

import numpy as np
from scipy.optimize import least_squares

from model import replay
from model.calibration import CalibrationError
from model.io import write_text
from pipelines.measurement import validation

FIT_GRID_S = 10.0


def fit(v: validation.ValidationSettings, conf_dir: str) -> dict:
    b = validation.battery_config(v, None, conf_dir)
    test = validation.read_measured(v.data)
    if test.group_voltage_v is None:
        raise CalibrationError(f"{v.data.path}: no group voltages (format {v.data.format}); expected a module test")
    found = validation.rested_discharges(test, v.rest_min_s)
    if not found:
        raise CalibrationError(f"{v.data.path}: no discharge after a rest of {v.rest_min_s:g} s")
    start, end = found[0]
    grid = np.arange(test.time_s[start], test.time_s[end] + FIT_GRID_S / 2, FIT_GRID_S)
    row = np.clip(np.searchsorted(test.time_s, grid, side="left"), start + 1, end)
    current = test.current_a[row]
    t_init = b.thermal.initial_temperature_k
    if test.temperature_k is not None:
        t_init = float(test.temperature_k[start].mean())
    one = dataclasses.replace(
        b,
        modules_in_series=1,
        cells_in_series=1,
        thermal=dataclasses.replace(b.thermal, initial_temperature_k=t_init, coolant_temperature_k=t_init),
    )
    rested = [validation.soc_from_rest(b, x, t_init) for x in test.group_voltage_v[start]]
    offsets = [float(x - np.mean(rested)) for x in rested]  # each group's initial SOC: its rested voltage
    residuals = []
    for g in range(test.group_voltage_v.shape[1]):
        measured = np.interp(grid, test.time_s[start : end + 1], test.group_voltage_v[start : end + 1, g])

        def residual(capacity, resistance, soc0=rested[g], measured=measured):
            c = dataclasses.replace(
                one,
                soc_initial=soc0,
                spread=dataclasses.replace(
                    one.spread,
                    group_capacity_scale=[capacity],
                    group_resistance_scale=[resistance],
                    group_soc_offset=[],
                ),
            )
            return replay.replay(c, grid, current).group_voltage_v[:, 0] - measured

        residuals.append(residual)
    fit_scales = _fit_common if v.group_resistance == "common" else _fit_per_group
    scales, resist, rms, capacity_ci, resistance_ci = fit_scales(residuals, v)
    level = float(np.mean(scales))
    if v.capacity_reference == "cell":
        scales = [x / level for x in scales]
        capacity_ci = [x / level for x in capacity_ci]
    # the cells' conductance to ambient in the module (packed, not in a chamber's air): the module's
    # replayed mean temperature against its sensors' mean, with the groups as fitted
    conductance, t_rms = math.nan, math.nan
    if test.temperature_k is not None:
        whole = dataclasses.replace(
            b,
            soc_initial=0.0,
            spread=dataclasses.replace(
                b.spread,
                group_capacity_scale=scales,
                group_resistance_scale=resist,
                group_soc_offset=rested,
            ),
        )
        measured_t = np.interp(grid, test.time_s[start : end + 1], test.temperature_k[start : end + 1].mean(axis=1))

        def heat_residual(x):
            th = dataclasses.replace(
                whole.thermal,
                coolant_conductance_w_per_k=float(x[0]),
                initial_temperature_k=t_init,
                coolant_temperature_k=t_init,
            )
            return replay.replay(dataclasses.replace(whole, thermal=th), grid, current).temperature_k - measured_t

        rt = least_squares(heat_residual, [0.5], bounds=([0.0], [10.0]), diff_step=1e-2)
        conductance, t_rms = float(rt.x[0]), math.sqrt(float(np.mean(rt.fun**2)))
    # the pack channel: pack - sum(groups) = -offset - R i, over every row of the test
    gap = test.voltage_v - test.group_voltage_v.sum(axis=1)
    a = np.column_stack([-np.ones(gap.size), -test.current_a])
    (offset, r_series), *_ = np.linalg.lstsq(a, gap, rcond=None)
    return {
        "group_capacity_scale": scales,
        "group_resistance_scale": resist,
        "group_soc_offset": offsets,
        "group_capacity_scale_ci95": capacity_ci,
        "group_resistance_scale_ci95": resistance_ci,
        "capacity_reference": v.capacity_reference,
        "test_capacity_level": level,
        "residual_rms_mv": rms,
        "coolant_conductance_w_per_k": conductance,
        "temperature_residual_rms_k": t_rms,
        "pack_offset_v": float(offset),
        "pack_series_resistance_ohm": float(r_series),
        "fitted_from": v.data.path,
        "resistance_prior_mv": v.resistance_prior_mv,
        "group_resistance": v.group_resistance,
        "cell": v.cell,
    }


def _prior(v: validation.ValidationSettings, n: int, resistance: float) -> float:
    """The prior's residual beside n of the grid's: it adds (prior x log scale)^2 to their mean square."""
    return 1e-3 * v.resistance_prior_mv * math.sqrt(n) * math.log(resistance)


def _fit_per_group(residuals, v: validation.ValidationSettings):
    """Each group's capacity and resistance scales, fitted to its voltage alone."""
    scales, resist, rms, capacity_ci, resistance_ci = [], [], [], [], []
    for g, residual in enumerate(residuals):

        def objective(x, residual=residual):
            e = residual(x[0], x[1])
            return np.append(e, _prior(v, e.size, x[1]))

        r = least_squares(objective, [1.0, 1.0], bounds=([0.5, 0.5], [1.5, 1.5]), diff_step=1e-3)
        if not r.success:
            raise CalibrationError(f"{v.data.path}: group A{g + 1}: the fit did not converge ({r.message})")
        scales.append(float(r.x[0]))
        resist.append(float(r.x[1]))
        rms.append(1e3 * math.sqrt(float(np.mean(r.fun[:-1] ** 2))))
        ci = ci95(r, f"{v.data.path}: group A{g + 1}")
        capacity_ci.append(float(ci[0]))
        resistance_ci.append(float(ci[1]))
    return scales, resist, rms, capacity_ci, resistance_ci


def _fit_common(residuals, v: validation.ValidationSettings):
    """Each group's capacity scale and one resistance scale for every group, fitted to all their voltages at
    once (the prior weighs the one scale against all the groups' residuals, as it weighs each group's own
    against its residuals when per group)."""
    k = len(residuals)

    def each(x):
        return [residual(x[g], x[k]) for g, residual in enumerate(residuals)]

    def objective(x):
        e = np.concatenate(each(x))
        return np.append(e, _prior(v, e.size, x[k]))

    r = least_squares(objective, [1.0] * (k + 1), bounds=([0.5] * (k + 1), [1.5] * (k + 1)), diff_step=1e-3)
    if not r.success:
        raise CalibrationError(f"{v.data.path}: the groups' common fit did not converge ({r.message})")
    ci = ci95(r, f"{v.data.path}: the groups' common fit")
    rms = [1e3 * math.sqrt(float(np.mean(e**2))) for e in each(r.x)]
    resistance = float(r.x[k])
    return [float(x) for x in r.x[:k]], [resistance] * k, rms, [float(x) for x in ci[:k]], [float(ci[k])] * k


def ci95(r, what: str) -> np.ndarray:
    """Half-widths of the 95 % intervals of a least_squares result's parameters, from its Jacobian."""
    n, p = r.fun.size, r.x.size
    s2 = float(r.fun @ r.fun) / max(n - p, 1)
    try:
        cov = np.linalg.inv(r.jac.T @ r.jac) * s2
    except np.linalg.LinAlgError:
        raise CalibrationError(f"{what}: singular Jacobian, the test cannot identify the group's scales") from None
    return 1.96 * np.sqrt(np.clip(np.diag(cov), 0.0, None))


def _list(values) -> str:
    return "[" + ", ".join(f"{x:.6f}" for x in values) + "]"


def _reference_note(r: dict) -> str:
    if r["capacity_reference"] == "cell":
        return "the scales' mean is the cell's (1); test_capacity_level, the test's own, is not used"
    return "the scales hold the test's own level, test_capacity_level (their mean)"


def _resistance_note(r: dict) -> str:
    if r["group_resistance"] == "common":
        return "group_resistance: common, one for every group, fitted to all of them"
    return "group_resistance: per_group, each fitted to its group's voltage"


def groups_yaml(r: dict, validation_path: str) -> str:
    return f"""# GENERATED by the rule fit_groups from {validation_path} ({r["fitted_from"]}): do not edit, rerun
#     snakemake --cores 1 conf/validation/groups/<name>.yaml
# Each series group's cells against the fitted cell ({r["cell"]}), fitted to that test's group voltages
# (pipelines/measurement/groups.py); residual per group, mV rms: {_list(r["residual_rms_mv"])}.
# The resistance scales are held toward the HPPC cell's (1) by a prior of
# {r["resistance_prior_mv"]:g} mV per unit log scale (resistance_prior_mv);
# {_resistance_note(r)}.
# The keys of battery.spread: a pack takes them as its cell-to-cell spread by group. group_soc_offset:
# each group's initial SOC (its rested voltage on the cell's OCV table) less their mean, in that test;
# a validation reads each test's own from its rested voltages.
# 95 % intervals (+-, the Jacobian's; formal, since the grid's residuals are not independent):
# capacity {_list(r["group_capacity_scale_ci95"])},
# resistance {_list(r["group_resistance_scale_ci95"])}.
# capacity_reference: {r["capacity_reference"]}: {_reference_note(r)}
test_capacity_level: {r["test_capacity_level"]:.6f}
group_capacity_scale: {_list(r["group_capacity_scale"])}
group_resistance_scale: {_list(r["group_resistance_scale"])}
group_soc_offset: {_list(r["group_soc_offset"])}
# Each cell's conductance to ambient in the module, from its sensors' mean temperature (residual
# {r["temperature_residual_rms_k"]:.2f} K rms): packed cells, not the calibrated cell in a chamber's air.
coolant_conductance_w_per_k: {r["coolant_conductance_w_per_k"]:.5f}
# The test's pack channel: the groups' sum less this offset, less this resistance x the current.
pack_offset_v: {r["pack_offset_v"]:.6f}
pack_series_resistance_ohm: {r["pack_series_resistance_ohm"]:.6f}
"""


def run(validation_path: str, conf_dir: str, groups_out: str) -> None:
    v = validation.load(validation_path)
    r = fit(v, conf_dir)
    write_text(groups_yaml(r, os.path.relpath(validation_path, os.path.dirname(conf_dir))), groups_out)
