"""Short forms of plain words, as note-takers write them ("3 storey bldg opp X Sq", "wht van",
"nr the tennis cts", "Car pk w/ 20 spaces"). Each is read as the full word it stands for (its
token's `low`), so its relation, class or colour is found; the text keeps its spelling, so a
name or phrase is kept as written. Street suffixes ("Rd", "St", "Ln"), measures ("ft", "yds")
and the trade's own short forms (`tasking.trade_words`: "bldg", "w/", "approx") are read
elsewhere; words a short form could also be ("ct" a court or a street) are left out."""

from __future__ import annotations

import re

from worlds_flow.agents.reading.bare_corners import bare_corners_said
from worlds_flow.agents.reading.name_heads import ROAD_HEADS
from worlds_flow.agents.reading.stance_openers import stance_openers_dropped

# Prepositions of place shortened ("opp the church", "nr X", "btwn A and B")
_PREPOSITIONS = {"opp": "opposite", "oppo": "opposite", "nr": "near", "bhd": "behind",
                 "bhnd": "behind", "btwn": "between", "betw": "between", "thru": "through",
                 "ovr": "over", "outsd": "outside", "besd": "beside"}
# Object nouns shortened, the vowels left out ("car pk", "tennis cts", "the stn")
_NOUNS = {"pk": "park", "pks": "parks", "cts": "courts", "crts": "courts", "crt": "court",
          "bldgs": "buildings", "blds": "buildings", "bld": "building", "hse": "house",
          "hses": "houses", "stn": "station", "sch": "school", "gdn": "garden", "gdns": "gardens",
          "ch": "church", "chyd": "churchyard",
          "pkg": "parking", "veh": "vehicle", "vehs": "vehicles", "trk": "truck",
          "trks": "trucks", "rndabt": "roundabout",
          "xing": "crossing", "xings": "crossings",  # "the pedestrian xing", as road signs write it
          "cnr": "corner", "crnr": "corner"}
# Colour words shortened ("wht van", "blk car", "dk blue", "slvr hatchback")
_COLOURS = {"wht": "white", "blk": "black", "blck": "black", "gry": "grey", "slv": "silver",
            "slvr": "silver",
            "grn": "green", "brn": "brown", "ylw": "yellow", "yel": "yellow", "yllw": "yellow",
            "orng": "orange", "prpl": "purple", "pnk": "pink",
            "dk": "dark", "drk": "dark", "lt": "light", "lgt": "light"}

SHORT_FORMS: dict[str, str] = {**_PREPOSITIONS, **_NOUNS, **_COLOURS}

# A short form of a preposition with a period ("opp. the church", "Nr. X"): it needs an object,
# so its period never ends the sentence
_STOPPED = re.compile(r"\b(" + "|".join(_PREPOSITIONS) + r")\.(?=\s+\w)", re.I)


def unstopped(text: str) -> str:
    """The period after a short preposition dropped ("opp. X" -> "opp X")."""
    return _STOPPED.sub(r"\1", text)


# Latin short forms that restate or exemplify what was just said ("Small park, i.e. the
# hedge-lined lawn", "(e.g. the one w/ 2 storeys)"): their periods end no sentence, and what
# follows is an apposition of the same object, read as one ("Small park, the hedge-lined lawn")
_RESTATING = re.compile(r"(?<![\w.])(?:i\.\s?e|e\.\s?g)\.(?:\s*,)?(?=\s)", re.I)
# "&" after a street's suffix and before another capitalised street ("the corner of Elm Ave &
# Oak Rd"): two streets, as "and" joins them (a pub's "Rose & Crown" has no suffix before it)
_SUFFIXES = "|".join(sorted((h.capitalize() for h in ROAD_HEADS), key=len, reverse=True))
_STREETS_JOINED = re.compile(
    rf"\b({_SUFFIXES})(\.?)\s*&\s*(?=(?:[A-Z][\w'-]*\s+){{1,3}}(?:{_SUFFIXES})\b)")
# "&" between lower-case words ("2 vans & a pickup", "red & white"): the word "and" ("m & s"
# of single letters, like "m&s", is a name's)
_WORDS_JOINED = re.compile(r"\b([a-z][a-z'-]+|\d+)\s+&\s+(?=[a-z\d])")


def spelt_out(text: str) -> str:
    """The text with the short-hand joiners written out: "i.e." / "e.g." dropped (their
    apposition stays), "&" between two streets or lower-case words read as "and", a corner
    said by two bare street names as "the corner of" them (`bare_corners`), a stance adverb
    opening a restating sentence dropped (`stance_openers`)."""
    text = stance_openers_dropped(bare_corners_said(_RESTATING.sub("", text)))
    text = _STREETS_JOINED.sub(r"\1\2 and ", text)
    return _WORDS_JOINED.sub(r"\1 and ", text)
