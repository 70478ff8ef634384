"""The target's attributes from every word said of it (paper §III-C): its modifiers (a picked
member's own), what follows its head, what a copula restates it as, its clauses, its "with"
phrases and its verbless fragments. Apart from `heuristic_interpret` as a stage of its own: the
target found, what is said of it."""

from __future__ import annotations

from worlds_flow.agents.reading import attributes as A
from worlds_flow.agents.reading import predicated as P
from worlds_flow.agents.reading import surfaces as S
from worlds_flow.agents.reading.colours_said_apart import colour_it_is_in
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.held_members import member_kind
from worlds_flow.agents.reading.picks import (
    member_words,
    one_beyond_the_group,
    pick_words,
    picks_one,
)
from worlds_flow.agents.reading.sentence import Structure, restates_ground
from worlds_flow.agents.reading.sport_fields import sport_field_class
from worlds_flow.agents.reading.storeys import elided_levels
from worlds_flow.agents.reading.subject_predicates import predicate_past_the_subject

BUILT_KINDS = {"building", "place_of_worship", "school", "shop"}  # classes of one building


def read_target_attrs(st: Structure, t: Mention, cls: str | None, subtype: str | None, *,
                      vehicle: bool) -> tuple[A.Attrs, str | None, str | None]:
    """The target's attributes, the first said of each winning, with its class and subtype as
    the words refine them (a pick's use: "the nine-storey commercial one"; a copula about a
    "ground" or an "area": "this area is the footpath")."""
    picked = t.plural and picks_one(st)
    # ("two white cars ..., then a 3rd one which is silver": the group's words are not its own)
    own = [] if one_beyond_the_group(st) else member_words(t.mods) if picked else t.mods
    attrs = A.from_words(own, vehicle=vehicle)
    if picked:
        # "Of the buildings along X, the nine-storey commercial one": what the pick's
        # words say (its storeys, its use) is the picked member's
        mods = pick_words(st)
        attrs.merge(A.from_words(mods, vehicle=vehicle))
        use = next((u for w in mods if (u := member_kind(w, t.head)) is not None), None)
        if use is not None and use[0] == t.cls and subtype is None:
            subtype = use[1]
    attrs.merge(A.from_words(st.post_words, vehicle=vehicle, post=True))
    attrs.merge(P.appositive_attrs(st.post_words))
    for m in st.copula:
        said = A.from_words(m.mods, vehicle=vehicle)
        if not restates_ground(m, t) and not {m.cls, t.cls} <= BUILT_KINDS:
            # "It is a large block": its size, not another thing's colour ("The chapel is a
            # small grey building": a building's kind names the same building)
            said.colours, said.colour_options = [], []
        attrs.merge(said)
        if t.head in ("ground", "area") and m.cls not in (None, "vehicle", t.cls):
            cls, subtype = m.cls, m.subtype  # "this area is the footpath"
            attrs.merge(A.from_words(m.mods, vehicle=vehicle))
        if vehicle and m.vehicle and subtype is None and m.subtype is not None:
            subtype = m.subtype  # "the longest vehicle ..., a white minibus"
    for words in st.target_clauses[1:]:
        attrs.merge(A.from_words(words, vehicle=vehicle, post=True))
    for words in st.target_clauses:
        if not vehicle:
            attrs.merge(S.surface_predicate(words, t.head))
            attrs.merge(S.built_of(words))
    for words in st.with_words:
        attrs.merge(A.from_words(words, vehicle=vehicle, post=True))
        if not vehicle:  # "with roof of tiles red"
            attrs.merge(P.appositive_attrs(words[1:]))
    if not vehicle and attrs.levels is None:
        attrs.levels = elided_levels([st.post_words, *st.target_clauses])
    for words in st.target_clauses:
        attrs.merge(P.predicate_attrs(words, vehicle=vehicle, head=t.head,
                                      plural=t.plural or (t.number or 1) > 1))
    opening = next((sp for sp in st.sentences if any(m is t for m in sp.mentions)), None)
    if opening is not None:  # "A trailer, which was left beside X, is silver-grey"
        attrs.merge(predicate_past_the_subject(opening, t))
    for words in st.target_clauses:
        attrs.merge(P.fragment_attrs(words, vehicle=vehicle))
    if vehicle and not attrs.colours:
        for words in st.target_clauses[:1]:
            attrs.merge(colour_it_is_in(words, t.head))  # "a seven-seater in dark navy"
    if vehicle and not attrs.colours:
        parts = [c for w in st.target_clauses for c in S.vehicle_part_colours(w)]
        attrs.colours = list(dict.fromkeys(parts))
    cls, subtype = sport_field_class(st, t, cls, subtype)  # "the field in X Park": a pitch
    return attrs, cls, subtype
