"""One way to read YAML in the project (settings files, episode files, ``--set`` values), bounded.

Every loader (mission, contract, agents, perception, benchmark, episodes) reports a missing file, a
YAML syntax error (with its line) and a schema error (with the key path, e.g. ``motion.speed_m_s``)
as the same kind of `ConfigError`, so a user fixes any settings file the same way.

The parser is PyYAML's safe loader with bounds checked while the document is composed, before
anything is built: file size, nesting depth, alias count, and the size the document would have with
every alias expanded (a 400-byte "billion laughs" file expands to ~10^9 nodes in json/pydantic). An
alias that refers to its own enclosing node (``a: &x [*x]``) is refused rather than recursing.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ValidationError

from worlds_flow.errors import ConfigError

M = TypeVar("M", bound=BaseModel)


MAX_BYTES = 8 * 1024 * 1024  # settings and episode files are kilobytes; 8 MiB is generous
MAX_DEPTH = 64
MAX_ALIASES = 1000
MAX_EXPANDED_NODES = 1_000_000


class _BoundedLoader(yaml.SafeLoader):
    """SafeLoader that counts depth and aliases while composing, and refuses cycles."""

    def __init__(self, stream: str) -> None:
        super().__init__(stream)
        self._depth = 0
        self._aliases = 0
        self._open: list[str] = []  # anchors of the collections still being composed

    def compose_node(self, parent: Any, index: Any) -> Any:
        event = self.peek_event()
        if isinstance(event, yaml.AliasEvent):
            self._aliases += 1
            if self._aliases > MAX_ALIASES:
                raise _Bound(f"more than {MAX_ALIASES} aliases", event.start_mark)
            if event.anchor in self._open:
                raise _Bound(f"alias *{event.anchor} refers to a node that contains it "
                             "(a self-referencing alias)", event.start_mark)
            return super().compose_node(parent, index)
        self._depth += 1
        if self._depth > MAX_DEPTH:
            raise _Bound(f"nesting deeper than {MAX_DEPTH} levels", event.start_mark)
        anchor = getattr(event, "anchor", None)
        self._open.append(anchor)
        try:
            return super().compose_node(parent, index)
        finally:
            self._open.pop()
            self._depth -= 1


class _Bound(yaml.YAMLError):
    def __init__(self, problem: str, mark: Any) -> None:
        super().__init__(problem)
        self.problem = problem
        self.problem_mark = mark


def _expanded_size(node: yaml.Node) -> int:
    """Nodes the document has with every alias expanded (memoised per shared node)."""
    memo: dict[int, int] = {}

    def size(n: yaml.Node) -> int:
        k = id(n)
        if k in memo:
            return memo[k]
        if isinstance(n, yaml.SequenceNode):
            total = 1 + sum(size(c) for c in n.value)
        elif isinstance(n, yaml.MappingNode):
            total = 1 + sum(size(a) + size(b) for a, b in n.value)
        else:
            total = 1
        memo[k] = min(total, MAX_EXPANDED_NODES + 1)
        return memo[k]

    return size(node)


def parse_yaml(text: str, *, where: str, file: bool = False) -> Any:
    """One YAML document from ``text`` with the bounds above; errors are ConfigErrors naming
    ``where`` (a ``file``, then with the line, or an argument such as ``--set flow.seed``)."""
    if len(text) > MAX_BYTES:
        raise ConfigError(f"YAML document of {len(text)} bytes is over the {MAX_BYTES}-byte limit",
                          where=where, fix="settings files are small: check the file")
    loader = _BoundedLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        n = _expanded_size(node)
        if n > MAX_EXPANDED_NODES:
            raise _Bound(f"aliases expand the document to over {MAX_EXPANDED_NODES} nodes "
                         "(an alias bomb?)", node.start_mark)
        return loader.construct_document(node)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        raise ConfigError(
            f"not valid YAML: {getattr(e, 'problem', None) or e}",
            where=f"{where}:{mark.line + 1}" if mark is not None and file else where,
            fix="fix the YAML at that line (plain data only: no alias bombs or "
            "self-references)",
        ) from None
    except RecursionError:
        raise ConfigError("YAML nesting too deep to read", where=where,
                          fix=f"keep nesting under {MAX_DEPTH} levels") from None
    finally:
        loader.dispose()


def read_yaml(path: str | Path, *, example: str) -> Any:
    """The parsed document of ``path``; ``example`` names a file to copy when it is missing."""
    p = Path(path)
    if not p.is_file():
        raise ConfigError(f"config file {str(p)!r} not found", where="CONFIG",
                          fix=f"pass an existing YAML file such as {example}")
    try:
        size = p.stat().st_size
        if size > MAX_BYTES:
            raise ConfigError(f"file of {size} bytes is over the {MAX_BYTES}-byte limit",
                              where=str(p), fix="settings files are small: check the path")
        text = p.read_text(encoding="utf-8")
    except UnicodeDecodeError as e:
        raise ConfigError(f"not UTF-8 text ({e.reason} at byte {e.start})", where=str(p),
                          fix="save the file as UTF-8") from None
    except OSError as e:
        raise ConfigError(f"cannot read the file: {e.strerror}", where=str(p),
                          fix="check the path and its permissions") from None
    return parse_yaml(text, where=str(p), file=True)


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
