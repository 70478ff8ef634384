"""Initials: a capital letter alone before another lone capital and a capitalised word ("W T
Stead", "N J Quennell") opens a person's name; a compass letter ("the N end", "E Colfax Ave")
is never followed by a second lone letter."""

from __future__ import annotations

from worlds_flow.agents.reading.tokens import Tok


def opens_initials(toks: list[Tok], i: int) -> bool:
    """Token ``i`` is a lone capital letter before a lone capital and a capitalised word of a
    name: the first of a person's initials, not a side."""
    if i + 2 >= len(toks):
        return False
    here, nxt, name = toks[i], toks[i + 1], toks[i + 2]
    return len(here.text) == 1 and len(nxt.text) == 1 and nxt.text.isupper() and \
        len(name.text) > 1 and name.cap and not name.punct
