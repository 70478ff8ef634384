"""A size stated against a named object ("a bit larger than Max-Joseph-Platz", "about the size
of St. Anna", "half the size of Alder Park"), of any class: the reading cannot know that
object's area, so it states the target's as a share of it, the attribute ``area_against``
(``"LO..HI x NAME"``, either end open; ``"... x the NAME one"`` for the thing of the target's
kind at NAME, "a third the size of the Hastings Park one", `_the_one`), which grounding turns
into square metres once the name is resolved (`grounding.yardsticks`). A look-alike of the
target's own class named by no name ("smaller than the car park beside it") is a pick among
the candidates instead (`sentence.compared_extreme`). A share of an anchor said by a pronoun
("beside the big tennis court, about a third of its size") is ``"LO..HI x PHRASE"`` with that
anchor's phrase, turned into square metres once the anchor is found
(`grounding.yardsticks.area_by_anchor`)."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.measures import BAND, bound_before, bounds_said
from worlds_flow.agents.reading.picks import picks_one
from worlds_flow.agents.reading.sentence import SentenceParse, Structure, compared_with
from worlds_flow.agents.reading.streets import is_street_name

_LARGER = {"larger", "bigger", "greater"}
_SMALLER = {"smaller"}
# Words that keep a comparative close to its yardstick ("a bit larger than X": larger, within
# the band a hedged figure holds)
_CLOSE = {"bit", "little", "slightly", "somewhat", "marginally", "touch", "tad", "just"}
# "no larger than X", "not bigger than X": the other bound (at most X's area; "not much
# larger than X": at most a little above it)
_NEGATED = {"no", "not", "never"}
# Shares of the yardstick said before "the size of X" / "as big as X"
_SHARES = {"half": 0.5, "quarter": 0.25, "third": 1 / 3, "twice": 2.0, "double": 2.0,
           "same": 1.0}
_SIZE_WORDS = {"big", "large", "small"}  # "as big as X"
# A later sentence's subject that is the target's pronoun ("It is ...", "It's ...": one token)
_ITS = {"it", "it's"}
_GAP = 3  # describing words between the keyword and the name ("than the little X")
# The pronoun of an anchor and the measure after it ("its size", "their area")
_OWNERS = {"its", "their"}
_MEASURES_OWNED = {"size", "area"}
# The classes whose objects have no size to share (a street, a railway, a river)
_NO_AREA = {"road", "railway", "waterway"}
# A verb between the anchor and the share gives the share a subject of its own ("the other
# one, in X park, is ten times its size": the target's size, set against another)
_VERBS = {"is", "are", "was", "were", "'s", "being"}


def _share_before(words: list[str]) -> str:
    """The bounds (``"LO..HI"``, shares of the yardstick) the words before "the size of" / "as
    big as" state: "half", "a quarter", "twice", "three times", with the bound said before it
    ("a bit over twice": a band above twice, "well over twice": at least twice, `bound_before`);
    a band around 1 when they state no share ("about the size of X")."""
    for k in range(len(words) - 1, max(-1, len(words) - 4), -1):
        w = words[k]
        share = _SHARES.get(w)
        start = k - 1 if k and words[k - 1] in ("a", "one") else k
        if w == "times" and k:
            n = V.NUMBER_WORDS.get(words[k - 1]) or (
                int(words[k - 1]) if words[k - 1].isdigit() else None)
            share, start = (float(n) if n else None), k - 1
        if share is not None:
            return bounds_said(share, *bound_before(words[:start]), digits=".3g")
    return bounds_said(1.0, "", False, digits=".3g")


def share_said(sp: SentenceParse, m: Mention) -> str | None:
    """The bounds (``"LO..HI"``, shares of the named object's area) the words before ``m``
    state, or None when they state no size."""
    words = [t.low for t in sp.toks]
    for k in range(m.start - 1, max(-1, m.start - 2 - _GAP), -1):
        w = words[k]
        if w == "than" and k:
            before = words[max(0, k - 4):k - 1]
            close = bool(_CLOSE & set(before))
            if _NEGATED & set(before):
                close = "much" in before
                if words[k - 1] in _LARGER:
                    return f"..{1 + BAND:g}" if close else "..1"
                if words[k - 1] in _SMALLER:
                    return f"{1 - BAND:g}.." if close else "1.."
                return None
            if words[k - 1] in _LARGER:
                return f"1..{1 + BAND:g}" if close else "1.."
            if words[k - 1] in _SMALLER:
                return f"{1 - BAND:g}..1" if close else "..1"
            return None  # "taller than X", "further than X": no area
        if w in ("of", "as") and k and words[k - 1] == "size":
            return _share_before(words[:k - 1])  # "about half the size of X"
        if w == "as" and k >= 2 and words[k - 1] in _SIZE_WORDS and words[k - 2] == "as":
            return _share_before(words[:k - 2])  # "twice as big as X"
    return None


def _picks_there(st: Structure, sp: SentenceParse) -> bool:
    """The sentence holds the pick of one member from the plural target ("There are a few
    playgrounds in X. Fly to the unnamed one, a little bigger than Y"): it speaks of the
    member sought."""
    t = st.target
    if t is None or not t.plural:
        return False
    low = [x.low for x in sp.toks]
    return picks_one(st) and any(w == "the" and "one" in low[i + 1:i + 4]
                                 for i, w in enumerate(low)) or _superlative_pick(low)


def _superlative_pick(low: list[str]) -> bool:
    """"Three pools ... Go to the biggest, a bit over twice the size of X": "the" and a
    superlative with no noun of its own picks the member sought of the plural target, and what
    the sentence says of size is that member's."""
    return any(w == "the" and low[i + 1] in V.SUPERLATIVE_WORDS and (
        i + 2 >= len(low) or not low[i + 2].isalpha() or low[i + 2] == "one")
        for i, w in enumerate(low[:-1]))


def area_against(st: Structure) -> str | None:
    """``"LO..HI x NAME"``: the target's size stated against a named object in the sentence
    that says the target or one about it ("It is a bit larger than X", "It's about a quarter
    the size of X", "... Fly to the unnamed
    one, a bit larger than X"), else None."""
    t = st.target
    if t is None:
        return None
    for i, sp in enumerate(st.sentences):
        if i != st.target_sent and not (sp.toks and sp.toks[0].low in _ITS) and \
                not (i > st.target_sent and _picks_there(st, sp)):
            continue
        for m in sp.mentions:
            if m is t or not m.named or not compared_with(sp, m):
                continue
            share = share_said(sp, m)
            if share is not None:
                return f"{share} x {_the_one(sp, m) or m.phrase}"
    return _share_of_an_anchor(st, t)


def _share_of_an_anchor(st: Structure, t: Mention) -> str | None:
    """``"LO..HI x PHRASE"``: the target's size said as a share of the anchor said just before
    "its size" in the target's own sentence ("the pitch beside the big tennis court, about a
    third of its size"), else None. Unread, the share said nothing, and the anchor's look-alikes
    of every size stayed level with the target."""
    if not 0 <= st.target_sent < len(st.sentences):
        return None
    sp = st.sentences[st.target_sent]
    words = [x.low for x in sp.toks]
    anchors = {id(f.mention) for f in st.anchors}
    for k, w in enumerate(words[:-1]):
        if w not in _OWNERS or words[k + 1] not in _MEASURES_OWNED or not any(
                x in _SHARES and x != "same" or x == "times" for x in words[max(0, k - 4):k]):
            continue  # ("about its size" may be the target's own: no share, nothing read)
        # the anchor the target is placed by, first after it ("beside the court off X Road")
        m = next((m for m in sp.mentions if m is not t and t.start < m.start and m.end <= k
                  and id(m) in anchors and m.cls not in _NO_AREA
                  and not is_street_name(m.phrase.lower().split())), None)
        if m is None:
            return None
        if _VERBS & set(words[m.end:k]):
            return None
        start = k - 1 if words[k - 1] == "of" else k  # "a third of its size"
        return f"{_share_before(words[:start])} x {m.phrase}"
    return None


def _the_one(sp: SentenceParse, m: Mention) -> str | None:
    """"a third the size of the Hastings Park one": a name between "the" and "one" is where
    the yardstick is, and "one" the target's kind (the skate park at that park, not the park):
    ``"the NAME one"``, which grounding resolves to the thing of that kind at NAME; None when
    the name is the yardstick itself."""
    toks = sp.toks
    if m.start and toks[m.start - 1].low == "the" and m.end < len(toks) and \
            toks[m.end].text == "one":
        return f"the {m.phrase} one"
    return None
