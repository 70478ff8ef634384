"""The documented OSM tag -> class rule (sws.classify)."""

from __future__ import annotations

from pathlib import Path

import pytest

from worlds_flow import paths
from worlds_flow.sws.classify import (
    AREA_KEYS,
    classify_area,
    classify_line,
    classify_point,
    is_line_way,
    names_of,
)
from worlds_flow.sws.model import PRIOR_CLASSES


@pytest.mark.parametrize(
    ("tags", "expected"),
    [
        ({"building": "yes"}, ("building", "yes", ())),
        (
            {"building": "church", "amenity": "place_of_worship", "religion": "christian"},
            ("place_of_worship", "christian", ("building",)),
        ),
        # a building that houses a venue or a shop is also found as one ("the theatre")
        ({"building": "yes", "amenity": "theatre"}, ("building", "yes", ("amenity",))),
        ({"building": "retail", "shop": "supermarket"}, ("building", "retail", ("shop",))),
        ({"amenity": "parking"}, ("parking", "surface", ())),
        ({"amenity": "parking", "parking": "multi-storey"}, ("parking", "multi-storey", ())),
        ({"building": "parking"}, ("parking", "multi-storey", ("building",))),
        ({"amenity": "parking", "parking": "underground"}, ("parking", "underground", ())),
        ({"leisure": "swimming_pool"}, ("swimming_pool", None, ())),
        ({"leisure": "pitch", "sport": "tennis"}, ("pitch", "tennis", ())),
        ({"natural": "water", "water": "pond"}, ("water", "pond", ())),
        ({"leisure": "park"}, ("park", "park", ())),
        ({"landuse": "grass"}, ("grass", "grass", ())),
        ({"landuse": "forest"}, ("forest", "forest", ())),
        ({"amenity": "school"}, ("school", "school", ())),
        ({"shop": "bakery"}, ("shop", "bakery", ())),
        ({"amenity": "cafe"}, ("amenity", "cafe", ())),
        ({"highway": "pedestrian", "area": "yes"}, ("plaza", "pedestrian", ())),
        ({"landuse": "residential"}, ("landuse", "residential", ())),
        ({"tourism": "attraction", "name": "X"}, ("poi", "attraction", ())),
        # a courtyard is an open yard, found among the plazas too ("the courtyard")
        ({"man_made": "courtyard"}, ("landuse", "courtyard", ("plaza",))),
        (
            {"man_made": "courtyard", "tourism": "attraction", "name": "X"},
            ("landuse", "courtyard", ("plaza",)),
        ),
        ({"man_made": "pier"}, ("landuse", "pier", ())),
    ],
)
def test_area_rule(tags: dict[str, str], expected: tuple) -> None:
    assert classify_area(tags) == expected
    assert expected[0] in PRIOR_CLASSES


def test_not_objects() -> None:
    assert classify_area({"boundary": "administrative", "type": "boundary"}) is None
    assert classify_area({"building": "no"}) is None
    assert classify_area({"note": "x"}) is None
    assert classify_point({"amenity": "bench"}) is None  # unnamed POI


def test_lines() -> None:
    assert classify_line({"highway": "primary"}) == ("road", "primary", ())
    assert classify_line({"railway": "tram"}) == ("railway", "tram", ())
    assert classify_line({"waterway": "river"}) == ("waterway", "river", ())
    assert classify_line({"railway": "platform"}) is None
    assert is_line_way({"highway": "primary", "junction": "roundabout"})  # closed, still a line
    assert not is_line_way({"highway": "pedestrian", "area": "yes"})
    assert not is_line_way({"waterway": "riverbank"})


def test_points_and_names() -> None:
    assert classify_point({"natural": "tree"}) == ("tree", None, ())
    assert classify_point({"name": "Bus", "highway": "bus_stop"}) == ("poi", "bus_stop", ())
    assert classify_point({"name": "Deli", "shop": "deli"}) == ("shop", "deli", ())
    tags = {"name": "A", "brand": "B", "ref": "7", "addr:street": "S", "colour": "red"}
    assert names_of(tags) == {"name": "A", "brand": "B", "ref": "7", "addr:street": "S"}


def test_names_order_and_prefix() -> None:
    """Name fields come in NAME_KEYS order, then addr:* keys in tag order (the name index and the
    cache keep that order); a key that only holds "addr:" inside it is not a name field."""
    tags = {
        "addr:street": "S",
        "brand": "B",
        "disused:addr:city": "X",
        "name": "A",
        "addr:housenumber": "3",
    }
    assert list(names_of(tags).items()) == [
        ("name", "A"),
        ("brand", "B"),
        ("addr:street", "S"),
        ("addr:housenumber", "3"),
    ]
    assert names_of({"disused:addr:city": "X", "building": "yes"}) == {}
    assert names_of({}) == {}


def test_building_uses() -> None:
    """A building's secondary classes: the amenity, then the shop, when tagged."""
    assert classify_area({"building": "yes"}) == ("building", "yes", ())
    assert classify_area({"building": "yes", "shop": "x"}) == ("building", "yes", ("shop",))
    assert classify_area({"building": "yes", "amenity": "theatre"}) == (
        "building",
        "yes",
        ("amenity",),
    )
    assert classify_area({"building": "retail", "amenity": "cafe", "shop": "x"}) == (
        "building",
        "retail",
        ("amenity", "shop"),
    )


def _area_tags(path: Path) -> list[dict[str, str]]:
    import osmium

    fp = osmium.FileProcessor(str(path)).with_areas()
    fp = fp.with_filter(osmium.filter.EntityFilter(osmium.osm.AREA))
    return [{t.k: t.v for t in o.tags} for o in fp]


_MAPS = ("helsinki_centre", "london_city", "monaco", "munich_altstadt", "porto_centre", "vancouver")


@pytest.mark.parametrize("stem", _MAPS)
def test_an_area_without_an_area_key_is_no_object(stem: str) -> None:
    """The loader keeps areas with none of AREA_KEYS in C++, so the area rule must give them no
    class: on every area the map assembles, its tags less those keys (every real mix of the other
    keys) classify as None, and each area the rule classifies has one of them."""
    m = paths.shared_map(stem)
    if m is None or not m.is_file():
        pytest.skip(f"../shared/data/osm/{stem}.osm.pbf is absent (CI has ../shared)")
    areas = _area_tags(m)
    assert len(areas) > 1000
    for tags in areas:
        rest = {k: v for k, v in tags.items() if k not in AREA_KEYS}
        assert classify_area(rest) is None, rest
        assert classify_area(tags) is None or not set(AREA_KEYS).isdisjoint(tags), tags


def test_keys_the_area_rule_reads_beside_the_area_keys_classify_nothing() -> None:
    """The other keys classify_area reads (subtypes, the boundary test, the poi subtypes) give no
    class on their own, together or with any value the rules compare them to."""
    read = ("religion", "sport", "water", "parking", "boundary", "type", "area")
    poi = ("tourism", "historic", "office", "craft", "public_transport")
    values = ("yes", "boundary", "multipolygon", "surface", "water", "pond", "museum", "square")
    for v in values:
        assert classify_area(dict.fromkeys(read + poi, v)) is None
        for k in read + poi:
            assert classify_area({k: v}) is None
