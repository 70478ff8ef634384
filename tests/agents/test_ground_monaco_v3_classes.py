"""Reading and grounding classes of issue 11 found by blind monaco-unseen-v3. Invented sentences
on invented maps (the names' own words say no class, as foreign names do not to the lexicon)."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import building, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.state import StructuredWorldState


def _obj(oid: str, cls: str, sub: str | None, geom, tags: dict[str, str] | None = None,
         **names: str) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=sub, footprint=geom, also=(),
                       names=MappingProxyType(names), tags=MappingProxyType(tags or {}))


def _world(objs: list[WorldObject], tag: str) -> StructuredWorldState:
    return world(objs, tag, (43.7, 7.4))


def _leads(objs: list[WorldObject], text: str, tag: str, seeds: range = range(3)) -> list[str]:
    interp, parse = interpret(text)
    sws = _world(objs, tag)
    return [ground(interp, parse, sws, seed=s, instruction=text).candidates[0].object_id
            for s in seeds]


@pytest.fixture(scope="module")
def two_churches() -> list[WorldObject]:
    """"San Vito" (a church, no class word in its name) with a house 1 m from it and another
    9 m off; a second church 60 m away with a house against it too."""
    return [_obj("w:vito", "place_of_worship", "christian", box(0, 0, 30, 20), name="San Vito"),
            building("w:h1", box(31, 0, 45, 12)), building("w:h2", box(0, 29, 14, 40)),
            _obj("w:other", "place_of_worship", "christian", box(90, 0, 110, 20)),
            building("w:h3", box(111, 0, 125, 12))]


@pytest.mark.parametrize("text", [
    "Walk up to San Vito; the target is the house built right against the church.",
    "Start at San Vito; the target is the building next door to the church.",
])
def test_the_noun_said_after_a_name_of_its_class_is_that_named_object(
        two_churches: list[WorldObject], text: str) -> None:
    """Before: "the church" was sought as another church near San Vito (the named one is no
    object of its own neighbourhood), so the house against the other church led, or, with none
    mapped, nothing said which house touched it."""
    assert _leads(two_churches, text, "vito01") == ["w:h1"] * 3


@pytest.mark.parametrize(("text", "name"), [
    ("Look for the small square on the north side of the market, the Piazzetta Rossi.",
     "Piazzetta Rossi"),
    ("So there is this lawn sloping down below Eastham, the Prato Lungo, full of picnic "
     "blankets. That lawn is the one we want.", "Prato Lungo"),
    ("We want the little pool beside the hotel, the Bagno Blu.", "Bagno Blu"),
])
def test_a_name_apposed_at_the_end_of_the_target_clause_names_the_target(text: str,
                                                                         name: str) -> None:
    """Before: a bare "the NAME" set off by a comma after the places that locate the target
    was one more landmark near it, so the named object itself was never sought (and a later
    "That lawn is the one" pointing back at the target dropped any name it had)."""
    interp, _ = interpret(text)
    assert interp.target_name == name, interp


def test_a_name_apposed_to_an_anchor_of_its_class_stays_that_anchor() -> None:
    """Guard: "the cafe beside the river, the Velta": the name is the river's (its object is
    no cafe), so the cafe by the river is sought, not the river."""
    objs = [_obj("w:river", "water", "river", box(0, 0, 400, 20), name="Velta"),
            _obj("n:c1", "amenity", "cafe", box(100, 25, 104, 29), name="Kiosk"),
            _obj("n:c2", "amenity", "cafe", box(100, 200, 104, 204))]
    assert _leads(objs, "Find the cafe beside the river, the Velta.", "velta01") == ["n:c1"] * 3


@pytest.fixture(scope="module")
def namesakes() -> list[WorldObject]:
    """"Giardino Verde": a garden by the district "Oakvale" and a larger park of that name in
    a town 4 km off; a playground beside the garden."""
    return [_obj("n:oak", "poi", "suburb", box(0, 0, 1, 1), name="Oakvale"),
            _obj("w:near", "park", "garden", box(100, 150, 200, 250), name="Giardino Verde"),
            _obj("w:far", "park", "park", box(4000, 0, 4150, 150), name="Giardino Verde"),
            _obj("w:play", "park", "playground", box(210, 150, 240, 180))]


@pytest.mark.parametrize("text", [
    "There's this garden up on the hill above Oakvale, the Giardino Verde, all palms.",
    "Giardino Verde, the garden on the slope above Oakvale.",
])
def test_of_two_namesakes_the_one_by_the_places_named_is_the_target(
        namesakes: list[WorldObject], text: str) -> None:
    """Before: the seed picked which "Giardino Verde" led (the larger one 4 km off for some
    Reasoners), and the compass fact to Oakvale, faded with the distance, left them tied."""
    assert _leads(namesakes, text, "verde01", range(5)) == ["w:near"] * 5


def test_a_public_pool_named_by_its_venue_is_the_pool_the_map_tags_as_an_amenity() -> None:
    """Before: "swimming stadium" read as a stadium (a pitch), and a pool mapped
    amenity=swimming_pool (the older tag of a public pool) was no swimming pool: the named pool
    was never the target, the sports centre beside it was."""
    objs = [_obj("w:pool", "amenity", "swimming_pool", box(0, 0, 60, 40),
                 {"amenity": "swimming_pool"}, name="Bagni Aurora"),
            _obj("w:gym", "pitch", "sports_centre", box(65, 0, 90, 30), name="Fit Club"),
            _obj("n:cafe", "amenity", "cafe", box(0, 45, 4, 49))]
    for text in ("The old swimming baths by the harbour.", "A swimming complex near X."):
        assert interpret(text)[0].target_class == "swimming_pool", text
    text = "Look for the public swimming stadium by the harbour, the Bagni Aurora."
    assert _leads(objs, text, "aurora01") == ["w:pool"] * 3


@pytest.mark.parametrize(("text", "cls", "name"), [
    ("At the airfield there are three helicopter pads side by side, numbered 1 to 3. Land on "
     "pad number 2, the middle one.", "poi", "2"),
    ("Behind the club house there are four tennis courts, numbered 1 to 4. We want court "
     "number 3.", "pitch", "3"),
])
def test_a_number_after_a_noun_of_the_target_names_the_member(text: str, cls: str,
                                                              name: str) -> None:
    """Before: "pad number 2" was a house number (a building), and "pads" no object noun, so a
    building was sought; maps carry a pad's or a court's number as its name."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_name) == (cls, name), interp


def test_the_numbered_pad_is_the_one_the_map_names_so() -> None:
    """Before: the pads' row read no class and "number 2" a building: the building named
    "2" nearby or any building led."""
    pads = [_obj(f"w:p{n}", "poi", None, box(30 * n, 0, 30 * n + 20, 20),
                 {"aeroway": "helipad"}, name=str(n)) for n in (1, 2, 3)]
    objs = [*pads, building("w:b2", box(0, 40, 30, 70), name="2"),
            _obj("n:air", "poi", "suburb", box(50, -40, 51, -39), name="Lindfield")]
    text = ("At the heliport in Lindfield there are three helicopter pads side by side, "
            "numbered 1 to 3. Land on pad number 2, the middle one.")
    assert _leads(objs, text, "pads01") == ["w:p2"] * 3


def test_a_name_in_brackets_after_an_anchor_is_that_anchor_not_the_target() -> None:
    """Before: "(Forte Vecchio)" after the place the opener locates by was the first name no
    relation took, so it was read as the target's own name and no lawn was sought."""
    interp, _ = interpret("Up on the hill, right beside the Old Fort (Forte Vecchio), there's "
                          "a small lawn.")
    assert (interp.target_class, interp.target_name) == ("grass", None), interp


@pytest.fixture(scope="module")
def fort_gardens() -> list[WorldObject]:
    """"Forte Vecchio" (the map's name of the Old Fort) with two gardens against it, one
    tagged access=private; "Old Fort Lane" 300 m off with a garden against it."""
    return [_obj("r:fort", "poi", None, box(0, 0, 80, 60), name="Forte Vecchio"),
            _obj("w:priv", "park", "garden", box(81, 0, 120, 40), {"access": "private"}),
            _obj("w:open", "park", "garden", box(0, 61, 40, 100)),
            _obj("w:lane", "road", "residential", box(400, 0, 600, 4), name="Old Fort Lane"),
            _obj("w:lanegarden", "park", "garden", box(450, 5, 490, 45))]


def test_a_bracketed_alias_stands_for_the_object_the_map_names_exactly(
        fort_gardens: list[WorldObject]) -> None:
    """Before: "Old Fort" matched "Old Fort Lane" loosely, so the garden against the lane
    passed "right beside" and led; the bracketed "Forte Vecchio" is the name the map holds."""
    text = "Right beside the Old Fort (Forte Vecchio) there's a garden."
    assert set(_leads(fort_gardens, text, "fort01")) <= {"w:priv", "w:open"}


def test_a_private_place_is_the_one_the_map_tags_access_private(
        fort_gardens: list[WorldObject]) -> None:
    """Before: "private" was no fact, so the two gardens against the fort tied."""
    text = "Right beside the Old Fort (Forte Vecchio) there's a private garden."
    assert interpret(text)[0].attributes.get("access") == "private"
    assert _leads(fort_gardens, text, "fort02") == ["w:priv"] * 3


def test_an_access_no_candidate_is_tagged_with_tells_none_apart() -> None:
    """Before: "private" was checked against every garden at the open value when none carries
    access=*, which halved each full match's bonus and narrowed the gap to the garden that
    misses "right beside" (monaco-unseen-v2 010 kept its pool but flew a second stop). Now the
    scores are those of the same text without the word."""
    objs = [_obj("r:fort", "poi", None, box(0, 0, 80, 60), name="Forte Vecchio"),
            _obj("w:near", "park", "garden", box(81, 0, 120, 40)),
            _obj("w:far", "park", "garden", box(0, 90, 40, 130))]
    sws = _world(objs, "fort03")

    def scores(text: str) -> list[tuple[str, float]]:
        interp, parse = interpret(text)
        g = ground(interp, parse, sws, seed=0, instruction=text)
        return [(c.object_id, round(c.score, 6)) for c in g.candidates]

    plain = scores("Right beside the Forte Vecchio there's a garden.")
    assert plain[0][0] == "w:near"
    assert scores("Right beside the Forte Vecchio there's a private garden.") == plain
