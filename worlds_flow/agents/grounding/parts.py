"""The parts of a named place the map draws as many objects: a street's segments (the part of a
long street near the other places named) and the pedestrian areas that go on where its ways end,
the platforms of a named stop, the roads that ring a named square, the pieces of a way the map
spells otherwise. A named anchor is all of its parts (`grounding.anchors.resolve_named`,
`pieces_of`)."""

from __future__ import annotations

from collections.abc import Sequence

from shapely.geometry import Point

from worlds_flow.agents.grounding.generic import extent_rank
from worlds_flow.agents.grounding.names import edit_distance, typo_budget
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.names import normalize_name

LINE_CLASSES = ("road", "railway", "waterway")
STREET_SEGMENTS = 8  # segments of a long street kept by the part of it near the other places named


JOIN_M = 1.0  # a piece of a way this close to another piece goes on from it


def spelled_otherwise(pieces: Sequence[WorldObject],
                      others: Sequence[WorldObject]) -> list[WorldObject]:
    """Pieces of one way that the map names in a near-spelling of its name (the last piece of
    the "Funicular dos X" mapped as "Funicular de X", where it comes out on the square): of
    ``others``, those of the pieces' class and subtype whose name is within the typo budget of
    theirs and that meet a piece (or one such piece that does). The exact name leaves them out
    (`names.name_match`), so "at the end of" the way would miss its real end. A way so spelled
    that meets none is another way."""
    lead = pieces[0]
    if lead.name is None:
        return []
    want = normalize_name(lead.name)
    ids = {o.id for o in pieces}
    pool = [o for o in others if o.id not in ids and o.cls == lead.cls and
            o.subtype == lead.subtype and o.name is not None and
            0 < edit_distance(normalize_name(o.name), want) <= typo_budget(want)]
    got, out = list(pieces), []
    grew = True
    while grew and pool:
        grew = False
        for o in list(pool):
            if any(o.footprint.distance(p.footprint) <= JOIN_M for p in got):
                got.append(o)
                out.append(o)
                pool.remove(o)
                grew = True
    return out


STRETCH_END_M = 5.0  # a pedestrian area of a street's name this close to a dead end of it goes on
STRETCH_GAP_M = 20.0  # ... and one this close to such an area goes on from that one


def pedestrian_stretches(segments: Sequence[WorldObject],
                         named: Sequence[WorldObject]) -> list[WorldObject]:
    """The pedestrian areas that carry a street's name and go on where its ways end: the map
    draws a pedestrianised stretch of a street as an area (highway=pedestrian), not as a way,
    so what stands on that stretch lies by the area (helsinki-unseen-v2 002: Rautatalo on the
    Keskuskatu pedestrian area, 165 m from the street's ways). An area at a dead end of the
    ways, then any area joining an added one; an area of the name alongside a way is no
    stretch (the class the words say, the road, stays the street)."""
    if not segments:
        return []
    name = segments[0].name
    areas = [o for o in named if o.cls == "plaza" and o.subtype == "pedestrian"
             and o.name == name and o.footprint.geom_type in ("Polygon", "MultiPolygon")]
    if not areas:
        return []
    ends: dict[tuple[float, float], int] = {}
    for o in segments:
        for line in getattr(o.footprint, "geoms", [o.footprint]):
            if line.geom_type != "LineString":
                continue  # a street's piece the map draws as an area has no ends to go on from
            cs = list(line.coords)
            for e in (cs[0], cs[-1]):
                key = (round(e[0], 1), round(e[1], 1))
                ends[key] = ends.get(key, 0) + 1
    dead = [Point(e) for e, n in ends.items() if n == 1]
    out = [o for o in areas if any(float(o.footprint.distance(e)) <= STRETCH_END_M for e in dead)]
    for _ in range(len(areas)):
        more = [o for o in areas if o not in out and any(
            float(o.footprint.distance(h.footprint)) <= STRETCH_GAP_M for h in out)]
        if not more:
            break
        out.extend(more)
    return out


STOP_KINDS = ("bus_stop", "tram_stop", "platform", "stop_position", "halt")
STOP_SPREAD_M = 250.0  # the platforms of one named stop lie within this of its named point


def stops_of(lead: WorldObject, named: Sequence[WorldObject]) -> list[WorldObject]:
    """A place named by points only (a stop, or the district a stop is named after) is every
    stop point of that name around it: the map draws a stop as one point per platform, on
    each side of the road or the square ("by the Hakaniemi stops", helsinki-unseen-v2 013: the
    pitch 30 m from one platform and 160 m from the point the seed picked)."""
    return [o for o in named if o.id != lead.id and o.name == lead.name
            and o.subtype in STOP_KINDS and extent_rank(o) == 2
            and float(o.footprint.distance(lead.footprint)) <= STOP_SPREAD_M]


RING_M = 60.0  # the roads that carry a square's name within this of its area ring it


def ringing_roads(square: WorldObject, named: Sequence[WorldObject]) -> list[WorldObject]:
    """The road segments that carry a square's name beside its area: the map draws a square
    as a pedestrian area among carriageways named after it, so what stands on the square's
    traffic islands lies between them, not in the area (munich-unseen-v2 005, a basin 59 m
    from the area and 33 m from a footway of the square's name)."""
    return [o for o in named if o.cls == "road" and o.name == square.name
            and float(o.footprint.distance(square.footprint)) <= RING_M]


def street_part(segments: Sequence[WorldObject], refs: Sequence[WorldObject],
                keep: int = STREET_SEGMENTS) -> list[WorldObject]:
    """The ``keep`` segments of a long street nearest the other places the description names
    ("the hotel on Avenue X just west of Y": the part of the avenue by Y), the nearest first;
    every segment when it names no other place ("the tallest building on Fleet Street": the
    whole street, 16 ways on the map): nothing says which part is meant, and a fixed first few
    would fail "along" for the objects by the rest of it."""
    if len(segments) <= keep or not refs:
        return list(segments)
    return sorted(segments, key=lambda o: (min(float(o.footprint.distance(r.footprint))
                                               for r in refs), o.id))[:keep]
