"""One way to read a YAML settings file into a strict pydantic model.

Every loader (mission, contract, agents, perception, benchmark) reports a missing file, a YAML
syntax error (with its line) and a schema error (with the key path, e.g. ``motion.speed_m_s``) as
the same kind of `ConfigError`, so a user fixes any settings file the same way.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ValidationError

from worlds_flow.errors import ConfigError

M = TypeVar("M", bound=BaseModel)


def read_yaml(path: str | Path, *, example: str) -> Any:
    """The parsed document of ``path``; ``example`` names a file to copy when it is missing."""
    p = Path(path)
    if not p.is_file():
        raise ConfigError(f"config file {str(p)!r} not found", where="CONFIG",
                          fix=f"pass an existing YAML file such as {example}")
    try:
        return yaml.safe_load(p.read_text(encoding="utf-8"))
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        raise ConfigError(
            f"not valid YAML: {getattr(e, 'problem', None) or e}",
            where=f"{p}:{mark.line + 1}" if mark is not None else str(p),
            fix="fix the YAML syntax at that line",
        ) from None


def validation_error(e: ValidationError, *, where: str, prefix: str = "", fix: str) -> ConfigError:
    """A pydantic error as one ConfigError: the first offending key path in ``where``, the others
    listed in the message."""
    found = []
    for err in e.errors():
        loc = ".".join(str(x) for x in err["loc"] if not str(x).startswith("function-"))
        found.append((".".join(p for p in (prefix, loc) if p) or "(top level)", err["msg"]))
    (key, msg), rest = found[0], found[1:]
    what = msg + "".join(f"\n  also {k}: {m}" for k, m in rest)
    return ConfigError(what, where=f"{where}: {key}", fix=fix)


def load_model(path: str | Path, model: type[M], *, section: str | None = None,
               example: str) -> M:
    """``model`` from a YAML file holding its fields (optionally under one key ``section``)."""
    doc = read_yaml(path, example=example)
    if doc is None:
        doc = {}
    prefix = ""
    if section and isinstance(doc, dict) and set(doc) == {section}:
        doc, prefix = doc[section], section
    if not isinstance(doc, dict):
        raise ConfigError(f"expected a mapping of {model.__name__} fields, got "
                          f"{type(doc).__name__}", where=str(path), fix=f"see {example}")
    try:
        return model.model_validate(doc)
    except ValidationError as e:
        raise validation_error(e, where=str(path), prefix=prefix,
                               fix=f"see {example} for the keys and their defaults") from None
