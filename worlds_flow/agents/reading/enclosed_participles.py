"""A participle of enclosing with its particle, said before a noun as one adjective but written
apart ("the fenced in tennis court", "a walled in garden", "the roped off area"): read as the
hyphened adjective ("fenced-in") it stands for. Written apart, its "in" read as a relation and
the noun after it as a place the target lay inside, the target left nameless."""

from __future__ import annotations

import re

_ENCLOSING = ("fenced", "walled", "hedged", "railed", "roped", "cordoned", "boarded", "gated",
              "screened", "closed", "sealed", "taped", "blocked", "boxed", "hemmed")
# What begins a place phrase or a clause after the particle: then it is a verb's, and the
# words after it are no noun it modifies ("a car boxed in by two vans", "walled in brick")
_NO_NOUN_AFTER = ("the", "a", "an", "this", "that", "its", "their", "by", "with", "from", "on",
                  "at", "to", "of", "and", "or", "but", "for", "front", "between", "behind",
                  "it", "them", "there", "here", "is", "are", "was", "were", "brick", "stone")
_APART = re.compile(
    r"(^|[.!?;]\s+|\b(?:the|a|an|this|that|its|one)\s+)"
    r"(" + "|".join(_ENCLOSING) + r")\s+(in|off|up)\s+"
    r"(?!(?:" + "|".join(_NO_NOUN_AFTER) + r")\b)(?=[a-z])", re.I)


def enclosures_joined(text: str) -> str:
    """"The fenced in tennis court" -> "The fenced-in tennis court"."""
    return _APART.sub(lambda m: f"{m.group(1)}{m.group(2)}-{m.group(3)} ", text)
