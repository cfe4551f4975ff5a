# A Bitrode cycler's module export (batterysim/equiv-circ-model's Leaf modules): 17 lines of test
# metadata, then a header row; a voltage per series group and a temperature per module.
name: bitrode_module
description: Bitrode module CSV, 17 metadata lines, header row, Cell Voltage A1..A6, Temperature A1..A3
delimiter: ","
skip_lines: 17
header: required
current_sign: discharge_negative
columns:
  time: {name: Total Time, unit: s}
  step: {name: Step}
  current: {name: Current, unit: A}
  voltage: {name: Voltage, unit: V}
  mode: {name: Mode}
group_voltages:
  - {name: Cell Voltage A1, unit: V}
  - {name: Cell Voltage A2, unit: V}
  - {name: Cell Voltage A3, unit: V}
  - {name: Cell Voltage A4, unit: V}
  - {name: Cell Voltage A5, unit: V}
  - {name: Cell Voltage A6, unit: V}
temperatures:
  - {name: Temperature A1, unit: degC}
  - {name: Temperature A2, unit: degC}
  - {name: Temperature A3, unit: degC}
modes: {CHRG: charge, DCHG: discharge, REST: rest}
sign_tolerance_a: 0.5
# The 2C and 2.75C exports end with a line "Total Number of Data Lines in the Database: 0000002209"
# (the 0.3C and 1C ones with their last data row).
footer_prefix: "Total Number of Data Lines"
