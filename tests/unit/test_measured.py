"""Readers of measured tests (model/measured.py): the shipped formats on their files, and each fault named."""

import gzip
import os

import numpy as np
import pytest

from model import measured
from tests.helpers import ROOT

DATA = os.path.join(ROOT, "conf", "measured", "data", "nissan_leaf")
FORMATS = os.path.join(ROOT, "conf", "measured", "format")


def fmt(name):
    return measured.load_format(os.path.join(FORMATS, f"{name}.yaml"))


CELL_HEADER = (
    "Exclude,Time(s),Cycle,Loop,Loop,Loop,Step,StepTime(s),Current(A),Voltage(V),Power(W),Capacity(Ah),"
    "Energy(Wh),Mode,Data,\n"
)


def cell_row(t, step, current, voltage, mode):
    return f"No,{t},1,1,1,1,{step},{t},{current},{voltage},0,0,0,{mode}, ,\n"


def write(tmp_path, text, name="t.csv"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_a_cell_file_without_a_header_reads_the_same_as_with_one(tmp_path):
    rows = cell_row(1.0, 1, 0.0, 3.9, "REST") + cell_row(2.0, 2, -10.0, 3.8, "DCHG")
    bare = measured.read(write(tmp_path, rows, "a.csv"), fmt("bitrode_cell"))
    headed = measured.read(write(tmp_path, CELL_HEADER + rows, "b.csv"), fmt("bitrode_cell"))
    assert np.array_equal(bare.voltage_v, headed.voltage_v) and np.array_equal(bare.time_s, headed.time_s)
    assert headed.lines.tolist() == [2, 3]


def test_discharge_current_is_positive_inside_the_model():
    test = measured.read(os.path.join(DATA, "1C-Discharge-Bitrode-data.csv.gz"), fmt("bitrode_cell"))
    assert test.current_a[test.mode == 1].min() > 30.0  # the file logs -30.6 A


def test_the_thermocouple_clock_is_three_seconds_a_row_in_kelvin():
    test = measured.read(os.path.join(DATA, "Temperature-1C-discharge.lvm.gz"), fmt("labview_thermocouples"))
    assert test.time_s[1] - test.time_s[0] == 3.0 and test.temperature_k.shape[1] == 3
    assert 295.0 < test.ambient_k.mean() < 300.0


def test_the_module_file_gives_six_group_voltages_after_its_17_metadata_lines():
    test = measured.read(os.path.join(DATA, "module123-irdischarge-65ah-1_0c.csv.gz"), fmt("bitrode_module"))
    assert test.group_voltage_v.shape[1] == 6 and test.lines[0] == 19
    assert test.group_voltage_v[0, 0] == pytest.approx(4.114)


def test_a_gzipped_file_reads_as_its_text(tmp_path):
    rows = cell_row(1.0, 1, 0.0, 3.9, "REST")
    path = tmp_path / "t.csv.gz"
    with gzip.open(path, "wt") as fh:
        fh.write(rows)
    assert measured.read(str(path), fmt("bitrode_cell")).voltage_v[0] == 3.9


def test_a_missing_column_is_named_with_file_and_line(tmp_path):
    path = write(tmp_path, CELL_HEADER.replace("Voltage(V)", "Volts") + cell_row(1.0, 1, 0.0, 3.9, "REST"))
    with pytest.raises(measured.MeasuredDataError, match=r"t\.csv: line 1: no column 'Voltage\(V\)' \(voltage\)"):
        measured.read(path, fmt("bitrode_cell"))


def test_text_in_a_number_is_named_with_line_and_column(tmp_path):
    path = write(tmp_path, cell_row(1.0, 1, 0.0, 3.9, "REST") + cell_row(2.0, 1, 0.0, "3.9x", "REST"))
    with pytest.raises(measured.MeasuredDataError, match=r"line 2: column 10 'Voltage\(V\)' \(voltage\): '3.9x'"):
        measured.read(path, fmt("bitrode_cell"))


def test_time_going_back_is_named_with_its_line(tmp_path):
    path = write(tmp_path, cell_row(5.0, 1, 0.0, 3.9, "REST") + cell_row(4.0, 1, 0.0, 3.9, "REST"))
    with pytest.raises(measured.MeasuredDataError, match=r"line 2: column 'Time\(s\)' \(time\): 4 s after 5 s"):
        measured.read(path, fmt("bitrode_cell"))


def test_a_current_against_its_steps_mode_is_named(tmp_path):
    path = write(tmp_path, cell_row(1.0, 1, 0.0, 3.9, "REST") + cell_row(2.0, 2, 10.0, 3.8, "DCHG"))
    with pytest.raises(measured.MeasuredDataError, match=r"line 2: column 'Current\(A\)' \(current\): 10 A .*DCHG"):
        measured.read(path, fmt("bitrode_cell"))


def test_a_short_row_names_the_column_it_lacks(tmp_path):
    path = write(tmp_path, cell_row(1.0, 1, 0.0, 3.9, "REST") + "No,2.0,1,1,1,1,1,2.0,0.0\n")
    with pytest.raises(measured.MeasuredDataError, match=r"line 2: column 10 'Voltage\(V\)' \(voltage\) missing"):
        measured.read(path, fmt("bitrode_cell"))


def test_a_module_exports_closing_line_is_not_read_as_data():
    test = measured.read(os.path.join(DATA, "module123-irdischarge-65ah-2_0c.csv.gz"), fmt("bitrode_module"))
    assert test.lines[-1] == 2227 and test.group_voltage_v[-1, 0] == pytest.approx(3.0)


def test_a_closing_line_in_a_format_without_it_is_text_in_a_number(tmp_path):
    path = write(tmp_path, cell_row(1.0, 1, 0.0, 3.9, "REST") + "Total Number of Data Lines in the Database: 1\n")
    with pytest.raises(measured.MeasuredDataError, match=r"line 2: column 2 'Time\(s\)' \(time\)"):
        measured.read(path, fmt("bitrode_cell"))
