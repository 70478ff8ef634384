"""A pick from a plural target: "the row of terraced houses ..., the end one on the right",
"Of the buildings along X, we want the nine-storey commercial one": one member is sought, and
the pick's words are that member's. Also the member a later "it's the X" picks from a listed
group, and the numbers of a superlative's pick ("the two closest to X", "the larger of the two")."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.sentence import Structure


def picks_one(st: Structure) -> bool:
    """"The row of terraced houses ..., the end one on the right": "the [word] one" after a
    plural target picks one of them; two of them ("they include the one with X and the one
    next to it") list the members instead."""
    t = st.target
    if t is None:
        return False
    # the pick may come in a later sentence ("... a cluster of blocks. The target is the one ...")
    low = [x.low for x in st.sentences[st.target_sent].toks[t.end:]] + [
        x.low for sp in st.sentences[st.target_sent + 1:] for x in sp.toks]
    picks = [i for i, w in enumerate(low) if w == "the" and "one" in low[i + 1:i + 4] and not any(
        x.isdigit() or x in V.NUMBER_WORDS and x != "one"
        for x in low[i + 1:i + 1 + low[i + 1:i + 4].index("one")]) and not _ruled_out(low, i)]
    # "... there are two sheds. This one has the flat roof": a clause opened by "this one"
    # points at one of them, as "the one ..." does (which says more where both are said)
    pointed = [i for i, w in enumerate(low[:-1]) if w in ("this", "that") and
               low[i + 1] == "one" and (i == 0 or low[i - 1] in (".", ";", ":"))]
    return len(picks) == 1 or not picks and len(pointed) == 1


def one_beyond_the_group(st: Structure) -> bool:
    """"there are two white cars outside X and then a 3rd one which is silver": a counted
    plural target, then "a/the <N+1>th one" picks a member beyond the group counted, so none of
    the group's modifiers (its colour, its size) is the picked one's own."""
    t = st.target
    if t is None or not t.plural or not t.number:
        return False
    low = [x.low for x in st.sentences[st.target_sent].toks[t.end:]] + [
        x.low for sp in st.sentences[st.target_sent + 1:] for x in sp.toks]
    nth = _ordinal(t.number + 1)
    return any(low[i] in ("a", "an", "the") and low[i + 1] in nth and low[i + 2] == "one"
               for i in range(len(low) - 2))


def _ordinal(n: int) -> set[str]:
    """The ways an ordinal is written: "third", "3rd" (and the "3th" of a slip)."""
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return {w for w, k in V.ORDINAL_WORDS.items() if k == n} | {f"{n}{suffix}", f"{n}th"}


def _ruled_out(low: list[str], i: int) -> bool:
    """"..., its the white one not the one by the gate": "not the ... one" rules a member out,
    it picks none."""
    return i > 0 and low[i - 1] == "not"


def pick_words(st: Structure) -> list[str]:
    """The words between "the" and "one" of the pick `picks_one` found."""
    t = st.target
    assert t is not None
    low = [x.low for x in st.sentences[st.target_sent].toks[t.end:]] + [
        x.low for sp in st.sentences[st.target_sent + 1:] for x in sp.toks]
    for i, w in enumerate(low):
        if w == "the" and "one" in low[i + 1:i + 4] and not _ruled_out(low, i):
            return low[i + 1:i + 1 + low[i + 1:i + 4].index("one")]
    return []


def picked_name(st: Structure) -> Mention | None:
    """"Two places of worship stand here: St Andrew by the Wardrobe and a Scientology one. I
    need the Scientology one": a capitalised word of the pick ("the X one") after a counted
    group names the picked member (the map's "Church of Scientology"); the other members listed
    are places by it."""
    t = st.target
    if t is None or not t.plural or not picks_one(st):
        return None
    words = pick_words(st)
    for sp in st.sentences[st.target_sent:]:
        low = [x.low for x in sp.toks]
        for i in range(len(low) - len(words) - 1):
            if low[i] != "the" or low[i + 1:i + 2 + len(words)] != [*words, "one"]:
                continue
            m = next((x for x in sp.mentions if x.kind == "name" and x.start == i + 1 and
                      x.end == i + 1 + len(words)), None)
            if m is not None and m.cls in (None, t.cls):
                return m
    return None


def member_words(mods: list[str]) -> list[str]:
    """The modifiers of a picked member of "a long row of brick houses": the words after the
    group noun's "of" ("long" is the row's, "brick" each house's)."""
    k = next((i for i in range(1, len(mods)) if mods[i] == "of" and mods[i - 1] in
              V.GROUP_NOUNS), None)
    return mods if k is None else mods[k + 1:]


def picked_from_a_list(st: Structure) -> Mention | None:
    """"Three cars on the drive: a red hatchback, a black estate and a white SUV. Ignore the
    hatchback and the estate; it's the SUV I mean": a group named first, then a later "it's the
    X" picks one member; the listed mention of X (with its colour) is sought. The pick may close
    the group's own sentence after a clause break ("2 white vans & a blue pickup in the yard
    of X; it's the pickup")."""
    t = st.target
    if t is None or not (t.plural or (t.number or 1) > 1):
        return None
    listed = [m for sp in st.sentences for m in sp.mentions
              if m.kind == "generic" and m.cls == t.cls and m is not t and not m.plural]
    for sp in st.sentences[st.target_sent:]:
        low = [x.low for x in sp.toks]
        own = sp is st.sentences[st.target_sent]
        for i, w in enumerate(low):
            if w not in ("it's", "mean") and low[i:i + 2] not in (["it", "is"], ["it", "'s"]):
                continue
            opens = i - 1 if w == "mean" else i  # "; I mean the pickup"
            if own and (opens <= t.end or low[opens - 1] not in (";", ",")):
                continue  # in the group's sentence only a clause of its own picks
            m = next((x for x in sp.mentions if x.start in (i + 1, i + 2)), None)
            # the member by its noun: "it's the estate" alone may read as land, or as nothing
            noun = m.head if m is not None else next(
                (x for x in low[i + 1:i + 4] if x not in ("is", "'s", "the", "a", "an")), None)
            said = next((x for x in listed if x.head == noun and (x.mods or x is m)), None)
            if said is not None:
                return said
    return None


def picked_number(st: Structure) -> int | None:
    """"I want the two closest to X", "the three largest": a count right before the superlative
    picks that many of the group."""
    for words in st.target_clauses:
        for i, w in enumerate(words[1:], 1):
            n = V.NUMBER_WORDS.get(words[i - 1]) or (int(words[i - 1]) if words[i - 1].isdigit()
                                                      else None)
            if w in V.SUPERLATIVE_WORDS and words[i - 2:i - 1] == ["the"] and n and n > 1:
                return n
    return None


def group_size(t: Mention | None) -> int | None:
    """"the larger of the two pools", "the smallest of the three parks": the number said of the
    plural group the superlative picks one from."""
    if t is None or not t.plural:
        return None
    n = next((V.NUMBER_WORDS.get(w) or (int(w) if w.isdigit() else None) for w in t.mods
              if w in V.NUMBER_WORDS or w.isdigit()), None)
    return n if n is not None and n >= 2 else None


def compared_with_one(st: Structure) -> bool:
    """"On the corner of A and B there's a tall office tower. Find the smaller building right
    behind it": a comparative of the target with no group of its kind said, beside one object
    of that kind it is placed by, compares the two (smaller than the tower); no pick among
    candidates ("the larger of the two parks", "There are two ponds; the bigger one" pick)."""
    t = st.target
    if t is None or t.plural or not any(w in V.COMPARATIVE_WORDS for w in t.mods):
        return False
    kind = [m for sp in st.sentences for m in sp.mentions
            if m is not t and m.kind == "generic" and m.cls == t.cls]
    if any(m.plural for m in kind):
        return False
    placed = {id(f.mention) for f in st.anchors}
    return any(id(m) in placed for m in kind)


# Relations of contact: the member said to touch a place is the one nearest it
_CONTACT = ("next_to", "attached_to")
_CONTACT_ADVERBS = {"right", "just", "directly", "immediately", "hard"}


def contact_pick(st: Structure, toks: list[str], start: int, relation: str) -> bool:
    """"a few tennis courts ... Take the one right up against the church": "the one" touching a
    place picks, among the held members, the one nearest it (as "the one closest to X" does);
    read as a relation of the target it holds for none of them more than for another. Not when
    two members are listed ("the one with X and the one next to it") nor when a pick was said
    before it ("The larger of the two ..., the one just beside X": that one is the larger)."""
    t = st.target
    if relation not in _CONTACT or t is None or not (t.plural or (t.number or 1) > 1) or \
            not picks_one(st):
        return False
    k = start
    while k > 0 and toks[k - 1] in _CONTACT_ADVERBS:
        k -= 1
    if k < 2 or toks[k - 1] != "one" or toks[k - 2] not in ("the", "that"):
        return False
    return not _picked_before(st, toks, k - 2)


def _picked_before(st: Structure, toks: list[str], at: int) -> bool:
    """A superlative or comparative said before "the one" at token `at` of its sentence, or in
    an earlier sentence: the pick is made already."""
    for sp in st.sentences:
        low = [x.low for x in sp.toks]
        upto = at if low == toks else len(low)
        if any(w in V.SUPERLATIVE_WORDS or w in V.COMPARATIVE_WORDS for w in low[:upto]):
            return True
        if low == toks:
            return False
    return False
