"""Configuration schema, registration with Hydra, and validation.

The YAML files under ``conf/`` hold the values; the dataclasses here hold
the *shape*: every key, its type, and the range it must lie in.  Hydra
(OmegaConf) enforces types while composing; :func:`validate` enforces the
ranges and cross-field rules before any simulation starts, and names the key,
the value and what was expected when something is off.

Ranges live in field metadata so that one generic walker (model/schema.py,
shared with every other YAML of conf/) checks them all; adding a key to a
schema is the only step needed to have it validated.

One source for each value: a key that a file of conf/ sets is ``required``
(MISSING) here, so a deleted line is an error naming the key and its file
(:func:`compose`); a key keeps a default only if no file sets it and leaving
it out has a meaning (``cycle.columns``, ``time_offset_s``, ``mat_variable``,
``speed_unit``, ``grade_unit``).

A group whose options need different keys has a schema per option
(:data:`OPTIONS`): the motor's loss model, ``schema_constant`` (an
efficiency), ``schema_rated_point`` (a ``rated`` block) or ``schema_map``
(a ``map`` block naming a loss table), each registered in
Hydra's ConfigStore as ``motor/schema_<option>`` and named first in the
defaults of its files.

The cycle's source is such an option too: ``cycle/schema_breakpoints``
(``breakpoints``), ``schema_csv`` (``path``, ``columns``, units, offset),
``schema_mat`` (``path``, ``mat_variable``, units, offset) or ``schema_track``
(a course, ``track``, with the laps and the shares of grip and motor its
speed profile plans with; model/lap_profile.py), so a key of
another source is refused as unknown, with a did-you-mean. A drive of your
own is a file option, ``cycle=csv_file cycle.path=my.csv`` (or ``mat_file``;
their ``path: ???`` makes a missing path an error naming the key), not a
source switched by overriding keys on another cycle.

So is the SOC estimator, a group nested in the battery's:
``battery/estimator/schema_none`` (no estimation, the paper's runs) or
``schema_ekf`` (the EKF's initial state and noise covariances), beside the
sensors it reads, ``battery/sensors`` (one schema: noise, offset, gain,
quantisation, sampling; model/sensors.py).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from .schema import OPTION_SCHEMAS, required, schema_field


@dataclass
class VehicleConfig:
    name: str = required("label of this vehicle parameter set")
    mass_kg: float = required(
        "total vehicle mass incl. driver (Table 3), with a pack of mass_includes_cells cells",
        gt=0,
        le=5000,
        why="with driver; Baja and FS cars weigh 150 to 400 kg, 5 t is a light truck",
    )
    mass_includes_cells: int = required(
        "the cells of the pack mass_kg includes: a pack of other cell count adds (or sheds) each cell's share "
        "of the pack mass, battery.cell.mass_kg / battery.cell_to_pack_mass_ratio",
        ge=0,
        le=100000,
        why="a cell count; a car's pack holds up to about 10,000",
    )
    tire_radius_m: float = required(
        "wheel rolling radius r_w (Table 3)",
        gt=0,
        le=1.0,
        why="Baja tyres roll at 0.25 to 0.3 m, a tractor's rear at 0.9 m",
    )
    drag_coefficient: float = required(
        "C_D, Eq. (3)", ge=0, le=2.0, why="cars 0.25 to 0.5, open off-road buggies up to 1.2, a flat plate 2"
    )
    frontal_area_m2: float = required("A_f, Eq. (3)", ge=0, le=10.0, why="a car about 2 m2, a bus 8 m2")
    air_density_kg_m3: float = required(
        "rho_a, Eq. (3)", ge=0, le=2.0, why="air is 0.7 (4 km altitude) to 1.5 kg/m3 (-40 C)"
    )
    wind_speed_mps: float = required(
        "head wind v_w, Eq. (3)", ge=-50.0, le=50.0, why="a storm blows 25 m/s, a hurricane's gusts 50"
    )
    gravity_m_s2: float = required("g", gt=0, le=30.0, why="9.78 to 9.83 on Earth; past 3 g it is a typo")
    wheelbase_m: float = required(
        "front to rear axle (load transfer, tyre=magic_formula)",
        ge=0.3,
        le=10.0,
        why="Baja cars 1.4 to 1.7 m, a bus 6 m; below 0.3 m the load transfer diverges",
    )
    cg_height_m: float = required(
        "centre of gravity above the ground (load transfer)",
        ge=0,
        le=3.0,
        why="Baja cars about 0.5 to 0.6 m; a CG above 3 m tips any road vehicle",
    )
    cg_to_front_axle_m: float = required(
        "centre of gravity behind the front axle: the static load split",
        gt=0,
        le=10.0,
        why="within the wheelbase (at most 10 m)",
    )
    driven_axle: str = required("which wheels the motor drives", choices=("rear", "front", "all"))
    wheel_inertia_kg_m2: float = required(
        "rotating inertia of one wheel and tyre",
        ge=0,
        le=50.0,
        why="a Baja wheel and tyre 0.5 to 1.5 kg m2, a truck's 20",
    )


@dataclass
class SurfaceConfig:
    """The road: what the tyres roll on (conf/surface/), with the source of its values."""

    name: str = required("label of the surface")
    description: str = required("what the surface is")
    source: str = required("where its values come from")
    rolling_resistance: float = required("mu_r of the tyres on this surface, Eq. (4)", ge=0, lt=1)
    b: float = required(
        "Magic Formula stiffness factor B",
        gt=0,
        le=50.0,
        why="Pacejka's B is 4 to 15 on the published road and off-road fits",
    )
    c: float = required(
        "Magic Formula shape factor C: above 1 for the force to peak",
        gt=1,
        lt=2.5,
        why="Pacejka's C is 1.3 to 1.9 for a longitudinal force",
    )
    d: float = required(
        "Magic Formula peak factor D: the peak friction coefficient",
        gt=0,
        le=2,
        why="peak friction is 0.1 on ice to 1.3 on dry asphalt; racing slicks reach 1.8",
    )
    e: float = required(
        "Magic Formula curvature factor E", le=1, ge=-10.0, why="Pacejka's E is -2 to 1 on the published fits"
    )


@dataclass
class TyreConfig:
    """How the driven tyres meet the surface: an option with a schema each (below)."""

    model: str = required(
        "rigid | magic_formula: which option's schema the file uses", choices=("rigid", "magic_formula")
    )


@dataclass
class RigidTyreConfig(TyreConfig):
    """tyre=rigid: the wheels roll without slip and without inertia; only the surface's rolling resistance acts."""

    model: str = required("rigid", choices=("rigid",))


@dataclass
class MagicFormulaTyreConfig(TyreConfig):
    """tyre=magic_formula: Pacejka's longitudinal force with the surface's B, C, D, E; slip and rotating inertia."""

    model: str = required("magic_formula", choices=("magic_formula",))
    slip_speed_min_mps: float = required(
        "the slip ratio is referred to at least this speed (no singularity at rest)",
        gt=0,
        le=5.0,
        why="a regularisation of 0.1 to 1 m/s; above 5 m/s it rewrites a launch's slip",
    )
    shaft_speed_step_max_rpm: float = required(
        "a loop step whose shaft speed moves by more than this is taken in wheel sub-steps that each move less",
        gt=0,
        le=1000.0,
        why="a resolution of the shaft speed: the default 5 rpm; 1000 rpm would not resolve a launch",
    )
    substeps_max: int = required(
        "the most wheel sub-steps one loop step is split into",
        ge=1,
        le=100000,
        why="each sub-step costs a tyre and drive update; 1e5 per step is hours per event",
    )
    near_peak_step_s: float = required(
        "a loop step whose slip ends past half the tyre's peak slip is taken in wheel sub-steps of at most this",
        gt=0,
        le=1.0,
        why="the default 5 ms; a sub-step of a second resolves no slip",
    )


@dataclass
class RatedPointConfig:
    efficiency: float = required("motor+drive efficiency at the rated point", gt=0, lt=1)
    speed_rpm: float = required(
        "speed at which the efficiency is given", gt=0, le=50000.0, why="traction motors run below 20,000 rpm"
    )
    torque_nm: float = required(
        "torque at which the efficiency is given", gt=0, le=5000.0, why="a light vehicle's motor gives 20 to 500 N m"
    )
    iron_loss_fraction: float = required("share of rated-point loss that is iron (k_i w^2)", ge=0, le=1)
    fixed_loss_fraction: float = required("share of rated-point loss that is fixed", ge=0, le=1)


@dataclass
class DrivelineConfig:
    """Between the motor's shaft and the driven wheels: the gear, its efficiency, the lag of the torque loop."""

    name: str = required("label of this driveline")
    gear_ratio: float = required(
        "G_r, Eq. (2) and (6)", gt=0, le=50.0, why="single reductions are 3 to 15, two stages up to 30"
    )
    gear_efficiency: float = required("eta_t, Eq. (2)", gt=0, le=1)
    torque_time_constant_s: float = required(
        "first-order lag of the torque loop", ge=0, le=1.0, why="a drive's torque loop settles in milliseconds"
    )


@dataclass
class MotorConfig:
    """What every motor has: its envelope. Its losses are an option with a schema each (below)."""

    name: str = required("label of this motor parameter set")
    torque_max_nm: float = required(
        "tau_max, Eq. (7)", gt=0, le=5000.0, why="a light vehicle's motor gives 20 to 500 N m"
    )
    power_max_w: float = required("P_max, Eq. (7)", gt=0, le=1000000.0, why="1 MW is past any light vehicle's motor")
    speed_max_rpm: float = required("motor speed limit", gt=0, le=50000.0, why="traction motors run below 20,000 rpm")
    speed_limit_band_rpm: float = required(
        "torque tapers to zero over this band below the limit",
        gt=0,
        le=10000.0,
        why="a limiter's taper of about 100 rpm",
    )
    regen_power_max_w: float = required(
        "largest mechanical power taken back in regeneration",
        ge=0,
        le=1000000.0,
        why="1 MW is past any light vehicle's motor",
    )
    rotor_inertia_kg_m2: float = required(
        "rotor (and gear) inertia; seen at the wheels times G_r^2",
        ge=0,
        le=1.0,
        why="a small PMSM 0.001 to 0.01 kg m2, a 100 kW car motor 0.05",
    )
    loss_model: str = required(
        "constant | rated_point | map: which option's schema the file uses", choices=("constant", "rated_point", "map")
    )


@dataclass
class ConstantLossMotorConfig(MotorConfig):
    """loss_model: constant, the paper's one efficiency in both directions (conf/motor/pmsm_8p4kw.yaml)."""

    loss_model: str = required(
        "constant (for rated_point or map, choose a motor file whose schema is "
        "schema_rated_point or schema_map, e.g. motor=pmsm_8p4kw_losses or motor=pmsm_8p4kw_map)",
        choices=("constant",),
    )
    efficiency: float = required("overall efficiency (Table 3)", gt=0, le=1)


@dataclass
class RatedPointMotorConfig(MotorConfig):
    """loss_model: rated_point, Simscape's loss split set at a rated point (conf/motor/pmsm_8p4kw_losses.yaml)."""

    loss_model: str = required(
        "rated_point (for constant or map, choose a motor file whose schema is schema_constant or schema_map, "
        "e.g. motor=pmsm_8p4kw or motor=pmsm_8p4kw_map)",
        choices=("rated_point",),
    )
    rated: RatedPointConfig = required("the rated point that sets the copper, iron and fixed losses")


@dataclass
class MotorMapConfig:
    """Where a loss map comes from: a CSV grid, read and checked by model/motor_map.py."""

    path: str = required(
        "CSV loss table P_loss(speed_rpm, |torque_nm|) in W, relative to the project root (format: model/motor_map.py)"
    )


@dataclass
class MapMotorConfig(MotorConfig):
    """loss_model: map, a tabulated loss P_loss(|tau|, |omega|), Simscape's tabulated losses (pmsm_8p4kw_map.yaml)."""

    loss_model: str = required(
        "map (for constant or rated_point, choose a motor file whose schema is schema_constant or "
        "schema_rated_point, e.g. motor=pmsm_8p4kw or motor=pmsm_8p4kw_losses)",
        choices=("map",),
    )
    map: MotorMapConfig = required("the loss table over the envelope, motoring and generating")


# Keys that another block owns now: a config, override or study that still names one is refused naming
# its key now (model/configure.py, refuse_moved), not left to fail as an unknown key.
MOVED: dict[str, str] = {
    "motor.gear_ratio": "driveline.gear_ratio",
    "motor.torque_time_constant_s": "driveline.torque_time_constant_s",
    "vehicle.transmission_efficiency": "driveline.gear_efficiency",
}


# A group with options: the discriminating key and the schema of each option. A file of
# conf/motor/ names its option's schema first in its defaults (Hydra's ConfigStore, register());
# a config given as plain data is typed by the key's value (to_config).
OPTIONS: dict[str, tuple] = {
    "motor": (
        "loss_model",
        {"constant": ConstantLossMotorConfig, "rated_point": RatedPointMotorConfig, "map": MapMotorConfig},
    ),
    "tyre": ("model", {"rigid": RigidTyreConfig, "magic_formula": MagicFormulaTyreConfig}),
}
OPTION_SCHEMAS[MotorConfig] = OPTIONS["motor"]  # so that the unknown-key walk judges a motor by its option
OPTION_SCHEMAS[TyreConfig] = OPTIONS["tyre"]


@dataclass
class DriverConfig:
    name: str = required("label of this driver")
    kp_n_per_mps: float = required(
        "proportional gain: wheel force per speed error",
        ge=0,
        le=1000000.0,
        why="the paper's 1080 N per m/s; 1e6 would demand 1 MN per m/s of error",
    )
    ki_n_per_m: float = required(
        "integral gain: wheel force per integrated speed error",
        ge=0,
        le=1000000.0,
        why="the paper's 1080 N per m; 1e6 would demand 1 MN per m of error",
    )
    kd_n_s2_per_m: float = required(
        "derivative gain on measured acceleration",
        ge=0,
        le=100000.0,
        why="acts as a mass: beyond 1e5 kg it outweighs any vehicle",
    )
    derivative_filter_s: float = required(
        "time constant of the derivative filter",
        gt=0,
        le=10.0,
        why="a filter slower than 10 s removes the derivative action",
    )
    regen_fraction: float = required("share of a braking demand offered to the motor", ge=0, le=1)
    brake_force_max_n: float = required(
        "friction brake capacity at the wheels", ge=0, le=100000.0, why="a 300 kg vehicle locks its wheels near 3 kN"
    )
    feedforward_gain: float = required(
        "share of the reference's own force (m dv_ref/dt + road load) fed forward", ge=0, le=1
    )
    traction_control: bool = required("hold the driven tyres' slip at the Magic Formula's peak (tyre=magic_formula)")


@dataclass
class CellConfig:
    name: str = required("label of this cell parameter set")
    capacity_ah: float = required(
        "Q_cell, Eq. (11): 80 Ah / 16 in parallel", gt=0, le=1000.0, why="Li-ion cells hold 1 to 300 Ah"
    )
    soc: list[float] = required("SOC breakpoints of the tables")
    ocv_v: list[float] = required("V0(SOC), Eq. (10)")
    r0_ohm: list[float] = required("R0(SOC), Eq. (8)")
    r1_ohm: list[float] = required("R1(SOC), Eq. (9)")
    tau1_s: list[float] = required("tau1(SOC), Eq. (9)")
    # A second RC branch in series with the first (both as Eq. (9)): the fast (tau1) and the slow (tau2)
    # polarisation. Empty: the paper's first-order cell.
    r2_ohm: list[float] = schema_field([], "R2(SOC) of a second RC branch; empty: one branch", numbers=True)
    tau2_s: list[float] = schema_field([], "tau2(SOC) of the second RC branch", numbers=True)
    voltage_nominal_v: float = required(
        "nominal cell voltage for pack ratings (Sec. VI-C)",
        gt=0,
        le=5.0,
        why="Li-ion cells are 1.8 (LTO) to 3.9 V nominal",
    )
    mass_kg: float = required(
        "mass of one cell (the vehicle's mass budget, model/mass.py)",
        gt=0,
        lt=2,
        why="18650 cells weigh 45 g, large pouch cells about 1 kg",
    )
    # The same tables over temperature too, for battery.thermal.model=lumped: a row per SOC breakpoint,
    # a value per temperature breakpoint. Empty: the cell has no temperature data (isothermal only).
    temperature_k: list[float] = schema_field([], "temperature breakpoints of the 2-D tables, increasing")
    ocv_v_by_temperature: list[list[float]] = schema_field([], "V0(SOC, T): a row per SOC breakpoint")
    r0_ohm_by_temperature: list[list[float]] = schema_field([], "R0(SOC, T)")
    r1_ohm_by_temperature: list[list[float]] = schema_field([], "R1(SOC, T)")
    tau1_s_by_temperature: list[list[float]] = schema_field([], "tau1(SOC, T)")
    r2_ohm_by_temperature: list[list[float]] = schema_field([], "R2(SOC, T) (a cell with r2_ohm)")
    tau2_s_by_temperature: list[list[float]] = schema_field([], "tau2(SOC, T) (a cell with r2_ohm)")


@dataclass
class SpreadConfig:
    capacity_rel_std: float = required("relative std of cell capacity", ge=0, lt=0.3)
    resistance_rel_std: float = required("relative std of cell R0 and R1", ge=0, lt=0.3)
    soc_std: float = required("std of the initial cell SOC", ge=0, lt=0.2)
    seed: int = required("seed of the spread's random generator", ge=0, le=9223372036854775807, why="a 64-bit seed")
    # Measured differences between the series groups (a fit, pipelines/measurement/groups.py): multipliers and an
    # offset per series group, on top of the random draw. Empty: none.
    group_capacity_scale: list[float] = schema_field(
        [], "each series group's cell capacity x this, one per group", numbers=True
    )
    group_resistance_scale: list[float] = schema_field(
        [], "each series group's R0 and R1 x this, one per group", numbers=True
    )
    group_soc_offset: list[float] = schema_field(
        [], "added to each series group's initial SOC, one per group", numbers=True
    )


@dataclass
class ThermalConfig:
    """Cell temperatures (model/thermal.py): a lumped thermal mass per cell, or none."""

    model: str = required(
        "isothermal: every cell at its tables' temperature (the paper) | lumped: a thermal mass per cell",
        choices=("isothermal", "lumped"),
    )
    heat_capacity_j_per_k: float = required(
        "thermal mass of one cell, m c_p", gt=0, le=1000000.0, why="a 5 Ah cell about 60 J/K, a 300 Ah cell 10 kJ/K"
    )
    initial_temperature_k: float = required(
        "every cell's temperature at t = 0",
        gt=200,
        lt=400,
        why="the cells' tables span 278 to 313 K; outside 200 to 400 K a cell freezes or vents",
    )
    coolant_temperature_k: float = required(
        "the module coolant's (or the air's) temperature",
        gt=200,
        lt=400,
        why="the cells' tables span 278 to 313 K; outside 200 to 400 K a cell freezes or vents",
    )
    coolant_conductance_w_per_k: float = required(
        "heat path of one cell to the coolant, 1/R_th; 0: adiabatic",
        ge=0,
        le=1000.0,
        why="liquid cooling of a large cell reaches 10 W/K",
    )
    cell_to_cell_conductance_w_per_k: float = required(
        "conduction of a cell to the mean of its parallel group; 0: none",
        ge=0,
        le=1000.0,
        why="conduction between touching cells is 0.1 to 10 W/K",
    )
    reversible_heat: bool = required("add the entropic heat -i T dU/dT, with dU/dT from the OCV(SOC, T) table")
    table_tolerance_k: float = required(
        "a cell's tables are read again when its temperature has moved this far since they were (or its SOC "
        "left their segment); 0: every step",
        ge=0,
        le=1,
    )
    derate_start_k: float = required(
        "the BMS starts derating the discharge current at this cell temperature",
        gt=0,
        le=400.0,
        why="cells are derated from 318 to 333 K; above 400 K they vent",
    )
    derate_end_k: float = required(
        "... and allows none at this one",
        gt=0,
        le=400.0,
        why="cells are derated from 318 to 333 K; above 400 K they vent",
    )


# The balancing modes; the kernels read each by its index here (model/battery.py).
BALANCING_MODES = ("none", "passive", "active")


@dataclass
class BalancingConfig:
    """Charge balancing between the series elements of the pack (model/balancing.py)."""

    mode: str = required(
        "none | passive: bleed resistors across the parallel groups | active: module-to-module transfer",
        choices=BALANCING_MODES,
    )
    threshold_soc: float = required("balancing starts when a unit's SOC is this far above the lowest", gt=0, lt=1)
    dead_band_soc: float = required("... and stops when it is this much closer than the threshold", ge=0, lt=1)
    bleed_resistance_ohm: float = required(
        "passive: the bleed resistor across a parallel group",
        ge=0.5,
        le=100000.0,
        why="BMS bleeds draw 50 mA to 1 A, 4 to 80 ohm at 4 V; below 0.5 ohm it is a short circuit",
    )
    transfer_current_a: float = required(
        "active: the converter's current drawn from the fullest module",
        gt=0,
        le=100.0,
        why="active balancers move 0.1 to 10 A; 100 A is a traction current",
    )
    transfer_efficiency: float = required("active: energy delivered / energy drawn by the converter", gt=0, le=1)


@dataclass
class ImbalanceConfig:
    """A deliberate initial SOC mismatch, added to soc_initial (and to the spread's random one)."""

    module_soc_offsets: list[float] = required(
        "added to the initial SOC of each module's cells, one per module; []: none"
    )


@dataclass
class SensorsConfig:
    """What the BMS measures of each module (model/sensors.py): the signals the SOC estimators see."""

    name: str = required("label of this sensor set")
    current_noise_std_a: float = required(
        "std of the white noise on each current sample (A)", ge=0, le=100.0, why="Hall sensors' noise is 0.01 to 1 A"
    )
    current_offset_c_rate: float = required(
        "current sensor offset as a fraction of the module's 1C current (cells_in_parallel x cell.capacity_ah "
        "A): 0.01 is 1 % of 1C, 0.8 A on 16 x 5 Ah",
        gt=-1,
        lt=1,
        why="a fraction of 1C; offsets are below 1 %",
    )
    current_gain_error: float = required(
        "relative gain error of the current sensor: (1 + e) x the true current",
        gt=-0.5,
        lt=0.5,
        why="Hall sensors' gain errors are 0.1 to 2 %",
    )
    voltage_noise_std_v: float = required(
        "std of the white noise on each module voltage sample (V)",
        ge=0,
        le=1.0,
        why="BMS voltage channels have 1 to 10 mV noise; 1 V is a cell's whole swing",
    )
    voltage_lsb_v: float = required(
        "quantisation step of the module voltage (V); 0: not quantised",
        ge=0,
        le=1.0,
        why="BMS converters resolve 0.1 to 5 mV",
    )
    sample_dt_s: float = required(
        "sampling interval, a whole multiple of sim.output_dt_s",
        gt=0,
        le=3600.0,
        why="a BMS samples every 10 ms to 1 s",
    )
    seed: int = required("seed of the sensors' noise generator", ge=0, le=9223372036854775807, why="a 64-bit seed")


@dataclass
class EstimatorConfig:
    """Which SOC estimators run on the measured signals: an option with a schema each (below)."""

    method: str = required("none | ekf: which option's schema the file uses", choices=("none", "ekf"))


@dataclass
class NoEstimatorConfig(EstimatorConfig):
    """method: none, no SOC estimation (the paper's runs): the sensors are not read (battery/estimator=none)."""

    method: str = required(
        "none (for the EKF and Coulomb counting beside it, choose battery/estimator=ekf)", choices=("none",)
    )


@dataclass
class EkfEstimatorConfig(EstimatorConfig):
    """method: ekf, an EKF per module on the first-order Thevenin model and Coulomb counting beside it."""

    method: str = required("ekf (for no estimation, choose battery/estimator=none)", choices=("ekf",))
    soc_initial: float | None = required(
        "the estimators' SOC at t = 0 (both start there); null: the true one, battery.soc_initial", ge=0, le=1
    )
    p0_soc: float = required(
        "initial variance of the EKF's SOC (SOC^2)", gt=0, le=1.0, why="a SOC's variance: SOC lies within [0, 1]"
    )
    p0_v_rc_v2: float = required(
        "initial variance of the EKF's module RC voltage (V^2)",
        gt=0,
        le=1.0,
        why="an RC voltage's variance: the RC voltage is below 1 V",
    )
    q_soc_per_s: float = required(
        "process noise of the SOC: variance gained per second (SOC^2/s)", ge=0, le=1.0, why="a SOC variance per second"
    )
    q_v_rc_v2_per_s: float = required(
        "process noise of the module RC voltage: variance gained per second (V^2/s)",
        ge=0,
        le=1.0,
        why="an RC voltage variance per second",
    )
    r_voltage_v2: float = required(
        "measurement noise: variance of a module voltage sample's error (V^2; sensor noise, LSB^2/12, model error)",
        gt=0,
        le=1.0,
        why="a voltage variance: 1 V2 is a cell's whole swing",
    )


OPTIONS["battery.estimator"] = ("method", {"none": NoEstimatorConfig, "ekf": EkfEstimatorConfig})
OPTION_SCHEMAS[EstimatorConfig] = OPTIONS["battery.estimator"]


@dataclass
class BatteryConfig:
    name: str = required("label of this pack")
    modules_in_series: int = required(
        "N_mod, Eq. (12)", ge=1, le=1000, why="a pack of up to a few hundred series units"
    )
    cells_in_series: int = required(
        "series parallel-groups per module (4S)", ge=1, le=1000, why="a module of up to a few hundred series groups"
    )
    cells_in_parallel: int = required(
        "cells per parallel group (16P)", ge=1, le=1000, why="Tesla's largest groups hold 74 to 86 cells"
    )
    wiring_resistance_ohm: float = required(
        "R_wire, Eq. (12)", ge=0, le=1.0, why="a pack's busbars and contactors add 1 to 50 mohm"
    )
    cell_to_pack_mass_ratio: float = required(
        "the cells' share of the pack's mass (the rest: housings, busbars, BMS); a cell adds "
        "cell.mass_kg / this to the pack",
        le=1,
        ge=0.3,
        why="the cells are 0.5 to 0.9 of a pack's mass; below 0.3 a pack would weigh over three times its cells",
    )
    soc_initial: float = required("initial SOC of every cell", ge=0, le=1)
    soc_min: float = required("discharge cut-off: lowest cell SOC", ge=0, lt=1)
    soc_regen_max: float = required("no regeneration while pack SOC is at or above this", gt=0, le=1)
    cell_voltage_min_v: float = required(
        "discharge cut-off: lowest cell terminal voltage", gt=0, le=5.0, why="Li-ion cells are cut off at 1.5 to 3.0 V"
    )
    cell_voltage_max_v: float = required(
        "charge limit: highest cell terminal voltage", gt=0, le=5.0, why="Li-ion cells are charged to 2.8 to 4.4 V"
    )
    cutoff_action: str = required("at discharge cut-off: stop | derate", choices=("stop", "derate"))
    spread: SpreadConfig = field(default_factory=SpreadConfig)
    imbalance: ImbalanceConfig = field(default_factory=ImbalanceConfig)
    cell: CellConfig = field(default_factory=CellConfig)
    thermal: ThermalConfig = field(default_factory=ThermalConfig)
    balancing: BalancingConfig = field(default_factory=BalancingConfig)
    sensors: SensorsConfig = field(default_factory=SensorsConfig)
    estimator: EstimatorConfig = field(default_factory=EstimatorConfig)


@dataclass
class GradeProfileConfig:
    """Grade against distance, interpolated linearly and held past the ends; empty = not used."""

    distance_m: list[float] = required("distance breakpoints, increasing")
    grade_deg: list[float] = required("road grade at each breakpoint")
    repeat: bool = schema_field(
        False, "lay the profile out lap after lap, its last breakpoint the lap's length; false: held past its end"
    )


@dataclass
class CycleColumnsConfig:
    """Which CSV column holds what; null = not in the file."""

    time: str | None = schema_field("time_s", "time column (s); null for a cycle given against distance")
    speed: str = schema_field("speed_kmh", "speed column, in cycle.speed_unit")
    distance: str | None = schema_field(None, "distance column (m); without it distance integrates the speed")
    altitude: str | None = schema_field(None, "altitude column (m): the grade is atan(d altitude / d distance)")
    grade: str | None = schema_field(None, "grade column, in cycle.grade_unit")


@dataclass
class CycleConfig:
    """What every cycle has: its resampling, repeat and road grade. Its source is an option with a schema each."""

    name: str = required("label of the cycle")
    source: str = required(
        "breakpoints | csv | mat | track: which option's schema the file uses",
        choices=("breakpoints", "csv", "mat", "track"),
    )
    sample_dt_s: float = required(
        "resampling step of the reference", gt=0, le=3600.0, why="a drive logged once an hour is no drive"
    )
    repeat: bool = required(
        "true: repeat the cycle while the run (sim.duration_s) lasts; false: play it once, the run ending at the "
        "cycle's end if that comes first"
    )
    grade_deg: float = required(
        "constant road grade (unless grade_profile is given)",
        gt=-45,
        lt=45,
        why="the steepest roads are 20 degrees, Baja hill climbs up to 35",
    )
    grade_profile: GradeProfileConfig = field(default_factory=GradeProfileConfig)


@dataclass
class BreakpointsCycleConfig(CycleConfig):
    """source: breakpoints, [time_s, speed_kmh] pairs in the file itself (conf/cycle/atv_competition.yaml)."""

    source: str = required(
        "breakpoints (for a CSV or .mat file, choose cycle=csv_file or cycle=mat_file and set cycle.path)",
        choices=("breakpoints",),
    )
    breakpoints: list[Any] = required("[time_s, speed_kmh] pairs, time increasing")
    time_offset_s: float | None = schema_field(None, "breakpoint time that is the run's t = 0; default: the first")


@dataclass
class CsvCycleConfig(CycleConfig):
    """source: csv, a CSV file of time (or distance) and speed, optionally altitude or grade (cycle=csv_file)."""

    source: str = required(
        "csv (for breakpoints or a .mat file, choose a cycle file of that source, e.g. cycle=atv_competition "
        "or cycle=mat_file)",
        choices=("csv",),
    )
    path: str = required("CSV file to read; absolute, or relative to the working directory or the project root")
    columns: CycleColumnsConfig = field(default_factory=CycleColumnsConfig)
    speed_unit: str = schema_field("kmh", "speed unit of the file", choices=("kmh", "mps", "mph"))
    grade_unit: str = schema_field(
        "percent", "unit of columns.grade: percent (100 rise/run) or deg", choices=("percent", "deg")
    )
    time_offset_s: float | None = schema_field(None, "file time that is the run's t = 0; default: the first sample")


@dataclass
class MatCycleConfig(CycleConfig):
    """source: mat, a MATLAB .mat file holding a time and speed timeseries (cycle=mat_file)."""

    source: str = required(
        "mat (for breakpoints or a CSV file, choose a cycle file of that source, e.g. cycle=atv_competition "
        "or cycle=csv_file)",
        choices=("mat",),
    )
    path: str = required(".mat file to read; absolute, or relative to the working directory or the project root")
    mat_variable: str | None = schema_field(None, "variable in the .mat file; default: the only one")
    speed_unit: str = schema_field("kmh", "speed unit of the file", choices=("kmh", "mps", "mph"))
    time_offset_s: float | None = schema_field(None, "file time that is the run's t = 0; default: the first sample")


@dataclass
class TrackConfig:
    """A closed course (conf/cycle/track/): its centre line from a CSV file or from segments, read by model/track.py."""

    name: str = required("label of the track")
    description: str = required("what the course is")
    source: str = required("where its layout comes from, and which of its values are derived")
    layout: str = required(
        "csv: a centre line from a file (x_m,y_m[,z_m] or lat_deg,lon_deg,alt_m) | segments: straights and arcs",
        choices=("csv", "segments"),
    )
    path: str | None = schema_field(
        None, "layout csv: the centre line's file; absolute, or relative to the working directory or the project root"
    )
    segments: list[Any] = schema_field(
        [], "layout segments: {length_m, turn_deg (left positive; 0 a straight), climb_m} per segment, in order"
    )
    resample_step_m: float = required(
        "the centre line is resampled by distance at this step",
        gt=0,
        le=20.0,
        why="a Baja hairpin of 3 m radius is 10 m long; a step past 20 m skips whole turns",
    )
    smoothing_m: float = required(
        "the smoothing spline halves a wiggle of the centre line this long, keeps longer ones (0: through every point)",
        ge=0,
        le=20.0,
        why="a GPS log wanders over 2 to 10 m; a Baja hairpin is 10 to 30 m long, which a spline past 20 m cuts",
    )
    closure_tolerance_m: float = required(
        "a closed course ends within this distance of its first point",
        gt=0,
        le=100.0,
        why="a GPS log ends within a few metres of its start; a gap of 100 m is an open line",
    )
    turn_radius_min_m: float = required(
        "the tightest turn a vehicle can drive: a curvature beyond 1 / this is refused",
        gt=0,
        le=50.0,
        why="Baja vehicles turn on a 2.5 to 4 m radius, a car on 5 to 6 m, a bus on 12 m",
    )


@dataclass
class TrackCycleConfig(CycleConfig):
    """source: track, the speed profile a vehicle can drive round a closed course (model/lap_profile.py)."""

    source: str = required(
        "track (for a speed trace of your own, choose cycle=csv_file, cycle=mat_file or a breakpoints cycle)",
        choices=("track",),
    )
    track: TrackConfig = field(default_factory=TrackConfig)
    laps: int | None = required(
        "flying laps after the standing-start lap, then the run ends; null: laps until sim.duration_s",
        ge=1,
        le=10000,
        why="a 4 h endurance run is 100 to 200 laps",
    )
    run_on_m: float = required(
        "with laps set: the profile goes on this far past the last lap, so that the vehicle's lag ends it",
        ge=0,
        le=10000.0,
        why="a vehicle lags its reference by metres; 10 km is a lap more",
    )
    grip_share: float = required("share of the surface's peak grip (its D) the profile plans with", gt=0, le=1)
    drive_share: float = required("share of the motor's torque envelope the profile plans with", gt=0, le=1)


OPTIONS["cycle"] = (
    "source",
    {
        "breakpoints": BreakpointsCycleConfig,
        "csv": CsvCycleConfig,
        "mat": MatCycleConfig,
        "track": TrackCycleConfig,
    },
)
OPTION_SCHEMAS[CycleConfig] = OPTIONS["cycle"]


@dataclass
class ChecksConfig:
    """Bounds every run is checked against after it ends (model/checks.py); past one, the run fails."""

    balance_residual_max: float = required("largest energy-balance residual, relative to the energy moved", gt=0, lt=1)
    acceleration_max_m_s2: float = required(
        "largest longitudinal acceleration a wheeled vehicle can have (2 g)",
        gt=0,
        le=100.0,
        why="a check of 2 g; 10 g checks nothing",
    )
    overspeed_max: float = required(
        "largest speed above the motor's speed limit through the gear, relative",
        ge=0,
        le=10.0,
        why="a fraction of the speed limit",
    )
    c_rate_max: float = required(
        "largest pack current in C (per series group's capacity)",
        gt=0,
        le=100.0,
        why="power cells are rated up to 30 to 50 C",
    )
    shaft_overspeed_max: float = required(
        "largest shaft speed above motor.speed_max_rpm, relative", ge=0, le=10.0, why="a fraction of the speed limit"
    )
    drive_power_over_max: float = required(
        "largest mechanical drive power above motor.power_max_w, relative",
        ge=0,
        le=10.0,
        why="a fraction of the rating",
    )


@dataclass
class SimConfig:
    duration_s: float = required(
        "simulated time (the paper: 1000 s)",
        gt=0,
        le=1000000.0,
        why="the longest event is 4 h, a parked pack 24 h; 1e6 s is 11.6 days",
    )
    dt_s: float = required("fixed time step; at most what the driver loop resolves (validate)", gt=0, le=1)
    output_dt_s: float = required(
        "recording interval, a multiple of dt_s", gt=0, le=3600.0, why="a record an hour at the least"
    )
    record_cells: bool = required("also record every cell's states")
    checks: ChecksConfig = field(default_factory=ChecksConfig)


@dataclass
class AnalyticsConfig:
    range_full_km: float = required(
        "R_full of the linear estimator, Eq. (15), for a pack of range_full_pack_kwh",
        gt=0,
        le=10000.0,
        why="a distance a pack drives: 10,000 km is past any",
    )
    range_full_pack_kwh: float = required(
        "the rated energy of the pack range_full_km is given for; another pack's R_full scales with its own",
        gt=0,
        le=10000.0,
        why="10 MWh is past any vehicle's pack",
    )
    range_warmup_s: float = required(
        "no energy-based range before this time, Eq. (17)", ge=0, le=1000000.0, why="at most the run's length"
    )
    range_warmup_km: float = required(
        "... nor before this distance", ge=0, le=10000.0, why="at most the run's distance"
    )
    moved_distance_min_m: float = required(
        "a run that travels less did not move: no energy per distance, 'did not move' in its log",
        gt=0,
        le=1000.0,
        why="a vehicle that travels 1 km moved",
    )


@dataclass
class ScenarioConfig:
    """What a run is for; the scenario file (conf/scenario/) also sets the sim and cycle keys it needs."""

    name: str = required("label of the run definition")
    description: str = required("what this run reproduces, for the report")
    event: str = required(
        "the Baja SAE event the run is (model/events.py), whose figures join its summary; none for a drive",
        choices=("none", "acceleration", "hill_climb", "top_speed", "endurance", "lap", "endurance_track"),
    )
    event_distances_m: list[float] = schema_field(
        [], "acceleration: the distances timed from the standing start; hill_climb: the slope's length"
    )
    grade_resolution_deg: float = schema_field(
        0.05,
        "hill_climb: the climbable grade is found by bisection over runs to within this (deg)",
        gt=0,
        lt=10,
        why="each halving of it costs one run; 10 deg resolves no grade",
    )


@dataclass
class ObjectiveConfig:
    """What ``python -m model`` returns to a Hydra sweeper (Optuna): one figure of the run's summary."""

    key: str = required("a numeric key of the run's summary (summary.json), e.g. energy_kwh or time_to_45_72m_s")
    direction: str = required(
        "minimize | maximize: the app returns the figure, or its negative to maximise, so a sweeper always minimises",
        choices=("minimize", "maximize"),
    )


@dataclass
class Config:
    scenario: ScenarioConfig = field(default_factory=ScenarioConfig)
    vehicle: VehicleConfig = field(default_factory=VehicleConfig)
    surface: SurfaceConfig = field(default_factory=SurfaceConfig)
    tyre: TyreConfig = field(default_factory=TyreConfig)
    driveline: DrivelineConfig = field(default_factory=DrivelineConfig)
    motor: MotorConfig = field(default_factory=MotorConfig)
    driver: DriverConfig = field(default_factory=DriverConfig)
    battery: BatteryConfig = field(default_factory=BatteryConfig)
    cycle: CycleConfig = field(default_factory=CycleConfig)
    sim: SimConfig = field(default_factory=SimConfig)
    analytics: AnalyticsConfig = field(default_factory=AnalyticsConfig)
    objective: ObjectiveConfig = field(default_factory=ObjectiveConfig)


_registered_in = None  # the ConfigStore register() filled


def register() -> None:
    """Make the schema known to Hydra as the config ``schema``.

    ``conf/config.yaml`` lists it first in its defaults, so every group file
    is merged into (and type-checked against) these dataclasses. A group
    with options (OPTIONS) has a schema per option, ``<group>/schema_<option>``,
    that each of its files names first in its own defaults.
    """
    from hydra.core.config_store import ConfigStore

    global _registered_in
    cs = ConfigStore.instance()
    # Each store converts a dataclass tree to a structured config (some 50 ms in all), and every compose
    # asks for the schema: it is stored once per ConfigStore, whose nodes Hydra copies on each load.
    if _registered_in is cs and "schema.yaml" in cs.repo:
        return
    cs.store(name="schema", node=Config)
    for group, (_, options) in OPTIONS.items():
        for option, node in options.items():
            cs.store(group=group.replace(".", "/"), name=f"schema_{option}", node=node)  # battery.estimator: nested
    _registered_in = cs
