"""The yardstick of the time loop: the cell update alone, vectorised over the cells of a group.

    python benchmarks/minimal_kernel.py [--repeats 11] [overrides ...]

The floor kernel takes the pack current of every step from a full run and
does only what the physics of the pack needs: each cell's current from its
group's voltage, its RC branch and SOC advanced exactly (Eq. 9, 11), its
Thevenin equivalent for the next step from its table segment (Eq. 8, 10),
and the groups' Norton sums, in one pass over a group's cells that LLVM runs
four cells at a time (the model's own helpers: battery._segment_tables,
_gamma_series, and keep_segments / group_equivalents where a cell changes
segment). No limits, no loss or throughput bookkeeping, no extremes, no
module sums, no recording. It must end on the full loop's cell SOCs (to
1e-12); then the two are timed side by side, alternating, in one process,
and the script prints the medians, the loop's cost per cell-step beside its
target (LOOP_TARGET_NS) and the loop's ratio to the floor.

Both are timed twice over: by the wall clock and by the thread's CPU time.
On a shared machine the wall clock also counts the time the thread waited for
a core, which lands on one run or the other at random; the CPU time counts
only the work. The verdict is the median of the per-pair ratios of CPU time:
the two runs of a pair follow each other, so they share the machine's state,
and one disturbed pair moves a median of ratios less than it moves either
median (the ratio of the medians and of the fastest runs are printed beside).
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

import model  # noqa: E402
from model import battery, thermal, timeloop  # noqa: E402
from model.jit import cell_kernel  # noqa: E402

LOOP_TARGET_NS = 8.0  # issue 23: the loop's cost per cell-step on this machine


@cell_kernel
def floor_pack(state, p, dt, w, currents):
    """Apply currents[n] in step n to the pack (state, w from battery.rest), the cell update and nothing else."""
    soc_a, vrc_a, r_scale, inv_cap = state.soc, state.v_rc, p.r_scale, p.inv_capacity_per_c
    e_a, inv_r_a, r1_a, a_a = w.e, w.inv_r, w.r1, w.a
    sl, low, high, e_g, r_g = w.segment_lines, w.segment_low, w.segment_high, w.e_group, w.r_group
    n_p = soc_a.shape[1]
    for n in range(currents.size):
        current = currents[n]
        for g in range(e_g.size):
            vg = e_g[g] - r_g[g] * current
            conductance = 0.0
            current_sum = 0.0
            redo = 0
            for j in range(n_p):
                i = (e_a[g, j] - vg) * inv_r_a[g, j]
                v_inf = r1_a[g, j] * i
                v1 = v_inf + (vrc_a[g, j] - v_inf) * a_a[g, j]
                vrc_a[g, j] = v1
                s = soc_a[g, j] - i * dt * inv_cap[g, j]
                soc_a[g, j] = s
                redo += (s <= low[g, j]) | (s > high[g, j])
                ocv, r0, r1, tau = battery._segment_tables(sl, g, j, s, r_scale[g, j])
                x = dt / tau
                gamma = battery._gamma_series(x)
                redo += not (x < battery.SERIES_LIMIT)
                e = ocv - gamma * v1
                inv_r = 1.0 / (r0 + r1 * (1.0 - gamma))
                e_a[g, j] = e
                inv_r_a[g, j] = inv_r
                r1_a[g, j] = r1
                a_a[g, j] = 1.0 - x * gamma
                conductance += inv_r
                current_sum += e * inv_r
            if redo:
                battery.keep_segments(g, soc_a, p, w)
                conductance, current_sum = battery.group_equivalents(g, state, p, dt, w, False)
            r_g[g] = 1.0 / conductance
            e_g[g] = current_sum / conductance


def _run_floor(cfg, pp, hp, dt, currents):
    """(wall s, thread CPU s, the cells' SOC at the end)."""
    state = battery.initial_state(cfg.battery, pp)
    w = battery.work_arrays(pp)
    battery.rest(state, pp, dt, w, hp)
    t0, c0 = time.perf_counter(), time.thread_time()
    floor_pack(state, pp, dt, w, currents)
    return time.perf_counter() - t0, time.thread_time() - c0, state.soc


def report(label: str, loop_s: list[float], minimal_s: list[float], cell_steps: int) -> float:
    """Print medians, fastest pair and ratios of one clock's samples; return the median per-pair ratio."""
    ml, mm = statistics.median(loop_s), statistics.median(minimal_s)
    ratios = sorted(a / b for a, b in zip(loop_s, minimal_s, strict=True))
    print(f"  {label}:")
    print(f"    time loop       {ml * 1e3:8.2f} ms  ({ml / cell_steps * 1e9:.1f} ns per cell-step)")
    print(f"    floor kernel    {mm * 1e3:8.2f} ms  ({mm / cell_steps * 1e9:.1f} ns per cell-step)")
    print(
        f"    loop / floor    {ml / mm:.3f}x (fastest of each {min(loop_s) / min(minimal_s):.3f}x; "
        f"per-pair ratios {ratios[0]:.2f} to {ratios[-1]:.2f}, median {statistics.median(ratios):.3f})"
    )
    return statistics.median(ratios)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=11)
    ap.add_argument("overrides", nargs="*")
    args = ap.parse_args()

    cfg = model.to_config(model.compose(args.overrides))
    if cfg.battery.thermal.model != "isothermal" or cfg.battery.cell.r2_ohm:
        raise SystemExit(
            "the floor kernel is the isothermal pack's, with one RC branch: no battery.thermal or 2-RC cell"
        )
    dt = cfg.sim.dt_s
    pp = battery.params(cfg.battery, dt)
    hp = thermal.params(cfg.battery, dt)

    # the full loop gives the currents to apply, every step, and the cells' SOC to end on
    recorded = model.compose([*args.overrides, f"sim.output_dt_s={dt}"])
    raw = timeloop.run(recorded)
    currents = raw.signals["pack_current_a"][1 : raw.steps + 1].copy()
    *_, soc = _run_floor(cfg, pp, hp, dt, currents)
    diff = float(np.max(np.abs(soc - raw.soc_cells_final)))
    print(f"cells' SOC at the end, floor kernel vs the loop: max |difference| {diff:.2e}")
    if diff > 1e-12:
        raise SystemExit("the floor kernel does not reproduce the loop; the comparison would be meaningless")

    loop_wall, loop_cpu, floor_wall, floor_cpu = [], [], [], []
    for _ in range(args.repeats):  # alternating, so both see the same machine load
        r = timeloop.run(cfg)
        loop_wall.append(r.wall_time_s)
        loop_cpu.append(r.cpu_time_s)
        wall, cpu, _ = _run_floor(cfg, pp, hp, dt, currents)
        floor_wall.append(wall)
        floor_cpu.append(cpu)
    cell_steps = raw.steps * pp.capacity_c.size
    print(f"{raw.steps} steps x {pp.capacity_c.size} cells, medians of {args.repeats} alternating runs:")
    report("wall clock", loop_wall, floor_wall, cell_steps)
    ratio = report("thread CPU time (the verdict: the median per-pair ratio)", loop_cpu, floor_cpu, cell_steps)
    loop_ns = statistics.median(loop_cpu) / cell_steps * 1e9
    verdict = "met" if loop_ns <= LOOP_TARGET_NS else "NOT met"
    print(f"  the loop: {loop_ns:.2f} ns per cell-step of thread CPU, target <= {LOOP_TARGET_NS} ns -> {verdict}")
    print(f"  the loop / the floor: {ratio:.3f}x (median per-pair ratio; what the loop does beyond the cells)")


if __name__ == "__main__":
    main()
