"""The land a named place stands on ("the Seminário Maior grounds", "the Abbey grounds"): the
place's own area, so the name says its class without the site noun, as "the school grounds" is
the school's mapped area (`generics`); "X Ground" is a sports ground (`name_heads`)."""

from __future__ import annotations

from worlds_flow.agents.reading.tokens import Tok

_SITE_HEADS = frozenset({"grounds"})


def site_end(toks: list[Tok], a: int, b: int) -> int:
    """End of the words of a name toks[a:b] that say its class: before a last site noun ("the
    Seminário Maior grounds" is of the class "Seminário Maior" says: none of its own)."""
    return b - 1 if b - a > 1 and toks[b - 1].low in _SITE_HEADS else b
