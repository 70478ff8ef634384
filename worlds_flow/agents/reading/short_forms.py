"""Short forms of plain words, as note-takers write them ("3 storey bldg opp X Sq", "wht van",
"nr the tennis cts", "Car pk w/ 20 spaces"). Each is read as the full word it stands for (its
token's `low`), so its relation, class or colour is found; the text keeps its spelling, so a
name or phrase is kept as written. Street suffixes ("Rd", "St", "Ln"), measures ("ft", "yds")
and the trade's own short forms (`tasking.trade_words`: "bldg", "w/", "approx") are read
elsewhere; words a short form could also be ("ct" a court or a street) are left out."""

from __future__ import annotations

import re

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
          "trks": "trucks", "rndabt": "roundabout"}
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
