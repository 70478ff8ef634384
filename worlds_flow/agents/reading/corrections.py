"""A value taken back mid-sentence: "the white car ..., no wait, the grey one behind it", "with
the black roof, no sorry I mean the brown roof", "the back garden of X, no wait I mean the
front garden". The speaker means the corrected words in the place of the ones they replace;
read as written, the taken-back value becomes the target's and the correction a second object
(or a second roof). So with a name taken back ("Église X - no, sorry, I mean the Église Y"): the
withdrawn name is neither the target nor a place beside it. Apart from `tokens` because it
rewrites a phrase, not a spelling."""

from __future__ import annotations

import re

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.discourse import CONNECTORS
from worlds_flow.agents.reading.words import colour_of, object_word

# Words that take back what was just said; a correction holds at least one of _RETRACTING
# ("I mean" alone restates: "the pond, the small one I mean" keeps both).
_MARK_WORDS = r"(?:no|nope|wait|sorry|actually|actualy|i mean|or rather|my mistake|my bad)"
_RETRACTING = {"no", "nope", "wait", "sorry", "rather", "mistake", "bad"}
_CORRECTION = re.compile(
    r"(?P<cut>\s*(?:[,\u2013\u2014-]+\s*)?)\b(?P<mark>" + _MARK_WORDS + r"(?:[\s,]+" + _MARK_WORDS
    + r")*)[\s,]+(?:its\s+|it's\s+|it is\s+)?(?:the|a|an)\s+(?P<words>[a-z][a-z' ]*)", re.I)
# Modifiers a correction swaps: sides and parts ("back garden" -> "front garden")
_SIDE_MODS = {"front", "back", "rear", "left", "right", "near", "far", "top", "bottom",
              *V.DIRECTIONS, *V.SIDE_ADJECTIVES}
_SHADES = {"dark", "light", "pale", "bright", "deep"}


def _takes_back(m: re.Match[str]) -> bool:
    """Whether a matched correction's marks take something back: at least one retracting word,
    and, with no dash or comma before them, at least two marks ("no wait") or a "sorry" (speech
    written down with no commas: "the red one sorry the orange one"), so that a lone "no"
    inside a sentence ("no parking") is no correction."""
    said = {w.lower() for w in re.findall(r"[a-z]+", m.group("mark"), re.I)}
    return bool(said & _RETRACTING) and (bool(m.group("cut").strip()) or len(said) >= 2
                                         or "sorry" in said)


def _says_instead(m: re.Match[str]) -> bool:
    """A correction of a modifier may also open with a lone "I mean" ("the red van I mean the
    white van"): said before a phrase whose modifier stands for another of its own kind said
    earlier (`_replaced`), it can only take that one back (the same value restates)."""
    return _takes_back(m) or " ".join(m.group("mark").lower().split()) == "i mean"


def _kind(word: str) -> str | None:
    """What a modifier says (a colour, a side, a size), so that a correction replaces the
    modifier of its own kind."""
    if word in _SHADES or colour_of(word) is not None:
        return "colour"
    if word in _SIDE_MODS:
        return "side"
    if word in V.SIZE_WORDS:
        return "size"
    return None


def _replaced(before: str, mods: list[str], head: str) -> str | None:
    """`before` with the modifiers of the last phrase the correction restates (the same head
    noun, or for "one" the last modifier of the same kind before a noun) set to `mods`."""
    kind = _kind(mods[-1])
    words = list(re.finditer(r"[A-Za-z][\w'-]*", before))
    for k in range(len(words) - 1, 0, -1):
        w = words[k].group(0).lower()
        if head != "one" and w != head and w != head + "s":
            continue
        j = k
        while j > 0 and _kind(words[j - 1].group(0).lower()) is not None:
            j -= 1
        if j == k:
            continue
        if head == "one" and _kind(words[k - 1].group(0).lower()) != kind:
            continue
        if head != "one" and not any(_kind(x.group(0).lower()) == kind for x in words[j:k]):
            continue
        return before[:words[j].start()] + " ".join(mods) + before[words[k - 1].end():]
    return None


# A correction that restates a name: its marks, then the corrected name (capitalised)
_NAME_CORRECTION = re.compile(
    r"(?P<cut>\s*(?:[,\u2013\u2014-]\s*)?)\b(?P<mark>(?i:" + _MARK_WORDS + r"(?:[\s,]+"
    + _MARK_WORDS + r")*))[\s,]+(?:(?i:its|it's|it is)\s+)?(?P<det>(?i:the)\s+)?"
    r"(?!I\b)(?=[^\W\d_a-z])")  # (a capital that is no "I": "no wait I mean the front one")


def _name_start(before: str) -> int | None:
    """Where the name that ends `before` starts: the run of capitalised words (and the
    connectors inside a name, "Église des Carmes") back to a word of no name ("Find", "near")
    or a mark; None when `before` does not end in a capitalised word."""
    words = list(re.finditer(r"\S+", before))
    start = None
    for w in reversed(words):
        text = w.group(0)
        if text[-1] in ",;:!?" or text[-1] == "." and len(text) > 4:
            break
        low = text.lower()
        if text[0].isupper() and low not in V.COMMON:
            start = w.start()
        elif low not in CONNECTORS or start is None:
            break
    return start


def _names_corrected(text: str) -> str:
    """"Église X - no, sorry, I mean the Église Y, on ...": the withdrawn name and the marks go,
    and the corrected name stands in its place (a determiner said once)."""
    pos = 0
    while (m := _NAME_CORRECTION.search(text, pos)) is not None:
        pos = m.end()
        if not _takes_back(m):
            continue
        before = text[:m.start()]
        start = _name_start(before) if before[-1:].isalnum() else None
        if start is None:
            continue
        head = before[:start]
        det = m.group("det") or ""
        if det and re.search(r"\b(?:the|a|an)\s+$", head, re.I):
            det = ""  # "the X - no, the Y": one article
        text = head + det + text[m.end():]
        pos = len(head)
    return text


# An object noun phrase taken back for another ("a black motorbike? no, a small black car"):
# the phrase, a question mark, comma or dash, the marks, and the new phrase's article
_NOUN_CORRECTION = re.compile(
    r"\b(?P<old>(?:the|a|an)\s+(?:[a-z'-]+\s+){0,3}?(?P<head>[a-z-]+))(?P<cut>\s*[?,\u2013\u2014-]+)"
    r"\s*(?P<mark>" + _MARK_WORDS + r"(?:[\s,]+" + _MARK_WORDS + r")*)[\s,]+"
    r"(?=(?:the|a|an)\s+(?P<words>(?:[a-z'-]+\s+){0,3}[a-z'-]+))", re.I)


def _nouns_corrected(text: str) -> str:
    """The text with an object noun taken back for another of another word ("a black motorbike?
    no, a small black car, parked ..."): the withdrawn phrase and the marks go, so it is neither
    the target nor a place beside it (a modifier taken back, the same noun said again, is
    `corrected`'s)."""
    pos = 0
    while (m := _NOUN_CORRECTION.search(text, pos)) is not None:
        pos = m.end()
        mods = m.group("old").lower().split()[1:-1]
        if not _takes_back(m) or object_word(m.group("head").lower()) is None or any(
                _kind(w) is None for w in mods):  # (modifiers only: "behind the bank" is X's)
            continue
        new = next((w for w in m.group("words").lower().split() if object_word(w) is not None),
                   None)
        if new is None or new.rstrip("s") == m.group("head").lower().rstrip("s"):
            continue
        text = text[:m.start("old")] + text[m.end():]
        pos = m.start("old")
    return text


def corrected(text: str) -> str:
    """The text with each correction applied: the restated phrase takes the corrected
    modifiers and the correction clause goes (up to its comma or stop); a correction with no
    earlier phrase to restate is left as written. A name taken back is replaced by the new one
    (`_names_corrected`)."""
    text = _nouns_corrected(_names_corrected(text))
    pos = 0
    while (m := _CORRECTION.search(text, pos)) is not None:
        pos = m.end()
        if not _says_instead(m):
            continue
        words = m.group("words").split()
        mods = []
        for w in words:
            if _kind(w.lower()) is None:
                break
            mods.append(w)
        if not mods or len(mods) == len(words):
            continue
        head = words[len(mods)].lower()
        fixed = _replaced(text[:m.start()], mods, head)
        if fixed is None or not _takes_back(m) and fixed == text[:m.start()]:
            continue  # ("the grey car, I mean the grey one next to X" restates: no change)
        if m.group("cut").strip():
            text = fixed + _after_clause(text, m.end(), _dashed(m))
        else:  # no comma or dash to close it: the correction ends with its head noun
            spans = list(re.finditer(r"\S+", m.group("words")))
            text = fixed + text[m.start("words") + spans[len(mods)].end():]
        pos = len(fixed)
    return _relations_corrected(_bare_colours_corrected(text))


# A colour taken back with no noun said again: "with the blue roof no actually more like grey
# behind X", "the red car, sorry, dark red, by X"
_BARE_COLOUR = re.compile(
    r"(?P<cut>\s*(?:[,\u2013\u2014-]+\s*)?)\b(?P<mark>" + _MARK_WORDS + r"(?:[\s,]+" + _MARK_WORDS
    + r")*)[\s,]+(?:(?:more|rather)\s+like\s+|more\s+|like\s+|kind\s+of\s+|sort\s+of\s+)?"
    r"(?P<mods>(?:(?:" + "|".join(sorted(_SHADES)) + r")\s+)?[a-z]+)\b(?!\s+(?:one|ones)\b)", re.I)


def _bare_colours_corrected(text: str) -> str:
    """A correction that says only a colour ("no actually more like grey"): the colour said
    last before it takes the new value and the marks go; the sentence goes on after it."""
    pos = 0
    while (m := _BARE_COLOUR.search(text, pos)) is not None:
        pos = m.end()
        mods = m.group("mods").split()
        if not _says_instead(m) or any(_kind(w.lower()) != "colour" for w in mods) \
                or all(colour_of(w.lower()) is None for w in mods):
            continue
        nxt = re.match(r"\s*([a-z]+)", text[m.end():], re.I)
        if nxt is not None and (object_word(nxt.group(1).lower()) is not None
                                or nxt.group(1).lower() in V.PART_NOUNS):
            continue  # a noun follows: the correction names its own thing ("grey roof")
        fixed = _replaced(text[:m.start()], mods, "one")
        if fixed is None or not _takes_back(m) and fixed == text[:m.start()]:
            continue
        text = fixed + text[m.end():]
        pos = len(fixed)
    return text


def _dashed(m: re.Match[str]) -> bool:
    """Whether a correction opens with a dash ("the blue car -- sorry, the grey one -- parked
    ..."): then a dash, not only a comma, closes it."""
    return bool(re.search(r"[\u2013\u2014-]", m.group("cut")))


def _after_clause(text: str, end: int, dashed: bool) -> str:
    """What follows a correction clause that ends at or after `end`: from its comma or stop on,
    or, for a clause set off by dashes, whatever the closing dash leads back to (the sentence
    goes on: "-- sorry, the grey one -- parked next to X"); "" when nothing closes it."""
    closes = r"[,.;!?]|\s[\u2013\u2014-]+\s|--|[\u2013\u2014]" if dashed else r"[,.;!?]"
    stop = re.search(closes, text[end:])
    if stop is None:
        return ""
    if stop.group(0) in ",.;!?":
        return text[end + stop.start():]
    return " " + text[end + stop.end():].lstrip()


# A withdrawn place said again with its relation: "in front of the chemist, no, in front of
# the bakery next door to it" (the relation words restated, or not: "behind the shop, sorry,
# the pub"). `rel` is the one to three words before the withdrawn phrase.
_RELATION_CORRECTION = re.compile(
    r"\b(?P<rel>(?:[a-z]+\s+){1,3}?)(?P<old>(?:the|a|an)\s+[^,;.!?\u2013\u2014]+?)"
    r"(?P<cut>\s*[,\u2013\u2014-]+\s*)(?P<mark>" + _MARK_WORDS + r"(?:[\s,]+" + _MARK_WORDS
    + r")*)[\s,]+(?:(?P=rel))?(?P<new>(?:the|a|an)\s+)", re.I)
# "it" as the object of a place word, not a subject ("it is red", "its roof")
_OBJECT_IT = re.compile(r"(?<=\s)it\b(?!\s*(?:'s|is|has|was|s)\b)(?!')", re.I)


def _relations_corrected(text: str) -> str:
    """A place taken back and said again: the new place stands where the withdrawn one was,
    and an "it" in the correction's clause points back at the withdrawn one, which still
    places the new ("in front of the chemist, no, in front of the bakery next door to it" =
    "in front of the bakery next door to the chemist")."""
    pos = 0
    while (m := _RELATION_CORRECTION.search(text, pos)) is not None:
        pos = m.end()
        if not _takes_back(m):
            continue
        old = m.group("old").strip()
        stop = re.search(r"[,.;!?]|\s[\u2013\u2014-]+\s|--", text[m.start("new"):])
        end = m.start("new") + (stop.start() if stop else len(text) - m.start("new"))
        clause = _OBJECT_IT.sub(old, text[m.start("new"):end], count=1)
        rest = text[end:]
        if stop is not None and stop.group(0) not in ",.;!?" and _dashed(m):
            rest = " " + text[end + len(stop.group(0)):].lstrip()  # the closing dash goes
        text = text[:m.start("old")] + clause + rest
        pos = m.start("old") + len(clause)
    return text
