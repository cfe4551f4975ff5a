"""Cell parameters fitted from HPPC pulse tests, and the cell's heat from a thermocouple record.

**The pulse fit.** An HPPC test starts full (a CC-CV charge to the top voltage and a rest: SOC 1) and
steps down in SOC, each step a pulse sequence (here: 30 s discharge, 40 s rest, 10 s regen, 10 % of
SOC at a low current) and a long rest. The SOC of every sample is counted from the end of the first
rest after the charge, against the charge the test delivers to its end at the cut-off voltage: that
charge is the cell's capacity at the test's temperature (the Leaf cell: 30.5 Ah at 25 degC, not its
rated 33.1 Ah). The voltage at the end of each long rest is the OCV at that SOC.

Each pulse sequence is fitted with the first-order Thevenin cell of model/battery.py,

    v = OCV(SOC) - R0 i - v1,      tau1 dv1/dt = R1 i - v1,

its RC branch integrated exactly for the current held between samples (the current logged at a
sample is the one that flowed since the one before: the cycler logs at, not before, a step change),
from v1 = 0 at the end of the rest. ``window: sequence`` fits the whole sequence to the next pulse,
the low-current discharge and the long rest included, so that tau1 and R1 are the ones an hour-long
discharge sees; ``relaxation`` fits only the pulse and its 40 s rest (a short tau1, which replays a
1C discharge several times worse). The OCV within a window is interpolated between the rest points
around it; a second pass replaces it by the pseudo-OCV the first pass's fit reads in the low-current
discharges (measured voltage plus the fitted R0 i + v1), so the OCV table resolves the steep low-SOC
end between the rest points. Parameters come from scipy.optimize.least_squares; their 95 % confidence
intervals from its Jacobian (covariance s^2 (J^T J)^-1, s^2 the residual variance).

**The second RC branch.** Every window is also fitted with two branches in series (tau1 below
TAU_SPLIT_S, tau2 above it: the fast and the slow polarisation, ordered by their bounds). A calibration
with ``rc_branches: 2`` writes the tables of that fit. Only a window that holds the hour-long rest
identifies the slow branch; where a fit holds tau2 at a bound (the window too short to see it), the
tables take R1, tau1, R2, tau2 from the nearest pulses that identify them, as R1 and tau1 of one branch.

**The heat.** From a cycler record and its thermocouples, the cell's heat capacity C and conductance
to ambient h follow from C dT/dt = q - h (T - T_ambient), q = i (OCV(SOC) - v) from the measured current
and voltage and the fitted OCV, integrated exactly per sample (model/thermal.py's step).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares

from .jit import first_call, kernel
from .measured import MeasuredTest
from .schema import ConfigError


class CalibrationError(ConfigError):
    """A fit that did not converge, or a table physics forbids; the message names the file and SOC point."""


@dataclass(frozen=True)
class PulseFit:
    file: str
    pulse: int  # 1-based, in the file's order
    line: int  # the file's line where the pulse starts
    time_s: float
    temperature_k: float
    soc: float
    ocv_v: float
    r0_ohm: float
    r1_ohm: float
    tau1_s: float
    ci95: tuple[float, float, float]  # of R0, R1, tau1
    residual_rms_mv: float
    residual_max_mv: float
    samples: int
    rms_2rc_mv: float  # the same window with a second RC branch: what it would gain
    relaxed: bool  # the window holds a long rest after a low-current discharge: it identifies R1 and tau1
    # the second-order fit of the same window: R0, R1, tau1 (the fast branch), R2, tau2 (the slow one)
    r0_2rc_ohm: float
    r1_2rc_ohm: float
    tau1_2rc_s: float
    r2_ohm: float
    tau2_s: float
    ci95_2rc: tuple[float, float, float, float, float]  # of R0, R1, tau1, R2, tau2
    slow_identified: bool  # relaxed, and tau2 came out inside its bounds (not held at one)


@dataclass(frozen=True)
class TemperatureFit:
    file: str
    temperature_k: float
    capacity_ah: float
    ocv_soc: np.ndarray  # the OCV points: rests, then pseudo-OCV of the low-current discharges
    ocv_v: np.ndarray
    pulses: list[PulseFit] = field(default_factory=list)


@dataclass(frozen=True)
class ThermalFit:
    heat_capacity_j_per_k: float
    conductance_w_per_k: float
    ci95: tuple[float, float]
    residual_rms_k: float
    samples: int


def runs(test: MeasuredTest) -> list[tuple[int, int]]:
    """(start, end) index of each run of rows with one step number and mode."""
    key = test.step * 4 + test.mode
    cut = np.flatnonzero(np.diff(key) != 0) + 1
    return list(zip(np.r_[0, cut].tolist(), np.r_[cut, key.size].tolist(), strict=True))


def discharged_ah(test: MeasuredTest) -> np.ndarray:
    """Charge delivered since the first row (Ah), the current of each row held since the row before."""
    dq = np.r_[0.0, np.diff(test.time_s) * test.current_a[1:]]
    return np.cumsum(dq) / 3600.0


def rc_voltage(t, i, r1, tau, v0=0.0):
    """v1 at every sample: the RC branch, exact for the current of sample n+1 held over (t_n, t_n+1]."""
    a = np.exp(-np.diff(t) / tau)
    v = np.empty(t.size)
    v[0] = v0
    first_call(_recur, v, a, r1 * i[1:] * (1.0 - a))  # compiled once per machine (model/jit.py)
    return v


@kernel
def _recur(v, a, drive):
    """v[n+1] = v[n] a[n] + drive[n]: compiled, since a fit asks for it thousands of times; a product and a
    sum, each rounded, as NumPy rounds them (no fused multiply-add without fastmath)."""
    for n in range(a.size):
        v[n + 1] = v[n] * a[n] + drive[n]


def _fit(residual, x0, lower, upper, what):
    x0 = np.clip(np.asarray(x0, float), np.asarray(lower) * 1.01, np.asarray(upper) * 0.99)
    r = least_squares(residual, x0, bounds=(lower, upper), x_scale="jac")
    if not r.success:
        raise CalibrationError(f"{what}: least_squares did not converge ({r.message})")
    n, p = r.fun.size, len(x0)
    s2 = float(r.fun @ r.fun) / max(n - p, 1)
    try:
        cov = np.linalg.inv(r.jac.T @ r.jac) * s2
    except np.linalg.LinAlgError:
        raise CalibrationError(f"{what}: singular Jacobian, the window cannot identify the parameters") from None
    ci = 1.96 * np.sqrt(np.clip(np.diag(cov), 0.0, None))
    return r, ci


def ocv_curve(soc, ocv):
    """OCV(SOC) through the points: monotone cubic (PCHIP), extrapolated by its end polynomials."""
    from scipy.interpolate import PchipInterpolator

    return PchipInterpolator(soc, ocv, extrapolate=True)


# The second-order fit's bounds: the fast branch below TAU_SPLIT_S, the slow one above it, so the two stay
# ordered (tau1 < tau2) and neither can take the other's place.
TAU_SPLIT_S = 100.0
BOUNDS_2RC = ([1e-5, 1e-6, 1.0, 1e-6, TAU_SPLIT_S], [0.1, 0.1, TAU_SPLIT_S, 0.1, 1e5])
BRANCH_TABLES = {
    1: {"r0_ohm": "r0_ohm", "r1_ohm": "r1_ohm", "tau1_s": "tau1_s"},
    2: {"r0_ohm": "r0_2rc_ohm", "r1_ohm": "r1_2rc_ohm", "tau1_s": "tau1_2rc_s", "r2_ohm": "r2_ohm", "tau2_s": "tau2_s"},
}  # per number of RC branches: each written table, and the PulseFit field it is read from


def _at_bound(value, lower, upper, rel=0.01):
    return value <= lower * (1.0 + rel) or value >= upper * (1.0 - rel)


def _window_model(t, i, ocv, x, branches):
    v = ocv - x[0] * i
    for b in range(branches):
        v = v - rc_voltage(t, i, x[1 + 2 * b], x[2 + 2 * b])
    return v


def fit_temperature(
    test: MeasuredTest,
    temperature_k: float,
    window: str,
    pulse_current_a: float,
    pulse_max_s: float,
    rest_min_s: float,
    shown: str,
    branches: int = 1,
) -> TemperatureFit:
    """OCV, R0, R1, tau1 at each pulse of one HPPC file, and the capacity it delivers (see the module doc).

    Every pulse is fitted with one RC branch and with two; branches (1 or 2) says which fit the pseudo-OCV
    of the low-current discharges is read with, so the OCV table is the one of the cell it goes with.
    """
    if test.current_a is None or test.voltage_v is None or test.mode is None or test.step is None:
        raise CalibrationError(f"{shown}: an HPPC file needs time, current, voltage, step and mode columns")
    t, v = test.time_s, test.voltage_v
    rr = runs(test)
    dur = [t[e - 1] - t[s] for s, e in rr]
    full = [
        k
        for k, (s, e) in enumerate(rr)
        if k and test.mode[s] == 0 and dur[k] >= rest_min_s and test.mode[rr[k - 1][0]] == -1
    ]
    if not full:
        raise CalibrationError(f"{shown}: no rest of {rest_min_s:g} s after a charge: the test has no full point")
    q_all = discharged_ah(test)
    q0 = q_all[rr[full[0]][1] - 1]
    capacity = float(q_all[-1] - q0)
    if capacity <= 0:
        raise CalibrationError(f"{shown}: the test delivers {capacity:.3f} Ah after its full point; expected > 0")
    soc = 1.0 - (q_all - q0) / capacity
    pulses = [
        k
        for k, (s, e) in enumerate(rr)
        if k > full[0]
        and test.mode[s] == 1
        and dur[k] <= pulse_max_s
        and np.median(test.current_a[s:e]) >= pulse_current_a
        and test.mode[rr[k - 1][0]] == 0
        and dur[k - 1] >= rest_min_s
    ]
    if not pulses:
        raise CalibrationError(f"{shown}: no pulse of {pulse_current_a:g} A after a {rest_min_s:g} s rest")
    starts = [rr[k][0] for k in pulses]
    rest_soc = np.array([soc[s - 1] for s in starts])
    rest_ocv = np.array([v[s - 1] for s in starts])
    # The fit's window: from the pulse to the next pulse (``sequence``; the last pulse to its low-current
    # discharge, which runs to the cut-off) or to the end of the pulse's own rest (``relaxation``). Where
    # the OCV is known the voltage is compared: at the rest point's SOC over the pulses (a line with the
    # OCV's local slope through the 1 % of SOC they move), at the next rest point's over the long rest that
    # ends there (SOC does not move in a rest, so the relaxation of the polarisation the low-current
    # discharge built is read against a known OCV). The low-current discharge itself is simulated, not
    # compared: its OCV is what it measures, below.
    curve = ocv_curve(rest_soc[::-1], rest_ocv[::-1])
    slope = curve.derivative()
    fits, dense_s, dense_v = [], [], []
    for n, k in enumerate(pulses):
        low = next((j for j in range(k + 1, len(rr)) if test.mode[rr[j][0]] == 1 and dur[j] > pulse_max_s), None)
        nxt = starts[n + 1] - 1 if n + 1 < len(pulses) else len(t)
        if window == "relaxation":
            end = rr[k + 1][1]
        elif n + 1 < len(pulses):
            end = nxt
        else:
            end = rr[low][0] if low is not None else len(t)
        w = slice(starts[n] - 1, end)
        tw, iw, vw, sw = t[w], test.current_a[w], v[w], soc[w]
        idx = np.arange(w.start, w.stop)
        after_low = idx >= rr[low][1] if low is not None else np.zeros(idx.size, bool)
        in_low = (idx >= rr[low][0]) & ~after_low if low is not None else np.zeros(idx.size, bool)
        ocv = np.where(
            after_low, rest_ocv[min(n + 1, len(pulses) - 1)], rest_ocv[n] + slope(rest_soc[n]) * (sw - rest_soc[n])
        )
        compared = ~in_low
        # time-weighted: each sample stands for the time since the one before, so the hour of rest (a sample a
        # minute) weighs as much as an hour of pulses would, not 1/100 of the pulses' 0.1 s samples
        weight = np.sqrt(np.r_[np.diff(tw), 0.0][compared] + np.r_[0.0, np.diff(tw)][compared]) / math.sqrt(2.0)
        what = f"{shown}: pulse {n + 1} (line {test.lines[starts[n]]}, SOC {rest_soc[n]:.3f})"

        def res(x, tw=tw, iw=iw, ocv=ocv, vw=vw, c=compared, wt=weight, branches=1):
            return (_window_model(tw, iw, ocv, x, branches) - vw)[c] * wt

        r, ci = _fit(res, [2e-3, 2e-3, 60.0], [1e-5, 1e-6, 1.0], [0.1, 0.1, 1e4], what)
        r2, ci2 = _fit(
            lambda x: res(x, branches=2),
            [r.x[0], r.x[1] * 0.5, 30.0, r.x[1] * 0.5, 600.0],
            *BOUNDS_2RC,
            what + " (2 RC)",
        )
        relaxed = bool(window == "relaxation" or after_low.any())
        fits.append(
            PulseFit(
                file=shown,
                pulse=n + 1,
                line=int(test.lines[starts[n]]),
                time_s=float(t[starts[n]]),
                temperature_k=temperature_k,
                soc=float(rest_soc[n]),
                ocv_v=float(rest_ocv[n]),
                r0_ohm=float(r.x[0]),
                r1_ohm=float(r.x[1]),
                tau1_s=float(r.x[2]),
                ci95=tuple(float(c) for c in ci),
                residual_rms_mv=1e3 * math.sqrt(float(np.sum(r.fun**2) / np.sum(weight**2))),
                residual_max_mv=1e3 * float(np.max(np.abs(r.fun / np.maximum(weight, 1e-12)))),
                samples=int(r.fun.size),
                rms_2rc_mv=1e3 * math.sqrt(float(np.sum(r2.fun**2) / np.sum(weight**2))),
                relaxed=relaxed,
                r0_2rc_ohm=float(r2.x[0]),
                r1_2rc_ohm=float(r2.x[1]),
                tau1_2rc_s=float(r2.x[2]),
                r2_ohm=float(r2.x[3]),
                tau2_s=float(r2.x[4]),
                ci95_2rc=tuple(float(c) for c in ci2),
                slow_identified=relaxed and not _at_bound(r2.x[4], BOUNDS_2RC[0][4], BOUNDS_2RC[1][4]),
            )
        )
        if window != "sequence" or low is None:
            continue
        # pseudo-OCV of the low-current discharge: measured + R0 i + v1, v1 of this fit carried through it
        w = slice(starts[n] - 1, rr[low][1] if n + 1 < len(pulses) else len(t))
        tw, iw, vw, sw = t[w], test.current_a[w], v[w], soc[w]
        # R1 and tau1 of the nearest pulse whose window identifies them (the last pulse's has no long rest)
        if branches == 2:
            known = [f for f in fits if f.slow_identified] or [f for f in fits if f.relaxed] or fits
            f = known[-1]
            v1 = rc_voltage(tw, iw, f.r1_2rc_ohm, f.tau1_2rc_s) + rc_voltage(tw, iw, f.r2_ohm, f.tau2_s)
            r0 = r2.x[0]
        else:
            known = [f for f in fits if f.relaxed] or fits
            v1 = rc_voltage(tw, iw, known[-1].r1_ohm, known[-1].tau1_s)
            r0 = r.x[0]
        sel = np.arange(rr[low][0], w.stop) - w.start
        sel = sel[np.unique(np.linspace(0, sel.size - 1, 16).round().astype(int))][1:]
        dense_s += sw[sel].tolist()
        dense_v += (vw[sel] + r0 * iw[sel] + v1[sel]).tolist()
    pts_soc, pts_ocv = np.r_[rest_soc, dense_s], np.r_[rest_ocv, dense_v]
    order = np.argsort(pts_soc)
    pts_soc, pts_ocv = pts_soc[order], pts_ocv[order]
    keep = np.r_[True, np.diff(pts_soc) > 1e-6]
    pts_soc, pts_ocv = pts_soc[keep], pts_ocv[keep]
    # the full point: SOC 1 at the end of the first rest
    full_v = float(v[rr[full[0]][1] - 1])
    ocv_soc = np.r_[pts_soc, 1.0] if pts_soc[-1] < 1.0 - 1e-6 else pts_soc
    ocv_v = np.r_[pts_ocv, full_v] if pts_soc[-1] < 1.0 - 1e-6 else pts_ocv
    return TemperatureFit(shown, temperature_k, capacity, ocv_soc, ocv_v, fits)


def tables_on_grid(fits: list[TemperatureFit], soc_grid: list[float], branches: int = 1) -> dict[str, np.ndarray]:
    """The 2-D tables (SOC x T) on soc_grid: OCV interpolated from each file's points, R0, R1, tau1 (and R2,
    tau2 with branches=2) from its pulses (held beyond the first and last); CalibrationError where the OCV
    does not rise with SOC."""
    grid = np.asarray(soc_grid, float)
    fields = BRANCH_TABLES[branches]
    out = {name: np.zeros((grid.size, len(fits))) for name in ("ocv_v", *fields)}
    for m, f in enumerate(fits):
        out["ocv_v"][:, m] = ocv_curve(f.ocv_soc, f.ocv_v)(grid)
        # R0 from every pulse; the branches from those whose window holds the long rest that identifies them,
        # and with two branches, whose slow branch came out inside its bounds (else the nearest that did)
        for name, source in fields.items():
            if name == "r0_ohm":
                use = f.pulses
            elif branches == 2:
                use = [p for p in f.pulses if p.slow_identified] or [p for p in f.pulses if p.relaxed]
            else:
                use = [p for p in f.pulses if p.relaxed]
            use = use or f.pulses
            ps = np.array([p.soc for p in use])
            order = np.argsort(ps)
            vals = np.array([getattr(p, source) for p in use])
            out[name][:, m] = np.interp(grid, ps[order], vals[order])
        dv = np.diff(out["ocv_v"][:, m])
        if (dv <= 0).any():
            k = int(np.flatnonzero(dv <= 0)[0])
            raise CalibrationError(
                f"{f.file}: OCV {out['ocv_v'][k + 1, m]:.4f} V at SOC {grid[k + 1]:g} is not above "
                f"{out['ocv_v'][k, m]:.4f} V at SOC {grid[k]:g}; expected an OCV that rises with SOC"
            )
    return out


def fit_thermal(
    time_s: np.ndarray,
    heat_w: np.ndarray,
    temperature_k: np.ndarray,
    ambient_k: np.ndarray,
    shown: str,
) -> ThermalFit:
    """C and h of C dT/dt = q - h (T - T_amb) on samples of q, T and T_amb (q held over each sample)."""
    dt = np.diff(time_s)

    def simulate(x):
        c, h = x
        a = np.exp(-h * dt / c)
        gain = -np.expm1(-h * dt / c) / h
        out = np.empty(time_s.size)
        out[0] = temperature_k[0]
        for n in range(dt.size):  # model/thermal.py's step, with the sample's ambient
            amb = ambient_k[n + 1]
            out[n + 1] = amb + (out[n] - amb) * a[n] + heat_w[n + 1] * gain[n]
        return out

    r, ci = _fit(lambda x: simulate(x) - temperature_k, [800.0, 1.0], [10.0, 1e-3], [1e5, 100.0], f"{shown}: heat")
    return ThermalFit(
        heat_capacity_j_per_k=float(r.x[0]),
        conductance_w_per_k=float(r.x[1]),
        ci95=(float(ci[0]), float(ci[1])),
        residual_rms_k=math.sqrt(float(np.mean(r.fun**2))),
        samples=int(r.fun.size),
    )
