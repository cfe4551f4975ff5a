"""The report's validation section (pipelines/reporting/validation_report.py): a row of ours per cell set, and
each fitted set's parameter table, a two-branch set's with R2 and tau2."""

import os

from model.schema import read_yaml
from pipelines.reporting import validation_report
from tests.helpers import ROOT


def _pulse(**over):
    p = {
        "file": "conf/x/hppc.csv.gz",
        "pulse": 1,
        "line": 10,
        "temperature_k": 298.15,
        "soc": 0.5,
        "ocv_v": 3.9,
        "r0_ohm": 1.7e-3,
        "r1_ohm": 1.5e-3,
        "tau1_s": 200.0,
        "ci95": [1e-5, 2e-5, 3.0],
        "residual_rms_mv": 1.5,
        "residual_max_mv": 9.0,
        "rms_2rc_mv": 0.5,
        "relaxed": True,
        "r0_2rc_ohm": 1.6e-3,
        "r1_2rc_ohm": 1.2e-3,
        "tau1_2rc_s": 40.0,
        "r2_ohm": 0.9e-3,
        "tau2_s": 800.0,
        "ci95_2rc": [1e-5, 2e-5, 2.0, 3e-5, 50.0],
        "slow_identified": True,
    }
    return {**p, **over}


def _fit(branches):
    return {
        "name": "leaf" + ("_2rc" if branches == 2 else ""),
        "capacity_ah": 30.5,
        "capacity_ah_by_temperature": {"298.15": 30.5},
        "thermal": {
            "heat_capacity_j_per_k": 1974.0,
            "ci95": [30.0, 0.008],
            "conductance_w_per_k": 1.46,
            "residual_rms_k": 0.45,
        },
        "second_rc": {"median_rms_1rc_mv": 1.5, "median_rms_2rc_mv": 0.5, "pays": True, "threshold_rel": 0.3},
        "pulses": [_pulse(), _pulse(pulse=2, soc=0.06, relaxed=False, slow_identified=False)],
        "rc_branches": branches,
    }


def test_a_two_branch_sets_table_gives_r2_and_tau2_with_their_intervals():
    md = validation_report.fit_table(_fit(2))
    assert "| R2 (mOhm) | tau2 (s) |" in md
    assert "| 0.900 +- 0.030 | 800 +- 50 |" in md
    assert "no: no long rest in its window |" in md.splitlines()[-1]
    assert "this set runs two" in md


def test_a_one_branch_sets_table_has_no_second_branch_columns():
    md = validation_report.fit_table(_fit(1))
    assert "R2 (mOhm)" not in md and "this set runs one" in md


def _summary(cell, rmse, groups=None):
    s = {"cell": cell, "voltage_rmse_mv": rmse, "voltage_max_error_mv": 2 * rmse, "capacity_error_ah": 0.01}
    if groups:
        s.update(pack_voltage_rmse_mv=rmse, group_voltage_rmse_mv=groups)
    return s


def test_the_comparison_has_a_row_of_ours_per_cell_set():
    summaries = {
        "cell_1c": _summary("leaf", 9.5),
        "cell_1c_2rc": _summary("leaf_2rc", 7.6),
        "module_1c": _summary("leaf", 126.2, [43.0, 11.0]),
        "module_1c_2rc": _summary("leaf_2rc", 114.0, [41.0, 9.0]),
    }
    reference = read_yaml(os.path.join(ROOT, "conf", "measured", "reference_figures.yaml"))
    _, md = validation_report.table(summaries, reference)
    ours = [line for line in md.splitlines() if line.startswith("| **ours**")]
    assert len(ours) == 2
    assert "1-RC" in ours[0] and "`battery.cell=leaf`" in ours[0] and "126.2" in ours[0]
    assert "2-RC" in ours[1] and "`battery.cell=leaf_2rc`" in ours[1] and "9 to 41" in ours[1]
