"""In-process checks of the one-way helpers issue 12 asked for (fast; the console-script suites
cover the same classes end to end): the bounded YAML reader, the finite atomic JSON writer,
credential redaction in config copies and checkpoint metadata, run ids."""

from __future__ import annotations

import json
import math
import time
from pathlib import Path

import pytest

from tests.reliab.test_bad_input import BOMB
from worlds_flow.checkpoint import run_metadata
from worlds_flow.config import config_from_dict, load_config
from worlds_flow.errors import ConfigError, WorldsError
from worlds_flow.fileio import atomic_write_bytes, dumps_json, write_json
from worlds_flow.redact import redact
from worlds_flow.runfolder import RunFolder, check_run_id
from worlds_flow.yaml_io import MAX_DEPTH, parse_yaml

from .support import FAST


def test_yaml_bounds_are_fast_and_exact() -> None:
    t = time.perf_counter()
    for text, needle in ((BOMB, "alias bomb"), ("a: &x [*x]", "self-referencing"),
                         ("a: &x {b: {c: *x}}", "self-referencing"),
                         ("[" * (MAX_DEPTH + 5) + "]" * (MAX_DEPTH + 5), "nesting")):
        with pytest.raises(ConfigError, match=needle):
            parse_yaml(text, where="t")
    assert time.perf_counter() - t < 5.0  # bounded while composing: nothing is expanded
    # Ordinary anchors and merges still work.
    assert parse_yaml("a: &d {x: 1}\nb: *d\nc: {<<: *d, y: 2}", where="t") == {
        "a": {"x": 1}, "b": {"x": 1}, "c": {"x": 1, "y": 2}}


def test_json_writer_never_writes_nan_or_infinity(tmp_path: Path) -> None:
    doc = {"a": math.inf, "b": [1.0, -math.inf, math.nan], "c": (2.5,)}
    text = dumps_json(doc)
    assert "Infinity" not in text and "NaN" not in text
    assert json.loads(text) == {"a": None, "b": [1.0, None, None], "c": [2.5]}
    p = write_json(tmp_path / "r.json", doc)
    assert json.loads(p.read_text())["a"] is None
    assert [q.name for q in tmp_path.iterdir()] == ["r.json"]  # no temp file left


def test_atomic_write_keeps_the_old_file_when_writing_fails(tmp_path: Path) -> None:
    p = tmp_path / "img.png"
    p.write_bytes(b"old")

    with pytest.raises(TypeError):  # the write fails half-way (here: data that is not bytes)
        atomic_write_bytes(p, object())  # type: ignore[arg-type]
    assert p.read_bytes() == b"old" and [q.name for q in tmp_path.iterdir()] == ["img.png"]


def test_redaction_of_config_copies_and_metadata() -> None:
    assert redact("postgresql://u:pw@h:5432/db?sslpassword=x&a=1") == "postgresql://u@h:5432/db?a=1"
    assert redact("host=h password=pw dbname=d") == "host=h dbname=d"
    doc = load_config(FAST).model_dump(mode="json")
    doc["agents"]["base_url"] = "http://k:s3cret@127.0.0.1:9/v1?api_key=abc"
    doc["checkpoint"] = {"dsn": "postgresql://w:pgpw@127.0.0.1/db"}
    cfg = config_from_dict(doc)
    text = cfg.to_yaml()
    assert "s3cret" not in text and "pgpw" not in text and "abc" not in text
    copy = config_from_dict(__import__("yaml").safe_load(text))
    assert copy.config_hash() == cfg.config_hash()  # the copy resumes as the same config
    meta = run_metadata(run_id="r", config_hash="h", seed=0, scene_seed=0, prior_hash="p",
                        agents_meta={"base_url": doc["agents"]["base_url"], "m": {"u": "x:y@z"}})
    assert "s3cret" not in json.dumps(meta)


def test_run_ids() -> None:
    for bad in ("abc\n", "a b", "../x", "", "-x", "x" * 129):
        with pytest.raises(ConfigError):
            check_run_id(bad)
    from worlds_flow.runbinding import new_run_id

    cfg = config_from_dict({**load_config(FAST).model_dump(mode="json")},
                           overrides=["mission.name=Käyttäjän  tehtävä 1 ✈ / äö"])
    rid = new_run_id(cfg)
    assert check_run_id(rid) == rid and rid.startswith("Kayttajan-tehtava-1-")


def test_corrupt_result_json_is_a_storage_error(tmp_path: Path) -> None:
    run = RunFolder("r", tmp_path)
    run.create("mission: {}\n", {"status": "running"})
    run.result_path.write_text("[1, 2")
    with pytest.raises(WorldsError, match="result.json is not valid JSON"):
        run.result()


def test_atomic_write_gives_the_mode_a_plain_open_gives(tmp_path: Path) -> None:
    """mkstemp's 0600 made run.json, result.json and report.html unreadable to a lab's other
    users; an atomic write must not change a file's permissions."""
    import os

    plain = tmp_path / "plain.txt"
    plain.write_text("x")
    atomic = atomic_write_bytes(tmp_path / "atomic.txt", b"x")
    assert os.stat(atomic).st_mode & 0o777 == os.stat(plain).st_mode & 0o777
