"""Reading and grounding classes of issue 11 (blind monaco-unseen-v8): a look-alike said after a
relation word, with a degree word before its comparative ("a pitch next to a much bigger one"),
so the target is the smaller of the pair, not the largest; an anchor known by its class and
said by its size ("beside the large tennis court"), so the biggest of that class found there,
not every one nearby (the target's look-alike among them); a size said as a share of that
anchor by its pronoun ("about a third of its size"), the anchor's area shared. Invented
sentences on invented maps."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.grounding_views import leads_of
from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_line
from worlds_flow.sws.state import StructuredWorldState


@pytest.mark.parametrize(("text", "kind"), [
    ("a tennis court of about 600 m2 beside a much larger one, off Elm Road", "smallest"),
    ("a pond next to a far bigger one", "smallest"),
    ("a pond next to a bigger one", "smallest"),
    ("the playground by a slightly smaller one near Oak Street", "largest"),
    ("a pond by Elm Courts; there's a much larger one next to it", "smallest"),
])
def test_a_lookalike_after_a_relation_word_makes_the_target_the_other(text: str,
                                                                      kind: str) -> None:
    """Before: "next to a much bigger one" was read as the target's own comparative, the
    largest of the matching pitches (the degree word hid the article, and only "there is" /
    "with" said a look-alike)."""
    interp, _ = interpret(text)
    assert interp.superlative is not None and interp.superlative.kind == kind


def test_a_bigger_thing_of_another_kind_beside_it_picks_nothing() -> None:
    """"a shed next to a bigger building": an anchor of another kind, no look-alike."""
    interp, _ = interpret("a small shed next to a bigger building on Elm Road")
    assert interp.superlative is None


def test_the_target_said_bigger_stays_the_larger() -> None:
    """A comparative the target is said to be ("the pond is the bigger one") stays its own."""
    interp, _ = interpret("the pond by Elm Courts is the bigger one")
    assert interp.superlative is not None and interp.superlative.kind == "largest"


@pytest.fixture(scope="module")
def courts() -> StructuredWorldState:
    """Elm Road with a small tennis court (432 m2) right on it, and 300 m along, 60-70 m off
    it, a large tennis court (3,120 m2) with a pitch of no sport (1,140 m2) touching it."""
    return world([
        tagged("w:elm-road", LineString([(-50, 0), (400, 0)]), classify_line,
               highway="tertiary", name="Elm Road"),
        tagged("w:court-small", box(0, 5, 18, 29), classify_area, leisure="pitch",
               sport="tennis"),
        tagged("w:court-big", box(300, 70, 360, 122), classify_area, leisure="pitch",
               sport="tennis"),
        tagged("w:pitch-plain", box(262, 60, 300, 90), classify_area, leisure="pitch"),
    ], "monaco-v8-courts")


@pytest.mark.parametrize("text", [
    "the pitch beside the large tennis court off Elm Road",
    "a pitch beside the bigger tennis court off Elm Road",
])
def test_an_anchor_said_large_is_the_largest_of_its_class_there(courts, text: str) -> None:
    """Before: "the large tennis court" stood for both tennis courts near Elm Road, so the small
    one, on the road and one of the anchor's own objects (no fact either way), led."""
    assert leads_of(text, courts) == ["w:pitch-plain"] * 3


@pytest.mark.parametrize(("text", "anchor"), [
    ("the pitch alongside the big tennis court off Elm Road, about a third of its size",
     "big tennis court"),
    ("a pond by the boating lake, half its size", "boating lake"),
])
def test_a_share_of_an_anchor_said_by_its_pronoun_is_read(text: str, anchor: str) -> None:
    """Before: "about a third of its size" said nothing; now a share of the anchor the target is
    placed by (not the street after it)."""
    interp, _ = interpret(text)
    share, _x, name = interp.attributes.get("area_against", "").partition(" x ")
    assert name == anchor and share


def test_a_subject_of_its_own_keeps_the_share_from_the_anchor() -> None:
    """"the other one, in X park, is ten times its size": the other one's size, not the
    target's share of the park."""
    interp, _ = interpret("the smaller pitch by the bus stops; the other one, in the park, is "
                          "ten times its size")
    assert "area_against" not in interp.attributes


@pytest.fixture(scope="module")
def two_pitches() -> StructuredWorldState:
    """A large tennis court (3,120 m2) on Elm Road with two pitches of no sport touching it: one
    of 1,140 m2 (a third of the court, about) and one of 3,000 m2."""
    return world([
        tagged("w:elm-road", LineString([(-50, 0), (400, 0)]), classify_line,
               highway="tertiary", name="Elm Road"),
        tagged("w:court-big", box(300, 20, 360, 72), classify_area, leisure="pitch",
               sport="tennis"),
        tagged("w:pitch-third", box(262, 20, 300, 50), classify_area, leisure="pitch"),
        tagged("w:pitch-large", box(360, 20, 420, 70), classify_area, leisure="pitch"),
    ], "monaco-v8-two-pitches")


def test_a_share_of_an_anchor_picks_the_pitch_of_that_size(two_pitches) -> None:
    """Before: both pitches touch the court, so the share said was the only thing between
    them, and it was unread."""
    text = "the pitch alongside the big tennis court off Elm Road, about a third of its size"
    assert leads_of(text, two_pitches) == ["w:pitch-third"] * 3


@pytest.mark.parametrize("text", [
    "the pitch on the edge of a large tennis court off Elm Road",
    "a pitch beside the two large tennis courts off Elm Road",
])
def test_a_size_that_only_describes_picks_no_anchor(courts, text: str) -> None:
    """"a large tennis court" (indefinite) or a group of them is described by its size, not
    set against the others there: every tennis court found stays the anchor's."""
    interp, parse = interpret(text)
    g = ground(interp, parse, courts, seed=0, instruction=text)
    found = next(a.object_ids for a in g.anchors if "tennis" in a.phrase)
    assert set(found) == {"w:court-small", "w:court-big"}
