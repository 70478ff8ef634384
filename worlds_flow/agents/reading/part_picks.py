"""One of a whole's parts picked against the others (issue 11): "the northern of the two towers
of X", "the left one of the two wings of X", "the taller of the two towers of X", "the eastern of
X's two towers". The part is sought, inside X; the pick word ranks X's parts against each other
(the northern one of two towers flanking a west front need not lie north of the whole's middle).
Apart from `wholes` because it reads the pick, the group and the whole in one phrase."""

from __future__ import annotations

from dataclasses import dataclass

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.name_heads import NAME_HEADS
from worlds_flow.agents.reading.part_nouns import (
    ANNEXES,
    PIECES,
    TOWERS,
    is_part_noun,
    side_at,
    singular,
)
from worlds_flow.agents.reading.sentence import SentenceParse, mention_at
from worlds_flow.agents.reading.side_picks import picks_a_side
from worlds_flow.agents.reading.words import object_word

_BARE = {"north": "north", "south": "south", "east": "east", "west": "west", "left": "left",
         "right": "right"}


def part_of(noun: str, at: int, whole: Mention) -> tuple[Mention, str] | None:
    """The part ``noun`` (at token ``at``) names of ``whole``, and where it lies to the whole:
    a piece is one of the whole's kind, inside it; a tower (a steeple, a spire) is the tower,
    inside it; an annex is a building, attached to it."""
    w = noun if noun in ANNEXES else singular(noun)
    if w in PIECES:
        return Mention(whole.start, whole.end, "generic", whole.phrase, whole.cls,
                       whole.subtype, "the", [], whole.head), "inside"
    head = TOWERS.get(w) or ("building" if w in ANNEXES else None)
    word = object_word(head) if head is not None else None
    if word is None:
        return None
    return Mention(at, at + 1, "generic", head, word[0], word[1], "the", [], head), \
        "attached_to" if w in ANNEXES else "inside"


@dataclass
class PartPick:
    """The part sought (`part`), the whole it is one of the parts of (`whole`) and how it lies
    to it (`relation`: inside, or attached_to for an annex), and the side the
    pick word names (None for a measure: "the taller of the two"); `at` is the pick word's
    token."""

    part: Mention
    whole: Mention
    relation: str
    side: str | None
    at: int


def _pick_word(low: str) -> tuple[bool, str | None]:
    """(whether ``low`` picks one of a group, the side it names)."""
    if picks_a_side(low):
        return True, V.SIDE_ADJECTIVES.get(low) or _BARE.get(low)
    return low in V.SUPERLATIVE_WORDS or low in V.COMPARATIVE_WORDS, None


def _possessed(m: Mention) -> Mention | None:
    """"Holm Chapel's": the name without its possessive, with the class its head word says."""
    if not m.named or not m.phrase.endswith("'s"):
        return None
    phrase = m.phrase[:-2]
    head = phrase.split()[-1].lower()
    cls, subtype = m.cls, m.subtype
    if cls is None and head in NAME_HEADS:
        cls, subtype = NAME_HEADS[head]
    return Mention(m.start, m.end, "name", phrase, cls, subtype, None, [], head)


def _group(toks: list, j: int) -> tuple[str, int] | None:
    """The parts' noun at ``j``, past a count ("two towers"): (the noun, its token)."""
    if j < len(toks) and (toks[j].low.isdigit() or toks[j].low in V.NUMBER_WORDS):
        j += 1
    if j < len(toks) and is_part_noun(toks[j].low) and toks[j].low.endswith("s"):
        return toks[j].low, j
    return None


def part_pick(sp: SentenceParse) -> PartPick | None:
    """The pick of one of a whole's parts that opens ``sp`` ("the northern [one] of the two
    towers of X", "the eastern of X's two towers"), or None."""
    toks = sp.toks
    k = 0
    while k < len(toks) and toks[k].low in V.DETERMINERS:
        k += 1
    if k == 0 or k >= len(toks):
        return None
    low = [t.low for t in toks]
    compass = side_at(low, k)
    picks, side = (True, compass[0]) if compass is not None else _pick_word(low[k])
    if not picks:
        return None
    j = k + (compass[1] if compass is not None else 1)
    j += low[j] in ("one", "ones") if j < len(low) else 0
    if j >= len(toks) or toks[j].low != "of":
        return None
    j += 1
    whole: Mention | None = None
    if j < len(toks) and toks[j].low == "the":
        j += 1
    group = _group(toks, j)
    if group is not None:  # "... of the two towers of X"
        noun, at = group
        after = at + 1
        if after + 1 < len(toks) and toks[after].low == "of":
            whole = mention_at(sp, after + 1)
    else:  # "... of X's two towers"
        owner = mention_at(sp, j)
        owned = _possessed(owner) if owner is not None else None
        group = _group(toks, owner.end) if owner is not None else None
        if owned is None or group is None:
            return None
        whole, (noun, at) = owned, group
    if whole is None or whole.kind == "pronoun" or whole.cls is None or whole.vehicle:
        return None
    got = part_of(noun, at, whole)
    if got is None:
        return None
    return PartPick(got[0], whole, got[1], side, k)
