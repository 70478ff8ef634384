"""What restates the target rather than placing it: "... toward the parkade; it is the parking
structure just north of X" (`sentence.restated_by_it`: the object "it" names), and a target
named first and then again in apposition by another of its names and its kind ("Karls-Platz,
the old Stachus square -- ...", "X Green, the former Y park, next to ..."): the apposed name is
the same place, said in another tongue or by its old name, no anchor the target stands near."""

from __future__ import annotations

from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.sentence import SentenceParse, restated_by_it
from worlds_flow.agents.reading.words import object_word

_MOST_BETWEEN = 3  # ", the old", ", the former": the comma, the article and a describing word


def restating(sents: list[SentenceParse], si: int, t: Mention,
              name: Mention | None) -> Mention | None:
    """The mention in the target's sentence that is the target said again: the object "it is
    the <noun>" restates, or the name apposed to ``name`` (the target's name)."""
    said = restated_by_it(sents, si, t)
    if said is not None or name is None or not 0 <= si < len(sents):
        return said
    return _apposed_name(sents[si], name)


def _apposed_name(sp: SentenceParse, name: Mention) -> Mention | None:
    """The named mention right after ``name`` (a name opening its sentence) as ", the [describing
    words] NAME2 <kind>", of the name's class (or of a class the name leaves open), with no
    relation between: None otherwise."""
    if not name.named or name.start > 1 or not any(m is name for m in sp.mentions):
        return None
    after = [m for m in sp.mentions if m.start >= name.end]
    m = min(after, key=lambda x: x.start) if after else None
    if m is None or not m.named or m.cls is None or name.cls not in (None, m.cls) or \
            m.start - name.end > _MOST_BETWEEN:
        return None
    between = [tok.low for tok in sp.toks[name.end:m.start]]
    if between[:2] != [",", "the"] or not all(w.isalpha() and object_word(w) is None
                                                  for w in between[2:]):
        return None
    if any(name.end <= r.start < m.end for r in sp.relations):
        return None
    return m
