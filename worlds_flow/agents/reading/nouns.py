"""The reading's object nouns: the words that name a thing of the map (-> SWS class, subtype) and
the nouns that name no object of their own (parts, features, pieces, groups, units counted).

Vehicle types are the perception lexicon's (`worlds_flow.perception.lexicon`), so the vehicles the
Reasoners propose are the ones the segmenter knows. Multi-word nouns are `compounds`; the heads of
proper names are `name_heads`. Entries are general English, never words of one description.
"""

from __future__ import annotations

from worlds_flow.agents.reading.borrowed_nouns import BORROWED_NOUNS
from worlds_flow.agents.reading.regional_places import REGIONAL_NOUNS
from worlds_flow.perception import lexicon
from worlds_flow.sws.classify import man_made_class

VEHICLE_TYPES = lexicon.VEHICLE_TYPES

# --- object nouns -> (class, subtype); "vehicle" is not in the prior ---------------------------
_VEHICLES = {
    "car": "car", "sedan": "car", "hatchback": "car", "coupe": "car", "taxi": "car", "cab": "car",
    "vehicle": None, "automobile": "car", "wagon": "car", "suv": "suv", "jeep": "suv",
    "van": "van", "minivan": "van", "minibus": "van", "truck": "truck", "lorry": "truck",
    "pickup": "truck", "ute": "truck", "bus": "bus", "coach": "bus",  # ute: an Australian pickup
    "ambulance": "van",  # a van-bodied vehicle seen from above
    # the British minivan (a multi-purpose vehicle): van-bodied, as "minivan" is
    "mpv": "van", "people-carrier": "van",
    # the British off-roader spelt out (the lexicon has "4x4")
    "four-by-four": "suv",
    # bodies and British trade words of cars, vans and lorries ("a white pick-up", "an HGV")
    "convertible": "car", "cabriolet": "car", "roadster": "car", "limousine": "car",
    "limo": "car", "supermini": "car", "minicab": "car",
    "campervan": "van", "camper-van": "van", "motorhome": "van",
    "pick-up": "truck", "hgv": "truck", "tipper": "truck", "artic": "truck", "flatbed": "truck",
    # a car named by its doors or seats ("a two-door", "a seven-seater"): a car of no type
    **{f"{n}-{body}": "car" for n in ("two", "three", "four", "five", "six", "seven", "eight",
                                      "nine", "2", "3", "4", "5", "6", "7", "8", "9")
       for body in ("door", "seater")},
    # Australian, Indian: the four-wheel drive (an SUV); a tempo or an auto-rickshaw is a small
    # goods or passenger carrier of no road vehicle's type of ours
    "4wd": "suv", "tempo": None, "tempos": None, "rickshaw": None, "auto-rickshaw": None,
    "autorickshaw": None, "tuk-tuk": None,
    # what is towed: a trailer or a caravan stands unhitched as a vehicle of no road type
    "trailer": None, "caravan": None,
    # farm and two-wheeled vehicles: seen from above as vehicles, of no road vehicle's type
    "tractor": None, "scooter": None, "moped": None, "motorbike": None, "motorcycle": None,
    # craft on water: sought as vehicles, of no road vehicle's type
    "boat": None, "dinghy": None, "canoe": None, "kayak": None,
}
VEHICLE_NOUNS = tuple(_VEHICLES)
# Car makes: a capitalised make ("a grey Honda Civic", "the red Ford") names a car.
CAR_MAKES = {"honda", "toyota", "ford", "nissan", "volkswagen", "vw", "bmw", "audi", "mercedes",
             "chevrolet", "chevy", "hyundai", "kia", "mazda", "subaru", "tesla", "volvo", "dodge",
             "fiat", "peugeot", "renault", "vauxhall", "skoda", "citroen", "lexus", "porsche"}
# Models of a vehicle type other than a car ("a white Transit", "Ford Transit"): the model
# says the type, as its noun would
MODEL_TYPES = {"transit": "van", "sprinter": "van", "vivaro": "van", "transporter": "van",
               "trafic": "van", "berlingo": "van", "ducato": "van", "crafter": "van",
               "movano": "van", "hilux": "truck", "navara": "truck",
               # people carriers are van-bodied, as "people carrier" is (`compounds`)
               "zafira": "van", "galaxy": "van", "sharan": "van", "touran": "van",
               # off-roaders and crossovers
               "qashqai": "suv", "juke": "suv", "kuga": "suv", "tiguan": "suv", "evoque": "suv",
               "defender": "suv", "discovery": "suv", "cayenne": "suv", "freelander": "suv",
               "rav4": "suv", "x-trail": "suv", "sportage": "suv", "tucson": "suv",
               # Australian and Indian ones: utes, off-roaders, people carriers, vans
               "ranger": "truck", "triton": "truck", "d-max": "truck", "landcruiser": "suv",
               "prado": "suv", "pajero": "suv", "bolero": "suv", "scorpio": "suv",
               "fortuner": "suv", "creta": "suv", "innova": "van", "ertiga": "van",
               "hiace": "van", "kombi": "van"}
# Car models said without their make ("a green Mini", "Silver Corsa"): many are words or names
# of other things too (a golf course, a polo ground), so a model names a car only after a colour
# or an owner.
CAR_MODELS = {"mini", "corsa", "fiesta", "focus", "astra", "golf", "polo", "clio", "micra",
              "yaris", "punto", "civic", "octavia", "fabia", "passat", "prius", "insignia",
              "mondeo", "megane", "picanto", "jazz", "aygo", "corolla", "beetle",
              # Australian and Indian cars ("a white Commodore", "Red Alto")
              "commodore", "falcon", "barina", "camry", "alto", "swift", "santro", "indica",
              "nano", "dzire", "baleno", "wagonr", *MODEL_TYPES}
# The words a model follows as what the target is said to be ("I reckon it's a Falcon", "looks
# like a Corolla"): a car, as after a colour
MODEL_SAID_AFTER = {"is", "its", "it's", "like", "probably", "maybe"}


def model_type(words: list[str]) -> str:
    """The vehicle type a make's or model's words say ("ford transit": van); a car else."""
    return next((MODEL_TYPES[w] for w in words if w in MODEL_TYPES), "car")


# Car body words that name other things too ("a housing estate"): like a model, a car only
# after a colour or an owner ("Silver estate in the car park of X", "my estate"); after a
# colour, itself a vehicle cue (`vehicles.vehicle_fallback`).
CAR_BODIES = {"estate"}
_PRIOR: dict[str, tuple[str, str | None]] = {
    "building": ("building", None), "structure": ("building", None), "block": ("building", None),
    "house": ("building", "house"), "home": ("building", "house"),
    "townhouse": ("building", "house"), "bungalow": ("building", "house"),
    "cottage": ("building", "house"), "duplex": ("building", "house"),
    # British kinds of dwelling ("in front of the almshouses", "the maisonette above the shop")
    "almshouse": ("building", "house"), "maisonette": ("building", "apartments"),
    "apartment": ("building", "apartments"), "flats": ("building", "apartments"),
    "tower": ("building", None), "warehouse": ("building", "warehouse"),
    "garage": ("building", "garage"), "shed": ("building", "shed"),
    # built on to a house or a hall: a building of its own from above, mapped as one (or as a
    # part) with no tag of its kind
    "extension": ("building", "extension"),
    # a greenhouse is building=greenhouse on the map (a glasshouse the same)
    "greenhouse": ("building", "greenhouse"), "glasshouse": ("building", "greenhouse"),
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
    "minigolf": ("landuse", "miniature_golf"),  # one word; "mini golf" is a compound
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
    # the paved flat at the top, foot or end of a flight of steps, mapped as the pedestrian area
    # it is (highway=pedestrian, area=yes; "a landing pad" is a helipad: `COMPOUNDS`)
    "landing": ("plaza", None),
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
    "aquarium": ("poi", "aquarium"),  # tourism=aquarium, a poi as a museum is
    "viewpoint": ("poi", "viewpoint"),  # tourism=viewpoint: a named point (a table d'orientation)
    "lookout": ("poi", "viewpoint"),  # a place to look out from: tourism=viewpoint
    "skatepark": ("pitch", "skateboard"),  # leisure=pitch, sport=skateboard (`compounds`)
    # the map tags statues and monuments historic=* / tourism=artwork: the poi class
    "statue": ("poi", "statue"), "monument": ("poi", "monument"),
    # other kinds of public art people name (historic=memorial + memorial=bust, tourism=artwork
    # + artwork_type=*): the poi class, the kind left to the map's tags; a sculpture is
    # tourism=artwork + artwork_type=sculpture (or a memorial's statue)
    "bust": ("poi", "bust"), "artwork": ("poi", "artwork"), "sculpture": ("poi", "sculpture"),
    # a figure (a carved or cast likeness of an animal or person: "a boar figure") is a sculpture
    "figure": ("poi", "sculpture"),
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
    # a cash machine on the pavement or in a wall, amenity=atm to the map
    "atm": ("amenity", "atm"), "cashpoint": ("amenity", "atm"),
    # a shrine by a path or on a wall is historic=wayside_shrine
    "shrine": ("poi", "wayside_shrine"),
    # a (blue) plaque is a memorial to the map: historic=memorial, memorial=plaque / blue_plaque
    "plaque": ("poi", "memorial"),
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
    # structures the map tags man_made=* / waterway=* (a weir, a mast), in the loader's class
    "weir": ("waterway", "weir"), "mast": man_made_class("mast")[:2],
    # a flagpole standing on its own is man_made=flagpole (most are unnamed points)
    "flagpole": man_made_class("flagpole")[:2], "flagstaff": man_made_class("flagpole")[:2],
    # a pier or jetty is man_made=pier, drawn as an area (a landuse area of the SWS) or a line
    "pier": ("landuse", "pier"), "jetty": ("landuse", "pier"),
    # a beach is natural=beach, a landuse area of the SWS (often unnamed: "the beach at X")
    "beach": ("landuse", "beach"),
    # heath (open land of heather and low scrub) is natural=heath, a landuse area of the SWS
    "heath": ("landuse", "heath"), "heathland": ("landuse", "heath"),
    # British everyday places people locate by: a park's bandstand (a small roofed structure);
    # a lay-by beside a road (amenity=parking, its parking=* left open: mappers say layby,
    # street_side or lane); a dead-end street; the regional words for a narrow footpath
    # between buildings (ginnel, snicket, jitty, twitten, vennel, wynd)
    "bandstand": ("building", None), "lay-by": ("parking", None), "layby": ("parking", None),
    # outbuildings and small garden structures, mapped as buildings of their own
    # (building=gazebo, =carport, =shed ...; a polytunnel is a greenhouse of hoops and film)
    "gazebo": ("building", None), "carport": ("building", None),
    "summerhouse": ("building", None), "outbuilding": ("building", None),
    "polytunnel": ("building", "greenhouse"),
    "cul-de-sac": ("road", None),
    # a flight of steps is highway=steps: a line up its middle, or an area of the steps
    # (`grounding.kinds.drawn_as`)
    **{w: ("road", "steps") for w in ("steps", "stairs", "staircase", "stairway", "stairways",
                                        "staircases")},
    **{w: ("road", "footway") for w in ("ginnel", "snicket", "jitty", "twitten", "vennel",
                                          "wynd")},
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
              "yew": "yew", "pine": "pine", "cedar": "cedar", "maple": "maple",
              "ginkgo": "ginkgo",
              # the hedgerow, wayside and park kinds people name as readily ("the lone
              # hawthorn", "by the rowan"); not ash, lime, cherry, magnolia or walnut, which are
              # colours too ("ash grey", "magnolia walls")
              "hawthorn": "hawthorn", "rowan": "rowan", "alder": "alder",
              "hornbeam": "hornbeam", "hazel": "hazel", "holly": "holly", "larch": "larch",
              "spruce": "spruce", "fir": "fir", "cypress": "cypress", "linden": "linden",
              # a kind by its leaves, as people say it of any needled tree ("a tall conifer");
              # not "evergreen", which is also said of a hedge
              "conifer": "conifer"}


def _plural(k: str) -> str:
    if k.endswith(("ch", "ss")):
        return k + "es"  # birches, cypresses
    return k[:-1] + "ies" if k.endswith("y") and k[-2] not in "aeiou" else k + "s"  # hollies


# and in the plural ("the third of the five maples"), the kind still singular
TREE_WORDS.update({_plural(k): k for k in list(TREE_WORDS)})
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
    "launderette": ("shop", "laundry"),
    # the British bookmaker's (shop=bookmaker), said "the bookies" or "the bookie's"
    "bookies": ("shop", "bookmaker"), "bookie's": ("shop", "bookmaker"),
    "bookmakers": ("shop", "bookmaker"), "bookmaker": ("shop", "bookmaker"),
    # the American words for the same trades and places (a laundromat is a launderette)
    "laundromat": ("shop", "laundry"), "drugstore": ("shop", "chemist"),
    "diner": ("amenity", "restaurant"), "firehouse": ("amenity", "fire_station"),
    "crosswalk": ("road", None)}  # a highway=crossing, as "zebra crossing" (`compounds`)
_PRIOR.update(TRADE_NOUNS)
# Venues people meet, eat or drink at, as the map tags them ("the bar on Rua X", "the tavern by
# the bridge", "the bistro facing the square"): the amenity class, as "pub" and "cafe" are.
VENUE_NOUNS: dict[str, tuple[str, str | None]] = {
    "bar": ("amenity", "bar"), "tavern": ("amenity", "pub"), "café": ("amenity", "cafe"),
    "cafeteria": ("amenity", "cafe"), "bistro": ("amenity", "restaurant"),
    "brasserie": ("amenity", "restaurant"), "pizzeria": ("amenity", "restaurant"),
    "nightclub": ("amenity", "nightclub")}
_PRIOR.update(VENUE_NOUNS)


def venue_noun(low: str) -> bool:
    """A venue's noun, singular or plural ("bar", "Bars"): capitalised inside a sentence it
    stays (part of) a name, as a trade's noun does ("Temple Bar", "Gorsebrook Tavern")."""
    return low in VENUE_NOUNS or low.endswith("s") and low[:-1] in VENUE_NOUNS


# Class nouns that give no class as a name's last word: "Bar" ends the names of old gates and
# bars across a road ("Temple Bar", "Holborn Bars") as often as a bar's, and a trade it leaves
# open ("Kittiwake Fish Bar"), so only the common noun says the class.
UNCLASSING_NAME_ENDS = frozenset({"bar", "bars"})
_PRIOR.update(REGIONAL_NOUNS)  # the servo, the boreen, the nullah
_PRIOR.update(BORROWED_NOUNS)  # the jardim, the chafariz, the praca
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
# Street furniture the map may hold at a parked vehicle's own scale (a bus or trolley shelter, a
# car park's barrier): beside a vehicle, or as the point a row of them is counted from ("the
# third car from the barrier"), it is seen as the neighbour cars are, and the golds read it as
# context (`implicit`, `ordinals`)
VEHICLE_FURNITURE = frozenset({"shelter", "barrier"})
# Nouns of a group of like objects ("a long terrace of houses", "a row of garages"): the object is
# what follows "of", and what is said of the group (its size) is said of the target
GROUP_NOUNS = {"terrace", "row", "parade", "line", "cluster", "group", "string"}
FEATURE_NOUNS = {"door", "doors", "window", "windows", "roof", "roofs", "wall", "walls", "panel",
                 "panels", "trim", "space", "spaces", "spot", "spots", "bin", "bins", "light",
                 "lights", "design", "designs", "chimney", "sign", "lines", "marking", "markings",
                 "entrance", "units", "bed", "box", "object", "container", "containers", "trolleys",
                 # the marked bays of a parking ("in the parking bays in front of X"): no
                 # object of their own
                 "bay", "bays"}
# A named place's ways in, said after its name ("the Harlock Park gates"): the place's own, no
# word of its name
NAME_PARTS_AFTER = {"gate", "gates"}
# Features of a building that also stand on their own as a structure the map holds
# (man_made=chimney: a landuse object of the SWS): sought when a description opens with one
STANDING_FEATURES = {"chimney": man_made_class("chimney")[:2]}
UNIT_WORDS = {"car": "car", "cars": "car", "vehicle": "car", "vehicles": "car", "house": "house",
              "houses": "house", "home": "house", "homes": "house", "building": "building",
              "buildings": "building", "row": "row", "rows": "row", "column": "column",
              "columns": "column", "lane": "lane", "lanes": "lane", "aisle": "row",
              "line": "row", "lines": "row",  # "second line" of a car park: its second row
              "spot": "spot", "spots": "spot", "space": "spot", "spaces": "spot", "road": "road",
              "roads": "road", "turning": "road",  # "the second road / turning on your left"
              "parking": "parking", "lot": "parking", "van": "car", "vans": "car",
              "door": "building",
              "doors": "building"}  # "two doors down from X": the second building from X
