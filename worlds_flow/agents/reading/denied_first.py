"""An object denied first and the one meant said against it: "It isn't the garden on X I want
-- it's the little playground inside it", "Not the shed by the gate but the greenhouse behind
it". The denied object is no target; the one meant is, and its "it" is the denied object, where
that object stands. Read as written, the denied object became the target and the one meant a
place it contains. Apart from `corrections` because nothing said is taken back: the first
object stays as the place the second is set against. A one meant that does not point back
("Not the German soldiers' grave -- the Finnish Soldiers' Grave, also in X") is read alone: the
denied look-alike is no target nor a place beside it."""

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

# The same denial whose one meant runs to its sentence's end with no "it" pointing back
_DENIED_ALONE = re.compile(
    _DENIED.pattern.split("(?P<meant>")[0] + r"(?P<meant>(?:the|a|an)\s+[^.;!?]*)", re.I)

# "one" standing for a noun said before: the phrases are of one kind
_ONE = re.compile(r"\bones?\b", re.I)


def _meant_head(meant: str) -> str:
    """The one meant up to its first comma: a "the one on X" set after it in apposition ("the
    other Alpha statue, the one on X") is that object's own, not a "one" taking the denied
    object's noun."""
    return meant.split(",", 1)[0]


def denied_first(text: str) -> str:
    """The text with each "not X (I want) -- it's Y ... it" said as "It's Y ... X": the one meant
    set against the denied object by its words; one whose second phrase does not point back
    with "it" is said as the one meant alone (`_meant_alone`). A look-alike's denial stays as
    written ("the silver one next to it", "not the one with the clock tower"): its "one" takes
    the denied object's noun, which `Reader` reads from the words as said."""
    def said(m: re.Match[str]) -> str:
        if _ONE.search(_meant_head(m.group("meant"))) or _ONE.search(m.group("denied")):
            return m.group(0)  # "Not the white car, the silver one next to it": a look-alike
        opening = "It's " if m.group("open")[:1].isupper() else "it's "
        return f"{opening}{m.group('meant')}{m.group('denied').strip()}{m.group('rest')}"
    return _DENIED_ALONE.sub(_meant_alone, _DENIED.sub(said, text))


def _meant_alone(m: re.Match[str]) -> str:
    """ "Not X -- the Y, also in Z" said as "The Y, also in Z": with no "it" the one meant is not
    set against the denied object, so the denied object, a look-alike the speaker rules out, is
    left unsaid (read as written it was the target, named, and it won). A look-alike's "one"
    ("not the big pond, the small one") stays as written: it takes the denied object's noun."""
    meant = m.group("meant")
    if (_ONE.search(_meant_head(meant)) or _ONE.search(m.group("denied"))
            or re.search(r"\bit\b", meant, re.I)):
        return m.group(0)
    return (meant[:1].upper() if m.group("open")[:1].isupper() else meant[:1]) + meant[1:]
