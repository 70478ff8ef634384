"""A place named twice: "On Centralgatan, the Keskuskatu walking street, five trees stand": the
apposition after the name ("the" + a name + the kind of place) restates the place the
preposition put the target at, in the city's other language or by another name, and says what
kind of place it is. Read as one comma-set phrase it became a second name ("walking street")
and the target's own name; read as the preposition said twice ("On Centralgatan on the
Keskuskatu walking street, ...") both names and the kind place the target, as the words mean."""

from __future__ import annotations

import re

from worlds_flow.agents.reading.words import object_word

# The prepositions that place the target at a place ("on", "in", "along", ...): what the
# apposition restates is where the target is.
_PLACING = r"(?i:on|in|at|along|inside|by|beside|near)"
_NAME = r"[A-Z][\w'.-]*(?:\s+[A-Z][\w'.-]*)*"
_RESTATED = re.compile(
    r"(?P<lead>(?:^|[.!?]\s+|\b)(?P<prep>" + _PLACING + r")\s+)(?P<name>" + _NAME + r")"
    r"\s*,\s*the\s+(?P<other>" + _NAME + r")\s+(?P<kind>(?:[a-z]+\s+){0,2}(?P<head>[a-z]+))"
    r"\s*,")


def restated_places(text: str) -> str:
    """"PREP X, the Y <kind>," -> "PREP X PREP the Y <kind>,": the apposition's name is the
    same place as X's. Only where the apposition ends at a comma, its name is capitalised and
    its last word is a noun of a place or object ("walking street", "old market hall"): "At
    Kamppi, the Tennispalatsi building, ..." too, never "On Elm Street, the Green Cafe sits"."""
    def put(m: re.Match[str]) -> str:
        if object_word(m.group("head")) is None:
            return m.group(0)
        return (f"{m.group('lead')}{m.group('name')} {m.group('prep').lower()} the "
                f"{m.group('other')} {m.group('kind')},")
    return _RESTATED.sub(put, text)
