"""Issue 11 (helsinki-unseen-v9 001 / 005's class): "a sculpture" is the sought object's class
word, the poi the map tags tourism=artwork + artwork_type=sculpture; before, "sculpture" was no
object word, so the target fell to a noun of an anchor ("X -- a sculpture inside Y, the rose
garden": the garden) or to no class at all. Invented sentences and map."""

from __future__ import annotations

from shapely.geometry import LineString, Point, box

from tests.agents.grounding_views import lead_of
from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_line, classify_point
from worlds_flow.sws.state import StructuredWorldState

ZORBLAT = "osm:node/4"
MAID = "osm:node/7"


def _gardens() -> StructuredWorldState:
    """"Quimby Gardens" (a garden) holding two artworks and a memorial; a little pool by the
    "Copper Kettle" cafe with a sculpture in it; "Lark Lane" past them."""
    objs = [
        tagged("osm:way/1", box(0, 0, 200, 200), classify_area, leisure="garden",
               name="Quimby Gardens"),
        tagged("osm:way/2", LineString([(-50, -10), (400, -10)]), classify_line,
               highway="residential", name="Lark Lane"),
        tagged("osm:node/3", Point(40, 30), classify_point, historic="memorial",
               memorial="plaque", name="Ada Voss"),
        tagged(ZORBLAT, Point(120, 150), classify_point, tourism="artwork",
               artwork_type="sculpture", name="Zorblat",
               **{"name:sv": "Zörblatt"}),
        tagged("osm:node/5", Point(160, 60), classify_point, tourism="artwork",
               artwork_type="mural", name="Pell Wall"),
        tagged("osm:way/6", box(300, 20, 304, 26), classify_area, natural="water",
               water="basin"),
        tagged(MAID, Point(302, 23), classify_point, tourism="artwork",
               artwork_type="sculpture", name="Havfrue", **{"name:en": "Merrow Maid"}),
        tagged("osm:node/8", Point(310, 35), classify_point, amenity="cafe",
               name="Copper Kettle"),
    ]
    return world(objs, "quimby01")


def test_a_sculpture_is_read_as_its_class() -> None:
    for text in ("ZORBLAT -- a sculpture inside Quimby Gardens, the old rose garden.",
                 "the sculpture in the little pool in front of the Copper Kettle cafe",
                 "A bronze sculpture by Lark Lane."):
        interp, _p = interpret(text)
        assert (interp.target_class, interp.target_subtype) == ("poi", "sculpture"), text


def test_the_named_sculpture_in_the_garden_is_the_candidate() -> None:
    assert lead_of("ZORBLAT -- a sculpture inside Quimby Gardens, the old rose garden.",
                   _gardens()) == ZORBLAT
    # the little pool the sculpture stands in is its anchor, not what is sought
    assert lead_of("the sculpture in the little pool in front of the Copper Kettle cafe",
                   _gardens()) == MAID


BOXERS = "osm:node/12"


def _square_park() -> StructuredWorldState:
    """"Tilda Park" with a sculpture the map tags amenity=artwork beside tourism=artwork (so the
    loader gives it the amenity class), a tourism=artwork relief and a bank office beside it."""
    objs = [
        tagged("osm:way/10", box(0, 0, 80, 80), classify_area, leisure="park",
               name="Tilda Park"),
        tagged("osm:node/11", Point(60, 60), classify_point, tourism="artwork",
               artwork_type="relief", name="Wave Relief"),
        tagged(BOXERS, Point(30, 40), classify_point, amenity="artwork", tourism="artwork",
               name="Brass Boxers"),
        tagged("osm:node/13", Point(40, 20), classify_point, office="financial",
               name="Tilda Bank"),
    ]
    return world(objs, "tilda01")


def test_a_named_artwork_under_another_umbrella_class_is_the_sculpture() -> None:
    """An artwork is what "sculpture" / "statue" names whichever umbrella class the map puts
    it under (amenity=artwork beside tourism=artwork): the named one is the target."""
    for text in ("The Brass Boxers sculpture, the fighters, in Tilda Park.",
                 "The Brass Boxers statue in Tilda Park."):
        assert lead_of(text, _square_park()) == BOXERS, text


def _lane_with_figures() -> StructuredWorldState:
    """A toy museum on "Pell Gasse" (a pedestrian street) with a bronze "Otter" figure (tagged
    tourism=attraction, name:en) outside it, a cafe nearby."""
    objs = [
        tagged("osm:way/11", LineString([(0, 0), (300, 0)]), classify_line,
               highway="pedestrian", name="Pell Gasse"),
        tagged("osm:node/12", Point(100, 12), classify_point, tourism="museum",
               name="Spielzeugmuseum"),
        tagged("osm:node/13", Point(100, 4), classify_point, tourism="attraction",
               name="Fischotter", **{"name:en": "Otter"}),
        tagged("osm:node/14", Point(140, 5), classify_point, amenity="cafe", name="Blue Cup"),
    ]
    return world(objs, "pell01")


def test_a_figure_is_read_as_a_sculpture() -> None:
    """"a fox figure", "the bronze figure": a carved or cast likeness, sought as a sculpture
    (before, "figure" was no object word: no target class at all)."""
    for text in ("Outside the toy museum on Pell Gasse there's an otter figure; that one.",
                 "Find the bronze figure by the old mill."):
        interp, _p = interpret(text)
        assert (interp.target_class, interp.target_subtype) == ("poi", "sculpture"), text
    assert lead_of("Outside the toy museum on Pell Gasse there's an otter figure; that one.",
                   _lane_with_figures()) == "osm:node/13"


def test_a_figure_is_read_as_a_statue_is() -> None:
    """A figure is a likeness as a statue is: its heading's name is the one it is named by."""
    for noun in ("statue", "figure"):
        interp, _p = interpret(f"Der Wanderer: the Hans Kohl {noun} between Lindenweg and "
                               "Alte Gasse, closer to Lindenweg")
        assert interp.target_name == "Der Wanderer", noun
