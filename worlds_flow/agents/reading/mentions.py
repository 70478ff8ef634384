"""Mentions: the noun phrases of a sentence, named or generic, with their head's class.

A *name* is a run of capitalised words (connectors "of", "the", "and" inside it when a capital
follows; an "and" after a complete name such as "... Road and ..." joins two names), possibly with
unknown lower-case words ("Helsingin tuomiokirkko", "West Midlands police custody Suite") and a
generic head after it ("the One Stop building"); or a lower-case name (`lower_names`: "leslie
road", "the jesus college squash courts building", "jardim de joão chagas"). Class words inside
a name ("Temple Place", "Tennis Court Terrace", "One Stop") are part of it: the name's class is
its last head word's.

*Generic* mentions ("the orange roof building") are read by `generics.GenericPhrases`, which the
chunker extends.
"""

from __future__ import annotations

import re

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.borrowed_nouns import BORROWED_NOUNS
from worlds_flow.agents.reading.discourse import OWNERS
from worlds_flow.agents.reading.faiths import (
    denomination_named,
    ordinal_church_name,
)
from worlds_flow.agents.reading.generics import (
    NO_MENTION_BEFORE,
    Mention,
    span_text,
)
from worlds_flow.agents.reading.headings import field_label_end
from worlds_flow.agents.reading.linked_names import head_before_link, linked_place_start
from worlds_flow.agents.reading.lower_names import DESCRIBING_WORDS
from worlds_flow.agents.reading.name_ends import (
    body_word,
    compound_head_end,
    verb_of_going_on,
    verb_of_where,
)
from worlds_flow.agents.reading.name_heads import NAME_HEADS, ROAD_HEADS
from worlds_flow.agents.reading.name_links import (
    CONNECTORS,
    DEDICATION_PLACES,
    NAME_NUMBER,
    ROMANCE_LINKS,
)
from worlds_flow.agents.reading.name_starts import NameStarts
from worlds_flow.agents.reading.named_features import AREA_HEADS, NamedFeatures
from worlds_flow.agents.reading.nouns import (
    CAR_MODELS,
    MODEL_SAID_AFTER,
    NAME_PARTS_AFTER,
    model_type,
    venue_noun,
)
from worlds_flow.agents.reading.sites import site_end
from worlds_flow.agents.reading.streets import (
    compound_head,
    core_end,
    is_bridge_name,
    is_square_name,
    is_street_name,
    leading_head,
    numbered_street_end,
    possessed_lead,
)
from worlds_flow.agents.reading.words import (
    colour_of,
    is_modifier_word,
    known,
    name_head,
    object_word,
    route_verb,
    said_of_a_way,
    verb_or_adverb,
)

# Object nouns that close a titled name all the same ("the Memorial Hall" is a name, as it
# was before "hall" was a noun of its own)
_TITLE_HEADS = {"hall", "halls"}
# Street-type words that are area nouns too ("Gardens", "Square"), and the prepositions that put
# the target within the area: what a name of such a head is there.
_INTO_AREA = {"inside", "within"}
# "Fountain Court", "Garden Court": a capitalised court after a capitalised word, at a sentence's
# start too, names a court among buildings (a yard, a square); "Tennis Court" is a pitch
_COURTS = {"court"}
_DASH = re.compile(r"[-\u2013\u2014]")
_CAP_PART_BREAK = {"side", "edge", "corner", "front", "back", "part", "section", "entrance",
                   "top", "bottom", "middle", "half"}
_PART_DETERMINERS = {"the", "its", "their", "this", "that", "a", "an"}


# Institutions named for whom or what they serve: "School for Girls", "Hospital for Sick
# Children", "Institute for Fiscal Studies": "for" and a capital after one of these heads go on
# with the name.
_SERVING_HEADS = {"school", "college", "academy", "university", "hospital", "institute", "museum",
                  "centre", "center", "home", "society", "foundation", "library"}
# Prepositions that stand inside a shop's or pub's name ("Pets at Home")
_TITLE_PREPOSITIONS = {"at", "in", "on"}


# A road's number ("A38", "M6", "B4127", "I-95") or a motorway junction's ("J6")
_ROAD_NUMBER = re.compile(r"(?:[ABM]\d{1,4}(?:\(M\))?|I-\d{1,3}|J\d{1,2}[a-z]?)")


# The settlement a description is set in, capitalised as its people write it ("the City")
_REGION_WORDS = {"city", "town"}


class Chunker(NameStarts, NamedFeatures):
    """Finds the mentions of one sentence (token list) of the normalised text: its names, and
    the generic phrases of `GenericPhrases`."""

    # -- names ----------------------------------------------------------------------------------
    def _name_at(self, i: int) -> Mention | None:
        toks = self.toks
        if not self._name_start_ok(i):
            return None
        if is_modifier_word(toks[i].low) and i + 1 < len(toks) and not toks[i + 1].cap and \
                not toks[i + 1].punct and name_head(toks[i + 1].low) is None:
            return None  # "An L-shaped housing complex", "Small and square": no name's capital
        if self._descriptor_opening(i):
            return None
        j = i + 1
        while j < len(toks):
            t = toks[j]
            if t.punct or not t.cap and _DASH.search(self.text[toks[j - 1].end:t.start]):
                break  # "St Paul's Cathedral - only about 430 m2": a spaced dash before a
                # lower-case word ends the name ("AETP - Creche e Jardim" is one name)
            if t.low == "parking" and j + 1 < len(toks) and toks[j + 1].low in ("lot", "area"):
                break  # "the Police Custody Suite Parking lot": the name, then its parking
            if t.cap:
                if t.low in _CAP_PART_BREAK and i and toks[i - 1].low in _PART_DETERMINERS:
                    break  # "the Botolph Lane Side", "the building Edge"; a part noun needs
                    # its article, so without one it names the place ("next to Bargain Corner")
                j += 1
                continue
            if t.low == "&" and j + 1 < len(toks) and toks[j + 1].cap:
                j += 1  # "Rose & Crown": one name
                continue
            if t.low == "for" and toks[j - 1].cap and toks[j - 1].low in _SERVING_HEADS and \
                    j + 1 < len(toks) and toks[j + 1].cap and not toks[j + 1].punct:
                j += 1  # "City of London School for Girls": one name
                continue
            if t.low in DEDICATION_PLACES and self._dedication_place(i, j):
                j += 2 if toks[j + 1].low == "the" else 1  # "St Andrew by the Wardrobe"
                continue
            if t.low in _TITLE_PREPOSITIONS and self._titled_phrase(j):
                j += 2  # "Pets at Home": a preposition inside a shop's name
                continue
            if (place := linked_place_start(toks, j)) is not None:
                j = place  # "Hotel an der Oper", "Haus am See": one name
                continue
            if t.low in CONNECTORS and j + 1 < len(toks):
                nxt = toks[j + 1]
                after_head = name_head(toks[j - 1].low) is not None
                if t.low == "and" and (self._paired_name(i, j) or self._trading_pair(i, j)):
                    j += 2  # "the Fox and Hounds", "the Horse and Groom": one name
                    continue
                if t.low == "and" and (after_head or "of" not in [x.low for x in toks[i:j]]) \
                        and not (self._dedication(i) and not after_head):
                    break  # "Birchfield Road and Wellington Road", "Hotel A and St B": two names
                if t.low == "of" and toks[j - 1].low in V.PART_NOUNS:
                    break
                if nxt.cap and not nxt.punct:
                    j += 1
                    continue
                if t.low in ROMANCE_LINKS and NAME_NUMBER.fullmatch(nxt.low) and \
                        j + 2 < len(toks) and (toks[j + 2].cap and not toks[j + 2].punct
                                               or self._dated(j + 2)):
                    j += 2  # "Rue du 4 Septembre", "Jardín del 2 de Mayo": a date in the name
                    continue
                if (t.low == "of" and not known(nxt.low) and j + 2 < len(toks)
                        and not toks[j + 2].punct):
                    j += 1
                    continue
                if (t.low in ("and", "of") and nxt.low == "the" or t.low != "and" and nxt.low in
                        CONNECTORS - {"and"}) and j + 2 < len(toks) and toks[j + 2].cap:
                    j += 2  # "St. Teresa of the Child Jesus", "Our Lady and the English Martyrs"
                    continue  # "Place de la Concorde", "Huis van der Valk"
                break
            if name_head(t.low) is not None and not self.rel_start(j) and \
                    not verb_of_going_on(toks, j):
                # "Holford drive", "One Stop building", "Castle street road"; not a head word
                # that opens a relation ("Klenzestraße close to Nero": "close" is no Close)
                j += 1
                continue
            if not known(t.low) and t.low not in NAME_PARTS_AFTER and not self.rel_start(j) and \
                    not t.low[:1].isdigit() and not verb_or_adverb(t.low) and \
                    not route_verb(t.low) and not said_of_a_way(t.low) and \
                    toks[j - 1].low not in ROAD_HEADS and not is_street_name([toks[j - 1].low]) \
                    and not verb_of_where(toks, i, j):
                j = compound_head_end(toks, j)  # "Helsingin tuomiokirkko", "West Midlands
                # police custody Suite"; "Zell post office" (no "Zell post" and an office)
                continue  # (not "Via Roma counting", "until Elm Road ends", "X head south",
                # "a Klenzestraße address": a name ends at its street word or suffix)
            if self._name_number(j):
                j += 1  # "Bentall 4", "Terminal 2": the number is part of the name
                continue
            break
        # trim trailing connectors
        while j > i + 1 and toks[j - 1].low in CONNECTORS:
            j -= 1
        if j == i + 1 and i and toks[i - 1].low == "the" and toks[i].low in _REGION_WORDS:
            return None  # "the biggest church in the City": the city the map is of, as in
            # lower case, not a place of it ("City Road", "the City of London School" are names)
        words = [t.low for t in toks[i:j]]
        make = next((k for k in range(i, j) if words[k - i] in V.CAR_MAKES), None)
        if make is None and words[-1] in CAR_MODELS and (
                any(colour_of(w) is not None for w in words[:-1]) or i > 0 and (
                    colour_of(toks[i - 1].low) is not None or toks[i - 1].low in OWNERS or
                    i > 1 and toks[i - 1].low in ("a", "an") and
                    toks[i - 2].low in MODEL_SAID_AFTER)):
            make = j - 1  # "a green Mini", "Silver Corsa": a model after a colour is a car
        if make is not None and all(is_modifier_word(w) for w in words[:make - i]) and all(
                toks[k].cap or k == j - 1 > make and body_word(toks, k) for k in range(make, j)):
            # "Grey Honda Civic", "a red Ford": a car named by its make (and model); "a grey
            # Volvo estate": and its body ("estate" is no housing estate's name after a make)
            a = i
            while a > 0 and not toks[a - 1].cap and is_modifier_word(toks[a - 1].low) and \
                    toks[a - 1].low not in V.DETERMINERS:
                a -= 1
            # its article is the mention's, as a generic's is ("..., a green Ford": an
            # apposition restating the car sought)
            det = toks[a - 1].low if a > 0 and toks[a - 1].low in V.DETERMINERS else None
            return Mention(a - (det is not None), j, "generic", span_text(self.text, toks, a, j),
                           "vehicle", model_type(words), det, [t.low for t in toks[a:make]],
                           words[-1])
        sentence_first = i == 0 or toks[i - 1].low in {".", "!", "?", ":", ";"}
        pair = words if len(words) == 2 else (
            [words[0], toks[j].low] if len(words) == 1 and j < len(toks) else [])
        if sentence_first and pair and (tuple(pair) in V.COMPOUNDS or (
                pair[0], pair[1].rstrip("s")) in V.COMPOUNDS):
            return None  # "Tennis courts. ...", "Swimming pool next to ...": a generic compound
        if all(known(w) or w in NAME_HEADS for w in words) and not any(
                toks[k].cap and k > 0 and (not known(toks[k].low) or toks[k].low in
                                           V.TRADE_NOUNS or venue_noun(toks[k].low))
                for k in range(i, j)):
            # only vocabulary words: "Brown buildings", "The Avenue" (a capitalised head alone)
            caps_heads = [toks[k] for k in range(i, j) if toks[k].cap and
                          name_head(toks[k].low)]
            last = toks[j - 1]
            all_caps = all(toks[k].cap for k in range(i, j))
            road = last.low.rstrip("s") in ROAD_HEADS or last.low in ROAD_HEADS
            # "the Golden Lane Pool", "the Green Street Market": a titled place name inside
            # a capitalised run that ends in an object noun is a name of its own
            inner_head = any(name_head(toks[k].low) is not None for k in range(i + 1, j - 1))
            titled = (j - i >= 2 and all_caps and last.cap and name_head(last.low) is not None
                      and (road or colour_of(toks[i].low) is None and toks[i].low not in
                           V.SIZE_WORDS) and not (i == 0 or toks[i - 1].low in {".", "!", "?"})
                      and (object_word(last.low) is None or last.low in _TITLE_HEADS)
                      or j - i >= 2 and all_caps and road
                      or j - i == 2 and all_caps and last.low in _COURTS
                      and (toks[i].low, last.low) not in V.COMPOUNDS
                      or j - i >= 3 and all_caps and inner_head and not sentence_first
                      or self._described_name(i, j))
            # "Church Lane", "Park Road", "Green Street" are names; "Brown Buildings" is not
            titled = titled or ordinal_church_name(toks, i)  # "First Baptist"
            if not (caps_heads and toks[i].low == "the" and i > 0) and not titled:
                return None
        # left extension over unknown lower-case words ("gonville Place Road"; not a verb's
        # participle: "the two lanes joining Coldharbour Road and ..."; nor a relation's word:
        # "right up against X" places the target next to X; nor a describing word: "the bronze
        # Kivi statue" is the statue named Kivi)
        a = i
        while a > 0 and not toks[a - 1].punct and not toks[a - 1].cap and not known(
                toks[a - 1].low) and not self.in_relation(a - 1) and \
                not verb_or_adverb(toks[a - 1].low) and toks[a - 1].low not in DESCRIBING_WORDS:
            a -= 1
        return self._make_name(a, j)

    def _described_name(self, i: int, j: int) -> bool:
        """"Cathedral Square, the little park ...": a capitalised run of object words ending in
        "Square" / "Plaza", set off by an apposition that says what it is, is that place's name
        (many a Square is a park; a generic noun is not described again). "the one", "the two"
        after it name no kind: no apposition."""
        toks = self.toks
        head = object_word(toks[j - 1].low)
        return j - i >= 2 and all(toks[k].cap for k in range(i, j)) and \
            name_head(toks[j - 1].low) is not None and head is not None and \
            head[0] == "plaza" and j + 1 < len(toks) and \
            toks[j].low == "," and toks[j + 1].low in ("the", "a", "an") and any(
                not t.punct and object_word(t.low) is not None for t in toks[j + 2:j + 5])

    def _make_name(self, a: int, b: int) -> Mention:
        toks = self.toks
        cls = sub = None
        full, b = b, core_end(toks, a, b)  # "Peachtree St NE": a street, by "St"
        b = site_end(toks, a, b)  # "the Seminário Maior grounds": the seminary's own land
        tail = tuple(t.low for t in toks[max(a, b - 2):b])
        last = toks[b - 1].low
        if (linked := head_before_link([t.low for t in toks[a:b]])) is not None:
            cls, sub = linked[1]  # "Haus am Park": a building, not the park it is by
        elif len(tail) == 2 and tail in V.COMPOUNDS:
            cls, sub = V.COMPOUNDS[tail]  # "Fenwick Football Ground" is a football ground
        elif name_head(last) is None and (ow := object_word(last)) is not None and \
                ow[0] != "vehicle" and b - a > 1 and last not in V.UNCLASSING_NAME_ENDS:
            cls, sub = ow  # "Mill Lane Pool" is a pool, not the lane inside its name
        if cls is None and is_square_name([t.low for t in toks[a:b]]):
            cls = "plaza"  # "Place du Marché", "Piazza Navona": a square, not a street
        head = toks[b - 1].low if linked is None else linked[0]
        if cls is None and (lead := leading_head([t.low for t in toks[a:b]])) is not None:
            cls, sub = lead  # "Jardim do Campo 24 de Agosto": a garden, its head "jardim"
            head = next(t.low for t in toks[a:b] if t.low != "the")
        if cls is None and (owned := possessed_lead([t.low for t in toks[a:b]])) is not None:
            head, (cls, sub) = owned  # "Santa Clara's capela": a church, its head "capela"
        for k in range(b - 1, a - 1, -1):
            if cls is not None:
                break
            h = name_head(toks[k].low)
            if h is not None and toks[k].low.rstrip(".") in ("st", "ave", "rd") and k < b - 1:
                continue  # "St Mary": Saint, not Street
            if h is not None:
                cls, sub = h
                break
        if cls is None and (comp := compound_head([t.low for t in toks[a:b]])) is not None:
            cls, sub = comp  # "Merkurbrunnen": a fountain; "Justizgebäude X-straße": a building
        if cls is None and is_bridge_name([t.low for t in toks[a:b]]):
            cls, head = "road", "bridge"  # "Pitkäsilta": a bridge, "the bridge" later
        if cls is None and is_street_name([t.low for t in toks[a:b]]):
            cls = "road"
        if cls == "road" and a > 0 and toks[a - 1].low in _INTO_AREA and \
                (ow := object_word(toks[b - 1].low)) is not None and ow[0] in AREA_HEADS:
            cls, sub = ow  # "inside Festival Gardens": no one is inside a street; the garden
        if cls is None and denomination_named([t.low for t in toks[a:b]]):
            cls = "place_of_worship"  # "First Baptist": a church said without "Church"
        if cls is None and b - a == 1 and _ROAD_NUMBER.fullmatch(toks[a].text):
            cls = "road"  # "the A38", "M6", "J6": a numbered road or its junction
        if cls is None:
            for k in range(b - 1, a - 1, -1):
                ow = object_word(toks[k].low)
                if ow is not None and ow[0] != "vehicle" and \
                        toks[k].low not in V.UNCLASSING_NAME_ENDS and \
                        toks[k].low not in BORROWED_NOUNS:  # "Creche e Jardim Infantil": a
                    cls, sub = ow  # borrowed class word says a class only leading the name
                    break
        b = full
        if toks[a].text == "the" and b > a + 1:
            a += 1  # a lower-case article is not part of the name; "The Broadway" keeps it
        phrase = span_text(self.text, toks, a, b)
        return Mention(a, b, "name", phrase, cls, sub, head=head)

    def _street(self, i: int, end: int) -> Mention:
        """A numbered street or route ("5th Ave", "Rt. 30"): a name of class road."""
        m = self._make_name(i, end)
        m.cls, m.subtype = "road", None
        return m

    # -- all -------------------------------------------------------------------------------
    def mentions(self) -> list[Mention]:
        out: list[Mention] = []
        i = 0
        toks = self.toks
        while i < len(toks):
            t = toks[i]
            label = None if t.punct else field_label_end(toks, i)
            if t.punct or label is not None:
                i = label or i + 1  # "Vehicle: white van": a field label, no object of its own
                continue
            street = numbered_street_end(toks, i)
            m = self._street(i, street) if street else self._house_number_at(i) or \
                self._name_at(i) or self._lower_name_at(i)
            if m is None and t.low in ("the", "a", "an") and i + 1 < len(toks):
                m = self._lower_name_at(i + 1)  # "the jesus college squash courts building"
            if m is None and t.low in V.PRONOUNS and not (
                    t.low in ("this", "these", "those") and i + 1 < len(toks)
                    and not toks[i + 1].punct and toks[i + 1].low not in V.COMMON):
                m = Mention(i, i + 1, "pronoun", t.text, head=t.low)
            if m is None and t.low in NO_MENTION_BEFORE:
                k = i + 1
                while k < len(toks) and k - i < 4 and object_word(toks[k].low) is None:
                    k += 1
                i = k + 1  # "an empty lot", "free parking space": a spot, not a map object
                continue
            if m is None:
                m = self._generic_at(i)
                if m is not None:
                    # a name right after a generic head: "the road named X" is handled by the
                    # structure; "the orange Friars' Building": the name wins over the modifier.
                    inner = next((self._name_at(k) for k in range(m.start, m.end)
                                  if k > m.start and self._name_at(k)), None)
                    if inner is not None:
                        m = inner
            if m is None:
                i += 1
                continue
            if m.kind == "name":
                self._feature_of(m)
            if out and m.start < out[-1].end:
                m.start = out[-1].end
            out.append(m)
            i = max(m.end, i + 1)
        return out
