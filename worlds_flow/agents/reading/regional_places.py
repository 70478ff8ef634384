"""Everyday place words of Australian, Irish and Indian English ("out the front of the servo",
"the cottage up the boreen", "beside to the petrol bunk"): the objects of the map they name, as
its tags state them. `nouns` and `compounds` take them into the reading's vocabulary, so they
are read as the British and American words for the same places are. General words of each
register, never words of one description.
"""

from __future__ import annotations

# Single words -> (SWS class, subtype)
REGIONAL_NOUNS: dict[str, tuple[str, str | None]] = {
    # Australian: a petrol station (the servo), a bottle shop (the bottle-o)
    "servo": ("amenity", "fuel"), "bottle-o": ("shop", "alcohol"), "bottlo": ("shop", "alcohol"),
    # Irish: a narrow country lane (a boreen, Irish bóithrín), drawn as a track
    "boreen": ("road", "track"),
    # Indian English: a drain or a small stream (the nullah, nala), a warehouse (a godown), an
    # open ground (the maidan), a roadside eatery (a dhaba)
    **{w: ("waterway", "drain") for w in ("nullah", "nullahs", "nallah", "nala", "nalla")},
    "godown": ("building", "warehouse"), "maidan": ("grass", None),
    "dhaba": ("amenity", "restaurant"),
}

# Multi-word place nouns (the last word is the head) -> (SWS class, subtype)
REGIONAL_COMPOUNDS: dict[tuple[str, ...], tuple[str, str | None]] = {
    # Australian: a car dealer's lot, the grass verge between footpath and road, a corner shop,
    # a sports ground, a practice wicket
    ("car", "yard"): ("shop", "car"), ("car", "yards"): ("shop", "car"),
    ("nature", "strip"): ("grass", "verge"), ("milk", "bar"): ("shop", "convenience"),
    ("footy", "oval"): ("pitch", None), ("footy", "ground"): ("pitch", None),
    ("cricket", "nets"): ("pitch", "cricket"),
    ("bottle", "shop"): ("shop", "alcohol"),
    # Indian English: a petrol station (petrol bunk, petrol pump)
    ("petrol", "bunk"): ("amenity", "fuel"), ("petrol", "pump"): ("amenity", "fuel"),
    # Irish and British: an off-licence
    ("off", "licence"): ("shop", "alcohol"),
}
