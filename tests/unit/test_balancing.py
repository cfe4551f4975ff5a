"""Balancing: the BMS rule, and charge and energy still closing with it on."""

import numpy as np
import pytest

import model
from model import ConfigError, balancing, battery, thermal, to_config
from tests.helpers import cfg

MISMATCH = "battery.imbalance.module_soc_offsets=[0.1,0.05,0.0,-0.05,-0.1]"
ISO = thermal.params(to_config(cfg()).battery, 0.1)  # the paper's isothermal cells


def pack(*overrides, dt=0.1):
    c = to_config(cfg("battery.soc_initial=0.8", MISMATCH, *overrides)).battery
    p = battery.params(c, dt)
    state = battery.initial_state(c, p)
    w = battery.work_arrays(p)
    battery.rest(state, p, dt, w, thermal.params(c, dt))
    return p, state, w


def test_the_mismatch_offsets_each_modules_cells():
    p, state, _ = pack()
    soc = state.soc.reshape(p.n_modules, -1)
    assert np.allclose(soc.mean(axis=1), [0.9, 0.85, 0.8, 0.75, 0.7], atol=1e-12)


def test_passive_balancing_bleeds_the_groups_above_the_threshold_only():
    p, state, w = pack("battery.balancing.mode=passive")
    balancing.plan(state, p, w)
    soc = w.charge_group / p.group_capacity_c
    bleeding = w.x_group > 0
    assert np.array_equal(bleeding, soc - soc.min() > p.balance_threshold_soc)
    assert np.allclose(w.x_group[bleeding], w.v_group[bleeding] * p.bleed_conductance_s)


def test_a_bleed_stays_on_inside_the_dead_band_and_goes_off_below_it():
    p, state, w = pack("battery.balancing.mode=passive")
    balancing.plan(state, p, w)
    g = int(np.argmax(w.charge_group))
    lowest = (w.charge_group / p.group_capacity_c).min()
    for above, on in ((0.008, True), (0.004, False), (0.008, False), (0.012, True)):
        w.charge_group[g] = (lowest + above) * p.group_capacity_c[g]
        balancing.plan(state, p, w)
        assert (w.x_group[g] > 0) == on, above


def test_active_balancing_delivers_its_efficiency_of_what_it_draws():
    p, state, w = pack("battery.balancing.mode=active")
    balancing.plan(state, p, w)
    gpm = p.groups_per_module
    drawn = w.v_module[0] * w.x_group[0]  # module 0 is the fullest, 4 the emptiest
    delivered = -w.v_module[4] * w.x_group[4 * gpm]
    assert np.all(w.x_group[:gpm] == p.transfer_current_a)
    assert delivered == pytest.approx(p.transfer_efficiency * drawn, rel=1e-12)
    assert np.all(w.x_group[gpm : 4 * gpm] == 0.0)


@pytest.mark.parametrize("mode", ["passive", "active"])
def test_a_groups_charge_follows_the_pack_current_and_the_balancing_draw(mode):
    p, state, w = pack(f"battery.balancing.mode={mode}")
    for n in range(500):
        balancing.plan(state, p, w)
        battery.advance(state, p, 0.1, w, 40.0 if n % 20 < 12 else -10.0, False, ISO)
    cells = (state.soc * p.capacity_c).sum(axis=1)
    assert np.allclose(w.charge_group, cells, rtol=0, atol=1e-9 * p.group_capacity_c.max())


@pytest.mark.parametrize("mode", ["passive", "active"])
def test_the_energy_balance_closes_with_balancing_on(mode):
    s = model.simulate(
        cfg(MISMATCH, "battery.soc_initial=0.8", f"battery.balancing.mode={mode}", "sim.duration_s=600")
    ).summary
    assert abs(s["balance_residual_rel"]) < 1e-5
    assert s["balancing_energy_kwh"] > 0


def test_active_balancing_closes_a_ten_percent_mismatch_at_rest():
    s = model.simulate(cfg("scenario=balancing_rest", "battery.balancing.mode=active")).summary
    assert s["module_soc_spread_initial"] == pytest.approx(0.2, abs=1e-9)
    assert s["time_to_balance_s"] < s["duration_s"]
    assert s["module_soc_spread_final"] <= 0.01


def test_offsets_for_another_number_of_modules_are_refused_naming_the_key():
    with pytest.raises(
        ConfigError, match=r"battery.imbalance.module_soc_offsets=\[0.1, -0.1\]: has 2 values, expected 5"
    ):
        to_config(cfg("battery.imbalance.module_soc_offsets=[0.1,-0.1]"))


def test_a_dead_band_as_wide_as_the_threshold_is_refused():
    with pytest.raises(ConfigError, match=r"battery.balancing.dead_band_soc=0.02: expected a value below"):
        to_config(cfg("battery.balancing.dead_band_soc=0.02"))
