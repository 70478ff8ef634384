"""Who the sought object is when the words do not say it with a plain noun phrase: a target
named first ("Find the X, a six-storey building"), a name given to it ("the park called X"), a
misspelt vehicle ("A black cat parked ..."), a feature that stands on its own ("a tall brick
chimney standing on its own ..."), a building said by its storeys and surfaces alone ("Ground
plus two, grey pebbledash and a slate roof, ...")."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.attributes import (
    DEGREE,
    FINISHES,
    ROOF_NOUNS,
    WALL_NOUNS,
    colour_at,
    levels_in,
    names_roof,
    walls_at,
)
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.lead_places import referred_back
from worlds_flow.agents.reading.objects import dedication
from worlds_flow.agents.reading.owners import possessor
from worlds_flow.agents.reading.picks import picked_name
from worlds_flow.agents.reading.sentence import SentenceParse, Structure, mention_at
from worlds_flow.agents.reading.words import colour_of, is_modifier_word, object_word

_APPOSITION_MARKS = (",", ":", "-", "–", "—")  # what sets off a description of the name
# Words that open a clause of time or place: a name after them is where something happens on the
# way ("stop where X comes in", "until X crosses"), not the sought object named first
_WHERE_WORDS = {"where", "when", "until", "till", "once"}


def named_target(s: Structure, sp: SentenceParse, start: int, objs: set[int],
                  cands: list[Mention]) -> Mention | None:
    """A description that opens with the target's own name: "Find the Erzbischöfliche
    Finanzkammer, a six-storey building ...", "Lasipalatsi on Postikatu", "The Escolas
    Primárias school, near X". The class comes from an apposition or the name's head."""
    first = next((m for m in sp.mentions if m.start >= start and m.start not in objs
                  and m.kind != "pronoun"), None)
    if first is None or first.kind != "name":
        return None
    if first.start and sp.toks[first.start - 1].low in _WHERE_WORDS:
        return None  # "stop where West 8th Avenue comes in: the small church": a place on the way
    if referred_back(sp, first.end):
        return None  # "X, Y: the smallest of the ponds beside it": X places the ponds sought
    if possessor(first.phrase) is not None and any(m.start == first.end for m in cands):
        return None  # "The Elmfield's two ponds": the ponds are the park's, named by their
        # noun; the owner is a place the target belongs to (`owners`), not its name
    # "X, a six-storey building", "X: a 33-storey tower", "X - the old mill": its class
    appos = next((m for m in cands if m.start == first.end or m.start > first.end
                  and m.start > 0 and sp.toks[m.start - 1].low in _APPOSITION_MARKS), None)
    copula = appos is None and first.end + 1 < len(sp.toks) and \
        sp.toks[first.end].low in ("is", "'s")
    if copula:
        # "the seven-storey Rautatalo is the building on your right": the class the copula
        # gives, described by the words before the name
        appos = next((m for m in cands if m.start == first.end + 1 and m.det is not None), None)
    s.target_name = first
    if appos is not None:
        s.target = with_words_before_name(sp, first, appos) if appos.start == first.end or \
            copula else appos
    elif first.cls is not None:
        s.target = Mention(first.start, first.end, "generic", first.phrase, first.cls,
                                first.subtype, None, [], first.head)
    return first

def with_words_before_name(sp: SentenceParse, name: Mention, target: Mention) -> Mention:
    """"The 18-storey HSBC bank building": the modifiers before a name that leads the target's
    noun phrase describe the target (its storeys, size, use), not the name. They join its own
    modifiers in place: the mention stays the one the sentence holds."""
    toks = sp.toks
    k = name.start
    while k > 0 and not toks[k - 1].punct and toks[k - 1].low not in V.DETERMINERS and \
            is_modifier_word(toks[k - 1].low):
        k -= 1
    words = [x.low for x in toks[k:name.start]]
    if words and target.mods[:len(words)] != words:
        target.mods[:0] = words
    return target


# Words for how the map draws an object, set after its class noun ("two underground car park
# points named Kluuvi", "the bus stop marker called X"): the name is still the object's.
MAP_MARKS = frozenset({"point", "points", "marker", "markers", "pin", "pins", "node", "nodes",
                       "icon", "icons", "symbol", "symbols", "entry", "entries", "feature",
                       "features", "label", "labels"})


def name_of_target(s: Structure, sp: SentenceParse) -> None:
    """"the little park called X", "the KPMG office building", "..., named X", "the church of
    Saint X", "the church St. X" (a dedication or a name right after the noun names the target
    itself, no object beside it: `objects.dedication`)."""
    t = s.target
    if t is None:
        return
    picked = picked_name(s)
    if picked is not None:
        s.target_name = picked
        return
    own = dedication(sp, t)
    if own is not None:
        if own.cls is None:
            own.cls, own.subtype = t.cls, t.subtype
        s.target_name = own
        return
    toks = sp.toks
    before = next((m for m in sp.mentions if m.kind == "name" and m.end == t.start + (
        1 if t.det else 0) and m.start >= t.start), None)
    if before is not None:
        s.target_name = before
        s.target = with_words_before_name(sp, before, t)
        return
    after = _named_right_after(sp, t)
    if after is not None:
        s.target_name = after
        return
    colon = next((k for k in range(t.end, len(toks) - 1) if toks[k].low == ":"), None)
    one = t.number == 1 or t.det == "one" or t.start > 0 and toks[t.start - 1].low in ("one", "1")
    listed = (t.number or 1) > 1  # "Two places of worship ...: A and a B one": its members
    if colon is not None and not listed and (one or not any(
            t.end <= m.start < colon and m.cls is not None and not _placed_by(sp, t, m)
            for m in sp.mentions)):
        # "Just one market hall in this part of town: Vanha Kauppahalli": the name a colon
        # sets after the sought object (counted as the one there is, or with no other object
        # between them but the places that locate it: "the garden beside the church: Praça
        # X", `dashed_names`) is its own
        m = mention_at(sp, colon + 1)
        if m is not None and m.kind == "name":
            s.target_name = m
            return
    for k in range(t.end, len(toks) - 1):
        if toks[k].low in ("called", "named") and (k == t.end or toks[k - 1].low == "," or (
                k == t.end + 1 and toks[t.end].low in MAP_MARKS) or _one_of_group(sp, t, k)):
            m = mention_at(sp, k + 1)
            if m is not None and (m.kind == "name" or _capitalised(sp, m)):
                # "a paved court called Fountain Court": capitalised object nouns after
                # "called" are the name, not a second object
                s.target_name = m if m.kind == "name" else Mention(
                    m.start, m.end, "name", m.phrase, t.cls, t.subtype, None, [], m.head)
            return
    said = _named_by_copula(sp, t) or _apposed_late(sp, t) or called_by_speaker(s)
    if said is not None:
        s.target_name = said


_CALLED = ("called", "named")


def _one_of_group(sp: SentenceParse, t: Mention, k: int) -> bool:
    """"the tree, one of the two called X": the name after "called" is the group's, so also the
    sought one's (its pick among them is read apart)."""
    toks = sp.toks
    if not (t.end + 3 <= k and toks[t.end].low == "," and toks[t.end + 1].low == "one"
            and toks[t.end + 2].low == "of"):
        return False
    between = [x.low for x in toks[t.end + 3:k]]
    return len(between) <= 3 and all(
        w in ("the", "these", "those") or w in V.NUMBER_WORDS or w.isdigit()
        or w.rstrip("s") == t.head.lower() or w == t.phrase.lower() + "s" for w in between)


def called_by_speaker(s: Structure) -> Mention | None:
    """"I think it's called the Temple X: a small church on ...", "There's a small chapel on Y.
    It is called Z": "it" is the sought object, so the name the speaker gives it is its own,
    before its noun or in a later sentence (read as written, the name was a place beside it)."""
    t = s.target
    if t is None:
        return None
    for sp in s.sentences[max(s.target_sent, 0):]:
        low = [x.low for x in sp.toks]
        for k in range(1, len(low) - 1):
            said = low[k - 1] in ("it's", "its") or k > 1 and low[k - 2] == "it" and \
                low[k - 1] in ("is", "'s", "was")
            if not said or low[k] not in _CALLED:
                continue
            m = mention_at(sp, k + 1)
            if m is None or m.kind != "name":
                continue
            if m.cls is None:
                m = Mention(m.start, m.end, "name", m.phrase, t.cls, t.subtype, None, [], m.head)
            return m
    return None


def _named_right_after(sp: SentenceParse, t: Mention) -> Mention | None:
    """"pedestrian plaza John Carpenter Street": a name set right after the sought noun, with no
    word between, is the object's own name (the map names a pedestrian area after its street)
    or the street it stands on. It is read as both: the target's name, and the place it stays
    an anchor of; grounding lets the map decide (`own_name`: the object of the class sought
    that carries the name, else the place so named). Not after a vehicle ("the car Elm
    Street" is where the car is) nor a noun of no class; nor a name that goes on into a clause
    ("the school Elm Street runs past": the street is its subject): the name ends the phrase, at
    a mark, the end, or a relation."""
    toks = sp.toks
    if t.vehicle or t.cls is None or t.plural or t.end >= len(toks):
        return None
    y = mention_at(sp, t.end)
    if y is None or y.kind != "name" or y.start != t.end:
        return None
    k = y.end
    ends = k >= len(toks) or toks[k].punct or any(r.start == k for r in sp.relations)
    return y if ends else None


def _apposed_late(sp: SentenceParse, t: Mention) -> Mention | None:
    """"this garden hanging on the cliff above X, the NAME, all terraces of ...", "look for the
    public swimming stadium on the harbour side of the road, the NAME.": a bare "the NAME" set
    off by a comma at the end of the target's clause, past only the places that locate it,
    names the target; so does a NAME right after its noun ("Go to the square, Praça X.", "the
    clock tower of the central railway station, Rautatieaseman kellotorni": its noun with the
    whole it is part of). The name stays an anchor too: grounding takes it as the target's only
    when its object is of the class sought ("near the river, the Thames" names the river)."""
    toks = sp.toks
    own_end = _past_whole(sp, t)
    for k in range(t.end, len(toks) - 2):
        if toks[k].low in V.CLAUSE_WORDS or toks[k].low in ("is", "are", "was", ";"):
            return None
        if toks[k].low != ",":
            continue
        # "Go to the square, Praça X.", "there is a sports centre, Sport Clube X.": right
        # after the target's noun a name needs no "the" when its own words say the class or the
        # target is introduced or definite ("a", "the swimming hall, Yrjönkadun uimahalli");
        # "Tallest building, Canary Wharf." says where it is
        # Past the places, a bare NAME set off on both sides names it too ("the multi-storey
        # car park along the street, Parque X, is where I want to go")
        at = k + 2 if toks[k + 1].low == "the" else k + 1 if k in (t.end, own_end) or \
            _set_off(sp, k + 1) else None
        m = mention_at(sp, at) if at is not None else None
        if m is None or m.kind != "name" or m.start != at or m.cls not in (None, t.cls):
            continue
        if at == k + 1 and m.cls is None and t.det not in ("a", "an", "the"):
            return None
        ends = m.end >= len(toks) or toks[m.end].punct
        past = own_end if k >= own_end else t.end  # (the whole it is part of locates it)
        between = [x for x in sp.mentions if past <= x.start < k]
        located = all(x.kind == "name" or _placed_by(sp, t, x) for x in between)
        return m if ends and located else None
    return None


def _placed_by(sp: SentenceParse, t: Mention, x: Mention) -> bool:
    """x is the object of a relation said after the target's noun ("the garden beside the
    church"): a place that locates the target, no other object sought."""
    return any(r.end <= x.start and r.start >= t.end for r in sp.relations)


def _set_off(sp: SentenceParse, k: int) -> bool:
    """The name at k is closed by a comma before its clause's verb (", NAME, is ..."): an
    apposition, not the start of a new clause."""
    m = mention_at(sp, k)
    toks = sp.toks
    return m is not None and m.kind == "name" and m.end + 1 < len(toks) and \
        toks[m.end].low == "," and toks[m.end + 1].low in ("is", "are")


def _past_whole(sp: SentenceParse, t: Mention) -> int:
    """Where the target's noun phrase ends past the whole it is part of ("the clock tower of the
    central railway station"): the end of the generic after "of the", else the noun's end."""
    k = t.end
    if k + 1 < len(sp.toks) and sp.toks[k].low == "of" and sp.toks[k + 1].low == "the":
        m = mention_at(sp, k + 1)
        if m is not None and m.kind == "generic" and m.start in (k + 1, k + 2):
            return m.end
    return k


def _named_by_copula(sp: SentenceParse, t: Mention) -> Mention | None:
    """"The little park on that corner is Victory Square", "... is called X": a sentence that
    opens with the target and whose verb says a name that closes the clause names the target
    (whatever the name's own head word: a park may be called a Square). So does a clause after
    a semicolon, its places set off by commas ("...; the hall directly behind the church, north
    of it on X Court, is Stationers' Hall")."""
    toks = sp.toks
    if t.start != 0 and toks[t.start - 1].low != ";" and not _after_an_opening_place(sp, t):
        return None
    for k in range(t.end, len(toks) - 1):
        low = toks[k].low
        # ("that" right after a relation phrase is a determiner: "on that corner")
        if toks[k].punct and not (low == "," and _sets_off_a_place(sp, k)) or \
                low in V.CLAUSE_WORDS and not (
                low == "that" and any(r.end == k for r in sp.relations)):
            return None
        if low in ("is", "are"):
            j = _after_the_naming_verb(sp, k + 1)
            m = mention_at(sp, j)
            ends = m is not None and (m.end >= len(toks) or toks[m.end].punct)
            return m if m is not None and m.kind == "name" and ends else None
        shared = _shared_name(sp, k + 1) if low in _SHARING else None
        if shared is not None:
            return shared
    return None

# "two viewpoints share the name X", "both bear the same name, X": a group's one name said by
# a verb of having, not a copula
_SHARING = ("share", "shares", "bear", "bears", "have", "has")


def _shared_name(sp: SentenceParse, k: int) -> Mention | None:
    """The name after "the (same) name" at k that closes the clause, without the word "name"
    (the phrase grammar may glue that lower-case word onto the capitalised name after it)."""
    toks = sp.toks
    j = k + 1 if k < len(toks) and toks[k].low == "the" else k
    j = j + 1 if j < len(toks) and toks[j].low == "same" else j
    if j >= len(toks) or toks[j].low != "name":
        return None
    j = j + 1 if j + 1 < len(toks) and toks[j + 1].low in (",", ":") else j
    m = next((x for x in sp.mentions if x.kind == "name" and x.start in (j, j + 1)), None)
    if m is None or m.end < len(toks) and not toks[m.end].punct or m.end <= j + 1:
        return None
    if m.start == j + 1:
        return m
    words = toks[j + 1:m.end]
    own = Mention(j + 1, m.end, "name", " ".join(x.text for x in words), m.cls, m.subtype,
                  None, [], m.head)
    sp.mentions = [own if x is m else x for x in sp.mentions]  # no place beside the target
    return own

_GROUP_WORDS = ("all", "both", "each")
_ADVERBS_OF_PLACE = ("up", "down", "out", "over", "back")


def _after_an_opening_place(sp: SentenceParse, t: Mention) -> bool:
    """"Up in the hills two viewpoints share the name X": a place said first, the subject
    after it (a comma or none between), opens the sentence as the subject itself would."""
    toks = sp.toks
    r = next((r for r in sp.relations if r.start <= 1 and r.end < t.start), None)
    return r is not None and (r.start == 0 or toks[0].low in _ADVERBS_OF_PLACE) and all(
        not x.punct or x.low == "," for x in toks[r.end:t.start])


def _after_the_naming_verb(sp: SentenceParse, k: int) -> int:
    """Where the name starts after a copula at k-1: past "called" / "named", and past the
    quantifier a group's one name is said with ("three ponds there are all called X")."""
    toks = sp.toks
    q = k + 1 if k + 1 < len(toks) and toks[k].low in _GROUP_WORDS and \
        toks[k + 1].low in _CALLED else k
    return q + 1 if q < len(toks) and toks[q].low in _CALLED else k


def _sets_off_a_place(sp: SentenceParse, k: int) -> bool:
    """The comma at k sets off a place said of the subject (", north of it on X Court,") or
    closes it before the verb (", is X"); one before a new noun phrase (", the road in front of
    it is X") starts another clause."""
    return k + 1 < len(sp.toks) and (sp.toks[k + 1].low in ("is", "are") or any(
        r.start == k + 1 for r in sp.relations))


def _capitalised(sp: SentenceParse, m: Mention) -> bool:
    """A mention written with no determiner and every word capitalised is a proper name."""
    return m.det is None and all(x.cap for x in sp.toks[m.start:m.end])


def vehicle_by_cue(sp: SentenceParse) -> Mention | None:
    """"A black cat parked with ...": a colour and an unknown noun in a sentence that says
    "parked" / "driving" is a (misspelt) vehicle, not a reason to look elsewhere."""
    low = [t.low for t in sp.toks]
    if not any(w in ("parked", "driving", "headlights", "windshield") for w in low):
        return None

    for k in range(1, min(len(low), 6)):
        if colour_of(low[k - 1]) is not None and object_word(low[k]) is None and \
                low[k] not in V.COMMON and not sp.toks[k].punct:
            m = Mention(k - 1, k + 1, "generic", f"{sp.toks[k - 1].text} {sp.toks[k].text}",
                        "vehicle", None, None, [low[k - 1]], low[k])
            sp.mentions = sorted([*sp.mentions, m], key=lambda x: x.start)
            return m
    return None


def feature_standing_alone(sp: SentenceParse) -> Mention | None:
    """"a tall brick chimney standing on its own in the yard of the old mill": a description
    that opens with a feature noun that also stands on its own (`nouns.STANDING_FEATURES`),
    after no more than an article and modifiers, seeks that structure."""
    low = [t.low for t in sp.toks]
    k = 1 if low[:1] in (["a"], ["an"], ["the"], ["this"]) else 0
    j = k
    while j < len(low) and j - k < 4 and low[j] not in V.STANDING_FEATURES and (
            is_modifier_word(low[j]) or low[j].isalpha() and low[j] not in V.COMMON and
            object_word(low[j]) is None):  # "the old chimney"
        j += 1
    if j >= len(low) or low[j] not in V.STANDING_FEATURES:
        return None
    cls, subtype = V.STANDING_FEATURES[low[j]]
    m = Mention(k, j + 1, "generic", " ".join(t.text for t in sp.toks[k:j + 1]), cls, subtype,
                low[k - 1] if k else None, low[k:j], low[j])
    sp.mentions = sorted([*sp.mentions, m], key=lambda x: x.start)
    return m


def sought_without_its_noun(sp: SentenceParse) -> Mention | None:
    """The object a first sentence with no noun of it seeks: a standing feature
    (`feature_standing_alone`) or a building said by its surfaces (`built_by_its_surfaces`)."""
    return feature_standing_alone(sp) or built_by_its_surfaces(sp)


# Words that join the surfaces listed in such an opening ("grey pebbledash and a slate roof")
_LIST_WORDS = {",", "and", "a", "an", "with"}
_STOREY_NOUNS = {"storey", "storeys", "story", "stories", "floor", "floors", "level", "levels"}


def built_by_its_surfaces(sp: SentenceParse) -> Mention | None:
    """"Ground plus two, grey pebbledash and a slate roof, the end one of the terrace on X",
    "Two storeys, red brick walls, facing the church": a description that opens with what
    only a building has (its storey count, its coloured roof or walls) and no noun of the
    object seeks a building; the opening words are its modifiers (its storeys, its colours)."""
    low = [t.low for t in sp.toks]
    j = 0
    while j < len(low) and (low[j] in _LIST_WORDS or low[j] in DEGREE or low[j] in _STOREY_NOUNS
                            or is_modifier_word(low[j]) or low[j] in ROOF_NOUNS
                            or low[j] in WALL_NOUNS or low[j] in FINISHES):
        j += 1
    while j and low[j - 1] in _LIST_WORDS:
        j -= 1
    words = low[:j]
    coloured = any(colour_at(words, i)[0] is not None or w in FINISHES
                   for i, w in enumerate(words))
    surfaced = names_roof(words) or any(walls_at(words, i, post=True) for i in range(j))
    if not words or not (levels_in(words) is not None or coloured and surfaced) or \
            j < len(low) and object_word(low[j]) is not None:
        return None
    m = Mention(0, j, "generic", " ".join(t.text for t in sp.toks[:j]), "building", None, None,
                words, "")
    sp.mentions = sorted([*sp.mentions, m], key=lambda x: x.start)
    return m


_NUMBER_WORDS = ("number", "no.", "no", "nr")


def numbered_member(s: Structure) -> None:
    """"six helicopter pads in a row, numbered 1 to 6. Go to pad number 4": a number after
    "number" that follows a noun of the target's class (the target's, or one of the group
    said) names it: maps carry such numbers as the name (a pad, a court, a gate named "4")."""
    t = s.target
    if t is None or s.target_name is not None or t.cls is None:
        return
    for sp in s.sentences[s.target_sent:]:
        toks = sp.toks
        for k in range(1, len(toks) - 1):
            said = object_word(toks[k - 1].low) if not toks[k - 1].punct else None
            if toks[k].low in _NUMBER_WORDS and toks[k + 1].low.isdigit() and said is not None \
                    and said[0] == t.cls and said[1] in (None, t.subtype):
                n = toks[k + 1]
                s.target_name = Mention(k + 1, k + 2, "name", n.text, t.cls, t.subtype, None, [],
                                        n.low)
                return
