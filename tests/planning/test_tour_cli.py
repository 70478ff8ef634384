"""`worlds tour plan` and `worlds bench tour` end to end on the bundled demo map."""

from __future__ import annotations

import json

import pytest

from worlds_flow import paths
from worlds_flow.cli import main
from worlds_flow.planning.export import parse_qgc_plan, parse_wpl


@pytest.fixture
def demo_ids() -> list[str]:
    from worlds_flow.sws import load_prior

    prior = load_prior(paths.demo_map())
    return [o.id for o in prior if o.cls == "building"][:6]


def test_plan_prints_views_and_writes_missions(tmp_path, capsys, demo_ids) -> None:
    req = tmp_path / "requests.json"
    req.write_text(
        json.dumps(
            [
                {"object_id": oid, "question": "is there a red car?", "reasoner_id": f"r{i % 2}"}
                for i, oid in enumerate(demo_ids)
            ]
        )
    )
    plan, wpl = tmp_path / "t.plan", tmp_path / "t.txt"
    rc = main(
        [
            "tour",
            "plan",
            "demo",
            str(req),
            "--start",
            "0,0,50,90",
            "--plan",
            str(plan),
            "--wpl",
            str(wpl),
        ]
    )
    out = capsys.readouterr().out
    assert rc == 0
    assert "cover" in out and "proven optimal" in out and "flight time" in out
    assert all(oid in out for oid in demo_ids)  # every request is listed at a stop
    assert len(parse_qgc_plan(plan).items) == len(parse_wpl(wpl).items) >= 1

    rc = main(["tour", "plan", "demo", str(req), "--json"])
    doc = json.loads(capsys.readouterr().out)
    assert rc == 0 and doc["cover_optimal"] and doc["solver"] == "cp-sat"
    served = {r for s in doc["stops"] for r in s["request_ids"]}
    assert served == {f"r{i % 2}:q{i}" for i in range(len(demo_ids))}


@pytest.mark.parametrize(
    ("content", "needle"),
    [
        ("[]", "empty"),
        ("{oops", "not valid JSON"),
        ('[{"question": "x"}]', "object_id"),
        ('[{"object_id": "osm:way/1", "question": "x"}]', "unknown object id"),
    ],
)
def test_plan_bad_requests_are_clear_errors(tmp_path, capsys, content, needle) -> None:
    req = tmp_path / "r.json"
    req.write_text(content)
    assert main(["tour", "plan", "demo", str(req)]) == 2
    err = capsys.readouterr().err
    assert needle in err and "fix:" in err


def test_plan_bad_start_is_a_clear_error(tmp_path, capsys) -> None:
    req = tmp_path / "r.json"
    req.write_text('[{"object_id": "osm:way/1", "question": "x"}]')
    assert main(["tour", "plan", "demo", str(req), "--start", "1,2"]) == 2
    assert "--start" in capsys.readouterr().err


def test_bench_runs_on_the_demo_map(capsys) -> None:
    rc = main(
        ["bench", "tour", "--map", "demo", "--sizes", "2,5", "--seeds", "1", "--repeats", "1"]
    )
    out = capsys.readouterr().out
    assert rc == 0 and "CP-SAT" in out and "path == brute force" in out
    assert out.count("clustered") == 2 and "True" in out
