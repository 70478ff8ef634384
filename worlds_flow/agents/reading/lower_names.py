"""Lower-case names: where no capital marks a name, a run ending in a name head ("leslie road",
"the jesus college squash courts building"), a class word of another language leading its
article and name words ("jardim de joão chagas", `streets.lower_leading_name_end`), or, in a text
written wholly in lower case, a lone word outside the vocabulary ("next to the aldi"). Part of
the chunker (`mentions.Chunker`), which makes the name's mention."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.generics import GenericPhrases, Mention
from worlds_flow.agents.reading.headings import lower_name_heading_end
from worlds_flow.agents.reading.streets import abbreviated_street_at, lower_leading_name_end
from worlds_flow.agents.reading.tokens import Tok
from worlds_flow.agents.reading.words import (
    colour_of,
    known,
    name_head,
    object_word,
    verb_or_adverb,
)

# Road heads that end a lower-case name ("leslie road"); verbs and common words ("walk north",
# "the way", "close to") only end a capitalised one.
_LOWER_ROAD_HEADS = {"road", "roads", "street", "streets", "lane", "avenue", "ave", "rd",
                     "gardens", "crescent", "terrace", "boulevard", "causeway", "parade", "mews",
                     "drive", "grove"}
# Words after "close" that make it the adjective ("close to", "close by"), not a Close.
_CLOSE_ADVERBS = {"to", "by", "together", "enough", "up", "behind", "beside"}


# The one-word places of a terse label's item ("freemason's grave in kaisaniemi park": the grave's
# name, then the park it is in, as a comma sets them apart in "malizia statue, place du palais")
_TERSE_PLACES = frozenset({"in", "at", "on", "inside"})

# What a lone lower-case name follows: an article, or the last word of a relation phrase
# The most words of a terse label's name ("parque ponte maria pia, ..."): a place's full name
_TERSE_NAME_WORDS = 5
# A saint's title ("st pauls churchyard", "saint anne's"): before a name word, the first word of
# a name, in lower case too (no road head: "high st" ends in one)
SAINT_WORDS = frozenset({"st", "saint", "saints", "ss", "ste"})
_BEFORE_LONE_NAME = frozenset({"the", "of", "to", "from", "near", "beside", "behind", "inside",
                               "opposite", "outside", "past", "on"})


def _name_word(w: str) -> bool:
    """One word, or a hyphenated compound of words not all in the vocabulary
    ("sendlinger-tor-platz"; "two-storey" is a modifier)."""
    parts = w.replace("&", "-").split("-")  # ("m&s": a chain in text-speak)
    return all(p.isalpha() for p in parts) and (len(parts) == 1 or not all(
        known(p) for p in parts))


# English words that describe a thing, outside the vocabulary (a capitalised "Old", "New" opens
# many names), yet no words of a name in lower case: its age and setting ("the old indoor
# swimming hall"), its fame ("the famous Kivi statue") and the stuff a work is cast or cut in
# ("the bronze Kivi statue"), which says no material of a building
DESCRIBING_WORDS = frozenset({"old", "new", "former", "ancient", "indoor", "outdoor",
                              "famous", "well-known", "historic", "iconic", "celebrated",
                              "bronze", "marble", "granite"})


def _participle(low: str) -> bool:
    """A past participle that describes a building ("detached", "terraced", "thatched",
    "whitewashed"): an English word of its kind, no unknown word of a lower-case name."""
    return len(low) > 5 and low.endswith("ed")


# Words that say which of a place's car parks is meant ("the staff car park", "the overflow
# carpark"): outside the vocabulary, yet no owner's name before a car-park noun
_LOT_KINDS = frozenset({"staff", "visitor", "visitors", "customer", "customers", "main",
                        "overflow", "disabled", "council", "underground", "gravel", "long-stay",
                        "short-stay", "resident", "residents", "members", "patient",
                        "patients"})


def _lot_noun_at(toks: list[Tok], j: int) -> bool:
    """A car-park noun starts at token ``j`` ("car park", "parking lot"): in a lower-case text
    the words between "the" and it are its owner's name ("the wimpy carpark", "the m&s
    carpark"), as "the Aldi car park" is Aldi's."""
    return [t.low for t in toks[j:j + 2]] in (["car", "park"], ["car", "parks"],
                                              ["parking", "lot"], ["parking", "area"])


class LowerNames(GenericPhrases):
    """The lower-case names of one sentence; `mentions.Chunker` gives `_make_name`."""

    def _make_name(self, a: int, b: int) -> Mention:
        raise NotImplementedError

    def _lower_name_at(self, i: int) -> Mention | None:
        """A lower-case name ending in a name head: "leslie road", "silver street", "the jesus
        college squash courts building" (the longest run that ends in a head)."""
        toks = self.toks
        t = toks[i]
        if abbreviated_street_at(toks, i):
            return self._make_name(i, i + 2)
        lead = lower_leading_name_end(toks, i, self.rel_start)
        if lead is not None:
            return self._make_name(i, lead)
        end = self._unknown_head_label_end(i)
        if end is not None:  # "wharf steps arch, on X": the arch's name, whose class is unsaid
            m = self._make_name(i, end)
            m.cls = m.subtype = None
            return m
        # "st kellens close": a saint's title before a name word opens the name (no street's
        # "st" here: "elm st" ends in one, read from "elm")
        saint = int(self._saint_at(i))
        if not saint and (t.cap or t.punct or known(t.low) and colour_of(t.low) is None
                          or t.low in V.ROAD_MODIFIERS):
            return None
        best = None
        j = i + saint
        while j < len(toks) and j - i < 7 and not toks[j].punct and not toks[j].cap \
                and not self.rel_start(j):
            h = name_head(toks[j].low)
            if h is not None and j > i + saint:
                words = [x.low for x in toks[i + saint:j]]
                road = toks[j].low in _LOWER_ROAD_HEADS  # not "walk", "way", "close"
                unknown = sum(not known(w) and name_head(w) is None and not _participle(w)
                              and w not in DESCRIBING_WORDS for w in words)
                if h[0] == "road" and unknown == len(words) and not (
                        toks[j].low == "close" and j + 1 < len(toks)
                        and toks[j + 1].low in _CLOSE_ADVERBS):
                    # "the turn onto elm close", "on copperfield way": a street word that is
                    # also a common word ("close", "way", "walk") after nothing but name words
                    road = True
                if road or unknown >= 2 or self._bare_lower_name(i, words):
                    # "the public building" is no name; "leslie road" is
                    best = j + 1
            elif j > i + saint and (ow := object_word(toks[j].low)) is not None and \
                    ow[0] != "vehicle" and (
                    self._bare_lower_name(i, [x.low for x in toks[i + saint:j]], opening=False)
                    or self._lower_opening_label(i, [x.low for x in toks[i:j]])):
                best = j + 1  # "of hesketh fields": a class word ends a bare name too
            elif known(toks[j].low) and colour_of(toks[j].low) is None and \
                    object_word(toks[j].low) is None:
                break
            elif toks[j].low.endswith("'s") and object_word(toks[j].low[:-2]) is not None:
                break  # "a primary school's grounds": an object's own land, no name
            j += 1
        if best is None:
            best = self._lone_lower_name(i) or self._between_lower_name(i) or \
                lower_name_heading_end(toks, i)
        if best is None or tuple(x.low for x in toks[best - 2:best]) in V.COMPOUNDS:
            return None  # "the tennis courts": a generic compound, not a name
        return self._make_name(i, best)

    def _unknown_head_label_end(self, i: int) -> int | None:
        """"wharf steps arch, on the quay": a text wholly in lower case that opens with a label
        of two to four words ending in a word outside the vocabulary after an object noun. An
        English compound's last word is its head, so "arch" is what it is and "steps" a word of
        its name (the arch named Wharf Steps Arch, not a flight of steps); the label's end, when
        a comma sets it off and the item after it places it, else None."""
        toks = self.toks
        if i != 0 or self.text != self.text.lower():
            return None
        end = next((x for x in range(len(toks)) if toks[x].punct), len(toks))
        if not 2 <= end <= 4 or end + 1 >= len(toks) or toks[end].low != ",":
            return None
        words = [t.low for t in toks[:end]]
        if not self._outside_vocabulary(words[-1]) or words[-1] in DESCRIBING_WORDS or \
                not any(object_word(w) is not None for w in words[:-1]) or any(
                self.rel_start(k) or toks[k].low in _TERSE_PLACES for k in range(end)):
            return None
        return end if self._placing_item(end + 1) else None

    def _bare_lower_name(self, i: int, words: list[str], opening: bool = True) -> bool:
        """"the main gate of hesketh fields", "opposite goldthorn farm shop": in a text written
        wholly in lower case, a word outside the vocabulary right after a preposition, with no
        article, opens the name of the class word that ends the run (a generic noun phrase has
        its article there: "opposite the derelict garage"); so does one opening the text before
        a name head (``opening``), as a label opens with what it names ("oppenheimer park,
        between ..."); before a class word, the terse label's rule names the object ("malizia
        statue": the statue named Malizia)."""
        toks = self.toks
        head = object_word(toks[len(words)].low) if len(words) < len(toks) else None
        if opening and i == 0 and not toks[0].cap and self._outside_vocabulary(words[0]) and \
                words[0] not in DESCRIBING_WORDS and (head is None or head[0] != "pitch"):
            # "yaletown park at Mainland and Nelson": `_lower_opening_label` (a word before a
            # pitch's noun is its sport: "netball court (or basketball ...) in X")
            return True
        return self.text == self.text.lower() and (i == 0 and opening or i > 0 and
                                                   toks[i - 1].low != "the" and
                                                   toks[i - 1].low in _BEFORE_LONE_NAME) and \
            self._outside_vocabulary(words[0]) and words[0] not in DESCRIBING_WORDS

    def _lower_opening_label(self, i: int, words: list[str]) -> bool:
        """"hastings urban farm, the community garden off of W Hastings St": a description
        that opens in lower case (its writer capitalises nothing at the start, though later
        names keep their capitals) opens with its label's name as a lower-case text does; two
        or more words outside the vocabulary before a class word are that name (one, "dog
        farm", may be a kind). (A text wholly in lower case has its terse label's rule:
        "elias lonnrot statue" the statue named Elias Lonnrot.)"""
        return i == 0 and not self.toks[0].cap and self.text != self.text.lower() and \
            len(words) >= 2 and all(
            self._outside_vocabulary(w) for w in words) and not DESCRIBING_WORDS & set(words)

    def _lone_lower_name(self, i: int) -> int | None:
        """"next to the aldi on copperfield way", "in front of the paddy power on X": in a text
        written wholly in lower case, capitals tell no name apart, so a run of one to three
        words outside the vocabulary (no name head: "the hill" is generic) that is the whole
        noun phrase after "the", or after the preposition of a relation ("just north of
        sendlinger-tor-platz"), is a name of its own; the end of the run, or None. Two such
        words joined by "and" are one name ("at the back of the fox and hounds"), as pubs are
        named."""
        toks = self.toks
        if self.text != self.text.lower() or not (
                i and toks[i - 1].low in _BEFORE_LONE_NAME or self._terse_names(i)):
            return None
        j = i
        between = [t.low for t in toks[max(0, i - 3):i]]  # "between the aldi and lidl" is two
        terse = self._terse_names(i)
        while j < len(toks) and j - i < (_TERSE_NAME_WORDS if terse else 3) and (
                self._outside_vocabulary(toks[j].low) or (
                terse and (self._own_word(toks[j].low) or j == i and self._saint_at(j) or
                           j > i > 0 and self._class_word_ends_item(j))) or (
                j == i and toks[i - 1].low == "the" and _name_word(toks[i].low) and
                not known(toks[i].low) and verb_or_adverb(toks[i].low) and i + 1 < len(toks)
                and self._outside_vocabulary(toks[i + 1].low))):
            # ("the jolly sailor", "the flying horse": an -ly or -ing word between "the" and
            # a name word is the name's first word, as pubs are named, no adverb)
            j += 1
            if j + 1 < len(toks) and toks[j].low == "and" and j - i == 1 and \
                    self._outside_vocabulary(toks[j + 1].low) and "between" not in between:
                j += 1  # "the fox and hounds": the word after "and" is the name's too
        # (a class word ends a terse label's name in its own item, not in a place's: after
        # "in" or a comma, "kaisaniemi park" is the park's whole name, taken in above)
        done = j >= len(toks) or toks[j].punct or self.rel_start(j) or (
            terse and self._class_word_ends_item(j) and i == 0) or (
            toks[i - 1].low == "the" and _lot_noun_at(toks, j)
            and not any(t.low in _LOT_KINDS for t in toks[i:j]))
        if j - i >= 2 and i >= 2 and toks[i - 1].low == "the" and \
                toks[i - 2].low in V.CLAUSE_WORDS:
            return None  # "the car park that the dog walkers use": a relative clause's subject
            # and verb (its object the noun before "that"), no name
        return j if j > i and done else None

    def _between_lower_name(self, i: int) -> int | None:
        """"between powell and cordova": in a text written wholly in lower case, the one to
        three words outside the vocabulary right after "between", up to its "and", are the
        first place's name, and those after that "and", up to a stop or a relation, the
        second's (streets are said without their class word); the end of the run, or None."""
        toks = self.toks
        if self.text != self.text.lower() or i == 0:
            return None
        first = toks[i - 1].low == "between"
        if not first and not (toks[i - 1].low in ("and", "&") and
                              self._between_member_before(i - 1)):
            return None
        j = i
        while j < len(toks) and j - i < 3 and self._outside_vocabulary(toks[j].low):
            j += 1
        if j == i:
            return None
        if first:
            return j if j < len(toks) and toks[j].low in ("and", "&") else None
        return j if j >= len(toks) or toks[j].punct or self.rel_start(j) else None

    def _between_member_before(self, k: int) -> bool:
        """The words before token ``k`` (an "and") back to a "between" are all outside the
        vocabulary: the first member of a lower-case "between A and B"."""
        toks = self.toks
        j = k - 1
        while j >= 0 and k - j <= 3 and self._outside_vocabulary(toks[j].low):
            j -= 1
        return j < k - 1 and j >= 0 and toks[j].low == "between"

    def _terse_names(self, i: int) -> bool:
        """"fischbrunnen, marienplatz": a terse text of lower-case names set apart by commas,
        no word of the vocabulary in it, opens a name at its start and after each comma (the
        first the target's own, the rest its places: grounding keeps those the map names). A
        place's one-word preposition sets an item apart as a comma does ("freemason's grave in
        kaisaniemi park")."""
        toks = self.toks
        if not (i == 0 or toks[i - 1].low in (",", *_TERSE_PLACES)):
            return False
        k = 0
        while k < len(toks):
            end = next((x for x in range(k, len(toks)) if toks[x].low in (",", ".") or (
                x > k and toks[x].low in _TERSE_PLACES)), len(toks))
            if not (self._terse_item(k, end) or k > 0 and self._placing_item(k)):
                return False
            k = end + 1
        return True

    def _placing_item(self, k: int) -> bool:
        """A terse label's later item that says where the named thing is ("giuseppe mazzini
        shrine, where laystall street meets clerkenwell road", "fischbrunnen, near
        marienplatz"): a place clause or a relation, whose own names the road heads and
        relation objects tell, so it leaves the label's first item a name."""
        toks = self.toks
        end = next((x for x in range(k, len(toks)) if toks[x].low in (",", ".")), len(toks))
        # ("parque x, gaia side, along y": the side of the town or river it is on)
        side = end - k >= 2 and toks[end - 1].low == "side" and all(
            self._outside_vocabulary(t.low) for t in toks[k:end - 1])
        return toks[k].low == "where" or self.rel_start(k) or side

    def _terse_item(self, a: int, b: int) -> bool:
        """One comma's item of a terse label: names only ("fischbrunnen"), a name then the
        class word of what it names ("malizia statue, place du palais": the statue named
        Malizia, as "Malizia statue" is), or a lower-case name led by a class word of another
        language ("place du palais", `streets.lower_leading_name_end`)."""
        toks = self.toks
        if a == b:
            return b == len(toks) or toks[b].low == "."
        words = [t.low for t in toks[a + self._saint_at(a):b]]  # ("st pauls churchyard")
        if all(self._own_word(w) for w in words):
            return True
        if len(words) >= 2 and all(self._own_word(w) for w in words[:-1]) and \
                self._class_word_ends_item(b - 1):
            return True
        return lower_leading_name_end(toks, a, self.rel_start) == b

    def _class_word_ends_item(self, j: int) -> bool:
        """Token ``j`` is an object's class word that ends its comma's item ("statue" in
        "malizia statue, ...", or before a place's preposition: "malizia statue in X"), not the
        last word of a compound ("baseball diamond in riley park": no diamond named Baseball)."""
        toks = self.toks
        return j < len(toks) and object_word(toks[j].low) is not None and (
            j + 1 == len(toks) or toks[j + 1].low in (",", ".", *_TERSE_PLACES)) and not (
            j and (toks[j - 1].low, toks[j].low) in V.COMPOUNDS)

    def _saint_at(self, k: int) -> bool:
        """Token ``k`` is a saint's title before a word of a name ("st pauls churchyard": the
        churchyard of St Paul's), which opens a terse label's item as the name word would."""
        toks = self.toks
        return toks[k].low in SAINT_WORDS and k + 1 < len(toks) and \
            self._own_word(toks[k + 1].low)

    def _own_word(self, w: str) -> bool:
        """A word of a terse label's name: outside the vocabulary, or its possessive
        ("freemason's grave", as "Freemason's Grave" is named)."""
        return self._outside_vocabulary(w) or w.endswith("'s") and self._outside_vocabulary(w[:-2])

    @staticmethod
    def _outside_vocabulary(w: str) -> bool:
        """A word of no English noun phrase the reader knows: no vocabulary word, name head,
        participle, adverb or barrier (a vocabulary word used as a noun, "the green", is no
        name, nor is "the hedge")."""
        return _name_word(w) and not known(w) and name_head(w) is None and \
            not _participle(w) and not verb_or_adverb(w) and w not in V.BARRIERS
