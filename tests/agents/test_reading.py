"""The reading pipeline, one failure class per test, on invented sentences (never the dev texts).

Each test states a general rule of how people write descriptions; every one of them failed on the
first-noun interpreter this pipeline replaced (see /work/notes/interp.md for the before table).
"""

from __future__ import annotations

import random
import string

import pytest

from worlds_flow.agents.heuristic_interpret import interpret, parse_from_interpretation
from worlds_flow.agents.reading.tokens import ascii_digits
from worlds_flow.records import Interpretation


def _rels(it: Interpretation) -> dict[str, str]:
    return {a.phrase: a.relation or "" for a in it.anchors}


# --- the sought object, not the first noun ------------------------------------------------------
@pytest.mark.parametrize(("text", "cls", "anchor", "rel"), [
    ("On the east side of Maple Road there is a blue van.", "vehicle", "Maple Road", "east_of"),
    ("At the very end of Oak Street, this small shed with a green door.", "building", "Oak Street",
     "at_end_of"),
    ("With the Grand Hotel on the left, the white car is parked by the kerb.", "vehicle",
     "Grand Hotel", "right_of"),
    ("If you're facing Rose Cottage from Mill Lane, this is the building attached to it on the "
     "right.", "building", "Rose Cottage", "attached_to"),
])
def test_a_locating_opener_is_not_the_target(text: str, cls: str, anchor: str, rel: str) -> None:
    it, _ = interpret(text)
    assert it.target_class == cls
    assert _rels(it).get(anchor) == rel, it.anchors


@pytest.mark.parametrize(("text", "cls"), [
    ("The townhouse with a red door near Elm Road", "building"),
    ("A beige housing complex off Elm Road", "building"),
    ("The tall structure next to Elm Road", "building"),
    ("The football ground behind the Elm School", "pitch"),
    ("The rectangular lawn beside Elm Road", "grass"),
    ("A row of storage units along Elm Road", "building"),
    ("The narrow footpath between two houses on Elm Road", "road"),
])
def test_vocabulary_beyond_the_first_lexicon(text: str, cls: str) -> None:
    assert interpret(text)[0].target_class == cls


def test_class_words_inside_names_stay_names() -> None:
    it, _ = interpret("The grey shed next to Temple Place")
    assert it.target_class == "building"
    a = {x.phrase: x for x in it.anchors}["Temple Place"]
    assert a.named and a.cls == "road" and a.relation == "next_to"
    it, _ = interpret("A red car parked in the car park of the One Stop store")
    assert it.target_class == "vehicle"
    assert [(a.phrase, a.relation) for a in it.anchors] == [("One Stop store", "in_parking_of")]
    it, _ = interpret("The van parked on Church Lane near Park Road")
    assert _rels(it) == {"Church Lane": "along", "Park Road": "near"}
    it, _ = interpret("The small house behind Elm Football Ground")
    assert it.target_class == "building" and it.target_subtype == "house"
    assert _rels(it) == {"Elm Football Ground": "behind"}


# --- relations ------------------------------------------------------------------------------------
@pytest.mark.parametrize(("text", "phrase", "rel"), [
    ("The shed to the left of Rose Cottage", "Rose Cottage", "left_of"),
    ("The shed to the right of Rose Cottage", "Rose Cottage", "right_of"),
    ("The house next door to Rose Cottage", "Rose Cottage", "next_door"),
    ("A white van at the end of Mill Lane", "Mill Lane", "at_end_of"),
    ("The white van facing the Old Mill", "Old Mill", "facing"),
    ("A white van parked on the side of a brick building", "brick building", "on_side_of"),
    ("The van parked acroos the street from the Old Mill", "Old Mill", "across_from"),
])
def test_relation_phrases(text: str, phrase: str, rel: str) -> None:
    rels = _rels(interpret(text)[0])
    assert rels.get(phrase) == rel, rels


def test_between_and_across_carry_the_second_object() -> None:
    it, _ = interpret("The kiosk between the Old Mill and Rose Cottage")
    a = it.anchors[0]
    assert (a.phrase, a.relation) == ("Old Mill", "between")
    assert a.second is not None and a.second.phrase == "Rose Cottage"
    it, _ = interpret("The bus parked across Mill Lane from the school")
    a = it.anchors[0]
    assert (a.cls, a.relation) == ("school", "across_from")
    assert a.second is not None and a.second.phrase == "Mill Lane"


def test_superlatives_and_ordinals() -> None:
    it, _ = interpret("The blue car closest to the fountain in the parking lot of Elm Hall")
    assert it.superlative is not None and it.superlative.kind == "closest_to"
    anchored = it.anchors[it.superlative.anchor] if it.superlative.anchor is not None else None
    assert anchored is not None and anchored.cls == "water"  # amenity=fountain is water
    it, _ = interpret("The tallest building on Elm Road")
    assert it.superlative is not None and it.superlative.kind == "tallest"
    assert "size" not in it.attributes
    it, _ = interpret("The third house from the left on Elm Road")
    assert [(o.n, o.unit, o.side) for o in it.ordinals] == [(3, "house", "left")]
    it, _ = interpret("The green house on Elm Road that is 2 houses to the right of Rose Cottage")
    (o,) = it.ordinals
    assert (o.n, o.unit, o.side) == (2, "house", "right")
    assert o.anchor is not None and it.anchors[o.anchor].phrase == "Rose Cottage"
    assert _rels(it)["Rose Cottage"] == "right_of"
    it, _ = interpret("The red car 4th from the right in the top row of the parking lot")
    assert {(o.n, o.side) for o in it.ordinals} == {(4, "right"), (1, "top")}


# --- attributes -----------------------------------------------------------------------------------
def test_storeys_sizes_and_materials() -> None:
    it, _ = interpret("An 18-storey building near Elm Road")
    assert it.attributes.get("levels") == "18"
    it, _ = interpret("A small two-story house on Elm Road")
    assert it.attributes.get("levels") == "2" and it.attributes.get("size") == "small"
    it, _ = interpret("The narrow building next to Rose Cottage")
    assert it.attributes == {"size": "narrow"}
    it, _ = interpret("The long brick shed behind Rose Cottage")
    assert it.attributes == {"size": "long", "material": "brick"}


def test_roof_colour_apart_from_wall_colour() -> None:
    it, _ = interpret("A white house with a grey roof on Elm Road")
    assert it.attributes == {"wall_colour": "white", "roof_colour": "gray"}
    it, _ = interpret("A house with a red roof and yellow walls on Elm Road")
    assert it.attributes == {"roof_colour": "red", "wall_colour": "yellow"}
    it, _ = interpret("The green roofed building next to Rose Cottage")
    assert it.attributes == {"roof_colour": "green"}
    # the anchor's colours are not the target's
    it, _ = interpret("A black car in front of a building that has a red wall and a grey roof")
    assert it.attributes == {"colour": "black"}


def test_multi_word_colours_and_a_colour_in_a_later_sentence() -> None:
    it, _ = interpret("The cottage on Elm Road. It has a brown and gray roof.")
    assert it.attributes.get("roof_colour") == "brown and gray"
    it, _ = interpret("A multi-colored white and blue van near Rose Cottage")
    assert it.attributes.get("colour") == "white and blue"
    it, _ = interpret("This is a car parked near Rose Cottage, it's a red car.")
    assert it.attributes.get("colour") == "red"
    it, _ = interpret("This is a car near Rose Cottage. Its hood is blue and the roof is white.")
    assert it.attributes.get("colour") == "blue and white" and "roof_colour" not in it.attributes


# --- anchors --------------------------------------------------------------------------------------
def test_names_with_periods_apostrophes_and_connectors() -> None:
    it, _ = interpret("The shed behind St. Mary-Le-Bow on St. John's Road")
    assert _rels(it) == {"St. Mary-Le-Bow": "behind", "St. John's Road": "along"}
    it, _ = interpret("The van next to the Church of Our Lady and the Holy Cross")
    assert [a.phrase for a in it.anchors] == ["Church of Our Lady and the Holy Cross"]
    it, _ = interpret("A car at the corner of Elm Road and Oak Street")
    a = it.anchors[0]
    assert (a.phrase, a.relation, a.second.phrase if a.second else None) == (
        "Elm Road", "at_corner_of", "Oak Street")
    it, _ = interpret("The shop to the right of the B. J. K. Motors building")
    assert [a.phrase for a in it.anchors] == ["B. J. K. Motors building"]
    it, _ = interpret("the white van on elm road near the corner of oak grove road")
    assert {a.phrase for a in it.anchors} == {"elm road", "oak grove road"}
    it, _ = interpret("The house along the road named Willow lane")
    assert [(a.phrase, a.cls, a.relation) for a in it.anchors] == [("Willow lane", "road",
                                                                     "along")]


def test_the_target_itself_is_not_an_anchor() -> None:
    it, _ = interpret("The house on Elm Road. There is a tree in front of this house.")
    assert it.target_class == "building"
    assert _rels(it) == {"Elm Road": "along", "tree": "behind"}
    it, _ = interpret("A small shed on Elm Road. It has a tree behind it.")
    assert _rels(it) == {"Elm Road": "along", "tree": "in_front_of"}


def test_clauses_about_a_neighbour_car_are_context() -> None:
    it, _ = interpret("A red car on Elm Road. There is a blue car parked in front of it and a "
                      "white van under the tree across the street.")
    assert _rels(it) == {"Elm Road": "along"}
    it, _ = interpret("The grey car in between a white car and a blue car near Rose Cottage")
    assert _rels(it) == {"Rose Cottage": "near"}


def test_a_subject_placed_relative_to_the_target_gives_the_inverse() -> None:
    it, _ = interpret("The white car in the lot. There is Elm Drive to the left.")
    assert _rels(it).get("Elm Drive") == "right_of"
    it, _ = interpret("This is a grey building. Next to this building is the Old Mill.")
    assert _rels(it) == {"Old Mill": "next_to"}
    it, _ = interpret("A garden with a parking area behind it, off Elm Road")
    assert _rels(it) == {"parking area": "in_front_of", "Elm Road": "along"}


def test_a_name_repeated_or_misspelt_is_one_anchor() -> None:
    it, _ = interpret("The lawn next to Botolph Lane, with trees on the Botolph Laine side.")
    assert [a.phrase for a in it.anchors if a.named] == ["Botolph Lane"]


# --- robustness -----------------------------------------------------------------------------------
_ODD = ["", " ", ".", "...", ",,,", "the the of of", "1234", "a" * 3000, "Röd bil vid Domkyrkan",
        "🚗 near 🏠", "between and", "across from", "the 10th", "St.", "W. D. M.", "It. It. It.",
        "next to it", "There is", "on the north side of", "(((", "'s 's", "named named",
        "the road named", "closest to", "2 houses to the right of", "blue/gray/red/",
        "A\u00a0car\tnear\nElm Road", "\u200b\u200b", "CAR NEAR ELM ROAD", "a-b-c-d-e-f"]


def test_odd_inputs_never_crash() -> None:
    rng = random.Random(7)
    words = ["car", "the", "of", "near", "Road", "St.", "and", "between", "it", "this", "is",
             "red", "roof", "3rd", "from", "left", ",", ".", "named", "There", "with", "'s",
             "Elm", "house", "behind", "parking", "lot", "2", "houses", "to", "right"]
    texts = list(_ODD)
    for _ in range(300):
        n = rng.randint(1, 25)
        texts.append(" ".join(rng.choice(words) for _ in range(n)))
        texts.append("".join(rng.choice(string.printable) for _ in range(rng.randint(1, 60))))
    for t in texts:
        it, p = interpret(t)
        assert it.target, t
        assert isinstance(p.parsed, bool)
        assert parse_from_interpretation(it).target_class == it.target_class
        for a in it.anchors:
            assert a.phrase.strip(), t


def test_a_misspelt_vehicle_with_a_cue_is_still_the_target() -> None:
    it, _ = interpret("A silver cra parked next to Rose Cottage. There is a red van behind it.")
    assert it.target_class == "vehicle" and it.attributes.get("colour") == "silver"
    assert _rels(it) == {"Rose Cottage": "next_to"}


def test_a_part_of_a_named_object_and_its_size_said_later() -> None:
    it, _ = interpret("The middle part of The Old Mill House. It is a large block next to Elm "
                      "Road.")
    assert it.target_class == "building" and it.attributes.get("size") == "large"
    assert _rels(it) == {"The Old Mill House": "inside", "Elm Road": "next_to"}


@pytest.mark.parametrize(("text", "cls", "name"), [
    ("Find the Grosse Kornhalle, a six-storey building close to the church of St. Peter.",
     "building", "Grosse Kornhalle"),
    ("Go to Kornmarktplatz, the large open square next to the Old Mill House.", "plaza",
     "Kornmarktplatz"),
    ("The Escola Velha school, near the Capela Nova.", "school", "Escola Velha"),
    ("The Zeta Bank office building, six storeys high.", "building", "Zeta Bank"),
    ("Go to the little park called Elm Gardens; the Old Mill House is right next to it.", "park",
     "Elm Gardens"),
    ("Kivitalo on Rantakatu.", None, "Kivitalo"),
])
def test_a_description_that_names_its_target(text: str, cls: str | None, name: str) -> None:
    it, _ = interpret(text)
    assert it.target_class == cls and it.target_name == name


def test_comparatives_and_storeys_after_the_noun_pick_among_candidates() -> None:
    for text, kind in (("The bigger of the two buildings right beside the Old Mill.", "largest"),
                       ("A public building near Elm Square; pick the smaller one.", "smallest"),
                       ("Among the four-storey buildings near the Old Mill, find the smallest "
                        "one.", "smallest"),
                       ("The larger park near the Old Mill.", "largest")):
        it, _ = interpret(text)
        assert it.target_class in ("building", "park"), text
        assert it.superlative is not None and it.superlative.kind == kind, text
        assert "size" not in it.attributes, text
    it, _ = interpret("The tall office building of nine storeys along Elm Road.")
    assert it.attributes.get("levels") == "9"
    it, _ = interpret("Adjoining both the Old Mill and Rose Cottage there is a building.")
    assert it.target_class == "building"
    assert {a.phrase: a.relation for a in it.anchors} == {"Old Mill": "attached_to",
                                                         "Rose Cottage": "attached_to"}


def test_predicates_and_openers_of_a_second_writing_style() -> None:
    it, _ = interpret("On the north side of Elm Road you will find a tiny green-roofed shed.")
    assert it.target_class == "building"
    assert it.attributes == {"size": "small", "roof_colour": "green"}
    assert _rels(it) == {"Elm Road": "north_of"}
    it, _ = interpret("Find the biggest block on Elm Square, it is roughly 9 storeys high.")
    assert it.attributes.get("levels") == "9"
    assert it.superlative is not None and it.superlative.kind == "largest"
    it, _ = interpret("Theres a grey shed next to the Old Mill")
    assert _rels(it) == {"Old Mill": "next_to"}
    it, _ = interpret("A van parked by the Old Mill, it is red with a white stripe.")
    assert it.attributes.get("colour") == "red"
    it, _ = interpret("the pitch west of Elm Park, the one with the blue surface")
    assert it.attributes.get("colour") == "blue"
    it, _ = interpret("The parking lot with the fewest spaces near the Old Mill.")
    assert it.superlative is not None and it.superlative.kind == "smallest"
    it, _ = interpret("Next to the roundabout on Elm Way there is a small lawn.")
    assert it.target_class == "grass" and _rels(it).get("roundabout") == "next_to"


def test_a_route_description_names_its_target_at_the_end() -> None:
    it, _ = interpret("From the town hall walk north until you see a small parking lot next to "
                      "the canal, the target is the blue car parked there.")
    assert it.target_class == "vehicle" and it.attributes.get("colour") == "blue"
    assert _rels(it) == {"small parking lot": "inside", "town hall": "north_of",
                         "canal": "next_to"}


# --- interp2: classes a second differently written set showed (invented sentences) --------------
@pytest.mark.parametrize(("text", "anchor", "rel"), [
    ("A shed to the north east of the church", "church", "northeast_of"),
    ("The kiosk just south west of Bell Square", "Bell Square", "southwest_of"),
])
def test_a_compass_point_written_as_two_words(text: str, anchor: str, rel: str) -> None:
    it, _ = interpret(text)
    assert _rels(it).get(anchor) == rel, it.anchors


def test_an_office_block_with_its_floors_in_words() -> None:
    it, _ = interpret("Look at the tall office block at the south end of Elm Parade; it has about "
                      "twenty floors.")
    assert it.target_class == "building"
    assert it.attributes.get("size") == "tall"
    assert it.attributes.get("levels") == "20"
    assert "tall office block" not in _rels(it)


@pytest.mark.parametrize(("text", "sub", "anchor", "rel"), [
    ("standing next to the old oak in the car park of the Red Lion there is a green pickup truck",
     "truck", "Red Lion", "in_parking_of"),
    ("Walk to the end of Oak Lane, there you will see a blue minivan parked on the right.", "van",
     "Oak Lane", "at_end_of"),
])
def test_a_participle_or_route_opener_puts_the_sought_vehicle_last(
        text: str, sub: str, anchor: str, rel: str) -> None:
    it, _ = interpret(text)
    assert (it.target_class, it.target_subtype) == ("vehicle", sub)
    assert _rels(it).get(anchor) == rel, it.anchors


@pytest.mark.parametrize(("text", "anchor", "rel"), [
    ("a blue car parked in the loading bay of the old warehouse", "old warehouse", "in_parking_of"),
    ("a red car parked nose first against the wall of the library", "library", "next_to"),
    ("There is a square building at the back of the hospital, with a red roof.", "hospital",
     "behind"),
])
def test_generic_anchors_of_yards_walls_and_a_building_with_its_own_use(
        text: str, anchor: str, rel: str) -> None:
    it, _ = interpret(text)
    assert _rels(it).get(anchor) == rel, it.anchors


def test_a_roof_colour_in_a_trailing_clause_after_another_coloured_thing() -> None:
    it, _ = interpret("The house next to the school, it's got a green sign and a red roof.")
    assert it.attributes.get("roof_colour") == "red"
    assert "colour" not in it.attributes  # the sign's green is not the house's colour


@pytest.mark.parametrize(("text", "kind", "anchor"), [
    ("Two red cars wait side by side near the bank; pick the one further from the main road.",
     "farthest_from", "main road"),
    ("Three vans stand by the church; find the one closer to the river.", "closest_to", "river"),
])
def test_a_comparative_with_an_anchor_picks_one_of_the_group(
        text: str, kind: str, anchor: str) -> None:
    it, _ = interpret(text)
    assert it.superlative is not None and it.superlative.kind == kind
    assert it.superlative.anchor is not None
    sup_anchor = it.anchors[it.superlative.anchor]
    assert sup_anchor.phrase == anchor and not sup_anchor.named  # "the main road" is no name
    assert it.count == 1


def test_a_centre_named_by_its_use_is_a_generic_anchor() -> None:
    it, _ = interpret("a red car parked against the wall of the leisure centre")
    assert _rels(it).get("leisure centre") == "next_to", it.anchors


@pytest.mark.parametrize(("text", "anchor", "rel"), [
    ("the 3rd car from the right in the back row of the Tesco car park, it is blue", "Tesco",
     "in_parking_of"),
    ("a red car parked at the top of Castle Hill", "Castle Hill", "at_end_of"),
    ("The red car is on the far side of the street from the theatre.", "theatre", "across_from"),
])
def test_rows_of_a_named_car_park_the_top_of_a_street_and_its_far_side(
        text: str, anchor: str, rel: str) -> None:
    it, _ = interpret(text)
    assert _rels(it).get(anchor) == rel, it.anchors


def test_the_target_stated_after_a_landmark_is_placed_against_it() -> None:
    it, _ = interpret("There is a statue in the middle of the park; the target is the grassy "
                      "patch just south of it.")
    assert it.target_class == "grass"
    assert _rels(it).get("statue") == "south_of", it.anchors


@pytest.mark.parametrize(
    ("text", "street"),
    [
        ("A six floor building on Herrnstraße, not far from the Mandarin Oriental.", "Herrnstraße"),
        ("A five storey building on Rua do Cativo, close to Zeza Cortinados.", "Rua do Cativo"),
        ("The shopping centre on Keskuskatu.", "Keskuskatu"),
        ("A house on Mannerheimintie near the museum.", "Mannerheimintie"),
    ],
)
def test_on_a_street_whose_name_says_street_is_along(text: str, street: str) -> None:
    """Street names that carry their class in the word (-straße, -katu, -tie) or lead with it
    (Rua ...) are roads: "on" one reads as along (15 m), not near (60 m), so the houses of
    the neighbouring streets do not tie with the one on it."""
    interp, _ = interpret(text)
    rel = {a.phrase: a.relation for a in interp.anchors}
    assert rel.get(street) == "along", rel


# Found by mutating the mission and heldout texts (a dropped "m" before "²", two instructions run
# together): each raised inside the reader before the fixes beside it (`ascii_digits`, the
# target's own words, relation objects of another sentence, a predicate cut after "and", a
# name said after the sentence taken as said before it)
_MUTATED = [
    "The lawn of about 400 ², next to the Elm Library.",
    "Fly west over the canal to The Linden hotel; the swimming pool near it is the target. The "
    "red van -- sorry, the white one -- parked next to the bins behind Ashgrove Motors on Pellow "
    "Road",
    "Going up Cedar Lane, look for Weavers' Hall; the target is the yard just west of the hall, "
    "touching it. Coming up Ash Hill, turn right at the chapel of St Anne Within Ash; the hall "
    "right behind the chapel, east of it on Mercers Court, is Mercers' Hall.",
    "the shed behind the bakery on elm road, its fairly small and",  # cut off after "and"
    # two run together: "the road" of the first is no name said in the second (`objects`'s
    # `_name_by_its_head` took a later sentence's "Birch Road" for it, and the way rules then
    # read that mention's words in the first sentence)
    "A bench facing the Grand Hotel across the road. A blue car parked in the lot of the shop "
    "off Birch Road",
]


@pytest.mark.parametrize("text", _MUTATED)
def test_mutated_instructions_never_crash(text: str) -> None:
    it, _ = interpret(text)
    assert it.target


def test_a_superscript_digit_is_read_as_its_digit() -> None:
    assert ascii_digits("about 400 ² and 7,500 m³") == "about 400 2 and 7,500 m3"
    assert ascii_digits("plain ascii 42") == "plain ascii 42"
