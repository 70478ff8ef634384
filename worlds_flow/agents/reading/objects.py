"""The object of a relation phrase: what "at the end of X", "in the 3rd row from the west of the
parking lot", "behind the Canterbury Road warehouses", "south of the church St Olaf" or "along its
east edge" are to, the relation a part word implies ("the back of X": behind it), B of "between A
and B" and of "from A to B", coordination ("X and Y") and route directions. Apart from `clauses`
because these read inside one relation phrase, where `clauses` reads whose clause it is; they
lean on it only for which mentions are the target and what "it" names."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.access import is_entrance_noun
from worlds_flow.agents.reading.clauses import ClauseReader
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.relations import RelOcc, bare_side_at
from worlds_flow.agents.reading.sentence import SentenceParse, mention_at
from worlds_flow.agents.reading.streets import is_square_name, is_street_name
from worlds_flow.agents.reading.words import extent_verb, name_head

# A house's own ground ("in the back garden of my house"): on the way to the house, whose side
# the part word before it says (behind it)
_YARDS = {"garden", "gardens", "yard", "yards"}
# Classes whose objects bear a dedication or title after "of" (churches, schools, halls).
_DEDICATED = ("place_of_worship", "school", "building")
_JUNCTION_NOUNS = {"corner", "junction", "intersection", "crossroads"}
# The land of a named place ("in the gardens of X", "the grounds of X", "in the churchyard of
# St X"): a place in them is in X (a churchyard is mapped named after its church, or as its land)
_GROUNDS_OF = {"gardens", "grounds", "churchyard", "churchyards"}
_MEASURE_NOUNS = {"footprint", "size", "area", "height", "length", "width", "shape"}
# The levels of a building ("on the top deck of the car park", "the third floor of X"): a part
_LEVELS = {"deck", "decks", "level", "floor", "storey"}
# The rows of an area ("in the front row of the car park"): the word before says which row, and
# every row lies inside the area
_ROWS = {"row", "rows", "line", "lines", "column", "columns", "aisle", "lane"}
_PART_REL = {"end": "at_end_of", "corner": "at_corner_of", "front": "in_front_of",
             "back": "behind", "rear": "behind", "top": "on_top_of", "roof": "on_top_of",
             "rooftop": "on_top_of",
             "driveway": "next_to", "middle": "inside", "center": "inside", "centre": "inside",
             "intersection": "at_corner_of", "junction": "at_corner_of"}


def dedication(sp: SentenceParse, m: Mention) -> Mention | None:
    """The object's own name said after its definite noun: a dedication or title ("the church
    of Saint Andrew", "the chapel of St Anne", after a noun that proper names end in) or a name
    set right after the noun ("the church St. Jakob am Anger", "the fountain Fortunabrunnen", a
    close apposition). The name (with the noun's class) is the one object meant; None when
    ``m`` bears none. A name whose own words say another class ("the gym of Ashby School"
    keeps both: `ReferenceReader._owner_of`) or a street or square ("the car Elm Street" says
    where the car is) is another object."""
    k = m.end
    if m.kind != "generic" or m.det != "the" or m.part or m.plural or \
            m.cls in (None, "vehicle") or k >= len(sp.toks):
        return None
    of = sp.toks[k].low == "of"
    if of and (m.cls not in _DEDICATED or name_head(m.head) is None):
        return None
    at = k + 1 if of else k
    y = mention_at(sp, at)
    if y is None or y.kind != "name" or y.start != at or y.cls not in (None, m.cls):
        return None
    words = [x.low for x in sp.toks[y.start:y.end]]
    return None if is_street_name(words) or is_square_name(words) else y


def _side_phrase_end(sp: SentenceParse, k: int) -> int:
    """The end of "on one side" / "on the one side" / "to one side" at token k (k if none):
    the side A lies on, no relation of its own."""
    low = [t.low for t in sp.toks[k:k + 4]]
    for n, words in ((3, ["on", "one", "side"]), (4, ["on", "the", "one", "side"]),
                     (3, ["to", "one", "side"])):
        if low[:n] == words:
            return k + n
    return k


def _past_a_part(sp: SentenceParse, k: int) -> int:
    """Past "the back of" / "the far end of" at token k (k if none): B of "between A and the
    back of B" is B, whichever side of it (as "between the back of A and B" is A)."""
    low = [t.low for t in sp.toks[k:k + 4]]
    if low[:1] != ["the"] or mention_at(sp, k) is not None:
        return k
    n = 2 if low[1:2] in (["far"], ["near"], ["very"]) else 1
    return k + n + 2 if low[n:n + 2] and low[n] in V.PART_NOUNS and low[n + 1:n + 2] == ["of"] \
        else k


class ObjectReader(ClauseReader):
    """What each relation phrase of a clause is to, over the clause reading."""

    def _object_of(self, sp: SentenceParse, r: RelOcc) -> Mention | None:
        """The object mention of a relation phrase, through part / row chains ("at the end of
        X", "in the 3rd row from the west of the parking lot", "the parking lot of X")."""
        k = r.end
        m = mention_at(sp, k)
        toks = sp.toks
        if m is not None and m.kind == "generic" and m.head in _JUNCTION_NOUNS and \
                m.end < len(toks) and toks[m.end].low in ("where", "with", "of"):
            # "at the junction where A crosses B", "closest to the junction with A": A
            return mention_at(sp, m.end + 1) or m
        land = self._grounds_of(sp, m) if m is not None else None
        if land is not None:
            return land
        if m is not None and m.kind == "generic" and m.det == "the" and not m.mods and \
                not m.plural:
            # "look for Tanners' Hall; ... just south of the hall": that hall, though "hall"
            # is an object noun of its own
            named = self._name_by_its_head(sp, k)
            if named is not None:
                return named
        if m is not None:
            y = self._dedicated(sp, self._appositive_name(sp, self._past_street(sp, m)))
            return self._of_name_said_before(sp, y) if y is m else y
        named = self._name_by_its_head(sp, k)
        if named is not None:
            return named
        j = k
        while j < len(toks) and j - k < 9 and not toks[j].punct:
            w = toks[j].low
            if w in ("of", "for") and j > k:
                if [t.low for t in toks[k:j]] in (["that"], ["those"]) and r.start > 0 and \
                        toks[r.start - 1].low in _MEASURE_NOUNS:
                    # "a footprint close to that of a pitch": a comparison of sizes ("that" is
                    # the footprint); the pitch is no place the target is near.
                    return None
                y = mention_at(sp, j + 1)
                return y if y is None else self._past_street(sp, y)
            if w == "where" and any(t.low in _JUNCTION_NOUNS for t in toks[k:j]):
                return mention_at(sp, j + 1)  # "on the corner where A meets B": A (and B)
            if j > k and all(t.low in ("both", "either", "the", "a", "an", "much")
                             or t.low in V.COMPARATIVE_WORDS for t in toks[k:j]):
                m = mention_at(sp, j)
                if m is not None:
                    # "adjoining both the Old Mill and ...", "beside the much bigger X Hall"
                    return m
            if (w in V.DETERMINERS or w in V.PART_NOUNS or w in V.UNIT_WORDS or w in _LEVELS
                    or w in V.ORDINAL_WORDS or w in V.SIDE_WORDS or w in V.EXTREME_WORDS
                    or w in V.DIRECTIONS
                    or w in V.FEATURE_NOUNS or w in V.NUMBER_WORDS or w in _YARDS
                    or w in ("intersection", "junction", "point", "crossing", "bank", "banks")
                    or w in ("from", "far", "very", "back", "left", "right", "one", "other",
                             "first", "middle", "both", "much") or w[:1].isdigit()
                    or w in V.COMPARATIVE_WORDS or is_entrance_noun(w)):
                j += 1
                continue
            return None
        return None

    def _name_by_its_head(self, sp: SentenceParse, k: int) -> Mention | None:
        """"look for Plaisterers' Hall; the target is the garden just south of the hall": a
        definite "the <word>" that is no object noun, where a name said before ends in that
        word, is that name (the last one so named)."""
        toks = sp.toks
        if k + 1 >= len(toks) or toks[k].low not in ("the", "that") or toks[k + 1].punct or (
                k + 2 < len(toks) and not toks[k + 2].punct):
            return None
        head = toks[k + 1].low
        named: list[Mention] = []
        for q in self.sp:  # said before: the sentences up to this one, and this one up to k
            named += [x for x in q.mentions if x.kind == "name" and x.head == head
                      and len(x.phrase.split()) > 1 and (q is not sp or x.end <= k)]
            if q is sp:
                break
        return named[-1] if named else None

    def _of_name_said_before(self, sp: SentenceParse, m: Mention) -> Mention:
        """"there's the big statue of Aleksis Kivi ... the tree closest to the statue": a
        definite noun repeating one said before with a name after "of" (a statue or memorial of
        someone, the church of a saint) is that named object, not any object of its class."""
        if m.kind != "generic" or m.det != "the" or m.plural or m.part or m.vehicle or \
                m.cls not in ("poi", *_DEDICATED):
            return m
        named = None
        for q in self.sp:
            for x in q.mentions:
                if q is sp and x.end > m.start:
                    break
                if x.kind == "generic" and x is not m and x.head == m.head and \
                        x.end + 1 < len(q.toks) and q.toks[x.end].low == "of":
                    y = mention_at(q, x.end + 1)
                    named = y if y is not None and y.kind == "name" else named
            if q is sp:
                break
        return m if named is None else named

    @staticmethod
    def street_before(sp: SentenceParse, m: Mention) -> Mention | None:
        """The street whose name stands before a generic noun as its modifier ("the Canterbury
        Road warehouses", "the High Street shops"): the objects are on that street."""
        if m.kind != "generic" or m.vehicle or m.cls in ("parking", "road") or \
                sp.toks[m.start].low in V.DETERMINERS:
            return None  # ("on Pellow Lane the bungalow ... is": a noun with its own article)
        return next((x for x in sp.mentions if x.end == m.start and x.kind == "name"
                     and x.cls == "road"), None)

    def _past_street(self, sp: SentenceParse, m: Mention) -> Mention:
        """The object of "behind the Canterbury Road warehouses" is the warehouses."""
        if m.kind != "name" or m.cls != "road":
            return m
        nxt = next((x for x in sp.mentions if x.start == m.end), None)
        return nxt if nxt is not None and self.street_before(sp, nxt) is m else m

    @staticmethod
    def _appositive_name(sp: SentenceParse, m: Mention) -> Mention:
        """The name of "south of the church St Olaf", "by the square Torget": a name set right
        after a definite class noun names that very object, so the name (with the noun's class)
        is the relation's object; the bare noun is no reference back to the target, however
        alike their classes ("the small plaza north of the square Torget")."""
        if m.kind != "generic" or m.det != "the" or m.part or m.plural or m.vehicle:
            return m
        y = mention_at(sp, m.end)
        if y is None or y.kind != "name" or y.start != m.end or y.cls not in (None, m.cls):
            return m
        if y.cls is None:
            y.cls, y.subtype = m.cls, m.subtype
        return y

    def _grounds_of(self, sp: SentenceParse, m: Mention) -> Mention | None:
        """"in the gardens of St Paul's Churchyard", and "inside that garden" after it: the
        land of the named place, so what lies in them lies in it (the name stands for them)."""
        if m.kind != "generic":
            return None
        if m.det == "the" and m.head in _GROUNDS_OF:
            k = m.end
            if k + 1 < len(sp.toks) and sp.toks[k].low == "of":
                y = mention_at(sp, k + 1)
                return y if y is not None and y.kind == "name" else None
            return None
        if m.det not in ("that", "this"):
            return None
        for q in self.sp:
            for x in q.mentions:
                if q is sp and x.end > m.start:
                    break
                if x.kind == "generic" and x.det == "the" and x.head in _GROUNDS_OF and \
                        x.head.rstrip("s") == m.head.rstrip("s"):
                    return self._grounds_of(q, x)
        return None

    @staticmethod
    def _dedicated(sp: SentenceParse, m: Mention) -> Mention:
        """The name of "the church of Saint Andrew" stands for the church (`dedication`)."""
        y = dedication(sp, m)
        if y is None:
            return m
        if y.cls is None:
            y.cls, y.subtype = m.cls, m.subtype
        return y

    @staticmethod
    def possessive_part_end(sp: SentenceParse, r: RelOcc) -> int | None:
        """Where the part words of "along its east edge" / "on their north side" end, when the
        relation's object is a part of "its" / "their" with no "of" after it."""
        toks = sp.toks
        k = r.end
        if k >= len(toks) or toks[k].low not in ("its", "their"):
            return None
        j = k + 1
        while j < len(toks) and (toks[j].low in V.PART_NOUNS or toks[j].low in V.DIRECTIONS
                                 or toks[j].low in ("far", "near", "other")):
            j += 1
        if j == k + 1 or j < len(toks) and not toks[j].punct:
            return None
        return j

    def _possessed_part(self, sp: SentenceParse, r: RelOcc) -> tuple[Mention, int] | None:
        """"the tree line along its east edge": a relation to a part of "its" with no "of" is
        to the object "its" names (the one introduced before the target), and where the part
        words end."""
        j = self.possessive_part_end(sp, r)
        if j is None:
            return None
        ante = self._antecedent(sp)
        return None if ante is None or self.target_ref(ante) else (ante, j)

    def _part_relation(self, sp: SentenceParse, r: RelOcc, obj: Mention,
                       end: int | None = None) -> str:
        words = [t.low for t in sp.toks[r.end:obj.start if end is None else end]]
        rel = r.relation
        if rel == "between":
            return rel  # "between the back of A and B": between A and B, whichever side
        if rel == "across_from" and r.words in ("out of", "from"):
            return rel  # "From the front doors of X look across the square": across from X
        # "in the north corner of the park": a corner of one area, inside it (a corner of two
        # streets, "in the corner of A and B", is their junction)
        area_corner = rel == "inside" and obj.cls != "road" and [
            t.low for t in sp.toks[obj.end:obj.end + 1]] != ["and"]
        for i, w in enumerate(words):
            if w in _PART_REL and not (w == "corner" and area_corner) and \
                    words[i + 1:i + 2] not in ([x] for x in _ROWS):
                rel = _PART_REL[w]
        if "side" in words and not (rel == "attached_to" and r.end < obj.start and
                                    sp.toks[r.end].low == "the"):
            for w in words:
                if w in ("left", "right"):
                    rel = f"{w}_of"
                if w in V.DIRECTIONS:
                    rel = f"{w}_of"
        if "back" in words and "side" in words:
            rel = "behind"
        if ("edge" in words or "border" in words) and self.s.target is not None and \
                not self.s.target.vehicle and rel in ("on", "at", "near", "along", "inside"):
            rel = "next_to"  # "a building on the edge of the square" borders it
        if rel == "on_top_of" and r.relation != "on_top_of" and "top" in words and (
                obj.cls == "road" or obj.head in ("hill", "rise", "brow") or
                obj.kind == "name" and obj.cls is None):
            rel = "at_end_of"  # "at the top of Oak Street / Castle Hill / Northgate": its end
        return rel

    def _second(self, sp: SentenceParse, m: Mention) -> Mention | None:
        """B of "between A and B" / "the corner of A and B" (A may carry "with ..." words)."""
        toks = sp.toks
        side = _side_phrase_end(sp, m.end)  # "between A on one side and B on the other"
        for j in range(side, min(len(toks), side + 12)):
            if toks[j].low == "and" or toks[j].low in V.JUNCTION_VERBS and j == m.end:
                b = mention_at(sp, _past_a_part(sp, j + 1))
                return b if b is not None and b.kind != "pronoun" else None
            if toks[j].low in (";", ".", "that", "which") or any(
                    r.start == j and r.relation not in ("with",) for r in sp.relations):
                return None
            if toks[j].low == "," and not (j + 1 < len(toks) and toks[j + 1].low == "and"):
                return None
        return None

    def _span_end(self, sp: SentenceParse, r: RelOcc, obj: Mention) -> Mention | None:
        """B of "(a path that runs / goes) from A to B": a way stated from A to B lies between
        them. Only after a verb of going or extent, and never when B is the target ("fly from
        the church to the red car" is a route to it)."""
        toks = sp.toks
        if r.words != "from" or obj.end + 1 >= len(toks) or toks[obj.end].low != "to" or \
                not any(extent_verb(t.low) for t in toks[max(0, r.start - 6):r.start]):
            return None
        b = mention_at(sp, obj.end + 1)
        if b is None or b.kind == "pronoun" or b.vehicle or self.target_ref(b):
            return None
        return b

    def _coordinated(self, sp: SentenceParse, m: Mention) -> list[Mention]:
        """Mentions joined to m by "and" (past a bare side phrase: "X on one side and Y")."""
        out: list[Mention] = []
        k = m.end
        while k < len(sp.toks):
            side = bare_side_at(sp.toks, k)
            if side is not None:
                k = side[0]
                continue
            if sp.toks[k].low == "," and self._listed(sp, k, m):
                out.append(b := mention_at(sp, k + 1))  # "Elm St, Oak St and 3rd Avenue"
                k = b.end
                continue
            if sp.toks[k].low != "and":
                break
            b = mention_at(sp, k + 1)
            if b is None or b.kind == "pronoun" or (b.end < len(sp.toks)
                                                    and sp.toks[b.end].low in ("is", "are")):
                break
            out.append(b)
            k = b.end
        return out

    @staticmethod
    def _listed(sp: SentenceParse, k: int, m: Mention) -> bool:
        """The comma at k joins a list that ends in "and X": names of m's class ("bounded by
        Elm St, Oak St and 3rd Avenue") or things each with an article ("a pond, a cafe and a
        playground"); a comma before a new clause does not."""
        while k < len(sp.toks) and sp.toks[k].low in (",", "and"):
            b = mention_at(sp, k + 1)
            names = b is not None and b.kind == "name" and m.named and b.cls == m.cls
            # "there is a pond, a cafe and a playground": objects each with an article
            things = b is not None and b.kind == "generic" and not m.named and b.det is not None \
                and m.det is not None and not b.vehicle
            if not (names or things):
                return False
            if sp.toks[k].low == "and":
                return True
            k = b.end
        return False

    def _copula_name(self, sp: SentenceParse, after: Mention) -> Mention | None:
        """"The road in front of the building is Regent Street": the subject's name."""
        toks = sp.toks
        for j in range(after.end, len(toks) - 1):
            if toks[j].low in ("is", "are"):
                m = mention_at(sp, j + 1)
                return m if m is not None and m.kind == "name" else None
        return None
