"""A route directive that opens a description ("Head to the corner of A and B.", "Go along A
until you reach B.", "Start from X and go west."): it tells the way, not the sought object, which a
later sentence introduces ("The little park on that corner ...", "At that corner there is ...",
"The first marina you come to ..."). Where the way ends, or the direction it takes from its
start, locates that object. Apart from the anchor rules because it reads a sentence that holds no
target: its places are the target's only through the way."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.relations import RelOcc
from worlds_flow.agents.reading.sentence import Found, SentenceParse, mention_at
from worlds_flow.agents.reading.words import heading_word, route_verb

# Where a way ends: "until you reach / get to / come to / hit B"
_UNTIL = ("until", "till", "til")
_ARRIVING = (("reach",), ("hit",), ("get", "to"), ("come", "to"), ("arrive", "at"))
# A relation phrase that ends a way at its object: the target is there
_WAY_ENDS = ("at_corner_of", "at_end_of")
# "the first marina you come to": the first met on the way is the nearest to its start
_MET = (("you", "come", "to"), ("you", "reach"), ("you", "get", "to"), ("you", "pass"),
        ("you", "see"), ("you", "meet"))


def opens_a_way(sp: SentenceParse) -> bool:
    """The sentence is an imperative of going ("Head ...", "Go along ...", "Start from ..."),
    its start perhaps said first ("From X turn into Y", "From the station, walk north")."""
    if not sp.toks:
        return False
    if sp.toks[0].low in V.ROUTE_VERBS or sp.toks[0].low == "come" and len(sp.toks) > 1 and \
            sp.toks[1].low in ("down", "along", "up", "over", "through", "past", "round"):
        return True  # "Come down X from Y and turn into Z": a way, as "Go down X" is
    if sp.toks[0].low == "you" and len(sp.toks) > 2 and (
            sp.toks[1].low in V.ROUTE_VERBS or sp.toks[1].low == "come"):
        return True  # "you come off the roundabout onto X": the way told, not bidden
    start = mention_at(sp, 1) if sp.toks[0].low == "from" else None
    if start is None:
        return False
    k = start.end + (start.end < len(sp.toks) and sp.toks[start.end].low == ",")
    return k < len(sp.toks) and sp.toks[k].low in V.ROUTE_VERBS


def _and_next(sp: SentenceParse, m: Mention) -> Mention | None:
    """"the corner of A and B": the mention joined to m by "and"."""
    if m.end + 1 < len(sp.toks) and sp.toks[m.end].low == "and":
        return mention_at(sp, m.end + 1)
    return None


def _arrived_at(sp: SentenceParse, k: int) -> Mention | None:
    """The place after "until you reach" at token k (the name may have taken the verb in)."""
    low = [t.low for t in sp.toks]
    j = k + 2 if low[k + 1:k + 2] == ["you"] else k + 1
    for verb in _ARRIVING:
        if tuple(low[j:j + len(verb)]) == verb:
            return mention_at(sp, j + len(verb)) or next(
                (m for m in sp.mentions if m.start == j and m.kind == "name"), None)
    return None


def _led_to(sp: SentenceParse, obj: Mention) -> Mention | None:
    """"Walk down A to B", "Go along A to the church": the place the way along A leads to."""
    if obj.end + 1 < len(sp.toks) and sp.toks[obj.end].low == "to":
        end = mention_at(sp, obj.end + 1)
        return end if end is not None and end.kind != "pronoun" else None
    return None


_GOING = ("go", "head", "walk", "drive", "fly", "travel", "continue")


def direction_from(sp: SentenceParse, r: RelOcc, obj: Mention) -> str | None:
    """"From the cathedral go south ...", "Start from X and go west", "Coming from X, go
    south", "Go south from X", "From the Stade Municipal in Fontvieille, head northeast": the
    way leaves its start in that direction, so what it leads to lies that way of the start
    (near it, with none). The place the start is in is passed over, like the comma."""
    if r.relation != "from":
        return None
    k = obj.end
    if k < len(sp.toks) and sp.toks[k].low == "in":
        where = mention_at(sp, k + 1)
        k = where.end if where is not None and where.kind == "name" else k
    words = [t.low for t in sp.toks[k:k + 6]]
    # "Coming from X, go south: ...", "From X in P, head ...": only with its direction
    comma = words[:1] == [","] or k > obj.end
    if words[:1] == [","]:
        words = words[1:]
    if words[:1] in (["and"], ["then"]):
        words = words[1:]
    if words and words[0] in _GOING:
        d = next((w for w in words[1:4] if w in V.DIRECTIONS), None)
        return f"{d}_of" if d else None if comma else "near"
    before = [t.low for t in sp.toks[max(0, r.start - 2):r.start]]
    if len(before) == 2 and before[0] in _GOING and before[1] in V.DIRECTIONS:
        return f"{before[1]}_of"  # "Go south from X to the nearest car park"
    return None


_COMPASS_RELATIONS = {f"{d}_of" for d in ("north", "south", "east", "west", "northeast",
                                           "northwest", "southeast", "southwest")}
# Units a way is counted in ("1 street north of it", "two blocks east of X")
_WAY_UNITS = {"street", "streets", "block", "blocks"}


def counted_way(sp: SentenceParse, m: Mention) -> bool:
    """"1 street north of it, across X, stands the library": a count of streets or blocks
    right before a relation says how far along it the target lies; it is no object."""
    toks = sp.toks
    w = toks[m.start].low if m.start < len(toks) else ""
    counted = w.isdigit() or w in V.NUMBER_WORDS and w not in ("a", "an")
    return m.head in _WAY_UNITS and counted and any(
        r.start == m.end and r.relation in _COMPASS_RELATIONS for r in sp.relations)


def walk_start(sp: SentenceParse, r: RelOcc, obj: Mention) -> bool:
    """"Walking north up Keskuskatu from the Esplanade, X is on your right": the place a walk
    along a named street starts from, in the walk that opens the sentence, says which end the
    walk sets out from, not where the target is (which may lie anywhere ahead along the street,
    far beyond "near"); it is no anchor, as a generic start ("from the bridge") is none. A part
    of a place ("from the south-west corner of X") is a spot the walk starts at, and stays."""
    toks = sp.toks
    if r.relation != "from" or not toks or not toks[0].low.endswith("ing") or \
            not route_verb(toks[0].low):
        return False
    if any(t.low not in ("from", "the") for t in toks[r.start:obj.start]):
        return False
    if any(t.low in (",", ";", ".") for t in toks[1:r.start]):
        return False
    return any(m.cls == "road" and m.end <= r.start for m in sp.mentions)


def walked_before_a_turn(sp: SentenceParse, r: RelOcc, obj: Mention) -> bool:
    """"Walk north on X and turn right into Y: the little lawn ...", "Head down X, then turn
    left into Y;": the street a bidden way follows first (a relation that opens the way, after
    its verb and perhaps a direction) is left where the way turns into the next street, and the
    way ends at its colon or semicolon, so only the street turned into is the target's; the
    first one is passed through, as in "Take X and turn off into Y;"."""
    toks = sp.toks
    if not toks or obj.cls != "road" or obj.kind != "name" or obj not in sp.mentions:
        return False  # a street said in another sentence is not on this sentence's way
    if toks[0].low not in V.ROUTE_VERBS:
        return _headed_before_a_turn(sp, r, obj) or passed_before_a_turn(sp, obj)
    if not all(t.low in V.DIRECTIONS for t in toks[1:r.start]):
        return False
    return _turns_into_a_street(sp, obj)


# The words that open a way with its verb left out ("Through the old village: up X, then turn
# onto Y;"): the way goes along X as "Go up X" does
_WAY_PARTICLES = ("up", "down", "along")


def passed_before_a_turn(sp: SentenceParse, m: Mention) -> bool:
    """"Up X, then turn onto Y; the church on that street", "Through the old village: up X,
    then turn onto Y;": a way told with its verb left out (its particle opens the sentence or
    follows a colon) follows the named street X up to a turn into the next street, so X is
    passed through, as in "Head up X, then turn onto Y;" (`walked_before_a_turn`): only the
    street turned into is the target's."""
    toks = sp.toks
    k = m.start - 1
    if m.cls != "road" or m.kind != "name" or k < 0 or m not in sp.mentions or \
            toks[k].low not in _WAY_PARTICLES:
        return False
    return (k == 0 or toks[k - 1].low == ":") and _turns_into_a_street(sp, m)


def _turns_into_a_street(sp: SentenceParse, obj: Mention) -> bool:
    """Right after obj the way turns into a named street ("X, then turn onto Y") and ends at
    its colon or semicolon."""
    toks = sp.toks
    stop = next((k for k in range(obj.end, len(toks)) if toks[k].low in (";", ":")), None)
    if stop is None:
        return False
    turn = next((q for q in sp.relations if obj.end <= q.start < stop and q.relation in (
        "inside", "on") and _turned_into(sp, q)), None)
    nxt = mention_at(sp, turn.end) if turn is not None else None
    return nxt is not None and nxt.cls == "road" and nxt.end <= stop and all(
        t.low in _TURN_WORDS for t in toks[obj.end:turn.start])


def _headed_before_a_turn(sp: SentenceParse, r: RelOcc, obj: Mention) -> bool:
    """"Westbound on X, turn right just before the bridge into Y Park; the pond there": a way
    opened by the direction it heads in follows X up to a turn into a named place, and ends at
    its semicolon (or colon); X is left at the turn (where along it, a relation between the turn
    and "into" may say), so only the place turned into is the target's."""
    toks = sp.toks
    if r.start != 1 or not heading_word(toks[0].low):
        return False
    stop = next((k for k in range(obj.end, len(toks)) if toks[k].low in (";", ":")), None)
    turn = next((k for k in range(obj.end, stop or 0) if toks[k].low in _TURNS), None)
    if stop is None or turn is None or any(t.low not in _TURN_WORDS for t in toks[obj.end:turn]):
        return False
    into = next((q for q in sp.relations if turn < q.start < stop and q.words in (
        "into", "onto")), None)
    nxt = mention_at(sp, into.end) if into is not None else None
    return nxt is not None and nxt.kind == "name" and nxt.end <= stop


def way_start(sp: SentenceParse) -> Mention | None:
    """"Start from X ...", "Go west from X": where the way starts."""
    r = next((r for r in sp.relations if r.relation == "from"), None)
    return mention_at(sp, r.end) if r is not None else None


def way_anchors(sp: SentenceParse) -> list[Found]:
    """The places of a way sentence, as they locate what a later sentence introduces: the
    corner or end it goes to ("Head to the corner of A and B": at the corner of A and B), the
    road it follows up to a crossing road ("along A until you reach B": at their corner) or to
    the place it leads to ("Walk down A to the church": near the church), or with no end the
    last named road it goes along ("walk up A for a bit": along A), the direction it takes from
    its start ("Start from X and go west": west of X)."""
    out: list[Found] = []
    for r in sp.relations:
        obj = mention_at(sp, r.end)
        if obj is None or obj.kind == "pronoun":
            continue
        if r.relation in _WAY_ENDS:
            out.append(Found(obj, r.relation, second=_and_next(sp, obj)
                             if r.relation == "at_corner_of" else None))
        elif r.relation == "along":
            k = next((k for k in range(obj.end, len(sp.toks) - 1) if sp.toks[k].low in _UNTIL),
                     None)
            end = _arrived_at(sp, k) if k is not None else _led_to(sp, obj)
            if end is not None and end.cls == "road" and obj.cls == "road":
                out.append(Found(obj, "at_corner_of", second=end))
            elif end is not None:
                out.append(Found(end, "near"))
            elif obj.cls == "road" and obj.named and not _goes_on(sp, r):
                out.append(Found(obj, "along"))  # "walk north up X for a bit. After the
                # garage ...": the way ends somewhere along X, where the next sentence goes on
        elif r.relation in ("inside", "on") and obj.cls == "road" and (
                _turned_into(sp, r) or r.words == "onto"):
            out.append(Found(obj, "along"))  # "... and turn off into Y. The car park is on
            # that street", "come off the roundabout onto Y": the way goes on along Y
        elif direction_from(sp, r, obj) is not None:
            out.append(Found(obj, direction_from(sp, r, obj) or "near"))
    return out


_TURNS = ("turn", "turns", "turning", "turned")
# What may join a way's first street to its turn into the next ("..., then turn left into")
_TURN_WORDS = frozenset({",", "and", "then", "off", "left", "right", *_TURNS})


def _goes_on(sp: SentenceParse, r: RelOcc) -> bool:
    """The way goes on past the road of ``r`` to another road said after it ("up A and turn
    into B", "along A onto B"): A is left behind."""
    return any(x.start > r.start and (o := mention_at(sp, x.end)) is not None and o.cls == "road"
               for x in sp.relations)


def _turned_into(sp: SentenceParse, r: RelOcc) -> bool:
    """"turn into Y", "turn off onto Y", "turn left into Y", and with the verb left out, "(and /
    then) left into Y": the road the way turns into."""
    low = [t.low for t in sp.toks[max(0, r.start - 2):r.start]]
    return bool(low) and (low[-1] in _TURNS or len(low) == 2 and low[1] in (
        "off", "left", "right") and low[0] in (*_TURNS, "and", "then", ","))


def first_met(sp: SentenceParse, t: Mention) -> bool:
    """"The first marina you come to": the target is the first of its kind on the way."""
    low = [x.low for x in sp.toks]
    return "first" in t.mods and any(tuple(low[t.end:t.end + len(m)]) == m for m in _MET)


def way_of_names(sp: SentenceParse, stop: int) -> bool:
    """"Take X and turn off into Y; the small park on it ...": a route verb's clause that names
    only the streets of the way (no object noun of its own) tells the way, not the sought
    object, as "Follow X;" does."""
    return sp.toks[0].low in V.ROUTE_VERBS and _names_only_streets(sp, stop)


def _names_only_streets(sp: SentenceParse, stop: int, start: int = 0) -> bool:
    """Whether what is said from `start` to `stop` names streets (or points back) and nothing
    else."""
    said = [m for m in sp.mentions if start <= m.start < stop]
    return bool(said) and all(
        m.kind == "name" and m.cls == "road" or m.kind == "pronoun" for m in said)


# Words that open a way said with no verb ("Up X, then turn into Y;", "Along X ...")
_WAY_WORDS = frozenset({"up", "down", "along"})
# Words that open a heading of where a way passes ("Through the old town: up X, ...")
_PASSAGE_WORDS = frozenset({"through", "across"})


def _passage_heading_end(sp: SentenceParse) -> int:
    """"Through the old village: up X, then turn onto Y; ...": a heading of where the way
    passes, up to its colon, sets the scene of the way that follows it; the token after the
    colon, or 0 with no such heading."""
    toks = sp.toks
    if not toks or toks[0].low not in _PASSAGE_WORDS:
        return 0
    k = next((k for k, t in enumerate(toks) if t.punct), None)
    return k + 1 if k is not None and 1 < k <= 6 and toks[k].low == ":" else 0


def way_with_no_verb(sp: SentenceParse) -> int:
    """Start of what follows a way said with no verb of going ("Up X, then turn into Y; the
    little square ... is NAME", "Down X and left into Y;", "Through the old village: up X,
    then turn onto Y;"): like "Take X and turn off into Y;", a clause of street names and a
    turn into (or onto) the next ends at its semicolon (or colon) and tells the way, not the
    sought object; 0 when the sentence opens otherwise."""
    toks = sp.toks
    h = _passage_heading_end(sp)
    if len(toks) < h + 4 or toks[h].low not in _WAY_WORDS:
        return 0
    stop = next((k for k, t in enumerate(toks) if k > h + 1 and t.low in (";", ":")), None)
    if stop is None or stop + 1 >= len(toks) or \
            not any(t.low in ("into", "onto") for t in toks[h + 2:stop]):
        return 0
    return stop + 1 if _names_only_streets(sp, stop, h) else 0
