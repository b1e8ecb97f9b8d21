"""Typed configuration: YAML files and dicts turned into dataclasses, with errors that name the key.

Every config in cogtf-bench (town specs in envs/, environment presets, agent configs in agents/) is
a dataclass loaded through :func:`from_mapping`. Unknown keys, wrong types and out-of-range values
raise :class:`ConfigError` naming the dotted key path and what would be valid, so that a typo in a
YAML file never silently falls back to a default.
"""

from __future__ import annotations

import copy
import dataclasses
import types
import typing
from collections.abc import Mapping
from pathlib import Path
from typing import Any, TypeVar

import yaml

T = TypeVar("T")


class ConfigError(ValueError):
    """A configuration value is missing, unknown or of the wrong type; the message names the key."""


def load_yaml(path: str | Path) -> Any:
    """Parse a YAML file, naming the file in any error."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"config file {path} does not exist")
    try:
        with open(path, encoding="utf-8") as handle:
            return yaml.safe_load(handle)
    except yaml.YAMLError as error:
        raise ConfigError(f"{path} is not valid YAML: {error}") from error


def deep_merge(base: Mapping[str, Any], override: Mapping[str, Any]) -> dict[str, Any]:
    """``base`` with ``override`` on top: nested mappings merge key by key, any other value (a
    list included) replaces the base's; a dataclass value is first turned into a mapping. The
    inputs are not modified. The one merge rule of every config (presets, profiles, bases)."""
    merged = copy.deepcopy(dict(base))
    for key, value in override.items():
        if dataclasses.is_dataclass(value) and not isinstance(value, type):
            value = to_mapping(value)
        if isinstance(value, Mapping) and isinstance(merged.get(key), Mapping):
            merged[key] = deep_merge(merged[key], value)
        else:
            merged[key] = copy.deepcopy(value)
    return merged


def profile_section(
    profiles: Any, name: str, where: str, what: str = "profile", choices: Any = None
) -> dict[str, Any]:
    """The section ``name`` of a mapping of named sections (profiles or presets), as a dict.

    The one profile rule: a config file (or a ``profiles`` key) maps names to sections; an
    unknown name is a :class:`ConfigError` listing the names there are. ``choices`` (names that
    must exist, e.g. ``("quick", "paper")``) also rejects names outside it in ``profiles``. A
    section that is null is empty. ``where`` (a file, a key path) prefixes the errors.
    """
    if profiles is None:
        profiles = {}
    if not isinstance(profiles, Mapping):
        raise ConfigError(f"{where}: expected a mapping of {what} names, got {_kind(profiles)}")
    if choices is not None:
        bad = sorted(str(k) for k in profiles if k not in choices)
        if bad:
            raise ConfigError(
                f"{where}: unknown {what}(s) {', '.join(map(repr, bad))}; valid: "
                f"{', '.join(choices)}"
            )
        if name not in choices:
            raise ConfigError(f"unknown {what} {name!r}; choose one of {', '.join(choices)}")
    elif name not in profiles:
        raise ConfigError(
            f"{where}: no {what} {name!r}; available: {', '.join(sorted(map(str, profiles)))}"
        )
    section = profiles.get(name)
    if section is None:
        return {}
    if not isinstance(section, Mapping):
        raise ConfigError(f"{where}: {what} {name!r} must be a mapping, got {_kind(section)}")
    return dict(section)


BASE_KEY = "base"


def load_config_file(path: str | Path) -> Any:
    """A YAML config file with its ``base`` resolved: ``base: shared/x.yaml`` (relative to the
    file's folder) names a file whose mapping is deep-merged under this one's (bases may have
    bases). Files without ``base`` read as :func:`load_yaml` reads them."""
    return _load_with_base(Path(path), ())


def _load_with_base(path: Path, seen: tuple[Path, ...]) -> Any:
    data = load_yaml(path)
    if not isinstance(data, Mapping) or BASE_KEY not in data:
        return data
    base_name = data[BASE_KEY]
    if not isinstance(base_name, str):
        raise ConfigError(f"{path}: base must be a file path, got {_kind(base_name)}")
    base_path = (path.parent / base_name).resolve()
    if base_path in seen or base_path == path.resolve():
        raise ConfigError(f"{path}: base {base_name!r} includes itself")
    base = _load_with_base(base_path, (*seen, path.resolve()))
    if not isinstance(base, Mapping):
        raise ConfigError(f"{base_path} (base of {path}): expected a mapping at the top level")
    return deep_merge(base, {k: v for k, v in data.items() if k != BASE_KEY})


def load_dataclass(cls: type[T], path: str | Path) -> T:
    """Load ``cls`` from a YAML file; errors name the file and the bad key."""
    data = load_yaml(path)
    if data is None:
        data = {}
    return from_mapping(cls, data, where=str(path))


def from_mapping(cls: type[T], data: Any, where: str = "config") -> T:
    """Build dataclass ``cls`` from ``data`` (a mapping), validating keys and types recursively.

    ``where`` prefixes error messages (a file name, or a dotted key path for nested values).
    """
    if not dataclasses.is_dataclass(cls):
        raise TypeError(f"{cls!r} is not a dataclass")
    if isinstance(data, cls):
        return data
    if not isinstance(data, Mapping):
        raise ConfigError(f"{where}: expected a mapping for {cls.__name__}, got {_kind(data)}")
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls) if f.init}
    unknown = sorted(str(k) for k in data if k not in fields)
    if unknown:
        raise ConfigError(
            f"{where}: unknown key(s) {', '.join(repr(k) for k in unknown)} for {cls.__name__}; "
            f"valid keys: {', '.join(sorted(fields))}"
        )
    kwargs = {}
    for name, field in fields.items():
        key_path = f"{where}.{name}"
        if name in data:
            kwargs[name] = _convert(hints[name], data[name], key_path)
        elif field.default is dataclasses.MISSING and field.default_factory is dataclasses.MISSING:
            raise ConfigError(f"{where}: missing required key {name!r} for {cls.__name__}")
    instance = cls(**kwargs)
    validate = getattr(instance, "validate", None)
    if callable(validate):
        try:
            validate()
        except ConfigError as error:
            raise ConfigError(f"{where}: {error}") from None
    return instance


def to_mapping(instance: Any) -> Any:
    """The inverse of :func:`from_mapping`: plain dicts/lists for YAML or JSON output."""
    if dataclasses.is_dataclass(instance) and not isinstance(instance, type):
        return {f.name: to_mapping(getattr(instance, f.name)) for f in dataclasses.fields(instance)}
    if isinstance(instance, list | tuple):
        return [to_mapping(v) for v in instance]
    if isinstance(instance, Mapping):
        return {k: to_mapping(v) for k, v in instance.items()}
    return instance


def _kind(value: Any) -> str:
    return f"{type(value).__name__} {value!r}"


def _convert(hint: Any, value: Any, where: str) -> Any:
    origin = typing.get_origin(hint)
    args = typing.get_args(hint)
    if hint is Any:
        return value
    if origin in (typing.Union, types.UnionType):
        if value is None and type(None) in args:
            return None
        errors = []
        for arg in args:
            if arg is type(None):
                continue
            try:
                return _convert(arg, value, where)
            except ConfigError as error:
                errors.append(str(error))
        raise ConfigError(
            errors[0] if len(errors) == 1 else f"{where}: {_kind(value)} fits none of {args}"
        )
    if origin is typing.Literal:
        if value not in args:
            raise ConfigError(f"{where}: {value!r} is not one of {', '.join(map(repr, args))}")
        return value
    if dataclasses.is_dataclass(hint):
        return from_mapping(hint, value, where)
    if origin in (list, tuple) or hint in (list, tuple):
        if not isinstance(value, list | tuple):
            raise ConfigError(f"{where}: expected a list, got {_kind(value)}")
        if origin is tuple and args and args[-1] is not Ellipsis:
            if len(value) != len(args):
                raise ConfigError(f"{where}: expected {len(args)} values, got {len(value)}")
            return tuple(
                _convert(a, v, f"{where}[{i}]")
                for i, (a, v) in enumerate(zip(args, value, strict=True))
            )
        item = args[0] if args else Any
        items = [_convert(item, v, f"{where}[{i}]") for i, v in enumerate(value)]
        return tuple(items) if origin is tuple else items
    if origin is dict or hint is dict:
        if not isinstance(value, Mapping):
            raise ConfigError(f"{where}: expected a mapping, got {_kind(value)}")
        key_type, value_type = args if args else (Any, Any)
        return {
            _convert(key_type, k, f"{where}[{k!r}]"): _convert(value_type, v, f"{where}.{k}")
            for k, v in value.items()
        }
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ConfigError(f"{where}: expected a number, got {_kind(value)}")
        return float(value)
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{where}: expected an integer, got {_kind(value)}")
        return value
    if hint is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{where}: expected true or false, got {_kind(value)}")
        return value
    if hint is str:
        if not isinstance(value, str):
            raise ConfigError(f"{where}: expected a string, got {_kind(value)}")
        return value
    if isinstance(hint, type) and isinstance(value, hint):
        return value
    raise ConfigError(f"{where}: cannot read {_kind(value)} as {hint}")
