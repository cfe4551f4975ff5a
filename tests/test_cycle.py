import numpy as np
import pytest
from conftest import cfg
from scipy.io import savemat

from model import ConfigError, cycle, to_config


@pytest.fixture(scope="module")
def competition():
    return cycle.from_config(to_config(cfg()).cycle)


def test_competition_cycle_has_6001_samples_over_600_s(competition):
    assert competition.time_s.size == 6001
    assert competition.duration_s == pytest.approx(600.0)
    assert np.allclose(np.diff(competition.time_s), 0.1)


def test_competition_cycle_mean_speed_is_the_papers_17_7_kmh(competition):
    assert competition.mean_speed_kmh == pytest.approx(17.7, abs=0.05)


def test_competition_cycle_peak_speed_is_40_kmh(competition):
    assert competition.peak_speed_kmh == pytest.approx(40.0)


def test_longer_run_repeats_the_cycle(competition):
    t = np.arange(0.0, 400.0, 0.1)
    assert np.allclose(competition.speed_at(t + 600.0), competition.speed_at(t))


def test_cycle_without_repeat_holds_its_last_speed():
    c = cycle.from_breakpoints([[0, 0], [10, 20]], repeat=False)
    assert c.speed_at(np.array([50.0]))[0] == pytest.approx(20 / 3.6)


def test_csv_cycle_is_read_in_kmh(tmp_path):
    path = tmp_path / "c.csv"
    path.write_text("time_s,speed_kmh\n0,0\n10,36\n20,36\n")
    c = cycle.from_csv(str(path))
    assert c.speed_at(np.array([15.0]))[0] == pytest.approx(10.0)


def test_csv_cycle_with_missing_column_names_it(tmp_path):
    path = tmp_path / "c.csv"
    path.write_text("time,speed_kmh\n0,0\n10,36\n")
    with pytest.raises(ConfigError, match=r"cycle.path.*missing column.*time_s"):
        cycle.from_csv(str(path))


def test_csv_cycle_with_negative_speed_is_refused(tmp_path):
    path = tmp_path / "c.csv"
    path.write_text("time_s,speed_kmh\n0,0\n10,-5\n")
    with pytest.raises(ConfigError, match="speeds >= 0"):
        cycle.from_csv(str(path))


def test_csv_cycle_with_time_not_increasing_is_refused(tmp_path):
    path = tmp_path / "c.csv"
    path.write_text("time_s,speed_kmh\n0,0\n10,5\n10,6\n")
    with pytest.raises(ConfigError, match="time must increase"):
        cycle.from_csv(str(path))


def test_mat_cycle_as_n_by_2_matrix(tmp_path):
    path = tmp_path / "driveCycle.mat"
    t = np.arange(0, 60.1, 0.1)
    savemat(path, {"driveCycle": np.column_stack([t, np.minimum(t, 30.0)])})
    c = cycle.from_mat(str(path))
    assert c.speed_at(np.array([20.0]))[0] == pytest.approx(20 / 3.6)


def test_mat_cycle_as_struct_with_time_and_data(tmp_path):
    path = tmp_path / "driveCycle.mat"
    t = np.arange(0, 10.1, 0.1)
    savemat(path, {"cyc": {"Time": t, "Data": 2.0 * np.ones_like(t)}})
    c = cycle.from_mat(str(path), speed_unit="mps")
    assert c.speed_at(np.array([5.0]))[0] == pytest.approx(2.0)


def test_mat_cycle_as_two_vectors(tmp_path):
    path = tmp_path / "driveCycle.mat"
    t = np.arange(0, 10.1, 0.1)
    savemat(path, {"time": t, "speed": 18.0 * np.ones_like(t)})
    c = cycle.from_mat(str(path))
    assert c.speed_at(np.array([5.0]))[0] == pytest.approx(5.0)


def test_mat_cycle_with_several_variables_asks_which(tmp_path):
    path = tmp_path / "driveCycle.mat"
    savemat(path, {"a": np.zeros((3, 2)), "b": np.zeros((3, 2))})
    with pytest.raises(ConfigError, match="set cycle.mat_variable"):
        cycle.from_mat(str(path))


def test_mat_cycle_through_the_config_drives_the_run(tmp_path):
    import model

    path = tmp_path / "driveCycle.mat"
    t = np.arange(0, 100.1, 0.1)
    savemat(path, {"driveCycle": np.column_stack([t, np.minimum(t, 20.0)])})
    res = model.simulate(cfg("cycle.source=mat", f"cycle.path={path}", "sim.duration_s=90"))
    assert res.timeseries["speed_ref_kmh"].iloc[-1] == pytest.approx(20.0)


def test_grade_profile_is_applied_by_distance():
    import model

    res = model.simulate(cfg(
        "cycle.breakpoints=[[0,0],[10,20],[200,20]]", "sim.duration_s=100",
        "cycle.grade_profile.distance_m=[0,100,101]", "cycle.grade_profile.grade_deg=[0,0,5]",
    ))
    ts = res.timeseries
    assert ts.loc[ts.distance_km < 0.099, "grade_deg"].max() == pytest.approx(0.0)
    assert ts.loc[ts.distance_km > 0.102, "grade_deg"].min() == pytest.approx(5.0)
