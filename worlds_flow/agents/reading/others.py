"""Sentences about something other than the target (`_sentence_subject` kinds "other" and
"fronted"): what a later sentence says of an anchor, the target's entrance ("The main gate is on
Bristol Road"), "Colmore Row runs along its north side", "To the north of the pitch there is a
playground": each places the target through the thing it is about."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.access import (
    comes_in_from,
    entrance_verb,
    joined_entrance_verb,
)
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.sentence import (
    Found,
    SentenceParse,
    mention_at,
    mention_before,
    norm_relation,
)
from worlds_flow.agents.reading.set_against import SetAgainstReader
from worlds_flow.agents.reading.storeys import storey_at


class OtherSentenceReader(SetAgainstReader):
    """Reads the anchors of a sentence whose subject is not the target."""

    def _entrance_on(self, sp: SentenceParse, verb: int | None) -> set[int]:
        """The place the target's way in (whose verb is at token verb) is on or faces places
        the target; the starts of the mentions it took."""
        r = next((r for r in sp.relations if r.start in (verb, (verb or 0) + 1)), None) \
            if verb is not None else None
        obj = self._object_of(sp, r) if r is not None else None
        if r is None or obj is None or self.target_ref(obj):
            return set()
        self._add(Found(obj, norm_relation(r.relation, obj, self.s.target)))
        return {obj.start}

    def _anchors_of_other(self, sp: SentenceParse, kind: str, subj: Mention | None,
                          used: set[int]) -> bool:
        """The anchors of a sentence of kind "other" / "fronted" (subject ``subj``); whether
        the sentence was one (its anchors are then read)."""
        if kind == "other" and subj is not None and subj.vehicle:
            self.s.context.append(" ".join(t.text for t in sp.toks)[:80])
            self._joined_copula_place(sp)  # "Few cars are parked and the road beside it is X"
            return True
        if kind == "fronted":
            r = sp.relations[0]
            obj = self._object_of(sp, r)
            rest = [t.low for t in sp.toks]
            k = next((j for j in range(r.end, len(rest)) if rest[j] in ("is", "are")), None)
            if obj is not None and self.target_ref(obj) and k is not None:
                x = mention_at(sp, k + 1)
                if x is not None and not self.target_ref(x):
                    rel = self._converse(r, self._part_relation(sp, r, obj))
                    # "To the north of the pitch there is a playground and a car park": each
                    for y in (x, *self._coordinated(sp, x)):
                        self._add(Found(y, norm_relation(rel, y, self.s.target)))
            return True
        if kind == "other" and self._said_of_an_anchor(subj):
            # "- where: gravel lot beside the mill - lot is off Quarry Road": what a later
            # sentence says of an anchor places the target too (near what holds it)
            for r in sp.relations:
                obj = self._object_of(sp, r)
                if obj is not None and obj is not subj and not self.target_ref(obj):
                    self._add(Found(obj, norm_relation(self._part_relation(sp, r, obj), obj,
                                                       self.s.target)))
            return True
        if kind == "other" and subj is None and entrance_verb(sp.toks) is not None:
            # "The main gate is on Bristol Road": the target's way in is on its edge
            self._entrance_on(sp, entrance_verb(sp.toks))
            return True
        if kind == "other":  # "The car park is at the back and the entrance faces X"
            used.update(self._entrance_on(sp, joined_entrance_verb(sp.toks)))
        if kind == "other":
            targets = {m.start for m in sp.mentions if self.target_ref(m)}
            own_its = False
            for r in sp.relations:
                obj = self._object_of(sp, r)
                said = mention_before(sp, r.start) if obj is None else None
                if said is not None and said.kind == "name" and (
                        said is subj or sp.toks[0].low == "there's") and \
                        storey_at([t.low for t in sp.toks], r.end):
                    # "There is a Subway on the ground floor": a floor with no owner is the
                    # target's, so the named place is in it
                    self._add(Found(said, "contains"))
                    break
                if obj is not None and r.words in ("from", "off", "off of") and \
                        not self.target_ref(obj) and comes_in_from(sp.toks, r.start,
                                                                   targets.__contains__):
                    # "you drive into it from Vicarage Road": the road one comes in from
                    self._add(Found(obj, norm_relation(r.relation, obj, self.s.target)))
                    continue
                end = self.possessive_part_end(sp, r) if obj is None else None
                if end is not None and subj is not None and subj.kind != "pronoun" and \
                        not subj.vehicle and not any(subj.end <= m.start < r.start and not
                                                     self._of_the_target(sp, subj, m)
                                                     for m in sp.mentions):
                    # "Colmore Row runs along its north side": "its" is the target's (nothing
                    # is its own side's), so the target lies south of the subject
                    rel = self._part_relation(sp, r, subj, end)
                    self._add(Found(subj, norm_relation(V.INVERSE.get(rel, rel), subj,
                                                        self.s.target)))
                    own_its = True  # (nor does the side refine the subject's relation)
                    break
                if obj is not None and self.target_ref(obj) and subj is not None and \
                        self._rim_or_covered(r, subj):
                    self.s.context.append(subj.phrase)  # "the market stalls are around it"
                    break
                if obj is not None and self.target_ref(obj) and subj is not None:
                    named = self._copula_name(sp, obj)
                    rel = self._fronted_street(
                        self._converse(r, self._part_relation(sp, r, obj)), named)
                    self._add(Found(named or subj, norm_relation(rel, named or subj,
                                                                  self.s.target)))
                    break
                named = self._copula_name(sp, obj) if obj is not None and subj is not None \
                    and subj.kind == "generic" and self._coref(obj) is not None else None
                if named is not None and not named.vehicle:
                    # "... behind the building named Halsworth House. The road in front of the
                    # building is Tregony Street": a place named beside an anchor; read flat
                    # (an anchor's anchor), the target is near it
                    self._add(Found(named, "near"))
                    break
            self._bare_sides(sp, set(), own_its=own_its)
            return True
        return False
