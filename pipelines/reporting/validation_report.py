"""Rule validation_report: the report's section on validation against measured tests (issue 21).

For each validation (results/validation/<name>/): a figure of measured and modelled voltage against
time (a module: each series group's, and the pack's), the error against time, and the temperature
where one was measured; and one table of every validation's figures, with the published reference
figures on the same data beside them (conf/measured/reference_figures.yaml, each anchor named) and
the targets. Figures are saved as every figure of the report (pipelines/reporting/figures.py: deterministic,
their plotted data beside them).
"""

from __future__ import annotations

import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from model.io import write_csv, write_text  # noqa: E402
from model.schema import read_yaml  # noqa: E402
from pipelines.reporting.figures import STYLE, Render, save  # noqa: E402

SUBSAMPLE_S = 10  # figure points every 10 s of the 1 s grid: the curves unchanged to the eye


def figure(name: str, summary: dict, traces: pd.DataFrame, path: str, render: Render) -> None:
    groups = sorted(c for c in traces.columns if c.startswith("model_group_"))
    has_t = traces["measured_temperature_k"].notna().any()
    rows = 3 if has_t else 2
    with plt.style.context(STYLE):
        fig, axes = plt.subplots(rows, 1, figsize=(8.0, 2.6 * rows), sharex=True)
        v, e = axes[0], axes[1]
        for k, d in traces.groupby("discharge"):
            d = d.iloc[::SUBSAMPLE_S]
            t = d["time_s"] / 60.0
            first = k == 1
            if groups:
                for n, g in enumerate(groups, start=1):
                    v.plot(t, d[f"measured_group_{n}_v"], color=f"C{n - 1}", lw=1.2, label=f"A{n} measured")
                    v.plot(t, d[g], "--", color=f"C{n - 1}", lw=1.0, label=f"A{n} model")
                    e.plot(t, 1e3 * (d[g] - d[f"measured_group_{n}_v"]), color=f"C{n - 1}", lw=1.0, label=f"A{n}")
                e.plot(t, 1e3 * (d["model_v"] - d["measured_v"]), color="black", lw=1.2, label="pack")
            else:
                v.plot(t, d["measured_v"], color="black", lw=1.2, label="measured" if first else None)
                v.plot(t, d["model_v"], "--", color="C3", lw=1.0, label="model" if first else None)
                e.plot(t, 1e3 * (d["model_v"] - d["measured_v"]), lw=1.0, label=f"discharge {k}")
            if has_t:
                axes[2].plot(
                    t,
                    d["measured_temperature_k"] - 273.15,
                    color="black",
                    lw=1.2,
                    label="measured (mean of the cell's thermocouples)" if first else None,
                )
                axes[2].plot(
                    t,
                    d["model_temperature_k"] - 273.15,
                    "--",
                    color="C3",
                    lw=1.0,
                    label="model (lumped)" if first else None,
                )
        v.set_ylabel("group voltage (V)" if groups else "cell voltage (V)")
        e.set_ylabel("model - measured (mV)")
        e.axhline(0.0, color="grey", lw=0.5)
        title = f"(a) voltage; RMSE {summary['voltage_rmse_mv']:.1f} mV" + (
            f" (pack), groups {min(summary['group_voltage_rmse_mv']):.0f} to "
            f"{max(summary['group_voltage_rmse_mv']):.0f} mV"
            if groups
            else f", max {summary['voltage_max_error_mv']:.0f} mV"
        )
        v.set_title(title)
        e.set_title("(b) error against time")
        if has_t:
            axes[2].set_ylabel("temperature (degC)")
            axes[2].set_title(f"(c) temperature; RMSE {summary['temperature_rmse_k']:.2f} K")
        axes[-1].set_xlabel("time from the start of the discharge (min)")
        for ax in axes:
            ax.legend(fontsize=6, ncol=4 if groups else 2)
        fig.suptitle(f"Validation {name}: {summary['data'].split('/')[-1]}", fontsize=10)
        save(fig, path, render)


def _fmt(x, digits=1) -> str:
    if x is None:
        return "-"
    if isinstance(x, str):
        return x
    return f"{x:.{digits}f}"


# The rows of ours beside the reference figures: the validations cell_1c<suffix> and module_1c<suffix>.
OURS = (("", "1-RC"), ("_2rc", "2-RC"))


def table(summaries: dict[str, dict], reference: dict) -> tuple[pd.DataFrame, str]:
    """Every validation's figures, and the reference figures beside them (markdown and a CSV frame)."""
    rows = []
    for name, s in summaries.items():
        rows.append(
            {
                "validation": name,
                "voltage_rmse_mv": s["voltage_rmse_mv"],
                "voltage_max_error_mv": s["voltage_max_error_mv"],
                "capacity_error_ah": s["capacity_error_ah"],
                "temperature_rmse_k": s.get("temperature_rmse_k"),
                "pack_voltage_rmse_mv": s.get("pack_voltage_rmse_mv"),
                "group_voltage_rmse_mv_min": min(s["group_voltage_rmse_mv"]) if "group_voltage_rmse_mv" in s else None,
                "group_voltage_rmse_mv_max": max(s["group_voltage_rmse_mv"]) if "group_voltage_rmse_mv" in s else None,
                "first_group_to_cutoff": (
                    f"{s['first_group_to_cutoff_model']} (measured {s['first_group_to_cutoff_measured']})"
                    if "first_group_to_cutoff_model" in s
                    else None
                ),
            }
        )
    df = pd.DataFrame(rows)
    md = [
        "| model | cell 1C voltage (mV) | cell 1C temperature (K) | module 1C pack voltage (mV) | "
        "module 1C series groups (mV) |",
        "|---|---|---|---|---|",
    ]
    for suffix, branches in OURS:
        cell = summaries.get(f"cell_1c{suffix}", {})
        module = summaries.get(f"module_1c{suffix}", {})
        groups = module.get("group_voltage_rmse_mv")
        if not (cell or module):
            continue
        md.append(
            f"| **ours**: {branches} fitted from the HPPC (`battery.cell={cell.get('cell', module.get('cell'))}`), "
            "group differences from the 0.3C test | "
            f"{_fmt(cell.get('voltage_rmse_mv'))} (max {_fmt(cell.get('voltage_max_error_mv'), 0)}) | "
            f"{_fmt(cell.get('temperature_rmse_k'), 2)} | {_fmt(module.get('pack_voltage_rmse_mv'))} | "
            + (f"{min(groups):.0f} to {max(groups):.0f}" if groups else "-")
            + " |"
        )
    for a in reference["anchors"]:
        md.append(
            f"| `{a['name']}`: {a['label']} | {_fmt(a['cell_1c_voltage_mv'])} | "
            f"{_fmt(a['cell_1c_temperature_k'], 2)} | {_fmt(a['module_1c_pack_voltage_mv'], 0)} | "
            f"{_fmt(a['module_1c_groups_mv'], 0)} |"
        )
    tg = reference["targets"]
    md += [
        "",
        f"Targets (issue 21): cell 1C RMSE <= {tg['cell_1c']['voltage_rmse_mv']:g} mV, max <= "
        f"{tg['cell_1c']['voltage_max_error_mv']:g} mV, temperature RMSE <= {tg['cell_1c']['temperature_rmse_k']:g} K,"
        f" |capacity error| <= {tg['cell_1c']['capacity_error_ah']:g} Ah; module 1C pack RMSE <= "
        f"{tg['module_1c']['pack_voltage_rmse_mv']:g} mV, every group <= {tg['module_1c']['group_voltage_rmse_mv']:g}"
        " mV, the first group to the cut-off the measured one.",
        "",
        "| validation | voltage RMSE (mV) | max (mV) | capacity error (Ah) | temperature RMSE (K) | pack RMSE (mV) "
        "| groups RMSE (mV) | first group to cut-off |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        s = summaries[r["validation"]]
        g = s.get("group_voltage_rmse_mv")
        md.append(
            f"| `{r['validation']}` | {r['voltage_rmse_mv']:.1f} | {r['voltage_max_error_mv']:.0f} | "
            f"{r['capacity_error_ah']:+.3f} | {_fmt(r['temperature_rmse_k'], 2)} | "
            f"{_fmt(r['pack_voltage_rmse_mv'])} | " + (", ".join(f"{x:.0f}" for x in g) if g else "-") + " | "
            f"{r['first_group_to_cutoff'] or '-'} |"
        )
    md += capacity_matched_table(summaries)
    return df, "\n".join(md) + "\n"


def capacity_matched_table(summaries: dict) -> list[str]:
    """What a capacity accounts for: each test's errors with its cells' capacity scaled until the model
    delivers the measured charge (a diagnostic fitted to that test, pipelines/measurement/validation.py)."""
    rows = [(n, s["capacity_matched"]) for n, s in summaries.items() if "capacity_matched" in s]
    if not rows:
        return []
    md = [
        "",
        "How much of each error a capacity accounts for: the same replay with every cell's capacity scaled until"
        " the model delivers the test's measured charge to the cut-off (a diagnostic fitted to that test, so"
        " not a validation; `capacity_matched` in its summary).",
        "",
        "| validation | capacity scale | voltage RMSE (mV) | max (mV) | groups RMSE (mV) |",
        "|---|---|---|---|---|",
    ]
    for name, m in rows:
        g = m.get("group_voltage_rmse_mv")
        md.append(
            f"| `{name}` | {m['scale']:.4f} | {m['voltage_rmse_mv']:.1f} | {m['voltage_max_error_mv']:.0f} | "
            + (", ".join(f"{x:.0f}" for x in g) if g else "-")
            + " |"
        )
    return md


def run(
    summary_paths: list[str],
    trace_paths: list[str],
    fit_paths: list[str],
    reference_path: str,
    report_conf_path: str,
    table_md: str,
    table_csv: str,
    figure_paths: list[str],
) -> None:
    from pipelines.schemas.settings import load_report

    render = Render.from_conf(load_report(report_conf_path))
    summaries = {}
    for s_path, t_path, f_path in zip(summary_paths, trace_paths, figure_paths, strict=True):
        name = os.path.basename(os.path.dirname(s_path))
        with open(s_path) as fh:
            summaries[name] = json.load(fh)
        figure(name, summaries[name], pd.read_parquet(t_path), f_path, render)
    df, md = table(summaries, read_yaml(reference_path))
    for fit_path in fit_paths:
        with open(fit_path) as fh:
            md += "\n" + fit_table(json.load(fh))
    write_csv(df, table_csv)
    write_text(md, table_md)


def fit_table(fit: dict) -> str:
    """The fitted parameters with their 95 % confidence intervals, a row per pulse, and the 2-RC verdict."""
    rc = fit["second_rc"]
    two_rc = fit.get("rc_branches", 1) == 2
    out = [
        f"Cell `{fit['name']}`: capacity {fit['capacity_ah']:.3f} Ah (rated 33.1 Ah); at each HPPC temperature "
        + ", ".join(f"{float(k) - 273.15:.0f} degC {v:.3f} Ah" for k, v in fit["capacity_ah_by_temperature"].items())
        + f". Thermal: C {fit['thermal']['heat_capacity_j_per_k']:.0f} +- {fit['thermal']['ci95'][0]:.0f} J/K, "
        f"h {fit['thermal']['conductance_w_per_k']:.3f} +- {fit['thermal']['ci95'][1]:.3f} W/K "
        f"(residual {fit['thermal']['residual_rms_k']:.2f} K rms).",
        "",
        f"A second RC branch: the pulses' median residual {rc['median_rms_1rc_mv']:.2f} mV with one, "
        f"{rc['median_rms_2rc_mv']:.2f} mV with two; "
        + (
            f"it cuts it by more than {100 * rc['threshold_rel']:.0f} %, so it would pay in the fit"
            if rc["pays"]
            else f"less than {100 * rc['threshold_rel']:.0f} %, so it does not pay"
        )
        + (
            " (this set runs one; a calibration with `rc_branches: 2` writes the set with two)."
            if not two_rc
            else " (this set runs two: R1, tau1 and R2, tau2 of each pulse's second-order fit)."
        ),
        "",
    ]
    if two_rc:
        out += [
            "| file | pulse | line | T (degC) | SOC | R0 (mOhm) | R1 (mOhm) | tau1 (s) | R2 (mOhm) | tau2 (s) "
            "| 2-RC rms (mV) | R2, tau2 used |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|",
        ]
        for p in fit["pulses"]:
            ci = p["ci95_2rc"]
            out.append(
                f"| {os.path.basename(p['file'])} | {p['pulse']} | {p['line']} | {p['temperature_k'] - 273.15:.0f} | "
                f"{p['soc']:.3f} | {1e3 * p['r0_2rc_ohm']:.3f} +- {1e3 * ci[0]:.3f} | "
                f"{1e3 * p['r1_2rc_ohm']:.3f} +- {1e3 * ci[1]:.3f} | {p['tau1_2rc_s']:.0f} +- {ci[2]:.0f} | "
                f"{1e3 * p['r2_ohm']:.3f} +- {1e3 * ci[3]:.3f} | {p['tau2_s']:.0f} +- {ci[4]:.0f} | "
                f"{p['rms_2rc_mv']:.2f} | {'yes' if p['slow_identified'] else 'no: no long rest in its window'} |"
            )
        return "\n".join(out) + "\n"
    out += [
        "| file | pulse | line | T (degC) | SOC | OCV (V) | R0 (mOhm) | R1 (mOhm) | tau1 (s) | residual rms / max (mV) "
        "| 2-RC rms (mV) | R1, tau1 used |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for p in fit["pulses"]:
        ci = p["ci95"]
        out.append(
            f"| {os.path.basename(p['file'])} | {p['pulse']} | {p['line']} | {p['temperature_k'] - 273.15:.0f} | "
            f"{p['soc']:.3f} | {p['ocv_v']:.3f} | {1e3 * p['r0_ohm']:.3f} +- {1e3 * ci[0]:.3f} | "
            f"{1e3 * p['r1_ohm']:.3f} +- {1e3 * ci[1]:.3f} | {p['tau1_s']:.0f} +- {ci[2]:.0f} | "
            f"{p['residual_rms_mv']:.2f} / {p['residual_max_mv']:.1f} | {p['rms_2rc_mv']:.2f} | "
            f"{'yes' if p['relaxed'] else 'no: no long rest in its window'} |"
        )
    return "\n".join(out) + "\n"
