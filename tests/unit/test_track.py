"""A track is a closed centre line resampled by distance, with its curvature and grade; a bad one is refused."""

import math

import numpy as np
import pytest

import model
from model import ConfigError, track


def circle(path, radius=20.0, n=400, z=None, header="x_m,y_m"):
    a = np.linspace(0.0, 2.0 * math.pi, n + 1)
    lines = [header]
    for k, t in enumerate(a):
        row = [radius * math.cos(t), radius * math.sin(t)] + ([z(t)] if z else [])
        lines.append(",".join(f"{v:.6f}" for v in row))
        if k == 3:
            lines.append("# a comment line does not count")
    path.write_text("\n".join(lines) + "\n")
    return path


def load(*overrides):
    return track.load(model.to_config(model.compose(["scenario=lap", *overrides])).cycle.track)


def from_csv(path, *overrides):
    return load("cycle/track=csv_file", f"cycle.track.path={path}", *overrides)


def test_a_circle_is_resampled_to_its_length_and_its_radius(tmp_path):
    tr = from_csv(circle(tmp_path / "c.csv"))
    assert tr.length_m == pytest.approx(2 * math.pi * 20.0, rel=1e-4)
    assert np.allclose(np.diff(tr.distance_m), 0.5, rtol=0.01)  # cycle.track.resample_step_m
    assert np.allclose(tr.curvature_per_m, 1 / 20.0, rtol=2e-3)  # counter-clockwise: left, positive


def test_a_clockwise_circle_turns_right(tmp_path):
    path = circle(tmp_path / "c.csv")
    lines = path.read_text().splitlines()
    path.write_text("\n".join([lines[0], *reversed(lines[1:])]) + "\n")
    assert np.allclose(from_csv(path).curvature_per_m, -1 / 20.0, rtol=2e-3)


def test_a_gps_log_is_projected_onto_the_plane_about_its_mean_latitude(tmp_path):
    r_deg = math.degrees(20.0 / track.EARTH_RADIUS_M)
    a = np.linspace(0.0, 2.0 * math.pi, 401)
    lat0 = 45.0
    lat = lat0 + r_deg * np.sin(a)
    lon = 7.0 + r_deg * np.cos(a) / math.cos(math.radians(lat0))
    rows = ["lat_deg,lon_deg,alt_m"] + [f"{la:.10f},{lo:.10f},300.0" for la, lo in zip(lat, lon, strict=True)]
    (tmp_path / "gps.csv").write_text("\n".join(rows) + "\n")
    tr = from_csv(tmp_path / "gps.csv")
    assert tr.length_m == pytest.approx(2 * math.pi * 20.0, rel=2e-3)
    assert np.allclose(tr.curvature_per_m, 1 / 20.0, rtol=5e-3)


def test_the_grade_is_taken_from_the_elevation(tmp_path):
    # a circle that rises 2 m and falls back: z = sin(t); dz/ds = cos(t) / R
    tr = from_csv(circle(tmp_path / "c.csv", z=lambda t: 2.0 * math.sin(t), header="x_m,y_m,z_m"))
    t = np.arctan2(tr.y_m, tr.x_m)
    assert np.allclose(np.tan(tr.grade_rad), 2.0 * np.cos(t) / 20.0, atol=2e-3)
    assert tr.climb_m == pytest.approx(4.0, rel=1e-2)


def test_the_smoothing_takes_a_gps_logs_noise_out_of_the_curvature(tmp_path):
    path = circle(tmp_path / "c.csv", n=600)
    rng = np.random.default_rng(3)
    lines = path.read_text().splitlines()
    noisy = [lines[0]]
    for ln in lines[1:]:
        if ln.startswith("#"):
            continue
        x, y = (float(v) for v in ln.split(","))
        noisy.append(f"{x + rng.normal(0, 0.05):.6f},{y + rng.normal(0, 0.05):.6f}")
    path.write_text("\n".join(noisy) + "\n")
    with pytest.raises(ConfigError, match=r"tighter than a vehicle turns.*or more cycle.track.smoothing_m"):
        from_csv(path, "cycle.track.smoothing_m=0")  # through every noisy point: wild curvature
    smooth = from_csv(path, "cycle.track.smoothing_m=12")  # halves wiggles of 12 m, keeps the 126 m lap
    assert np.abs(smooth.curvature_per_m * 20.0 - 1).max() < 0.1


def test_the_baja_endurance_course_closes_and_climbs_as_its_file_says():
    tr = load()  # scenario lap's default track: conf/cycle/track/baja_endurance_course.yaml
    assert tr.length_m == pytest.approx(1584.6, rel=2e-3)  # the sum of its segments' lengths
    assert tr.z_m[-1] == pytest.approx(tr.z_m[0], abs=1e-9)
    assert tr.climb_m == pytest.approx(42.2, rel=0.02)  # the segments' climbs
    assert 1.0 / np.abs(tr.curvature_per_m).max() > 6.0  # its tightest hairpin, 7.5 m, rounded by the spline


def test_a_track_of_too_few_points_is_refused_naming_the_file(tmp_path):
    (tmp_path / "t.csv").write_text("x_m,y_m\n0,0\n10,0\n0,0\n")
    with pytest.raises(ConfigError, match=r"cycle.track.path='.*t.csv': 3 point\(s\); expected at least 4"):
        from_csv(tmp_path / "t.csv")


def test_an_open_track_is_refused_naming_its_first_and_last_line(tmp_path):
    (tmp_path / "t.csv").write_text("x_m,y_m\n0,0\n100,0\n100,100\n0,100\n0,50\n")
    with pytest.raises(ConfigError, match=r"not closed: its last point \(line 6\) is 50.0 m from its first \(line 2\)"):
        from_csv(tmp_path / "t.csv")


def test_a_track_that_crosses_itself_is_refused_naming_the_lines(tmp_path):
    # a bow tie: the edges 2-3 and 4-5 cross
    (tmp_path / "t.csv").write_text("x_m,y_m\n0,0\n100,100\n100,0\n0,100\n0,0\n")
    crossing = r"crosses itself: the edge from line 2 to line 3 crosses the edge from line 4"
    with pytest.raises(ConfigError, match=crossing):
        from_csv(tmp_path / "t.csv")


def test_a_turn_tighter_than_a_vehicle_turns_is_refused_naming_the_line(tmp_path):
    tight = r"a turn of radius (1.9\d|2.0\d) m near line \d+, tighter than a vehicle turns"
    with pytest.raises(ConfigError, match=tight):
        from_csv(circle(tmp_path / "c.csv", radius=2.0, n=100))


def test_a_repeated_point_is_refused_naming_both_lines(tmp_path):
    (tmp_path / "t.csv").write_text("x_m,y_m\n0,0\n100,0\n100,0\n100,100\n0,100\n0,0\n")
    with pytest.raises(ConfigError, match=r"line 4 repeats the point of line 3"):
        from_csv(tmp_path / "t.csv")


def test_a_cell_that_is_not_a_number_is_refused_naming_column_and_line(tmp_path):
    (tmp_path / "t.csv").write_text("x_m,y_m\n0,0\n100,x\n100,100\n0,100\n0,0\n")
    with pytest.raises(ConfigError, match=r"column 'y_m', line 3: 'x' is not a number"):
        from_csv(tmp_path / "t.csv")


def test_a_track_file_that_does_not_exist_is_refused_naming_the_key(tmp_path):
    with pytest.raises(ConfigError, match=r"cycle.track.path='.*nope.csv': no such file"):
        from_csv(tmp_path / "nope.csv")


def test_segments_that_do_not_return_to_the_start_are_refused():
    with pytest.raises(ConfigError, match=r"cycle.track.segments: not closed"):
        load("cycle.track.segments=[{length_m:100},{length_m:50,turn_deg:180},{length_m:80}]")


def test_a_lap_on_a_cycle_that_is_not_a_track_is_refused_before_any_run():
    with pytest.raises(ConfigError, match=r"scenario.event=lap: timed round a track; expected cycle.source=track"):
        model.to_config(model.compose(["scenario.event=lap"]))  # the reference drive: cycle atv_competition


def test_a_track_cycle_with_its_own_grade_is_refused():
    with pytest.raises(ConfigError, match=r"the track's elevation gives the grade"):
        model.to_config(model.compose(["scenario=lap", "cycle.grade_deg=3"]))


def test_a_course_is_loaded_once_per_process_and_handed_out_read_only():
    first, again = load(), load()
    assert again is first
    with pytest.raises(ValueError):
        first.grade_rad[0] = 0.1


def test_a_layout_file_written_again_is_loaded_again(tmp_path):
    path = circle(tmp_path / "c.csv", radius=20.0)
    before = from_csv(path)
    circle(path, radius=25.0)
    assert from_csv(path).length_m == pytest.approx(2 * math.pi * 25.0, rel=1e-4) != before.length_m
