"""Targets that are a part, the pieces or the contents of a named object ("the centre part of The
Bridge of Sighs", "X is two pieces on the map; I want the smaller piece", "John Park has several
ball fields. Find the biggest of them."): the name says where the sought object is, not what it
is called or which object it is. Apart from `sought` because these read the named whole and place
the target inside it, where `sought` picks the first object past a locating opener."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.discourse import HOLDING_VERBS
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.held_members import (
    HOLDERS,
    fragment_pick,
    group_picked,
    held_list,
    meant_not_the_other,
    past_a_quantity,
    picked_from,
    picked_member,
    said_of_the_held,
    with_after_its_predicate,
)
from worlds_flow.agents.reading.objects import ObjectReader
from worlds_flow.agents.reading.ordinals import OrdOcc
from worlds_flow.agents.reading.owners import LIKENESSES
from worlds_flow.agents.reading.part_nouns import ANNEXES, is_part_noun, side_at
from worlds_flow.agents.reading.part_picks import part_of, part_pick
from worlds_flow.agents.reading.sentence import Found, SentenceParse, mention_at, norm_relation
from worlds_flow.agents.reading.words import is_modifier_word, route_verb

# What a named object mapped in several objects is made of ("X is two pieces on the map")
_PIECES = {"pieces", "parts", "sections", "halves", "bits", "polygons", "areas", "shapes"}


def _points_there(verb: str, word: str) -> bool:
    """"go there", "take me there": a going to the place last said, not "there is" (which
    says what else is there)."""
    return word == "there" and (route_verb(verb) or verb == "me")


# Adverbs of closeness between a held object and its relation ("a lawn right beside it")
_CLOSE_ADVERBS = frozenset({"right", "just", "directly", "immediately"})


# Words that open a locative inversion ("Inside X are three pitches", "On X is a pond")
_INVERTED_OPENERS = ("in", "inside", "within", "on")
# Words after a named place that say what it has ("X, the one with a pond in it", "X, which
# has the fountain in it"): the thing placed against "it" then is the place's, not the sought
_HAVING = frozenset({"with", "having", "got", *HOLDING_VERBS})


class NamedWholeReader(ObjectReader):
    """Reads a target sought as a part, a piece or one of the contents of a named object."""

    def _side_part_of(self, sp: SentenceParse, si: int) -> bool:
        """"the northern tower of St Aldric's", "the east wing of the hospital on Elm Road": a
        part of X on one side of it is sought, not X (whose name or noun the part noun left
        unread took as the target's). The part lies inside X and the side is the side within
        X, as "the northern of the two towers of X" says it: the part farthest that way of X's
        parts (an ordinal from that side), not one north of X's middle (the Theatinerkirche's
        two towers both stand at its east end). An annex, joined onto X, lies on that side of
        X. The target is the structure the noun names, or, for a piece (a wing, a part), one of
        X's own kind."""
        if self._picked_part_of(sp, si):
            return True
        toks = sp.toks
        k = 0
        while k < len(toks) and toks[k].low in V.DETERMINERS:
            k += 1
        said = side_at([t.low for t in toks], k)
        if said is None:
            return False
        side, j = said[0], k + said[1]  # the part noun's token
        if j + 2 >= len(toks) or toks[j + 1].low != "of":
            return False
        noun = toks[j].low
        whole = mention_at(sp, j + 2)
        if not is_part_noun(noun) or \
                whole is None or whole.kind == "pronoun" or whole.cls is None or whole.vehicle:
            return False
        got = part_of(noun, j, whole)
        if got is None:
            return False
        part, relation = got
        own = next((m for m in sp.mentions if m.start <= j < m.end), None)
        if part.start == whole.start:  # a piece: one of the whole's kind, on that side
            part.mods = [toks[k].low if said[1] == 1 else side]
        elif own is not None and own.kind == "generic" and own.cls == part.cls and \
                noun not in ANNEXES:
            part = own  # "the northern tower": the tower the words name (an annex, "the east
            # extension of X", is any building joined on: the map tags no kind of it)
        self.s.target, self.s.target_sent = part, si
        self.s.anchors.append(Found(whole, relation))
        if relation == "inside":  # the side within X: the part farthest that way of X's parts
            self.s.ordinals.append((OrdOcc(1, None, side, k, j), None))
        else:  # a part joined onto X lies outside it, on that side of it
            self.s.anchors.append(Found(whole, f"{side}_of", refine=True))
        return True

    def _picked_part_of(self, sp: SentenceParse, si: int) -> bool:
        """"the northern of the two towers of X", "the taller of X's two towers": one of X's
        parts is sought, inside X (`part_picks`); a side word ranks the parts against each
        other, as "the western one" picks one of a group (an ordinal from that side), not by
        where X's middle lies; a measure word is the superlative the clause reads already."""
        pick = part_pick(sp)
        if pick is None:
            return False
        self.s.target, self.s.target_sent = pick.part, si
        self.s.anchors.append(Found(pick.whole, pick.relation))
        if pick.side is not None and not any(o.side == pick.side for o in sp.ordinals):
            self.s.ordinals.append((OrdOcc(1, None, pick.side, pick.at, pick.at + 1), None))
        return True

    def _part_of_named(self, sp: SentenceParse, si: int) -> bool:
        """"The centre part of The Bridge of Sighs", "the lower, 17-storey part of X Tower":
        a part of a named object is sought. It carries the whole's name (a whole mapped in
        pieces names each piece so) and lies inside the whole; the words before the part noun
        are the part's own (its storeys, its size)."""
        toks = sp.toks
        k = next((k for k, t in enumerate(toks[:-1]) if t.low in V.PART_NOUNS
                  and toks[k + 1].low == "of"), None)
        whole = mention_at(sp, k + 2) if k is not None else None
        if whole is None or whole.kind != "name" or whole.cls is None or any(
                m.start < k for m in sp.mentions) or any(
                not (t.punct or t.low in V.DETERMINERS or t.low in V.PART_NOUNS
                     or is_modifier_word(t.low)) for t in toks[:k]):
            return False
        mods = [t.low for t in toks[:k] if not t.punct and t.low not in V.DETERMINERS]
        part = Mention(whole.start, whole.end, "generic", whole.phrase, whole.cls,
                       whole.subtype, "the", mods, whole.head)
        self.s.target, self.s.target_sent, self.s.target_name = part, si, whole
        self.s.anchors.append(Found(whole, "inside"))  # the part is inside the whole
        return True

    def _pieces_of_named(self, sp: SentenceParse, si: int) -> bool:
        """"X is really two pieces on the map, a big basin and a smaller one; I want the smaller
        piece": a named object said to be mapped in pieces is what is sought, one of the objects
        that carry its name (a superlative or the pieces' words pick which)."""
        toks, ms = sp.toks, sp.mentions
        name = ms[0] if ms else None
        if name is None or name.kind != "name" or name.cls is None or name.start > 1:
            return False
        for k in range(name.end, min(name.end + 5, len(toks) - 1)):
            if toks[k].punct or any(m.start == k for m in ms):
                return False
            low, nxt = toks[k].low, toks[k + 1].low
            count = low in V.NUMBER_WORDS or low.isdigit() or low in ("several", "multiple")
            if count and nxt in _PIECES and k > name.end:
                self.s.target, self.s.target_sent, self.s.target_name = Mention(
                    name.start, name.end, "generic", name.phrase, name.cls, name.subtype, "the",
                    [], name.head), si, name
                return True
        return False

    def _contents_of_named(self, sp: SentenceParse, si: int) -> bool:
        """"John Park has several ball fields. Find the biggest of them.": a named place that
        has objects a later clause picks from ("of them", "of these", "the one") is where they are,
        not the target; the plural object is sought, inside the place."""
        toks, ms = sp.toks, sp.mentions
        name = ms[0] if ms else None
        if name is None or name.kind != "name" or name.start > 1 or name.end >= len(toks):
            return False
        verb = self._has_verb(sp, name)
        if verb is None:
            return False
        held = next((m for m in ms[1:] if m.start > verb), None)
        low = [t.low for t in toks]
        gap = past_a_quantity(low, verb + 1) - verb - 1  # "has lots of lawns"
        if held is None or held.kind != "generic" or held.cls is None or \
                held.start > verb + 2 + gap and not (
                    held.plural and said_of_the_held(low, verb + 1 + gap, held)):
            return False
        # "X holds four ponds and three plots. Go to the biggest of the three plots.": of the
        # objects it holds, the pick's count or noun says which group the pick is from
        held = group_picked(held_list(sp, held), [t.low for p in self.sp[si + 1:]
                                                     for t in p.toks])
        # the pick may follow in a later sentence or, after a clause break, in the same one
        # ("X has several lawns inside it; find the biggest of them")
        later = [t.low for t in toks[held.end:]] + [t.low for p in self.sp[si + 1:] for t in p.toks]
        if not held.plural:
            # "Fountain Court has one fountain in it. Go to that fountain.", "Hadden Park has a
            # parking lot by X -- go there": the one object it has, pointed back at, is sought
            # inside it
            if not any(a in ("that", "this") and b == held.head or _points_there(a, b)
                       for a, b in zip(later, later[1:], strict=False)) and \
                    not meant_not_the_other(held, self.sp[si + 1:]):
                return False
            self._name_the_apposed(sp, name, verb)
            self.s.target, self.s.target_sent = held, si
            # ("X has a lawn right beside it. The lawn, not the church.": beside it, not in it)
            self.s.anchors.append(Found(name, self._held_against_it(sp, held, name) or "inside"))
            return True
        # "... the biggest of them", or of the count said before ("has three pitches ... the
        # biggest of the three"); "... Take the one that is nearest to X", "Take the western
        # one", "the smaller one": "the (...) one" picks one of them as well
        if not (picked_from(held, later) or
                fragment_pick([[t.low for t in p.toks[:3]] for p in self.sp[si + 1:]])):
            return False
        # one of them is sought, not all ("has three courts ... the smallest of them")
        one = picked_member(held, later)
        ms[ms.index(held)] = one  # the mention is the target ("lawns inside it": not an anchor)
        self._name_the_apposed(sp, name, verb)
        self.s.target, self.s.target_sent = one, si
        # the objects it has are inside it, unless placed against it ("backing onto it")
        self.s.anchors.append(Found(name, self._held_against_it(sp, held, name) or "inside"))
        return True

    def _held_against_it(self, sp: SentenceParse, held: Mention, name: Mention) -> str | None:
        """"X has four car parks backing onto it": the relation by which the held objects
        lie against the place ("it"), not inside it; None where no such relation follows."""
        at = held.end + (held.end < len(sp.toks) and sp.toks[held.end].low in _CLOSE_ADVERBS)
        r = next((r for r in sp.relations if r.start == at), None)  # ("right beside it")
        it = self._object_of(sp, r) if r is not None and not r.relation.startswith("SUP:") \
            else None
        if r is None or it is None or it.kind != "pronoun" or it.head != "it":
            return None
        return norm_relation(r.relation, name, held)

    def _contents_by_inversion(self, sp: SentenceParse, si: int) -> bool:
        """"Inside the X grounds are three pitches - go to the football one": a held set said
        by locative inversion (in / inside / on a named place, then are / is, then the plural
        objects) and then a pick of one of them reads as "X has three pitches. Go to ...": a
        member is sought, inside the place."""
        toks, ms = sp.toks, sp.mentions
        low = [t.low for t in toks]
        k = 1 + (low[1:2] == ["the"]) if low[:1] and low[0] in _INVERTED_OPENERS else None
        name = ms[0] if ms and k is not None and ms[0].start == k else None
        if name is None or name.kind != "name" or low[name.end:name.end + 1] not in (
                ["are"], ["is"]):
            return False
        verb = name.end
        held = next((m for m in ms[1:] if m.start > verb), None)
        gap = past_a_quantity(low, verb + 1) - verb - 1
        if held is None or held.kind != "generic" or held.cls is None or not held.plural or \
                held.start > verb + 2 + gap:
            return False
        later = low[held.end:] + [t.low for p in self.sp[si + 1:] for t in p.toks]
        if not picked_from(held, later):
            return False
        one = picked_member(held, later)
        ms[ms.index(held)] = one
        self.s.target, self.s.target_sent = one, si
        self.s.anchors.append(Found(name, "inside"))
        return True

    def _thing_on_named(self, sp: SentenceParse, si: int) -> bool:
        """"Senate Square - the Alexander II monument on it.", "X: the old oak in the middle of
        it": a terse label, a named place set off by a dash, colon or comma, then a thing placed
        against "it" (the place): the thing is sought, the place is its anchor by that
        relation. A name right before the thing's noun is the thing's own ("Alexander II")."""
        toks, ms = sp.toks, sp.mentions
        name = ms[0] if ms else None
        if name is None or name.kind != "name" or name.start > 1 or name.end + 3 >= len(toks):
            return False
        k = name.end + 1 if toks[name.end].low in (",", ":") else name.end \
            if self._dashed(sp, name.end) else None
        thing = next((m for m in ms if m.kind == "generic" and k is not None and m.start >= k),
                     None)
        if k is None or thing is None or thing.cls is None or thing.vehicle:
            return False
        between = [m for m in ms if k <= m.start < thing.start]
        if any(m.kind != "name" for m in between) or any(t.punct for t in toks[k:thing.start]):
            return False
        if any(t.low in _HAVING for t in toks[k:thing.start]):
            return False  # "X, the one with the pond in it": what the named place holds
        r = next((r for r in sp.relations if r.start == thing.end), None)
        it = self._object_of(sp, r) if r is not None and not r.relation.startswith("SUP:") \
            else None
        if r is None or it is None or it.kind != "pronoun" or it.head != "it":
            return False
        self.s.target, self.s.target_sent = thing, si
        own = between[-1] if between and between[-1].end == thing.start else None
        if own is not None:  # "the Alexander II monument": the monument's own name
            self.s.target_name = own
        self.s.anchors.append(Found(name, norm_relation(self._part_relation(sp, r, it), name,
                                                        thing)))
        return True

    def _place_before_colon(self, sp: SentenceParse, si: int, cands: list[Mention]) -> bool:
        """"Douglas Park: of its four baseball fields, the one closest to X": a named place
        that heads the sentence before a colon, then an object of another class, is where that
        object is (as "In Douglas Park, ..."), not the target; "X: a 33-storey tower", an
        object of the name's own class, still describes the named one (`target.named_target`).
        A place of any class heads so: the grounds a park or a school holds the object in,
        a street it stands along ("Harlow Street: the red car outside number 12"), any other
        name it is at ("Elm Green: the car by the gate", `norm_relation`). So does a place
        before an object named after it, and a street so before a comma too
        (`_street_before_comma`: "Fabianinkatu, the Helsingin pörssi stock exchange"): that
        name is the target's own."""
        toks, ms = sp.toks, sp.mentions
        name = ms[0] if ms else None
        if name is None or name.kind != "name" or \
                name.start > 1 or name.end + 1 >= len(toks) or not (
                    toks[name.end].low == ":" or _street_before_comma(sp, name)):
            return False
        held = next((m for m in cands if m.start > name.end), None)
        named = next((m for m in ms if m.start > name.end), None)
        if named is not None and named.kind == "name" and named.start == name.end + 2 and (
                held is None or held.start > named.start) and named.cls != name.cls:
            # "Fabianinkatu, the Helsingin pörssi stock exchange -- in X": the object named
            # after the heading is the target, along the street
            # (its class: a noun said of it after the name, "X, the Jardim Y: the garden with
            # ...", else the name's own head)
            self.s.target = held if held is not None and held.cls == named.cls else \
                None if named.cls is None else Mention(
                    named.start, named.end, "generic", named.phrase, named.cls, named.subtype,
                    None, [], named.head)
            self.s.target_sent, self.s.target_name = si, named
            self.s.anchors.append(Found(name, "along" if name.cls == "road" else
                                        norm_relation("at", name, named)))
            return True
        if toks[name.end].low != ":":
            return False  # "Lauderdale Place, the pedestrian square": the square's own name
        if held is None or held.cls is None or held.cls == name.cls or \
                held.start == name.end + 1 and held.det in ("a", "an") or \
                held.head.rstrip("s") == name.head.rstrip("s"):
            return False  # "X Community Garden: a small garden": an apposition describing X
        self.s.target, self.s.target_sent = held, si
        if _names_the_likeness(sp, name, held):
            self.s.target_name = name  # "Merihevonen: the sculpture in the basin by X"
            return True
        # (the object said is inside the grounds, along the street, else at the place)
        rel = "inside" if name.cls in HOLDERS else "along" if name.cls == "road" else \
            norm_relation("at", name, held)
        self.s.anchors.append(Found(name, rel))
        return True

    def _has_verb(self, sp: SentenceParse, name: Mention) -> int | None:
        """The token of the verb by which the named place at the sentence's start holds what
        follows: right after the name, or after the place the name is in ("Fountain Court in
        the Temple has ..."); None where the sentence says no such thing."""
        toks = sp.toks
        said = self._apposed_kind(sp, name)
        if said is not None and said.end + 1 < len(toks) and toks[said.end + 1].low in \
                HOLDING_VERBS:
            return said.end + 1  # "Ruttopuisto, the old church park, has three memorials"
        if toks[name.end].low in HOLDING_VERBS:
            return name.end
        withal = with_after_its_predicate(sp, name)
        if withal is not None:
            return withal  # "X is tiny, with three lawns": "with" holds them, as "has" does
        if toks[name.end].low not in ("in", "inside", "within") or len(sp.mentions) < 2:
            return None
        where = sp.mentions[1]
        if where.start > name.end + 2 or where.end >= len(toks) or \
                toks[where.end].low not in HOLDING_VERBS:
            return None
        return where.end

    @staticmethod
    def _apposed_kind(sp: SentenceParse, name: Mention) -> Mention | None:
        """", the old church park," right after a name: a generic set off by commas on both
        sides, which says what the named object is; None where no such apposition follows."""
        toks = sp.toks
        if name.end + 2 >= len(toks) or toks[name.end].low != ",":
            return None
        m = next((x for x in sp.mentions if x.start == name.end + 1), None)
        if m is None or m.kind != "generic" or m.cls is None or m.vehicle or \
                m.end >= len(toks) or toks[m.end].low != ",":
            return None
        return m

    def _name_the_apposed(self, sp: SentenceParse, name: Mention, verb: int) -> None:
        """"Ruttopuisto, the old church park, has ...": the apposition before the verb is the
        named place again, no object of its own; it says the place's class where the name's
        own words do not."""
        said = self._apposed_kind(sp, name)
        if said is None or said.end + 1 != verb:
            return
        if name.cls is None:
            name.cls, name.subtype = said.cls, said.subtype
        sp.mentions.remove(said)


def _names_the_likeness(sp: SentenceParse, name: Mention, held: Mention) -> bool:
    """A heading name of no class word ("Merihevonen:", "Kultaranta:") before a likeness or a
    tribute (a statue, a bust, a sculpture, a memorial) is that work's own name: the map names
    such works individually, and one holds no other object to be found in it. Said back to
    ("X: the statue in front of it"), the name is a place the work stands at."""
    return name.cls is None and held.head in LIKENESSES and not any(
        t.low in ("it", "its") for t in sp.toks[held.end:])


def _street_before_comma(sp: SentenceParse, name: Mention) -> bool:
    """"Fabianinkatu, the Helsingin pörssi ...": a street's name opening the sentence, then a
    comma and an article before another name, heads it as a colon does. Before an object's
    noun it may be that object's own name ("Lauderdale Place, the pedestrian square",
    "Spielplatz X, the fenced playground"), so only another name makes it a heading."""
    toks = sp.toks
    return name.start == 0 and name.cls == "road" and toks[name.end].low == "," and \
        toks[name.end + 1].low in ("the", "a", "an")
