"""The locating opener of a sentence ("On the north side of X, ...", "Go to the end of Y, there
you will see ...", "Between A and B is a little garden"): where it ends, the sought object's
words begin (`sought` reads the object from there)."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.clauses import FRAME_START
from worlds_flow.agents.reading.lead_places import leads_a_place
from worlds_flow.agents.reading.sentence import SentenceParse, mention_at
from worlds_flow.agents.reading.tokens import Tok
from worlds_flow.agents.reading.way import way_of_names, way_with_no_verb
from worlds_flow.agents.reading.wholes import NamedWholeReader
from worlds_flow.agents.reading.words import object_word, route_verb

_PARTICIPLES = {"hidden", "tucked", "set", "built", "sat", "stood"}
def _said_of_an_object_after_a_comma(toks: list[Tok], k: int) -> bool:
    """"Walking from X towards Y, the first park you reach": a "you" at k after a noun phrase
    that opens with its article right after the opener's comma, with no punctuation or link
    word between, opens a clause said of that phrase (the park is what you reach), not the
    walker's main clause ("Walking along X you reach the shed", "..., and then you reach")."""
    if toks[k].low not in ("you", "you'll") or k < 3:
        return False
    comma = next((c for c in range(k - 1, 0, -1) if toks[c].punct), None)
    return comma is not None and toks[comma].low == "," and comma + 2 < k and \
        toks[comma + 1].low in ("the", "a", "an") and \
        not any(t.low in _CLAUSE_LINKS for t in toks[comma + 1:k])


_CLAUSE_LINKS = {"and", "then", "until", "when", "once", "as", "so", "but", "where", "if"}


# Verbs of a locative inversion ("..., on the east bank, is a mill"): what follows is placed
_INVERTED = {"is", "are", "stands", "sits", "lies", "stood", "sat"}
# What "you" does after a locating opener that introduces the sought object ("On the east side
# of X you will find a small house", "Coming along X you reach the old swimming hall, NAME"):
# what is found, seen or reached is sought, the words after it about that object.
_YOU_FIND = ("will", "'ll", "can", "should", "find", "see", "would", "reach")
PASSED = {"pass", "passes", "passed", "passing"}  # (of a way's landmark, said by its walker)


def _counts_them(toks: list[Tok], k: int) -> bool:
    """"(there are 3 of them in the area)", "there are three": the "there" clause at k counts
    the sought ones, it introduces no object of its own."""
    j = k + (1 if toks[k].low == "there's" else 2)
    w = toks[j].low if j < len(toks) else ""
    if not (w.isdigit() or w in V.NUMBER_WORDS and w not in ("a", "an")):
        return False
    after = [t.low for t in toks[j + 1:j + 3]]
    return not after or toks[j + 1].punct or after in (["of", "them"], ["of", "those"],
                                                      ["of", "these"])


# What the viewer sees, a side of which places a thing ("at the left of the view").
_VIEWS = {"view", "image", "picture", "screen", "photo", "frame"}


def _view_framed(toks: list[Tok]) -> int:
    """End of an opening clause that places something in the view ("Railway at the left of the
    view, ...", "River along the top of the image, ..."): a frame, like "With X at the left of
    the view,", so what follows its comma is sought; 0 when the sentence opens otherwise."""
    comma = next((k for k, t in enumerate(toks) if t.low in (",", ";")), None)
    if comma is None or comma < 4 or comma + 1 >= len(toks):
        return 0
    tail = [t.low for t in toks[comma - 3:comma]]
    return comma + 1 if tail[:2] == ["of", "the"] and tail[2] in _VIEWS else 0


class OpenerReader(NamedWholeReader):
    """Finds where a sentence's locating opener ends (`_opener_end`), over the clause reading."""

    def _opener_end(self, sp: SentenceParse) -> int:
        """End of a locating opener: "On the north side of X," / "If you're facing X ..."."""
        toks = sp.toks
        if not toks:
            return 0
        first = toks[0].low
        # past an adverb of the relation ("Diagonally across X from Y, ...", "Directly opposite");
        # "Fly up X to the park, just south of Y" opens with a verb of going, not an adverb
        lead = 1 if len(toks) > 1 and (first.endswith("ly") or leads_a_place(first) and not any(
            r.start == 0 for r in sp.relations)) and object_word(first) is None \
            and first not in V.ROUTE_VERBS else 0
        framed = _view_framed(toks)
        if framed:  # "Railway at the left of the view, the grey van ...": where X lies in view
            return framed
        said = self._after_a_comma_free_clause(sp)
        if said:  # "As you come round the bend on X the bungalow ... is on your left"
            return said
        dashed = _dash_after_places(sp, next((k for k in range(2, len(toks))
                                             if self._dashed(sp, k)), None))
        if dashed:  # "X, where Y lands on the Z side - a lawn of some 700 m2 ..."
            return dashed
        bare = way_with_no_verb(sp)
        if bare:  # "Up X, then turn into Y; the little square ... is NAME"
            return bare
        # (a way kept to, "Follow X ...", is no locating opener: its clause is read below)
        starts_rel = any(r.start == lead for r in sp.relations) and first not in ("with",) \
            and first not in V.ROUTE_VERBS
        if first in FRAME_START or starts_rel or first == "with":
            heading = _colon_ended_place(toks, frozenset(r.start for r in sp.relations))
            if heading:  # "On X at the corner of Y: the small lawn by Z, about 180 m2"
                return heading
            for k, t in enumerate(toks):
                if _inverted_at(toks, k):
                    return k + 1  # "Between A and B is a little garden, about 15 by 12 m"
                if k and (t.low == "," or t.low in ("this", "there", "there's", "it's") and k > 1):
                    # ("In the queue along X it's the third car ..., dark blue": the main
                    # clause opens at "it's" before any comma)
                    if t.low == "," and any(r.start == k + 1 for r in sp.relations):
                        continue  # "In X Park, between A and B, there is ...": one more place
                    return k + (1 if t.low == "," else 0)
                if k > 1 and t.low == "you" and k + 1 < len(toks) and toks[k + 1].low in \
                        _YOU_FIND:
                    return k  # "On the east side of X you will find a small house"
        if first in V.ROUTE_VERBS or first in _PARTICIPLES or (
                len(first) > 4 and first.endswith(("ed", "ing")) and object_word(first) is None
                and tuple(t.low for t in toks[:2]) not in V.COMPOUNDS):  # not "parking lot ..."
            # "Parked beside the shed in the yard of X there is a red van", "Go to the end of
            # X, there you will see a van": what "there is / you will see" introduces is sought
            for k in range(2, len(toks) - 1):
                nxt = toks[k + 1].low
                if (toks[k].low == "there's" or toks[k].low == "there" and nxt in (
                        "is", "are", "'s", "you", "stands", "sits")) and not _counts_them(toks, k):
                    return k
                if _said_of_an_object_after_a_comma(toks, k):
                    continue  # "Walking from X, the first park you reach": the park's clause
                if toks[k].low == "you" and (nxt in _YOU_FIND or nxt in PASSED) or \
                        toks[k].low == "you'll":
                    return k  # (what "you'll pass / see" comes to is read from there)
                if toks[k].low in _INVERTED and toks[k - 1].low == "," and nxt in ("a", "an"):
                    return k + 1  # "Follow X ...; just past Y, on the east bank, is a mill"
            stop = next((k for k, t in enumerate(toks) if k > 1 and t.low in (";", ":")), None)
            if stop is not None and stop + 1 < len(toks) and not first.endswith("ing") and (
                    any(r.start == 0 for r in sp.relations) or way_of_names(sp, stop)):
                # "Follow Rua X; the multi-storey car park along the street ...": the way kept
                # to ends at its semicolon (or colon), what follows is about the sought object
                return stop + 1
            if first.endswith("ing") and route_verb(first):
                # "Walking north up X from Y, the NAME is the building on your right": the
                # way walked ends at its comma (or semicolon: "Walking along X you come to Y;
                # the church ...", or colon: "coming along X: the little plaza ..., roughly
                # two tennis courts in size"), what follows is about the sought object
                comma = next((k for k, t in enumerate(toks) if k > 1
                              and t.low in (",", ";", ":")), None)
                if comma is not None and comma + 1 < len(toks):
                    return comma + 1
        return 0

    def _after_a_comma_free_clause(self, sp: SentenceParse) -> int:
        """Start of the main clause's subject after "As / When / If you ..." with no comma
        before its verb ("As you come round the bend on X the bungalow with the conservatory
        is on your left"): the last mention before the first "is / are / sits / stands" that
        is no relation's object; 0 when the sentence opens otherwise or a comma ends the
        clause first (read as before)."""
        toks = sp.toks
        if len(toks) < 4 or toks[0].low not in (*FRAME_START, "as", "once") or \
                toks[1].low != "you":
            return 0
        verb = next((k for k in range(3, len(toks)) if toks[k].punct or toks[k].low in (
            *_INVERTED, "'s")), None)
        if verb is None or toks[verb].punct:
            return 0
        objs = {m.start for r in sp.relations if (m := self._object_of(sp, r)) is not None}
        subj = next((m for m in reversed(sp.mentions) if m.end <= verb and
                     m.start not in objs and m.kind != "pronoun"), None)
        return subj.start if subj is not None and subj.start > 2 else 0


def _inverted_at(toks: list[Tok], k: int) -> bool:
    """"Between A and B is a little garden, about 15 by 12 metres": a locating opener's own
    verb ("is", "stands", ... then "a") before any comma puts the place first and the sought
    object after the verb (an inversion of "a little garden is between A and B"), so the
    comma that follows sets off what is said of that object, not the end of the opener."""
    return k > 1 and toks[k].low in _INVERTED and toks[k - 1].low != "," and \
        k + 1 < len(toks) and toks[k + 1].low in ("a", "an")


def _dash_after_places(sp: SentenceParse, dash: int | None) -> int:
    """Start of what follows the first dash (before token ``dash``) after a sentence opening of
    names only, placed by a "where" clause ("X, where Y lands on the Z side - a lawn of some
    700 m2 right against the bridge"): the names say where, the dash sets off the sought
    object, a noun phrase with its article; 0 otherwise ("X - the square next to Y" describes
    the named X, `target.name_of_target`)."""
    toks = sp.toks
    if dash is None or not sp.mentions or sp.mentions[0].start != 0 or \
            sp.mentions[0].kind != "name" or toks[dash].low not in ("a", "an", "the") or \
            not any(t.low == "where" for t in toks[1:dash]):
        return 0
    after = mention_at(sp, dash)
    before = [m for m in sp.mentions if m.end <= dash]
    if after is None or after.kind != "generic" or any(m.kind != "name" for m in before):
        return 0
    return dash


def _colon_ended_place(toks: list[Tok], relation_starts: frozenset[int] = frozenset()) -> int:
    """Start of what follows a locating opener that ends at a colon before any comma ("On X at
    the corner of Y: the small lawn by Z, about 180 m2"): the colon sets off the place as a
    heading, so the sought object follows it (the first comma would end the opener only within
    the target's own words); a comma before another relation (``relation_starts``) only adds
    a place to the heading ("In X, near Y: NAME, the garden"); 0 when no such colon comes
    first."""
    for k, t in enumerate(toks):
        if t.low == "," and k + 1 in relation_starts:
            continue
        if t.low in (",", ";", ".", "(", "-"):
            return 0
        if t.low == ":":
            return k + 1 if k > 1 and k + 1 < len(toks) else 0
    return 0
