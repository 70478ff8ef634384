"""Vehicles in a description: the one said later in the place named first, the unknown noun
a vehicle cue makes one ("a black cat parked ..."), and the vehicle a place holds."""

from __future__ import annotations

import re

from worlds_flow.agents.reading import attributes as A
from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.nouns import CAR_BODIES
from worlds_flow.agents.reading.sentence import SentenceParse, Structure, mention_at
from worlds_flow.agents.reading.words import colour_of, object_word
from worlds_flow.perception import lexicon

_VEHICLE_CUES = ("parked", "driving", "headlights", "windshield", "tail lights")
_NEW_CLAUSE = ("there", "there's", "which", "but")  # words that open a clause of its own


def vehicle_said_later(st: Structure) -> Mention | None:
    """"Parking lot behind X. ..., it's the fourth row, sixth car from the left: a dark blue
    pickup": a place that holds vehicles named first, then "it's" a vehicle in a later
    sentence: the vehicle is sought (the one a colon sets off names it best), the place holds
    it."""
    t = st.target
    if t is None or t.vehicle:
        return None
    for sp in st.sentences[st.target_sent + 1:]:
        low = [x.low for x in sp.toks]
        meant = _vehicle_meant(sp, low)
        if meant is not None:
            return meant
        if t.cls not in V.VEHICLE_PLACES:
            continue
        k = next((i for i, w in enumerate(low) if w == "it's" or w == "it" and low[i + 1:i + 2]
                  in (["is"], ["'s"])), None)
        # the copula's own clause: "It is small and there are 12 cars in it" lists contents
        stop = next((j for j in range(k + 1, len(low)) if low[j] in _NEW_CLAUSE), len(low)) \
            if k is not None else 0
        said = [m for m in sp.mentions if k is not None and k < m.start < stop and m.vehicle]
        if said:
            return next((m for m in said if low[m.start - 1] == ":"), said[0])
    return None


# Who means the object a run-on's last sentence names ("... is the blue car I mean")
_MEANING = (["i", "mean"], ["i", "want"], ["we", "want"], ["you", "want"], ["i", "need"])


def _vehicle_meant(sp: SentenceParse, low: list[str]) -> Mention | None:
    """"... past the X. Its the red car parked on your left", "Third one along on your right is
    the blue car I mean": a later sentence that opens with "it's the <vehicle>" or says "is the
    <vehicle> I mean" names the vehicle sought, whatever place was read first (a landmark on
    the way there)."""
    k = 1 if low[:1] == ["it's"] else 2 if low[:2] == ["it", "is"] else 0
    m = mention_at(sp, k) if k else None
    if m is not None and m.vehicle:
        return m
    for j, w in enumerate(low):
        m = mention_at(sp, j + 1) if w in ("is", "'s") else None
        if m is not None and m.vehicle and low[m.end:m.end + 2] in _MEANING:
            return m
    return None


def vehicle_fallback(text: str, st: Structure) -> tuple[str, list[str]] | None:
    """"A black cat parked ...": an unknown noun with a colour and a vehicle cue is a vehicle."""
    low = text.lower()
    words = re.findall(r"[\w'\-]+", low)
    bodies = [i for i in range(1, len(words)) if words[i] in CAR_BODIES and
              colour_of(words[i - 1]) is not None]
    if not any(c in low for c in _VEHICLE_CUES) and not bodies:
        return None
    for i in bodies or range(1, len(words)):
        c = colour_of(words[i - 1])
        if c is not None and object_word(words[i]) is None and words[i] not in V.COMMON:
            return f"{words[i - 1]} {words[i]}", [c]
    return ("vehicle", [])


def vehicle_feature(st: Structure, context: list[str]) -> str | None:
    """The concept ("beige suv") of the first vehicle besides the target, unless it is a
    neighbour stated as visual context."""
    for sp in st.sentences:
        for m in sp.mentions:
            if not m.vehicle or m is st.target or m.phrase in context:
                continue
            vt = m.subtype if m.subtype in lexicon.VEHICLE_TYPES else "car"
            cols = A.from_words(m.mods, vehicle=True).colours
            return f"{cols[0]} {vt}" if cols else vt
    return None
