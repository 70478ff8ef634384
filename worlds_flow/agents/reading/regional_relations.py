"""Relation phrases of Australian, Irish and Indian English ("down the back of the oval", "way
down the end of the lane", "beside to the petrol bunk"): the same relations as their British
and American forms ("at the back of", "at the end of", "beside"). `relations` reads them with
its own phrases. General forms of each register, never words of one description.
"""

from __future__ import annotations

# (phrase, relation), as `relations.RELATION_PHRASES`
REGIONAL_RELATION_PHRASES: tuple[tuple[str, str], ...] = (
    # Indian English "beside to X" (as its "near to", "opposite to"): beside X
    ("beside to", "next_to"),
    # Australian and Irish "down / out / round / up the back of X": at its back
    *((f"{lead} the back of", "behind") for lead in ("down", "out", "round", "up")),
    # "(way / right) down the (far) end of X", "up the end of X": at its end
    *((f"{way}{lead} the {far}end of", "at_end_of") for way in ("", "way ", "right ")
      for lead in ("down", "up") for far in ("", "far ", "very ")),
)
