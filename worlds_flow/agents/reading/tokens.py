"""Normalise and tokenise an instruction; split it into sentences.

A period ends a sentence unless it belongs to an abbreviation ("St. Mary-Le-Bow", "W. D. M.
Cars", "C.Hóspedes"): such tokens keep their period, so names are not cut at it.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

from worlds_flow.agents.reading.abbreviated_names import unabbreviated
from worlds_flow.agents.reading.abbreviation_periods import TOKEN_RE
from worlds_flow.agents.reading.apposed_one import apposed_ones
from worlds_flow.agents.reading.asides import asides_after
from worlds_flow.agents.reading.corrections import corrected
from worlds_flow.agents.reading.dashed_names import dashes_as_colons
from worlds_flow.agents.reading.denied_first import denied_first
from worlds_flow.agents.reading.discourse import DETERMINERS
from worlds_flow.agents.reading.either_side import flanked
from worlds_flow.agents.reading.from_the_end import counted_from_the_end
from worlds_flow.agents.reading.headings import dashed_labels
from worlds_flow.agents.reading.learner_grammar import learner_grammar
from worlds_flow.agents.reading.modifiers import (
    COLOUR_WORDS,
    COMPARATIVE_WORDS,
    COMPASS,
    ROOF_SHAPE_WORDS,
    SIZE_WORDS,
    SUPERLATIVE_WORDS,
)
from worlds_flow.agents.reading.name_heads import ROAD_HEADS
from worlds_flow.agents.reading.pairs_told_apart import meant_member_first
from worlds_flow.agents.reading.part_nouns import capitalised_side_part
from worlds_flow.agents.reading.part_wholes import roofs_as_wholes
from worlds_flow.agents.reading.picked_restated import picked_restated
from worlds_flow.agents.reading.restated import restated_places
from worlds_flow.agents.reading.short_forms import SHORT_FORMS, unstopped
from worlds_flow.agents.reading.speech import fluent
from worlds_flow.agents.reading.spelling import (
    misspelt_colour,
    misspelt_compound_end,
    misspelt_noun,
    misspelt_part,
    misspelt_preposition,
    misspelt_road_head,
    opens_a_compound,
)
from worlds_flow.agents.reading.storeys import floors_counted
from worlds_flow.agents.reading.street_type_shorts import street_types_in_full
from worlds_flow.agents.reading.tasking import order_as_description, trade_words
from worlds_flow.agents.reading.tree_genera import genera_lowered
from worlds_flow.agents.reading.typed_colours import typed_colours
from worlds_flow.agents.reading.water_banks import banks_of_water
from worlds_flow.agents.reading.words import known, name_head, object_word

# Misspellings of function words seen in how people write (not names: names are matched fuzzily
# by grounding).
_TYPOS = {"acroos": "across", "accross": "across", "acorss": "across",
          "acros": "across", "th": "the",
          "teh": "the", "infront": "in front", "besides": "beside", "nextto": "next to",
          "opposit": "opposite", "behing": "behind", "inbetween": "in between",
          "respectivly": "respectively", "collage": "college", "theres": "there is",
          "thats": "that is", "whats": "what is",
          # text-speak short forms of function words ("3rd frm left", "nxt to", "a bin nd a
          # car", "abt 15 spaces")
          "frm": "from", "nxt": "next", "nd": "and", "abt": "about", "acces": "access",
          **SHORT_FORMS}  # a note-taker's short forms ("opp", "wht", "cts")



# An elided article or preposition joined to a capitalised word ("de l'Abbaye", "Quai d'Orsay",
# "Via dell'Indipendenza"): the word is a name's, capitalised after the apostrophe.
_ELIDED_CAPITAL = re.compile(
    r"(?:l|d|dell|dall|all|nell|sull|degl|j|qu)['\u2019][A-Z\u00C0-\u024F]")


@dataclass(frozen=True, slots=True)
class Tok:
    text: str  # original spelling
    low: str  # lower case, typos fixed
    start: int
    end: int
    sent: int  # sentence index

    @property
    def cap(self) -> bool:
        return self.text[:1].isupper() or bool(_ELIDED_CAPITAL.match(self.text))

    @property
    def punct(self) -> bool:
        return self.low in {".", ",", ";", ":", "!", "?", "(", ")"}


# Words before "shaped" that are no shape ("it was shaped by", "an oddly shaped plot")
_NOT_SHAPES = {"are", "was", "were", "been", "being", "and", "not", "also", "the"}


def _joined_shape(m: re.Match[str]) -> str:
    w = m.group(1)
    return m.group(0) if w.endswith("ly") or w in _NOT_SHAPES else f"{w}-shaped"


def ascii_digits(text: str) -> str:
    """Digits of other forms as ASCII ("7,500 ²" after a dropped "m"): a superscript is a digit
    to `str.isdigit` but not to `int`, so every count and size reader would otherwise raise."""
    if text.isascii():
        return text
    return "".join(str(unicodedata.digit(c)) if c.isdigit() and not c.isascii() else c
                   for c in text)


def normalise(text: str) -> str:
    text = floors_counted(ascii_digits(text))  # "ground plus two", "G+3": storeys in all
    # "St.-Anna-Kirche", "Blumenstr.", "R. do X" (Rua): no sentence ends in a name
    text = street_types_in_full(unabbreviated(text))
    text = banks_of_water(text)  # "the canal bank": the bank of the canal
    text = flanked(text)  # "with a tennis court either side of it": between two of them
    text = fluent(text)  # a transcribed instruction: its fillers, restarts and call signs go
    # a tasking order: its fields and short forms ("opp. X": no sentence ends at the period)
    text = order_as_description(trade_words(unstopped(text)))
    text = restated_places(text)  # "On X, the Y walking street, ...": one place named twice
    text = genera_lowered(text)  # "twelve Robinia trees": a tree's kind, no name
    text = counted_from_the_end(text)  # "the penultimate van": the 2nd van from the end
    # a bulleted list ("- what: pickup truck\n- where: ..."): each item is a sentence of its own
    t = re.sub(r"^\s*[-\u2022*\u00b7]\s+", "", text)
    t = re.sub(r"(?<![.!?;:])\s*\n\s*[-\u2022*\u00b7]\s+", ". ", t)
    t = re.sub(r"\s*\n\s*[-\u2022*\u00b7]\s+", " ", t)
    t = t.replace("\u2019", "'").replace("\u2018", "'").replace("\u201c", '"')
    t = t.replace("\u201d", '"')
    # a hedged aside ("(maybe dark teal?)", "(or grey)") restates a guess: it neither ends the
    # sentence at its "?" nor cuts the relation that follows it off the target
    t = re.sub(r"\(\s*(?:maybe|possibly|perhaps|probably|or|could be)\b[^()]*\)", " ", t,
               flags=re.I)
    t = asides_after(t)  # "(the church is the big one ...)": a sentence about the church
    t = apposed_ones(t)  # "the cream one, little hatchback": the cream little hatchback
    # "&" between capitalised words is part of one name ("Rose & Crown", "Marks & Spencer");
    # elsewhere it is "and" ("red & white")
    t = re.sub(r"\b([A-Z][\w'.]*)\s*&\s*(?=[A-Z])", r"\1 & ", t).replace(" & ", " \x00 ")
    # so is "&" inside one lower-case word of short parts, as text-speak writes a chain ("the
    # m&s carpark", "b&q"): one word, a name's
    t = re.sub(r"\b([a-z]{1,3})&(?=[a-z]{1,3}\b)", "\\1\x00", t)
    t = t.replace("&", " and ").replace("\x00", "&")
    t = re.sub(r"\s*=\s*", ": ", t)  # form notation: "Target = the office block"
    t = dashed_labels(t)  # "Location - X.": a field label set off by a dash
    t = dashes_as_colons(t)  # "the garden by the church -- Praça X": a name set off
    t = re.sub(r"\b([Cc])ar-?(parks?)\b", r"\1ar \2", t)  # "carpark": "car park", as it is read
    # "the end of terrace house", "an end-of-terrace": a kind of house, no end of anything
    t = re.sub(r"\b(end)[\s-]+of[\s-]+(terrace)d?\b(?!\s+(?:house|home|cottage)s?\b)",
               r"\1-\2 house", t, flags=re.I)
    t = re.sub(r"\b(end)[\s-]+of[\s-]+(terrace)d?\b", r"\1-\2", t, flags=re.I)
    # "The pebbledash one is the house I mean and it has a grey roof": what follows the
    # speaker's pick is a sentence of its own about the one picked
    t = re.sub(r"\b(I|we) (mean|want)\s*,?\s+and (it|it's|its|it is)\b",
               lambda m: f"{m.group(1)} {m.group(2)}. {m.group(3).capitalize()}", t, flags=re.I)
    # "Semi on X, end of the cul-de-sac", "Bottom of Mill Lane, the red car": a verbless
    # fragment that opens on a part word is where the target stands ("at the end of")
    t = re.sub(r"(^|[,;.!?]\s*)(?:the\s+)?(?:very\s+)?(end|bottom|top|far end) of\b",
               lambda m: f"{m.group(1)}at the {m.group(2).lower()} of", t, flags=re.I)
    # "the semi on X": the British noun of a semi-detached house ("semi detached house" is said
    # out in full already)
    t = re.sub(r"\b(semi)(s?)\b(?![\s-]*detached)", lambda m: m.group(1) + "-detached house"
               + m.group(2), t, flags=re.I)
    # "the Burrard and Georgia intersection" is "the intersection of Burrard and Georgia"
    t = re.sub(r"\bthe ((?:[A-Z][\w'.]*\s+)+)and ((?:[A-Z][\w'.]*\s+)+)"
               r"(intersection|junction|crossroads|corner)\b",
               lambda m: f"the {m.group(3)} of {m.group(1)}and {m.group(2).rstrip()}", t)
    # "Diagonally across ...", "Directly opposite ...": a sentence's capitalised first word is
    # an adverb, not a name, when it ends in -ly and a lower-case word follows
    t = re.sub(r"(^|[.!?]\s+)([A-Z][a-z]+ly)(?=\s+[a-z])",
               lambda m: m.group(1) + m.group(2).lower(), t)
    # "Articulated lorry in ...", "Detached house at ...", "Abandoned van ...": so is a
    # participle before a lower-case noun (no street's: "Mildred road" keeps its name)
    t = re.sub(r"(^|[.!?]\s+)([A-Z][a-z]+(?:-[a-z]+)*[a-z]{2}ed)(?=\s+([a-z]+)\b)",
               lambda m: m.group(0) if m.group(3) in ROAD_HEADS
               else m.group(1) + m.group(2).lower(), t)
    # "Queen St / Albert Rd": a slash after a street name joins two streets (a corner)
    t = re.sub(r"\b(" + "|".join(sorted(ROAD_HEADS)) + r")\.?\s*/\s*(?=[A-Z])", r"\1 and ", t,
               flags=re.I)
    t = re.sub(r"(?<=\w)/(?=\w)", " or ", t)  # "blue/gray" -> two readings
    t = re.sub(r"(?<=[a-z])\.(?=[a-z])", ". ", t)  # "lot.in the" -> "lot. in the"
    t = re.sub(r"\b(\d+)\s+(st|nd|rd|th)\b", r"\1\2", t)  # "3 rd row" -> "3rd row"
    t = re.sub(r"\b(multi|light|dark|single|two|three|four|five)\s*-\s*", r"\1-", t, flags=re.I)
    t = re.sub(r"\b(multi)\s+(stor(?:e?y|ey))\b", r"\1-\2", t, flags=re.I)  # "multi storey"
    # how a car park is used, said as two words joined by "and" ("a pay and display car park",
    # "the park and ride"): one modifier, so the "and" joins no two objects
    t = re.sub(r"\b(pay|park)\s+(?:and|&|n)\s+(display|ride)\b", r"\1-and-\2", t, flags=re.I)
    t = re.sub(r"\bkeep(?:ing)? an eye on\b", "watch", t, flags=re.I)  # a request: its object
    # "with A on one side (of it) and B on the other": A and B are on its two sides, between
    t = re.sub(r"\bwith ([^,;.]+?) on (?:one|either) side(?: of (?:it|them))? and ([^,;.]+?) on "
               r"the other(?: side)?\b", r"between \1 and \2", t, flags=re.I)
    # "Carry on along X": the phrasal verb of going on (its "on" is no relation, nor "Carry" a
    # name at a sentence start)
    t = re.sub(r"\b([Cc])arr(?:y|ies|ied|ying) on\b(?=\s+(?:along|down|up|past|over|through|"
               r"towards?|to|until|till|straight|round|around|across|for|by|into)\b)",
               lambda m: "Continue" if m.group(1) == "C" else "continue", t)
    # "the jewish place of worship": one noun (the map's amenity=place_of_worship), not a "place"
    # (a street's head word) of something
    t = re.sub(r"\b(place|house)(s?) of worship\b", r"\1\2-of-worship", t, flags=re.I)
    # "there is a Greggs on the opposite side of the road": across the road from the target (the
    # road only parts them)
    t = re.sub(r"(\bthere(?: is|'s| are) [^.,;]+?) (?:on the (?:opposite|other|far) side of|across)"
               r" the (?:road|street)\b", r"\1 opposite it", t, flags=re.I)
    # "outside the main entrance of the hospital": "main" says which entrance; it is still the
    # hospital's
    t = re.sub(r"\b(?:main|principal)\s+(entrance|gate|door)(?=\s+of\b)", r"\1", t, flags=re.I)
    # "a Costa drive through": after a name, the drive-through restaurant (one noun); "drive
    # through the gate" is a route
    t = re.sub(r"(\b[A-Z][\w']*\s+)drive[\s-]?(?:through|thru)\b(?!\s+(?:the|a|an|it|this|that)\b)",
               r"\1drive-through", t)
    # a letter's shape however it is typed: "L shaped", "T-shape", "shaped like an L" -> "L-shaped"
    t = re.sub(r"\b(?:([B-HJ-Z])\s+|([A-Za-z])-)shaped?\b",  # ("a shape", "I shaped" are words)
               lambda m: f"{(m.group(1) or m.group(2)).upper()}-shaped", t)
    t = re.sub(r"\bshaped like (?:an? |the letter )?([A-Z])\b", r"\1-shaped", t)
    # any other shape typed with a space ("rectangle shaped", "kidney shaped"): one word too
    t = re.sub(r"\b([a-z]{3,}) shaped\b(?! like\b)", _joined_shape, t)
    # "navy-blue", "red-brick": two words the attribute reader knows ("dark-red" is already
    # "dark red" above); "off white": the shade "off-white"
    t = typed_colours(t)
    # "red-roofed", "brick-walled", "grey-coloured": the colour and its surface as two words
    t = re.sub(r"(?<=[a-z])-(roofed|roof|roofs|walled|walls|wall|coloured|colored|painted)\b",
               r" \1", t, flags=re.I)
    t = re.sub(r"\b(it|this|that|they)(?:'s|s| has| have|'?ve) got\b",
               lambda m: m.group(1) + (" have" if m.group(1).lower() == "they" else " has"),
               t, flags=re.I)  # "it's got a grey roof" = "it has a grey roof" (also "its got",
    # "thats got", "theyve got" written without the apostrophe: a possessive is never followed
    # by "got")
    # "south west of" / "north-east of" -> one compass word (a capitalised pair not followed by
    # "of" may be a name: "South West Trains")
    # "the northern end of X", "the south-eastern corner": before a part word the compass
    # adjective says the part's direction, as the compass word does ("the north end of X")
    t = re.sub(r"\b(?:(north|south)[\s-]?)?(north|south|east|west)ern(?=\s+(?:end|part|half|edge|"
               r"corner|tip|side|section|fringe|boundary)\b)",
               lambda m: (m.group(1) or "") + m.group(2), t, flags=re.I)
    t = re.sub(r"\b(north|south)[\s-]+(east|west)\b", r"\1\2", t)
    # "on the church's north side" = "on the north side of the church" (a possessed part)
    t = re.sub(r"\b(the|a|its) ([a-z]+)'s " + _POSSESSED_PART, r"the \3 of \1 \2", t)
    # so is a name that ends in a name head: "on Ruscombe Lane's east side" = "on the east side
    # of Ruscombe Lane" (a name with no head keeps its "'s": "Sainsbury's" may be its name)
    t = re.sub(r"\b((?:[A-Z][\w.'-]*\s+)*[A-Z][\w.-]*)'s " + _POSSESSED_PART, _named_part, t)
    # "the NE corner of", "the W side": a compass abbreviation before a part word is a direction
    # ("S of X", "the W shore" in a tasking order)
    t = re.sub(r"\b(NE|NW|SE|SW|N|S|E|W)\.?(?=\s+(?:corner|side|end|edge|part|half|entrance|shore"
               r"|bank|of)\b)", lambda m: COMPASS[m.group(1)], t)
    t = re.sub(r"\b(North|South)[\s-]+(East|West)\b(?=\s+of\b)", r"\1\2", t, flags=re.I)
    # a side corrected mid-sentence ("on the left - no, sorry, the right - of the path", "north,
    # I mean south, of X"): only the corrected side is meant
    t = _CORRECTED_SIDE.sub(lambda m: m.group(2) + (" " if m.group(3) else ""), t)
    t = meant_member_first(t)  # "A red car and a blue car ..., I mean the blue one"
    t = corrected(t)  # "the white car ..., no wait, the grey one": the grey car is meant
    t = picked_restated(t)  # ", the 4th one on the left is the big oak": the target again
    t = denied_first(t)  # "It isn't X I want -- it's the Y inside it": the Y inside X
    t = roofs_as_wholes(t)  # "the flat roof of the garage": the garage with its flat roof
    # "Building top is flat": seen from above, a building's top is its roof
    t = re.sub(r"\btop (?=(?:is|are) (?:" + "|".join(ROOF_SHAPE_WORDS) + r")\b)", "roof ", t,
               flags=re.I)
    # "the most tall", "more big": the comparison of a short adjective written with most/more
    t = re.sub(r"\b(most|more) ([a-z]+)\b", _graded, t, flags=re.I)
    t = re.sub(r"\b([a-z]*[aeiou])([bdgmnpt])(est|er)\b", _undoubled, t, flags=re.I)
    # "its a brick bridge", "its the big one": before an article "its" can only be "it's" (no
    # possessive)
    t = re.sub(r"\b([Ii])ts(?= (?:a|an|the)\b)", r"\1t's", t)
    t = learner_grammar(t)
    return re.sub(r"\s+", " ", t).strip()


# A part of an object said with a possessive ("the church's north side", "X's far end")
_POSSESSED_PART = (r"((?:(?:far|north|south|east|west|northeast|northwest|southeast|southwest"
                   r"|left|right|back|front|rear|near|other)(?:ern)? )?"
                   r"(?:side|end|corner|edge|front|back|rear|entrance))\b")
# Capitalised words before a name that are no part of it ("On X's east side")
_LEADS = {"on", "at", "in", "by", "near", "along", "from", "to", "the", "past", "behind", "off"}


def _named_part(m: re.Match[str]) -> str:
    """"Ruscombe Lane's east side" -> "the east side of Ruscombe Lane" when the name ends in a
    name head; else as written."""
    words = m.group(1).split()
    lead = 0
    while lead < len(words) - 1 and words[lead].lower() in _LEADS:
        lead += 1
    if lead == len(words) - 1 or name_head(words[-1].lower()) is None:
        return m.group(0)
    return " ".join([*words[:lead], "the", m.group(2), "of", *words[lead:]])


_SIDES = r"(?:left|right|front|back|rear|north|south|east|west|northeast|northwest|southeast" \
    r"|southwest)"
_CORRECTED_SIDE = re.compile(
    r"\b" + _SIDES + r"\s*[-\u2013\u2014,]\s*(?:no|sorry|wait|i mean|or rather)\b"
    r"(?:[\s,]*(?:no|sorry|wait|i mean|my mistake|my bad)\b)*[\s,]*(the\s+|its\s+)?("
    + _SIDES + r")\b(\s*[-\u2013\u2014,](?=\s*(?:of|side)\b))?", re.I)


def _graded(m: re.Match[str]) -> str:
    """"most tall" -> "tallest", "more big" -> "bigger": the form the reader knows, when the
    adjective has one ("most beautiful" stays)."""
    adj = m.group(2).lower()
    table, suffix = (SUPERLATIVE_WORDS, "est") if m.group(1).lower() == "most" else (
        COMPARATIVE_WORDS, "er")
    for form in (adj + suffix, adj + adj[-1] + suffix, adj[:-1] + "i" + suffix,
                 adj + suffix[1:]):
        if form in table:
            return form
    return m.group(0)


def _undoubled(m: re.Match[str]) -> str:
    """"bigest", "biger", "fatest": a graded short adjective written without its doubled
    consonant is the form the reader knows ("biggest")."""
    stem, c, suffix = m.group(1), m.group(2), m.group(3).lower()
    table = SUPERLATIVE_WORDS if suffix == "est" else COMPARATIVE_WORDS
    doubled = f"{stem}{c}{c}{suffix}"
    return doubled if doubled.lower() in table and m.group(0).lower() not in table else m.group(0)


def tokenise(text: str) -> list[Tok]:
    """Tokens of the normalised text with sentence indices."""
    out: list[Tok] = []
    sent = 0
    for m in TOKEN_RE.finditer(text):
        s = m.group(0)
        low = s.lower()
        if low in _TYPOS and " " not in _TYPOS[low]:
            low = _TYPOS[low]
        out.append(Tok(s, low, m.start(), m.end(), sent))
        if s in {".", "!", "?"}:
            sent += 1
    # Multi-word typo fixes ("infront" -> "in front") split into tokens.
    fixed: list[Tok] = []
    for t in out:
        rep = _TYPOS.get(t.low) if t.low not in _TYPOS.values() else None
        if rep and " " in rep:
            for w in rep.split():
                fixed.append(Tok(w, w, t.start, t.end, t.sent))
        else:
            fixed.append(t)
    return _split_picks(_fix_road_heads(_fix_colours(_fix_nouns(_fix_parts(
        _fix_side_parts(_fix_prepositions(fixed)))))))


def _fix_side_parts(toks: list[Tok]) -> list[Tok]:
    """"the North East Tower of X", "the East Wing of X": a capitalised side and part noun
    before "of" are the part on that side of X (`part_nouns.capitalised_side_part`), read as
    if written in lower case, not one name with X's."""
    low = capitalised_side_part([t.low for t in toks], [t.cap for t in toks])
    return [Tok(t.low, t.low, t.start, t.end, t.sent) if k in low else t
            for k, t in enumerate(toks)]


def _fix_road_heads(toks: list[Tok]) -> list[Tok]:
    """A capitalised slip of a street word after a name's word ("Burnside Stret", "SW 5th Av")
    reads as the street word, so the name is a road's (its spelling stays as written)."""
    out = list(toks)
    for k in range(1, len(toks)):
        t, prev = toks[k], toks[k - 1]
        if not t.cap or not (prev.cap or prev.low[:1].isdigit()) or prev.punct:
            continue
        head = misspelt_road_head(t.low)
        if head is not None:
            out[k] = Tok(t.text, head, t.start, t.end, t.sent)
    return out


def _name_word_at(toks: list[Tok], k: int) -> bool:
    """Token k opens a name with no article: a capitalised word, or one outside the vocabulary
    ("oposite goldthorn farm shop", in a text with no capitals)."""
    return k < len(toks) and toks[k].low.isalpha() and (toks[k].cap or not known(toks[k].low))


def _fix_prepositions(toks: list[Tok]) -> list[Tok]:
    """A slip of a preposition of place before an article or a name ("Oppposite the fire
    station", "bhind the pub", "OPOSITE X FARM SHOP") reads as the preposition, so the relation
    and its object are found; a capital does not make it a name (a sentence opens with it)."""
    out: list[Tok] = []
    for k, t in enumerate(toks):
        after = toks[k + 1].low if k + 1 < len(toks) else ""
        prep = misspelt_preposition(t.low) if after in ("the", "a", "an", "of") or \
            _name_word_at(toks, k + 1) else None
        if prep is None or (after == "of" and prep != "infront"):
            out.append(t)
        else:  # "infornt of the pub": a slip of "infront", which is "in front" (of)
            words = _TYPOS.get(prep, prep).split()
            words += ["of"] if words[-1] == "front" and after != "of" else []
            out.extend(Tok(w, w, t.start, t.end, t.sent) for w in words)
    return out


def _fix_parts(toks: list[Tok]) -> list[Tok]:
    """A slip of a part noun between an article and "of" ("in the midle of the green") reads
    as the part, so the relation to the object after "of" is found."""
    out = list(toks)
    for k in range(1, len(toks) - 1):
        t = toks[k]
        if toks[k - 1].low not in ("the", "a") or toks[k + 1].low != "of":
            continue
        part = misspelt_part(t.low)
        if part is not None:
            out[k] = Tok(t.text, part, t.start, t.end, t.sent)
    return out


def _fix_nouns(toks: list[Tok]) -> list[Tok]:
    """A lower-case slip of an object noun after an article or an adjective ("the white truk",
    "the feild"), or of the end of a compound after its first word ("the petrol staion"),
    reads as the noun; elsewhere an unknown word may be a name."""
    out = list(toks)
    for k in range(1, len(toks)):
        t, prev = toks[k], toks[k - 1].low
        if t.cap:
            continue
        noun = misspelt_compound_end(prev, t.low)  # "the petrol staion", no other station
        if noun is None and (prev in DETERMINERS or prev in COLOUR_WORDS or prev in SIZE_WORDS) \
                and not (k + 1 < len(toks) and opens_a_compound(t.low, toks[k + 1].low)):
            noun = misspelt_noun(t.low)
        if noun is not None:
            out[k] = Tok(t.text, noun, t.start, t.end, t.sent)
    return out


def _fix_colours(toks: list[Tok]) -> list[Tok]:
    """A lower-case slip of a colour word before an object noun ("blu car parked ...") reads as
    the colour, so the target keeps its colour; elsewhere an unknown word may be a name."""
    out = list(toks)
    for k in range(len(toks) - 1):
        t = toks[k]
        if t.cap or object_word(toks[k + 1].low) is None:
            continue
        colour = misspelt_colour(t.low)
        if colour is not None:
            out[k] = Tok(t.text, colour, t.start, t.end, t.sent)
    return out


# Openings of a clause that picks the sought object out of a group ("...; I mean the one nearest
# to X", "...; pick the smaller one"): after a semicolon such a clause is a sentence of its own.
# (the openings clauses.ClauseReader._picks_the_target reads as a clause about the target)
_PICK_OPENINGS = (("i", "mean"), ("we", "want"), ("i", "want"), ("we", "mean"), ("pick",),
                  ("choose",), ("select",), ("the", "one"))


def _split_picks(toks: list[Tok]) -> list[Tok]:
    out: list[Tok] = []
    shift = 0
    for k, t in enumerate(toks):
        if shift:
            t = Tok(t.text, t.low, t.start, t.end, t.sent + shift)
        out.append(t)
        if t.low == ";":
            nxt = tuple(x.low for x in toks[k + 1:k + 4])
            if any(nxt[:len(o)] == o for o in _PICK_OPENINGS):
                shift += 1
    return out


def sentences(toks: list[Tok]) -> list[list[Tok]]:
    by: dict[int, list[Tok]] = {}
    for t in toks:
        by.setdefault(t.sent, []).append(t)
    return [s for _, s in sorted(by.items()) if any(not t.punct for t in s)]
