"""Vertical words ("below", "above") against a long or raised object: near it, not a compass side.

"Two beaches lie just below the Basse Corniche", "the garden on the slope above Oakvale": what
lies below a road, a terrace or a cliff lies on its downhill side, which the map (flat, with no
heights) cannot tell; read as a compass side ("south of" the road) it sends the search to
whatever lies south of a road that runs 2 km along a slope. Only a frame the words give the
map's own ("below X on the map", "seen from above") makes "below" the map's down, its south.
A building or other object the words give a class keeps the compass reading: a describer of an
aerial image ("the car below the hotel") means the image's down. "Beneath" / "under" X are read
as "under" (`relations`): under a bridge, which grounding checks as near.
"""

from __future__ import annotations

from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.relations import RelOcc
from worlds_flow.agents.reading.sentence import SentenceParse

_VERTICAL = {"below": "south_of", "above": "north_of"}
# Objects that run a long way (a side of one is no compass side a few metres off)
_LONG_CLASSES = {"road", "railway", "waterway"}
# Words that make the map (or an image of it) the frame, whose down is south
_MAP_FRAMES = {"map", "maps", "image", "picture", "photo", "screen", "satellite"}
_FROM_ABOVE = (("from", "above"), ("from", "the", "air"), ("aerially",), ("overhead",))


def _map_framed(sp: SentenceParse) -> bool:
    """The sentence speaks of the map or a view from above: "below X on the map"."""
    words = [t.low for t in sp.toks]
    for i, w in enumerate(words):
        if w in _MAP_FRAMES and i >= 1 and words[i - 1] in ("the", "a", "this", "our"):
            return True
        if any(tuple(words[i:i + len(f)]) == f for f in _FROM_ABOVE):
            return True
    return False


def vertical_relation(sp: SentenceParse, r: RelOcc, obj: Mention, rel: str) -> str:
    """The relation of "below / above X" to obj: near where X runs long (a road, a railway, a
    river: a terrace or a cliff road is a road) or is a name the words give no class (a
    district, a road, a hill: "above Fontvieille") and no map frame is stated; rel otherwise."""
    if r.words not in _VERTICAL or rel != _VERTICAL[r.words] or _map_framed(sp):
        return rel
    extended = obj.cls in _LONG_CLASSES or (obj.kind == "name" and obj.cls is None)
    return "near" if extended else rel
