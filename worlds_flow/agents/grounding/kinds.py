"""What the map says an object is: its uses, its kind among an umbrella class's, and the
subtype the words imply (a faith, a still water, a monument) read from its tags."""

from __future__ import annotations

from worlds_flow.agents.grounding.tree_names import tree_kind_fact
from worlds_flow.agents.reading.faiths import RELIGIONS, named_faith, same_faith
from worlds_flow.agents.reading.nouns import FIELD_SPORTS
from worlds_flow.agents.reading.streets import compound_head, leading_head
from worlds_flow.sws.classify import classify_area
from worlds_flow.sws.model import WorldObject

SUBTYPE_OPEN = 0.5  # the value of a subtype fact the map leaves open (building=yes)

# tags that say what it is for (power=substation on an industrial plot)
_USE_KEYS = ("amenity", "tourism", "shop", "leisure", "parking", "power")
# Classes that gather many kinds of things (amenity=bank, =restaurant, =statue; shop=*; a
# tourism=museum point): objects of them are found by the kind the words name, not by the class.
UMBRELLA_CLASSES = ("amenity", "poi", "shop")


def uses_of(o: WorldObject) -> set[str]:
    """What the map's tags say the object is for (amenity / tourism / shop / ... values)."""
    return {v for k in _USE_KEYS if (v := o.tags.get(k)) is not None}


def use_tags(kind: str) -> list[dict[str, str]]:
    """The tag filters that say an object is for that kind or a kin of it ("pharmacy":
    amenity=pharmacy, shop=pharmacy, ...), whatever its class."""
    return [{k: v} for k in _USE_KEYS for v in sorted(kin_of(kind))]


def structure_noun(phrase: str) -> str:
    """A phrase's head noun, singular ("the railway station clock towers": tower)."""
    w = phrase.lower().split()[-1] if phrase.strip() else ""
    return w[:-1] if w.endswith("s") and not w.endswith("ss") else w


def is_structure(o: WorldObject, noun: str) -> bool:
    """The map's tags say the object is that structure, whatever its class: man_made=<noun>,
    building=<noun>, or a <noun>:type (a tower drawn as a building part, man_made=tower: a
    landuse object of the SWS, is the tower "the tower" names)."""
    return bool(noun) and noun.isalpha() and (
        noun in (o.tags.get("man_made"), o.tags.get("building")) or f"{noun}:type" in o.tags)


# A watercourse the map may hold as its water surface beside, or instead of, its line: a river's
# area (water=river, waterway=riverbank), a canal's (water=canal). "By the river" is by either
# (london_city holds its stretch of the Thames only as the area, and the line nearest the
# Embankment is the last 13 m of a buried stream).
WATER_SURFACES: dict[str, tuple[str, ...]] = {"river": ("river", "riverbank"),
                                              "canal": ("canal",), "stream": ("stream",)}


# Ways the map may hold as their area beside, or instead of, their line: a broad flight of steps
# is drawn as the steps' area (landuse=steps, a landuse object of the SWS) around the
# highway=steps line up its middle.
WAY_AREAS: dict[tuple[str, str], tuple[tuple[str, str], ...]] = {
    ("road", "steps"): (("landuse", "steps"),)}


def drawn_as(cls: str, subtype: str | None) -> list[tuple[str, str]]:
    """The other (class, kind) pairs an object of the words is mapped as: a watercourse's
    surface (`WATER_SURFACES`), for a waterway word; a way's area (`WAY_AREAS`)."""
    if cls != "waterway":
        return list(WAY_AREAS.get((cls, subtype or ""), ()))
    return [("water", k) for k in WATER_SURFACES.get(subtype or "", ())]


# Kinds the map tags one for another: a gym is leisure=sports_centre or leisure=fitness_centre.
KIN_KINDS: tuple[frozenset[str], ...] = (frozenset({"sports_centre", "fitness_centre"}),)


def kin_of(kind: str) -> set[str]:
    """The kind and the kinds the map tags for it (`KIN_KINDS`)."""
    return {kind}.union(*(kin for kin in KIN_KINDS if kind in kin))


def used_as(o: WorldObject, kind: str) -> bool:
    """The map says the object is of that kind or for that use, or for a use it tags for it
    (`KIN_KINDS`: a gym mapped leisure=fitness_centre), whatever its class."""
    return bool(kin_of(kind) & {o.subtype, *uses_of(o)})


# Kinds mappers also draw under another class, as a small object of it: many a wayside shrine
# is tagged amenity=place_of_worship (a point, or a footprint of a few square metres), some with
# place_of_worship=shrine, not historic=wayside_shrine. (class, the kind's own tag values there).
ALSO_MAPPED_AS: dict[str, tuple[str, frozenset[str]]] = {
    "wayside_shrine": ("place_of_worship", frozenset({"shrine", "wayside_shrine"}))}
SMALL_M2 = 30.0  # a shrine's footprint at most: a chapel or a church is larger


def mapped_as_kind(o: WorldObject, kind: str | None) -> bool:
    """The object is of that kind drawn under another class (`ALSO_MAPPED_AS`): its tags there
    say so, or it is a point or a footprint no larger than `SMALL_M2`."""
    cls_values = ALSO_MAPPED_AS.get(kind or "")
    if cls_values is None or not o.is_a(cls_values[0]):
        return False
    cls, values = cls_values
    if values & {o.tags.get(cls), o.tags.get("building"), o.tags.get("historic")}:
        return True
    return o.footprint.area <= SMALL_M2


def of_kind(o: WorldObject, cls: str, subtype: str | None) -> bool:
    """The object is what the class word names: of that class, or, for a word of an umbrella
    class with its kind ("museum" reads as poi museum), a building whose tags say it houses that
    kind (a museum mapped on its building: building=yes + tourism=museum); and an object of an
    umbrella class whose kind is the class (amenity=swimming_pool, the older tag of a public
    pool, for "the swimming pool"); and a work of art or a memorial for a monument word,
    whichever umbrella class the map puts it under (amenity=artwork beside tourism=artwork is
    the sculpture "the X sculpture" names)."""
    if o.is_a(cls) or o.cls in UMBRELLA_CLASSES and o.subtype == cls:
        return True
    if cls in UMBRELLA_CLASSES and mapped_as_kind(o, subtype):
        return True  # the shrine tagged amenity=place_of_worship
    if cls in UMBRELLA_CLASSES and subtype in MONUMENTS and o.cls in UMBRELLA_CLASSES and \
            o.subtype in MONUMENTS:
        return True
    return cls in UMBRELLA_CLASSES and subtype is not None and o.is_a("building") and \
        subtype in uses_of(o)


# Tag values mappers write for a kind the reading names by another value: sport=football is
# how much of Europe tags the soccer pitch (the reading's "football pitch" is sport=soccer). The
# reading's own table of sport words and their tags says which (`reading.nouns.FIELD_SPORTS`).
MAP_SPELLINGS: dict[str, str] = {word: tag for word, tag in FIELD_SPORTS.items()
                                 if tag is not None and tag != word}


def name_says_kind(o: WorldObject, sub: str) -> bool:
    """The object's own name says the kind in its class word ("Chafariz dos Poveiros", a
    fountain; "Merkurbrunnen"), of the class the map gives it: mappers draw a fountain's basin
    as a pond (natural=water, water=pond), and its name still says what it is."""
    words = (o.name or "").lower().split()
    head = (leading_head(words) or compound_head(words)) if words else None
    return head is not None and head[1] == sub and o.is_a(head[0])


def subtype_fact(o: WorldObject, sub: str) -> float:
    """The subtype the words imply (house, office, hotel ...), read from the map's tags: 1 when a
    tag says it or the object is of the class it names (a "school building" the map classes as a
    school), 0.5 when the map leaves it open (building=yes, or a subtype that only restates
    the class: natural=water with no water=* is just "water", any pond or lake; and no use
    tag), else 0.1 (a building=yes that houses a pub is no open match for "the market")."""
    if o.is_a("tree") and (tree := tree_kind_fact(o, sub)) is not None:
        return tree  # "the maple": genus=Acer; "the ginkgo": species=ginkgo_biloba
    uses = uses_of(o)
    # a multi-valued tag holds each of its values (sport=bmx;mountain_biking;cycling)
    if sub in {*(o.subtype or "").split(";"), MAP_SPELLINGS.get(o.subtype or ""),
               o.tags.get("building"), o.tags.get("religion"), *uses} or o.is_a(sub):
        return 1.0
    if mapped_as_kind(o, sub):
        return 1.0  # a shrine drawn as a small place of worship (`ALSO_MAPPED_AS`)
    if name_says_kind(o, sub):
        return 1.0  # "Chafariz dos Poveiros", drawn as a pond: its name says it is a fountain
    if o.is_a("water") and o.subtype in WATER_SURFACES.get(sub, ()):
        return 1.0  # a river's surface drawn as waterway=riverbank is the river (`drawn_as`)
    if o.is_a("place_of_worship") and sub not in RELIGIONS.values():
        return faith_fact(o, sub)
    if sub in STILL_WATERS and o.subtype in STILL_WATERS:
        return SUBTYPE_OPEN  # people call a small lake a pond, and mappers too: no contradiction
    if o.subtype in LOOSE_KINDS.get(sub, ()):
        return SUBTYPE_OPEN  # a park many call a garden ("X Gardens", leisure=park)
    if sub in MONUMENTS and o.subtype in MONUMENTS:
        # "the Havis Amanda statue" is a tourism=artwork, artwork_type=sculpture
        kinds = {o.tags.get("artwork_type"), o.tags.get("memorial"), o.tags.get("historic"),
                 o.tags.get("monument")}
        return 1.0 if kinds & MONUMENTS.get(sub, frozenset()) else SUBTYPE_OPEN
    return SUBTYPE_OPEN if o.subtype in (None, "yes", o.cls) and not uses else 0.1


def states_another_kind(o: WorldObject, sub: str) -> bool:
    """The map tags the object's kind, in the very tag that would say the stated one, with
    another value the stated word leaves open (leisure=park for "the garden", tagged
    leisure=garden): not a kind it leaves unsaid (building=yes, natural=water with no water=*,
    where no tag of the stated kind's key is there to say it)."""
    if o.subtype in (None, "yes") or subtype_fact(o, sub) != SUBTYPE_OPEN:
        return False
    for key, value in o.tags.items():
        if value == o.subtype:
            sibling = classify_area({key: sub})
            if sibling is not None and sibling[:2] == (o.cls, sub):
                return True
    return False


def settled_against(o: WorldObject, sub: str) -> bool:
    """The map states another kind of the object than the words (parking=surface for "the
    multi-storey parkade", sport=tennis for "the soccer pitch"): its tag settles it, and nothing
    seen or measured makes it the kind stated. Not a kind the map leaves open (no subtype, or
    one that only restates the class), nor a building's use: building=commercial, =residential
    are loose kinds that hold offices and houses (`subtype_fact` weighs those)."""
    if o.is_a("building") or o.subtype in (None, "yes", o.cls):
        return False
    return subtype_fact(o, sub) < SUBTYPE_OPEN


def faith_fact(o: WorldObject, denomination: str) -> float:
    """A stated denomination ("the greek orthodox church") against the map's denomination tag,
    or where it tags none, against the one a word of the place's name says ("X Lutheran
    Church", `reading.faiths.named_faith`; the mapper wrote it there): 1 when it says it (or a
    branch of it), open when neither says one, else 0.1 (a roman_catholic church is not the
    greek orthodox one). The denominations read are Christian churches'
    (`reading.modifiers.DENOMINATIONS`): a place the map gives another religion (a muslim
    prayer room, religion=muslim, no denomination) is settled against one, not open."""
    have = o.tags.get("denomination")
    if have is None and o.tags.get("religion") not in (None, "christian"):
        return 0.1
    have = have or named_faith(o.names.values())
    if have is None:
        return SUBTYPE_OPEN
    return 1.0 if same_faith(have, denomination) else 0.1


# What people call a statue or a monument the map tags as a work of art or a memorial
# (tourism=artwork + artwork_type=*, historic=memorial + memorial=*): one of these kinds leaves
# the word open, and the object's own type tag, if one of the word's kinds, confirms it.
_STATUES = frozenset({"statue", "sculpture", "bust"})
_MEMORIALS = frozenset({"monument", "memorial"})
MONUMENTS: dict[str, frozenset[str]] = {
    "statue": _STATUES, "sculpture": _STATUES, "bust": _STATUES,
    "monument": _MEMORIALS, "memorial": _MEMORIALS, "artwork": _STATUES | _MEMORIALS,
    # a column or an obelisk is a monument's form: memorial=column, artwork_type=obelisk say it
    "column": frozenset({"column"}), "obelisk": frozenset({"obelisk"}),
    # a totem pole: historic=monument + monument=totem_pole, or tourism=artwork
    "totem_pole": frozenset({"totem_pole"})}


# Where every object of a kind stands: a pier or a jetty is built out over the water. "The pier on
# the river" says what a pier is, not which one (and the map may hold that water only as a
# buried stream, or not at all): no place to seek it by.
STANDS_ON: dict[str, frozenset[str]] = {"pier": frozenset({"waterway", "water"})}


def where_it_stands(subtype: str | None, place_cls: str | None) -> bool:
    """An unnamed place of class ``place_cls`` is where every object of kind ``subtype`` stands
    (`STANDS_ON`)."""
    return subtype is not None and place_cls in STANDS_ON.get(subtype, frozenset())


# Kinds a word leaves open beside the one it names: people call a park a garden (London's
# "X Gardens" are often leisure=park), so leisure=park leaves "the garden" open (no 0.1 of
# another use), while leisure=garden confirms it (`states_another_kind`: where the map has
# gardens, those first); and people call a pub a bar and a bar a pub (amenity=pub / =bar is a
# nuance of licence and custom, not of what is seen)
LOOSE_KINDS: dict[str, frozenset[str]] = {"garden": frozenset({"park"}),
                                          "bar": frozenset({"pub"}), "pub": frozenset({"bar"})}


def loosely_named(sub: str | None) -> bool:
    """Nothing seen from above tells the kind the word names from the kinds it leaves open (a
    lake from a pond, a park from a garden): the map's tag says it, no look does."""
    return sub is not None and (sub in STILL_WATERS or sub in LOOSE_KINDS)


# Kinds of still water (water=*) the words "lake" / "pond" name: the map's tag confirms the word
# the description uses, the other kind leaves it open.
STILL_WATERS = frozenset({"lake", "pond", "reservoir", "basin", "natural"})
