"""The benchmark's episode generator: real OSM maps plus the seeded synthetic truth layer
(`sim.generate_scene`), instructions ambiguous on the map alone and separable only by observation.

Target kinds (each described by its relation to a *named anchor*, an object whose name is unique
in the prior):

- ``building``  a building (named or not; its name is never used) next to the anchor, among at
                least two buildings that the relation admits; only its roof colour family (and
                shape, when not flat) in the truth layer tells it apart from every building within
                twice the relation distance.
- ``parking``   a parking lot near the anchor, among at least two lots; the only one holding a
                vehicle of a given colour family and type.
- ``vehicle``   a vehicle absent from the map, near the anchor, parked on one of at least two map
                objects (lots or streets); the only one of its colour family and type nearby.
- ``pool``      a swimming pool the map does not hold, near the anchor, among at least two
                buildings whose yards could hold it; the only pool within twice the distance.

Rules, not tuning: the relation distances, the uniqueness radii and the templates are fixed here;
the same seed gives the same set; no episode is kept or dropped by how any policy scores it. Starts
are 150-500 m from the target at ground + 50 m (CityNav's episode generation), inside the map.
Phrasing (`eval.phrasing`) comes from several templates per kind with varied relation words,
openers and colour synonyms, so instructions read like people write.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Sequence
from typing import Any

import numpy as np

from worlds_flow.errors import ConfigError, MapError
from worlds_flow.eval.episodes import Episode, EpisodeSet
from worlds_flow.eval.phrasing import Draft, phrase
from worlds_flow.records import Pose

GENERATOR_VERSION = 1
KINDS = ("building", "parking", "vehicle", "pool")
ANCHOR_CLASSES = frozenset(
    {"building", "place_of_worship", "school", "shop", "amenity", "poi", "park", "plaza"}
)
NEXT_TO_M = 25.0  # building targets: footprint gap to the anchor
NEAR_M = 120.0  # parking lots, vehicles, pools: footprint gap to the anchor
START_MIN_M, START_MAX_M = 150.0, 500.0
START_AGL_M = 50.0
MAP_MARGIN_M = 20.0

def _family(colour: str | None) -> str | None:
    from worlds_flow.perception.lexicon import colour_family

    return colour_family(colour) if colour else None


def _norm_name(s: str) -> str:
    import unicodedata

    s = unicodedata.normalize("NFKD", s)
    return "".join(c for c in s if not unicodedata.combining(c)).casefold().strip()


class EpisodeGenerator:
    """Enumerates feasible (kind, anchor, target) drafts on one prior + scene, then phrases them."""

    def __init__(self, prior: Any, scene: Any) -> None:
        self.prior = prior
        self.scene = scene
        self.objs = prior.objects
        names = Counter(_norm_name(o.name) for o in self.objs if o.name)
        self.anchors = [
            i
            for i, o in enumerate(self.objs)
            if o.name
            and o.cls in ANCHOR_CLASSES
            and names[_norm_name(o.name)] == 1
            and len(o.name) >= 3
            and not o.footprint.is_empty
        ]
        self.buildings = np.array(
            [o.cls == "building" and o.footprint.area > 30.0 for o in self.objs]
        )
        self.parkings = np.array(
            [
                o.cls == "parking"
                and o.footprint.area > 200.0
                and o.footprint.geom_type in ("Polygon", "MultiPolygon")
                for o in self.objs
            ]
        )
        self.vehicles = scene.of_kind("vehicle")
        self.pools = [p for p in scene.of_kind("pool") if p.attributes.get("source") == "scene"]
        self._lot_vehicles: dict[str, list[Any]] = {}
        for v in self.vehicles:
            if v.on:
                self._lot_vehicles.setdefault(v.on, []).append(v)

    # --- spatial helpers (STRtree, vectorised) ------------------------------------------------
    def _near_prior(self, geom: Any, dist: float, mask: np.ndarray) -> list[int]:
        idx = self.prior.tree.query(geom, predicate="dwithin", distance=dist)
        return [int(i) for i in np.sort(idx) if mask[i]]

    def _near_items(self, kind: str, geom: Any, dist: float) -> list[Any]:
        """Truth items of ``kind`` within ``dist`` of ``geom`` (the scene's STRtree), id order."""
        idx = np.sort(self.scene.tree.query(geom, predicate="dwithin", distance=dist))
        items = [self.scene.items[int(i)] for i in idx]
        if kind == "pool":
            return [
                it for it in items if it.kind == "pool" and it.attributes.get("source") == "scene"
            ]
        return [it for it in items if it.kind == kind]

    # --- drafts per kind ----------------------------------------------------------------------
    def building_drafts(self, a: int) -> list[Draft]:
        anchor = self.objs[a]
        near = [i for i in self._near_prior(anchor.footprint, NEXT_TO_M, self.buildings) if i != a]
        if len(near) < 2:
            return []
        wide = [
            i for i in self._near_prior(anchor.footprint, 2 * NEXT_TO_M, self.buildings) if i != a
        ]
        out = []
        for i in near:
            roof = self.scene.roofs.get(self.objs[i].id)
            if roof is None:
                continue
            key = (_family(roof.colour), roof.shape)
            others = [self.scene.roofs.get(self.objs[j].id) for j in wide if j != i]
            clash = [
                r
                for r in others
                if r is None
                or (_family(r.colour), r.shape) == key
                or (roof.shape == "flat" and _family(r.colour) == key[0])
            ]
            if clash:
                continue
            out.append(
                Draft(
                    "building",
                    self.objs[i].id,
                    self.objs[i].scoring_point,
                    anchor.id,
                    anchor.name or "",
                    "next_to",
                    {
                        "colour": roof.colour,
                        "shape": roof.shape,
                        "subtype": self.objs[i].subtype or "yes",
                        "named": str(bool(self.objs[i].name)),
                    },
                    tuple(self.objs[j].id for j in near),
                    len(wide) - 1,
                )
            )
        return out

    def parking_drafts(self, a: int) -> list[Draft]:
        anchor = self.objs[a]
        lots = self._near_prior(anchor.footprint, NEAR_M, self.parkings)
        if len(lots) < 2:
            return []
        wide = self._near_prior(anchor.footprint, 2 * NEAR_M, self.parkings)
        keys = {
            j: {(_family(v.colour), v.subtype) for v in self._lot_vehicles.get(self.objs[j].id, [])}
            for j in wide
        }
        out = []
        for i in lots:
            mine = keys.get(i, set())
            others = set().union(*(keys[j] for j in wide if j != i)) if len(wide) > 1 else set()
            unique = sorted(k for k in mine - others if k[0] is not None)
            if not unique:
                continue
            fam, sub = unique[0]
            v = next(
                v
                for v in self._lot_vehicles[self.objs[i].id]
                if (_family(v.colour), v.subtype) == (fam, sub)
            )
            out.append(
                Draft(
                    "parking",
                    self.objs[i].id,
                    self.objs[i].scoring_point,
                    anchor.id,
                    anchor.name or "",
                    "near",
                    {"vehicle_colour": v.colour or fam, "vehicle_type": sub or "car"},
                    tuple(self.objs[j].id for j in lots),
                    len(wide) - 1,
                )
            )
        return out

    def vehicle_drafts(self, a: int) -> list[Draft]:
        anchor = self.objs[a]
        near = self._near_items("vehicle", anchor.footprint, NEAR_M)
        hosts = sorted({v.on for v in near if v.on})
        if len(hosts) < 2:
            return []
        wide = self._near_items("vehicle", anchor.footprint, 2 * NEAR_M)
        count = Counter((_family(v.colour), v.subtype) for v in wide)
        out = []
        for v in near:
            key = (_family(v.colour), v.subtype)
            if key[0] is None or count[key] != 1:
                continue
            out.append(
                Draft(
                    "vehicle",
                    v.id,
                    v.scoring_point,
                    anchor.id,
                    anchor.name or "",
                    "near",
                    {
                        "colour": v.colour or "",
                        "vehicle_type": v.subtype or "car",
                        "on": v.on or "",
                    },
                    tuple(hosts),
                    len(wide) - 1,
                )
            )
        return out

    def pool_drafts(self, a: int) -> list[Draft]:
        anchor = self.objs[a]
        near = self._near_items("pool", anchor.footprint, NEAR_M)
        wide = self._near_items("pool", anchor.footprint, 2 * NEAR_M)
        if len(near) != 1 or len(wide) != 1:
            return []
        yards = [i for i in self._near_prior(anchor.footprint, NEAR_M, self.buildings) if i != a]
        if len(yards) < 2:
            return []
        p = near[0]
        return [
            Draft(
                "pool",
                p.id,
                p.scoring_point,
                anchor.id,
                anchor.name or "",
                "near",
                {"on": p.on or ""},
                tuple(self.objs[j].id for j in yards),
                0,
            )
        ]

    def drafts(self, kind: str) -> list[Draft]:
        fn = {
            "building": self.building_drafts,
            "parking": self.parking_drafts,
            "vehicle": self.vehicle_drafts,
            "pool": self.pool_drafts,
        }[kind]
        out: list[Draft] = []
        for a in self.anchors:
            out.extend(fn(a))
        return out


def _start_pose(
    rng: np.random.Generator, target: tuple[float, float], bounds: tuple[float, float, float, float]
) -> Pose | None:
    x0, y0, x1, y1 = bounds
    for _ in range(64):
        r = float(rng.uniform(START_MIN_M, START_MAX_M))
        b = float(rng.uniform(0.0, 2.0 * math.pi))
        x, y = target[0] + r * math.cos(b), target[1] + r * math.sin(b)
        if (
            x0 + MAP_MARGIN_M <= x <= x1 - MAP_MARGIN_M
            and y0 + MAP_MARGIN_M <= y <= y1 - MAP_MARGIN_M
        ):
            yaw = float(rng.uniform(-180.0, 180.0))
            return Pose(x=round(x, 2), y=round(y, 2), z=START_AGL_M, yaw_deg=round(yaw, 2))
    return None


def generate(
    prior: Any,
    *,
    map_spec: str,
    name: str,
    n: int,
    seed: int = 0,
    scene_seed: int = 1,
    kinds: Sequence[str] = KINDS,
    scene: Any = None,
) -> EpisodeSet:
    """A fixed, versioned episode set on one map: ``n`` episodes, kinds taken in turn."""
    from worlds_flow.sim.scene import SCENE_VERSION
    from worlds_flow.sim.scenegen.generate import generate_scene

    bad = [k for k in kinds if k not in KINDS]
    if bad or n < 1:
        raise ConfigError(
            f"bad episode request (kinds {bad}, n={n})",
            where="generator",
            fix=f"kinds from {KINDS}, n >= 1",
        )
    scene = scene if scene is not None else generate_scene(prior, scene_seed)
    gen = EpisodeGenerator(prior, scene)
    rng = np.random.default_rng([seed, GENERATOR_VERSION])
    pools: dict[str, list[Draft]] = {}
    for k in kinds:
        ds = gen.drafts(k)
        order = rng.permutation(len(ds))
        # one draft per (anchor, target): avoid near-duplicate episodes
        seen: set[tuple[str, str]] = set()
        pools[k] = []
        for i in order:
            d = ds[int(i)]
            if (d.anchor_id, d.target_id) in seen or any(
                d.target_id == x.target_id for x in pools[k]
            ):
                continue
            seen.add((d.anchor_id, d.target_id))
            pools[k].append(d)
    if not any(pools.values()):
        raise MapError(
            f"no feasible episode on {map_spec}",
            where=map_spec,
            fix="use a map with named places, buildings and parking",
        )
    bounds = prior.bounds()
    eps: list[Episode] = []
    cursor = dict.fromkeys(kinds, 0)
    live = [k for k in kinds if pools[k]]
    while len(eps) < n and live:
        for k in list(live):
            if len(eps) >= n:
                break
            if cursor[k] >= len(pools[k]):
                live.remove(k)
                continue
            d = pools[k][cursor[k]]
            cursor[k] += 1
            start = _start_pose(rng, d.target_xy, bounds)
            if start is None:
                continue
            text, template = phrase(d, rng)
            eps.append(
                Episode(
                    episode_id=f"{name}/{len(eps):03d}",
                    instruction=text,
                    map=map_spec,
                    scene_seed=scene_seed,
                    start=start,
                    target_xy=(round(d.target_xy[0], 2), round(d.target_xy[1], 2)),
                    target_id=d.target_id,
                    target_kind=d.kind,
                    meta={
                        "anchor_id": d.anchor_id,
                        "anchor_name": d.anchor_name,
                        "relation": d.relation,
                        "attributes": d.attrs,
                        "map_candidates": list(d.map_candidates),
                        "truth_competitors": d.truth_competitors,
                        "template": template,
                        "start_distance_m": round(
                            math.hypot(start.x - d.target_xy[0], start.y - d.target_xy[1]), 1
                        ),
                    },
                )
            )
    feasible = {k: len(v) for k, v in pools.items()}
    return EpisodeSet(
        name=name,
        map=map_spec,
        generator={
            "version": GENERATOR_VERSION,
            "seed": seed,
            "scene_seed": scene_seed,
            "scene_version": SCENE_VERSION,
            "map_hash": prior.content_hash,
            "kinds": list(kinds),
            "feasible_drafts": feasible,
            "next_to_m": NEXT_TO_M,
            "near_m": NEAR_M,
            "start_m": [START_MIN_M, START_MAX_M],
            "start_agl_m": START_AGL_M,
            "attribution": "map data (c) OpenStreetMap contributors, ODbL",
        },
        episodes=tuple(eps),
    )


def generate_for_map(
    map_spec: str,
    *,
    n: int,
    seed: int = 0,
    scene_seed: int = 1,
    name: str | None = None,
    bbox: Any = None,
    kinds: Sequence[str] = KINDS,
) -> EpisodeSet:
    """Load the map's prior (cached) and generate its set; ``name`` defaults to ``<stem>-v1``."""
    from worlds_flow.paths import resolve_map
    from worlds_flow.sws.osm import load_prior

    prior = load_prior(resolve_map(map_spec), bbox)
    return generate(
        prior,
        map_spec=map_spec,
        name=name or f"{map_spec}-v{GENERATOR_VERSION}",
        n=n,
        seed=seed,
        scene_seed=scene_seed,
        kinds=kinds,
    )
