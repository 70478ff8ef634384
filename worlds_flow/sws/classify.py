"""The documented OSM tag -> SWS semantic class mapping (classes listed in
`sws.model.PRIOR_CLASSES`).

One function per geometry kind, each a pure function of a tag dict, so the loader, the tests and a
reader of this file agree on exactly one rule.

Areas (closed ways and multipolygon relations), first match wins; ``class <- tags [subtype]``:

- parking <- amenity=parking | parking_space, building=parking [parking=* normalised to surface |
  multi-storey | underground | rooftop; building=parking -> multi-storey; default surface]
- swimming_pool <- leisure=swimming_pool [None]
- place_of_worship <- amenity=place_of_worship [religion=*]
- school <- amenity=school | college | university | kindergarten [the amenity value]
- building <- building=* other than "no" [the building value; secondary amenity / shop when tagged]
- pitch <- leisure=pitch | sports_centre | track | stadium [sport=*, else the leisure value]
- water <- natural=water, landuse=reservoir | basin, waterway=riverbank | dock, amenity=fountain
  [water=*, else the tag value]
- park <- leisure=park | garden | playground | dog_park [the leisure value]
- grass <- landuse=grass | meadow | village_green | recreation_ground, leisure=common,
  natural=grassland [the tag value]
- forest <- landuse=forest, natural=wood | scrub [the tag value]
- plaza <- highway=pedestrian drawn as an area, place=square [pedestrian | square]
- road <- any other highway=* drawn as an area (area=yes) [the highway value]
- railway <- railway=* areas (platforms, stations) [the railway value]
- shop <- shop=* [the shop value]
- amenity <- any other amenity=* [the amenity value]
- landuse <- any other landuse=*, natural=* (not coastline), leisure=*, man_made=* [the value];
  a man_made=courtyard is also a plaza (secondary class)
- poi <- any other area with a name [tourism / historic / office / ... value]

Administrative and other ``boundary=*`` multipolygons, and unnamed areas with none of the tags
above,
are not SWS objects (``None``).

A footprint that is both a building and something more specific (a church: ``building=church`` +
``amenity=place_of_worship``; a multi-storey car park: ``building=parking``) gets the specific class
and keeps ``building`` as a secondary class, so ``find(cls="building")`` still returns it.
A building that houses any other amenity or a shop (``building=yes`` + ``amenity=theatre``,
``building=retail`` + ``shop=supermarket``) stays a building and gets ``amenity`` / ``shop`` as
secondary classes, so "the theatre" finds its footprint (most venues are mapped on the building).

Lines (ways that are not areas): ``highway=*`` -> road (subtype the highway value), ``railway=*``
(rail, tram, subway, light_rail, ...; not platforms or stations) -> railway, ``waterway=*``
(river, stream, canal, drain, ditch, ...; not riverbank/dock) -> waterway. A closed highway way is a
line (a roundabout) unless it carries ``area=yes``.

Points (nodes): ``natural=tree`` -> tree; an unnamed ``tourism=artwork`` -> poi artwork, an unnamed
landmark structure (``man_made=obelisk | flagpole | mast | tower | ...``, `LANDMARK_STRUCTURES`)
-> its man_made class; any other node with a ``name`` (or ``brand``) gets the area rule's class
when it has one (shop, amenity, place_of_worship, parking, ...), else ``poi``.
"""

from __future__ import annotations

import re
from collections.abc import Mapping

# Keys copied into WorldObject.names (plus every other-language name and every addr:* key).
NAME_KEYS: tuple[str, ...] = (
    "name",
    "alt_name",
    "old_name",
    "official_name",
    "short_name",
    "loc_name",
    "reg_name",
    "name:en",
    "ref",
    "operator",
    "brand",
)

_PARKING_SUBTYPES = {
    "surface": "surface",
    "multi-storey": "multi-storey",
    "multistorey": "multi-storey",
    "multi_storey": "multi-storey",
    "underground": "underground",
    "rooftop": "rooftop",
    "lane": "surface",
    "street_side": "surface",
    "layby": "surface",
    "carports": "surface",
    "garage_boxes": "multi-storey",
    "sheds": "surface",
}
_SCHOOLS = frozenset({"school", "college", "university", "kindergarten"})
_PITCH = frozenset({"pitch", "sports_centre", "track", "stadium"})
_PARK = frozenset({"park", "garden", "playground", "dog_park"})
_GRASS_LANDUSE = frozenset({"grass", "meadow", "village_green", "recreation_ground"})
_FOREST_NATURAL = frozenset({"wood", "scrub"})
_WATER_WATERWAY = frozenset({"riverbank", "dock"})
_LINE_RAILWAY_SKIP = frozenset(
    {
        "platform",
        "station",
        "halt",
        "stop",
        "signal",
        "switch",
        "level_crossing",
        "crossing",
        "buffer_stop",
        "turntable",
        "roundhouse",
        "construction_area",
    }
)
_LINE_WATERWAY_SKIP = frozenset(
    {"riverbank", "dock", "boatyard", "fuel", "lock_gate", "weir", "waterfall"}
)
_POI_KEYS = (
    "tourism",
    "historic",
    "office",
    "craft",
    "man_made",
    "leisure",
    "place",
    "public_transport",
)

LINE_KEYS: tuple[str, ...] = ("highway", "railway", "waterway")
"""A way is a line object only if it has one of these keys (`is_line_way`): the loader drops
other ways in C++, before they reach Python."""

AREA_KEYS: tuple[str, ...] = (
    "building",
    "amenity",
    "leisure",
    "landuse",
    "natural",
    "waterway",
    "highway",
    "place",
    "railway",
    "shop",
    "man_made",
    "name",
)
"""`classify_area` gives a class only to an area with one of these keys (the keys its rules
test; ``boundary`` / ``type`` only rule areas out): the loader drops other areas in C++, before
they reach Python. tests/sws/test_classify.py checks it on every area of every ../shared map."""

Classified = tuple[str, str | None, tuple[str, ...]]
"""(class, subtype, secondary classes)."""


_NAME_KEY_SET = frozenset(NAME_KEYS)


# A name in another language ("name:sv", "alt_name:fi", "name:zh-Hant"): a bilingual city names
# each street twice (Helsinki's Eteläranta is also Södra Kajen), and either name is the street.
LANGUAGE_NAME = re.compile(
    r"(?:alt_|old_|official_|short_|loc_|reg_)?name:[a-z]{2,3}(?:-[A-Za-z]{2,8})?")


def names_of(tags: Mapping[str, str]) -> dict[str, str]:
    """The name fields Find searches: NAME_KEYS (in that order), then the names in other
    languages (`LANGUAGE_NAME`) and every ``addr:*`` key (in tag order). Most objects of a city
    have none of them, so all are ruled out first by tests that run in C (a set test over the
    keys, substring searches over them joined): 2.7x faster than testing each key, and this runs
    once per object of a city."""
    out = {k: tags[k] for k in NAME_KEYS if k in tags} if not _NAME_KEY_SET.isdisjoint(tags) else {}
    keys = "\n".join(tags)
    if "name:" in keys:  # a key may hold "name:" inside it ("name:etymology"): the pattern decides
        for k, v in tags.items():
            if k not in out and LANGUAGE_NAME.fullmatch(k):
                out[k] = v
    if "addr:" in keys:  # a key may hold "addr:" inside it: the loop decides
        for k, v in tags.items():
            if k.startswith("addr:"):
                out[k] = v
    return out


def _parking_subtype(tags: Mapping[str, str]) -> str:
    p = tags.get("parking")
    if p is not None:
        return _PARKING_SUBTYPES.get(p, p)
    if tags.get("building") in ("parking", "garages"):
        return "multi-storey"
    return "surface"


# Structures that stand on their own as a point people name by their kind (a mast): a poi, as
# the gold readings class them ("a mast" is poi or building, never a land use)
_POI_STRUCTURES = frozenset({"mast"})


def man_made_class(value: str) -> Classified:
    """The class of a structure tagged man_made=<value>: a mast a poi, the rest (a chimney, a
    pier, a works) landuse objects of the SWS. The one place that says so: the reader's
    structure nouns take their class from here, so "a 12-metre mast" seeks the class its masts
    are loaded in. A courtyard is an open yard people walk through, what other maps draw as a
    pedestrian area: "the courtyard" finds it among the plazas too."""
    if value in _POI_STRUCTURES:
        return ("poi", value, ())
    return ("landuse", value, ("plaza",) if value == "courtyard" else ())


def classify_area(tags: Mapping[str, str]) -> Classified | None:
    """Class of a closed way / multipolygon with these tags, or None when it is not an SWS
    object."""
    building = tags.get("building")
    is_building = building is not None and building != "no"
    also: tuple[str, ...] = ("building",) if is_building else ()
    amenity = tags.get("amenity")
    leisure = tags.get("leisure")
    landuse = tags.get("landuse")
    natural = tags.get("natural")

    if amenity in ("parking", "parking_space") or building == "parking":
        return ("parking", _parking_subtype(tags), also)
    if leisure == "swimming_pool":
        return ("swimming_pool", None, also)
    if amenity == "place_of_worship":
        return ("place_of_worship", tags.get("religion"), also)
    if amenity in _SCHOOLS:
        return ("school", amenity, also)
    if is_building:
        # A building that houses an amenity or a shop (a theatre: building=yes + amenity=theatre;
        # a supermarket: building=retail + shop=supermarket) is also found as that: "the theatre"
        # is this footprint, seen from above.
        shop = tags.get("shop")
        if amenity is None:
            return ("building", building, () if shop is None else ("shop",))
        return ("building", building, ("amenity",) if shop is None else ("amenity", "shop"))
    if leisure in _PITCH:
        return ("pitch", tags.get("sport") or leisure, ())
    if (
        natural == "water"
        or landuse in ("reservoir", "basin")
        or tags.get("waterway") in _WATER_WATERWAY
        or amenity == "fountain"
    ):
        return (
            "water",
            tags.get("water") or natural or landuse or tags.get("waterway") or amenity,
            (),
        )
    if leisure in _PARK:
        return ("park", leisure, ())
    if landuse in _GRASS_LANDUSE or leisure == "common" or natural == "grassland":
        return ("grass", landuse or leisure or natural, ())
    if landuse == "forest" or natural in _FOREST_NATURAL:
        return ("forest", landuse or natural, ())
    highway = tags.get("highway")
    if highway == "pedestrian" or tags.get("place") == "square":
        return ("plaza", "pedestrian" if highway == "pedestrian" else "square", ())
    if highway is not None:
        return ("road", highway, ())
    railway = tags.get("railway")
    if railway is not None:
        return ("railway", railway, ())
    if "shop" in tags:
        return ("shop", tags["shop"], ())
    if amenity is not None:
        return ("amenity", amenity, ())
    if landuse is not None:
        return ("landuse", landuse, ())
    if natural is not None and natural != "coastline":
        return ("landuse", natural, ())
    if leisure is not None:
        return ("landuse", leisure, ())
    if "boundary" in tags or tags.get("type") == "boundary":
        return None
    if "man_made" in tags:
        return man_made_class(tags["man_made"])
    if "name" in tags:
        for k in _POI_KEYS:
            if k in tags:
                return ("poi", tags[k], ())
        return ("poi", None, ())
    return None


def is_line_way(tags: Mapping[str, str]) -> bool:
    """True for ways drawn as lines (roads, railways, waterways), so their closed-way area is not
    used."""
    if tags.get("area") == "yes":
        return False
    if "highway" in tags:
        return True
    r = tags.get("railway")
    if r is not None and r not in _LINE_RAILWAY_SKIP:
        return True
    w = tags.get("waterway")
    return w is not None and w not in _LINE_WATERWAY_SKIP


def classify_line(tags: Mapping[str, str]) -> Classified | None:
    """Class of a line way (road / railway / waterway); None for other ways."""
    h = tags.get("highway")
    if h is not None:
        return ("road", h, ())
    r = tags.get("railway")
    if r is not None and r not in _LINE_RAILWAY_SKIP:
        return ("railway", r, ())
    w = tags.get("waterway")
    if w is not None and w not in _LINE_WATERWAY_SKIP:
        return ("waterway", w, ())
    return None


# Free-standing structures mapped as a node that people are sent to by their kind, named or not
# ("the flagpole by the gate", "the obelisk in the square"): not a camera, a street cabinet or a
# survey point.
LANDMARK_STRUCTURES = frozenset({
    "obelisk", "flagpole", "mast", "tower", "chimney", "cross", "maypole", "water_tower",
    "lighthouse", "windmill", "beacon", "communications_tower"})
POINT_KEYS: tuple[str, ...] = ("name", "brand", "natural", "man_made", "tourism")
"""A node is a point object only if it has one of these keys (`classify_point`): the loader drops
other nodes in C++, before they reach Python."""


def classify_point(tags: Mapping[str, str]) -> Classified | None:
    """Class of a node: trees always; a work of art (tourism=artwork) and a landmark structure
    (`LANDMARK_STRUCTURES`: man_made=obelisk, =flagpole, ...) named or not; other nodes only when
    named (a named POI)."""
    if tags.get("natural") == "tree":
        return ("tree", tags.get("leaf_type") or tags.get("species") or tags.get("genus"), ())
    if "name" not in tags and "brand" not in tags:
        if tags.get("tourism") == "artwork":
            return ("poi", "artwork", ())
        man_made = tags.get("man_made")
        if man_made in LANDMARK_STRUCTURES:
            return man_made_class(man_made)
        return None
    c = classify_area(tags)
    if c is None or c[0] in ("road", "railway"):  # bus stops, stations, crossings
        for k in _POI_KEYS:
            if k in tags:
                return ("poi", tags[k], ())
        sub = tags.get("highway") or tags.get("railway")
        return ("poi", sub, ())
    return c
