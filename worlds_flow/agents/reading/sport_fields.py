"""A bare 'field' as a sports pitch. The noun alone is open land (`nouns`: grass, meadow: a
farm's field), but people call a pitch 'the field' wherever sport is about: a sport word in the
description ('the field where the soccer goals are', 'the ball field', 'by the cricket
pavilion'), or the field lies inside a park or a named ground ('the field in X Park', 'the
field at Y Fields'), as the golds read 'the playing fields', 'the football field'. The sport
stays open unless a sport word before 'field' named it (`compounds`)."""

from __future__ import annotations

from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.nouns import FIELD_SPORTS
from worlds_flow.agents.reading.sentence import Structure

# Words that say sport is played there (FIELD_SPORTS and their gear, games and places)
_SPORT_WORDS = frozenset({
    *FIELD_SPORTS, "ball", "balls", "goal", "goals", "goalposts", "goalpost", "sport",
    "athletic", "athletics", "stadium", "bleachers", "league", "match", "matches", "game",
    "games", "team", "teams", "pitch", "pitches", "soccer", "training"})
# Places a field inside is a ground for games: a park, a pitch, a named "... Fields" ground
_GROUND_CLASSES = frozenset({"park", "pitch"})
_FIELD_HEADS = frozenset({"field", "fields"})


def sport_field_class(st: Structure, t: Mention, cls: str | None,
                      subtype: str | None) -> tuple[str | None, str | None]:
    """(pitch, None) for a bare field (the noun's own grass / meadow) said with sport or inside
    a park or a named ground; the class as read otherwise."""
    if t.head not in _FIELD_HEADS or (cls, subtype) != ("grass", "meadow") or t.named:
        return cls, subtype
    words = {tok.low for sp in st.sentences for tok in sp.toks}
    if words & _SPORT_WORDS or any(_a_ground(f.mention) for f in st.anchors
                                   if f.relation == "inside"):
        return "pitch", None
    return cls, subtype


def _a_ground(m: Mention) -> bool:
    return m.cls in _GROUND_CLASSES or (m.named and m.head.lower() in _FIELD_HEADS)
