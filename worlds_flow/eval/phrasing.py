"""How the episode generator says a drafted episode: the draft (target, anchor, relation, the
attributes that make it unique) and the instruction templates, openers and spoken words it is
phrased with. Kept apart from the enumeration of drafts over a prior and a scene (`eval.generator`)
so the wording can be read and varied on its own."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

_OPENERS = ("", "Find ", "Go to ", "Please locate ", "I'm looking for ", "Fly to ", "Search for ")
_NEXT_TO = ("next to", "beside", "right next to", "adjacent to", "by")
_NEAR = ("near", "close to", "not far from", "near to", "around")
_SPOKEN_COLOUR = {
    "gray": ("gray", "grey"),
    "dark gray": ("dark gray", "dark grey", "charcoal"),
    "light gray": ("light gray", "light grey"),
    "terracotta": ("terracotta", "clay"),
}
_VEHICLE_WORDS = {
    "car": ("car", "car", "hatchback"),
    "suv": ("SUV", "suv"),
    "van": ("van",),
    "truck": ("truck", "lorry"),
    "bus": ("bus",),
}


@dataclass(frozen=True)
class Draft:
    kind: str
    target_id: str
    target_xy: tuple[float, float]
    anchor_id: str
    anchor_name: str
    relation: str
    attrs: dict[str, str]
    map_candidates: tuple[str, ...]
    truth_competitors: int  # same-class truth objects checked for uniqueness



def _say_colour(rng: np.random.Generator, colour: str) -> str:
    opts = _SPOKEN_COLOUR.get(colour, (colour,))
    return str(opts[int(rng.integers(len(opts)))])


def _a(word: str) -> str:
    """'a' or 'an' before a spoken word."""
    return "an" if word[:1].lower() in "aeiou" else "a"


def _pick(rng: np.random.Generator, opts: Sequence[str]) -> str:
    return str(opts[int(rng.integers(len(opts)))])


def phrase(d: Draft, rng: np.random.Generator) -> tuple[str, int]:
    """An instruction for a draft, and the template index used."""
    a = d.anchor_name
    opener = _pick(rng, _OPENERS)
    if d.kind == "building":
        rel = _pick(rng, _NEXT_TO)
        c = _say_colour(rng, d.attrs["colour"])
        shape = "" if d.attrs["shape"] == "flat" else f" {d.attrs['shape']}"
        noun = "house" if d.attrs["subtype"] in ("house", "detached") else "building"
        t = [
            f"{opener}the {noun} with {_a(c)} {c}{shape} roof {rel} {a}",
            f"{opener}the {c}-roofed {noun} {rel} {a}"
            if not shape
            else f"{opener}the {noun} {rel} {a} that has {_a(c)} {c}{shape} roof",
            f"There are a few buildings {rel} {a}; I mean the one with the {c}{shape} roof",
            f"{opener}a {noun} {rel} {a}. Its roof is {c}"
            + (f", with a{shape} shape" if shape else ""),
            f"{opener}the {noun} {rel} {a}, the one whose roof is {c}"
            + (f" and{shape}" if shape else ""),
        ]
    elif d.kind == "parking":
        rel = _pick(rng, _NEAR)
        c = _say_colour(rng, d.attrs["vehicle_colour"])
        v = _pick(rng, _VEHICLE_WORDS.get(d.attrs["vehicle_type"], ("car",)))
        lot = _pick(rng, ("parking lot", "car park", "parking area", "parking"))
        t = [
            f"{opener}the {lot} {rel} {a} where {_a(c)} {c} {v} is parked",
            f"{opener}the {lot} {rel} {a} with {_a(c)} {c} {v} in it",
            f"There is {_a(c)} {c} {v} parked in a {lot} {rel} {a}; take me to that {lot}",
            f"{opener}a {lot} {rel} {a}. {_a(c).title()} {c} {v} is parked there",
            f"{opener}the {lot} {rel} {a}, the one with the {c} {v}",
        ]
    elif d.kind == "vehicle":
        rel = _pick(rng, _NEAR)
        c = _say_colour(rng, d.attrs["colour"])
        v = _pick(rng, _VEHICLE_WORDS.get(d.attrs["vehicle_type"], ("car",)))
        t = [
            f"{opener}my {c} {v}, it is parked {rel} {a}",
            f"{opener}the {c} {v} parked {rel} {a}",
            f"I left my {c} {v} somewhere {rel} {a}, find it",
            f"{opener}{_a(c)} {c} {v} {rel} {a}",
            f"Where is the {c} {v}? It should be {rel} {a}",
        ]
    else:
        rel = _pick(rng, _NEAR)
        t = [
            f"{opener}the swimming pool {rel} {a}",
            f"{opener}the pool in a back yard {rel} {a}",
            f"There is a house with a pool {rel} {a}; find the pool",
            f"{opener}a swimming pool {rel} {a}",
            f"{opener}the outdoor pool {rel} {a}",
        ]
    k = int(rng.integers(len(t)))
    text = " ".join(t[k].split())
    return text[0].upper() + text[1:], k
