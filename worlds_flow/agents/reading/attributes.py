"""The target's attributes: colours (of the whole, of the roof, of the walls), size, shape,
material, storey count, vehicle type.

Only the target's words count: its modifiers ("A small white three level building"), what follows
its head ("with a black roof and brown walls"), and clauses whose subject is the target ("It has
a brown and gray roof", "Its hood is blue and the roof is white", "it's a red car"). A colour of an
anchor building or a neighbour car is never the target's. This module holds the `Attrs` record and
its reading from the target's words; what clauses and fragments predicate of it is `predicated`.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.storeys import NUM as _NUM
from worlds_flow.agents.reading.storeys import compared_count, group_fact
from worlds_flow.agents.reading.words import colour_of, object_word, shape_of
from worlds_flow.perception import lexicon

SURFACES = {"surface", "paint", "paintwork", "finish", "body", "colour", "color"}
# Words that may stand between a colour and the surface it colours: "a flat grey roof" has the
# colour first, but "a grey corrugated roof", "green copper roof", "a white rendered front" put a
# finish or material between them.
FINISHES = {"tiled", "tile", "rendered", "corrugated", "painted", "slate", "copper", "metal",
            "shingled", "clad", "stucco", "plastered", "glass", "brick", "stone", "concrete",
            "wooden", "wood", "timber", "tin", "zinc", "lead", "pebbledashed", "panelled",
            "felt", "felted"}
_ROOF_KINDS = frozenset(V.ROOF_SHAPE_WORDS)
WALL_NOUNS = {"wall", "walls", "brick", "bricks", "facade", "siding", "frontage", "front",
              "render", "cladding", "shopfront", "storefront",
              # what a wall is covered with ("grey pebbledash", "white weatherboards")
              "pebbledash", "pebble-dash", "roughcast", "harling", "weatherboard",
              "weatherboards", "weatherboarding", "clapboard", "clapboards"}
# Glass the target has is its walls seen from above ("with blue-grey glass in front"), unless
# a noun follows it or it ends the modifiers before one: "a dark blue glass tower" is all glass
_GLASS = {"glass", "glazing"}
# What makes a wall a plot's boundary, not the target's own walls ("a red compound wall", "the
# boundary wall", "a pink garden wall"): its colour is the boundary's, no attribute of the target
_BOUNDARY_KINDS = {"compound", "boundary", "perimeter", "garden", "yard", "retaining"}
_BOUNDARY_HEADS = {"wall", "walls", "fence", "fences", "railing", "railings"}


def walls_at(words: list[str], i: int, *, post: bool) -> bool:
    """The word at i names the target's walls ("brown walls", "white render", "a blue shop
    front", "blue glass in front"); "front" only where no door, garden or "of" follows; glass
    ending the words only where they follow the head (``post``: "with blue glass"), not where
    they are a head's modifiers ("dark blue glass" of "a dark blue glass tower")."""
    w = words[i]
    if w in _GLASS:
        return object_word(words[i + 1]) is None if i + 1 < len(words) else post
    return w in WALL_NOUNS and not (
        w == "front" and (i + 1 >= len(words) or words[i + 1] in _NOT_WALL_AFTER_FRONT))


def boundary_after(words: list[str], k: int) -> bool:
    """The words at k name a plot's boundary wall or fence ("compound wall", "boundary
    fence"), so a colour just before them is the boundary's."""
    return words[k:k + 1] != [] and words[k] in _BOUNDARY_KINDS and \
        words[k + 1:k + 2] != [] and words[k + 1] in _BOUNDARY_HEADS
# A wash that is a colour of the walls ("a whitewashed cottage", "limewashed walls")
_WASHES = {"whitewashed": "white", "whitewash": "white", "limewashed": "white",
           "limewash": "white"}
# What a front is the front of, said before it ("the blue shop front"): still the walls' colour
_FRONT_KINDS = {"shop", "store"}
_NOT_WALL_AFTER_FRONT = {"door", "doors", "garden", "gardens", "yard", "window", "windows",
                         "porch", "of", "gate", "steps", "entrance", "lawn", "wheel", "wheels"}
DEGREE = {"very", "quite", "fairly", "rather", "pretty", "really", "mostly", "mainly", "all"}
# A dome or cupola is the roof seen from above ("it has a big grey dome").
ROOF_NOUNS = {"roof", "roofs", "roofed", "rooftop", "dome", "domes", "cupola"}
# Roof-shape participles said of a building itself ("a gabled cottage", "the hipped bungalow",
# "a domed chapel"): its roof has that shape ("sloping", "pitched" are said of grounds too)
_ROOFED_BUILDING = {"gabled", "hipped", "domed"}


@dataclass
class Attrs:
    colours: list[str] = field(default_factory=list)  # the whole (one surface, in order)
    colour_options: list[str] = field(default_factory=list)  # "blue/gray": alternatives
    roof: list[str] = field(default_factory=list)
    wall: list[str] = field(default_factory=list)
    size: str | None = None
    shape: str | None = None
    roof_shape: str | None = None
    material: str | None = None
    levels: int | None = None
    superlative: str | None = None

    def merge(self, other: Attrs) -> None:
        for k in ("size", "shape", "roof_shape", "material", "levels", "superlative"):
            if getattr(self, k) is None:
                setattr(self, k, getattr(other, k))
        if not self.colours and not self.colour_options:
            self.colours, self.colour_options = other.colours, other.colour_options
        if not self.roof:
            self.roof = other.roof
        if not self.wall:
            self.wall = other.wall


def names_roof(words: list[str]) -> bool:
    """The words speak of a roof (only a built thing has one)."""
    return any(w in ROOF_NOUNS for w in words)


def colour_runs(words: list[str]) -> list[tuple[int, int, list[str], bool]]:
    """Runs of colour words: (start, end, canonical colours, alternatives?) — "white and brown",
    "Brown, Gray and white", "blue or gray", "dark blue", "very light grey"."""
    out: list[tuple[int, int, list[str], bool]] = []
    i = 0
    n = len(words)
    while i < n:
        c, k = colour_at(words, i)
        if c is None:
            i += 1
            continue
        start, cols, alt = i, [c], False
        i = k
        while i < n:
            j = i
            if words[j] in (",", "and", "or"):
                alt = alt or words[j] == "or"
                j += 1
                if j < n and words[j] in ("and", "or"):
                    alt = alt or words[j] == "or"
                    j += 1
            else:
                break
            if j >= n:
                break
            c2, k2 = colour_at(words, j)
            if c2 is None:
                break
            cols.append(c2)
            i = k2
        out.append((start, i, list(dict.fromkeys(cols)), alt))
    return out


def colour_at(words: list[str], i: int) -> tuple[str | None, int]:
    w = words[i]
    if w in ("very", "bright", *_PAINT_FINISHES) and i + 1 < len(words):
        c, k = colour_at(words, i + 1)
        if c is not None or w not in _PAINT_FINISHES:
            return c, k  # "metallic blue", "matt black": the paint's finish, then its hue
    if i + 1 < len(words):
        two = f"{w} {words[i + 1]}"
        if two in V.COLOUR_WORDS:
            return V.COLOUR_WORDS[two], i + 2
    if w in ("light", "dark") and i + 1 < len(words) and words[i + 1] in (
            "colored", "coloured", "color", "colour"):
        return None, i + 2
    if w in _SHADES and i + 1 < len(words):
        shaded = _shaded_at(_SHADES[w], words, i + 1)
        if shaded[0] is not None or w in ("pale", "deep"):
            return shaded
    if w in FINISHES and i + 1 < len(words) and words[i + 1] in ROOF_NOUNS:
        return None, i + 1  # "a steep slate roof": the roof's material, not its colour
    if _tint(w) and i + 1 < len(words) and colour_of(words[i + 1]) is not None:
        return colour_at(words, i + 1)  # "silvery grey", "reddish brown": the second is the hue
    return colour_of(w), i + 1


# Shade words and the palette's shade each says ("pale blue" is light blue, "deep red" dark red)
_SHADES = {"light": "light", "dark": "dark", "pale": "light", "deep": "dark"}
# How a vehicle's paint is finished: before a hue it names no colour of its own ("metallic"
# alone is silver)
_PAINT_FINISHES = ("metallic", "matt", "matte", "gloss", "glossy", "pearl")


def _tint(w: str) -> bool:
    """"silvery", "greeny", "reddish": a colour adjective made of a colour word, which tints
    the colour word after it rather than naming a second colour."""
    return w.endswith("ish") and colour_of(w) is not None or \
        w.endswith("y") and colour_of(w[:-1]) is not None


def _shaded_at(shade: str, words: list[str], i: int) -> tuple[str | None, int]:
    """"dark navy", "light silvery grey", "dark slate roof": a shade word before a colour (a
    tinted one, or a finish that names a colour) shades it where the palette has that shade,
    else the colour stands as named ("navy" is dark blue already)."""
    if words[i] in FINISHES and colour_of(words[i]) is not None:
        c, k = colour_of(words[i]), i + 1  # (a finish's colour only with a shade said)
    else:
        c, k = colour_at(words, i)
    if c is None:
        return None, i
    family = lexicon.colour_family(c) or c
    shaded = f"{shade} {family}"
    return (shaded if shaded in lexicon.COLOUR_BY_NAME else c), k


def levels_in(words: list[str]) -> int | None:
    """The storey count the words state ("a six-storey building", "of nine storeys"), of the
    thing they describe (not a group's: `group_fact`), or None."""
    for i, w in enumerate(words):
        m = re.fullmatch(r"(\w+)-(storey|story|level|floor)s?", w)
        if m and m.group(1) in _NUM and not group_fact(words, i) and not compared_count(words, i):
            return _NUM[m.group(1)]
        if w in V.LEVEL_WORDS and i and words[i - 1] in _NUM and words[i - 1] not in (
                "a", "an") and not group_fact(words, i - 1) and not compared_count(words, i - 1):
            return _NUM[words[i - 1]]
    return None


def _shapes_roof(words: list[str], i: int, roof_idx: set[int]) -> bool:
    """The roof-shape word at i is the roof's: the roof next ("a flat roof", "a flat tiled
    roof"), or past the roof's colour ("a flat light grey roof")."""
    j = i + 1
    if j < len(words):
        c, e = colour_at(words, j)
        j = e if c is not None else j
    return j in roof_idx or j + 1 in roof_idx


def from_words(words: list[str], *, vehicle: bool, post: bool = False) -> Attrs:
    """Attributes in a run of lower-case words: the target's modifiers, or (``post``) what
    follows its head or a clause about it, where only roof / wall colours and size words count
    ("with a red line on the roof" gives no colour of the whole)."""
    a = Attrs()
    roof_idx = {i for i, w in enumerate(words) if w in ROOF_NOUNS}
    wall_idx = {i for i in range(len(words)) if walls_at(words, i, post=post)}
    for s, e, cols, alt in colour_runs(words):
        e0 = e
        while e < len(words) and e - e0 < 2 and (words[e] in FINISHES | _ROOF_KINDS and (
                e + 1 in roof_idx or e + 1 in wall_idx or words[e + 1:e + 2] and
                words[e + 1] in FINISHES | _ROOF_KINDS) or words[e] in _FRONT_KINDS and
                e + 1 in wall_idx and words[e + 1] not in ("brick", "bricks")):
            e += 1  # "a grey corrugated roof", "a brown tiled hip roof": the roof's colour
        if e > e0 and e not in roof_idx and e not in wall_idx:
            e = e0
        nxt = words[e] if e < len(words) else ""
        nxt2 = words[e + 1] if e + 1 < len(words) else ""
        if boundary_after(words, e):
            continue  # "having red compound wall": the plot's wall, not the target
        if vehicle:
            target = a.colours
        elif s >= 2 and words[s - 1] in ("is", "are") and s - 2 in roof_idx:
            target = a.roof  # "... and the roof is brown colour": predicated of the roof
        elif e in roof_idx or ((nxt in ("tiled", "tile") or nxt in V.ROOF_SHAPE_WORDS)
                                and e + 1 in roof_idx):
            target = a.roof
        elif e in wall_idx and nxt not in ("building", "house") and nxt2 not in (
                "building", "house"):
            target = a.wall if nxt in (WALL_NOUNS | _GLASS) - {"brick", "bricks"} else a.colours
            if nxt in ("brick", "bricks") and not a.wall and not vehicle:
                a.wall.extend(cols)  # "a red-brick school": red walls (and, seen whole, red)
        else:
            target = a.colours
        if post and target is a.colours and nxt not in SURFACES:
            continue  # "with a red line": no colour of the whole; "with the green surface" is
        if target:
            continue
        if alt and len(cols) > 1:
            a.colour_options = cols
            target.append(cols[0])
        else:
            target.extend(cols)
    if not vehicle and not a.wall:
        a.wall.extend(dict.fromkeys(_WASHES[w] for w in words if w in _WASHES))
    for i, w in enumerate(words):
        if i in roof_idx and w in V.ROOF_SHAPE_WORDS and not vehicle and a.roof_shape is None:
            a.roof_shape = V.ROOF_SHAPE_WORDS[w]  # "a grey dome": a domed roof
        if w in V.ROOF_SHAPE_WORDS and not vehicle and a.roof_shape is None and (
                i - 1 in roof_idx or i - 2 in roof_idx) and words[i + 1:i + 2] in (
                    ["type"], ["style"], ["shape"], ["form"]):
            a.roof_shape = V.ROOF_SHAPE_WORDS[w]  # "red tile roof gable type": named after it
        if post:
            if w in V.ROOF_SHAPE_WORDS and not vehicle and _shapes_roof(words, i, roof_idx):
                a.roof_shape = V.ROOF_SHAPE_WORDS[w]
            elif w in V.SHAPE_WORDS and len(w) > 1 and words[i + 1:i + 2] in (["shape"], ["form"]):
                a.shape = a.shape or V.SHAPE_WORDS[w]  # "with round shape", "of square form"
            elif w in V.MATERIAL_WORDS and i + 1 in wall_idx and not vehicle and \
                    a.material is None:
                a.material = V.MATERIAL_WORDS[w]  # "with red brick walls": the walls are its own
            continue
        if w in V.COMPARATIVE_WORDS and a.superlative is None:
            a.superlative = V.COMPARATIVE_WORDS[w]  # "the larger park": of the candidates
            continue
        if w in V.SIZE_WORDS and a.size is None:
            if w == "short" or (w == "long" and i + 1 < len(words) and words[i + 1] in (
                    "side", "windows")):
                continue
            a.size = V.SIZE_WORDS[w]
        elif V.MEASURE_NOUNS.get(w) and a.shape is None and words[i + 1:i + 2] == ["of"]:
            a.shape = V.MEASURE_NOUNS[w]  # "a small triangle of grass" is triangular
        elif shape_of(w) is not None and a.shape is None:
            a.shape = shape_of(w)
        elif w in V.MATERIAL_WORDS and not vehicle and a.material is None:
            a.material = V.MATERIAL_WORDS[w]
        elif w in V.ROOF_SHAPE_WORDS and not vehicle and (
                _shapes_roof(words, i, roof_idx) or w in _ROOFED_BUILDING):
            a.roof_shape = V.ROOF_SHAPE_WORDS[w]  # "a flat roof", "a gabled cottage"
        elif w in V.SUPERLATIVE_WORDS and a.superlative is None and not (
                i + 1 < len(words) and words[i + 1] in ("to", "from")):
            a.superlative = V.SUPERLATIVE_WORDS[w]
    if not vehicle:
        a.levels = levels_in(words)  # "a six-storey building", "... of nine storeys"
    return a


def to_dict(a: Attrs, *, vehicle: bool) -> dict[str, str]:
    out: dict[str, str] = {}
    if a.roof and a.colours and not vehicle:
        out["wall_colour"] = " and ".join(a.colours)  # "a white building with a brown roof"
    elif a.colours:
        out["colour"] = " and ".join(a.colours)
    if a.roof and not vehicle:
        out["roof_colour"] = " and ".join(a.roof)
    if a.wall and not vehicle:
        out["wall_colour"] = " and ".join(a.wall)
    if a.size:
        out["size"] = a.size
    if a.shape:
        out["shape"] = a.shape
    if a.roof_shape:
        out["roof_shape"] = a.roof_shape
    if a.material:
        out["material"] = a.material
    if a.levels and not vehicle:  # storeys are a building's ("a garage with 6 levels, the SUV")
        out["levels"] = str(a.levels)
    return out
