"""What is predicated of the target outside its modifiers: the adjectives a copula gives it
("it is small and red", "the roof is white"), a guess of its colour ("might be navy or black"),
appositives ("a car, small and red, ..."), verbless fragments ("Long and narrow, mostly lawn."),
attribute fragments listed with commas or labels ("grey roof, L-shaped, single story";
"Colour: blue"), and a superlative said in a clause about it ("pick the smaller one").

Each reads into an `attributes.Attrs`, as the target's modifiers do (`attributes.from_words`).
"""

from __future__ import annotations

import re

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.attributes import (
    DEGREE,
    FINISHES,
    ROOF_NOUNS,
    SURFACES,
    WALL_NOUNS,
    Attrs,
    boundary_after,
    colour_at,
    colour_runs,
    from_words,
    walls_at,
)
from worlds_flow.agents.reading.storeys import NUM as _NUM
from worlds_flow.agents.reading.storeys import compared_count, group_fact
from worlds_flow.agents.reading.words import object_word, shape_at, shape_of

_HEDGES = {"about", "around", "roughly", "some", "approximately", "nearly", "almost", "maybe"}
# A size stated as a multiple of another's ("about twice the bigger of the two pitches", "half
# the size of X", "three times the larger one"): that other is no superlative of the target's.
_MULTIPLIERS = {"twice", "thrice", "half", "double", "triple", "times"}
# Focusing adverbs before a predicative adjective ("it is only small", "it's just tiny"): they
# weigh the adjective, as a degree word does, and are no part of what is said.
_FOCUS = {"only", "just"}
_MODALS = {"might", "may", "could", "must", "should", "would"}
# Words that make the colour after them another reading of the one before ("white, possibly
# cream"): alternatives, not a second colour of the surface.
_ALTERNATIVE = {"possibly", "maybe", "perhaps", "probably", "or"}


def superlative_in(words: list[str]) -> str | None:
    """"the larger of the two", "pick the smaller one", "find the smallest one" in a clause about
    the target (not "closest to X": that one has an anchor and is a relation)."""
    for i, w in enumerate(words):
        nxt = words[i + 1] if i + 1 < len(words) else ""
        if nxt in ("to", "from", "away"):
            continue
        if w in V.SUPERLATIVE_WORDS and V.SUPERLATIVE_WORDS[w] not in ("closest_to",
                                                                       "farthest_from"):
            return V.SUPERLATIVE_WORDS[w]
        if w in V.SUPERLATIVE_WORDS and nxt == "of":
            # "the nearest of the car parks called X": measured from the place said first
            return V.SUPERLATIVE_WORDS[w]
        if w in V.COMPARATIVE_WORDS and (nxt in ("of", "one", "ones") or i and words[i - 1] in (
                "the",)) and not (i > 1 and words[i - 2] in _MULTIPLIERS):
            return V.COMPARATIVE_WORDS[w]
    return None


def _predicative(words: list[str], k: int, a: Attrs) -> None:
    """The adjectives a copula predicates of the target: "(it is) small and red", "long and
    narrow", "fairly big, rectangular": size, shape and the colour of the whole, up to the
    first word that is none of them (a noun: "it is red brick" is not read here)."""
    n = len(words)
    size = shape = None
    cols: list[str] = []
    alt = False
    while k < n:
        w = words[k]
        if w in _ALTERNATIVE and cols:
            alt = True
            k += 1
            continue
        if w in DEGREE or w in _HEDGES or w in _FOCUS or w in ("and", ",", "both"):
            k += 1  # "they are both green", "it is only small"
            continue
        if words[k + 1:k + 2] in (["shape"], ["shaped"]) and shape_of(w) is None and \
                colour_at(words, k)[0] is None:
            k += 2  # "kidney shape and light blue": a shape outside the vocabulary, then more
            continue
        c, e = colour_at(words, k)
        if c is not None:
            cols.append(c)
            k = e
            if k < n and colour_at(words, k)[0] is not None:
                k = colour_at(words, k)[1]  # "silver-grey", "blue grey": one shade, the first
            continue
        if w in V.SIZE_WORDS and w != "short":
            size = size or V.SIZE_WORDS[w]
        elif shape_at(words, k) is not None:
            shape = shape or shape_at(words, k)
        else:
            break
        k += 1
    if not (size or shape or cols):
        return
    nxt = words[k] if k < n else ""
    if not object_free(nxt) or nxt in ("roof", "roofs", "wall", "walls", "brick", "bricks") or \
            nxt in V.FEATURE_NOUNS and nxt not in SURFACES or \
            words[k - 1] != "," and (nxt != "front" and k < n and walls_at(words, k, post=True) or
                                     boundary_after(words, k)):
        return  # "it is a small red car" is the copula mention's; "red brick" is the wall's;
        # "(with) white lines", "red doors": the colour of a feature of it; "(with) blue
        # glass", "(having) red compound wall": of its walls, of its plot's wall
    if words[k - 1] != "," and (nxt in ROOF_NOUNS or (
            nxt in V.ROOF_SHAPE_WORDS or nxt in V.MATERIAL_WORDS or nxt in FINISHES) and any(
            w in ROOF_NOUNS for w in words[k + 1:k + 3])):
        return  # "with green dome roof", "green copper dome roof": the roof's colour
    a.size = a.size or size
    a.shape = a.shape or shape
    cols = list(dict.fromkeys(cols))
    if cols and not a.colours and alt and len(cols) > 1:
        a.colours, a.colour_options = cols[:1], cols  # "white, possibly cream"
    elif cols and not a.colours:
        a.colours = cols


def predicative_attrs(words: list[str], k: int) -> Attrs:
    """The adjectives a copula ending right before token k predicates (`_predicative`)."""
    a = Attrs()
    _predicative(words, k, a)
    return a


def appositive_attrs(post: list[str]) -> Attrs:
    """Adjectives set off by a comma right after the target's head: "a parked car, small and
    red, outside the shop" (the same reading as "the car is small and red")."""
    a = Attrs()
    if post[:1] == [","]:
        _predicative(post, 1, a)
    elif post and _adjective(post, 0):
        _predicative(post, 0, a)  # the adjectives after the noun: "the car red, small, ..."
    for i, w in enumerate(post):
        if w in ROOF_NOUNS | WALL_NOUNS and post[i + 1:i + 2] == ["of"] and \
                post[i + 2:i + 3] and (post[i + 2] in V.MATERIAL_WORDS or
                                       post[i + 2].removesuffix("s") in FINISHES):
            # "with roof of tiles red": the colour after the surface's material is the surface's
            cols = [c for s, _e, cs, _alt in colour_runs(post) if s == i + 3 for c in cs]
            (a.roof if w in ROOF_NOUNS else a.wall).extend(cols)
    return a


def predicate_attrs(words: list[str], *, vehicle: bool, head: str | None = None,
                    plural: bool = False) -> Attrs:
    """What a clause about the target predicates of it: "it is white with a blue stripe" (the
    colour right after the copula), "the house is small and red", "it is about 12 storeys
    high", "it has only one floor", "with the most spaces". ``head`` is the target's noun;
    a ``plural`` target is also "they" / "these" ("two courts ... they are green")."""
    a = Attrs()
    subjects = {"it", "this", "which", "that", "one"} | ({head} if head else set()) | (
        {"they", "these"} if plural else set())
    if words and adjective_fragment(words):  # a verbless sentence about it: "Long and narrow,"
        cut = next((k for k, w in enumerate(words) if w in (".", ";", "with") or w == "," and
                    k + 1 < len(words) and not _adjective(words, k + 1)), len(words))
        _predicative(words[:cut], 0, a)
    for i, w in enumerate(words):
        if w in ("is", "are", "looks") and i and (words[i - 1] in subjects or _contact_clause(
                words[:i])) or \
                w == "its" and i + 1 < len(words) and (i == 0 or (
                    words[i - 1] in (",", ";", "and") or _run_on_before(words[i - 1])) and
                    adjective_fragment(words[i + 1:])) or w == "it's":
            # "Its rectangular", "..., its white and round", a run-on "... the third shop
            # along its black": the apostrophe left out (the possessive "its white roof" has a
            # noun after the adjectives; "with its", "on its" are a possessive's)
            _predicative(words, i + 1, a)
        if w in ("is", "it's", "'s") and i + 1 < len(words) and (
                i == 0 or words[i - 1] in ("it", "this", "which", "that", "one", "colour",
                                           "color")) or w == "it's":  # "colour is white"
            k = i + 1
            while k < len(words) and words[k] in _HEDGES | {"a", "an", "all", "mostly"}:
                k += 1
            c, _e = colour_at(words, k) if k < len(words) else (None, k)
            nxt = words[_e] if c is not None and _e < len(words) else ""
            if c is not None and object_free(nxt) and not a.colours:
                a.colours = [c]
        if w == "be" and i and words[i - 1] in _MODALS and (i < 2 or words[i - 2] in (
                ",", "it", "which", "that", "and")) and not a.colours:
            # "a dark estate car, might be navy or black": a guess of its colour, alternatives
            k = i + 1
            while k < len(words) and words[k] in _HEDGES | DEGREE:
                k += 1
            runs = [r for r in colour_runs(words[k:k + 6]) if r[0] == 0]
            if runs and object_free(words[k + runs[0][1]] if k + runs[0][1] < len(words) else ""):
                cols, alt = runs[0][2], runs[0][3]
                a.colours = cols[:1] if alt else cols
                a.colour_options = cols if alt and len(cols) > 1 else []
        if w in ("storeys", "stories", "floors", "levels", "storey", "story", "floor",
                 "level") and i:
            j = i - 1
            if words[j] in _NUM and words[j] not in ("a", "an") and not group_fact(words, j) \
                    and not compared_count(words, j):
                a.levels = _NUM[words[j]]
        if w == "most" and i and words[i - 1] == "the" and a.superlative is None:
            a.superlative = "largest"  # "the car park with the most spaces"
        if w in ("fewest", "least") and i and words[i - 1] == "the" and a.superlative is None:
            a.superlative = "smallest"
    return a


# Words a possessive "its" follows ("with its black door", "has its", "on its roof")
_BEFORE_A_POSSESSIVE = {"with", "of", "on", "in", "at", "by", "from", "to", "into", "onto",
                        "under", "over", "behind", "near", "beside", "for", "about", "through",
                        "has", "have", "had", "having", "is", "are", "was", "were", "see",
                        "and", "or", "but", "not", "all", "its", "their", "the", "a", "an"}


def _run_on_before(w: str) -> bool:
    """A run-on with no comma: "its" after a word that ends the clause before it (a noun, "along",
    "there") opens a clause of its own, "it's"."""
    return w.isalpha() and w not in _BEFORE_A_POSSESSIVE


def _contact_clause(before: list[str]) -> bool:
    """"The car I'm looking for is ...", "the van we want is ...": a relative clause without
    "that" ends right before the copula, so what follows is said of the head before it."""
    tail = tuple(before[-2:])
    return tail in (("looking", "for"), ("searching", "for")) or (
        len(before) >= 2 and before[-1] in ("want", "need", "mean", "seek") and before[-2] in (
            "i", "we", "you", "i'm", "we're"))


def _adjective(words: list[str], k: int) -> bool:
    """A size, shape or colour word at k."""
    w = words[k]
    return colour_at(words, k)[0] is not None or w in V.SIZE_WORDS or \
        shape_at(words, k) is not None


def adjective_fragment(words: list[str]) -> bool:
    """A verbless sentence of the target's adjectives: "Long and narrow, mostly lawn.", "Small
    and square, with a bench." (size, shape or colour words up to a comma or its end)."""
    k = 0
    seen = False
    while k < len(words):
        w = words[k]
        if w in DEGREE or w in ("and", "or") and seen:
            k += 1
            continue
        c, e = colour_at(words, k)
        if _adjective(words, k):
            seen = True
            k = e if c is not None else k + 1
            continue
        break
    if seen and 2 <= k < len(words) and words[k - 1] in ("and", "but") and \
            words[k] in _CLAUSE_OPENERS:
        return True  # "its quite big and there is a shelter": a new clause, not "big and X roof"
    return seen and (k >= len(words) or words[k] in (",", ".", ";", "with", "!"))


# Words that open a clause of their own after "and" / "but" (a subject, "there is", a verb
# whose subject is the target): what precedes them is a whole predicate, not a noun's modifiers.
_CLAUSE_OPENERS = {"there", "it", "it's", "its", "this", "you", "i", "we", "they", "has", "have",
                   "had", "is", "was", "sits", "stands", "looks"}


def object_free(nxt: str) -> bool:
    """After "it is white" comes no noun of another thing ("it is white with ..." / end)."""
    return object_word(nxt) is None or nxt in SURFACES


_FRAGMENT_WORDS = {"with", "a", "an", "and", "or", "roof", "roofs", "roofed", "wall", "walls",
                   "coloured", "colored", "single", "shaped", "shape", "both",
                   # how a material is left ("bare concrete", "exposed brick")
                   "bare", "exposed", "raw", "plain", "unpainted"} | DEGREE | _HEDGES | _FOCUS

# A surface's finish and its other nouns ("green felt roof", "gray siding", "white render"): a
# fragment's words too ("front" only where the attribute reader takes it as the walls)
_SURFACE_WORDS = FINISHES | WALL_NOUNS - {"front"}


def _fragment_word(words: list[str], i: int) -> int | None:
    """End of the attribute word at i ("dark green", "two-storey", "L-shaped"), else None."""
    w = words[i]
    c, e = colour_at(words, i)
    if c is not None:
        return e
    if w in V.SIZE_WORDS or w in V.SHAPE_WORDS or w in V.MATERIAL_WORDS or \
            w in V.ROOF_SHAPE_WORDS or w in V.LEVEL_WORDS or w in _NUM or w in _FRAGMENT_WORDS \
            or w in _SURFACE_WORDS \
            or w in V.ATTRIBUTE_LABELS \
            or shape_of(w) is not None or re.fullmatch(r"\w+-(storey|story|level|floor)s?", w):
        return i + 1
    return None


def fragment_attrs(words: list[str], *, vehicle: bool) -> Attrs:
    """Attributes listed as comma-separated fragments of a clause about the target, with no
    noun of their own: "grey roof, L-shaped, single story, looks like a school", "..., beige
    with brown roofs, right off ...", "the building with solar panels, two-storey, next to X"."""
    a = Attrs()
    segs: list[tuple[list[str], list[str]]] = [([], [])]  # (label, words) per fragment
    closed = words[-1:] in (["."], ["!"])
    if closed:
        words = words[:-1]  # the sentence's end closes its last fragment ("..., bare concrete.")
    after_noun: set[int] = set()  # fragments set off by a comma right after another noun
    for w in words:
        label, seg = segs[-1]
        if w == ":" and seg and not label and all(x in V.ATTRIBUTE_LABELS for x in seg):
            segs[-1] = (seg, [])  # "Colour: blue", "Roof colour: grey": a labelled value
        elif w in (",", ";", "-", "(", ")", ":") or w in (".", "!") and label:
            if w == "," and seg and object_word(seg[-1]) is not None:
                after_noun.add(len(segs))
            segs.append(([], []))
        else:
            seg.append(w)
    for j, (label, words_of) in enumerate(segs):
        if closed and j == len(segs) - 1 and j in after_noun:
            continue  # "... there are two cars, green and white.": the cars' colours
        seg = words_of + label if words_of else []  # read as "blue colour", "grey roof colour"
        i, attr = 0, False
        while i < len(seg):
            e = _fragment_word(seg, i)
            if e is None:
                break
            attr = attr or seg[i] not in _FRAGMENT_WORDS or colour_at(seg, i)[0] is not None
            i = e
        if seg and i < len(seg) and attr:
            # "..., white walls and a garage on the side": the surface listed before another
            # thing the target has is still the target's
            cut = max((k for k in range(1, i) if seg[k] == "and"), default=0)
            if cut and seg[cut - 1] in ("roof", "roofs", "wall", "walls"):
                seg, i = seg[:cut], cut
            elif (w := next((k for k in range(1, i) if seg[k] == "with"), 0)) and \
                    colour_at(seg, 0)[0] is not None:
                # "..., white with a blue stripe": the colour before "with" is the whole's;
                # the stripe (a door, a sign) is a feature of it with no attribute of its own
                seg, i = seg[:w], w
        if seg and i == len(seg) and attr:
            said = from_words(seg, vehicle=vehicle)
            if said.levels is not None:
                said.size = None  # "five storeys high" states its height in storeys only
            if said.wall and said.colours == said.wall and not vehicle:
                said.colours = []  # "...; brown brick; ...": a fact of the walls alone
            a.merge(said)
    return a
