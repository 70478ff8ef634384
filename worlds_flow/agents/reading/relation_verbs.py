"""The verbs a preposition belongs to, which decide what its object is to the target: a request's
particle ("look at X": X is sought), a way kept to ("Follow X"), the speaker's wish ("I'm after
X"), the viewer's going and arriving ("before you get to X", "it comes out on Y"). Read by
`relations.find_relations`."""

from __future__ import annotations

from worlds_flow.agents.reading.tokens import Tok

# How far along a way the target is ("halfway down X"): the way is gone along, as after a verb
PART_WAY = {"halfway", "midway", "partway"}


# Requests whose preposition belongs to the verb ("look at X", "check on X", "zoom in on X"):
# X is what is sought, not a place of it.
# Verbs of keeping to a way ("Follow Rua X", "following the river"): at a clause's start their
# object is the way there (what a route follows is near the target), never the target
FOLLOWING = {"follow", "following"}
CLAUSE_OPENINGS = {",", ";", ":", "and", "then"}
_REQUEST_PARTICLES = {"look": ("at",), "check": ("on",), "focus": ("on",), "zoom": ("in", "on")}


def request_particle(toks: list[Tok], i: int) -> bool:
    """Token i is the particle of an imperative request verb (at the start of its clause)."""
    k = i - 1
    if k >= 1 and toks[k].low == "in" and toks[k - 1].low == "zoom":
        k -= 1  # "zoom in on"
    if k >= 0 and toks[k].low == "eyes" and toks[i].low == "on":
        # radio talk: "we need eyes on the bus", "get eyes on X": X is the one to watch
        return k == 0 or toks[k - 1].low in ("need", "get", "put", "keep", "want", "have")
    if k < 0 or toks[i].low not in _REQUEST_PARTICLES.get(toks[k].low, ()):
        return False
    return k == 0 or toks[k - 1].low in ("please", "and", "then", ",", "pls", "just", "you", "to")
    # (also "can you check on ...", "I need you to look at ...")


_VIEWER = {"you", "you're", "we", "we're", "i", "i'm"}
_AUXILIARIES = {"are", "am", "will", "'ll", "can", "just", "first", "then", "have", "'ve"}


def speaker_is(toks: list[Tok], i: int) -> bool:
    """The word at i follows the speaker and a form of "be" ("I'm after", "we are after"): the
    speaker's wish, not the viewer's way."""
    prev = [t.low for t in toks[max(0, i - 2):i]]
    return bool(prev) and (prev[-1] in ("i'm", "we're") or len(prev) == 2 and prev[0] in (
        "i", "we") and prev[1] in ("am", "are", "'m", "'re", "was", "were"))


def viewer_goes(toks: list[Tok], v: int) -> bool:
    """The verb of going at token v is the viewer's: its subject is "you" / "we" / "I", or it
    opens its clause (an imperative "Come out of ..." or a participle "Coming out of ...")."""
    k = v - 1
    while k >= 0 and toks[k].low in _AUXILIARIES:
        k -= 1
    return k < 0 or toks[k].low in _VIEWER or toks[k].low in (",", ";", "and", "then")


BEFORE_OR_PAST = {"before", "just before", "after", "just after", "just past"}
_ARRIVALS = (("get", "to"), ("come", "to"), ("reach",), ("hit",), ("arrive", "at"))


def arriving(toks: list[Tok], k: int) -> int:
    """"before you get to the car park", "just after we reach the bridge": the words of the
    viewer's arriving at token k (their count; 0 if none), so the place arrived at is the
    object of "before" / "after", as in "before the car park"."""
    if k >= len(toks) or toks[k].low not in _VIEWER:
        return 0
    lows = tuple(t.low for t in toks[k + 1:k + 3])
    return next((1 + len(v) for v in _ARRIVALS if lows[:len(v)] == v), 0)


_COME = {"come", "comes", "came", "coming"}


def comes_out(toks: list[Tok], i: int) -> bool:
    """"the footpath ... comes out halfway along X", "an alley that comes out on Y": a way that
    comes out on a road meets it there (next to it), it does not run along it."""
    k = i - 1 - (i > 1 and toks[i - 1].low in PART_WAY)
    return k >= 1 and toks[k].low == "out" and toks[k - 1].low in _COME
