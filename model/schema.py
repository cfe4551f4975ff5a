"""One way to read and check every YAML file of ``conf/``: schemas as dataclasses.

A schema is a dataclass whose fields are made with :func:`schema_field` (a default) or
:func:`required` (no default: the YAML must give it). The dataclasses hold
the *shape* (every key, its type, its range, in field metadata); the YAML
files hold the *values*. The same three steps check every file:

1. :func:`read_yaml` parses it (the only function that reads YAML here; a
   syntax error names the file);
2. OmegaConf merges it onto the schema (``OmegaConf.structured``), which
   enforces types; a key the schema lacks is refused first, with the keys
   it has there and a did-you-mean (:func:`refuse_unknown_keys`);
3. :func:`check` walks the typed object and enforces the bounds of each
   field's metadata (gt, ge, lt, le, choices, numbers).

:func:`load_yaml` does the three for a file and raises :class:`ConfigError`
naming the file, the key, the value and what was expected. The model's
groups (``model/config.py``) are composed by Hydra on the same schemas and
checked by the same walker; the pipeline's files (``conf/published.yaml``,
``report.yaml``, ``repro.yaml``, ``sweep.yaml``, ``pipelines/schemas/settings.py``)
are loaded with :func:`load_yaml` when the Snakefile is parsed.

**One source for each default.** A field whose value a YAML of ``conf/``
gives is :func:`required` (``MISSING``): deleting its line is an error naming
the key, never a silent fallback to a value written here too. A field keeps
a default only if no file of ``conf/`` sets it and the default is what
leaving it out means: "not used" (``None``, an empty list), "no spread"
(0), or a file format's conventional column name. So no default here equals
a value that a file of ``conf/`` also sets.
"""

from __future__ import annotations

import copy
import dataclasses
import difflib
import functools
import math
import os
import typing
from dataclasses import field
from typing import Any

from omegaconf import MISSING, DictConfig, ListConfig, OmegaConf

__all__ = [
    "MISSING",
    "ConfigError",
    "schema_field",
    "required",
    "check",
    "check_bounds",
    "refuse_unknown_keys",
    "refuse_option_keys",
    "refuse_interpolations",
    "read_yaml",
    "load_yaml",
    "typed",
    "check_partial",
    "plain",
    "shown_path",
]


class ConfigError(ValueError):
    """A configuration value that cannot be used; the message names the key, the value and what was expected."""


ConfigError.__module__ = "model"  # its public name, model.ConfigError, in tracebacks and doctests


def schema_field(default: Any, doc: str, **bounds: Any) -> Any:
    """A schema field with a default, a docstring and optional bounds.

    bounds: gt, ge, lt, le (numbers), choices (sequence), numbers (every item of a list is a number);
    why: text added to a refusal of a bound, the reason for it.
    """
    meta = {"doc": doc, **bounds}
    if isinstance(default, (list, dict)):
        return field(default_factory=lambda: default.copy(), metadata=meta)
    if dataclasses.is_dataclass(default) and isinstance(default, type):
        return field(default_factory=default, metadata=meta)
    return field(default=default, metadata=meta)


def required(doc: str, **bounds: Any) -> Any:
    """A schema field without a default: the YAML gives it, or it is an error naming the key."""
    return field(default=MISSING, metadata={"doc": doc, **bounds})


# --------------------------------------------------------------------------
# bounds


def check_bounds(value: Any, key: str, meta: dict) -> None:
    """One value against its field's bounds; ConfigError names the key, the value and the bound."""
    if "choices" in meta and value not in meta["choices"]:
        raise ConfigError(f"{key}={value!r}: expected one of {list(meta['choices'])}")
    if meta.get("numbers") and isinstance(value, (list, tuple)):
        for v in value:
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise ConfigError(f"{key}={list(value)!r}: expected numbers, found {v!r}")
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return
    if isinstance(value, float) and not math.isfinite(value):
        raise ConfigError(f"{key}={value!r}: expected a finite number")
    for op, test, word in (
        ("gt", lambda v, b: v > b, ">"),
        ("ge", lambda v, b: v >= b, ">="),
        ("lt", lambda v, b: v < b, "<"),
        ("le", lambda v, b: v <= b, "<="),
    ):
        if op in meta and not test(value, meta[op]):
            why = f" ({meta['why']})" if meta.get("why") else ""
            raise ConfigError(f"{key}={value!r}: expected a value {word} {meta[op]}{why}")


def check(obj: Any, prefix: str = "") -> None:
    """Every field of a schema object (and of the schemas nested in it, in lists and dicts) within its bounds."""
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        key = f"{prefix}{f.name}"
        if dataclasses.is_dataclass(value):
            check(value, key + ".")
            continue
        check_bounds(value, key, f.metadata)
        items = value.items() if isinstance(value, dict) else enumerate(value) if isinstance(value, list) else ()
        # a mapping's numbers (a name -> a value) each within the field's numeric bounds
        numeric = (
            {b: f.metadata[b] for b in ("gt", "ge", "lt", "le") if b in f.metadata} if isinstance(value, dict) else {}
        )
        for k, item in items:
            if dataclasses.is_dataclass(item):
                check(item, f"{key}.{k}.")
            elif numeric:
                check_bounds(item, f"{key}.{k}", {**numeric, "why": f.metadata.get("why")})


# --------------------------------------------------------------------------
# unknown keys


def _field_types(schema: type) -> dict:
    return typing.get_type_hints(schema)


def _nested(annotation: Any) -> tuple[str, Any]:
    """('schema', cls) for a dataclass type, ('list'|'dict', item schema) for containers of one, else ('', None)."""
    origin, args = typing.get_origin(annotation), typing.get_args(annotation)
    if origin is typing.Union:  # Optional[X]
        args = tuple(a for a in args if a is not type(None))
        return _nested(args[0]) if len(args) == 1 else ("", None)
    if dataclasses.is_dataclass(annotation):
        return "schema", annotation
    if origin in (list, list) and args and dataclasses.is_dataclass(args[0]):
        return "list", args[0]
    if origin in (dict, dict) and len(args) == 2 and dataclasses.is_dataclass(args[1]):
        return "dict", args[1]
    return "", None


# Schemas with options (model/config.py OPTIONS): base schema -> (discriminating key, {value: option's schema}).
OPTION_SCHEMAS: dict = {}


def option_schema(node: Any, schema: type) -> type:
    """The schema that judges `node`: the subclass it is typed by already, or its option's by the key's value."""
    if isinstance(node, DictConfig) and OmegaConf.get_type(node) is not None:
        typed = OmegaConf.get_type(node)
        if dataclasses.is_dataclass(typed) and issubclass(typed, schema):
            return typed
    if schema in OPTION_SCHEMAS:
        key, options = OPTION_SCHEMAS[schema]
        try:
            value = node.get(key)
        except Exception:
            value = None
        if isinstance(value, str) and value in options:
            return options[value]
    return schema


def unknown_keys(node: Any, schema: type, prefix: str = "") -> list[tuple]:
    """(key, keys the schema has there) for each key of `node` unknown to `schema`, nested schemas included.

    A node of a schema with options (OPTION_SCHEMAS) is judged by its option's
    schema, e.g. a motor's loss model.
    """
    schema = option_schema(node, schema)
    hints = _field_types(schema)
    known = sorted(f.name for f in dataclasses.fields(schema))
    out = []
    for key in list(node.keys()):
        if key not in known:
            out.append((f"{prefix}{key}", known))
            continue
        kind, sub = _nested(hints[key])
        value = node[key] if isinstance(node, DictConfig) else node.get(key)
        if kind == "schema" and (OmegaConf.is_dict(value) or isinstance(value, dict)):
            out.extend(unknown_keys(value, sub, f"{prefix}{key}."))
        elif kind == "list" and (OmegaConf.is_list(value) or isinstance(value, list)):
            for i, item in enumerate(value):
                if OmegaConf.is_dict(item) or isinstance(item, dict):
                    out.extend(unknown_keys(item, sub, f"{prefix}{key}.{i}."))
        elif kind == "dict" and (OmegaConf.is_dict(value) or isinstance(value, dict)):
            for k in value:
                item = value[k]
                if OmegaConf.is_dict(item) or isinstance(item, dict):
                    out.extend(unknown_keys(item, sub, f"{prefix}{key}.{k}."))
    return out


def refuse_unknown_keys(node: Any, schema: type, where: str = "") -> None:
    """ConfigError for the first key of `node` that `schema` lacks: the keys it has there and a did-you-mean.

    Hydra's `+key=value` adds keys that the schema lacks, and OmegaConf drops
    them without a word when it builds the dataclasses, so a typo would run.
    """
    unknown = unknown_keys(node, schema)
    if unknown:
        key, known = unknown[0]
        section, _, name = str(key).rpartition(".")
        close = difflib.get_close_matches(str(name), known, n=1)
        hint = f" (did you mean {section + '.' if section else ''}{close[0]}?)" if close else ""
        raise ConfigError(
            f"{where}{key}: not a config key{hint}; expected one of "
            f"{[f'{section}.{k}' if section else k for k in known]}"
        )


def _first_line(schema: type) -> str:
    return (schema.__doc__ or "").strip().splitlines()[0].rstrip(".") if schema.__doc__ else ""


def refuse_option_keys(node: Any, chosen: str, options: dict, key: str, where: str = "", prefix: str = "") -> None:
    """ConfigError for a key of `node` that the chosen option's schema lacks but another option's has.

    ``options`` maps each value of the discriminating ``key`` (a study's
    ``mode``, a block's ``method``) to its schema; the message names the
    chosen option, what it is (its schema's first docstring line), the options
    the key belongs to, and the keys the chosen one has. A key that a nested
    schema of the chosen one has (``sensitivity.n`` for ``n``) is suggested.
    """
    schema = options[chosen]
    known = sorted(f.name for f in dataclasses.fields(schema))
    for name in list(node.keys()):
        if name in known:
            continue
        owners = [value for value, other in options.items() if name in {f.name for f in dataclasses.fields(other)}]
        if not owners:
            continue
        hints = _field_types(schema)
        nested = [
            f"{prefix}{k}.{name}"
            for k in known
            if (sub := _nested(hints[k])[1]) is not None
            and _nested(hints[k])[0] == "schema"
            and name in {f.name for f in dataclasses.fields(sub)}
        ]
        what = _first_line(schema)
        raise ConfigError(
            f"{where}{prefix}{name}: {key} {chosen}{' ' + what if what else ''}; {name} is a key of "
            f"{key} {', '.join(dict.fromkeys(owners))}"
            + (f" (did you mean {nested[0]}?)" if nested else "")
            + f"; expected one of {[prefix + k for k in known]}"
        )


LITERAL_WHY = "a resolver such as oc.env or now would make a result depend on the machine or the hour, not on conf/"


def refuse_interpolations(doc: Any, where: str = "", prefix: str = "") -> None:
    """ConfigError for the first text value of `doc` (raw YAML data) with a ``${...}`` interpolation.

    For files whose values must be literal: OmegaConf would resolve an
    interpolation while it types the file, ``${now:...}`` into the hour.
    """
    items = doc.items() if isinstance(doc, dict) else enumerate(doc) if isinstance(doc, list) else ()
    for k, value in items:
        key = f"{prefix}{k}" if isinstance(doc, dict) else prefix.rstrip(".")  # a list's items: named by its key
        if isinstance(value, str) and "${" in value:
            raise ConfigError(
                f"{where}{key}: value {value!r} is an interpolation; expected a literal value ({LITERAL_WHY})"
            )
        refuse_interpolations(value, where, key + ".")


# --------------------------------------------------------------------------
# reading


def shown_path(path: str) -> str:
    """A conf/ file as messages name it: conf/<...>.yaml from the conf folder's parent."""
    path = os.path.abspath(path)
    parts = path.split(os.sep)
    for i in range(len(parts) - 2, -1, -1):
        if parts[i] == "conf" or os.path.isfile(os.path.join(os.sep.join(parts[: i + 1]), "config.yaml")):
            return os.path.join(*parts[i:])
    return path


def read_text(path: str, shown: str | None = None) -> str:
    """A conf/ file's text, decoded as UTF-8 whatever the locale; ConfigError naming the first byte that is not."""
    with open(path, "rb") as fh:
        data = fh.read()
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        column = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        raise ConfigError(
            f"{shown or path}: byte {exc.start} (line {line}, column {column}) is 0x{data[exc.start]:02x}, not "
            "UTF-8; expected a UTF-8 text file (save it as UTF-8)"
        ) from None


def check_encoding(conf_dir: str) -> None:
    """Every YAML file of a conf/ tree is UTF-8: Hydra reads the group files itself, and its UnicodeDecodeError
    names no file."""
    for root, dirs, files in os.walk(conf_dir):
        dirs.sort()
        for name in sorted(files):
            if name.endswith((".yaml", ".yml")):
                path = os.path.join(root, name)
                read_text(path, shown_path(path))


def read_yaml(
    path: str, shown: str | None = None, max_bytes: int | None = None, aliases: bool = True, what: str = "file"
) -> Any:
    """The data of one YAML file, parsed safely: the one place YAML is read.

    ``max_bytes`` refuses a bigger file, ``aliases=False`` any YAML alias
    (ten nested aliases of ten items expand a few lines into 10^10 values).
    Errors (ConfigError) name the file as ``shown`` (default: the path).
    """
    import yaml

    shown = shown or path
    if max_bytes is not None:
        size = os.path.getsize(path)
        if size > max_bytes:
            raise ConfigError(f"{shown}: {size} bytes; expected a {what} of at most {max_bytes // 1024} KiB")

    # libyaml's parser where PyYAML has it (ten times the pure-Python one's speed: a no-op call reads
    # every run's config); the alias check below hooks the composer, which only the pure-Python one runs
    fast = getattr(yaml, "CSafeLoader", yaml.SafeLoader) if aliases else yaml.SafeLoader

    class UniqueKeys(fast):
        """A key given twice in one mapping is an error: YAML would keep the last value without a word."""

        def construct_mapping(self, node, deep=False):
            seen: dict = {}
            for key_node, _ in node.value:
                key = self.construct_object(key_node, deep=True)
                try:
                    again = key in seen
                except TypeError:  # an unhashable key: SafeLoader names it below
                    continue
                if again:
                    raise ConfigError(
                        f"{shown}: line {key_node.start_mark.line + 1}: key {key!r} given again (first at line "
                        f"{seen[key]}); expected each key once in a mapping"
                    )
                seen[key] = key_node.start_mark.line + 1
            return super().construct_mapping(node, deep=deep)

    class NoAliases(UniqueKeys):
        def compose_node(self, parent, index):
            if self.check_event(yaml.AliasEvent):
                event = self.peek_event()
                raise ConfigError(
                    f"{shown}: line {event.start_mark.line + 1}: alias *{event.anchor}; expected "
                    f"no YAML aliases in a {what} (write the values out)"
                )
            return super().compose_node(parent, index)

    text = read_text(path, shown)
    key = (text, aliases)
    if key in _PARSED:
        return copy.deepcopy(_PARSED[key])
    try:
        data = yaml.load(text, Loader=UniqueKeys if aliases else NoAliases)
    except yaml.YAMLError as exc:
        raise ConfigError(f"{shown}: not valid YAML ({exc})") from None
    _remember(_PARSED, key, data)
    return copy.deepcopy(data)


# What a file's text parses to, and what a file's data checks to, kept per process: the planner and the tests read
# the same few dozen files of conf/ many times over (every study reads conf/sweep.yaml; every test's copy of conf/
# is the same text but for one edit), and OmegaConf's check is most of a file's time. Keyed by the text or the data
# itself, never by path or time, so an edited file is read afresh; only successes are kept, so an error is raised
# every time; callers get copies, so none can change what the next one gets.
_PARSED: dict[tuple, Any] = {}
_TYPED: dict[tuple, Any] = {}
_PASSED: dict[tuple, bool] = {}  # the partial files that checked (check_partial)
_KEPT_MAX = 1024  # entries of each: the paper's conf/ is about 200 files; a bound for a process that reads thousands


def _remember(kept: dict[tuple, Any], key: tuple, value: Any) -> None:
    if len(kept) >= _KEPT_MAX:
        kept.clear()
    kept[key] = value


def _value_at(doc: Any, key: str) -> Any:
    node = doc
    for part in str(key).split("."):
        if isinstance(node, dict):
            node = node.get(part, node.get(int(part)) if part.lstrip("-").isdigit() else None)
        elif isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        else:
            return None
    return node


def _doc_of(schema: type, key: str) -> str:
    """The field's docstring of a dotted key, for a "missing" message."""
    cls = schema
    meta = {}
    for part in str(key).split("."):
        if cls is None or not dataclasses.is_dataclass(cls):
            return ""
        fields = {f.name: f for f in dataclasses.fields(cls)}
        if part not in fields:
            return ""
        meta = fields[part].metadata
        kind, cls = _nested(_field_types(cls)[part])
    return meta.get("doc", "")


def _locate(doc: Any, schema: type, prefix: str) -> tuple[str, str] | None:
    """(full key, message) of the first value of `doc` that its schema refuses, drilling into lists and dicts.

    OmegaConf names a bad value inside a list of schemas by its own key only
    (``paper``, not ``headline.0.paper``); this finds the whole path.
    """
    from omegaconf.errors import MissingMandatoryValue, OmegaConfBaseException

    hints = _field_types(schema)
    for f in dataclasses.fields(schema):
        if not isinstance(doc, dict) or f.name not in doc:
            continue
        value, key = doc[f.name], f"{prefix}{f.name}"
        kind, sub = _nested(hints[f.name])
        if kind == "schema" and isinstance(value, dict):
            found = _locate(value, sub, key + ".")
        elif kind == "list" and isinstance(value, list):
            found = next((r for i, v in enumerate(value) if (r := _locate(v, sub, f"{key}.{i}."))), None)
        elif kind == "dict" and isinstance(value, dict):
            found = next((r for k, v in value.items() if (r := _locate(v, sub, f"{key}.{k}."))), None)
        else:
            found = None
            try:
                node = structured(schema)
                node[f.name] = value
            except MissingMandatoryValue:
                pass
            except OmegaConfBaseException as exc:
                found = (key, str(getattr(exc, "msg", "") or exc).splitlines()[0])
        if found:
            return found
    return None


@functools.cache
def _template(schema: type) -> DictConfig:
    return OmegaConf.structured(schema)


def structured(schema: type) -> DictConfig:
    """``OmegaConf.structured(schema)`` of a schema class: a deep copy of one made once per class (making it
    from the dataclass is most of the time a file's check takes, and a class's fields do not change)."""
    return copy.deepcopy(_template(schema))


def typed(doc: Any, schema: type, shown: str) -> Any:
    """Data of a file as a checked schema object; ConfigError names `shown`, the key, the value and the expectation."""
    from omegaconf.errors import MissingMandatoryValue, OmegaConfBaseException

    if not isinstance(doc, dict):
        raise ConfigError(
            f"{shown}: {type(doc).__name__} {doc!r}: expected a mapping with keys "
            f"{[f.name for f in dataclasses.fields(schema)]}"
        )
    key = (schema, shown, repr(doc))
    if key in _TYPED:
        return copy.deepcopy(_TYPED[key])
    refuse_unknown_keys(doc, schema, f"{shown}: ")
    try:
        obj = OmegaConf.to_object(OmegaConf.merge(structured(schema), doc))
    except MissingMandatoryValue as exc:
        doc_text = _doc_of(schema, exc.full_key)
        raise ConfigError(
            f"{shown}: {exc.full_key} is missing; expected a value" + (f": {doc_text}" if doc_text else "")
        ) from None
    except OmegaConfBaseException as exc:
        key, msg = _locate(doc, schema, "") or (
            getattr(exc, "full_key", "") or "?",
            str(getattr(exc, "msg", "") or exc).splitlines()[0],
        )
        raise ConfigError(f"{shown}: {key}={_value_at(doc, key)!r}: {msg}") from None
    try:
        check(obj)
    except ConfigError as exc:
        raise ConfigError(f"{shown}: {exc}") from None
    _remember(_TYPED, key, obj)
    return copy.deepcopy(obj)


def _structured(doc: dict, schema: type) -> Any:
    """`schema` as a structured config, each nested node of a schema with options typed by the option `doc` names,
    at any depth (``battery.estimator`` inside ``battery``)."""
    cls = option_schema(doc, schema)
    node = structured(cls)
    hints = _field_types(cls)
    for name, value in doc.items():
        if name in hints and isinstance(value, dict):
            kind, sub = _nested(hints[name])
            if kind == "schema" and _has_options(value, sub):
                node[name] = _structured(value, sub)
    return node


def _has_options(doc: dict, schema: type) -> bool:
    """Whether `doc` (data of a `schema` node) names an option of a schema with options, itself or deeper."""
    if option_schema(doc, schema) is not schema:
        return True
    hints = _field_types(schema)
    return any(
        _has_options(value, sub)
        for name, value in doc.items()
        if name in hints and isinstance(value, dict)
        for kind, sub in [_nested(hints[name])]
        if kind == "schema"
    )


def check_partial(doc: Any, schema: type, shown: str) -> None:
    """Data of a file that sets some keys of `schema` (a Hydra file merged onto the config, e.g. a scenario).

    Its keys must be the schema's (did-you-mean), its values of their field's
    type and within its bounds; the keys it leaves out are not asked for.
    """
    from omegaconf.errors import OmegaConfBaseException

    if not isinstance(doc, dict):
        raise ConfigError(
            f"{shown}: {type(doc).__name__} {doc!r}: expected a mapping with keys "
            f"{[f.name for f in dataclasses.fields(schema)]}"
        )
    key = (schema, shown, repr(doc))
    if key in _PASSED:
        return
    refuse_unknown_keys(doc, schema, f"{shown}: ")
    try:
        OmegaConf.merge(_structured(doc, schema), doc)
    except OmegaConfBaseException as exc:
        key, msg = _locate(doc, schema, "") or (
            getattr(exc, "full_key", "") or "?",
            str(getattr(exc, "msg", "") or exc).splitlines()[0],
        )
        raise ConfigError(f"{shown}: {key}={_value_at(doc, key)!r}: {msg}") from None

    def walk(node: dict, cls: type, prefix: str) -> None:
        cls = option_schema(node, cls)
        fields = {f.name: f for f in dataclasses.fields(cls)}
        hints = _field_types(cls)
        for name, value in node.items():
            if name not in fields:
                continue
            kind, sub = _nested(hints[name])
            if kind == "schema" and isinstance(value, dict):
                walk(value, sub, f"{prefix}{name}.")
            else:
                check_bounds(value, f"{prefix}{name}", fields[name].metadata)

    try:
        walk(doc, schema, "")
    except ConfigError as exc:
        raise ConfigError(f"{shown}: {exc}") from None
    _remember(_PASSED, key, True)


def load_yaml(path: str, schema: type, shown: str | None = None, **read: Any) -> Any:
    """One YAML file of conf/ as a checked instance of its schema (a dataclass); ConfigError names the file.

    ``read`` goes to :func:`read_yaml` (max_bytes, aliases).
    """
    shown = shown or shown_path(path)
    if not os.path.isfile(path):
        raise ConfigError(
            f"{shown}: no such file; expected a YAML file of keys {[f.name for f in dataclasses.fields(schema)]}"
        )
    return typed(read_yaml(path, shown, **read), schema, shown)


def plain(obj: Any) -> Any:
    """A schema object as plain dicts and lists, leaving out the optional keys that are unset (None by default).

    What a reader of the file as written would see: a key the file does not
    give and whose default is None is absent, not None.
    """
    if dataclasses.is_dataclass(obj):
        out = {}
        for f in dataclasses.fields(obj):
            value = getattr(obj, f.name)
            if value is None and f.default is None:
                continue
            out[f.name] = plain(value)
        return out
    if isinstance(obj, dict):
        return {k: plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple, ListConfig)):
        return [plain(v) for v in obj]
    return obj
