"""A closed course: its centre line resampled by distance, with the curvature and the grade along it.

The line comes from a CSV file (``x_m,y_m`` with an optional ``z_m``, or a
GPS log's ``lat_deg,lon_deg,alt_m``, projected onto a local plane about its
mean latitude) or from segments (straights and arcs, each with its climb).
A periodic smoothing spline (scipy's ``splprep``, ``per=1``) is fitted through
the points; ``cycle.track.smoothing_m`` is the RMS distance it may move the
line from them, so a GPS log's noise does not become curvature. The line is
then resampled at ``cycle.track.resample_step_m`` along its length, the
curvature taken from the spline's derivatives and the grade from its
elevation.

A bad track is refused before any run, naming the file and the line (or the
segment): too few points, not closed, crossing itself, or curving tighter
than a vehicle turns (``cycle.track.turn_radius_min_m``).
"""

from __future__ import annotations

import csv
import dataclasses
import hashlib
import math
import os
from dataclasses import dataclass

import numpy as np

from .config import TrackConfig
from .cycle import _read_csv_columns
from .io import data_path
from .jit import kernel
from .schema import ConfigError

# A periodic cubic spline needs more points than its order.
POINTS_MIN = 4
# The mean Earth radius (IUGG), for the local projection of a GPS log.
EARTH_RADIUS_M = 6_371_008.8
# The spline is evaluated this many times finer than the resampling step to measure its length.
_LENGTH_OVERSAMPLING = 8
# The lap is wrapped round by this many smoothing wavelengths (the filter's reach), and at least these points.
_PAD_WAVELENGTHS = 6.0
_PAD_POINTS_MIN = 16
# Segments are laid out as points this many to a resampling step.
_SEGMENT_POINTS_PER_STEP = 2

_XY = {"x": "x_m", "y": "y_m"}
_GPS = {"lat": "lat_deg", "lon": "lon_deg", "alt": "alt_m"}


@dataclass(frozen=True)
class Track:
    """A closed course resampled by distance; index 0 is the start line and the last point closes the lap on it."""

    name: str
    distance_m: np.ndarray  # along the road, from the start line: 0 .. length_m
    x_m: np.ndarray
    y_m: np.ndarray
    z_m: np.ndarray
    curvature_per_m: np.ndarray  # signed, left positive: 1 / turn radius, per distance along the road
    grade_rad: np.ndarray

    @property
    def length_m(self) -> float:
        return float(self.distance_m[-1])

    @property
    def climb_m(self) -> float:
        """Height climbed over a lap (the sum of the rises)."""
        return float(np.clip(np.diff(self.z_m), 0.0, None).sum())


@dataclass(frozen=True)
class _Points:
    """The course as given, and what names each point in a message."""

    where: str  # "cycle.track.path='a.csv'"
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    labels: list[str]  # "line 7" / "segment 3"


def _header(path: str, where: str) -> list[str]:
    with open(path, encoding="utf-8-sig", errors="replace") as fh:
        for line in fh:
            if line.strip() and not line.lstrip().startswith("#"):
                return [h.strip() for h in next(csv.reader([line]))]
    raise ConfigError(f"{where}: empty (no header, no data); expected a header x_m,y_m[,z_m] or lat_deg,lon_deg,alt_m")


def _from_csv(t: TrackConfig) -> _Points:
    where = f"cycle.track.path={t.path!r}"
    path = data_path(t.path)
    if not os.path.exists(path):
        raise ConfigError(f"{where}: no such file")
    header = _header(path, where)
    if "lat_deg" in header or "lon_deg" in header:
        cols, lines = _read_csv_columns(path, _GPS, where)
        lat0 = math.radians(float(np.mean(cols["lat"])))
        lon0 = float(np.mean(cols["lon"]))
        x = EARTH_RADIUS_M * math.cos(lat0) * np.radians(cols["lon"] - lon0)
        y = EARTH_RADIUS_M * np.radians(cols["lat"] - float(np.mean(cols["lat"])))
        z = cols["alt"]
    else:
        wanted = dict(_XY, **({"z": "z_m"} if "z_m" in header else {}))
        cols, lines = _read_csv_columns(path, wanted, where)
        x, y = cols["x"], cols["y"]
        z = cols.get("z", np.zeros_like(x))
    for name, values in (("x/lat", x), ("y/lon", y), ("z/alt", z)):
        bad = np.flatnonzero(~np.isfinite(values))
        if bad.size:
            raise ConfigError(f"{where}: line {lines[bad[0]]}: {name} is {values[bad[0]]}; expected a finite number")
    return _Points(where, x, y, z, [f"line {n}" for n in lines])


def _from_segments(t: TrackConfig) -> _Points:
    """Points along straights and arcs, two to a resampling step, from the start line heading east."""
    where = "cycle.track.segments"
    if not t.segments:
        raise ConfigError(f"{where}=[]: expected the course's segments for cycle.track.layout=segments")
    x, y, z, labels = [0.0], [0.0], [0.0], ["segment 1"]
    heading = 0.0
    for k, seg in enumerate(t.segments):
        key = f"{where}.{k}"
        if not hasattr(seg, "get") or set(seg) - {"length_m", "turn_deg", "climb_m"} or "length_m" not in seg:
            raise ConfigError(f"{key}={seg!r}: expected {{length_m, turn_deg, climb_m}} (turn_deg, climb_m optional)")
        length = float(seg["length_m"])
        turn = math.radians(float(seg.get("turn_deg", 0.0)))
        climb = float(seg.get("climb_m", 0.0))
        if not (math.isfinite(length) and length > 0):
            raise ConfigError(f"{key}.length_m={length}: expected a length > 0")
        if not (math.isfinite(turn) and math.isfinite(climb) and abs(climb) < length):
            raise ConfigError(f"{key}: turn_deg and climb_m must be finite and |climb_m| below length_m={length}")
        x0, y0, z0 = x[-1], y[-1], z[-1]
        n = max(1, math.ceil(length * _SEGMENT_POINTS_PER_STEP / t.resample_step_m))
        u = np.arange(1, n + 1) / n
        if turn == 0.0:
            px = x0 + length * u * math.cos(heading)
            py = y0 + length * u * math.sin(heading)
        else:
            radius = length / turn  # signed: left positive
            h = heading + turn * u
            px = x0 + radius * (np.sin(h) - math.sin(heading))
            py = y0 - radius * (np.cos(h) - math.cos(heading))
        x.extend(px)
        y.extend(py)
        z.extend(z0 + climb * u)
        labels.extend([f"segment {k + 1}"] * n)
        heading += turn
    return _Points(where, np.array(x), np.array(y), np.array(z), labels)


def _check_points(p: _Points, t: TrackConfig) -> _Points:
    """Enough points, none repeated, closed; returns the points without the closing one (the spline closes it)."""
    n = p.x.size
    if n < POINTS_MIN:
        raise ConfigError(f"{p.where}: {n} point(s); expected at least {POINTS_MIN} along a closed course")
    step = np.hypot(np.diff(p.x), np.diff(p.y))
    same = np.flatnonzero(step == 0.0)
    if same.size:
        i = int(same[0])
        raise ConfigError(
            f"{p.where}: {p.labels[i + 1]} repeats the point of {p.labels[i]} ({p.x[i]:g}, {p.y[i]:g}); "
            "expected each point to move along the course"
        )
    gap = math.hypot(p.x[-1] - p.x[0], p.y[-1] - p.y[0])
    if gap > t.closure_tolerance_m:
        raise ConfigError(
            f"{p.where}: not closed: its last point ({p.labels[-1]}) is {gap:.1f} m from its first "
            f"({p.labels[0]}); expected a closed course, ending within cycle.track.closure_tolerance_m="
            f"{t.closure_tolerance_m:g} m of its start"
        )
    if gap < 0.5 * float(np.median(step)):  # the closing point repeats the first
        p = _Points(p.where, p.x[:-1], p.y[:-1], p.z[:-1], p.labels[:-1])
        if p.x.size < POINTS_MIN:
            raise ConfigError(f"{p.where}: {p.x.size} distinct point(s); expected at least {POINTS_MIN}")
    _check_crossing(p)
    return p


@kernel
def _side(px, py, qx, qy, rx, ry):
    return (qx - px) * (ry - py) - (qy - py) * (rx - px)


@kernel
def _first_crossing(x, y):
    """The first pair of edges (i, j) of the closed polygon that cross, neighbours apart; (-1, -1) if none."""
    n = x.size
    for i in range(n):
        i1 = (i + 1) % n
        x_lo, x_hi = min(x[i], x[i1]), max(x[i], x[i1])
        y_lo, y_hi = min(y[i], y[i1]), max(y[i], y[i1])
        for j in range(i + 2, n):
            j1 = (j + 1) % n
            if j1 == i:  # the closing edge and the first share a point
                continue
            if max(x[j], x[j1]) < x_lo or min(x[j], x[j1]) > x_hi or max(y[j], y[j1]) < y_lo or min(y[j], y[j1]) > y_hi:
                continue
            d1 = _side(x[i], y[i], x[i1], y[i1], x[j], y[j])
            d2 = _side(x[i], y[i], x[i1], y[i1], x[j1], y[j1])
            d3 = _side(x[j], y[j], x[j1], y[j1], x[i], y[i])
            d4 = _side(x[j], y[j], x[j1], y[j1], x[i1], y[i1])
            if d1 * d2 < 0.0 and d3 * d4 < 0.0:
                return i, j
    return -1, -1


def _check_crossing(p: _Points) -> None:
    """No two edges of the closed polygon cross, other than neighbours at their shared point."""
    a, b = _first_crossing(p.x, p.y)
    if a >= 0:
        n = p.x.size
        raise ConfigError(
            f"{p.where}: the course crosses itself: the edge from {p.labels[a]} to {p.labels[(a + 1) % n]} "
            f"crosses the edge from {p.labels[b]} to {p.labels[(b + 1) % n]}; expected a closed line "
            "that does not cross itself"
        )


def _spline(p: _Points, t: TrackConfig):
    """A smoothing spline of each coordinate against the chord length, periodic by wrapping the lap round.

    scipy's make_smoothing_spline minimises sum (y_i - f(u_i))^2 + lam int f''^2 du: on points a chord h
    apart it passes a wave of length l with the gain 1 / (1 + lam h (2 pi / l)^4), so
    lam = (smoothing_m / 2 pi)^4 / h halves a wave of smoothing_m and keeps the longer ones. The lap is
    fitted with its end before its start and its start after its end, as far as the filter reaches, so the
    line closes smoothly.
    """
    from scipy.interpolate import CubicSpline, make_smoothing_spline

    chord = np.hypot(np.diff(p.x, append=p.x[0]), np.diff(p.y, append=p.y[0]))
    u = np.concatenate([[0.0], np.cumsum(chord)[:-1]])
    lap = float(chord.sum())
    # wrapped by what the filter reaches (a few of its wavelengths), not a whole lap each way
    pad = min(u.size, max(_PAD_POINTS_MIN, int(np.searchsorted(u, _PAD_WAVELENGTHS * t.smoothing_m)) + 1))
    ext = np.concatenate([u[-pad:] - lap, u, u[:pad] + lap])
    lam = (t.smoothing_m / (2.0 * math.pi)) ** 4 / float(np.mean(chord))
    fits = []
    for v in (p.x, p.y, p.z):
        y = np.concatenate([v[-pad:], v, v[:pad]])
        fits.append(make_smoothing_spline(ext, y, lam=lam) if lam > 0 else CubicSpline(ext, y))
    return fits, lap


# The courses loaded in this process, by their config and their file's state: a batch runs one course for
# many vehicles, and its smoothing spline is most of a track run's set-up (0.5 s of CPU for the Baja course).
_LOADED: dict[tuple, Track] = {}
_LOADED_MAX = 8


def load(t: TrackConfig) -> Track:
    """The course of cycle.track, checked, smoothed and resampled by distance (its arrays read-only: the
    same course is handed to every run of this process that drives it, while its config and file stay
    as they were)."""
    key = (repr(t), _file_state(t))
    course = _LOADED.get(key)
    if course is None:
        course = _load(t)
        for f in dataclasses.fields(course):
            if isinstance(values := getattr(course, f.name), np.ndarray):
                values.flags.writeable = False
        if len(_LOADED) >= _LOADED_MAX:
            _LOADED.pop(next(iter(_LOADED)))
        _LOADED[key] = course
    return course


def _file_state(t: TrackConfig) -> tuple | None:
    """What says a layout file changed: its path and the digest of its bytes (None: no file to read). Its
    bytes, not its modification time: a file written twice within the clock's tick keeps its time."""
    if t.layout != "csv" or t.path is None:
        return None
    path = data_path(t.path)
    try:
        with open(path, "rb") as fh:
            return (path, hashlib.sha256(fh.read()).hexdigest())
    except OSError:
        return (path,)  # missing or unreadable: _load says so


def _load(t: TrackConfig) -> Track:
    raw = _from_csv(t) if t.layout == "csv" else _from_segments(t)
    p = _check_points(raw, t)
    fits, u_end = _spline(p, t)
    d1 = [f.derivative(1) for f in fits]
    d2 = [f.derivative(2) for f in fits]
    # the length along the road, on a grid finer than the resampling step
    fine = np.linspace(0.0, u_end, max(2, math.ceil(u_end / t.resample_step_m)) * _LENGTH_OVERSAMPLING + 1)
    dx, dy, dz = (f(fine) for f in d1)
    speed = np.sqrt(dx * dx + dy * dy + dz * dz)
    s_fine = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(fine))])
    length = float(s_fine[-1])
    n = max(POINTS_MIN, round(length / t.resample_step_m))
    s = np.linspace(0.0, length, n + 1)
    u = np.interp(s, s_fine, fine)
    x, y, z = (np.asarray(f(u)) for f in fits)
    dx, dy, dz = (np.asarray(f(u)) for f in d1)
    ddx, ddy, _ = (np.asarray(f(u)) for f in d2)
    horizontal = np.hypot(dx, dy)
    grade = np.arctan2(dz, horizontal)
    # the plan curvature per horizontal length, times cos^2(grade): the lateral acceleration is
    # (v cos grade)^2 kappa_plan, with v the speed along the road
    curvature = (dx * ddy - dy * ddx) / horizontal**3 * np.cos(grade) ** 2
    x[-1], y[-1], z[-1], curvature[-1], grade[-1] = x[0], y[0], z[0], curvature[0], grade[0]
    _check_turns(raw, x, y, curvature, t)
    steep = np.flatnonzero(np.abs(grade) >= math.radians(45))
    if steep.size:
        k = int(steep[0])
        raise ConfigError(
            f"{raw.where}: a grade of {math.degrees(grade[k]):.1f} deg near {_nearest(raw, x[k], y[k])} "
            f"({s[k]:.0f} m from the start); expected grades within +-45 deg"
        )
    return Track(t.name, s, x, y, z, curvature, grade)


def _nearest(p: _Points, x: float, y: float) -> str:
    return p.labels[int(np.argmin(np.hypot(p.x - x, p.y - y)))]


def _check_turns(p: _Points, x, y, curvature, t: TrackConfig) -> None:
    k = int(np.argmax(np.abs(curvature)))
    if abs(curvature[k]) * t.turn_radius_min_m > 1.0:
        raise ConfigError(
            f"{p.where}: a turn of radius {1.0 / abs(curvature[k]):.2f} m near {_nearest(p, x[k], y[k])}, "
            f"tighter than a vehicle turns; expected radii of at least cycle.track.turn_radius_min_m="
            f"{t.turn_radius_min_m:g} m (or more cycle.track.smoothing_m for a noisy line)"
        )
