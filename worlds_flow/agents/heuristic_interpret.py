"""Interpret (heuristic backend): a lexicon-and-rule reading of an instruction (paper §III-C).

It finds what is sought (the first object noun of the instruction with its modifiers), the
features that distinguish it (colour, vehicle type, roof colour/shape, size, shape), the anchors
that locate it (a relation phrase followed by a noun phrase: named places such as "Priory Road"
or the "One Stop building", or generic ones such as "the parking lot"), alternative readings where
the language is ambiguous (two colours, an unnamed "in front of"), and short segmentation concepts
("red suv").

Colour words and vehicle types come from the perception lexicon (`worlds_flow.perception.lexicon`),
so the concepts the Reasoners propose are the ones the segmenter knows; the tables below only add
what that lexicon does not define (prior object nouns, relations, sizes, shapes).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from worlds_flow.perception import lexicon
from worlds_flow.records import Anchor, Interpretation

# --------------------------------------------------------------------------------------------
# Vocabulary: colours and vehicle types are the perception lexicon's (one lexicon for all)
# --------------------------------------------------------------------------------------------
_COLOUR_WORDS = lexicon.colour_words()  # word -> palette or family name
_LEX_VEHICLES = lexicon.vehicle_type_words()  # word -> vehicle type

# Object nouns -> (SWS class, subtype). Vehicles are absent from the prior (in_prior False).
_VEHICLE_WORDS = {
    "car": "car",
    "cars": "car",
    "sedan": "car",
    "hatchback": "car",
    "coupe": "car",
    "taxi": "car",
    "cab": "car",
    "vehicle": None,
    "vehicles": None,
    "automobile": "car",
    "suv": "suv",
    "jeep": "suv",
    "van": "van",
    "minivan": "van",
    "minibus": "van",
    "truck": "truck",
    "lorry": "truck",
    "pickup": "truck",
    "bus": "bus",
    "coach": "bus",
    "wagon": "car",
    "estate": "car",
}
_PRIOR_WORDS: dict[str, tuple[str, str | None]] = {
    "building": ("building", None),
    "buildings": ("building", None),
    "house": ("building", "house"),
    "houses": ("building", "house"),
    "home": ("building", "house"),
    "apartment": ("building", "apartments"),
    "apartments": ("building", "apartments"),
    "flats": ("building", "apartments"),
    "tower": ("building", None),
    "warehouse": ("building", "warehouse"),
    "garage": ("parking", "multi-storey"),
    "church": ("place_of_worship", None),
    "chapel": ("place_of_worship", None),
    "cathedral": ("place_of_worship", None),
    "mosque": ("place_of_worship", None),
    "temple": ("place_of_worship", None),
    "school": ("school", None),
    "college": ("school", None),
    "university": ("school", None),
    "hotel": ("building", "hotel"),
    "shop": ("shop", None),
    "store": ("shop", None),
    "supermarket": ("shop", "supermarket"),
    "office": ("building", "office"),
    "hospital": ("building", "hospital"),
    "station": ("building", "train_station"),
    "shed": ("building", "shed"),
    "parking": ("parking", None),
    "lot": ("parking", "surface"),
    "carpark": ("parking", None),
    "park": ("park", None),
    "garden": ("park", None),
    "pool": ("swimming_pool", None),
    "tree": ("tree", None),
    "trees": ("tree", None),
    "pitch": ("pitch", None),
    "court": ("pitch", None),
    "field": ("pitch", None),
    "pond": ("water", None),
    "lake": ("water", None),
    "fountain": ("amenity", "fountain"),
    "square": ("plaza", None),
    "plaza": ("plaza", None),
    "road": ("road", None),
    "street": ("road", None),
    "bridge": ("road", None),
    "grass": ("grass", None),
    "lawn": ("grass", None),
    "river": ("waterway", "river"),
    "canal": ("waterway", "canal"),
    "restaurant": ("amenity", "restaurant"),
    "pub": ("amenity", "pub"),
    "cafe": ("amenity", "cafe"),
    "museum": ("poi", "museum"),
    "library": ("amenity", "library"),
}
_ROOF_SHAPE_WORDS = {
    "flat": "flat",
    "gable": "gable",
    "gabled": "gable",
    "pitched": "gable",
    "peaked": "gable",
    "hip": "hip",
    "hipped": "hip",
    "dome": "dome",
    "domed": "dome",
    "slanted": "gable",
    "sloped": "gable",
}
_SIZE_WORDS = {
    "big": "large",
    "large": "large",
    "huge": "large",
    "long": "large",
    "small": "small",
    "little": "small",
    "tiny": "small",
    "tall": "tall",
    "short": "small",
    "wide": "large",
}
_SHAPE_WORDS = {
    "square": "square",
    "rectangular": "rectangular",
    "round": "round",
    "circular": "round",
    "boxy": "rectangular",
    "l-shaped": "l_shaped",
    "triangular": "triangular",
    "oval": "round",
}

_DIR_WORDS = ("north", "south", "east", "west", "northeast", "northwest", "southeast", "southwest")
_SIDE_RE = re.compile(r"\b(?:on|to|at)\s+(?:its|the|their)\s+(north|south|east|west|northeast|"
                      r"northwest|southeast|southwest)(?:ern)?\s+side\b(?!\s+of)")
# Relation phrases (longest first) -> relation key of `records.Anchor.relation`.
_RELATIONS: tuple[tuple[str, str], ...] = (
    ("across the street from", "across_from"),
    ("across the road from", "across_from"),
    ("on the other side of", "across_from"),
    ("to the north of", "north_of"),
    ("to the south of", "south_of"),
    ("to the east of", "east_of"),
    ("to the west of", "west_of"),
    ("to the northeast of", "northeast_of"),
    ("to the northwest of", "northwest_of"),
    ("to the southeast of", "southeast_of"),
    ("to the southwest of", "southwest_of"),
    *((f"{pre} {d}{ern} side of", f"{d}_of") for d in _DIR_WORDS for ern in ("", "ern")
      for pre in ("on the", "at the", "to the", "the", "on")),
    ("north of", "north_of"),
    ("south of", "south_of"),
    ("east of", "east_of"),
    ("west of", "west_of"),
    ("northeast of", "northeast_of"),
    ("northwest of", "northwest_of"),
    ("southeast of", "southeast_of"),
    ("southwest of", "southwest_of"),
    ("in the parking lot of", "inside"),
    ("in the car park of", "inside"),
    ("at the end of", "at_end_of"),
    ("at the corner of", "at_corner_of"),
    ("on the corner of", "at_corner_of"),
    ("on top of", "on_top_of"),
    ("on the roof of", "on_top_of"),
    ("in front of", "in_front_of"),
    ("in between", "between"),
    ("next to", "next_to"),
    ("adjacent to", "next_to"),
    # Distance hedges: all mean "near" ("not far from X", "a short walk from X").
    ("not far from", "near"),
    ("not too far from", "near"),
    ("not very far from", "near"),
    ("a short walk from", "near"),
    ("a short distance from", "near"),
    ("a few steps from", "near"),
    ("a stone's throw from", "near"),
    ("within walking distance of", "near"),
    ("in the vicinity of", "near"),
    ("in the neighbourhood of", "near"),
    ("in the neighborhood of", "near"),
    ("close by", "near"),
    ("closeby", "near"),
    ("near by", "near"),
    ("close to", "near"),
    ("near to", "near"),
    ("across from", "across_from"),
    ("opposite", "across_from"),
    ("beside", "next_to"),
    ("besides", "next_to"),
    ("alongside", "along"),
    ("along", "along"),
    ("behind", "behind"),
    ("between", "between"),
    ("inside", "inside"),
    ("within", "inside"),
    ("near", "near"),
    ("nearby", "near"),
    ("by", "next_to"),
    ("beneath", "under"),
    ("under", "under"),
    ("off", "along"),
    ("on", "on"),
    ("in", "inside"),
    ("at", "at"),
    ("facing", "facing"),
    ("towards", "near"),
    ("toward", "near"),
    ("outside", "near"),
    ("around", "near"),
    ("surrounded by", "inside"),
)
_RELATION_RE = re.compile(
    r"\b("
    + "|".join(re.escape(p) for p, _ in sorted(_RELATIONS, key=lambda t: -len(t[0])))
    + r")\b"
)
_RELATION_KEY = dict(_RELATIONS)

# Generic words that end a noun phrase or carry no anchor content.
_STOP = {
    "a",
    "an",
    "the",
    "this",
    "that",
    "these",
    "those",
    "my",
    "your",
    "its",
    "it",
    "his",
    "her",
    "their",
    "our",
    "of",
    "and",
    "or",
    "with",
    "which",
    "who",
    "is",
    "are",
    "was",
    "were",
    "be",
    "there",
    "here",
    "to",
    "from",
    "for",
    "one",
    "two",
    "three",
    "another",
    "other",
    "some",
    "any",
    "find",
    "look",
    "search",
    "locate",
    "go",
    "fly",
    "please",
    "parked",
    "located",
    "sitting",
    "standing",
    "situated",
    "right",
    "left",
    "side",
    "part",
    "area",
    "section",
    "edge",
    "middle",
    "row",
    "lane",
    "spot",
    "space",
    "spots",
    "end",
    "corner",
    "top",
    "bottom",
    "front",
    "back",
    "first",
    "second",
    "third",
    "last",
    "far",
    "near",
    "very",
    "just",
    "directly",
    "also",
    "has",
    "have",
    "had",
    "toward",
    "towards",
}
_NAMED_SUFFIX = {
    "road",
    "street",
    "st",
    "drive",
    "lane",
    "avenue",
    "ave",
    "way",
    "close",
    "place",
    "crescent",
    "terrace",
    "gardens",
    "court",
    "hill",
    "row",
    "walk",
    "grove",
    "park",
    "square",
    "parade",
    "causeway",
    "bridge",
    "building",
    "hotel",
    "centre",
    "center",
    "college",
    "school",
    "church",
    "station",
    "hall",
    "house",
    "tower",
    "suite",
    "market",
    "library",
    "museum",
    "hospital",
}
_VEHICLE_CUES = ("parked", "driving", "facing the", "headlights", "windshield", "tail lights")
_DETERMINERS = {"a", "an", "the", "my", "this", "that", "another", "one", "its", "their", "your"}


def canonical_colour(word: str) -> str:
    """A colour word -> the lexicon's palette or family name (the word itself if unknown)."""
    return lexicon.canonical_colour(word) or word.lower()


# --------------------------------------------------------------------------------------------
# Parsing
# --------------------------------------------------------------------------------------------
_TOKEN_RE = re.compile(r"[^\W\d_][\w'\-]*|\d+|[.,;:!?()]")  # unicode letters (päärautatieasema)


@dataclass
class _Tok:
    text: str  # original spelling
    low: str
    start: int


@dataclass
class ParsedAnchor:
    phrase: str
    relation: str
    named: bool
    head_class: str | None = None  # SWS class of the anchor's head noun, if generic
    head_subtype: str | None = None
    vehicle: bool = False  # a neighbouring vehicle ("between a white car and ..."): visual context
    second: ParsedAnchor | None = None  # the other object of "between A and B" / "across B from A"


@dataclass
class Parse:
    """Everything the rules found; `to_interpretation` makes the shared record of it."""

    target: str = ""
    target_class: str | None = None
    target_subtype: str | None = None
    attributes: dict[str, str] = field(default_factory=dict)
    colour_options: tuple[str, ...] = ()
    anchors: list[ParsedAnchor] = field(default_factory=list)
    context: list[str] = field(default_factory=list)  # visual context phrases (neighbour vehicles)
    readings: list[str] = field(default_factory=list)

    @property
    def in_prior(self) -> bool:
        return self.target_class != "vehicle"

    @property
    def parsed(self) -> bool:
        """The bench criterion: a target class plus at least one anchor or attribute."""
        return self.target_class is not None and bool(self.anchors or self.attributes)


def _tokens(text: str) -> list[_Tok]:
    return [_Tok(m.group(0), m.group(0).lower(), m.start()) for m in _TOKEN_RE.finditer(text)]


def _normalise(text: str) -> str:
    t = text.replace("/", " or ").replace("&", " and ").replace("\u2019", "'")
    t = re.sub(r"(?<=[a-z])\.(?=[A-Za-z])", ". ", t)  # "lot.in the" -> "lot. in the"
    t = re.sub(r"\bcar park\b", "carpark", t, flags=re.I)
    t = re.sub(r"\bparking (lot|area|garage|deck|structure)\b", r"parking", t, flags=re.I)
    return re.sub(r"\s+", " ", t).strip()


def _object_word(low: str) -> tuple[str, str | None] | None:
    """(class, subtype) of an object noun, vehicles first."""
    if low in _VEHICLE_WORDS:
        return ("vehicle", _VEHICLE_WORDS[low])
    if low in _LEX_VEHICLES:
        return ("vehicle", _LEX_VEHICLES[low])
    if low in _PRIOR_WORDS:
        return _PRIOR_WORDS[low]
    if low.endswith("s") and low[:-1] in _PRIOR_WORDS:
        return _PRIOR_WORDS[low[:-1]]
    return None


def _is_colour(low: str) -> bool:
    return low in _COLOUR_WORDS


def _clause_end(toks: list[_Tok], i: int, rel_starts: frozenset[int] = frozenset()) -> int:
    """Index of the first token after i that ends a phrase (punctuation, relation, clause word)."""
    j = i
    while j < len(toks):
        t = toks[j]
        if _abbreviation_dot(toks, j):
            j += 1
            continue  # "C.Hóspedes Miguel Bombarda": an initial, not the end of a sentence
        if t.low in {
            ".",
            ",",
            ";",
            ":",
            "!",
            "?",
            "(",
            ")",
            "which",
            "that",
            "who",
            "where",
            "while",
            "but",
            "with",
            "there",
            "it",
            "is",
            "are",
            "and",
            "facing",
        }:
            # "and" ends a phrase unless it joins two names ("Beche Street and ..."): keep simple.
            return j
        if j > i and (j in rel_starts or _RELATION_RE.fullmatch(t.low)):
            return j
        j += 1
    return j


def _abbreviation_dot(toks: list[_Tok], j: int) -> bool:
    """A "." glued between a one-letter capital and the next word ("C.Hóspedes", "S.Bento")."""
    if toks[j].low != "." or j == 0 or j + 1 >= len(toks):
        return False
    prev, nxt = toks[j - 1], toks[j + 1]
    return (len(prev.text) == 1 and prev.text.isupper() and prev.start + 1 == toks[j].start
            and nxt.start == toks[j].start + 1 and nxt.text[:1].isupper())


def _is_det(w: _Tok) -> bool:
    """A determiner; a capitalised "One" is a name ("One Stop building")."""
    return w.low in _DETERMINERS and not (w.low == "one" and w.text[:1].isupper())


def _noun_phrase(toks: list[_Tok], start: int, text: str,
                 rel_starts: frozenset[int] = frozenset()) -> tuple[str, int, bool, tuple | None]:
    """The noun phrase at `start`: (phrase, end index, named?, (class, subtype) of its head)."""
    end = _clause_end(toks, start, rel_starts)
    words = toks[start:end]
    # Drop leading determiners ("One" in "One Stop building" is a name, not a determiner).
    while words and _is_det(words[0]):
        words = words[1:]
    if not words:
        return "", end, False, None
    # "the parking lot of the One Stop building", "third lane from the X": keep the named part and
    # remember the head noun before it as the anchor's via-class.
    via = None
    for k in range(len(words) - 1, 0, -1):
        if words[k].low in {"of", "from"}:
            rest = [w for w in words[k + 1 :] if not _is_det(w)]
            if rest and any(w.text[:1].isupper() or w.low in _NAMED_SUFFIX for w in rest):
                for w in words[:k]:
                    via = _object_word(w.low) or via
                words = rest
                break
    while words and (words[0].low in {"of", "from"} or _is_det(words[0])):
        words = words[1:]
    if not words:
        return "", end, False, None
    phrase = " ".join(w.text for w in words)
    if any(w.low == "." for w in words):  # keep an initial's spelling: "C.Hóspedes ..."
        phrase = text[words[0].start:words[-1].start + len(words[-1].text)]
    caps = [w for w in words if w.text[:1].isupper() and not _is_det(w)]
    suffix_named = any(w.low in _NAMED_SUFFIX for w in words) and any(
        w.low not in _STOP and _object_word(w.low) is None and not _is_colour(w.low) for w in words
    )
    named = bool(caps) or suffix_named
    head = None
    for w in reversed(words):
        ow = _object_word(w.low)
        if ow is not None:
            head = ow
            break
    if via is not None and via[0] == "parking":
        head = ("parking_of", head[0] if head else None)  # the parking of a named place
    return phrase, end, named, head


_VEHICLE_PLACES = ("parking", "road", "plaza")
_SOUGHT_VERBS = (("take", "me", "to"), ("bring", "me", "to"), ("fly", "to"), ("go", "to"),
                 ("head", "to"), ("find",), ("locate",), ("show", "me"), ("search", "for"),
                 ("look", "for"), ("looking", "for"))
_SOUGHT_DETS = {"that", "this", "the", "said"}


def _sought_index(toks: list[_Tok], first: int | None) -> int | None:
    """The object noun a request after the first mention names, when it differs from the first
    noun: "...; take me to that parking area", "...; find the pool". Only a definite reference
    ("that X", "the X") in a clause after the first noun counts, so "Find the red car in the lot"
    keeps the car."""
    if first is None:
        return None
    first_cls = _object_word(toks[first].low)
    found: int | None = None
    for i in range(first + 1, len(toks)):
        for verb in _SOUGHT_VERBS:
            n = len(verb)
            if tuple(t.low for t in toks[i:i + n]) != verb:
                continue
            k = i + n
            if k >= len(toks) or toks[k].low not in _SOUGHT_DETS:
                continue
            # The head noun of the referring phrase: the last object noun before the clause ends.
            head = None
            for j in range(k + 1, min(len(toks), k + 5)):
                if toks[j].low in {".", ",", ";", ":", "!", "?"} or _RELATION_RE.fullmatch(
                        toks[j].low):
                    break
                if _object_word(toks[j].low) is not None:
                    head = j
            if head is not None and _object_word(toks[head].low) != first_cls:
                found = head
    return found


def parse_instruction(text: str) -> Parse:
    """Rule-based reading of one instruction. Never raises on free text."""
    norm = _normalise(text)
    toks = _tokens(norm)
    p = Parse()
    if not toks:
        return p
    # --- target: the first object noun, with the modifiers right before it ---------------------
    tgt_i: int | None = None
    for i, t in enumerate(toks):
        ow = _object_word(t.low)
        if ow is None:
            continue
        # "parking" as a modifier ("parking space") is not the target; nor is "lot" alone after it.
        if (
            t.low == "parking"
            and i + 1 < len(toks)
            and toks[i + 1].low in {"space", "spot", "spots"}
        ):
            continue
        prev = toks[i - 1].low if i else ""
        if prev in {"of", "from"} and ow[0] not in ("vehicle",):
            continue  # "the roof of the building ..." -> the target comes earlier/later
        tgt_i = i
        p.target_class, p.target_subtype = ow
        break
    # "There is a black SUV in a parking area near X; take me to that parking area": a later
    # request names what is sought; the object mentioned first is a distinguishing feature.
    sought = _sought_index(toks, tgt_i)
    if sought is not None:
        tgt_i = sought
        p.target_class, p.target_subtype = _object_word(toks[sought].low)  # type: ignore[misc]
    if tgt_i is None and any(c in norm.lower() for c in _VEHICLE_CUES):
        p.target_class, p.target_subtype = "vehicle", None  # "A black cat parked ..." (typo)
        for i, t in enumerate(toks):
            if i and _is_colour(toks[i - 1].low) and _object_word(t.low) is None:
                tgt_i = i
                break
    colours: list[str] = []
    if tgt_i is not None:
        j = tgt_i - 1
        mods: list[str] = []
        while (
            j >= 0
            and toks[j].low not in {".", ",", ";"}
            and not _RELATION_RE.fullmatch(toks[j].low)
            and toks[j].low not in _DETERMINERS
        ):
            mods.append(toks[j].low)
            j -= 1
        mods.reverse()
        merged: list[str] = []
        for m in mods:  # "dark blue", "light grey": one colour phrase when the lexicon has it
            if merged and merged[-1] in {"dark", "light"} and f"{merged[-1]} {m}" in _COLOUR_WORDS:
                merged[-1] = f"{merged[-1]} {m}"
            else:
                merged.append(m)
        for m in merged:
            if _is_colour(m):
                c = canonical_colour(m)
                if c not in colours:
                    colours.append(c)
            elif m in _SIZE_WORDS:
                p.attributes["size"] = _SIZE_WORDS[m]
            elif m in _SHAPE_WORDS:
                p.attributes["shape"] = _SHAPE_WORDS[m]
            elif m in _ROOF_SHAPE_WORDS and p.target_class != "vehicle":
                p.attributes["roof_shape"] = _ROOF_SHAPE_WORDS[m]
        p.target = " ".join([*mods, toks[tgt_i].low]).strip()
    if p.target_class == "vehicle":
        sub = p.target_subtype
        if sub and sub != "car" and sub in lexicon.VEHICLE_TYPES:
            p.attributes["vehicle_type"] = sub
    # "colour X" after the target: "a car, dark blue in colour", "with a red roof".
    low = norm.lower()
    m = p.target_class != "vehicle" and re.search(
        r"\b(?:with|has|having)\s+(?:an?\s+|the\s+)?((?:\w+\s+){0,2})roofs?\b", low
    )
    if m:
        for w in m.group(1).split():
            if _is_colour(w):
                p.attributes["roof_colour"] = canonical_colour(w)
            elif w in _ROOF_SHAPE_WORDS:
                p.attributes["roof_shape"] = _ROOF_SHAPE_WORDS[w]
    # The roof stated in a clause of its own: "the one whose roof is grey and gable",
    # "Its roof is green".
    for m in re.finditer(r"\broofs?\s+(?:is|are|looks|appears)\s+((?:[\w\-]+\s*(?:,|and|or)?\s*)"
                         r"{1,4})", low) if p.target_class not in (None, "vehicle") else ():
        for w in re.findall(r"[\w\-]+", m.group(1)):
            if w in {"and", "or", "a", "an", "the", "very", "quite"}:
                continue
            if _is_colour(w):
                p.attributes.setdefault("roof_colour", canonical_colour(w))
            elif w in _ROOF_SHAPE_WORDS:
                p.attributes.setdefault("roof_shape", _ROOF_SHAPE_WORDS[w])
            else:
                break
    for m in re.finditer(r"\b(\w+)\s+(?:in colou?r|colou?red)\b", low):
        if not colours and _is_colour(m.group(1)):
            colours.append(canonical_colour(m.group(1)))
    if colours:
        p.colour_options = tuple(colours)
        key = "colour" if p.target_class == "vehicle" or p.target_class is None else "roof_colour"
        p.attributes.setdefault(key, colours[0])
        if len(colours) > 1:
            p.readings.extend(f"{key}={c}" for c in colours)
    # --- anchors: relation phrase + noun phrase --------------------------------------------------
    starts = {t.start: k for k, t in enumerate(toks)}
    seen: set[str] = set()
    seen_rel: set[tuple[str, str]] = set()
    rel_starts = frozenset(starts[m.start()] for m in _RELATION_RE.finditer(low)
                           if m.start() in starts)
    for m in _RELATION_RE.finditer(low):
        k = starts.get(m.start())
        if k is None:
            continue
        rel = _RELATION_KEY[m.group(1)]
        n_words = len(m.group(1).split())
        phrase, _end, named, head = _noun_phrase(toks, k + n_words, norm, rel_starts)
        if not phrase or (phrase.lower(), rel) in seen_rel or phrase.lower() in {"it", "them"}:
            continue
        words = [w for w in phrase.lower().split() if w not in _STOP]
        if not words:
            continue
        # A relation before the target's own noun ("Next to the school, a red car") still counts;
        # a generic phrase equal to the target itself does not.
        before_target = tgt_i is not None and toks[tgt_i].start >= m.start() + len(m.group(0))
        if before_target and not named and head is not None and (
                p.target_class, p.target_subtype) == head:
            continue
        if rel in ("on", "at") and head is not None and head[0] == "road":
            rel = "along"
        if head is not None and head[0] == "vehicle":
            p.context.append(f"{m.group(1)} {phrase}")
            seen.add(phrase.lower())
            continue
        if not named and head is None:
            continue  # "on the middle lane", "in colour": nothing the map can resolve
        seen.add(phrase.lower())
        seen_rel.add((phrase.lower(), rel))
        if head is not None and head[0] == "parking_of":
            p.anchors.append(
                ParsedAnchor(
                    phrase=phrase, relation="in_parking_of", named=named, head_class=head[1]
                )
            )
            continue
        p.anchors.append(
            ParsedAnchor(
                phrase=phrase,
                relation=_norm_relation(rel, head),
                named=named,
                head_class=None if head is None else head[0],
                head_subtype=None if head is None else head[1],
            )
        )
    # Named places mentioned without a relation word ("There is Holford drive to the left").
    for m in re.finditer(
        r"((?:[A-Z][\w'\-]+\s+){1,3})(Road|Street|Drive|Lane|Avenue|Way|Close|"
        r"Place|Crescent|Terrace|Causeway|Square|Hotel|Building)\b",
        norm,
    ):
        phrase = (m.group(1) + m.group(2)).strip()
        phrase = re.sub(r"^(?:The|A|An|There|It|In|On|At|Is)\s+", "", phrase)
        if phrase.lower() not in seen and not any(phrase.lower() in s for s in seen):
            seen.add(phrase.lower())
            p.anchors.append(
                ParsedAnchor(
                    phrase=phrase,
                    relation="near",
                    named=True,
                    head_class="road"
                    if m.group(2).lower()
                    in {
                        "road",
                        "street",
                        "drive",
                        "lane",
                        "avenue",
                        "way",
                        "close",
                        "crescent",
                        "terrace",
                        "causeway",
                    }
                    else None,
                )
            )
    # "next to X, on its east side": the side qualifies the anchor named before it.
    for m in _SIDE_RE.finditer(low):
        before = [a for a in p.anchors if low.find(a.phrase.lower()) < m.start()]
        if before:
            a = before[-1]
            p.anchors.append(ParsedAnchor(phrase=a.phrase, relation=f"{m.group(1)}_of",
                                          named=a.named, head_class=a.head_class,
                                          head_subtype=a.head_subtype))
    # A vehicle mentioned with a place where vehicles stand ("the parking area with the beige
    # SUV", "There is a black SUV in a parking area ...; take me to that parking area") is a
    # feature of it: perception should find the vehicle in it. A car "in front of" a building
    # stands outside its footprint, so buildings get no such feature.
    if p.target_class in _VEHICLE_PLACES:
        feature = _vehicle_feature(toks, tgt_i, p.context)
        if feature:
            p.attributes["contains"] = feature
    if p.context:
        p.attributes["context"] = "; ".join(p.context[:3])
    for a in p.anchors:
        if a.relation in ("in_front_of", "behind", "facing"):
            # No absolute frame from above: read it as next to, or as near (two readings).
            p.readings.append(f"{a.relation}({a.phrase})=next_to")
            p.readings.append(f"{a.relation}({a.phrase})=near")
    return p


def _vehicle_feature(toks: list[_Tok], tgt_i: int | None, context: list[str]) -> str | None:
    """The concept ("beige suv", "red car") of the first vehicle mentioned besides the target,
    unless it is a neighbour stated as visual context ("between a white car and ...")."""
    for i, t in enumerate(toks):
        ow = _object_word(t.low)
        if i == tgt_i or ow is None or ow[0] != "vehicle":
            continue
        if any(t.low in c.split() for c in context):
            continue
        if i and t.text[:1].isupper() and not t.text.isupper() and (
                toks[i - 1].text[:1].isupper() or toks[i - 1].low == "."):
            continue  # part of a name ("W. D. M. Cars building")
        vt = ow[1] if ow[1] in lexicon.VEHICLE_TYPES else "car"
        colour = None
        j = i - 1
        while j >= 0 and toks[j].low not in _DETERMINERS and toks[j].low not in {".", ",", ";"}:
            w = toks[j].low
            two = f"{toks[j - 1].low} {w}" if j else ""
            if two in _COLOUR_WORDS:
                colour = canonical_colour(two)
                break
            if _is_colour(w):
                colour = canonical_colour(w)
                break
            j -= 1
        return f"{colour} {vt}" if colour else vt
    return None


def _norm_relation(rel: str, head: tuple[str, str | None] | None) -> str:
    if rel == "on" and head is not None and head[0] in ("building", "parking"):
        return "on_top_of"
    if rel == "on":
        return "along" if head is not None and head[0] == "road" else "near"
    if rel == "at":
        return "inside" if head is not None and head[0] in ("parking", "park", "plaza") else "near"
    return rel


def concepts_for(p: Parse) -> tuple[str, ...]:
    """Short segmentation concepts: the target with its colour and type, and its context."""
    out: list[str] = []
    if p.target_class == "vehicle":
        vt = p.attributes.get("vehicle_type") or "car"
        for c in p.colour_options or (
            (p.attributes["colour"],) if "colour" in p.attributes else ()
        ):
            out.append(f"{c} {vt}")
        out.append(vt)
        if any(a.head_class == "parking" or a.relation == "in_parking_of" for a in p.anchors):
            out.append("parking lot")
    elif p.target_class is not None:
        noun = {
            "building": "building",
            "place_of_worship": "building",
            "school": "building",
            "shop": "building",
            "swimming_pool": "pool",
            "parking": "parking lot",
            "tree": "tree",
            "pitch": "court",
            "water": "water",
            "park": "grass",
        }.get(p.target_class, p.target_class.replace("_", " "))
        if "contains" in p.attributes:
            out.append(p.attributes["contains"])
        if "roof_colour" in p.attributes:
            out.append(f"{p.attributes['roof_colour']} roof")
        if "roof_shape" in p.attributes:
            out.append(f"{p.attributes['roof_shape']} roof")
        out.append(noun)
    seen: list[str] = []
    for c in out:
        if c not in seen:
            seen.append(c)
    return tuple(seen)


def interpret(text: str, *, seed: int = 0) -> tuple[Interpretation, Parse]:
    """The Interpretation record (anchors not yet grounded) and the raw parse.

    The seed picks which alternative reading leads (e.g. which of two colours), deterministically.
    """
    p = parse_instruction(text)
    attrs = dict(p.attributes)
    readings = list(p.readings)
    if len(p.colour_options) > 1:
        key = "colour" if "colour" in attrs else "roof_colour"
        attrs[key] = p.colour_options[seed % len(p.colour_options)]
    anchors = tuple(Anchor(phrase=a.phrase, relation=a.relation) for a in p.anchors)
    interp = Interpretation(
        target=p.target or (text.strip()[:60] if text.strip() else "?"),
        target_class=p.target_class,
        target_subtype=p.target_subtype,
        attributes=attrs,
        anchors=anchors,
        readings=tuple(readings),
        concepts=concepts_for(p),
        in_prior=p.in_prior,
    )
    return interp, p


def _parsed_anchor(a: Anchor) -> ParsedAnchor:
    return ParsedAnchor(phrase=a.phrase, relation=a.relation or "near", named=a.named,
                        head_class=a.cls, head_subtype=a.subtype,
                        second=None if a.second is None else _parsed_anchor(a.second))


def parse_from_interpretation(interp: Interpretation) -> Parse:
    """The Parse grounding consumes, rebuilt from any backend's reading (`agents.interpreter`)."""
    return Parse(target=interp.target, target_class=interp.target_class,
                 target_subtype=interp.target_subtype, attributes=dict(interp.attributes),
                 colour_options=tuple(c for c in (interp.attributes.get("colour"),) if c),
                 anchors=[_parsed_anchor(a) for a in interp.anchors],
                 readings=list(interp.readings))
