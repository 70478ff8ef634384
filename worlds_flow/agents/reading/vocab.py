"""The reading's vocabulary: object nouns (-> SWS class), modifiers, relation phrases
(the heads of proper names are `name_heads`).

Colours and vehicle types are the perception lexicon's (`worlds_flow.perception.lexicon`), so the
concepts the Reasoners propose are the ones the segmenter knows; this table adds what the map and
the grammar need. Entries are general English, never words of one description.
"""

from __future__ import annotations

from worlds_flow.perception import lexicon

COLOUR_WORDS: dict[str, str] = lexicon.colour_words()  # word or two-word phrase -> palette name
VEHICLE_TYPES = lexicon.VEHICLE_TYPES

# --- object nouns -> (class, subtype); "vehicle" is not in the prior ---------------------------
_VEHICLES = {
    "car": "car", "sedan": "car", "hatchback": "car", "coupe": "car", "taxi": "car", "cab": "car",
    "vehicle": None, "automobile": "car", "wagon": "car", "suv": "suv", "jeep": "suv",
    "van": "van", "minivan": "van", "minibus": "van", "truck": "truck", "lorry": "truck",
    "pickup": "truck", "ute": "truck", "bus": "bus", "coach": "bus",  # ute: an Australian pickup
    "ambulance": "van",  # a van-bodied vehicle seen from above
    # craft on water: sought as vehicles, of no road vehicle's type
    "boat": None, "dinghy": None, "canoe": None, "kayak": None,
}
VEHICLE_NOUNS = tuple(_VEHICLES)
# Car makes: a capitalised make ("a grey Honda Civic", "the red Ford") names a car.
CAR_MAKES = {"honda", "toyota", "ford", "nissan", "volkswagen", "vw", "bmw", "audi", "mercedes",
             "chevrolet", "chevy", "hyundai", "kia", "mazda", "subaru", "tesla", "volvo", "dodge",
             "fiat", "peugeot", "renault", "vauxhall", "skoda", "citroen", "lexus"}
# Car models said without their make ("a green Mini", "Silver Corsa"): many are words or names
# of other things too (a golf course, a polo ground), so a model names a car only after a colour
# or an owner.
CAR_MODELS = {"mini", "corsa", "fiesta", "focus", "astra", "golf", "polo", "clio", "micra",
              "yaris", "punto", "civic", "qashqai", "juke", "kuga", "octavia", "fabia", "passat",
              "prius", "insignia", "mondeo", "megane", "picanto", "zafira", "jazz", "aygo",
              "corolla", "beetle", "cayenne", "defender", "discovery", "evoque", "tiguan"}
OWNERS = {"my", "our", "your", "his", "her", "their"}
_PRIOR: dict[str, tuple[str, str | None]] = {
    "building": ("building", None), "structure": ("building", None), "block": ("building", None),
    "house": ("building", "house"), "home": ("building", "house"),
    "townhouse": ("building", "house"), "bungalow": ("building", "house"),
    "cottage": ("building", "house"), "duplex": ("building", "house"),
    "apartment": ("building", "apartments"), "flats": ("building", "apartments"),
    "tower": ("building", None), "warehouse": ("building", "warehouse"),
    "garage": ("building", "garage"), "shed": ("building", "shed"),
    "hotel": ("building", "hotel"), "office": ("building", "office"),
    "hospital": ("building", "hospital"), "station": ("building", "train_station"),
    "church": ("place_of_worship", None), "chapel": ("place_of_worship", None),
    "cathedral": ("place_of_worship", None), "mosque": ("place_of_worship", None),
    "temple": ("place_of_worship", None), "synagogue": ("place_of_worship", None),
    "place-of-worship": ("place_of_worship", None), "house-of-worship": ("place_of_worship", None),
    "school": ("school", None), "college": ("school", None), "university": ("school", None),
    "campus": ("school", None),  # the grounds of a college or university (amenity=college)
    "shop": ("shop", None), "store": ("shop", None), "supermarket": ("shop", "supermarket"),
    "parking": ("parking", None), "lot": ("parking", "surface"), "carpark": ("parking", None),
    "parkade": ("parking", "multi-storey"),  # the Canadian word for a parking structure
    "park": ("park", None), "garden": ("park", "garden"), "playground": ("park", "playground"),
    "rec": ("park", None),  # British clipping of "recreation ground" ("the rec")
    "pool": ("swimming_pool", None), "tree": ("tree", None),
    "pitch": ("pitch", None), "court": ("pitch", None),
    "oval": ("pitch", None),  # Australian: the sports ground ("the cricket oval"); before a noun
    # it is the shape ("an oval building")
    "field": ("grass", "meadow"),  # open land; a sports field names its sport ("football field")
    "stadium": ("pitch", "stadium"),
    # a helicopter's landing pad (aeroway=helipad; a named point or area of the map)
    "helipad": ("poi", "helipad"), "pad": ("poi", "helipad"),
    # the kind of still water the map's water=* tag states (Livingstone Lake: water=lake)
    # an electricity substation stands on its own fenced plot (power=substation, mapped with
    # landuse=industrial)
    "substation": ("landuse", "substation"),
    "pond": ("water", "pond"), "lake": ("water", "lake"),
    # the map classes a fountain and its basin as water (amenity=fountain, water=basin); what
    # kind of water=* it is the map may leave open (natural=water alone)
    "fountain": ("water", "fountain"), "basin": ("water", "basin"),
    # woods as the map tags them (natural=wood, landuse=forest)
    "forest": ("forest", None), "woods": ("forest", None), "woodland": ("forest", None),
    "copse": ("forest", None),
    "square": ("plaza", None), "plaza": ("plaza", None),
    # an open paved yard people walk through, mapped as a pedestrian area or a square
    "courtyard": ("plaza", None),
    "road": ("road", None), "street": ("road", None), "avenue": ("road", None),
    "bridge": ("road", None), "drive": ("road", "service"), "footpath": ("road", "footway"),
    "alleyway": ("road", "service"), "passageway": ("road", "footway"),
    "path": ("road", "footway"), "sidewalk": ("road", "footway"), "alley": ("road", "service"),
    "footbridge": ("road", "footway"), "walkway": ("road", "footway"),
    "roundabout": ("road", None), "junction": ("road", None), "crossroads": ("road", None),
    "cycleway": ("road", "cycleway"), "pavement": ("road", "footway"),
    "grass": ("grass", None), "lawn": ("grass", None), "meadow": ("grass", "meadow"),
    "ground": ("grass", None),
    "river": ("waterway", "river"), "canal": ("waterway", "canal"),
    "stream": ("waterway", "stream"), "creek": ("waterway", "stream"),
    "brook": ("waterway", "stream"), "water": ("water", None), "sea": ("water", None),
    "restaurant": ("amenity", "restaurant"), "pub": ("amenity", "pub"),
    "cafe": ("amenity", "cafe"), "library": ("amenity", "library"), "museum": ("poi", "museum"),
    # the map tags statues and monuments historic=* / tourism=artwork: the poi class
    "statue": ("poi", "statue"), "monument": ("poi", "monument"),
    # a column or an obelisk standing as a monument: historic=monument / =memorial (memorial=column
    # says its form when tagged) or tourism=artwork (artwork_type=column)
    "column": ("poi", "column"), "obelisk": ("poi", "obelisk"),
    "cinema": ("amenity", "cinema"), "theatre": ("amenity", "theatre"),
    "theater": ("amenity", "theatre"),
    "gallery": ("poi", "gallery"), "bank": ("amenity", "bank"),
    "pharmacy": ("amenity", "pharmacy"), "kindergarten": ("school", "kindergarten"),
    # a (children's, day) nursery is what the map tags amenity=kindergarten ("a plant
    # nursery" is a garden centre: `COMPOUNDS`)
    "nursery": ("school", "kindergarten"),
    "barrier": ("amenity", "barrier"),
    "market": ("amenity", "marketplace"), "marketplace": ("amenity", "marketplace"),
    # generic places people locate by, as the map tags them
    "towpath": ("road", "path"), "railway": ("railway", None), "allotment": ("landuse",
                                                                         "allotments"),
    "clubhouse": ("building", None), "pavilion": ("building", None),
    # a hall is a building of its own (a livery hall, a church hall, a concert hall)
    "hall": ("building", None),
    "memorial": ("poi", "memorial"), "bench": ("amenity", "bench"),
    "highway": ("road", None), "motorway": ("road", "motorway"), "freeway": ("road", "motorway"),
    "interstate": ("road", "motorway"), "ramp": ("road", "motorway_link"),
    "barn": ("building", "barn"), "farmhouse": ("building", "farmhouse"),
    "mill": ("building", "industrial"), "factory": ("building", "industrial"),
    "farm": ("landuse", "farmyard"), "farmyard": ("landuse", "farmyard"),
    "island": ("landuse", "island"), "hut": ("building", "hut"),
    "highschool": ("school", None),  # "high school" written as one word
    # everyday nouns of places and things seen from above, informal ones too ("the chippy")
    "unit": ("building", None), "vicarage": ("building", "house"),
    "rectory": ("building", "house"), "sawmill": ("building", "industrial"),
    "chippy": ("amenity", "fast_food"), "takeaway": ("amenity", "fast_food"),
    # the map tags a marina leisure=marina, a landuse area (its basin may be natural=water
    # beside it, without the name)
    "marina": ("landuse", "marina"), "diamond": ("pitch", "baseball"),
    # burial grounds, as the map tags them (landuse=cemetery / religious)
    "churchyard": ("landuse", "religious"), "graveyard": ("landuse", "cemetery"),
    "cemetery": ("landuse", "cemetery"),
    "track": ("railway", "rail"), "lane": ("road", "lane"),
    # structures the map tags man_made=* / waterway=* (a weir, a mast)
    "weir": ("waterway", "weir"), "mast": ("poi", "mast"),
    # a pier or jetty is man_made=pier, drawn as an area (a landuse area of the SWS) or a line
    "pier": ("landuse", "pier"), "jetty": ("landuse", "pier"),
    # a beach is natural=beach, a landuse area of the SWS (often unnamed: "the beach at X")
    "beach": ("landuse", "beach"),
}
# Modifiers that stand for the whole noun when no noun follows them ("parked in the multi-storey
# on X"): the object they name (before a noun they stay its modifier: "a multi-storey office").
ELLIPTIC_NOUNS = {"multi-storey": ("parking", "multi-storey"),
                  "multi-story": ("parking", "multi-storey"),
                  "multistorey": ("parking", "multi-storey")}
# Trees by their kind ("the old oak"). They also begin street names ("oak grove road", "Elm
# Close", "Willow lane"), so they are no vocabulary words: only a lower-case one that no name
# head follows is a tree (`generics`).
TREE_WORDS = {"oak": "oak", "beech": "beech", "sycamore": "sycamore", "chestnut": "chestnut",
              "birch": "birch", "willow": "willow", "elm": "elm", "poplar": "poplar",
              "yew": "yew", "pine": "pine", "cedar": "cedar", "maple": "maple"}
# Everyday trades people locate by ("facing the bakery", "next to the gym").
# Capitalised inside a sentence they stay (part of) a name, as before they were known
# ("next to Corner Bakery").
TRADE_NOUNS: dict[str, tuple[str, str | None]] = {
    "bakery": ("shop", "bakery"), "butcher": ("shop", "butcher"), "butchers": ("shop", "butcher"),
    "newsagent": ("shop", "newsagent"), "florist": ("shop", "florist"),
    "chemist": ("shop", "chemist"), "grocer": ("shop", "greengrocer"),
    "gym": ("building", "sports_centre"), "kiosk": ("building", "kiosk"),
    # practices and services, as the map tags them (amenity=dentist, shop=hairdresser ...)
    "dentist": ("amenity", "dentist"), "dentists": ("amenity", "dentist"),
    "doctors": ("amenity", "doctors"), "vets": ("amenity", "veterinary"),
    "optician": ("shop", "optician"), "opticians": ("shop", "optician"),
    "hairdresser": ("shop", "hairdresser"), "hairdressers": ("shop", "hairdresser"),
    "barber": ("shop", "hairdresser"), "barbers": ("shop", "hairdresser"),
    "launderette": ("shop", "laundry")}
_PRIOR.update(TRADE_NOUNS)
# Adjectives of use that state building=* before any building noun, also after another modifier
# ("a 17-storey residential block", "the tall commercial tower").
USE_ADJECTIVES = {"public": "public", "residential": "residential", "commercial": "commercial",
                  "retail": "retail", "industrial": "industrial", "office": "office",
                  "apartment": "apartments"}
# Classes of what a building is for: a noun of one before a building noun says its use ("the
# school building", "the hotel tower", "the museum building"), which the map states as a tag
# (amenity=school, building=hotel, tourism=museum): the building's subtype cue, not a modifier.
_FUNCTION_CLASSES = ("building", "school", "place_of_worship", "amenity", "poi", "shop")


def building_use(noun: tuple[str, str | None]) -> tuple[str, str | None] | None:
    """("building", use) for an object noun's (class, subtype) that names a building's use: the
    subtype when the noun has one (hotel -> hotel, museum -> museum), else its class (school ->
    school, church -> place_of_worship); None for other nouns (a car park, a garden)."""
    cls, sub = noun
    if cls not in _FUNCTION_CLASSES or (cls == "building" and sub is None):
        return None
    return ("building", sub or cls)


def _use_kinds() -> frozenset[str]:
    return frozenset(sub or cls for cls, sub in _PRIOR.values()
                     if cls in _FUNCTION_CLASSES and cls != "building")


# What a building houses (school, place_of_worship, museum, bank ...): tags say it, nothing seen
# from above does.
USE_KINDS = _use_kinds()


# Field sports and the sport=* tag their pitch carries (None: the word does not decide it); a word
# other than its tag ("football": sport=soccer) is also how mappers spell that tag
# (`grounding.kinds.MAP_SPELLINGS`)
FIELD_SPORTS: dict[str, str | None] = {
    "cricket": "cricket", "football": "soccer", "soccer": "soccer", "rugby": None,
    "hockey": None, "baseball": "baseball", "softball": "softball", "lacrosse": "lacrosse",
    "polo": "polo", "sports": None}

# Multi-word object nouns (matched before single words; the last word is the head).
COMPOUNDS: dict[tuple[str, ...], tuple[str, str | None]] = {
    ("parking", "lot"): ("parking", "surface"), ("parking", "area"): ("parking", "surface"),
    ("parking", "garage"): ("parking", "multi-storey"), ("parking", "deck"): ("parking", None),
    ("parking", "structure"): ("parking", "multi-storey"), ("car", "park"): ("parking", None),
    # a garage or parking below ground is a car park (parking=underground), never a building
    ("underground", "garage"): ("parking", "underground"),
    ("underground", "parking"): ("parking", "underground"),
    # a pub's or an inn's garden: the map's amenity=biergarten (`grounding.pools` finds it so)
    ("beer", "garden"): ("park", "biergarten"),
    ("housing", "complex"): ("building", "apartments"),
    ("apartment", "complex"): ("building", "apartments"),
    ("apartment", "building"): ("building", "apartments"),
    # the building=* use a plain adjective states ("a public building" is building=public)
    **{(use, noun): ("building", sub) for use, sub in (
        ("public", "public"), ("residential", "residential"), ("commercial", "commercial"),
        ("retail", "retail"), ("industrial", "industrial"), ("office", "office"),
        ("apartment", "apartments")) for noun in ("building", "buildings")},
    ("storage", "units"): ("building", "garages"), ("storage", "unit"): ("building", "garages"),
    # a field sport before "ground" / "field" names its pitch ("the cricket ground", "a rugby
    # field"): sport=* as the map tags it, or none where the word leaves it open (rugby union
    # or league, field or ice hockey)
    **{(sport, head): ("pitch", tag) for sport, tag in FIELD_SPORTS.items()
       for head in ("ground", "field")},
    ("football", "pitch"): ("pitch", "soccer"),
    ("school", "yard"): ("school", None), ("school", "playground"): ("school", None),
    ("cricket", "oval"): ("pitch", "cricket"), ("football", "oval"): ("pitch", "soccer"),
    ("tennis", "court"): ("pitch", "tennis"), ("tennis", "courts"): ("pitch", "tennis"),
    ("basketball", "court"): ("pitch", "basketball"), ("bike", "park"): ("pitch", "cycling"),
    ("swimming", "pool"): ("swimming_pool", None),
    ("helicopter", "pad"): ("poi", "helipad"), ("landing", "pad"): ("poi", "helipad"),
    # a public pool named by its venue ("the swimming stadium", "the old swimming baths")
    **{("swimming", venue): ("swimming_pool", None) for venue in (
        "stadium", "baths", "complex", "hall")},
    # a fountain's pool is its basin, water the map holds (no swimming pool)
    ("fountain", "pool"): ("water", "fountain"), ("fountain", "basin"): ("water", "fountain"),
    ("drinking", "water"): ("amenity", "drinking_water"),  # the words of the map's own tag
    ("wooded", "area"): ("forest", None), ("woodland", "area"): ("forest", None),
    ("green", "area"): ("grass", None), ("grassy", "area"): ("grass", None),
    ("grassed", "area"): ("grass", None), ("grass", "area"): ("grass", None),
    ("lawn", "area"): ("grass", None), ("ground", "area"): ("grass", None),
    ("open", "ground"): ("grass", None), ("open", "space"): ("park", None),
    ("green", "space"): ("grass", None), ("grassy", "patch"): ("grass", None),
    ("grass", "patch"): ("grass", None),
    ("grassy", "strip"): ("grass", None), ("grass", "strip"): ("grass", None),
    ("grassy", "field"): ("grass", None), ("grass", "field"): ("grass", None),
    ("play", "area"): ("park", "playground"),
    # a community garden of plots is mapped landuse=allotments
    ("community", "garden"): ("landuse", "allotments"),
    ("community", "gardens"): ("landuse", "allotments"),
    ("train", "station"): ("building", "train_station"),
    ("car", "parks"): ("parking", None), ("town", "hall"): ("building", "townhall"),
    ("city", "hall"): ("building", "townhall"), ("shopping", "centre"): ("building", "retail"),
    ("shopping", "center"): ("building", "retail"), ("shopping", "mall"): ("building", "retail"),
    # a department store fills a building of its own (building=retail under shop=*)
    ("department", "store"): ("building", "retail"),
    ("department", "stores"): ("building", "retail"),
    ("sports", "centre"): ("building", "sports_centre"),
    ("sports", "center"): ("building", "sports_centre"),
    ("leisure", "centre"): ("building", "sports_centre"),
    ("leisure", "center"): ("building", "sports_centre"),
    # a gym by its other names: the map tags it leisure=sports_centre or =fitness_centre
    ("fitness", "centre"): ("building", "sports_centre"),
    ("fitness", "center"): ("building", "sports_centre"),
    ("fitness", "club"): ("building", "sports_centre"),
    ("health", "club"): ("building", "sports_centre"),
    ("community", "centre"): ("building", None), ("community", "center"): ("building", None),
    ("office", "block"): ("building", "office"), ("office", "blocks"): ("building", "office"),
    # "pedestrian" turns a way or a place of any kind into the pedestrian area the map draws
    # (highway=pedestrian as an area): "the pedestrian terrace" is no street of houses
    **{("pedestrian", noun): ("plaza", "pedestrian")
       for noun in ("area", "zone", "square", "courtyard", "street", "walk", "precinct",
                    "terrace", "mall", "way", "plaza")},
    ("railway", "station"): ("building", "train_station"),
    # stations that are no railway's: the map tags them amenity=*
    ("police", "station"): ("amenity", "police"), ("fire", "station"): ("amenity", "fire_station"),
    ("bus", "station"): ("amenity", "bus_station"),
    # where buses or trams are kept (landuse=depot): a yard, no vehicle
    ("bus", "depot"): ("landuse", "depot"), ("tram", "depot"): ("landuse", "depot"),
    ("bus", "garage"): ("landuse", "depot"),
    # a recycling centre (the tip) is a yard of its own, amenity=recycling (recycling_type=
    # centre); a "recycling bank" or "recycling bins" are containers, no place (`generics`)
    **{("recycling", noun): ("amenity", "recycling")
       for noun in ("centre", "center", "site", "depot", "yard")},
    ("petrol", "station"): ("amenity", "fuel"), ("gas", "station"): ("amenity", "fuel"),
    ("corner", "shop"): ("shop", "convenience"), ("bus", "stop"): ("road", "bus_stop"),
    ("railway", "line"): ("railway", None), ("railway", "track"): ("railway", None),
    # where a road crosses a railway (railway=level_crossing, a node of the line)
    ("level", "crossing"): ("railway", "level_crossing"),
    ("railway", "crossing"): ("railway", "level_crossing"),
    ("rail", "line"): ("railway", None), ("war", "memorial"): ("poi", "memorial"),
    ("playing", "fields"): ("pitch", None), ("playing", "field"): ("pitch", None),
    ("golf", "course"): ("landuse", "golf_course"), ("running", "track"): ("pitch", "running"),
    ("athletics", "track"): ("pitch", "running"), ("housing", "estate"): ("landuse", "residential"),
    ("industrial", "estate"): ("landuse", "industrial"),
    # a plot of land named by its use is that landuse=* (a substation's plot: landuse=industrial)
    **{(use, noun): ("landuse", use) for use in ("industrial", "residential", "commercial",
                                                  "retail") for noun in ("plot", "site")},
    # paving makes the open space a square, not a sports court or a lawn ("a paved court")
    **{("paved", noun): ("plaza", None) for noun in ("area", "court", "space", "yard",
                                                     "courtyard", "square", "patch")},
    ("slip", "road"): ("road", "motorway_link"), ("off", "ramp"): ("road", "motorway_link"),
    ("on", "ramp"): ("road", "motorway_link"), ("interstate", "exit"): ("road", "motorway_link"),
    ("highway", "exit"): ("road", "motorway_link"), ("motorway", "exit"): ("road", "motorway_link"),
    # a vehicle word as the modifier of a place: the compound is the place ("a car wash")
    ("car", "wash"): ("amenity", "car_wash"), ("bus", "shelter"): ("amenity", "shelter"),
    ("post", "office"): ("amenity", "post_office"), ("high", "school"): ("school", None),
    # vehicles named by their body ("a white box truck"): the type is the head's
    ("box", "truck"): ("vehicle", "truck"), ("pickup", "truck"): ("vehicle", "truck"),
    ("flatbed", "truck"): ("vehicle", "truck"), ("tow", "truck"): ("vehicle", "truck"),
    ("dump", "truck"): ("vehicle", "truck"), ("delivery", "truck"): ("vehicle", "truck"),
    ("delivery", "van"): ("vehicle", "van"), ("panel", "van"): ("vehicle", "van"),
    ("retail", "unit"): ("building", "retail"), ("retail", "units"): ("building", "retail"),
    ("market", "place"): ("plaza", "marketplace"), ("goods", "yard"): ("landuse", "railway"),
    ("garden", "bed"): ("park", "garden"),  # a flower bed, mapped as a small garden
    ("plant", "nursery"): ("shop", "garden_centre"), ("garden", "nursery"): ("shop",
                                                                           "garden_centre"),
    ("tree", "nursery"): ("shop", "garden_centre"), ("nursery", "school"): ("school",
                                                                          "kindergarten"),
    ("garden", "centre"): ("shop", "garden_centre"), ("garden", "center"): ("shop",
                                                                         "garden_centre"),
    ("baseball", "diamond"): ("pitch", "baseball"), ("baseball", "field"): ("pitch", "baseball"),
    # lawn bowls is played on a green the map tags leisure=pitch, sport=bowls ("the bowling
    # green", "two lawn bowling pitches": "lawn" before it is a modifier of the compound)
    **{(sport, head): ("pitch", "bowls") for sport in ("bowling", "bowls")
       for head in ("green", "pitch", "lawn", "rink")},
    # the buildings of a sports ground, which people locate its pitches by
    ("changing", "room"): ("building", None), ("club", "house"): ("building", None),
    ("sports", "hall"): ("building", "sports_centre"),
    # a hall named for who uses it is a building of its own, not the church or the village
    **{(user, "hall"): ("building", None) for user in ("church", "village", "parish", "scout")},
}
# Places where a vehicle stands: a vehicle mentioned with one of these is a feature of it.
VEHICLE_PLACES = ("parking", "road", "plaza")

# Nouns that are part of an object ("the edge of the building", "the grass edge") and nouns that
# are a feature of one ("garage doors", "parking space"): neither is an object of the map.
PART_NOUNS = {"edge", "side", "end", "corner", "front", "back", "rear", "top", "bottom", "part",
              "section", "middle", "center", "centre", "half", "entrance", "driveway",
              "roof", "rooftop", "curb", "kerb", "row", "column", "lane", "aisle", "line",
              "area", "grounds"}  # "inside the grounds of X": inside X
# Nouns of a piece of surface with a shape ("a triangle of grass", "a strip of lawn"): the
# object is what follows "of"; the noun gives its shape (None: no shape word of its own).
MEASURE_NOUNS: dict[str, str | None] = {
    "triangle": "triangular", "rectangle": "rectangular", "square": "square", "circle": "round",
    "strip": None, "patch": None, "plot": None, "stretch": None, "expanse": None,
    "piece": None, "bit": None}
# Their plurals ("four patches of lawn", "strips of grass"): a group of such pieces, each one of
# the object that follows "of"
MEASURE_PLURALS = frozenset(w + ("es" if w.endswith(("ch", "sh")) else "s") for w in MEASURE_NOUNS)
MEASURE_NOUNS |= {w + ("es" if w.endswith(("ch", "sh")) else "s"): v
                  for w, v in MEASURE_NOUNS.items()}
# The barriers that bound a row or a plot ("the row by the hedge"): seen from above, never a
# name, in a text written wholly in lower case too (they are no map object of the SWS either)
BARRIERS = {"hedge", "hedges", "hedgerow", "fence", "fences", "railings"}
# Nouns of a group of like objects ("a long terrace of houses", "a row of garages"): the object is
# what follows "of", and what is said of the group (its size) is said of the target
GROUP_NOUNS = {"terrace", "row", "parade", "line", "cluster", "group", "string"}
# Church denominations: a capitalised adjective of a generic noun ("the Baptist chapel"), not a
# name of its own.
DENOMINATIONS = {"baptist", "methodist", "catholic", "anglican", "presbyterian", "lutheran",
                 "orthodox", "evangelical", "quaker", "unitarian", "pentecostal",
                 "congregational", "wesleyan", "protestant", "episcopal", "reformed"}
# Verbs that join two streets at a junction ("the corner where A meets B").
JUNCTION_VERBS = {"meets", "meet", "joins", "crosses"}
FEATURE_NOUNS = {"door", "doors", "window", "windows", "roof", "roofs", "wall", "walls", "panel",
                 "panels", "trim", "space", "spaces", "spot", "spots", "bin", "bins", "light",
                 "lights", "design", "designs", "chimney", "sign", "lines", "marking", "markings",
                 "entrance", "units", "bed", "box", "object", "container", "containers", "trolleys"}
# Features of a building that also stand on their own as a structure the map holds
# (man_made=chimney: a landuse object of the SWS): sought when a description opens with one
STANDING_FEATURES = {"chimney": ("landuse", "chimney")}
UNIT_WORDS = {"car": "car", "cars": "car", "vehicle": "car", "vehicles": "car", "house": "house",
              "houses": "house", "home": "house", "homes": "house", "building": "building",
              "buildings": "building", "row": "row", "rows": "row", "column": "column",
              "columns": "column", "lane": "lane", "lanes": "lane", "aisle": "row",
              "line": "row", "lines": "row",  # "second line" of a car park: its second row
              "spot": "spot", "spots": "spot", "space": "spot", "spaces": "spot", "road": "road",
              "roads": "road", "turning": "road",  # "the second road / turning on your left"
              "parking": "parking", "lot": "parking", "van": "car", "door": "building",
              "doors": "building"}  # "two doors down from X": the second building from X

# --- modifiers ---------------------------------------------------------------------------
SIZE_WORDS = {"big": "large", "large": "large", "huge": "large", "massive": "large",
              "giant": "large", "enormous": "large", "small": "small", "little": "small",
              "tiny": "small", "long": "long", "narrow": "narrow", "thin": "narrow",
              "tall": "tall", "high": "tall", "wide": "large", "short": "small",
              # the informal spellings of texting ("the lil shed", "a wee hut")
              "lil": "small", "wee": "small", "teeny": "small"}
SHAPE_WORDS = {"square": "square", "rectangular": "rectangular", "round": "round",
               "circular": "round", "boxy": "rectangular", "oval": "round",
               "triangular": "triangular", "l-shaped": "l_shaped", "u-shaped": "u_shaped",
               "t-shaped": "t_shaped", "l": "l_shaped", "u": "u_shaped", "t": "t_shaped"}
ROOF_SHAPE_WORDS = lexicon.ROOF_SHAPE_SPELLINGS
MATERIAL_WORDS = {"brick": "brick", "glass": "glass", "stone": "stone", "concrete": "concrete",
                  "wooden": "wood", "wood": "wood", "metal": "metal", "timber": "wood"}
SUPERLATIVE_WORDS = {"largest": "largest", "biggest": "largest", "smallest": "smallest",
                     "tallest": "tallest", "highest": "tallest", "lowest": "lowest",
                     "longest": "longest", "shortest": "shortest", "widest": "widest",
                     "narrowest": "narrowest", "closest": "closest_to", "nearest": "closest_to",
                     "farthest": "farthest_from", "furthest": "farthest_from"}
COMPARATIVE_WORDS = {"larger": "largest", "bigger": "largest", "smaller": "smallest",
                     "taller": "tallest", "longer": "longest", "shorter": "shortest",
                     "wider": "widest", "narrower": "narrowest"}
NUMBER_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
                "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13,
                "fourteen": 14, "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18,
                "nineteen": 19, "twenty": 20, "thirty": 30, "forty": 40, "single": 1,
                "a": 1, "an": 1}
ORDINAL_WORDS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6,
                 "seventh": 7, "eighth": 8, "ninth": 9, "tenth": 10, "eleventh": 11,
                 "twelfth": 12, "last": -1, "final": -1}
EXTREME_WORDS = {"leftmost": "left", "rightmost": "right", "topmost": "top",
                 "bottommost": "bottom", "rearmost": "back", "frontmost": "front",
                 "uppermost": "top", "lowermost": "bottom", "westernmost": "west",
                 "easternmost": "east", "northernmost": "north", "southernmost": "south"}
# Compass adjectives: before "one" ("Take the western one") they pick the member of a group that
# lies farthest that way, as "the westernmost" does.
SIDE_ADJECTIVES = {"western": "west", "eastern": "east", "northern": "north", "southern": "south"}
SIDE_WORDS = {"left", "right", "top", "bottom", "front", "back", "rear", "north", "south",
              "east", "west", "start", "end"}
LEVEL_WORDS = {"storey", "storeys", "story", "stories", "level", "levels", "floor", "floors"}

DIRECTIONS = ("north", "south", "east", "west", "northeast", "northwest", "southeast",
              "southwest")
INVERSE = {"behind": "in_front_of", "in_front_of": "behind", "left_of": "right_of",
           "right_of": "left_of", "north_of": "south_of", "south_of": "north_of",
           "east_of": "west_of", "west_of": "east_of", "northeast_of": "southwest_of",
           "southwest_of": "northeast_of", "northwest_of": "southeast_of",
           "southeast_of": "northwest_of", "under": "on_top_of", "on_top_of": "under",
           "inside": "contains", "contains": "inside"}

DETERMINERS = {"a", "an", "the", "this", "that", "these", "those", "my", "your", "its", "their",
               "his", "her", "our", "another", "one", "some", "any", "each", "every", "said"}
PRONOUNS = {"it", "them", "they", "this", "these", "those", "itself"}
# Verbs that set a look-alike aside ("skip the huge stadium pitch; the nearest one ... is the
# target"): what they take is not sought, nor is its measure the target's
SET_ASIDE = frozenset({"skip", "ignore", "forget", "disregard"})
# Words that never belong to a proper name (function words, verbs and adjectives of
# descriptions); unknown lowercase words may continue a name ("Helsingin tuomiokirkko").
COMMON = {
    "a", "an", "the", "this", "that", "these", "those", "of", "and", "or", "with", "which", "who",
    "whose", "is", "are", "was", "were", "be", "been", "being", "there", "here", "to", "from",
    "for", "in", "on", "at", "by", "near", "it", "its", "it's", "they", "them", "their", "you",
    "your", "you're", "i", "my", "me", "we", "our", "has", "have", "had", "having", "not", "no",
    "very", "just", "also", "right", "left", "directly", "parked", "located", "situated",
    "sitting", "standing", "found", "covered", "pulled", "pointed", "facing", "faces", "looking",
    "viewed", "traveling", "travelling", "going", "coming", "leads", "lead", "include",
    "includes", "connected", "connecting", "attached", "touching", "adjacent", "next", "across",
    "between", "behind", "front", "back", "side", "end", "corner", "top", "bottom", "middle",
    "center", "centre", "edge", "row", "lane", "spot", "spots", "space", "spaces", "empty",
    "free", "other", "another", "same", "few", "lot", "lots", "many", "multiple", "several",
    "both", "either", "each", "every", "all", "some", "any", "one", "ones", "two", "three",
    "first", "second", "third", "last", "final", "far", "close", "up", "down", "off", "out",
    "into", "onto", "over", "under", "above", "below", "along", "around", "toward", "towards",
    "when", "where", "while", "if", "then", "than", "as", "so", "but", "because", "like",
    "looks", "look", "visible", "seen", "named", "called", "entrance", "opposite", "part",
    "section", "area", "type", "kind", "identically", "colored", "coloured", "color", "colour",
    "multi", "light", "dark", "bright", "big", "large", "small", "long", "narrow", "tall",
    "open", "massive", "aerially", "straight", "ahead", "inset", "marked", "respectively",
    "can", "will", "would", "should", "could", "get", "see", "find", "go", "fly", "take",
    "please", "lower", "upper", "roofed", "windows", "doors", "roof", "walls", "wall", "bin",
    "that's", "there's", "what's", "who's", "aren't", "isn't", "don't",
    "i'm", "im", "we're", "they're", "let's", "want", "need", "searching", "trying",
    # a speaker's contractions ("I'd say around 2300 m2", "You'll see it"): a pronoun, no name
    "i'd", "i'll", "i've", "we'd", "we'll", "we've", "you'd", "you'll", "you've", "they'd",
    "they'll", "they've", "he's", "she's", "it'll", "it'd",
    "public", "private", "pedestrian", "residential", "commercial", "historic", "modern",
    "shopping", "among", "amongst", "pick", "choose", "high", "storeys", "stories", "floors",
    "adjoining", "stands", "stand", "lies", "lie", "sits", "sit", "touch", "touches", "do",
    "pass", "passing", "start", "turn", "keep", "reach", "reaches", "hit", "come", "arrive",
    "does", *JUNCTION_VERBS,
    # hedges and words of time: they open or follow a name, never belong to one ("About 50 m
    # north of ...", "until X ends", "I passed X earlier")
    "about", "approximately", "roughly", "nearly", "almost", "maybe", "perhaps", "probably",
    "until", "till", "earlier", "later", "today", "yesterday", "ago", "again", "already",
    "still", "now", "nowadays", "once", "tonight", "tomorrow",
    # quantities ("a couple of trees"): no noun, nor one slip of one ("coupe")
    "couple",
    # requests that open a sentence ("Search one house of two floors ..."): a verb, no name
    "search", "locate", "identify", *SET_ASIDE,
    # where a street ends or starts ("where the Rue des Arts ends"): no name word
    "ends", "stops", "begins", "starts",
    # the interjections and short forms of texting ("... behind the X pub lol", "u cant miss it")
    "lol", "lmao", "omg", "btw", "pls", "plz", "thx", "idk", "tbh", "imo", "u", "ur", "cant",
    "dont", "wont",
}
# Labels of form-style writing ("Target: black sedan. Location: 3rd spot ..."): before a colon
# (or "Target is ...") at a sentence start they name a field, not a place. The location labels
# open a clause about the target.
# The attribute labels ("Colour: blue", "Roof: grey") open a clause about the target too, and the
# value reads as if written before the label ("blue colour", "grey roof").
ATTRIBUTE_LABELS = {"colour", "color", "colours", "colors", "roof", "walls", "wall", "size",
                    "shape", "material", "storeys", "stories", "floors", "levels", "height"}
LABEL_WORDS = {"target", "object", "vehicle", "item", "location", "position", "where",
               "landmark", "landmarks", "details", "description", "notes", "note", "place",
               "spot", "subject", "what", "street", "road", "address", *ATTRIBUTE_LABELS}
LOCATION_LABELS = {"location", "position", "where", "landmark", "landmarks", "details",
                   "description", "notes", "note", "place", "spot", "street", "road", "address"}
ROAD_LABELS = {"street", "road", "address"}  # "Street: Elm Way": the target is along it
# Verbs of directions ("Go east along X", "Start at the town hall", "Take the second left"): a
# route to the target, never its name, capitalised at a sentence start or not ("Count from X:
# 1 street north of it ..." sets where a way is counted from, as "Start from X" does).
ROUTE_VERBS = {"go", "walk", "head", "drive", "fly", "follow", "continue", "travel", "move",
               "start", "turn", "take", "keep", "cross", "pass", "count"}
# Lower-case modifiers of a generic road, never the start of a lower-case name ("the main road").
ROAD_MODIFIERS = {"main", "busy", "major", "minor", "quiet", "local", "side", "back", "little",
                  "narrow", "wide", "small", "big", "long", "short", "same", "other", "first"}
CLAUSE_WORDS = {"which", "that", "who", "where", "while", "but", "whose"}

# compass letters, as sides and directions are written out ("the NE corner", "W 42nd St",
# "Peachtree St NE", "S of X", "N-bound")
COMPASS = {"N": "north", "S": "south", "E": "east", "W": "west", "NE": "northeast",
           "NW": "northwest", "SE": "southeast", "SW": "southwest"}
