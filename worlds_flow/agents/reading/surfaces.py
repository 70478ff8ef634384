"""The target's surfaces stated in a clause of their own: "its roof is grey and gable", "its
front is painted yellow", a two-tone vehicle ("its hood is blue and the roof is white"), and
what a building is built of ("built of light brown stone"). `attributes` reads the phrases
around the target's head; these read whole clauses about it."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.attributes import DEGREE, Attrs, colour_at, colour_runs
from worlds_flow.agents.reading.words import object_word

# The parts a vehicle's body is made of, seen from above, that people colour one by one ("a
# blue cab and a white trailer", "red cab with a silver tank")
_BODY_PARTS = {"cab", "trailer", "body", "tank", "container", "tipper", "box", "bonnet", "hood"}


def vehicle_part_colours(words: list[str]) -> list[str]:
    """"Its hood is blue and the roof is white" -> [blue, white] (a two-tone vehicle); so are
    two coloured parts listed together ("blue cab and a white trailer": a part alone may be
    another vehicle, "behind a blue cab")."""
    out: list[str] = []
    for i, w in enumerate(words):
        if w in ("hood", "bonnet", "roof", "top", "body", "trunk", "boot", "side", "doors") and \
                i + 2 < len(words) and words[i + 1] in ("is", "are"):
            c, _ = colour_at(words, i + 2)
            if c and c not in out:
                out.append(c)
    if out:
        return out
    parts = [(s, e, cols) for s, e, cols, _alt in colour_runs(words)
             if e < len(words) and words[e] in _BODY_PARTS]
    for (_s1, e1, c1), (s2, e2, c2) in zip(parts, parts[1:], strict=False):
        between = [w for w in words[e1 + 1:s2] if w not in ("a", "an", "the")]
        if words[e1] != words[e2] and between in (["and"], ["with"]):
            return list(dict.fromkeys([*c1, *c2]))
    return out


# Wall surfaces a clause of its own may colour ("its front is painted yellow")
_PREDICATED_WALLS = {"walls", "wall", "front", "facade", "frontage", "siding"}


def _owned_by_the_head(words: list[str], i: int, head: str | None) -> bool:
    """"the hut's roof", "the huts roof", "the courts surface": the target's own noun in the
    possessive before the part, its apostrophe written or left out (a plain-register slip)."""
    return head is not None and i >= 2 and words[i - 2] == "the" and \
        words[i - 1] in (f"{head}'s", f"{head}s'", f"{head}s")


# The ground a court or a yard shows, said of it in a clause ("its surface is green"): its
# colour seen from above, not the map's surface=* (a surface word, "gravel", is `paving`'s)
_SEEN_SURFACES = {"surface"}


def surface_predicate(words: list[str], head: str | None = None) -> Attrs:
    """"its roof is grey and gable", "the one whose roof is green", "its front is painted
    yellow", "the courts surface is green": the roof, the walls or the ground seen stated in a
    clause of their own (``head``: the target's noun, whose possessive owns the part too)."""
    a = Attrs()
    for i, w in enumerate(words):
        owner = i == 0 or i and (words[i - 1] in ("its", "whose", "their") or words[i - 1] ==
                                 "the" and (i == 1 or words[i - 2] in (",", ";", "."))) or (
            i == 1 and object_word(words[0]) is not None) or _owned_by_the_head(words, i, head)
        # "...; the roof is red": its roof; "Roof is flat", "Building roof is flat" in a note
        if not (owner and i + 1 < len(words) and words[i + 1] in ("is", "are", "looks",
                                                                   "appears")):
            continue
        rest = words[i + 2:i + 8]
        rest = rest[:next((k for k, x in enumerate(rest) if x in (",", ";", ".")), len(rest))]
        if w in _PREDICATED_WALLS and not a.wall:
            runs = colour_runs(rest)[:1]
            if runs and all(x in {"painted", "rendered", "all"} | DEGREE for x in
                            rest[:runs[0][0]]):
                a.wall = runs[0][2]  # "its walls are (painted) white"
        if w in _SEEN_SURFACES and not a.colours:
            for _s, _e, cols, _alt in colour_runs(rest)[:1]:
                if _s == 0:
                    a.colours = cols  # "its surface is green"
        if w in ("roof", "roofs") and not a.roof:
            for _s, _e, cols, _alt in colour_runs(rest)[:1]:
                a.roof = cols
            for x in rest:
                if x in V.ROOF_SHAPE_WORDS:
                    a.roof_shape = V.ROOF_SHAPE_WORDS[x]
    return a


_BUILT_VERBS = {"built", "made", "constructed", "faced", "clad"}


def built_of(words: list[str]) -> Attrs:
    """"built of light brown stone", "made from red brick", "clad in timber": the material a
    participle of making names, and the colour before it (the walls', as in "red brick")."""
    a = Attrs()
    for i, w in enumerate(words[:-2]):
        if w not in _BUILT_VERBS or words[i + 1] not in ("of", "from", "in", "with", "out"):
            continue
        k = i + 2 + (words[i + 1:i + 3] == ["out", "of"])
        j = k
        while j < len(words) and j - k < 4 and words[j] not in V.MATERIAL_WORDS and (
                colour_at(words, j)[0] is not None or words[j] in DEGREE | {
                    "light", "dark", "pale", "and"}):
            j += 1
        if j < len(words) and words[j] in V.MATERIAL_WORDS:
            a.material = V.MATERIAL_WORDS[words[j]]
            a.wall = [c for _s, _e, cols, _alt in colour_runs(words[k:j]) for c in cols]
            return a
    return a
