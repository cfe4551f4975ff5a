"""The run's Config, composed, checked and built: Hydra's composition of ``conf/``, the ranges of the
schema (model/config.py) and the rules across its fields and blocks, before any simulation starts.

The rules that need a block's own arithmetic are the block's (the mass budget: model/mass.py; the
step against the driver loop: model/driver_loop.py; the sensors' rate: model/sensors.py; a motor's loss map:
model/motor_map.py): this module, above the blocks, calls them, so that no block imports it and the
schema imports no block.
"""

from __future__ import annotations

import dataclasses
import functools
import itertools
import logging
import math
from collections.abc import Iterable
from typing import Any

from omegaconf import MISSING, DictConfig, OmegaConf

from . import driver_loop, mass, motor_map, sensors
from .config import (
    MOVED,
    OPTIONS,
    BatteryConfig,
    BreakpointsCycleConfig,
    CellConfig,
    Config,
    CsvCycleConfig,
    CycleConfig,
    ScenarioConfig,
    TrackCycleConfig,
    VehicleConfig,
)
from .schema import ConfigError, check_bounds, refuse_unknown_keys
from .schema import check as _walk

log = logging.getLogger("model")


def moved(key: str, shown: str | None = None, value: str | None = None) -> ConfigError | None:
    """The error for a key that another block owns now (model/config.py MOVED), naming its key now; else None.
    shown: what set it, as the user wrote it (an override, a file and key), named first; value: the value given."""
    new = MOVED.get(key)
    if new is None:
        return None
    group = new.partition(".")[0]
    given, expected = (key, new) if value is None else (f"{key}={value}", f"{new}={value}")
    return ConfigError(
        f"{shown or given}: {key} is no longer a key of {key.partition('.')[0]}; the {group} block "
        f"(conf/{group}/) holds it now: expected {expected}"
    )


def override_key(override: str) -> str:
    """The dotted key of a Hydra override (``+motor.gear_ratio=9``, ``~vehicle.mass_kg``)."""
    return override.lstrip("+~").partition("=")[0].strip()


def refuse_moved(overrides: Iterable[str]) -> None:
    """Overrides that name a key another block owns now are refused, naming the key now, before Hydra
    composes (whose own error would only say the key is not in the config)."""
    for override in overrides:
        value = override.partition("=")[2] if "=" in override else None
        error = moved(override_key(override), f"override {override}", value)
        if error is not None:
            raise error


def _refuse_moved_in(cfg: DictConfig) -> None:
    """A plain config (a dict, a DictConfig not composed by Hydra) that sets a key another block owns now."""
    for key in MOVED:
        group, _, name = key.partition(".")
        node = cfg.get(group) if isinstance(cfg, DictConfig) else None
        if isinstance(node, DictConfig) and name in node:
            raise moved(key, value=str(node[name]))


def _increasing(values: list[float], key: str) -> None:
    for a, b in itertools.pairwise(values):
        if b <= a:
            raise ConfigError(f"{key}={list(values)!r}: expected increasing values, found {a} then {b}")


def _check_cell(cell: CellConfig, key: str) -> None:
    n = len(cell.soc)
    if n < 2:
        raise ConfigError(f"{key}.soc={cell.soc!r}: expected at least two SOC breakpoints")
    _increasing(cell.soc, f"{key}.soc")
    if cell.soc[0] > 0 or cell.soc[-1] < 1:
        raise ConfigError(f"{key}.soc={cell.soc!r}: expected breakpoints spanning [0, 1]")
    if bool(cell.r2_ohm) != bool(cell.tau2_s):
        given, missing = ("r2_ohm", "tau2_s") if cell.r2_ohm else ("tau2_s", "r2_ohm")
        raise ConfigError(f"{key}.{given} is given but {key}.{missing} is empty: a second RC branch needs both")
    for name in ("r2_ohm", "tau2_s"):
        if getattr(cell, f"{name}_by_temperature") and not cell.r2_ohm:
            raise ConfigError(
                f"{key}.{name}_by_temperature is given but {key}.r2_ohm is empty: a second RC branch needs "
                f"{key}.r2_ohm and {key}.tau2_s too"
            )
    for name in ("ocv_v", "r0_ohm", "r1_ohm", "tau1_s", *cell_rc2_tables(cell)):
        table = getattr(cell, name)
        if len(table) != n:
            raise ConfigError(f"{key}.{name}: has {len(table)} values, expected {n} (one per {key}.soc breakpoint)")
        if any(not (v > 0) for v in table):
            raise ConfigError(f"{key}.{name}={list(table)!r}: expected positive values")


def cell_rc2_tables(cell: CellConfig) -> tuple[str, ...]:
    """The second RC branch's tables, where the cell has one."""
    return ("r2_ohm", "tau2_s") if cell.r2_ohm else ()


WARNED_ONCE: set[str] = set()


def _warn_once(message: str) -> None:
    """A config that runs but reads a table outside its range: said once per process, not per point."""
    if message not in WARNED_ONCE:
        WARNED_ONCE.add(message)
        log.warning("%s", message)


def _check_thermal(b: BatteryConfig, dt: float) -> None:
    t = b.thermal
    if t.model != "lumped":
        return
    cell = b.cell
    if not cell.temperature_k:
        raise ConfigError(
            f"battery.thermal.model=lumped: battery.cell ({cell.name}) has no temperature tables; expected "
            "battery.cell.temperature_k and the *_by_temperature tables, or battery.thermal.model=isothermal"
        )
    _increasing(cell.temperature_k, "battery.cell.temperature_k")
    n_soc, n_t = len(cell.soc), len(cell.temperature_k)
    if n_t < 2:
        raise ConfigError(f"battery.cell.temperature_k={cell.temperature_k!r}: expected at least two breakpoints")
    for name in ("ocv_v", "r0_ohm", "r1_ohm", "tau1_s", *cell_rc2_tables(cell)):
        key = f"battery.cell.{name}_by_temperature"
        table = getattr(cell, f"{name}_by_temperature")
        if len(table) != n_soc or any(len(row) != n_t for row in table):
            raise ConfigError(
                f"{key}: expected {n_soc} rows (one per SOC breakpoint) of {n_t} values (one per temperature)"
            )
        if any(not (v > 0) for row in table for v in row):
            raise ConfigError(f"{key}={table!r}: expected positive values")
    lo, hi = cell.temperature_k[0], cell.temperature_k[-1]
    for key in ("initial_temperature_k", "coolant_temperature_k"):
        value = getattr(t, key)
        if not lo <= value <= hi:
            _warn_once(
                f"battery.thermal.{key}={value}: outside the temperatures of battery.cell ({cell.name})'s tables, "
                f"{lo} to {hi} K; the cell is read at the tables' edge there (its OCV and resistances held), "
                "not extrapolated"
            )
    if t.derate_end_k <= t.derate_start_k:
        raise ConfigError(
            f"battery.thermal.derate_end_k={t.derate_end_k}: expected a value above "
            f"battery.thermal.derate_start_k={t.derate_start_k}"
        )
    # Conduction inside a group is explicit over the step (it conserves heat exactly); it stays stable,
    # and a cell never overshoots its group's mean, while k dt / C <= 1/2.
    courant = t.cell_to_cell_conductance_w_per_k * dt / t.heat_capacity_j_per_k
    if courant > 0.5:
        raise ConfigError(
            f"battery.thermal.cell_to_cell_conductance_w_per_k={t.cell_to_cell_conductance_w_per_k}: with "
            f"sim.dt_s={dt} and heat_capacity_j_per_k={t.heat_capacity_j_per_k}, k dt / C = {courant:.3g}; "
            "expected at most 0.5 (a smaller step or conductance)"
        )


def _check_group_spread(b: BatteryConfig) -> None:
    groups = b.modules_in_series * b.cells_in_series
    for name in ("group_capacity_scale", "group_resistance_scale", "group_soc_offset"):
        values = getattr(b.spread, name)
        if values and len(values) != groups:
            raise ConfigError(
                f"battery.spread.{name}={list(values)!r}: {len(values)} values; expected one per series group "
                f"({b.modules_in_series} modules x {b.cells_in_series} = {groups}) or none"
            )
        if name != "group_soc_offset" and any(not (0.5 <= v <= 1.5) for v in values):
            raise ConfigError(f"battery.spread.{name}={list(values)!r}: expected multipliers within [0.5, 1.5]")


def _check_balancing(b: BatteryConfig) -> None:
    offsets = b.imbalance.module_soc_offsets
    if offsets and len(offsets) != b.modules_in_series:
        raise ConfigError(
            f"battery.imbalance.module_soc_offsets={list(offsets)!r}: has {len(offsets)} values, expected "
            f"{b.modules_in_series} (one per module, battery.modules_in_series)"
        )
    for i, offset in enumerate(offsets):
        # the module's initial SOC: outside [0, 1] the pack would have to clamp it, and run another mismatch
        if not (isinstance(offset, (int, float)) and math.isfinite(offset)):
            raise ConfigError(f"battery.imbalance.module_soc_offsets.{i}={offset!r}: expected a finite number")
        if not 0.0 <= b.soc_initial + offset <= 1.0:
            raise ConfigError(
                f"battery.imbalance.module_soc_offsets.{i}={offset!r}: module {i}'s initial SOC "
                f"battery.soc_initial={b.soc_initial} + {offset!r} = {b.soc_initial + offset:.6g}; expected "
                "an offset that keeps it within [0, 1]"
            )
    if b.balancing.dead_band_soc >= b.balancing.threshold_soc:
        raise ConfigError(
            f"battery.balancing.dead_band_soc={b.balancing.dead_band_soc}: expected a value below "
            f"battery.balancing.threshold_soc={b.balancing.threshold_soc}"
        )
    if b.balancing.mode == "active" and b.modules_in_series < 2:
        raise ConfigError(
            f"battery.balancing.mode=active: moves charge between modules; expected battery.modules_in_series >= 2, "
            f"got {b.modules_in_series}"
        )


def _check_track_cycle(cycle: TrackCycleConfig) -> None:
    """A course's layout has what it names (a file, or segments); its grade is its own."""
    t = cycle.track
    if t.layout == "csv" and (not t.path or t.segments):
        raise ConfigError(
            f"cycle.track.path={t.path!r}: expected a CSV file for cycle.track.layout=csv"
            + (", and no cycle.track.segments" if t.segments else "")
        )
    if t.layout == "segments" and (t.path or not t.segments):
        raise ConfigError(
            f"cycle.track.segments: {len(t.segments)} segment(s), cycle.track.path={t.path!r}: expected "
            "segments and no path for cycle.track.layout=segments"
        )
    gp = cycle.grade_profile
    if gp.distance_m or gp.grade_deg or cycle.grade_deg != 0:
        raise ConfigError(
            f"cycle.grade_deg={cycle.grade_deg}, cycle.grade_profile={list(gp.distance_m)}: the track's "
            "elevation gives the grade, so expected cycle.grade_profile empty and cycle.grade_deg=0"
        )
    if cycle.repeat:
        raise ConfigError(
            "cycle.repeat=true: a track's drive is laid out lap after lap (cycle.laps) and never replayed "
            "from its standing start; expected false"
        )


def _check_cycle(cycle: CycleConfig) -> None:
    # A key of another source is refused by the option's schema (OPTIONS); what is left is semantic.
    if isinstance(cycle, TrackCycleConfig):
        _check_track_cycle(cycle)
        return
    if isinstance(cycle, BreakpointsCycleConfig):
        bp = cycle.breakpoints
        if len(bp) < 2 or any(len(p) != 2 for p in bp):
            raise ConfigError(f"cycle.breakpoints={bp!r}: expected at least two [time_s, speed_kmh] pairs")
        _increasing([p[0] for p in bp], "cycle.breakpoints (time)")
        if any(p[1] < 0 for p in bp):
            raise ConfigError(f"cycle.breakpoints={bp!r}: expected speeds >= 0")
    elif not cycle.path:
        raise ConfigError(f"cycle.path={cycle.path!r}: expected a file path for cycle.source={cycle.source}")
    file_grade = []
    if isinstance(cycle, CsvCycleConfig):
        col = cycle.columns
        file_grade = [k for k in ("altitude", "grade") if getattr(col, k)]
        if not col.time and not col.distance:
            raise ConfigError(
                "cycle.columns.time=null: expected cycle.columns.distance for a cycle given "
                "against distance, or a time column"
            )
        if not col.time and cycle.time_offset_s is not None:
            raise ConfigError(
                f"cycle.time_offset_s={cycle.time_offset_s}: expected null for a cycle given "
                "against distance (cycle.columns.time=null), which starts at t = 0"
            )
        if len(file_grade) == 2:
            raise ConfigError(
                f"cycle.columns: altitude={col.altitude!r} and grade={col.grade!r} both give the "
                "grade; expected one of them"
            )
    gp = cycle.grade_profile
    if file_grade and (gp.distance_m or gp.grade_deg or cycle.grade_deg != 0):
        raise ConfigError(
            f"cycle.columns.{file_grade[0]}={getattr(cycle.columns, file_grade[0])!r}: the file gives the "
            "grade, so expected cycle.grade_profile empty and cycle.grade_deg=0"
        )
    if gp.distance_m or gp.grade_deg:
        if len(gp.distance_m) != len(gp.grade_deg):
            raise ConfigError(
                "cycle.grade_profile: expected distance_m and grade_deg of equal length, "
                f"got {len(gp.distance_m)} and {len(gp.grade_deg)}"
            )
        _increasing(gp.distance_m, "cycle.grade_profile.distance_m")
        for g in gp.grade_deg:
            check_bounds(g, "cycle.grade_profile.grade_deg", {"gt": -45, "lt": 45})


def _check_axle_loads(v: VehicleConfig) -> None:
    """Both axles carry weight at rest: the centre of gravity lies between them."""
    if v.cg_to_front_axle_m >= v.wheelbase_m:
        raise ConfigError(
            f"vehicle.cg_to_front_axle_m={v.cg_to_front_axle_m}: expected a value below vehicle.wheelbase_m="
            f"{v.wheelbase_m} (at or behind the rear axle, the front axle's static load is <= 0)"
        )


def _check_event(sc: ScenarioConfig, cycle: CycleConfig) -> None:
    if sc.event in ("lap", "endurance_track"):
        if cycle.source != "track":
            raise ConfigError(
                f"scenario.event={sc.event}: timed round a track; expected cycle.source=track (cycle=track), "
                f"got {cycle.source}"
            )
        if (sc.event == "lap") != (cycle.laps is not None):
            expected = "a number of flying laps" if sc.event == "lap" else "null (laps until sim.duration_s)"
            raise ConfigError(f"cycle.laps={cycle.laps}: expected {expected} for scenario.event={sc.event}")
    distances = list(sc.event_distances_m)
    if sc.event in ("acceleration", "hill_climb") and not distances:
        raise ConfigError(f"scenario.event_distances_m=[]: expected the distances (m) that the {sc.event} event times")
    if sc.event not in ("acceleration", "hill_climb") and distances:
        raise ConfigError(
            f"scenario.event_distances_m={distances}: timed by events acceleration and hill_climb "
            f"only, expected [] for scenario.event={sc.event}"
        )
    if any(not (d > 0 and math.isfinite(d)) for d in distances):
        raise ConfigError(f"scenario.event_distances_m={distances}: expected finite distances > 0")
    if sc.event == "hill_climb" and len(distances) != 1:
        raise ConfigError(
            f"scenario.event_distances_m={distances}: a hill climb is timed up its one slope; expected one "
            "distance, the slope's length"
        )


@functools.cache
def _field_metadata(cls: type, name: str) -> Any:
    return next(f.metadata for f in dataclasses.fields(cls) if f.name == name)


# The block rules that passed on a point set on a validated base, by the very blocks they read: a point shares
# its base's untouched blocks (with_value), and a config is never changed once built, so a study's points
# check each block they share once. The values are the blocks themselves, so that no other object takes
# their ids while they are kept.
_PASSED: dict[tuple[Any, ...], tuple[Any, ...]] = {}
_PASSED_MAX = 4096


def _once_per_block(rule: Any, *blocks: Any) -> None:
    key = (rule, *map(id, blocks))
    if key not in _PASSED:
        rule(*blocks)
        if len(_PASSED) >= _PASSED_MAX:
            _PASSED.clear()
        _PASSED[key] = blocks


def _always(rule: Any, *blocks: Any) -> None:
    rule(*blocks)


def _check_keys(cfg: Config, keys: Iterable[str]) -> None:
    """The bounds of the given dotted keys only (each a field of the nested schemas)."""
    for key in keys:
        *path, name = key.split(".")
        obj = cfg
        for part in path:
            obj = getattr(obj, part)
        value = getattr(obj, name)
        if dataclasses.is_dataclass(value):
            _walk(value, key + ".")
            continue
        check_bounds(value, key, _field_metadata(type(obj), name))
        for i, item in enumerate(value) if isinstance(value, list) else ():
            if dataclasses.is_dataclass(item):
                _walk(item, f"{key}.{i}.")


def validate(cfg: Config, changed: Iterable[str] | None = None) -> Config:
    """Check ranges and cross-field rules; return cfg unchanged or raise ConfigError.

    changed: the dotted keys set on a config that was validated whole before (a study's point on its
    base): only their ranges are walked, and a rule of one or two blocks runs again only on blocks it has not
    passed on. The walk of every field is nine tenths of a validation, and a 10,000-point study pays it per
    point at every Snakemake call.
    """
    if changed is None:
        _walk(cfg, "")
        rule = _always
    else:
        _check_keys(cfg, changed)
        rule = _once_per_block
    rule(_check_cell, cfg.battery.cell, "battery.cell")
    rule(_check_thermal, cfg.battery, cfg.sim.dt_s)
    rule(_check_balancing, cfg.battery)
    rule(_check_group_spread, cfg.battery)
    rule(_check_cycle, cfg.cycle)
    b = cfg.battery
    if b.cell_voltage_max_v <= b.cell_voltage_min_v:
        raise ConfigError(
            f"battery.cell_voltage_max_v={b.cell_voltage_max_v}: expected a value above "
            f"battery.cell_voltage_min_v={b.cell_voltage_min_v}"
        )
    if b.soc_initial < b.soc_min:
        raise ConfigError(f"battery.soc_initial={b.soc_initial}: expected a value >= battery.soc_min={b.soc_min}")
    for key in ("output_dt_s", "duration_s"):
        value = getattr(cfg.sim, key)
        ratio = value / cfg.sim.dt_s
        if abs(ratio - round(ratio)) > 1e-9 * max(1.0, ratio) or round(ratio) < 1:
            raise ConfigError(f"sim.{key}={value}: expected a whole multiple of sim.dt_s={cfg.sim.dt_s}")
    mass.check_mass(cfg)
    _check_axle_loads(cfg.vehicle)
    driver_loop.check_step(cfg)
    rule(_check_event, cfg.scenario, cfg.cycle)
    if b.estimator.method != "none":  # the sensors are read only by an estimator
        sensors.sample_every(b.sensors.sample_dt_s, cfg.sim.output_dt_s)
    if cfg.motor.loss_model == "map":
        motor_map.load(cfg.motor)  # the file, its grid and its cover of the envelope: ConfigError naming line/column
    return cfg


def _missing(exc: Exception, choices: dict[str, Any] | None = None) -> ConfigError:
    """A value no file gave (MISSING in the schema), named with the group file it belongs in."""
    key = str(getattr(exc, "full_key", "") or "")
    group, _, rest = key.partition(".")
    sub = rest.partition(".")[0]
    if group == "battery" and sub in ("cell", "sensors", "estimator") and "." in rest:
        group = f"battery/{sub}"  # a nested group's own file
    if choices is None:
        try:
            from hydra.core.hydra_config import HydraConfig

            choices = dict(HydraConfig.get().runtime.choices)
        except Exception:  # not under Hydra's app: the group's folder is all we know
            choices = {}
    choice = choices.get(group)
    where = f"conf/{group}/{choice}.yaml" if choice else f"the {group} group's file (conf/{group}/)"
    return ConfigError(
        f"{key}: missing in {where}; expected a value (the schema, model/config.py, has no default for it)"
    )


def missing_keys(cfg: DictConfig) -> set[str]:
    """The keys no file gave a value (``???``), dotted as ``OmegaConf.missing_keys`` names them, read from one
    plain copy of the config: OmegaConf's own resolves each node on the way, two thirds of a compose's time."""
    missing: set[str] = set()
    stack: list[tuple[str, Any]] = [("", OmegaConf.to_container(cfg, resolve=False))]
    while stack:
        key, value = stack.pop()
        if value == MISSING:
            missing.add(key)
        elif isinstance(value, dict):
            stack.extend((f"{key}.{k}" if key else str(k), v) for k, v in value.items())
        elif isinstance(value, list):
            stack.extend((f"{key}[{i}]", v) for i, v in enumerate(value))
    return missing


def _check_missing(cfg: DictConfig, choices: dict[str, Any]) -> None:
    missing = sorted(missing_keys(cfg))
    if missing:

        class _Missing(Exception):
            full_key = missing[0]

        raise _missing(_Missing(), choices)


def _schema_for(cfg: DictConfig) -> DictConfig:
    """The root schema for plain data: a group with options typed by its discriminating key (OPTIONS)."""
    base = OmegaConf.structured(Config)
    for group, (key, options) in OPTIONS.items():
        value = OmegaConf.select(cfg, f"{group}.{key}", default=None)
        if value not in options:
            raise ConfigError(f"{group}.{key}={value!r}: expected one of {list(options)}")
        *parents, name = group.split(".")  # a nested group (battery.estimator) is set in its parent
        node = base
        for parent in parents:
            node = node[parent]
        node[name] = OmegaConf.structured(options[value])
    return base


@dataclasses.dataclass(frozen=True)
class Validated:
    """A Config that :func:`validate` passed where it was made: :func:`to_config` (and so ``simulate``)
    takes it as it is, without validating it again. A study's points are validated by the planner
    (pipelines/studies/study.py, Resolver) and rebuilt by their jobs from its plan file (:func:`from_plan`);
    any other config, a Config among them, is validated."""

    config: Config


def with_value(obj: Any, key: str, value: Any) -> Any:
    """A copy of a nested config dataclass with one dotted field changed (the rest shared, never mutated)."""
    head, _, rest = key.partition(".")
    value = with_value(getattr(obj, head), rest, value) if rest else value
    if not hasattr(obj, "__dict__") or hasattr(obj, "__post_init__"):
        return dataclasses.replace(obj, **{head: value})
    # the fields copied as dataclasses.replace copies them, without its call of __init__ (a quarter of the time)
    new = object.__new__(type(obj))
    new.__dict__.update(obj.__dict__)
    object.__setattr__(new, head, value)
    return new


def typed(flat: dict[str, Any]) -> Config:
    """A Config from its flattened fields ({dotted key: value}, lists whole), typed on the schema (a group
    with options by its discriminating key), not validated."""
    nested: dict[str, Any] = {}
    for key, value in flat.items():
        *parents, name = key.split(".")
        node = nested
        for part in parents:
            node = node.setdefault(part, {})
        node[name] = value
    cfg = OmegaConf.create(nested)
    return OmegaConf.to_object(OmegaConf.merge(_schema_for(cfg), cfg))


def from_plan(bases: dict[str, dict[str, Any]], point: dict[str, Any], built: dict[str, Config]) -> Validated:
    """A study's point as the planner validated it, from its plan file: its base (``point["base"]``, one of
    `bases`, flattened) with the values the point sets (``point["set"]``, [key, typed value] pairs), or, for a
    point not set on its base (``on_base`` false: a base with an interpolation), every field in ``set``.
    `built` keeps each base typed once per job."""
    if not point.get("on_base", True):
        return Validated(typed(dict(point["set"])))
    name = point["base"]
    if name not in built:
        built[name] = typed(bases[name])
    obj = built[name]
    for key, value in point["set"]:
        obj = with_value(obj, key, value)
    return Validated(obj)


def to_config(cfg: Any) -> Config:
    """Turn a composed Hydra config (DictConfig), a plain dict or a Config into a validated Config
    (a :class:`Validated` one as it is)."""
    if isinstance(cfg, Validated):
        return cfg.config
    if isinstance(cfg, Config):
        return validate(cfg)
    if isinstance(cfg, dict):
        cfg = OmegaConf.create(cfg)
    if not isinstance(cfg, DictConfig):
        raise ConfigError(f"config: expected a Hydra DictConfig, dict, Config or Validated, got {type(cfg).__name__}")
    from omegaconf.errors import MissingMandatoryValue

    _refuse_moved_in(cfg)
    refuse_unknown_keys(cfg, Config)
    try:
        # A config that Hydra composed on the schema is typed already; merging
        # it onto the schema again would only cost time.
        typed = OmegaConf.get_type(cfg) is Config
        obj = OmegaConf.to_object(cfg if typed else OmegaConf.merge(_schema_for(cfg), cfg))
    except MissingMandatoryValue as exc:
        raise _missing(exc) from None
    except ConfigError:
        raise
    except Exception as exc:  # OmegaConf's own errors carry the full key
        raise ConfigError(str(exc)) from exc
    return validate(obj)


def _unknown_group_key(exc: Exception, config_dir: str) -> ConfigError | None:
    """A key of a group file that its schema lacks, as Hydra reports it ("In 'surface/ice': ConfigKeyError
    raised while composing config:", the key on a later line): a ConfigError naming the file, the key and the
    schema's keys with a did-you-mean; None for any other composition error."""
    import difflib
    import os
    import re

    from omegaconf.errors import ConfigKeyError

    from .schema import shown_path

    cause = exc.__cause__ or exc.__context__
    where = re.match(r"In '([^']+)': ", str(exc))
    schema = getattr(cause, "object_type", None)
    if not isinstance(cause, ConfigKeyError) or where is None or not dataclasses.is_dataclass(schema):
        return None
    key = str(cause.full_key or cause.key)
    path = os.path.join(config_dir, where.group(1) + ".yaml")
    shown = shown_path(path) if os.path.isfile(path) else where.group(1)
    group = where.group(1).split("/")[0]
    full = key if key.startswith(group + ".") else f"{group}.{key}"
    relocated = moved(full, f"{shown}: {full}")
    if relocated is not None:
        return relocated
    section, _, name = key.rpartition(".")
    known = sorted(f.name for f in dataclasses.fields(schema))
    close = difflib.get_close_matches(name, known, n=1)
    prefix = section + "." if section else ""
    return ConfigError(
        f"{shown}: {key}: not a config key"
        + (f" (did you mean {prefix}{close[0]}?)" if close else "")
        + f"; expected one of {[prefix + k for k in known]}"
    )


def compose(overrides: list[str] | None = None, config_dir: str | None = None) -> DictConfig:
    """Compose ``conf/config.yaml`` with overrides, as ``python -m model`` would.

    Parameters
    ----------
    overrides : list of str, optional
        Hydra overrides, ``key=value`` (``vehicle.mass_kg=285``), a config group choice (``motor=pmsm_8p4kw``)
        or ``+key=value`` to add a key. None or empty: the defaults of ``conf/``.
    config_dir : str, optional
        The config folder, absolute; by default the project's ``conf/``.

    Returns
    -------
    omegaconf.DictConfig
        The composed config, not yet validated: :func:`to_config` or :func:`model.simulate` checks it.

    Raises
    ------
    ConfigError
        A key that no file gives (a line deleted from a group file), naming the key and the file it belongs in.
    ConfigError
        An override of a key that is not in the config, or a group option without its file, naming the
        closest key or option.
    hydra.errors.OverrideParseException
        An override that is not in Hydra's override grammar.

    Examples
    --------
    >>> import model
    >>> cfg = model.compose(["sim.duration_s=20", "vehicle.mass_kg=285"])
    >>> cfg.sim.duration_s, cfg.vehicle.mass_kg, type(cfg).__name__
    (20.0, 285.0, 'DictConfig')
    >>> model.compose(["vehicle.mas_kg=285"])
    Traceback (most recent call last):
    ...
    model.ConfigError: vehicle.mas_kg: not a config key (did you mean vehicle.mass_kg?); ...
    """
    import os

    from hydra.errors import ConfigCompositionException

    from . import composition
    from .schema import check_encoding

    refuse_moved(overrides or ())
    config_dir = config_dir or os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "conf")
    for override in overrides or ():
        group, _, option = override.partition("=")
        if option.startswith("schema_") and os.path.isdir(os.path.join(config_dir, *group.split("."))):
            raise ConfigError(
                f"{override}: {option} is the {group} group's schema, not an option; expected one of "
                f"{group_options(config_dir, group)}"
            )
    try:
        cfg, choices = composition.compose(config_dir, list(overrides or []))
    except UnicodeDecodeError:
        check_encoding(config_dir)  # Hydra's error names no file: this names the first that is not UTF-8
        raise
    except ConfigCompositionException as exc:
        unknown = _unknown_group_key(exc, config_dir) or _unknown_override(exc, list(overrides or []), config_dir)
        if unknown is None:
            raise
        raise unknown from None
    _check_missing(cfg, choices)  # a line deleted from a group file: named here, not as a fallback
    return cfg


def group_options(config_dir: str, group: str) -> list[str]:
    """The options of a config group: the YAML files of its folder."""
    import os

    folder = os.path.join(config_dir, *group.split("."))
    return sorted(f[:-5] for f in os.listdir(folder) if f.endswith(".yaml")) if os.path.isdir(folder) else []


def _options_with(config_dir: str, group: str, name: str) -> list[str]:
    """The options of a group with options (OPTIONS: cycle by its source, ...) whose schema has key `name`,
    each read for its discriminating key: cycle.path is a key of cycle=csv_file, cycle=ece15, cycle=mat_file."""
    import os

    import yaml

    key, schemas = OPTIONS.get(group, ("", {}))
    found = []
    for option in group_options(config_dir, group) if schemas else ():
        try:
            with open(os.path.join(config_dir, *group.split("."), f"{option}.yaml"), "rb") as fh:
                doc = yaml.load(fh, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
        except (OSError, yaml.YAMLError):
            continue
        schema = schemas.get(doc.get(key)) if isinstance(doc, dict) else None
        if schema is not None and name in {f.name for f in dataclasses.fields(schema)}:
            found.append(f"{group}={option}")
    return found


def _unknown_override(exc: Exception, overrides: list[str], config_dir: str) -> ConfigError | None:
    """Hydra's "Could not override 'k'" (a key not in the config) and "Could not find 'group/option'" (a
    group option with no file) as a ConfigError naming the key, the closest known key and every known one;
    None (Hydra's own words) for an override it cannot read (a package, a nested group's path)."""
    import difflib
    import os
    import re

    from . import composition

    text = str(exc)
    missing = re.search(r"Could not find '([^']+)/([^']+)'", text)
    if missing:
        group, option = missing.group(1).replace("/", "."), missing.group(2)
        options = group_options(config_dir, group)
        close = difflib.get_close_matches(option, options, n=1)
        return ConfigError(
            f"{group}={option}: no file conf/{group.replace('.', '/')}/{option}.yaml"
            + (f" (did you mean {group}={close[0]}?)" if close else "")
            + f"; expected one of {options}"
        )
    unknown = re.match(r"Could not override '([^']+)'", text)
    if not unknown or any(ch in unknown.group(1) for ch in "@/"):
        return None
    key = unknown.group(1)
    # the config as the call's group choices make it, whatever its values: a second typo, or a value the
    # choices leave missing (cycle=csv_file's path), does not hide the first
    choices = [o for o in overrides if os.path.isdir(os.path.join(config_dir, *override_key(o).split(".")))]
    try:
        node, _choices = composition.compose(config_dir, choices)
    except Exception:  # the choices do not compose either: Hydra's own words
        return None
    parts = key.split(".")
    depth = 0
    while depth < len(parts) and isinstance(node, DictConfig) and parts[depth] in node:
        node = node[parts[depth]]  # down to the first part of the key that the config lacks
        depth += 1
    if depth == len(parts) or not isinstance(node, DictConfig):
        return None
    prefix = ".".join(parts[:depth]) + "." if depth else ""
    name, known = parts[depth], sorted(str(k) for k in node)
    close = difflib.get_close_matches(name, known, n=1)
    elsewhere = _options_with(config_dir, prefix[:-1], name) if prefix else []  # cycle.path on a breakpoints cycle
    return ConfigError(
        f"{prefix}{name}: not a config key"
        + (f" of this {prefix[:-1]}; a key of {', '.join(elsewhere)}" if elsewhere else "")
        + (f" (did you mean {prefix}{close[0]}?)" if close and not elsewhere else "")
        + f"; expected one of {[prefix + k for k in known]}"
    )
