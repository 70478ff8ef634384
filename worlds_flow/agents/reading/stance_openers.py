"""A sentence opened by a speaker's stance adverb before it says what the target is ("Elm Garden
on Oak Street. Actually it's the smaller one of the two.", "Honestly, it's the one by the
gate"): the adverb adds nothing the map holds, yet read as the sentence's first word it hides
the restating copula ("it's the smaller one": a pick among the target's namesakes), so the pick
was lost. The adverb is dropped before "it's" / "it is" / "that's" / "the one" only; a "no" or
"wait" beside it still takes something back (`corrections`: "no actually the blue one")."""

from __future__ import annotations

import re

_STANCE = r"(?:actually|actualy|honestly|basically|really|anyway|okay|ok|well|oh)"
_OPENING = re.compile(
    r"(?P<lead>(?:^|[.!?]\s+))" + _STANCE + r"\s*,?\s+(?=(?:it's|it is|that's|that is|the one)\b)",
    re.I)


def stance_openers_dropped(text: str) -> str:
    """The text with each sentence-opening stance adverb before a restating copula dropped,
    the sentence starting at the copula."""
    return _OPENING.sub(_dropped, text)


def _dropped(m: re.Match[str]) -> str:
    return m.group("lead")
