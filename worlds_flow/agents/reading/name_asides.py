"""A bracket after a name that says what kind of place the name is ("by St Mary-le-Bow (a Wren
church)", "behind the Crown (an old coaching inn)"): an aside on that name, not another object.
It opens with an indefinite article and ends in a noun of the vocabulary, right after a
capitalised word. Read as written, its noun became the sought object ("a Wren church" the
target, "Wren" its name) although the sentence named its target after a colon; the name
before it already says which place is meant, so the aside is taken out before reading."""

from __future__ import annotations

import re

from worlds_flow.agents.reading.words import object_word

# "Name (a|an word word ... noun)": at most six words, no bracket or sentence end inside
_ASIDE = re.compile(r"(?<=[A-Za-z'\u2019.-])(\s*)\(\s*(?:a|an)\s+([^()\n.;:!?]{1,60}?)\s*\)",
                    re.I)


def _is_aside(before: str, said: str) -> bool:
    words = said.split()
    if not words or len(words) > 6:
        return False
    name = re.search(r"([A-Za-z'\u2019.-]+)\s*$", before)
    if name is None or not name.group(1)[:1].isupper():
        return False  # "the shed (a small one)": a bracket after a common noun, not a name
    return object_word(words[-1].lower().strip(",")) is not None


def name_asides_dropped(text: str) -> str:
    """The text without the brackets that say what a name before them is."""
    out: list[str] = []
    at = 0
    for m in _ASIDE.finditer(text):
        if _is_aside(text[:m.start()], m.group(2)):
            out.append(text[at:m.start()])
            at = m.end()
    out.append(text[at:])
    return "".join(out)
