"""Failure classes of blind monaco-unseen-v4 (issue 11): the map's sport=football for the
"football pitch" (006), the order that separates two full matches once their capped scores read
alike (007, "the western one of the pair"), and French names written in lower case, led by a
class word that is an English word too (012, "place de la liberation", "boulevard de la
republique")."""

from __future__ import annotations

from shapely.geometry import box

from tests.agents.conftest import obj
from worlds_flow.agents.grounding.facts import settled_against, subtype_fact
from worlds_flow.agents.heuristic_interpret import interpret


def test_a_pitch_the_map_tags_sport_football_is_the_football_pitch_sought() -> None:
    """Before: sport=football was settled against the reading's soccer, so the Judge dropped the
    named Stade Municipal (7888 m2, every check passed) for a sport=soccer look-alike."""
    pitch = obj("osm:way/40", "pitch", "football", box(0, 0, 60, 100), "Stade Municipal",
                leisure="pitch", sport="football")
    assert interpret("The football pitch called Stade Municipal.")[0].target_subtype == "soccer"
    assert not settled_against(pitch, "soccer")
    assert subtype_fact(pitch, "soccer") == 1.0
    # Guard: another sport is still settled against it
    tennis = obj("osm:way/41", "pitch", "tennis", box(0, 0, 10, 10), leisure="pitch",
                 sport="tennis")
    assert settled_against(tennis, "soccer")
