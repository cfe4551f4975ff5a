"""Study files read: ``conf/study/*.yaml`` checked by their mode's schema, then expanded into points.

The points, their checks and their resolution into whole configs are pipelines/studies/study.py; the
sampled designs (Latin hypercube, Sobol', Morris, fixed overrides) pipelines/studies/designs.py.
"""

from __future__ import annotations

import dataclasses
import functools
import os
from typing import Any

from pipelines.core.names import name_problem
from pipelines.studies.study import (
    MAX_STUDY_BYTES,
    Resolver,
    Study,
    StudyError,
    available,
    check_key,
    check_names,
    check_size,
    expand,
    grid_size,
    parse_axis,
    refuse_other_suffixes,
    sweep_settings,
)


def read_study_yaml(path: str, shown: str) -> Any:
    """A study file: at most MAX_STUDY_BYTES, no aliases; errors name it as `shown`."""
    from model.schema import ConfigError, read_yaml

    try:
        return read_yaml(path, shown, max_bytes=MAX_STUDY_BYTES, aliases=False, what="study file")
    except ConfigError as exc:
        raise StudyError(str(exc)) from None


def read_study(path: str, conf_dir: str) -> Study:
    """Read one study file and expand its axes into points, checking it against its mode's schema.

    Its keys, types and ranges are checked by the schema of its mode (pipelines/schemas/study.py), its
    scenario, axes and their values, the point limit and the point ids here; the values against the model
    (a config key that exists, a value in range, a cycle file) when each point is resolved
    (:class:`Resolver`, :func:`load`).

    Parameters
    ----------
    path : str
        The study file, ``conf/study/<name>.yaml``; the study's name is the file's.
    conf_dir : str
        The config folder whose ``scenario/``, groups and ``sweep.yaml`` (the point limit) the study uses.

    Returns
    -------
    Study
        The study's settings and its points, in the order of its axes (a grid) or of its design.

    Raises
    ------
    StudyError
        A study file that cannot be run: the message names the file (relative to ``conf_dir``'s parent,
        ``conf/study/<name>.yaml``) and the key.

    Examples
    --------
    >>> import os
    >>> from pipelines.core.checkout import ROOT
    >>> conf = os.path.join(ROOT, "conf")
    >>> study = read_study(os.path.join(conf, "study", "gear_ratio.yaml"), conf)
    >>> study.name, study.path, study.scenario, study.mode, study.axes
    ('gear_ratio', 'conf/study/gear_ratio.yaml', 'endurance_4h', 'product', {'driveline.gear_ratio': [6, 7, 8, 9, 10]})
    >>> [p.id for p in study.points][:2], study.points[0].values
    (['driveline.gear_ratio=6', 'driveline.gear_ratio=7'], {'driveline.gear_ratio': 6})

    A bad file is refused, naming the key:

    >>> import pathlib, tempfile
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     bad = pathlib.Path(tmp, "bad.yaml")
    ...     _ = bad.write_text("{mode: grid, axes: {vehicle.mass_kg: [240, 300]}}")
    ...     read_study(str(bad), conf)
    Traceback (most recent call last):
    ...
    pipelines.studies.study.StudyError: .../bad.yaml: mode='grid': expected one of ['product', 'zip', ...]
    """
    from model.schema import ConfigError
    from pipelines.schemas import study as study_schema
    from pipelines.studies import designs  # designs: sampled modes, fixed and sensitivity

    name = os.path.splitext(os.path.basename(path))[0]
    shown = os.path.relpath(path, os.path.dirname(os.path.abspath(conf_dir)))  # "conf/study/x.yaml" in messages
    doc = read_study_yaml(path, shown)
    path = shown
    problem = name_problem(name)
    if problem:
        raise StudyError(f"{path}: {problem}")
    try:
        spec = study_schema.read(doc, path)
    except ConfigError as exc:
        raise StudyError(str(exc)) from None
    scenarios = available(conf_dir, "scenario")
    if spec.scenario not in scenarios:
        raise StudyError(f"{path}: scenario={spec.scenario!r} is not in conf/scenario/; expected one of {scenarios}")
    dt = spec.timeseries_dt_s
    if dt is not None and spec.outputs == "summary":
        raise StudyError(
            f"{path}: timeseries_dt_s={dt!r}: applies to written timeseries; expected "
            "outputs: timeseries or cells with it"
        )
    limit = sweep_settings(conf_dir)["max_points"]
    sampled = designs.read(path, spec, conf_dir)
    if sampled.design is not None:
        axes, points = sampled.axes, list(sampled.points)
        check_size(path, len(points), spec.max_points, limit)
    else:
        for key in spec.axes:
            check_key(path, str(key))
        # one axis above the limit puts the grid above it, in either mode
        count_check = functools.partial(check_size, path, max_points=spec.max_points, limit=limit)
        axes = {str(k): parse_axis(path, str(k), v, count_check) for k, v in spec.axes.items()}
        check_size(path, grid_size(axes, spec.mode), spec.max_points, limit)
        points = expand(axes, spec.mode, path)
    check_names(name, path, points)
    figure_columns = _columns(path, "figure_columns", spec.figure_columns)
    if figure_columns is None and sampled.design is not None and sampled.design.outputs:
        figure_columns = tuple(sampled.design.outputs)  # a sensitivity study draws what it asked about
    table_columns = _columns(path, "table_columns", spec.table_columns)
    extra_figures = _extra_figures(path, list(spec.extra_figures), spec.outputs)
    return Study(
        name=name,
        path=path,
        description=spec.description or name,
        scenario=spec.scenario,
        mode=spec.mode,
        axes=axes,
        points=tuple(points),
        outputs=spec.outputs,
        timeseries_dt_s=dt,
        batch_size=spec.batch_size,
        max_points=spec.max_points,
        fixed=sampled.fixed,
        design=sampled.design,
        in_report=sampled.in_report,
        figure_columns=figure_columns,
        table_columns=table_columns,
        extra_figures=extra_figures,
        resources={k: v for k, v in dataclasses.asdict(spec.resources).items() if v is not None},
    )


def _extra_figures(path: str, kinds: list[str], outputs: str) -> tuple[str, ...]:
    """A study's extra_figures: each a kind of study_schema.EXTRA_FIGURES, once, on written timeseries."""
    from pipelines.schemas.study import EXTRA_FIGURES

    for i, kind in enumerate(kinds):
        if kind not in EXTRA_FIGURES:
            raise StudyError(f"{path}: extra_figures.{i}={kind!r}: expected one of {list(EXTRA_FIGURES)}")
    if len(set(kinds)) != len(kinds):
        raise StudyError(f"{path}: extra_figures={kinds!r}: expected each figure once")
    if kinds and outputs == "summary":
        raise StudyError(
            f"{path}: extra_figures={kinds!r}: drawn from the points' timeseries; expected outputs: timeseries "
            "(or cells) with them"
        )
    return tuple(kinds)


def _columns(path: str, key: str, columns: list[str] | None) -> tuple[str, ...] | None:
    """A study's own figure_columns or table_columns: summary column names, each once, at least one."""
    if columns is None:
        return None
    if not columns or len(set(columns)) != len(columns) or not all(isinstance(c, str) and c for c in columns):
        raise StudyError(
            f"{path}: {key}={list(columns)!r}: expected a list of summary columns, each once, e.g. "
            "[time_to_45_72m_s, energy_kwh]"
        )
    return tuple(columns)


def load(conf_dir: str) -> tuple[dict[str, Study], dict[str, dict[str, str]]]:
    """Read every study of ``conf_dir/study/`` and resolve the config of each of its points.

    Every point is composed and checked against the model's schema, so a bad value stops here, before
    anything runs. (The workflow composes lazily instead, a study when its first job is planned:
    ``pipelines/planning/plan.py``.)

    Parameters
    ----------
    conf_dir : str
        The config folder: its ``study/*.yaml``, scenarios, groups and ``sweep.yaml``.

    Returns
    -------
    studies : dict of str to Study
        Each study by name, in file name order.
    configs : dict of str to dict of str to str
        For each study, each point's id to its whole resolved config, as YAML text.

    Raises
    ------
    StudyError
        On the first bad study file or point, naming the file and the key.

    Examples
    --------
    >>> import os, shutil, tempfile
    >>> from pipelines.core.checkout import ROOT
    >>> with tempfile.TemporaryDirectory() as tmp:   # a conf/ holding one study
    ...     conf = shutil.copytree(os.path.join(ROOT, "conf"), os.path.join(tmp, "conf"))
    ...     for name in os.listdir(os.path.join(conf, "study")):
    ...         if name != "vehicle_mass.yaml":
    ...             os.remove(os.path.join(conf, "study", name))
    ...     studies, configs = load(conf)
    >>> list(studies), list(configs["vehicle_mass"])
    (['vehicle_mass'], ['vehicle.mass_kg=240', 'vehicle.mass_kg=255', 'vehicle.mass_kg=270', 'vehicle.mass_kg=285',
     'vehicle.mass_kg=300'])
    >>> "mass_kg: 285" in configs["vehicle_mass"]["vehicle.mass_kg=285"]
    True
    """
    folder = os.path.join(conf_dir, "study")
    refuse_other_suffixes(conf_dir)
    names = available(conf_dir, "study")
    resolver = Resolver(conf_dir)
    studies, configs = {}, {}
    for name in names:
        study = read_study(os.path.join(folder, f"{name}.yaml"), conf_dir)
        studies[name] = study
        configs[name] = {p.id: resolver.yaml(study, p) for p in study.points}
    return studies, configs
