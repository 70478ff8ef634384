"""Surfaces of the truth layer: a roof colour and shape (flat, gable, hip) per building, keyed by
the building's id, and a surface colour per landuse area.
"""

from __future__ import annotations

import shapely

from worlds_flow.sim.footprints import HOUSE_TYPES, is_building
from worlds_flow.sim.scene import Roof
from worlds_flow.sim.scenegen.site import Site, choice


def roofs(site: Site) -> dict[str, Roof]:
    rng = site.rng(6)
    house_col = {"terracotta": 0.3, "dark gray": 0.3, "red": 0.1, "brown": 0.15, "gray": 0.15}
    other_col = {"gray": 0.3, "light gray": 0.25, "dark gray": 0.2, "white": 0.1,
                 "beige": 0.05, "brown": 0.05, "green": 0.03, "terracotta": 0.02}
    out: dict[str, Roof] = {}
    for o in site.objects:
        if not is_building(o) or o.footprint.geom_type not in ("Polygon", "MultiPolygon"):
            continue
        house = (o.subtype or "") in HOUSE_TYPES
        area = o.footprint.area
        rect = area / max(shapely.oriented_envelope(o.footprint).area, 1e-9)
        if house and area < 300 and rect > 0.75 and o.footprint.geom_type == "Polygon":
            shp = choice(rng, {"gable": 0.5, "hip": 0.35, "flat": 0.15})
        elif area < 700 and rect > 0.8 and o.footprint.geom_type == "Polygon":
            shp = choice(rng, {"gable": 0.3, "hip": 0.2, "flat": 0.5})
        else:
            shp = "flat"
        out[o.id] = Roof(choice(rng, house_col if house else other_col), shp, o.footprint)
    return out


def surfaces(site: Site) -> dict[str, str]:
    rng = site.rng(7)
    table = {
        "park": {"light green": 1.0}, "grass": {"light green": 1.0},
        "forest": {"dark green": 1.0}, "water": {"dark blue": 1.0},
        "parking": {"dark gray": 1.0}, "plaza": {"light gray": 0.6, "beige": 0.4},
        "school": {"light gray": 1.0}, "pitch": {"light green": 1.0},
    }
    land = {"residential": {"light gray": 1.0}, "commercial": {"light gray": 1.0},
            "construction": {"beige": 0.6, "brown": 0.4}, "cemetery": {"light green": 1.0},
            "allotments": {"light green": 0.6, "brown": 0.4}}
    out: dict[str, str] = {}
    for o in site.objects:
        if is_building(o) or o.footprint.geom_type not in ("Polygon", "MultiPolygon"):
            continue
        w = table.get(o.cls) or (land.get(o.subtype or "") if o.cls == "landuse" else None)
        if w:
            out[o.id] = choice(rng, w)
    return out
