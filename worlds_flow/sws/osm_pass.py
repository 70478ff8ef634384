"""The loader's one streaming pyosmium pass over an OSM file (step 1 of `sws.osm`): nodes, ways and
the areas libosmium assembles, filtered in C++ so that Python touches only candidate objects, each
classified (`sws.classify`) and kept as columns with its geometry as WGS84 WKB. Kept apart from
the vectorised steps that follow because it is the part bound to pyosmium's object model."""

from __future__ import annotations

from itertools import repeat
from pathlib import Path
from typing import Any

from worlds_flow.errors import MapError
from worlds_flow.sws.classify import (
    AREA_KEYS,
    LINE_KEYS,
    classify_area,
    classify_line,
    classify_point,
    is_line_way,
)

BBox = tuple[float, float, float, float]


class Collected:
    """Columns gathered during the pyosmium pass (WGS84 geometry as WKB)."""

    def __init__(self) -> None:
        self.ids: list[str] = []
        self.cls: list[str] = []
        self.sub: list[str | None] = []
        self.also: list[tuple[str, ...]] = []
        self.tags: list[dict[str, str]] = []
        self.wkb: list[bytes] = []  # hex from osmium, stored as bytes: half the memory
        self.pt_ids: list[str] = []
        self.pt_cls: list[str] = []
        self.pt_sub: list[str | None] = []
        self.pt_also: list[tuple[str, ...]] = []
        self.pt_tags: list[dict[str, str]] = []
        self.pt_lon: list[float] = []
        self.pt_lat: list[float] = []
        self.ways = 0
        self.incomplete_ways = 0
        self.areas_read = 0  # assembled areas with a class key (the others stay in C++)


_ONE_PART_MULTIPOLYGON = "010600000001000000"
"""Hex WKB header of a little-endian MultiPolygon (type 6) with one part."""


def _tags(o: object, data: Any = None) -> dict[str, str]:
    """All tags of an osmium object as a dict. ``data`` is its C++ object: reads exactly
    ``tags_size()`` entries from the C++ iterator, since TagList's own iteration ends on a
    StopIteration thrown through pybind11, which costs more than reading the tags themselves (2.5x
    slower over a city). Without it (a pyosmium that lacks that internal): the public TagList."""
    if data is None:
        return {t.k: t.v for t in o.tags}  # type: ignore[attr-defined]
    # map over repeat(iterator) is the loop in C: no comprehension frame per object
    return dict(map(data.tags_next, repeat(data.tags_begin(), data.tags_size())))


def read_osm(path: Path) -> tuple[Collected, BBox | None]:
    """The one pyosmium pass: every candidate object's id, class, tags and WGS84 WKB, and the
    file header's bbox (None when it has none). MapError for unreadable or corrupt input."""
    import osmium

    col = Collected()
    wkb = osmium.geom.WKBFactory()
    line_wkb, area_wkb = wkb.create_linestring, wkb.create_multipolygon
    # Filters run in C++ after the location and area handlers (which see every object), so only
    # what can become an object reaches Python: named/branded/natural nodes, ways with a line key
    # (every closed way still reaches the area assembler), and assembled areas with a key that
    # classify_area reads.
    node_filter = osmium.filter.KeyFilter("name", "brand", "natural").enable_for(osmium.osm.NODE)
    way_filter = osmium.filter.KeyFilter(*LINE_KEYS).enable_for(osmium.osm.WAY)
    area_filter = osmium.filter.KeyFilter(*AREA_KEYS).enable_for(osmium.osm.AREA)
    kinds = osmium.filter.EntityFilter(osmium.osm.NODE | osmium.osm.WAY | osmium.osm.AREA)
    ids, cls, sub, also, tags, wkbs = col.ids, col.cls, col.sub, col.also, col.tags, col.wkb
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
            if kind is area_t:
                col.areas_read += 1
                if data is None:
                    d = _tags(o, data)
                    from_way = o.from_way()
                else:  # _tags inlined: this loop runs once per area of a city
                    d = dict(map(data.tags_next, repeat(data.tags_begin(), data.tags_size())))
                    from_way = data.from_way()
                if from_way and is_line_way(d):
                    continue
                c = classify_area(d)
                if c is None:
                    continue
                try:
                    g = area_wkb(o)
                except Exception:  # ring assembly produced nothing usable
                    continue
                oid = o.orig_id() if data is None else data.orig_id()
                ids.append(f"osm:way/{oid}" if from_way else f"osm:relation/{oid}")
                cls.append(c[0])
                sub.append(c[1])
                also.append(c[2])
                tags.append(d)
                # libosmium writes every area as a MultiPolygon; a one-part one (nearly all) is
                # kept as its Polygon's WKB, which follows the 9-byte header: cheaper than
                # cloning the part out of the parsed geometry afterwards
                wkbs.append(bytes.fromhex(g[18:] if g.startswith(_ONE_PART_MULTIPOLYGON) else g))
            elif kind is way_t:  # a way with a highway, railway or waterway key
                col.ways += 1
                # Fast path: the WKB has as many points as the way has nodes (the factory drops
                # nodes without a location, and repeated nodes); else check every node.
                try:
                    g = line_wkb(o)
                    npts = int.from_bytes(bytes.fromhex(g[10:18]), "little")
                except Exception:  # fewer than 2 usable nodes
                    g, npts = "", -1
                nn = len(o.nodes) if data is None else data.nodes().size(data)
                if npts != nn and not all(n.location.valid() for n in o.nodes):
                    col.incomplete_ways += 1
                    continue
                if not g:  # a degenerate way (one node): nothing to draw
                    continue
                d = _tags(o, data)
                if not is_line_way(d):
                    continue
                c = classify_line(d)
                if c is None:
                    continue
                ids.append(f"osm:way/{o.id}")
                cls.append(c[0])
                sub.append(c[1])
                also.append(c[2])
                tags.append(d)
                wkbs.append(bytes.fromhex(g))
            else:  # a node with a name, brand or natural=* tag
                d = _tags(o, data)
                c = classify_point(d)
                if c is None or not o.location.valid():
                    continue
                col.pt_ids.append(f"osm:node/{o.id}")
                col.pt_cls.append(c[0])
                col.pt_sub.append(c[1])
                col.pt_also.append(c[2])
                col.pt_tags.append(d)
                col.pt_lon.append(o.location.lon)
                col.pt_lat.append(o.location.lat)
    except MapError:
        raise
    except Exception as e:  # osmium raises RuntimeError for unreadable / corrupt input
        raise MapError(
            f"cannot read OSM data: {e}",
            where=str(path),
            fix="check that the file is a complete .osm XML or .osm.pbf file (re-download it)",
        ) from e
    return col, header_bbox
