"""The held-out reading sets (tests/fixtures/citynav_gold/heldout*/): each gold file annotates the
descriptions beside it (count and sha256), and
`worlds bench interpret --file ... --gold ...` scores it; the blind sets 3 to 11 (each written by a
helper that had not read the interpreter) are also checked against the documented vocabulary.
The scores themselves are measurements, reported in the notes, not asserted here."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from worlds_flow.bench import interpret as bi
from worlds_flow.cli import main
from worlds_flow.records import ATTRIBUTE_KEYS, RELATIONS, SUPERLATIVE_KINDS
from worlds_flow.sws.model import PRIOR_CLASSES

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures" / "citynav_gold"
HELDOUT = sorted(p for p in FIXTURES.glob("heldout*") if (p / "gold.json").is_file())
CLASSES = {*PRIOR_CLASSES, "vehicle"}


def _classes(c: str | list[str] | None) -> set[str]:
    return set() if c is None else set(c if isinstance(c, list) else [c])


def _texts(d: Path) -> list[str]:
    items = json.loads((d / "descriptions.json").read_text(encoding="utf-8"))
    return [it["description"] if isinstance(it, dict) else it for it in items]


# The blind sets checked against the vocabulary, with the number of descriptions each was written
# with: named, so that a missing or truncated set fails rather than being skipped by the glob above.
BLIND_SIZES = {"heldout3": 40, "heldout4": 40, "heldout5": 30, "heldout6": 30,
               "heldout7": 30, "heldout8": 30, "heldout9": 30, "heldout10": 30,
               "heldout11": 30, "heldout12": 30, "heldout13": 30, "heldout14": 30,
               "heldout15": 30, "heldout16": 30, "heldout17": 30,
               "heldout18": 30, "heldout19": 30, "heldout20": 30,
               "heldout21": 30, "heldout22": 30, "heldout23": 30,
               "heldout24": 30, "heldout25": 30, "heldout26": 30,
               "heldout27": 30, "heldout28": 30,
               "heldout29": 30, "heldout30": 30, "heldout31": 30,
               "heldout32": 30, "heldout33": 30, "heldout34": 30, "heldout35": 30, "heldout36": 30}
BLIND_SETS = tuple(BLIND_SIZES)


@pytest.mark.parametrize("name", BLIND_SETS)
def test_heldout_sets_are_present(name: str) -> None:
    assert any(d.name == name for d in HELDOUT)
    assert len(_texts(FIXTURES / name)) >= BLIND_SIZES[name]


@pytest.mark.parametrize("d", HELDOUT, ids=lambda d: d.name)
def test_heldout_gold_annotates_the_descriptions_beside_it(d: Path) -> None:
    assert len(bi.load_gold(d / "gold.json", _texts(d))) == len(_texts(d))  # count + sha256


@pytest.mark.parametrize("name", BLIND_SETS)
def test_blind_gold_uses_only_the_documented_vocabulary(name: str) -> None:
    d = FIXTURES / name
    readings = bi.load_gold(d / "gold.json", _texts(d))
    assert [r["index"] for r in readings] == list(range(len(readings)))
    for r in readings:
        where = f"{d.name} reading {r['index']}"
        assert _classes(r["target"]["class"]) and _classes(r["target"]["class"]) <= CLASSES, where
        assert set(r["attributes"]) | set(r.get("optional_attributes", {})) <= set(
            ATTRIBUTE_KEYS), where
        for a in r["anchors"]:
            assert a["relation"] in RELATIONS and set(a.get("also", ())) <= set(RELATIONS), where
            assert _classes(a["class"]) <= CLASSES, where
            assert a["named"] or a["class"], f"{where}: a generic anchor needs a class"
            assert a.get("of") is None or 0 <= a["of"] < len(r["anchors"]), where
        sup = r.get("superlative")
        if sup:
            assert sup["kind"] in SUPERLATIVE_KINDS, where
            assert sup.get("anchor") is None or 0 <= sup["anchor"] < len(r["anchors"]), where
        for o in r.get("ordinals", ()):
            assert o["n"] >= 1, where
            assert o.get("anchor") is None or 0 <= o["anchor"] < len(r["anchors"]), where
        assert r["target"].get("count", 1) >= 1, where


def test_bench_interpret_scores_a_heldout_set(capsys) -> None:
    d = FIXTURES / "heldout3"
    rc = main(["bench", "interpret", "--file", str(d / "descriptions.json"),
               "--gold", str(d / "gold.json"), "--runs", "1", "--json"])
    assert rc in (0, None)
    doc = json.loads(capsys.readouterr().out)
    n = len(_texts(d))
    assert doc["descriptions"] == n and doc["gold"] == str(d / "gold.json")
    for reader in ("heuristic", "keyword_baseline"):
        s = doc["scores"][reader]
        assert s["n"] == n and 0.0 <= s["whole_reading"] <= 1.0
    # the keyword baseline has no structure: it reads (almost) none of these wholly right
    assert doc["scores"]["keyword_baseline"]["whole_reading"] < 0.5
