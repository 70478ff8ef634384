"""The nouns of a whole's parts and the sides they are named by (issue 11): "wing", "tower",
"annex"; "east", "northern", "north-eastern", "north eastern". Apart from `part_picks` (which
reads the phrases they open) so the tokens can see them too: a side and a part noun written
with capitals before "of" ("the North East Tower of X", "the East Wing of X") are the part on
that side of X, not one name running into X's."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V

# A whole's pieces ("the east wing of X", "the two halves of X"), of the whole's own kind
PIECES = {"wing", "part", "section", "half"}
# Structures that stand as parts of a building, which the map tags as its towers (a steeple or
# belfry is man_made=tower with tower:type=bell_tower; a spire is a tower's roof): the tower
TOWERS = {"tower": "tower", "spire": "tower", "steeple": "tower", "belfry": "tower",
          "campanile": "tower"}
# A building joined onto the whole ("the west annex of X"): no part inside it, attached to it
ANNEXES = {"annex", "annexe", "extension"}


def _compass(word: str) -> str | None:
    """A compass word or adjective, one or two points ("north", "northern", "north-eastern",
    "northeastern"): its direction."""
    w = word.replace("-", "")
    w = w[:-3] if w.endswith("ern") else w
    return w if w in V.DIRECTIONS else None


def side_at(low: list[str], k: int) -> tuple[str, int] | None:
    """The side a part is named by at ``k`` and how many words say it: one ("east",
    "northern", "north-eastern") or two ("north eastern", which the text's own folding of
    "north east" leaves apart before an adjective ending, or a capitalised "North East")."""
    if k + 1 < len(low) and low[k] in ("north", "south") and \
            low[k + 1].startswith(("east", "west")):
        two = _compass(low[k] + low[k + 1])
        if two is not None:
            return two, 2
    one = _compass(low[k]) if k < len(low) else None
    return (one, 1) if one is not None else None


def singular(low: str) -> str:
    """A part noun's singular ("belfries", "annexes", "halves", "towers")."""
    if low.endswith("ies"):
        return low[:-3] + "y"
    if low.endswith("xes") or low == "halves":
        return {"halves": "half"}.get(low, low[:-2])
    return low[:-1] if low.endswith("s") else low


def is_part_noun(low: str) -> bool:
    """A noun naming one of a whole's parts, singular or plural."""
    w = singular(low)
    return w in PIECES or w in TOWERS or w in ANNEXES or low in ANNEXES


def capitalised_side_part(low: list[str], cap: list[bool]) -> set[int]:
    """The tokens of a side and a part noun said with capitals before "of" at a phrase's start
    ("the North East Tower of Holm Chapel", "East Wing of Marlow House"): the side and the part
    of the whole after "of", as written in lower case (`part_picks` reads them so), not a name
    that runs on into the whole's. A capitalised side part with no "of" ("the East Wing") may
    be the map's own name and is left."""
    out: set[int] = set()
    for k in range(len(low)):
        if k and low[k - 1] not in V.DETERMINERS:
            continue
        said = side_at(low, k)
        if said is None:
            continue
        j = k + said[1]
        if j + 1 < len(low) and is_part_noun(low[j]) and low[j + 1] == "of" and \
                any(cap[k:j + 1]):
            out.update(range(k, j + 1))
    return out
