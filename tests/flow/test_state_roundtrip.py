"""Every state type through a real SqliteSaver on disk, read back in a fresh process: same class,
same value (no silent plain dicts), with and without LANGGRAPH_STRICT_MSGPACK.

`write_samples` and `read_back_in_fresh_process` take any checkpointer config, so the PostgreSQL
tests (tests/scale) run the same cases against a real server."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from pydantic import BaseModel

from worlds_flow.checkpoint import open_saver
from worlds_flow.config import CheckpointConfig
from worlds_flow.errors import ConfigError
from worlds_flow.graph import compile_graph
from worlds_flow.state import STATE_TYPES, FlowState, check_schema

HERE = Path(__file__).parent

READER = r"""
import sys
sys.path.insert(0, sys.argv[2])
from samples import sample_values
from worlds_flow.checkpoint import open_saver
from worlds_flow.config import CheckpointConfig
from worlds_flow.graph import compile_graph
from worlds_flow.state import check_schema
from pydantic import BaseModel

want = sample_values()
with open_saver(CheckpointConfig.model_validate_json(sys.argv[1])) as saver:
    got = compile_graph(saver).get_state({"configurable": {"thread_id": "roundtrip"}}).values
check_schema(dict(got))

def same(a, b, path):
    assert type(a) is type(b), f"{path}: {type(a).__name__} != {type(b).__name__}"
    if isinstance(a, dict):
        assert a.keys() == b.keys(), path
        for k in a:
            same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, (list, tuple)):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, f"{path}[{i}]")
    elif isinstance(a, BaseModel):
        for f in type(a).model_fields:
            same(getattr(a, f), getattr(b, f), f"{path}.{f}")
    else:
        assert a == b, f"{path}: {a!r} != {b!r}"

for key, value in want.items():
    same(got[key], value, key)
print("ROUNDTRIP-OK", len(want))
"""


def write_samples(ck: CheckpointConfig) -> None:
    """One checkpoint holding a sample of every state type, in thread ``roundtrip``."""
    sys.path.insert(0, str(HERE))
    from samples import sample_values

    with open_saver(ck) as saver:
        g = compile_graph(saver)
        g.update_state({"configurable": {"thread_id": "roundtrip"}}, sample_values(),
                       as_node="finalize")


def read_back_in_fresh_process(ck: CheckpointConfig, strict: str) -> None:
    """Load that checkpoint in a new interpreter and compare every value, class for class."""
    env = {**os.environ, "LANGGRAPH_STRICT_MSGPACK": strict}
    out = subprocess.run([sys.executable, "-c", READER, ck.model_dump_json(), str(HERE)], env=env,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-3000:]
    assert "ROUNDTRIP-OK" in out.stdout
    assert "Deserializing unregistered type" not in out.stderr
    assert "Blocked deserialization" not in out.stderr


@pytest.mark.parametrize("strict", ["true", "false"])
def test_every_state_type_roundtrips_in_fresh_process(tmp_path: Path, strict: str) -> None:
    ck = CheckpointConfig(path=str(tmp_path / "ck.sqlite"))
    write_samples(ck)
    read_back_in_fresh_process(ck, strict)


def test_sample_covers_every_state_type() -> None:
    sys.path.insert(0, str(HERE))
    from samples import sample_values

    seen: set[type] = set()

    def walk(v: object) -> None:
        if isinstance(v, dict):
            for x in v.values():
                walk(x)
        elif isinstance(v, list | tuple):
            for x in v:
                walk(x)
        elif isinstance(v, BaseModel):
            seen.add(type(v))
            for f in type(v).model_fields:
                walk(getattr(v, f))

    values = sample_values()
    walk(values)
    missing = {t.__name__ for t in STATE_TYPES if t is not FlowState} - {t.__name__ for t in seen}
    assert not missing, f"sample lacks {missing}"
    assert set(values) == set(FlowState.model_fields) - {"schema_version", "pending_verdicts",
                                                          "pass_index", "extensions_used",
                                                          "aborted"}


def test_older_schema_version_is_refused_clearly() -> None:
    with pytest.raises(ConfigError, match="schema_version 0.*no migration"):
        check_schema({"schema_version": 0, "run_id": "x"})
    with pytest.raises(ConfigError, match="plain dict"):
        check_schema({"schema_version": 1, "result": {"status": "committed"}})


def test_older_additive_versions_migrate_to_current() -> None:
    from worlds_flow.state import STATE_SCHEMA_VERSION

    for old in (1, 2, 3):
        out = check_schema({"schema_version": old, "run_id": "x"})
        assert out["schema_version"] == STATE_SCHEMA_VERSION == 4
