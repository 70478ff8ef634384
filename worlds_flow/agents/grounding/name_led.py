"""Names led by a class word of another language ("Jardin X", "Parc Y", `LEADING_HEADS`): the
word is what the name's giver called the place, not how the map classes it. A zoo is named "Le
Jardin Animalier"; a name label the map holds as a bare point (a cadastre's place name, with no
class of its own) is named "Jardin des Oliviers" while a park of a similar name lies in another
town. So an object carrying the name as written (its article aside: the words drop "Le") is the
target named, whatever its class (not a stop or district named after it), and the stated places
choose between the namesakes of the class and the map's bare names (`anchors.by_the_places`)."""

from __future__ import annotations

from worlds_flow.agents.grounding.names import own_names
from worlds_flow.agents.heuristic_interpret import ParsedAnchor
from worlds_flow.agents.reading.name_heads import LEADING_HEADS
from worlds_flow.records import Interpretation
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.names import normalize_name
from worlds_flow.sws.state import StructuredWorldState
from worlds_flow.tools.sws import find_objects

# The articles a name may open with in the map or in the words, not both ("Le Jardin X" said
# "jardin X"; "The Y" said "Y")
_ARTICLES = frozenset({"the", "le", "la", "les", "l", "el", "il", "lo", "los", "las", "o", "os",
                       "as", "der", "die", "das"})


def _unarticled(norm: str) -> str:
    """The normalised name without a leading article ("l'" normalises to "l")."""
    words = norm.replace("'", " ").split()
    return " ".join(words[1:] if len(words) > 1 and words[0] in _ARTICLES else words)


def led_by_its_class(interp: Interpretation, own: ParsedAnchor) -> bool:
    """The class sought is the one the target's own name says by its leading class word of
    another language ("le jardin animalier": a park by "jardin")."""
    words = _unarticled(normalize_name(own.phrase)).split()
    head = LEADING_HEADS.get(words[0]) if len(words) >= 2 else None
    return head is not None and head[0] == interp.target_class


# Objects named after the place they serve or lie in, never that place: a stop or station
# ("Jardin Exotique" the bus stop), a district's name point (the suburb "Jardin Exotique")
_NAMED_AFTER_A_PLACE = frozenset({"bus_stop", "stop_position", "station", "platform", "halt",
                                  "tram_stop", "stop", "suburb", "neighbourhood", "quarter",
                                  "locality", "village", "town", "hamlet", "city"})


def carries_the_name(o: WorldObject, own: ParsedAnchor) -> bool:
    """One of the object's own names is the phrase, an article at its start aside; not an
    object named after the place (`_NAMED_AFTER_A_PLACE`)."""
    if o.subtype in _NAMED_AFTER_A_PLACE:
        return False
    want = _unarticled(normalize_name(own.phrase))
    return any(_unarticled(n) == want for n, _w in own_names(o))


def with_name_led(namesakes: list[WorldObject], sws: StructuredWorldState,
                  interp: Interpretation, own: ParsedAnchor) -> list[WorldObject]:
    """The namesakes of the class sought, then every bare name the map holds for it (a point
    or area with the name and no class of its own: a cadastre's place name), when that class is
    only the one the name's leading word says: candidates for the stated places to choose
    among. (A stop, a museum or a district named so is another thing.)"""
    if not led_by_its_class(interp, own):
        return namesakes
    seen = {o.id for o in namesakes}
    return [*namesakes, *(o for o, _s in find_objects(sws, name=own.phrase, limit=40)
                          if o.id not in seen and o.cls == "poi" and o.subtype is None
                          and carries_the_name(o, own))]


def as_its_kind(interp: Interpretation, lead: WorldObject) -> Interpretation:
    """The reading seeking the named object's own class (a zoo, a bare name point), not the
    one the name's leading word says: its views and checks are of what the map holds."""
    return interp.model_copy(update={"target_class": lead.cls, "target_subtype": lead.subtype,
                                     "in_prior": True})
