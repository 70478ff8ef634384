"""The loader's one streaming pyosmium pass over an OSM file (step 1 of `sws.osm`): nodes, ways and
the areas libosmium assembles, filtered in C++ so that Python touches only candidate objects, each
classified (`sws.classify`) and kept as columns with its geometry as WGS84 WKB. Kept apart from
the vectorised steps that follow because it is the part bound to pyosmium's object model.

What a city costs here is per object, not per tag: each call into pyosmium's C++ (pybind11) costs
about as much as a few lines of Python, so the loop makes as few of them as it can (one id call
gives an area's origin and number; a node's location comes in its point WKB, decoded for all
nodes at once), and what follows from the tags alone is worked out once per distinct tag map
(`_Distinct`)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from itertools import repeat
from pathlib import Path

import numpy as np

from worlds_flow.errors import MapError
from worlds_flow.sws.classify import (
    AREA_KEYS,
    LINE_KEYS,
    POINT_KEYS,
    Classified,
    classify_area,
    classify_line,
    classify_point,
    is_line_way,
    names_of,
)
from worlds_flow.sws.model import read_only

BBox = tuple[float, float, float, float]

TagItems = tuple[tuple[str, str], ...]
"""An object's tags as read from osmium, in file order: the key of `_Distinct`."""

Record = tuple[Mapping[str, str], Mapping[str, str], Classified | None]
"""What the tags give an object: (tags view, name fields view, class or None: not an object)."""


class Collected:
    """Columns gathered during the pyosmium pass: ids, each object's `Record` (objects with
    equal tags share one) and its WGS84 WKB (lines and areas as bytes; nodes as osmium's hex)."""

    def __init__(self) -> None:
        self.ids: list[str] = []
        self.records: list[Record] = []
        self.wkb: list[bytes] = []  # hex from osmium, stored as bytes: half the memory
        self.pt_ids: list[str] = []
        self.pt_records: list[Record] = []
        self.pt_wkb: list[str] = []
        self.ways = 0
        self.incomplete_ways = 0
        self.areas_read = 0  # assembled areas with a class key (the others stay in C++)

    def point_lonlat(self) -> np.ndarray:
        """(n, 2) WGS84 coordinates of the kept nodes, from their point WKB in one pass: each is
        the same 21 bytes (little-endian 2D Point, then x and y as doubles), so the joined hex
        is one array of records; any other layout is parsed by shapely."""
        n = len(self.pt_wkb)
        raw = bytes.fromhex("".join(self.pt_wkb))
        if len(raw) == 21 * n:
            rec = np.frombuffer(raw, dtype=_WKB_POINT)
            if (rec["order"] == 1).all() and (rec["type"] == 1).all():
                return np.column_stack([rec["x"], rec["y"]])
        import shapely

        return shapely.get_coordinates(shapely.from_wkb(self.pt_wkb))


_WKB_POINT = np.dtype([("order", "u1"), ("type", "<u4"), ("x", "<f8"), ("y", "<f8")])
"""A little-endian 2D WKB Point, packed (21 bytes)."""

_ONE_PART_MULTIPOLYGON = "010600000001000000"
"""Hex WKB header of a little-endian MultiPolygon (type 6) with one part."""


class _Distinct(dict[TagItems, Record]):
    """The `Record` of each distinct tag map under one class rule, worked out once: a city
    repeats its tag maps (porto's 26 k objects have 6 k distinct ones, 7 k of them just
    ``building=yes``), so the rule, the name fields and the read-only views are made per
    distinct map. Indexed by the tags as osmium gives them (a tuple of pairs, cheaper than the
    dict they become); a repeated map costs one dict lookup in C."""

    def __init__(self, rule: Callable[[dict[str, str]], Classified | None]) -> None:
        super().__init__()
        self.rule = rule

    def __missing__(self, items: TagItems) -> Record:
        # unpacked pair by pair: dict(items) would copy each Tag into a list first (a tuple
        # subclass is no exact tuple), a third of the dict's cost
        d = {k: v for k, v in items}
        rec = self[items] = (read_only(d), read_only(names_of(d)), self.rule(d))
        return rec


def area_origin(area_id: int) -> tuple[bool, int]:
    """(made from a way, the way's or relation's id) of a libosmium area id, which is
    2 * |that id|, + 1 for a relation, signed like it: what ``Area.from_way()`` and
    ``Area.orig_id()`` compute in C++ (``orig_id`` divides toward zero), without the two calls."""
    half, odd = divmod(abs(area_id), 2)
    return not odd, half if area_id >= 0 else -half


def _way_area_rule(d: dict[str, str]) -> Classified | None:
    """A closed way's area: none where the way is drawn as a line (`is_line_way`)."""
    return None if is_line_way(d) else classify_area(d)


def _line_rule(d: dict[str, str]) -> Classified | None:
    return classify_line(d) if is_line_way(d) else None


def read_osm(path: Path) -> tuple[Collected, BBox | None]:
    """The one pyosmium pass: every candidate object's id, class, tags and WGS84 WKB, and the
    file header's bbox (None when it has none). MapError for unreadable or corrupt input."""
    import osmium

    col = Collected()
    wkb = osmium.geom.WKBFactory()
    point_wkb, line_wkb, area_wkb = wkb.create_point, wkb.create_linestring, wkb.create_multipolygon
    # Filters run in C++ after the location and area handlers (which see every object), so only
    # what can become an object reaches Python: nodes with a point key (`POINT_KEYS`), ways with
    # a line key (every closed way still reaches the area assembler), and assembled areas with a
    # key that classify_area reads.
    node_filter = osmium.filter.KeyFilter(*POINT_KEYS).enable_for(osmium.osm.NODE)
    way_filter = osmium.filter.KeyFilter(*LINE_KEYS).enable_for(osmium.osm.WAY)
    area_filter = osmium.filter.KeyFilter(*AREA_KEYS).enable_for(osmium.osm.AREA)
    kinds = osmium.filter.EntityFilter(osmium.osm.NODE | osmium.osm.WAY | osmium.osm.AREA)
    way_areas, relation_areas = _Distinct(_way_area_rule), _Distinct(classify_area)
    lines, points = _Distinct(_line_rule), _Distinct(classify_point)
    ids, records, wkbs = col.ids, col.records, col.wkb
    pt_ids, pt_records, pt_wkb = col.pt_ids, col.pt_records, col.pt_wkb
    areas_read = ways = incomplete = 0
    try:
        fp = (
            osmium.FileProcessor(str(path))
            .with_locations()
            .with_areas()
            .with_filter(node_filter)
            .with_filter(way_filter)
            .with_filter(area_filter)
            .with_filter(kinds)
        )
        hb = fp.header.box()
        header_bbox: BBox | None = None
        if hb.valid():
            header_bbox = (
                hb.bottom_left.lon,
                hb.bottom_left.lat,
                hb.top_right.lon,
                hb.top_right.lat,
            )
        area_t, way_t = osmium.osm.Area, osmium.osm.Way
        for o in fp:
            kind = type(o)
            data = getattr(o, "_pyosmium_data", None)  # the C++ object: skips the wrappers
            if data is None:  # a pyosmium that lacks that internal: the public API
                oid, t = o.id, tuple(o.tags)
            else:  # exactly tags_size() entries from the C++ iterator: TagList's own iteration
                # ends on a StopIteration thrown through pybind11 (2.5x slower over a city), and
                # map over repeat(iterator) is the loop in C
                oid = data.id()
                t = tuple(map(data.tags_next, repeat(data.tags_begin(), data.tags_size())))
            if kind is area_t:
                areas_read += 1
                from_way, oid = area_origin(oid)
                rec = (way_areas if from_way else relation_areas)[t]
                if rec[2] is None:
                    continue
                try:
                    g = area_wkb(o)
                except Exception:  # ring assembly produced nothing usable
                    continue
                ids.append(f"osm:way/{oid}" if from_way else f"osm:relation/{oid}")
                records.append(rec)
                # libosmium writes every area as a MultiPolygon; a one-part one (nearly all) is
                # kept as its Polygon's WKB, which follows the 9-byte header: cheaper than
                # cloning the part out of the parsed geometry afterwards
                wkbs.append(bytes.fromhex(g[18:] if g.startswith(_ONE_PART_MULTIPOLYGON) else g))
            elif kind is way_t:  # a way with a highway, railway or waterway key
                ways += 1
                # Fast path: the WKB has as many points as the way has nodes (the factory drops
                # nodes without a location, and repeated nodes); else check every node. The
                # count follows from the hex's length (a 9-byte header, 16 bytes a point).
                try:
                    g = line_wkb(o)
                except Exception:  # fewer than 2 usable nodes
                    g = ""
                npts = (len(g) - 18) >> 5 if g else -1
                nn = len(o.nodes) if data is None else data.nodes().size(data)
                if npts != nn and not all(n.location.valid() for n in o.nodes):
                    incomplete += 1
                    continue
                if not g:  # a degenerate way (one node): nothing to draw
                    continue
                rec = lines[t]
                if rec[2] is None:
                    continue
                ids.append(f"osm:way/{oid}")
                records.append(rec)
                wkbs.append(bytes.fromhex(g))
            else:  # a node with a point key (name, brand, natural, man_made, tourism)
                rec = points[t]
                if rec[2] is None:
                    continue
                try:  # its location, as WKB: one call, where reading it would be four
                    g = point_wkb(o)
                except Exception:  # a node without a valid location
                    continue
                pt_ids.append(f"osm:node/{oid}")
                pt_records.append(rec)
                pt_wkb.append(g)
        col.areas_read, col.ways, col.incomplete_ways = areas_read, ways, incomplete
    except MapError:
        raise
    except Exception as e:  # osmium raises RuntimeError for unreadable / corrupt input
        raise MapError(
            f"cannot read OSM data: {e}",
            where=str(path),
            fix="check that the file is a complete .osm XML or .osm.pbf file (re-download it)",
        ) from e
    return col, header_bbox
