"""Energy analytics, Eq. (13) to (19), and the run's headline figures.

Everything here is computed from what the time loop recorded; nothing feeds
back into the simulation.
"""

from __future__ import annotations

import difflib

import numpy as np
import pandas as pd

from . import battery, columns, driveline, estimator, events, mass, motor, tyre, vehicle
from .config import Config
from .schema import ConfigError
from .timeloop import RawRun
from .units import C_PER_AH, J_PER_KWH, J_PER_WH, KMH_PER_MPS, M_PER_KM, RPM_PER_RAD_S, WH_PER_KWH

# "Balanced": the modules' SOCs within this of each other (time_to_balance_s).
BALANCED_SOC_SPREAD = 0.01

# The smallest energy a balance residual is judged against: a run that moves
# nothing still leaves the cells' state function with rounding (1e-8 J on a
# 21 MJ pack), and 1 J is far above that and far below any drive.
ENERGY_FLOOR_J = 1.0


def top_speed_mps(c: Config, grade_deg: float = 0.0) -> float:
    """Steady-state top speed from the motor envelope (Eq. 7, speed limit) through the gear."""
    vp, dl, mp = vehicle.params(c.vehicle, c.surface, c.battery), driveline.params(c.driveline), motor.params(c.motor)

    def envelope(v):
        omega = driveline.motor_speed(v, dl, vp.wheel_radius_m)
        return driveline.tractive_force(motor.torque_limit_motoring(omega, mp), dl, vp.wheel_radius_m)

    return vehicle.top_speed_mps(envelope, vp, np.deg2rad(grade_deg))


def remaining_energy_j(soc: np.ndarray, run: RawRun) -> np.ndarray:
    """Energy left in the cells above the discharge cut-off, from the pack SOC.

    N_series_groups * Q_group * int_{soc_min}^{soc} V0(s) ds: the OCV table
    integrated, so the estimator sees the same chemistry the cells have.
    """
    p = run.pack
    q = p.group_capacity_c.mean() * battery.series_groups(p)
    floor = battery.ocv_integral(run.config.battery.soc_min, p)
    return q * np.maximum(battery.ocv_integral(soc, p) - floor, 0.0)


def range_full_km(c: Config) -> float:
    """R_full of the linear estimator, Eq. (15), for this pack: analytics.range_full_km is the full range of
    a pack of analytics.range_full_pack_kwh, and another pack's scales with its rated energy, as the paper's
    Table 6 scales its estimate with the pack's energy (~77, ~95 and ~114 km for 4.61, 5.76 and 6.91 kWh; the
    ratio of energies gives 76, 95 and 114). It is a rated range, at the reference pack's energy per km: what a
    heavier pack costs per km is in the driven range (range_to_cutoff_km), not here."""
    return c.analytics.range_full_km * (battery.nominal_energy_kwh(c.battery) / c.analytics.range_full_pack_kwh)


def timeseries(run: RawRun, estimates: estimator.Estimates | None = None) -> pd.DataFrame:
    """One row per output step: the paper's nine ports (Sec. V-A) first, then the rest.

    With SOC estimation (model/estimator.py), each module's estimates last: module_<m>_soc_cc and
    module_<m>_soc_ekf at the sensors' samples, NaN between them.
    """
    s = run.signals
    a = run.config.analytics
    distance_km = s["distance_m"] / M_PER_KM
    energy_kwh = s["energy_j"] / J_PER_KWH  # Eq. (14)
    spec = np.full_like(energy_kwh, np.nan)  # Eq. (16), Wh/km
    warm = (s["time_s"] >= a.range_warmup_s) & (distance_km >= max(a.range_warmup_km, 1e-9))
    spec[warm] = energy_kwh[warm] * WH_PER_KWH / distance_km[warm]
    with np.errstate(divide="ignore", invalid="ignore"):
        range_energy = np.where(warm & (spec > 0), remaining_energy_j(s["soc"], run) / J_PER_WH / spec, np.nan)
    cols = {
        "time_s": s["time_s"],
        "velocity_kmh": s["speed_mps"] * KMH_PER_MPS,
        "motor_speed_rpm": s["motor_speed_rad_s"] * RPM_PER_RAD_S,
        "soc": s["soc"],
        "soc_range_km": range_full_km(run.config) * s["soc"],  # Eq. (15)
        "current_a": s["pack_current_a"],
        "voltage_v": s["pack_voltage_v"],
        "distance_km": distance_km,
        "motor_torque_nm": s["motor_torque_nm"],
        "energy_kwh": energy_kwh,
        "speed_ref_kmh": s["speed_ref_mps"] * KMH_PER_MPS,
        "power_w": s["pack_power_w"],  # Eq. (13)
        "specific_energy_wh_per_km": spec,
        "range_energy_km": range_energy,  # Eq. (17)
        "charge_ah": s["charge_c"] / C_PER_AH,
        "tractive_force_n": s["tractive_force_n"],
        "brake_force_n": s["brake_force_n"],
        "grade_deg": np.rad2deg(s["grade_rad"]),
        "cell_voltage_min_v": s["cell_voltage_min_v"],
        "cell_voltage_max_v": s["cell_voltage_max_v"],
        "cell_soc_min": s["cell_soc_min"],
        "cell_soc_max": s["cell_soc_max"],
        "limit": s["limit"].astype(np.int8),
    }
    if run.lap is not None:  # a drive round a track: its profile at where the vehicle is, beside its speed
        cols.update(lap_columns(run.lap, s["distance_m"], s["speed_mps"]))
    if run.thermal.lumped:  # an isothermal pack has no temperatures to show
        cols["cell_temperature_min_k"] = s["cell_temperature_min_k"]
        cols["cell_temperature_max_k"] = s["cell_temperature_max_k"]
    for m in range(run.modules.shape[1]):
        cols[f"module_{m + 1}_soc"] = run.modules[0, m]
        cols[f"module_{m + 1}_voltage_v"] = run.modules[1, m]
        cols[f"module_{m + 1}_current_a"] = run.modules[2, m]
        if run.thermal.lumped:
            cols[f"module_{m + 1}_temperature_k"] = run.modules[3, m]
    cols.update(estimator.timeseries_columns(estimates, len(s["time_s"])))
    return pd.DataFrame(cols)


def lap_columns(lap, distance_m: np.ndarray, speed_mps: np.ndarray) -> dict[str, np.ndarray]:
    """The track's grip limit and speed profile at the vehicle's distance, and its lateral acceleration.

    The profile is the standing-start lap's on the first lap and the flying lap's after it.
    """
    first = distance_m < lap.track.length_m
    profile = np.where(first, lap.at(distance_m, "standing"), lap.at(distance_m, "flying"))
    return {
        "speed_limit_kmh": lap.at(distance_m, "limit") * KMH_PER_MPS,
        "speed_profile_kmh": profile * KMH_PER_MPS,
        "lateral_accel_mps2": speed_mps**2 * np.abs(lap.curvature_at(distance_m)),
    }


def cell_states(run: RawRun) -> pd.DataFrame:
    """Long table of every cell's states at every output step (sim.record_cells=true)."""
    if run.cells.shape[1] == 0:
        raise ValueError("cell states were not recorded; run with sim.record_cells=true")
    rows, n_g, n_p = run.cells.shape[1:]
    gpm = run.pack.groups_per_module
    t = run.signals["time_s"]
    group = np.tile(np.repeat(np.arange(n_g), n_p), rows)
    return pd.DataFrame(
        {
            "time_s": np.repeat(t, n_g * n_p),
            "module": (group // gpm + 1).astype(np.int16),
            "group": (group % gpm + 1).astype(np.int16),
            "cell": np.tile(np.arange(1, n_p + 1), rows * n_g).astype(np.int16),
            "current_a": run.cells[0].ravel(),
            "voltage_v": run.cells[1].ravel(),
            "soc": run.cells[2].ravel(),
            "throughput_ah": run.cells[3].ravel(),
            "group_voltage_v": np.repeat(run.groups[0].ravel(), n_p),
            "group_soc": np.repeat(run.groups[1].ravel(), n_p),
        }
    )


def energy_balance(run: RawRun) -> dict[str, float]:
    """Chemical energy released by the cells against where it went (J).

    The released energy is a state function (each cell's OCV integrated over
    the SOC it lost); the destinations are accumulated in the loop from their
    own physical laws, so their sum closing on it is a check, not an identity.
    """
    acc = run.accumulators
    p = run.pack
    if run.thermal.lumped:
        # the OCV depends on each cell's temperature too, so what the cells released depends on the path:
        # the sum of OCV i dt over the run; the vehicle's side still closes on it as a check
        released = acc["chemical_flow_j"]
    else:
        released = battery.chemical_energy(run.soc_cells_initial, p) - battery.chemical_energy(run.soc_cells_final, p)
    v_end = run.signals["speed_mps"][-1]
    c = run.config
    tyre_p = tyre.params(c)
    translating = tyre.mass_with_free_wheels_kg(
        mass.total_mass_kg(c.vehicle, c.battery), c.vehicle.tire_radius_m, tyre_p
    )
    terms = {
        "aero_j": acc["aero_j"],
        "rolling_j": acc["rolling_j"],
        "grade_j": acc["grade_j"],
        "kinetic_j": 0.5 * translating * v_end**2 + 0.5 * tyre_p.inertia_kg_m2 * run.wheel_speed_final_rad_s**2,
        "slip_loss_j": acc["slip_loss_j"],
        "brake_j": acc["brake_j"],
        "gear_loss_j": acc["gear_loss_j"],
        "motor_loss_j": acc["motor_loss_j"],
        "wiring_loss_j": acc["wiring_loss_j"],
        "cell_ohmic_loss_j": acc["cell_ohmic_loss_j"],
        "cell_rc_loss_j": acc["cell_rc_loss_j"],
        "cell_rc_stored_j": acc["cell_rc_stored_j"],
        "balancing_j": acc["balancing_j"],
    }
    total = sum(terms.values())
    residual = released - total
    moved = abs(released) + sum(abs(v) for v in terms.values())
    return {
        "chemical_released_j": released,
        **terms,
        "accounted_j": total,
        "residual_j": residual,
        # relative to the energy moved (every flow's magnitude, released and where it went, halved),
        # never to the net released, which a run that regenerates what it draws brings to zero
        "residual_rel": residual / max(0.5 * moved, ENERGY_FLOOR_J),
        **thermal_balance(run),
    }


def thermal_balance(run: RawRun) -> dict[str, float]:
    """The cells' heat against where it went (J): into their thermal masses, or to the coolant.

    Zero for an isothermal pack. The heat is the cells' losses (R0 i^2 and
    what entered the RC branches) and the entropic term; what the thermal
    masses hold is C times the temperature rise of each cell, a state function.
    """
    if not run.thermal.lumped:
        return {}
    acc = run.accumulators
    heat = acc["cell_heat_j"] + acc["reversible_heat_j"]
    stored = run.thermal.heat_capacity_j_per_k * float(
        np.sum(run.temperature_cells_final - run.temperature_cells_initial)
    )
    residual = heat - stored - acc["coolant_heat_j"]
    return {
        "cell_heat_j": acc["cell_heat_j"],
        "reversible_heat_j": acc["reversible_heat_j"],
        "thermal_stored_j": stored,
        "coolant_heat_j": acc["coolant_heat_j"],
        "thermal_residual_rel": residual / max(abs(heat) + abs(stored) + abs(acc["coolant_heat_j"]), ENERGY_FLOOR_J),
    }


def efficiency_chain(run: RawRun, released_j: float) -> dict[str, float]:
    """Eq. (18) as realised on the run: battery, motor+drive and gear efficiencies of the net flows.

    released_j: the chemical energy the cells gave up (see energy_balance).
    """
    acc = run.accumulators

    def ratio(out, inp):
        return out / inp if inp > 0 else float("nan")

    chain = {
        "eta_battery": ratio(acc["terminal_j"], released_j),
        "eta_motor_drive": ratio(acc["shaft_j"], acc["terminal_j"]),
        "eta_gear": ratio(acc["wheel_j"], acc["shaft_j"]),
    }
    chain["eta_total"] = chain["eta_battery"] * chain["eta_motor_drive"] * chain["eta_gear"]
    return chain


def objective_value(summary: dict[str, object], key: str, direction: str) -> float:
    """The figure a sweeper minimises: summary[key], negated for direction maximize.

    A key the summary lacks, or one that is not a number, is a ConfigError
    naming objective.key and the figures there are.
    """
    numeric = sorted(k for k, v in summary.items() if isinstance(v, (int, float)) and not isinstance(v, bool))
    value = summary.get(key)
    if key not in numeric:
        close = difflib.get_close_matches(key, numeric, n=1)
        hint = f" (did you mean {close[0]}?)" if close else ""
        raise ConfigError(
            f"objective.key={key!r}: not a numeric figure of this run's summary{hint}; expected one of {numeric}"
        )
    return float(value) if direction == "minimize" else -float(value)


def pack_summary(run: RawRun, df: pd.DataFrame) -> dict[str, float]:
    """The thermal and balancing figures of a run, where the pack has them (battery.thermal, battery.balancing)."""
    out: dict[str, float] = {}
    if run.thermal.lumped:
        out["cell_temperature_peak_k"] = float(df["cell_temperature_max_k"].max())
        out["cell_temperature_final_max_k"] = float(df["cell_temperature_max_k"].iloc[-1])
    b = run.config.battery
    if b.balancing.mode != "none" or b.imbalance.module_soc_offsets:
        soc = run.modules[0]  # (modules, rows)
        spread = soc.max(axis=0) - soc.min(axis=0)
        within = np.flatnonzero(spread <= BALANCED_SOC_SPREAD)
        out["module_soc_spread_initial"] = float(spread[0])
        out["module_soc_spread_final"] = float(spread[-1])
        out["time_to_balance_s"] = float(df["time_s"].iloc[within[0]]) if within.size else float("nan")
        out["balancing_energy_kwh"] = run.accumulators["balancing_j"] / J_PER_KWH
    return out


def summary(run: RawRun, df: pd.DataFrame, estimates: estimator.Estimates | None = None) -> dict[str, object]:
    """Headline figures of a run (all plain floats/ints/strings, JSON-ready).

    With SOC estimation, each estimator's error against the true SOC too (estimator.errors): soc_error_rms_cc,
    soc_error_max_cc, soc_error_final_cc and the same of the EKF (_ekf), for the worst module.
    """
    acc = run.accumulators
    err = df["speed_ref_kmh"].to_numpy() - df["velocity_kmh"].to_numpy()
    energy_kwh = acc["terminal_j"] / J_PER_KWH
    distance_km = float(df["distance_km"].iloc[-1])
    moved = bool(distance_km * M_PER_KM >= run.config.analytics.moved_distance_min_m)
    range_energy = df["range_energy_km"].dropna()
    balance = energy_balance(run)
    soc0 = float(df["soc"].iloc[0])
    soc1 = float(df["soc"].iloc[-1])
    out = {
        "duration_s": float(df["time_s"].iloc[-1]),
        "steps": run.steps,
        "cutoff": run.cutoff,
        "energy_kwh": energy_kwh,
        "energy_traction_kwh": acc["traction_j"] / J_PER_KWH,
        "energy_regen_kwh": acc["regen_j"] / J_PER_KWH,
        "charge_ah": acc["charge_c"] / C_PER_AH,
        "distance_km": distance_km,
        # a run that did not move has no energy per distance: 1e-8 km would give some 5e6 Wh/km
        "moved": moved,
        "specific_energy_wh_per_km": energy_kwh * WH_PER_KWH / distance_km if moved else float("nan"),
        "soc_initial": soc0,
        "soc_final": soc1,
        "soc_drop_charge_ah": (soc0 - soc1) * battery.pack_capacity_ah(run.pack),
        "range_linear_km_initial": float(df["soc_range_km"].iloc[0]),
        "range_linear_km_final": float(df["soc_range_km"].iloc[-1]),
        "range_energy_km_final": float(range_energy.iloc[-1]) if len(range_energy) else float("nan"),
        "speed_error_rms_kmh": float(np.sqrt(np.mean(err**2))),
        "speed_error_max_kmh": float(np.max(np.abs(err))),
        "speed_undershoot_max_kmh": float(max(0.0, err.max())),
        "pack_voltage_min_v": float(df["voltage_v"].min()),
        "pack_voltage_max_v": float(df["voltage_v"].max()),
        "pack_current_max_a": float(df["current_a"].max()),
        "pack_current_min_a": float(df["current_a"].min()),
        # within the steps (the wheel's sub-steps): what the drive's terminals and its shaft reached
        "pack_current_peak_a": acc["pack_current_peak_a"],
        "shaft_speed_peak_rpm": acc["shaft_speed_peak_rad_s"] * RPM_PER_RAD_S,
        "drive_power_peak_w": acc["drive_power_peak_w"],
        "cell_voltage_min_v": float(df["cell_voltage_min_v"].min()),
        "motor_torque_max_nm": float(df["motor_torque_nm"].max()),
        "motor_torque_min_nm": float(df["motor_torque_nm"].min()),
        "velocity_max_kmh": float(df["velocity_kmh"].max()),
        "derated_s": acc["derated_s"],
        "regen_limited_s": acc["regen_limited_s"],
        **pack_summary(run, df),
    }
    out.update({f"balance_{k}": v for k, v in balance.items()})
    out.update(efficiency_chain(run, balance["chemical_released_j"]))
    out.update(events.summary(run.config, df, run.lap))
    out.update(estimator.errors(estimates))
    declared = columns.summary(run.config)
    if list(out) != declared:  # the registry the pipeline checks study files against before any run
        raise RuntimeError(
            f"model/columns.py: summary() declares {sorted(set(declared) - set(out))} that this run's summary "
            f"lacks and lacks {sorted(set(out) - set(declared))}, or another order; update it with analytics.summary"
        )
    return out
