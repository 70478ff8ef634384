"""Interpret (heuristic backend): a small grammar that reads the structure of a description
(paper §III-C), offline and deterministic.

The pipeline (package `worlds_flow.agents.reading`), each stage testable on its own:

1. `tokens`: normalise (apostrophes, "blue/gray", glued periods, typos of function words) and
   tokenise, keeping abbreviations ("St.", "W. D. M.") inside names; split sentences.
2. `mentions`: the noun phrases of each sentence — names (class words inside them stay part of
   the name: "Temple Place", "One Stop") and (`generics`) generic phrases with their head's SWS
   class.
3. `relations`: relation phrases, superlatives, bare sides ("to the left") and ordinals.
4. `structure`: the sought object (not the first noun: openers such as "On the north side of X,"
   are skipped, relation objects never are the target), each clause's subject, and every anchor
   with its relation (inverse where the anchor is the clause's subject: "It has a tree behind it").
5. `attributes`: the target's own colours (whole / roof / walls), size, shape, material, storeys.
   `predicated`: what its clauses and fragments say of it ("it is small and red").

This module turns that into the `Parse` grounding consumes and the shared `Interpretation`,
one anchor per object (`rementions`: a place said again is the anchor already read), with the
target's fall-backs (`picks`: a member picked from a group; `vehicles`: a vehicle
said later or cued by a verb).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from worlds_flow.agents.reading import attributes as A
from worlds_flow.agents.reading import predicated as P
from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.access import access_of
from worlds_flow.agents.reading.addresses import (
    address_class,
    afterthought_number,
    heading_address,
    house_of_the_plot,
    target_address,
)
from worlds_flow.agents.reading.anchor_brackets import anchor_brackets_dropped
from worlds_flow.agents.reading.colours_said_apart import closing_colour
from worlds_flow.agents.reading.faced_across import faced_across
from worlds_flow.agents.reading.faiths import faith_in, faith_of
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.heights import read_height
from worlds_flow.agents.reading.held_places import holding_verb_after, placing_the_holder
from worlds_flow.agents.reading.locality import locality_after
from worlds_flow.agents.reading.ordinals import GROUP_UNITS
from worlds_flow.agents.reading.owners import owned_by_a_whole
from worlds_flow.agents.reading.paving import GROUND_CLASSES, surface_of
from worlds_flow.agents.reading.picks import (
    compared_with_one,
    group_size,
    one_beyond_the_group,
    pick_words,
    picked_from_a_list,
    picked_number,
    picks_one,
)
from worlds_flow.agents.reading.prepasses import prepared
from worlds_flow.agents.reading.ratios import (
    extreme_against_a_lookalike,
    extreme_against_the_rest,
)
from worlds_flow.agents.reading.reach import anchor_reach
from worlds_flow.agents.reading.region import region_of
from worlds_flow.agents.reading.rementions import both_named, dedupe, phrase_key
from worlds_flow.agents.reading.sentence import (
    Found,
    SentenceParse,
    Structure,
    compared_extreme,
    norm_relation,
    pointed_back,
    restated_by_it,
)
from worlds_flow.agents.reading.street_addresses import address_street
from worlds_flow.agents.reading.structure import Reader
from worlds_flow.agents.reading.target_attributes import read_target_attrs
from worlds_flow.agents.reading.tokens import normalise, sentences, tokenise
from worlds_flow.agents.reading.vehicles import (
    vehicle_fallback,
    vehicle_feature,
    vehicle_said_later,
)
from worlds_flow.agents.reading.words import object_word
from worlds_flow.agents.reading.yardsticks import area_against
from worlds_flow.perception import lexicon
from worlds_flow.records import Anchor, Interpretation, Ordinal, Superlative

_SOUGHT = (("the", "target", "is"), ("target", "is"), ("take", "me", "to"),
           ("bring", "me", "to"), ("fly", "to"), ("go", "to"),
           ("head", "to"), ("find",), ("locate",), ("show", "me"), ("search", "for"),
           ("look", "for"), ("looking", "for"))
_VIEWER_RELATIONS = ("in_front_of", "behind", "facing", "left_of", "right_of")


def canonical_colour(word: str) -> str:
    """A colour word -> the lexicon's palette or family name (the word itself if unknown)."""
    return lexicon.canonical_colour(word) or word.lower()


def _object_word(low: str) -> tuple[str, str | None] | None:
    """(class, subtype) of an object noun (kept for the keyword baseline)."""
    return object_word(low)


@dataclass
class ParsedAnchor:
    phrase: str
    relation: str
    named: bool
    head_class: str | None = None  # SWS class of the anchor (its head noun / name head)
    head_subtype: str | None = None
    vehicle: bool = False  # a neighbouring vehicle ("between a white car and ..."): visual context
    second: ParsedAnchor | None = None  # the other object of "between A and B" / "across B from A"
    within_m: float | None = None  # "within 30 m of X", "off X Road": reach of near / along


@dataclass
class Parse:
    """Everything the rules found; `interpret` makes the shared record of it."""

    target: str = ""
    target_class: str | None = None
    target_subtype: str | None = None
    attributes: dict[str, str] = field(default_factory=dict)
    colour_options: tuple[str, ...] = ()
    anchors: list[ParsedAnchor] = field(default_factory=list)
    context: list[str] = field(default_factory=list)  # visual context (neighbour vehicles)
    readings: list[str] = field(default_factory=list)
    superlative: tuple[str, int | None] | None = None  # (kind, anchor index)
    among: int | None = None  # the group the superlative picks from, when stated ("of the two")
    target_name: str | None = None
    ordinals: list[Ordinal] = field(default_factory=list)
    count: int = 1

    @property
    def in_prior(self) -> bool:
        return self.target_class != "vehicle"

    @property
    def parsed(self) -> bool:
        """The old bench criterion: a target class plus at least one anchor or attribute."""
        return self.target_class is not None and bool(self.anchors or self.attributes)


# --------------------------------------------------------------------------------------------
# Anchors: convert (merged by `rementions`)
# --------------------------------------------------------------------------------------------
def _parsed(m: Mention, relation: str, second: Mention | None = None,
            within_m: float | None = None) -> ParsedAnchor:
    return ParsedAnchor(phrase=m.phrase, relation=relation, named=m.named, head_class=m.cls,
                        head_subtype=m.subtype, vehicle=m.vehicle,
                        second=None if second is None else _parsed(second, relation),
                        within_m=within_m)


# --------------------------------------------------------------------------------------------
# Target fall-backs
# --------------------------------------------------------------------------------------------
def _words_of_target(st: Structure, t: Mention) -> SentenceParse | None:
    """The sentence whose words hold the target's noun phrase, for what is read around those
    words (access, surface, faith). The sentence that places the target (`target_sent`) may be
    another ("X Island, right by Y. It's a paved square"), and its words are then not the
    target's: indexing them by the target's span reads the wrong words or runs off their end."""
    own = next((sp for sp in st.sentences if any(m is t for m in sp.mentions)), None)
    if own is None and 0 <= st.target_sent < len(st.sentences) and \
            t.end <= len(st.sentences[st.target_sent].toks):
        own = st.sentences[st.target_sent]  # a mention rebuilt from the placing sentence's
    return own


def _sought_override(st: Structure) -> Mention | None:
    """A later request naming what is sought ("...; take me to that parking area")."""
    t = st.target
    if t is None:
        return None
    for sp in st.sentences:
        low = [x.low for x in sp.toks]
        for i in range(len(low)):
            for verb in _SOUGHT:
                n = len(verb)
                if tuple(low[i:i + n]) != verb or i + n >= len(low):
                    continue
                m = next((x for x in sp.mentions if x.start == i + n), None)
                if m is not None and m.kind == "name" and m.cls is not None and \
                        m.cls != t.cls and i > t.end and sp is st.sentences[st.target_sent]:
                    # "Head down to the river and find Blackfriars Millennium Pier": the way
                    # there, then the object sought by its own name (its head says its class)
                    st.target_name = m
                    return Mention(m.start, m.end, "generic", m.phrase, m.cls, m.subtype, None,
                                   [], m.head)
                if low[i + n] not in ("that", "this", "the", "said"):
                    continue
                if m is not None and m.det in ("that", "this", "the") and pointed_back(
                        st.sentences, sp, m) is t:
                    continue  # "there's a soccer field, ..., find that field": the target
                    # ("... in a little fountain pool. Go to the pool itself": the one said)
                if m is not None and m.kind == "generic" and m is not t and (
                        m.cls != t.cls or m.subtype not in (None, t.subtype)):
                    return m  # another kind: a playground sought in a park said first
    return vehicle_said_later(st) or picked_from_a_list(st)



# --------------------------------------------------------------------------------------------
# The pipeline
# --------------------------------------------------------------------------------------------
def parse_instruction(text: str) -> Parse:
    """Rule-based reading of one instruction. Never raises on free text."""
    text, area = prepared(text)  # the raw text's passes (`prepasses`), in their order
    norm = normalise(text)
    st = Reader(norm, sentences(tokenise(norm))).read()
    p = Parse()
    t = first = st.target
    over = _sought_override(st)
    if over is not None:
        st.target = over
        t = over
    anchor_brackets_dropped(st)  # "from X (the one with nine storeys)": X's storeys
    attrs = A.Attrs()
    if t is None:
        fb = vehicle_fallback(norm, st)
        if fb is not None:
            p.target, cols = fb
            p.target_class = "vehicle"
            attrs.colours = cols
            for words in st.target_clauses[:1] if not cols else []:
                attrs.merge(closing_colour(words))  # "..., the fourth one from the left, black"
    else:
        p.target_class, p.target_subtype = t.cls, t.subtype
        p.target = " ".join([*t.mods, t.head]).strip()
        said_is = address_class(t, st.copula)
        if said_is is not None:  # "Number 9 on X. It's the car park there": a car park
            p.target_class, p.target_subtype = said_is.cls, said_is.subtype
            p.target = " ".join([*said_is.mods, said_is.head]).strip()
        if t.plural and not picks_one(st) and not one_beyond_the_group(st):
            p.count = max(2, t.number or 2)
    vehicle = p.target_class == "vehicle"
    if t is not None:
        attrs, p.target_class, p.target_subtype = read_target_attrs(
            st, t, p.target_class, p.target_subtype, vehicle=vehicle)
    p.attributes = A.to_dict(attrs, vehicle=vehicle)
    if area is not None and not vehicle:
        p.attributes["area"] = area
    if t is not None and not vehicle and (height := read_height(text)) is not None:
        p.attributes["height"] = height  # "a hundred-foot totem pole": height / est_height
    if not vehicle and (against := area_against(st)) is not None:  # "larger than X"
        # with figures too ("about 7,300 m2, a bit bigger than X") the figures give the size,
        # and X is still another object than the target (`grounding.yardsticks`)
        p.attributes["area_against"] = against
    words = _words_of_target(st, t) if t is not None else None
    access = access_of(words.toks, t.start, t.end) \
        if t is not None and words is not None and not vehicle else None
    if access is not None:  # "a private garden": access=private on the map
        p.attributes["access"] = access
    surface = surface_of(words.toks, t.start, t.end) \
        if t is not None and words is not None and p.target_class in GROUND_CLASSES else None
    if surface is not None:  # "car parks with asphalt surface": surface=asphalt on the map
        p.attributes["surface"] = surface
    own = st.sentences[st.target_sent] if st.sentences else None
    region = region_of(own.toks, t.end, {m.start for m in own.mentions}) \
        if t is not None and not vehicle and own is not None and \
        any(m is t for m in own.mentions) else None
    if region is not None:  # "... sit side by side up in the north-west": that part of the area
        p.attributes["region"] = region
    faith = faith_of(words.toks, t.start, t.end) \
        if t is not None and words is not None and p.target_class == "place_of_worship" else None
    if faith is None and p.target_class == "place_of_worship" and t is not None and \
            t.plural and picks_one(st):
        faith = faith_in(pick_words(st))  # "Two churches here: A and a Methodist one. I need
        # the Methodist one": the picked member's
    if faith is not None and p.target_subtype is None and not (
            st.target_name is not None and
            set(faith.split("_")) <= set(st.target_name.phrase.lower().split())):
        # "the synagogue", "the greek orthodox church": religion / denomination on the map (a
        # word of its name, "St Paul's Anglican Church", is the name's: the name decides)
        p.target_subtype = faith
    if attrs.colour_options:
        p.colour_options = tuple(attrs.colour_options)
        key = "colour" if "colour" in p.attributes else next(
            (k for k in ("roof_colour", "wall_colour") if k in p.attributes), "colour")
        p.readings.extend(f"{key}={c}" for c in attrs.colour_options)
    elif "colour" in p.attributes and " and " not in p.attributes["colour"]:
        p.colour_options = (p.attributes["colour"],)
    if vehicle and p.target_subtype and p.target_subtype != "car" and \
            p.target_subtype in lexicon.VEHICLE_TYPES:
        p.attributes["vehicle_type"] = p.target_subtype
    # --- anchors ----------------------------------------------------------------------------------
    said = restated_by_it(st.sentences, st.target_sent, t) if t is not None else None
    name = st.target_name or t
    town = locality_after(own, name) if name is not None and own is not None and any(
        (m.start, m.end, m.named) == (name.start, name.end, True) for m in own.mentions) else None
    if town is not None:  # "place de la liberation, beausoleil, on ...": the town it lies in
        st.anchors.append(Found(town, "inside"))
    found = [f for f in st.anchors if f.mention is not t and f.mention is not said]
    headed = heading_address(st, found) if t is not None and not vehicle else None
    if headed is not None:  # "Alphamarkt 3: four storeys of offices": its number and street
        p.attributes["address_street"] = headed[1]
        number: str | None = headed[0]
    else:
        number = (target_address(st, t, found) or afterthought_number(st.target_clauses)) \
            if t is not None and not vehicle else None
    if number is not None:  # "Number 9 on X", "the car park at number 9 on X"
        p.attributes["address"] = number
    if headed is None and t is not None and (street := address_street(st, found)) is not None:
        p.attributes["address_street"] = street  # "with a Max-Joseph-Str. address"
    elif t is not None and (house := house_of_the_plot(st, t, found)) is not None:
        found.insert(0, house)  # "Front garden; ...; number 31 X Road": that house's garden
    if over is not None:  # the sought object was first mentioned as a place of the vehicle
        found = [f for f in found if f.mention.named or f.mention.cls != t.cls]
        own_sent = st.sentences[st.target_sent]
        verb = None if first is None else holding_verb_after(own_sent.toks, first)
        has = verb is not None
        if verb is not None and verb > first.end:  # "the lawns beside X has a tree on it"
            found = placing_the_holder(found, own_sent.mentions, first, verb)
        if first is not None and not first.vehicle and (first.cls != t.cls or has):
            # "... you see a car park by the river, the target is the red van": it holds the van;
            # "X has one field and one playground, go to the playground": X holds what it has
            inside = has or t.vehicle and first.cls in ("parking", "road", "plaza")
            named = st.target_name  # "Elm Street, outside X. It's the red car": Elm Street holds it
            if named is not None and named.phrase == first.phrase:
                first = named
            found.insert(0, Found(first, norm_relation("inside", first, t) if inside else "near"))
    found = faced_across(both_named(dedupe(owned_by_a_whole(st, t, found), vehicle)), norm)
    p.anchors = [_parsed(f.mention, f.relation, f.second,
                         anchor_reach(st.sentences, f.mention, f.relation)) for f in found]
    p.context = list(dict.fromkeys(st.context))[:6]
    index = {id(f.mention): i for i, f in enumerate(found)}
    if st.superlative is not None:
        kind, ref = st.superlative
        at = None if ref is None else index.get(id(ref), next(
            # "between the X and the Y, the closer of the two to the X": the place said again
            # is the anchor already read (merged with it by `dedupe`)
            (i for i, f in enumerate(found)
             if phrase_key(f.mention.phrase) == phrase_key(ref.phrase)), None))
        p.superlative = (kind, at)
    elif attrs.superlative is not None:
        if not compared_with_one(st):  # "the smaller building behind it (the tower)": no pick
            p.superlative = (attrs.superlative, None)
    else:
        kind = next((k for w in st.target_clauses if (k := extreme_against_a_lookalike(w))),
                    None) or \
            next((k for w in st.target_clauses if (k := P.superlative_in(w))), None) or \
            next((k for w in st.target_clauses if (k := extreme_against_the_rest(w))), None)
        words = _words_of_target(st, t) if t is not None else None
        if kind is None and t is not None and words is not None:
            # "a bit smaller than the X car park": the smaller of the look-alikes
            kind = compared_extreme(words, t)
        if kind is not None:  # "the larger of the two", "pick the smaller one"
            p.superlative = (kind, None)
    if p.superlative is not None:
        # "Two white cars ...; find the one closer to X": one of them is sought ("... I want the
        # two closest to X": two of them)
        p.count = picked_number(st) or 1
        p.among = group_size(st.target) if p.count == 1 else None
    if st.target_name is not None and (over is None or over.phrase == st.target_name.phrase):
        # "the X school" is named "X"; so is the object a later request seeks by name
        p.target_name = re.sub(r"\s+(building|buildings|school|church|house|hotel|park)$", "",
                               st.target_name.phrase)
    for o, anchor in st.ordinals:
        if o.n < 1:
            continue
        p.ordinals.append(Ordinal(n=o.n, unit=o.unit, side=o.side,
                                  anchor=index.get(id(anchor)) if anchor is not None else None))
    places = [o for o, anchor in st.ordinals if o.n >= 1 and o.unit not in GROUP_UNITS and (
        anchor is None or index.get(id(anchor)) is None or o.rank)]
    if p.count > 1 and len(places) == 1:
        # "Of the row of towers ..., pick the second from the right", "the 2nd of the three
        # houses, counting from the church": one of them (a rank counted from a place too)
        p.count = 1
    if p.target_class in V.VEHICLE_PLACES and t is not None:
        feature = vehicle_feature(st, p.context)
        if feature:
            p.attributes["contains"] = feature
    if p.context:
        p.attributes["context"] = "; ".join(p.context[:3])
    for a in p.anchors:
        if a.relation in _VIEWER_RELATIONS:
            # No absolute frame from above: read it as next to, or as near (two readings).
            p.readings.append(f"{a.relation}({a.phrase})=next_to")
            p.readings.append(f"{a.relation}({a.phrase})=near")
    return p


def concepts_for(p: Parse) -> tuple[str, ...]:
    """Short segmentation concepts: the target with its colour and type, and its context."""
    out: list[str] = []
    if p.target_class == "vehicle":
        vt = p.attributes.get("vehicle_type") or "car"
        colours = p.colour_options or tuple(
            c for c in (p.attributes.get("colour", "").split(" and ")[0],) if c)
        for c in colours:
            out.append(f"{c} {vt}")
        out.append(vt)
        if any(a.head_class == "parking" or a.relation == "in_parking_of" for a in p.anchors):
            out.append("parking lot")
    elif p.target_class is not None:
        noun = {
            "building": "building", "place_of_worship": "building", "school": "building",
            "shop": "building", "swimming_pool": "pool", "parking": "parking lot",
            "tree": "tree", "pitch": "court", "water": "water", "park": "grass",
        }.get(p.target_class, p.target_class.replace("_", " "))
        if "contains" in p.attributes:
            out.append(p.attributes["contains"])
        roof = p.attributes.get("roof_colour") or p.attributes.get("colour")
        if roof:
            out.append(f"{roof.split(' and ')[0]} roof")
        if "roof_shape" in p.attributes:
            out.append(f"{p.attributes['roof_shape']} roof")
        out.append(noun)
    return tuple(dict.fromkeys(out))


def _anchor_record(a: ParsedAnchor) -> Anchor:
    return Anchor(phrase=a.phrase, relation=a.relation, named=a.named, cls=a.head_class,
                  subtype=a.head_subtype, within_m=a.within_m,
                  second=None if a.second is None else _anchor_record(a.second))


def interpret(text: str, *, seed: int = 0) -> tuple[Interpretation, Parse]:
    """The Interpretation record (anchors not yet grounded) and the raw parse.

    The seed picks which alternative reading leads (e.g. which of two colours), deterministically.
    """
    p = parse_instruction(text)
    attrs = dict(p.attributes)
    if len(p.colour_options) > 1:
        key = next((k for k in ("colour", "roof_colour", "wall_colour") if k in attrs), "colour")
        attrs[key] = p.colour_options[seed % len(p.colour_options)]
    sup = None
    if p.superlative is not None:
        sup = Superlative(kind=p.superlative[0], anchor=p.superlative[1], among=p.among)
    interp = Interpretation(
        target=p.target or (text.strip()[:60] if text.strip() else "?"),
        target_class=p.target_class,
        target_subtype=p.target_subtype,
        target_name=p.target_name,
        attributes=attrs,
        anchors=tuple(_anchor_record(a) for a in p.anchors),
        readings=tuple(p.readings),
        concepts=concepts_for(p),
        in_prior=p.in_prior,
        superlative=sup,
        ordinals=tuple(p.ordinals),
        count=p.count,
    )
    return interp, p


def _parsed_anchor(a: Anchor) -> ParsedAnchor:
    return ParsedAnchor(phrase=a.phrase, relation=a.relation or "near", named=a.named,
                        head_class=a.cls, head_subtype=a.subtype, within_m=a.within_m,
                        second=None if a.second is None else _parsed_anchor(a.second))


def parse_from_interpretation(interp: Interpretation) -> Parse:
    """The Parse grounding consumes, rebuilt from any backend's reading (`agents.interpreter`)."""
    sup = None if interp.superlative is None else (interp.superlative.kind,
                                                   interp.superlative.anchor)
    return Parse(target=interp.target, target_class=interp.target_class,
                 target_subtype=interp.target_subtype, target_name=interp.target_name,
                 attributes=dict(interp.attributes),
                 colour_options=tuple(c for c in (interp.attributes.get("colour"),) if c),
                 anchors=[_parsed_anchor(a) for a in interp.anchors],
                 readings=list(interp.readings), superlative=sup,
                 among=None if interp.superlative is None else interp.superlative.among,
                 ordinals=list(interp.ordinals), count=interp.count)
