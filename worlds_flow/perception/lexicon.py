"""The concept lexicon: the words perception understands, shared by the segmenter, the Examiner's
region description and the agents' instruction interpretation.

A segmentation *concept* is a short text prompt ("red SUV", "gable roof", "swimming pool") that a
Reasoner proposes (paper §III-C). `parse_concept` turns one into a `ConceptSpec`: the object kind,
the SWS class it writes, an optional subtype (vehicle type, roof shape, court sport) and an optional
colour. Words the lexicon does not know are kept in ``ConceptSpec.ignored`` (and logged by the
segmenter), so nothing is dropped silently; text with no known object kind parses to None and the
segmenter reports it as unsupported.

Colours are named with a fixed palette (`COLOURS`): each name has an RGB prototype (used to label
pixels) and a family ("dark red" and "red" are both family red; "silver" is family gray), so
"is the roof gray?" matches a light-gray or silver roof, while "dark red" asks for that shade only.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

# --- colours -------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Colour:
    """A named colour: RGB prototype (0-255) and the family it answers to."""

    name: str
    rgb: tuple[int, int, int]
    family: str


# Order matters only for ties. Prototypes are spaced so that rendered colours (prototype +- small
# variation and sensor noise) fall back into their own cell; they are also what real pixels are
# labelled with, so they are plain, common colour names.
COLOURS: tuple[Colour, ...] = (
    Colour("black", (22, 22, 24), "black"),
    Colour("dark gray", (78, 79, 82), "gray"),
    Colour("gray", (128, 128, 130), "gray"),
    Colour("light gray", (165, 166, 168), "gray"),
    Colour("silver", (198, 200, 205), "gray"),
    Colour("white", (242, 242, 240), "white"),
    Colour("red", (200, 30, 35), "red"),
    Colour("dark red", (120, 22, 28), "red"),
    Colour("terracotta", (180, 85, 55), "red"),
    Colour("orange", (240, 130, 20), "orange"),
    Colour("yellow", (235, 210, 40), "yellow"),
    Colour("beige", (215, 195, 155), "beige"),
    Colour("brown", (110, 72, 40), "brown"),
    Colour("light green", (130, 185, 95), "green"),
    Colour("green", (60, 140, 55), "green"),
    Colour("dark green", (35, 78, 38), "green"),
    Colour("olive", (110, 115, 50), "green"),
    Colour("cyan", (70, 190, 215), "cyan"),
    Colour("light blue", (130, 170, 225), "blue"),
    Colour("blue", (35, 75, 180), "blue"),
    Colour("dark blue", (25, 35, 90), "blue"),
    Colour("purple", (110, 50, 140), "purple"),
    Colour("pink", (235, 140, 175), "pink"),
)
COLOUR_BY_NAME: dict[str, Colour] = {c.name: c for c in COLOURS}
COLOUR_NAMES: tuple[str, ...] = tuple(c.name for c in COLOURS)
COLOUR_FAMILIES: tuple[str, ...] = tuple(dict.fromkeys(c.family for c in COLOURS))

# Words people use -> palette name (or family name, which then means "any shade of the family").
COLOUR_SYNONYMS: dict[str, str] = {
    "grey": "gray",
    "dark grey": "dark gray",
    "light grey": "light gray",
    "charcoal": "dark gray",
    "slate": "dark gray",
    "graphite": "dark gray",
    "anthracite": "dark gray",
    "gunmetal": "dark gray",  # car paints: the dark metallic greys
    "gunmetal grey": "dark gray",
    "gunmetal gray": "dark gray",
    "pewter": "gray",
    "silvery": "silver",
    "metallic": "silver",
    "maroon": "dark red",
    "burgundy": "dark red",
    "crimson": "red",
    "scarlet": "red",
    "cherry": "red",
    "clay": "terracotta",
    "tan": "beige",
    "cream": "beige",
    "sand": "beige",
    "khaki": "beige",
    "champagne": "beige",  # the pale gold metallic of car paints
    "ivory": "white", "pearl": "white",  # the off-whites of paints
    "mustard": "yellow", "lilac": "purple",
    "golden": "yellow",
    "gold": "yellow",
    "lime": "light green",
    "turquoise": "cyan",
    "teal": "cyan",
    "aqua": "cyan",
    "navy": "dark blue",
    "navy blue": "dark blue",
    "sky blue": "light blue",
    "violet": "purple",
    "magenta": "pink",
    "light brown": "beige",
    "dark brown": "brown",
    "light red": "red",
    "bright red": "red",
}
_FAMILY_WORDS = {f: f for f in COLOUR_FAMILIES}


def canonical_colour(word: str) -> str | None:
    """A colour word or phrase -> palette name or family name (``"grey"`` -> ``"gray"``)."""
    w = " ".join(word.lower().replace("-", " ").split())
    if w in COLOUR_BY_NAME:
        return w
    if w in COLOUR_SYNONYMS:
        return COLOUR_SYNONYMS[w]
    return _FAMILY_WORDS.get(w)


def canonical_roof_shape(word: str) -> str:
    """A roof-shape word -> its one value ("gabled" -> "gable"); an unknown word as written."""
    w = word.strip().lower()
    return ROOF_SHAPE_SPELLINGS.get(w, w)


def colour_family(name: str) -> str | None:
    """Family of a palette name ("dark red" -> "red"); a family name is its own family."""
    c = canonical_colour(name)
    if c is None:
        return None
    return COLOUR_BY_NAME[c].family if c in COLOUR_BY_NAME else c


def colour_matches(asked: str, observed: str) -> bool:
    """Does an observed palette colour answer an asked colour word?

    A plain family word ("red", "gray", "blue") accepts every shade of the family; a shade word
    ("dark red", "silver", "light blue") accepts itself and its immediate neighbours in the family
    ("silver" accepts "light gray"), since shades blur under lighting.
    """
    a = canonical_colour(asked)
    o = canonical_colour(observed)
    if a is None or o is None:
        return False
    if a == o:
        return True
    fa, fo = colour_family(a), colour_family(o)
    if fa != fo:
        return False
    if a in _FAMILY_WORDS:  # family word, e.g. "red", "gray", "green", "blue"
        return True
    return o in _NEIGHBOURS.get(a, ())


_NEIGHBOURS: dict[str, tuple[str, ...]] = {
    "silver": ("light gray",),
    "light gray": ("silver", "gray"),
    "dark gray": ("gray",),
    "dark red": ("red",),
    "terracotta": ("red",),
    "light green": ("green",),
    "dark green": ("green",),
    "light blue": ("blue",),
    "dark blue": ("blue",),
}


def colours_of_family(word: str) -> tuple[str, ...]:
    """Palette names an asked colour word accepts (see `colour_matches`)."""
    return tuple(n for n in COLOUR_NAMES if colour_matches(word, n))


@lru_cache(maxsize=1)
def colour_lut() -> np.ndarray:
    """A 32x32x32 lookup table RGB (>> 3) -> palette index, nearest prototype in CIE Lab.

    Labelling a 2016 px image through it is one fancy-indexing step, so pixel colour names are
    cheap enough for every stop."""
    import cv2

    q = (np.arange(32, dtype=np.float32) * 8 + 4) / 255.0
    r, g, b = np.meshgrid(q, q, q, indexing="ij")
    grid = np.stack([r, g, b], axis=-1).reshape(-1, 1, 3).astype(np.float32)
    lab = cv2.cvtColor(grid, cv2.COLOR_RGB2Lab).reshape(-1, 3)
    protos = np.array([c.rgb for c in COLOURS], dtype=np.float32).reshape(-1, 1, 3) / 255.0
    plab = cv2.cvtColor(protos, cv2.COLOR_RGB2Lab).reshape(-1, 3)
    d = ((lab[:, None, :] - plab[None, :, :]) ** 2).sum(axis=-1)
    return d.argmin(axis=1).astype(np.uint8).reshape(32, 32, 32)


def label_colours(image: np.ndarray) -> np.ndarray:
    """Per-pixel palette index (uint8, HxW) of an RGB uint8 image; names in `COLOUR_NAMES`."""
    q = (image >> 3).astype(np.uint16)
    idx = (q[..., 0] << 10) | (q[..., 1] << 5) | q[..., 2]
    return colour_lut().reshape(-1)[idx]


def name_rgb(rgb: tuple[float, float, float] | np.ndarray) -> str:
    """Palette name of one RGB colour."""
    a = np.clip(np.asarray(rgb, dtype=float), 0, 255).astype(np.uint8).reshape(1, 1, 3)
    return COLOURS[int(label_colours(a)[0, 0])].name


# --- object kinds ---------------------------------------------------------------------------------

VEHICLE_TYPES: tuple[str, ...] = ("car", "suv", "van", "truck", "bus")
ROOF_SHAPES: tuple[str, ...] = ("flat", "gable", "hip")

# phrase -> (kind, subtype). Longest phrases are matched first.
_KIND_WORDS: dict[str, tuple[str, str | None]] = {
    # vehicles
    "vehicle": ("vehicle", None),
    "vehicles": ("vehicle", None),
    "automobile": ("vehicle", None),
    "car": ("vehicle", "car"),
    "cars": ("vehicle", "car"),
    "sedan": ("vehicle", "car"),
    "saloon": ("vehicle", "car"),
    "hatchback": ("vehicle", "car"),
    "coupe": ("vehicle", "car"),
    "taxi": ("vehicle", "car"),
    "cab": ("vehicle", "car"),
    "estate car": ("vehicle", "car"),
    "station wagon": ("vehicle", "car"),
    "suv": ("vehicle", "suv"),
    "suvs": ("vehicle", "suv"),
    "sport utility vehicle": ("vehicle", "suv"),
    "crossover": ("vehicle", "suv"),
    "jeep": ("vehicle", "suv"),
    "4x4": ("vehicle", "suv"),
    "van": ("vehicle", "van"),
    "vans": ("vehicle", "van"),
    "minivan": ("vehicle", "van"),
    "minibus": ("vehicle", "van"),
    "camper": ("vehicle", "van"),
    "truck": ("vehicle", "truck"),
    "trucks": ("vehicle", "truck"),
    "lorry": ("vehicle", "truck"),
    "pickup": ("vehicle", "truck"),
    "pickup truck": ("vehicle", "truck"),
    "box truck": ("vehicle", "truck"),
    "bus": ("vehicle", "bus"),
    "buses": ("vehicle", "bus"),
    "coach": ("vehicle", "bus"),
    # pools
    "pool": ("pool", None),
    "pools": ("pool", None),
    "swimming pool": ("pool", None),
    # parking
    "parking lot": ("parking", None),
    "parking lots": ("parking", None),
    "parking": ("parking", None),
    "car park": ("parking", None),
    "parking area": ("parking", None),
    "parking space": ("parking", None),
    "parking deck": ("parking", None),
    # roofs / buildings seen from above
    "roof": ("roof", None),
    "roofs": ("roof", None),
    "rooftop": ("roof", None),
    "building": ("roof", None),
    "buildings": ("roof", None),
    "house": ("roof", None),
    # trees
    "tree": ("tree", None),
    "trees": ("tree", None),
    "tree canopy": ("tree", None),
    # courts
    "court": ("court", None),
    "courts": ("court", None),
    "tennis court": ("court", "tennis"),
    "basketball court": ("court", "basketball"),
    "sports court": ("court", None),
}
# Every roof-shape spelling people write -> one value ("gabled" and "pitched" are gable roofs; a
# dome is a domed roof). Readings, gold and scorer compare these values, never the spellings.
ROOF_SHAPE_SPELLINGS: dict[str, str] = {
    "flat": "flat", "gable": "gable", "gabled": "gable", "pitched": "gable", "peaked": "gable",
    "slanted": "gable", "sloped": "gable", "sloping": "gable", "hip": "hip", "hipped": "hip",
    "dome": "dome", "domed": "dome", "sawtooth": "sawtooth", "saw-tooth": "sawtooth",
}
# The shapes the roof segmenter tells apart (the concept words: "gable roof")
_ROOF_SHAPE_WORDS: dict[str, str] = {
    w: s for w, s in ROOF_SHAPE_SPELLINGS.items() if s in ROOF_SHAPES and w in (
        "flat", "gable", "gabled", "pitched", "hip", "hipped")}
# The SWS class each kind writes (sws.model.RUNTIME_CLASSES).
KIND_CLASS: dict[str, str] = {
    "vehicle": "vehicle",
    "pool": "swimming_pool",
    "parking": "parking",
    "roof": "building",
    "tree": "tree",
    "court": "pitch",
}
KINDS: tuple[str, ...] = tuple(KIND_CLASS)
_STOP_WORDS = frozenset({
    "a", "an", "the", "my", "our", "your", "his", "her", "their", "of", "with", "on", "in", "at",
    "near", "by", "and", "or", "some", "any", "one", "is", "are", "coloured", "colored", "color",
    "colour", "painted", "parked",
})


@dataclass(frozen=True, slots=True)
class ConceptSpec:
    """A parsed segmentation concept.

    ``kind`` is one of `KINDS`; ``cls`` the SWS class it writes; ``subtype`` a vehicle type, roof
    shape or court sport; ``colour`` a palette or family name (None: any colour); ``ignored`` the
    words the lexicon did not use."""

    text: str
    kind: str
    cls: str
    subtype: str | None = None
    colour: str | None = None
    ignored: tuple[str, ...] = field(default=())

    @property
    def canonical(self) -> str:
        """Normalised concept text: 'red suv', 'gable roof', 'pool'."""
        words = [self.colour] if self.colour else []
        if self.kind == "vehicle":
            words.append(self.subtype or "vehicle")
        elif self.kind == "roof":
            words += [self.subtype, "roof"] if self.subtype else ["roof"]
        elif self.kind == "court":
            words += [self.subtype, "court"] if self.subtype else ["court"]
        else:
            words.append({"parking": "parking lot"}.get(self.kind, self.kind))
        return " ".join(w for w in words if w)

    def accepts_colour(self, observed: str | None) -> bool:
        if self.colour is None:
            return True
        return observed is not None and colour_matches(self.colour, observed)


def _tokens(text: str) -> list[str]:
    return re.findall(r"[a-z0-9]+", text.lower().replace("-", " "))


def _take_phrases(tokens: list[str], table: dict[str, object],
                  max_len: int = 3) -> list[tuple[int, int, str]]:
    """Greedy longest-first phrase matches: (start, end, phrase)."""
    out: list[tuple[int, int, str]] = []
    i = 0
    while i < len(tokens):
        for n in range(min(max_len, len(tokens) - i), 0, -1):
            ph = " ".join(tokens[i : i + n])
            if ph in table:
                out.append((i, i + n, ph))
                i += n
                break
        else:
            i += 1
    return out


_COLOUR_TABLE: dict[str, object] = {
    **{n: n for n in COLOUR_NAMES},
    **COLOUR_SYNONYMS,
    **_FAMILY_WORDS,
}


def parse_concept(text: str) -> ConceptSpec | None:
    """Parse a concept such as "red SUV", "dark grey hatchback", "hipped roof", "tennis court".

    Returns None when the text names no object kind the lexicon knows (the caller reports it as
    unsupported). The last object word wins ("car park" is parking, "parking car" a car).
    """
    toks = _tokens(text)
    if not toks:
        return None
    kinds = _take_phrases(toks, _KIND_WORDS)  # type: ignore[arg-type]
    if not kinds:
        return None
    used = set()
    s, e, phrase = kinds[-1]
    used.update(range(s, e))
    kind, subtype = _KIND_WORDS[phrase]
    rest = [t if i not in used else "" for i, t in enumerate(toks)]
    colour: str | None = None
    for cs, ce, cph in _take_phrases(rest, _COLOUR_TABLE):
        if colour is None:
            colour = canonical_colour(cph)
        used.update(range(cs, ce))
    if kind == "roof":
        for i, t in enumerate(toks):
            if i not in used and t in _ROOF_SHAPE_WORDS:
                subtype = _ROOF_SHAPE_WORDS[t]
                used.add(i)
    if kind == "vehicle" and subtype is None:
        # "red car park" was parking; "a red pickup" truck; here: other vehicle words before it
        for ks, ke, kph in kinds[:-1]:
            k2, st2 = _KIND_WORDS[kph]
            if k2 == "vehicle" and st2:
                subtype = st2
                used.update(range(ks, ke))
    ignored = tuple(t for i, t in enumerate(toks) if i not in used and t not in _STOP_WORDS)
    return ConceptSpec(
        text=text, kind=kind, cls=KIND_CLASS[kind], subtype=subtype, colour=colour, ignored=ignored
    )


def vehicle_type_words() -> dict[str, str]:
    """Every vehicle word the lexicon knows -> vehicle type (None for generic words omitted)."""
    return {w: st for w, (k, st) in _KIND_WORDS.items() if k == "vehicle" and st}


def colour_words() -> dict[str, str]:
    """Every colour word the lexicon knows -> its canonical palette or family name."""
    return {w: canonical_colour(w) or w for w in _COLOUR_TABLE}
