"""Measured tests: a cycler's or logger's export read through a format file of conf/measured/format/.

A format file maps the roles the model needs (time, current, voltage, step,
mode; per-group voltages, temperatures) to the export's columns, with their
units, the current's sign convention and the time base, so that a team's own
export needs one YAML file and no code. A file is gzip-compressed if its name
ends in ``.gz``.

What the files of conf/measured/data/nissan_leaf/ showed (so what the shipped
formats say):

- Bitrode cell CSVs (``bitrode_cell``): 15 fields, the time in column 1, the
  step number in 6, current in 8, voltage in 9, the mode (CHRG, DCHG, REST) in
  13. The 25 and 40 degC HPPC files and the cycling file start with a header
  row (``Exclude,Time(s),...``), as do the 2C and 3C files; the 10 degC HPPC file and the 1C file do not,
  so the header is optional and the columns are found by position. Discharge
  current is negative. The Ah column restarts at zero with every step (it is
  not read: charge is integrated from the current). Sampling varies within a
  step: 0.1 s in the 10 s regen pulse, 0.5 s in the 30 s pulse, 1 s to 60 s
  in a constant-current step, 60 s in a long rest.
- LabVIEW thermocouple file (``labview_thermocouples``): no header and no time
  column, a leading tab, then four channels in degC: near the tabs, the
  middle, the bottom, ambient. Its clock: the cell's four temperature peaks
  come 4575 samples apart on average, and the 1C discharges they follow end
  13730 s apart in the cycler file, so one sample is 3.00 s; with t = 0 at
  the cycler file's t = 0 each peak falls 40 s after its discharge ends (the
  lag of the cell's heat to its surface), and the file's 22043 samples (66129
  s) span the cycler file's 66041 s. The 2C file's five peaks fall 3951 rows
  apart, its discharges end 11850 s apart: 3.00 s again. The 3C file holds
  only the test's first hour (1316 rows), one peak, 72 s after the first
  discharge ends on that clock.
- Bitrode module CSVs (``bitrode_module``): 17 lines of test metadata, then a
  header row naming the columns (``Total Time``, ``Current``, ``Voltage``,
  ``Cell Voltage A1`` to ``A6``, ``Temperature A1`` to ``A3``, ``Mode``).
  Discharge current is negative. The pack channel reads 63 mV below the sum
  of the six group channels at rest and a further 3 mOhm x I under load:
  that channel carries an offset and the string's interconnects, so a pack
  voltage compares with the model only through them (pipelines/measurement/groups.py
  fits both from the 0.3C test). The 2C and 2.75C exports close with a line
  ``Total Number of Data Lines in the Database: ...`` (``footer_prefix``).

Errors name the file, the line (1-based, as an editor shows it) and the
column: a missing column, text where a number belongs, time going back, and a
current whose sign is opposite to what its step's mode says.
"""

from __future__ import annotations

import csv
import gzip
import io
import os
from dataclasses import dataclass

import numpy as np

from .schema import ConfigError, load_yaml, required, schema_field

# What a unit of the format file multiplies the column by (and adds) to give SI.
UNITS = {
    "s": (1.0, 0.0),
    "min": (60.0, 0.0),
    "h": (3600.0, 0.0),
    "A": (1.0, 0.0),
    "mA": (1e-3, 0.0),
    "V": (1.0, 0.0),
    "mV": (1e-3, 0.0),
    "K": (1.0, 0.0),
    "degC": (1.0, 273.15),
    "-": (1.0, 0.0),
}
MODE_SIGNS = {"charge": -1, "discharge": 1, "rest": 0}  # the model's sign: discharge positive


@dataclass
class ColumnSpec:
    """One column of the export: by its header name, or by position where a file has no header row."""

    name: str | None = schema_field(None, "the header's name of the column (files with a header row)")
    index: int | None = schema_field(None, "its 0-based position (files without a header row)", ge=0)
    unit: str = schema_field("-", "its unit", choices=tuple(UNITS))


@dataclass
class TimeBase:
    """Where time comes from: a column, or (files without one) a fixed sample period."""

    sample_period_s: float | None = schema_field(None, "seconds between rows, for a file without a time column", gt=0)
    start_s: float = schema_field(0.0, "the time of the first row, on the clock of the test it goes with")


@dataclass
class MeasuredFormat:
    name: str = required("label of the format")
    description: str = required("what exports this format reads")
    delimiter: str = required("the field separator")
    skip_lines: int = required("lines of metadata before the header row (or the data)", ge=0)
    header: str = required(
        "required | optional | none: whether a header row names the columns", choices=("required", "optional", "none")
    )
    current_sign: str = required(
        "discharge_negative | discharge_positive: the export's sign of current",
        choices=("discharge_negative", "discharge_positive"),
    )
    columns: dict[str, ColumnSpec] = required(
        "role -> column: time, current, voltage, step, mode (cycler files); any names (temperature files)"
    )
    group_voltages: list[ColumnSpec] = schema_field([], "per series group voltage, in order (module files)")
    temperatures: list[ColumnSpec] = schema_field([], "cell or module temperatures, averaged where compared")
    ambient: ColumnSpec | None = schema_field(None, "the ambient (chamber) temperature")
    time: TimeBase = schema_field(TimeBase, "the time base when no time column is mapped")
    modes: dict[str, str] = schema_field({}, "the mode column's values -> charge | discharge | rest")
    sign_tolerance_a: float = schema_field(
        0.5, "a current this far past zero against its mode's sign is an error", ge=0
    )
    footer_prefix: str | None = schema_field(
        None, "a last line that starts with this is the export's closing note, not data (dropped)"
    )


@dataclass(frozen=True)
class MeasuredTest:
    """A test as read: SI units, current positive in discharge (the model's convention)."""

    path: str
    time_s: np.ndarray
    current_a: np.ndarray | None
    voltage_v: np.ndarray | None
    step: np.ndarray | None
    mode: np.ndarray | None  # +1 discharge, -1 charge, 0 rest (MODE_SIGNS)
    group_voltage_v: np.ndarray | None  # (N, G)
    temperature_k: np.ndarray | None  # (N, M)
    ambient_k: np.ndarray | None
    lines: np.ndarray  # (N,) the 1-based line of the file each row came from


class MeasuredDataError(ConfigError):
    """A measured file that cannot be read as its format says; the message names file, line and column."""


def load_format(path: str) -> MeasuredFormat:
    return load_yaml(path, MeasuredFormat)


def _open_text(path: str) -> str:
    if path.endswith(".gz"):
        with gzip.open(path, "rt", newline="") as fh:
            return fh.read()
    with open(path, newline="") as fh:
        return fh.read()


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def read(path: str, fmt: MeasuredFormat) -> MeasuredTest:
    """The file at path, read as fmt says; MeasuredDataError names the file, line and column of a fault."""
    shown = os.path.relpath(path) if not os.path.relpath(path).startswith("..") else path
    if not os.path.isfile(path):
        raise MeasuredDataError(f"{shown}: no such file (format {fmt.name})")
    text = _open_text(path)
    rows = list(csv.reader(io.StringIO(text), delimiter=fmt.delimiter))
    first = fmt.skip_lines  # 0-based line index of the header or first data row
    while first < len(rows) and not any(f.strip() for f in rows[first]):
        first += 1
    if first >= len(rows):
        raise MeasuredDataError(f"{shown}: no data after line {fmt.skip_lines}")
    header = None
    time_spec = fmt.columns.get("time")
    probe = rows[first]
    # optional: a first row whose time field is not a number is the header
    probe_at = time_spec.index if time_spec is not None and time_spec.index is not None else 0
    has_header = fmt.header == "required" or (
        fmt.header == "optional" and not (probe_at < len(probe) and _is_number(probe[probe_at]))
    )
    if has_header:
        header = [h.strip() for h in probe]
        first += 1
    data = rows[first:]
    while data and not any(f.strip() for f in data[-1]):
        data.pop()
    if fmt.footer_prefix and data and data[-1] and data[-1][0].startswith(fmt.footer_prefix):
        data.pop()
    lines = np.arange(first + 1, first + 1 + len(data))

    def where(spec: ColumnSpec, role: str) -> int:
        if header is not None and spec.name is not None:
            if spec.name not in header:
                raise MeasuredDataError(
                    f"{shown}: line {first}: no column '{spec.name}' ({role}); the header has {header}"
                )
            return header.index(spec.name)
        if spec.index is None:
            raise MeasuredDataError(
                f"{shown}: line {first + 1}: column '{spec.name}' ({role}) is found by its header name, "
                f"and this file has no header row; give its index in format {fmt.name}"
            )
        return spec.index

    def column(spec: ColumnSpec, role: str, numeric: bool = True) -> np.ndarray:
        k = where(spec, role)
        label = f"column {k + 1}" + (f" '{spec.name}'" if spec.name else "") + f" ({role})"
        out = []
        for n, row in enumerate(data):
            if k >= len(row):
                raise MeasuredDataError(f"{shown}: line {lines[n]}: {label} missing: the row has {len(row)} fields")
            out.append(row[k].strip())
        if not numeric:
            return np.asarray(out)
        values = np.empty(len(out))
        for n, v in enumerate(out):
            try:
                values[n] = float(v)
            except ValueError:
                raise MeasuredDataError(
                    f"{shown}: line {lines[n]}: {label}: '{v}' is not a number (unit {spec.unit})"
                ) from None
        scale, offset = UNITS[spec.unit]
        return values * scale + offset

    cols = fmt.columns
    if time_spec is not None:
        t = column(time_spec, "time")
        back = np.flatnonzero(np.diff(t) < 0)
        if back.size:
            n = back[0] + 1
            raise MeasuredDataError(
                f"{shown}: line {lines[n]}: column '{time_spec.name or time_spec.index + 1}' (time): "
                f"{t[n]:g} s after {t[n - 1]:g} s on line {lines[n - 1]}; expected time that never goes back"
            )
    elif fmt.time.sample_period_s is not None:
        t = fmt.time.start_s + fmt.time.sample_period_s * np.arange(len(data))
    else:
        raise MeasuredDataError(f"format {fmt.name}: no time column and no time.sample_period_s")
    sign = -1.0 if fmt.current_sign == "discharge_negative" else 1.0
    current = sign * column(cols["current"], "current") if "current" in cols else None
    voltage = column(cols["voltage"], "voltage") if "voltage" in cols else None
    step = column(cols["step"], "step") if "step" in cols else None
    mode = None
    if "mode" in cols:
        names = column(cols["mode"], "mode", numeric=False)
        unknown = sorted(set(names) - set(fmt.modes))
        if unknown:
            n = int(np.flatnonzero(names == unknown[0])[0])
            raise MeasuredDataError(
                f"{shown}: line {lines[n]}: mode '{unknown[0]}'; expected one of {sorted(fmt.modes)} "
                f"(format {fmt.name})"
            )
        mode = np.array([MODE_SIGNS[fmt.modes[m]] for m in names])
        if current is not None:
            tol = fmt.sign_tolerance_a
            against = ((mode == 1) & (current < -tol)) | ((mode == -1) & (current > tol))
            if against.any():
                n = int(np.flatnonzero(against)[0])
                spec = cols["current"]
                raise MeasuredDataError(
                    f"{shown}: line {lines[n]}: column '{spec.name or spec.index + 1}' (current): "
                    f"{sign * current[n]:g} A in a step of mode '{names[n]}' "
                    f"({fmt.modes[names[n]]}); expected the other sign ({fmt.current_sign})"
                )
    groups = (
        np.column_stack([column(s, f"group {k + 1} voltage") for k, s in enumerate(fmt.group_voltages)])
        if fmt.group_voltages
        else None
    )
    temps = (
        np.column_stack([column(s, f"temperature {k + 1}") for k, s in enumerate(fmt.temperatures)])
        if fmt.temperatures
        else None
    )
    ambient = column(fmt.ambient, "ambient") if fmt.ambient is not None else None
    return MeasuredTest(path, t, current, voltage, step, mode, groups, temps, ambient, lines)


def read_file(path: str, format_path: str) -> MeasuredTest:
    return read(path, load_format(format_path))
