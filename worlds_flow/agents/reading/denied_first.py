"""An object denied first and the one meant said against it: "It isn't the garden on X I want
-- it's the little playground inside it", "Not the shed by the gate but the greenhouse behind
it". The denied object is no target; the one meant is, and its "it" is the denied object, where
that object stands. Read as written, the denied object became the target and the one meant a
place it contains. Apart from `corrections` because nothing said is taken back: the first
object stays as the place the second is set against."""

from __future__ import annotations

import re

# A sentence opening "It isn't" / "It's not" / "Not" + the denied phrase + an optional "I want"
# + the turn to the one meant ("-- it's", ", but", "; it's") + that phrase, up to its "it" and
# what follows
_DENIED = re.compile(
    r"(?P<open>(?:^|(?<=[.!?]\s))(?:it\s+isn't|it\s+is\s+not|it's\s+not|it\s+isnt|not)\s+)"
    r"(?P<denied>(?:the|that|this)\s+[^.;!?\u2013\u2014]+?)"
    r"(?:\s+(?:I|we|you)\s+(?:want|mean|need|am\s+after|'m\s+after|are\s+after|'re\s+after))?"
    r"\s*(?:(?:(?:--|-|\u2013|\u2014|,|;)\s*)+(?:but\s+)?|but\s+)(?:it's|it\s+is|its)?\s*"
    r"(?P<meant>(?:the|a|an)\s+[^.;!?]*?)\bit\b(?P<rest>[^.;!?]*)", re.I)

# "one" standing for a noun said before: the phrases are of one kind
_ONE = re.compile(r"\bones?\b", re.I)


def denied_first(text: str) -> str:
    """The text with each "not X (I want) -- it's Y ... it" said as "It's Y ... X": the one meant
    set against the denied object by its words. A denial whose second phrase does not point
    back with "it" is left as written (nothing says where the one meant stands), and so is one
    of a look-alike ("the silver one next to it", "not the one with the clock tower"): its "one"
    takes the denied object's noun, which `Reader` reads from the words as said."""
    def said(m: re.Match[str]) -> str:
        if _ONE.search(m.group("meant")) or _ONE.search(m.group("denied")):
            return m.group(0)  # "Not the white car, the silver one next to it": a look-alike
        opening = "It's " if m.group("open")[:1].isupper() else "it's "
        return f"{opening}{m.group('meant')}{m.group('denied').strip()}{m.group('rest')}"
    return _DENIED.sub(said, text)
