"""The paper's 1000 s run: conservation, Coulomb counting (test_every_cycle: the same promises on every cycle)."""

import numpy as np
import pytest

import model
from model import analytics
from tests.helpers import cfg

PORTS = [
    "velocity_kmh",
    "motor_speed_rpm",
    "soc",
    "soc_range_km",
    "current_a",
    "voltage_v",
    "distance_km",
    "motor_torque_nm",
    "energy_kwh",
]


def test_reference_run_covers_1000_s_at_0_1_s(reference):
    ts = reference.timeseries
    assert len(ts) == 10001
    assert ts.time_s.iloc[-1] == pytest.approx(1000.0)


def test_timeseries_carries_the_nine_ports_right_after_time(reference):
    assert list(reference.timeseries.columns[:10]) == ["time_s"] + PORTS


def test_timeseries_carries_reference_power_range_and_modules(reference):
    cols = set(reference.timeseries.columns)
    assert {"speed_ref_kmh", "power_w", "range_energy_km"} <= cols
    for m in range(1, 6):
        assert {f"module_{m}_soc", f"module_{m}_voltage_v", f"module_{m}_current_a"} <= cols


def test_module_voltages_add_up_to_the_pack_voltage_less_wiring(reference):
    ts = reference.timeseries
    modules = sum(ts[f"module_{m}_voltage_v"] for m in range(1, 6))
    assert np.allclose(modules - 0.05 * ts.current_a, ts.voltage_v, atol=1e-9)


def test_terminal_energy_is_chemical_energy_less_cell_and_wiring_losses(reference):
    s = reference.summary
    cell_losses = (
        s["balance_cell_ohmic_loss_j"]
        + s["balance_cell_rc_loss_j"]
        + s["balance_cell_rc_stored_j"]
        + s["balance_wiring_loss_j"]
    )
    terminal = s["energy_kwh"] * 3.6e6
    assert terminal + cell_losses == pytest.approx(s["balance_chemical_released_j"], rel=5e-3)


def test_coulomb_counting_agrees_with_the_charge_drawn(reference):
    s = reference.summary
    # (SOC_initial - SOC_final) x 80 Ah = charge_ah: the paper found a discrepancy here
    assert (s["soc_initial"] - s["soc_final"]) * 80.0 == pytest.approx(s["charge_ah"], rel=5e-3)


def test_energy_is_the_integral_of_pack_power(reference):
    ts = reference.timeseries
    # Eq. (13)-(14): the power of each step held over the step
    assert np.sum(ts.power_w.iloc[1:]) * 0.1 / 3.6e6 == pytest.approx(ts.energy_kwh.iloc[-1], rel=1e-9)


def test_traction_less_regeneration_is_net_energy(reference):
    s = reference.summary
    assert s["energy_traction_kwh"] - s["energy_regen_kwh"] == pytest.approx(s["energy_kwh"], rel=1e-12)
    assert s["energy_regen_kwh"] > 0


def test_linear_range_starts_at_r_full_and_follows_soc(reference):
    ts = reference.timeseries
    assert ts.soc_range_km.iloc[0] == pytest.approx(95.0)
    assert np.allclose(ts.soc_range_km, 95.0 * ts.soc)


def test_the_linear_range_of_the_papers_pack_is_its_r_full_exactly():
    assert analytics.range_full_km(model.to_config(cfg())) == 95.0


@pytest.mark.parametrize(("modules", "full_km"), [(4, 76.0), (6, 114.0)])
def test_the_linear_range_of_a_full_pack_scales_with_its_rated_energy(modules, full_km):
    """4.608 and 6.912 kWh for 4 and 6 modules against the paper's 5.76 (its Table 6: ~77 and ~114 km)."""
    c = cfg(f"battery.modules_in_series={modules}")
    assert analytics.range_full_km(model.to_config(c)) == pytest.approx(full_km, rel=1e-12)


def test_the_linear_range_halves_with_half_the_cells_in_parallel():
    c = model.to_config(cfg("battery.cells_in_parallel=8"))
    assert analytics.range_full_km(c) == pytest.approx(47.5, rel=1e-12)


def test_energy_range_waits_for_the_warm_up(reference):
    ts = reference.timeseries
    assert ts.loc[ts.time_s < 30.0, "range_energy_km"].isna().all()
    assert ts.loc[ts.time_s >= 30.0, "range_energy_km"].notna().all()


def test_same_config_gives_the_same_numbers(reference):
    again = model.simulate(cfg())
    assert again.summary == reference.summary
    assert again.timeseries.equals(reference.timeseries)


def test_no_value_is_nan_or_infinite_but_the_energy_range_before_warm_up(reference):
    ts = reference.timeseries.drop(columns=["range_energy_km", "specific_energy_wh_per_km"])
    assert np.isfinite(ts.to_numpy(dtype=float)).all()


@pytest.mark.parametrize(
    "overrides",
    [
        ("motor=pmsm_8p4kw_losses",),
        (
            "cycle.grade_deg=3",
            "battery.spread.capacity_rel_std=0.03",
            "battery.spread.resistance_rel_std=0.05",
            "battery.spread.soc_std=0.01",
        ),
    ],
    ids=["loss_model", "hill_with_cell_spread"],
)
def test_energy_is_conserved_beyond_the_reference(overrides):
    s = model.simulate(cfg(*overrides, "sim.duration_s=600")).summary
    assert abs(s["balance_residual_rel"]) < 5e-4


def test_energy_range_is_remaining_energy_over_specific_energy(reference):
    from model import analytics

    ts = reference.timeseries
    last = ts.iloc[-1]
    remaining_wh = analytics.remaining_energy_j(np.array([last.soc]), reference.raw)[0] / 3600.0
    e_spec = last.energy_kwh * 1000.0 / last.distance_km  # Eq. (16), Wh/km
    assert last.range_energy_km == pytest.approx(remaining_wh / e_spec, rel=1e-12)  # Eq. (17)
    # 20 series groups x 80 Ah x the OCV table integrated from 0 to the SOC
    assert remaining_wh == pytest.approx(20 * 80 * 3.745 * last.soc, rel=0.02)


def test_driver_integrator_does_not_wind_up_at_the_torque_limit():
    # 100 s asking for 150 km/h (the vehicle tops out near 64), then 30 km/h
    res = model.simulate(cfg("cycle.breakpoints=[[0,150],[100,150],[101,30],[300,30]]", "sim.duration_s=300"))
    ts = res.timeseries
    after = ts[ts.time_s > 160]
    assert after.velocity_kmh.max() < 30.5
    assert abs(ts.velocity_kmh.iloc[-1] - 30.0) < 0.1
