"""The gold readings of the CityNav dev descriptions and the field-level scorer of
`worlds bench interpret` (tests/fixtures/citynav_gold/README.md)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from worlds_flow.bench import interpret as bi
from worlds_flow.errors import ConfigError
from worlds_flow.records import (
    ATTRIBUTE_KEYS,
    RELATIONS,
    SUPERLATIVE_KINDS,
    Anchor,
    Interpretation,
    Superlative,
)
from worlds_flow.sws.model import PRIOR_CLASSES

GOLD = Path(__file__).resolve().parents[1] / "fixtures" / "citynav_gold" / "gold_dev.json"
CLASSES = {*PRIOR_CLASSES, "vehicle"}


def _gold_doc() -> dict:
    return json.loads(GOLD.read_text(encoding="utf-8"))


def test_gold_uses_only_the_documented_vocabulary() -> None:
    doc = _gold_doc()
    assert doc["schema"] == bi.GOLD_SCHEMA
    readings = doc["readings"]
    assert [r["index"] for r in readings] == list(range(106))
    for r in readings:
        where = f"reading {r['index']}"
        cls = r["target"]["class"]
        assert set(cls if isinstance(cls, list) else [cls]) <= CLASSES, where
        assert set(r["attributes"]) | set(r["optional_attributes"]) <= set(ATTRIBUTE_KEYS), where
        for a in r["anchors"]:
            assert a["relation"] in RELATIONS and set(a.get("also", ())) <= set(RELATIONS), where
            assert a["class"] is None or a["class"] in CLASSES, where
            assert a.get("of") is None or 0 <= a["of"] < len(r["anchors"]), where
            assert a["named"] or a["class"], f"{where}: a generic anchor needs a class"
        if r["superlative"]:
            assert r["superlative"]["kind"] in SUPERLATIVE_KINDS, where
        assert all(o["n"] >= 1 for o in r["ordinals"]), where


def test_gold_matches_the_shared_descriptions(shared_data_dir: Path) -> None:
    texts = [it["description"] for it in json.loads(
        (shared_data_dir / "citynav" / "descriptions_dev.json").read_text(encoding="utf-8"))]
    assert len(bi.load_gold(GOLD, texts)) == len(texts)
    with pytest.raises(ConfigError, match="differs from the annotated text"):
        bi.load_gold(GOLD, [t + " " for t in texts])
    with pytest.raises(ConfigError, match="gold readings for"):
        bi.load_gold(GOLD, texts[:-1])


_G = {"index": 0, "target": {"class": "vehicle", "subtype": "car", "count": 1},
      "attributes": {"colour": "red"}, "optional_attributes": {"shape": "rectangular"},
      "anchors": [{"phrase": "St. Mary's Road", "named": True, "class": "road",
                   "relation": "along", "also": ["near"]},
                  {"phrase": "the lot", "named": False, "class": "parking", "relation": "inside"},
                  {"phrase": "Hotel Beta", "named": True, "class": "building",
                   "relation": "behind", "of": 1},
                  {"phrase": "the tree", "named": False, "class": "tree", "relation": "near",
                   "optional": True}],
      "superlative": None, "ordinals": [{"n": 3, "unit": "row", "side": "left"}]}


def _read(**kw) -> Interpretation:
    base = dict(target="red car", target_class="vehicle", attributes={"colour": "red"},
                anchors=(Anchor(phrase="St Marys Road", relation="along", named=True),
                         Anchor(phrase="parking lot", relation="inside", cls="parking"),
                         Anchor(phrase="the Hotel Beta building", relation="near", named=True)))
    return Interpretation(**{**base, **kw})


def test_scorer_accepts_a_right_reading_with_normalised_names() -> None:
    s = bi.score_reading(_G, _read())
    assert s.whole and s.anchor_tp == 3 and s.relation_ok == 3, s.errors
    # optional items neither help nor hurt
    s = bi.score_reading(_G, _read(attributes={"colour": "red", "shape": "rectangular"},
                                   anchors=(*_read().anchors, Anchor(phrase="a tree", cls="tree",
                                                                     relation="next_to"))))
    assert s.whole, s.errors


def test_scorer_finds_each_kind_of_error() -> None:
    s = bi.score_reading(_G, _read(target_class="building"))
    assert not s.whole and not s.class_ok
    s = bi.score_reading(_G, _read(attributes={"colour": "blue", "size": "large"}))
    assert (s.attr_tp, s.attr_fp, s.attr_fn) == (0, 2, 1)
    s = bi.score_reading(_G, _read(anchors=_read().anchors[:2]))
    assert s.anchor_fn == 1 and not s.whole
    s = bi.score_reading(_G, _read(anchors=(*_read().anchors,
                                            Anchor(phrase="Elm Street", named=True))))
    assert s.anchor_fp == 1 and not s.whole
    s = bi.score_reading(_G, _read(anchors=(Anchor(phrase="St Marys Road", relation="behind",
                                                   named=True), *_read().anchors[1:])))
    assert s.relation_ok == 2 and s.relation_n == 3 and not s.whole
    s = bi.score_reading(_G, _read(superlative=Superlative(kind="largest")))
    assert not s.superlative_ok and not s.whole


def test_scorer_pairs_anchors_to_make_the_fewest_errors_not_first_fit() -> None:
    """A read optional anchor (a building passed on the way) fits a required gold anchor whose
    class list holds building too; first-fit let it take that place and then counted the read
    anchor that fitted the required one as extra, failing a right reading."""
    g = {**_G, "target": {"class": "building"}, "attributes": {}, "ordinals": [],
         "anchors": [{"phrase": "the row of shops", "named": False, "class": ["shop", "building"],
                      "relation": "next_to"},
                     {"phrase": "the train station", "named": False, "class": "building",
                      "relation": "near", "optional": True}]}
    r = Interpretation(target="b", target_class="building", anchors=(
        Anchor(phrase="the train station", relation="near", cls="building"),
        Anchor(phrase="shops", relation="next_to", cls="shop")))
    s = bi.score_reading(g, r)
    assert s.whole and (s.anchor_tp, s.anchor_fp, s.anchor_fn) == (1, 0, 0), s.errors
    assert bi.match_anchors(g["anchors"], r.anchors) == [1, 0]
    # a right relation decides between two fits of equal count
    r2 = Interpretation(target="b", target_class="building", anchors=(
        Anchor(phrase="shops", relation="behind", cls="shop"),
        Anchor(phrase="shops", relation="next_to", cls="shop")))
    s2 = bi.score_reading({**g, "anchors": g["anchors"][:1]}, r2)
    assert s2.relation_ok == 1 and s2.anchor_fp == 1


def test_scorer_compares_colours_as_sets_and_building_colour_as_roof() -> None:
    g = {**_G, "target": {"class": "building"}, "attributes": {"colour": "brown and gray"},
         "anchors": [], "ordinals": []}
    r = Interpretation(target="b", target_class="building",
                       attributes={"roof_colour": "grey and brown"})
    assert bi.score_reading(g, r).whole


def test_scorer_neither_counts_nor_misses_an_unscored_key() -> None:
    """The README's read-but-not-scored keys (access, surface, region): a gold reading that
    states one required is not wrong for a reading that leaves it out, nor right for one that
    has it."""
    g = {**_G, "target": {"class": "parking"}, "attributes": {"surface": "gravel"},
         "anchors": [], "ordinals": []}
    for attrs in ({}, {"surface": "gravel"}, {"surface": "asphalt"}):
        s = bi.score_reading(g, Interpretation(target="p", target_class="parking",
                                               attributes=attrs))
        assert s.whole and s.attr_fn == 0 and s.attr_tp == 0, (attrs, s.errors)


def test_scorer_compares_roof_shapes_as_one_value_per_shape() -> None:
    """"gabled" in a gold reading and "gable" in a reading (or "pitched", "hipped" / "hip") are
    the same roof: the scorer compares canonical shapes, not spellings."""
    g = {**_G, "target": {"class": "building"}, "attributes": {"roof_shape": "gabled"},
         "anchors": [], "ordinals": []}
    for said in ("gable", "Gabled", "pitched"):
        r = Interpretation(target="b", target_class="building", attributes={"roof_shape": said})
        assert bi.score_reading(g, r).whole, said
    r = Interpretation(target="b", target_class="building", attributes={"roof_shape": "flat"})
    assert not bi.score_reading(g, r).whole
    g2 = {**g, "attributes": {"roof_shape": ["hip", "flat"]}}
    r = Interpretation(target="b", target_class="building", attributes={"roof_shape": "hipped"})
    assert bi.score_reading(g2, r).whole


def test_keyword_baseline_and_crash_counting() -> None:
    r = bi.keyword_reading("A red car near Hotel Beta")
    assert r.target_class == "vehicle" and r.attributes == {"colour": "red"}
    assert [a.phrase for a in r.anchors] == ["Hotel Beta"]

    def boom(_: str) -> Interpretation:
        raise RuntimeError("x")

    scores, crashes = bi.score_reader(boom, ["a"], [_G])
    assert crashes == 1 and not scores[0].whole


def test_scorer_takes_a_second_accepted_relation_to_a_matched_anchor_as_no_extra_place() -> None:
    """"The car park attached to the west side of X" reads attached_to X and west_of X: the gold
    reads attached_to with west_of accepted, so both readings are of its one anchor; a second
    relation the gold does not accept (behind) is still an extra anchor."""
    g = {**_G, "target": {"class": "parking"}, "attributes": {}, "ordinals": [],
         "anchors": [{"phrase": "Ely Hospital", "named": True, "class": "building",
                      "relation": "attached_to", "also": ["west_of", "next_to"]}]}
    two = Interpretation(target="car park", target_class="parking", anchors=(
        Anchor(phrase="Ely Hospital", relation="attached_to", named=True),
        Anchor(phrase="Ely Hospital", relation="west_of", named=True)))
    s = bi.score_reading(g, two)
    assert s.whole and (s.anchor_tp, s.anchor_fp, s.anchor_fn) == (1, 0, 0), s.errors
    wrong = two.model_copy(update={"anchors": (two.anchors[0], two.anchors[1].model_copy(
        update={"relation": "behind"}))})
    assert bi.score_reading(g, wrong).anchor_fp == 1


def test_failure_classes_order_ties_by_name_whatever_the_hash_seed() -> None:
    """The bench's failure-class line must not depend on set order (PYTHONHASHSEED): count first,
    then name, so two runs of the same reader print the same line."""
    scores = [bi.ReadingScore(index=0, class_ok=True, errors=["missing attribute size=small"]),
              bi.ReadingScore(index=1, class_ok=False, errors=["class grass != pitch"]),
              bi.ReadingScore(index=2, class_ok=True, errors=["extra anchor 'X' (near)",
                                                            "extra anchor 'Y' (near)"]),
              bi.ReadingScore(index=3, class_ok=True, errors=["extra anchor 'Z' (behind)"])]
    assert list(bi.failure_classes(scores).items()) == [
        ("extra", 2), ("class", 1), ("missing attribute", 1)]
