"""A way whose last piece the map spells otherwise (issue 11, porto-unseen-v6 003: the funicular
mapped as "Funicular dos X" with the piece that comes out on the square as "Funicular de X"): the
pieces that meet the named way under a near-spelling of its name are the same anchor, so "at the
end of" it is measured at its real end; a way so spelled that meets none is another way, as is a
piece of another kind. Invented map and names."""

from __future__ import annotations

from shapely.geometry import LineString, box

from tests.agents.conftest import FRAME, obj
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import parse_from_interpretation
from worlds_flow.records import Anchor, Interpretation
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState

_NAME = "Funicular dos Tavra"


def _world() -> StructuredWorldState:
    """The funicular runs east in two pieces of its name (0-100, 100-200) and one spelled
    "Funicular de Tavra" (200-300) that ends on Largo Alto (a square at x 300-330); the square
    Largo Baixo lies at the other end of the named pieces' run (x 200) off to the north; a
    "Funicular de Tavra" far away meets nothing, and a footway "Funicular do Tavra" meets the
    last piece (another kind)."""
    rail = {"railway": "funicular"}
    objs = [
        obj("osm:way/1", "railway", "funicular", LineString([(0, 0), (100, 0)]), _NAME, **rail),
        obj("osm:way/2", "railway", "funicular", LineString([(100, 0), (200, 0)]), _NAME, **rail),
        obj("osm:way/3", "railway", "funicular", LineString([(200, 0), (300, 0)]),
            "Funicular de Tavra", **rail),
        obj("osm:way/4", "railway", "funicular", LineString([(900, 900), (1000, 900)]),
            "Funicular de Tavra", **rail),
        obj("osm:way/5", "road", "footway", LineString([(300, 0), (300, 50)]),
            "Funicular do Tavra", highway="footway"),
        obj("osm:way/10", "plaza", "pedestrian", box(300, -15, 330, 15), "Largo Alto",
            highway="pedestrian"),
        obj("osm:way/11", "plaza", "pedestrian", box(190, 40, 215, 60), highway="pedestrian"),
    ]
    return StructuredWorldState(PriorLayer.from_objects(
        objs, FRAME, source="memory:tavra", content_hash="tavra0000001"))


def _anchor_ids(phrase: str) -> tuple[str, ...]:
    interp = Interpretation(target="square", target_class="plaza", in_prior=True, anchors=(
        Anchor(phrase=phrase, relation="at_end_of", named=True, cls="railway"),))
    g = ground(interp, parse_from_interpretation(interp), _world(), seed=0)
    return g.anchors[0].object_ids


def test_a_piece_spelled_otherwise_that_meets_the_way_is_the_same_anchor() -> None:
    ids = _anchor_ids(_NAME)
    assert {"osm:way/1", "osm:way/2", "osm:way/3"} <= set(ids), ids


def test_a_way_so_spelled_elsewhere_or_of_another_kind_is_not() -> None:
    ids = _anchor_ids(_NAME)
    assert "osm:way/4" not in ids and "osm:way/5" not in ids, ids


def test_the_square_at_the_real_end_ranks_first() -> None:
    interp = Interpretation(target="square", target_class="plaza", in_prior=True, anchors=(
        Anchor(phrase=_NAME, relation="at_end_of", named=True, cls="railway"),))
    g = ground(interp, parse_from_interpretation(interp), _world(), seed=0)
    assert g.candidates[0].object_id == "osm:way/10", g.candidates
