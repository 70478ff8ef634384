"""The reading's multi-word object nouns ("car park", "cricket ground", "pedestrian street"):
matched before single words, the last word is the head. Entries are general English, never
words of one description.
"""

from __future__ import annotations

from worlds_flow.agents.reading.nouns import FIELD_SPORTS, MEASURE_NOUNS
from worlds_flow.agents.reading.regional_places import REGIONAL_COMPOUNDS
from worlds_flow.sws.classify import man_made_class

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
    # a lawn the words call a park's ("the park lawns") is the park's own green, which maps
    # draw as its leisure=park pieces (`KIN_CLASSES`: people call a park a lawn)
    ("park", "lawn"): ("park", None), ("park", "lawns"): ("park", None),
    ("housing", "complex"): ("building", "apartments"),
    ("apartment", "complex"): ("building", "apartments"),
    ("apartment", "building"): ("building", "apartments"),
    # the building=* use a plain adjective states ("a public building" is building=public)
    **{(use, noun): ("building", sub) for use, sub in (
        ("public", "public"), ("residential", "residential"), ("commercial", "commercial"),
        ("retail", "retail"), ("industrial", "industrial"), ("office", "office"),
        ("apartment", "apartments")) for noun in ("building", "buildings")},
    ("storage", "units"): ("building", "garages"), ("storage", "unit"): ("building", "garages"),
    # a utility's building (telecom=exchange, a pumping station): a building of no use tag
    ("telephone", "exchange"): ("building", None), ("pumping", "station"): ("building", None),
    # where caravans stand is a site (tourism=caravan_site), no vehicle
    ("caravan", "park"): ("poi", "caravan_site"), ("caravan", "site"): ("poi", "caravan_site"),
    ("trailer", "park"): ("poi", "caravan_site"),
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
    ("skate", "park"): ("pitch", "skateboard"),  # leisure=pitch, sport=skateboard
    # a ramp or a bowl to skate on is the same pitch, no motorway slip road ("the skate ramp")
    **{(skate, head): ("pitch", "skateboard") for skate in ("skate", "skateboard")
       for head in ("ramp", "ramps", "bowl")},
    ("skateboard", "park"): ("pitch", "skateboard"),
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
    # a fenced place where dogs may run off the leash is the map's leisure=dog_park ("the dog
    # run", "an off-leash area")
    **{(dog, noun): ("park", "dog_park") for dog in ("dog", "dogs", "off-leash")
       for noun in ("park", "area", "run", "enclosure", "pen", "zone")},
    # a community garden of plots is mapped landuse=allotments
    ("community", "garden"): ("landuse", "allotments"),
    ("community", "gardens"): ("landuse", "allotments"),
    ("train", "station"): ("building", "train_station"),
    ("car", "parks"): ("parking", None), ("town", "hall"): ("building", "townhall"),
    ("city", "hall"): ("building", "townhall"), ("shopping", "centre"): ("building", "retail"),
    ("shopping", "center"): ("building", "retail"), ("shopping", "mall"): ("building", "retail"),
    # the American row of shops with a parking lot before it (shop=mall / landuse=retail)
    ("strip", "mall"): ("shop", "mall"), ("strip", "malls"): ("shop", "mall"),
    ("convenience", "store"): ("shop", "convenience"), ("grocery", "store"): ("shop",
                                                                            "supermarket"),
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
    # a health or medical centre is a doctors' practice (amenity=doctors)
    ("health", "centre"): ("amenity", "doctors"), ("health", "center"): ("amenity", "doctors"),
    ("medical", "centre"): ("amenity", "doctors"), ("medical", "center"): ("amenity", "doctors"),
    ("community", "centre"): ("building", None), ("community", "center"): ("building", None),
    ("office", "block"): ("building", "office"), ("office", "blocks"): ("building", "office"),
    # "pedestrian" turns a way or a place of any kind into the pedestrian area the map draws
    # (highway=pedestrian as an area): "the pedestrian terrace" is no street of houses; a deck,
    # platform or concourse for walkers is the raised one (an area on a layer above the ground)
    **{("pedestrian", noun): ("plaza", "pedestrian")
       for noun in ("area", "zone", "square", "courtyard", "street", "walk", "precinct",
                    "terrace", "mall", "way", "plaza", "deck", "platform", "concourse")},
    # a walking street is a pedestrian street (the "walking street" of many cities' names)
    ("walking", "street"): ("plaza", "pedestrian"), ("walking", "streets"): ("plaza", "pedestrian"),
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
    # a tram's stop is the map's railway=tram_stop, a point of interest (no highway=* point)
    ("tram", "stop"): ("poi", "tram_stop"), ("streetcar", "stop"): ("poi", "tram_stop"),
    ("trolley", "stop"): ("poi", "tram_stop"),
    # a house on a street corner ("the corner house"): a house, not the corner of one
    **{("corner", noun): ("building", "house") for noun in ("house", "cottage", "terrace")},
    ("corner", "building"): ("building", None), ("corner", "property"): ("building", None),
    # the trade said with its shop's "-s" or "-'s" as well ("the dry cleaners"): shop=dry_cleaning
    **{("dry", noun): ("shop", "dry_cleaning")
       for noun in ("cleaner", "cleaners", "cleaner's", "cleaning")},
    ("railway", "line"): ("railway", None), ("railway", "track"): ("railway", None),
    # where a road crosses a railway (railway=level_crossing, a node of the line)
    ("level", "crossing"): ("railway", "level_crossing"),
    ("railway", "crossing"): ("railway", "level_crossing"),
    # where people cross a road on foot (a highway=crossing node, or a highway=footway with
    # footway=crossing where drawn as a way: the highway kind left open): the British kinds by
    # their signals, and the plain words
    **{(kind, "crossing"): ("road", None) for kind in (
        "zebra", "pelican", "puffin", "toucan", "pedestrian", "school")},
    ("rail", "line"): ("railway", None), ("war", "memorial"): ("poi", "memorial"),
    # a monument's form the map tags in monument=* (historic=monument, monument=totem_pole)
    ("totem", "pole"): ("poi", "totem_pole"),
    ("flag", "pole"): man_made_class("flagpole")[:2],
    ("flag", "staff"): man_made_class("flagpole")[:2],
    ("playing", "fields"): ("pitch", None), ("playing", "field"): ("pitch", None),
    ("golf", "course"): ("landuse", "golf_course"), ("running", "track"): ("pitch", "running"),
    # a miniature golf course (leisure=miniature_golf): "mini" is a car model and "golf" alone
    # names nothing, so only the compound says it ("the mini golf", "crazy golf course")
    **{(kind, "golf"): ("landuse", "miniature_golf")
       for kind in ("mini", "miniature", "crazy", "adventure")},
    ("athletics", "track"): ("pitch", "running"), ("housing", "estate"): ("landuse", "residential"),
    ("industrial", "estate"): ("landuse", "industrial"),
    # a plot of land named by its use is that landuse=* (a substation's plot: landuse=industrial)
    **{(use, noun): ("landuse", use) for use in ("industrial", "residential", "commercial",
                                                  "retail") for noun in ("plot", "site")},
    # paving makes the open space a square, not a sports court or a lawn ("a paved court"),
    # and so it makes a piece said with a plain piece noun ("the paved bit round the back of X")
    **{("paved", noun): ("plaza", None) for noun in ("area", "court", "space", "yard",
                                                     "courtyard", "square", *MEASURE_NOUNS)},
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
    ("people", "carrier"): ("vehicle", "van"),  # the British minivan (`nouns`: "mpv")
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
    # tenpin bowling is played indoors: the map's leisure=bowling_alley, on its building (no
    # back lane, which a lone "alley" is)
    ("bowling", "alley"): ("building", "bowling_alley"),
    ("bowling", "alleys"): ("building", "bowling_alley"),
    # the buildings of a sports ground, which people locate its pitches by
    ("changing", "room"): ("building", None), ("club", "house"): ("building", None),
    ("sports", "hall"): ("building", "sports_centre"),
    # a room or a hall kept for prayer (a musalla, a multi-faith room) is mapped as what it is
    # for, amenity=place_of_worship, often a point in a building of another use
    **{("prayer", head): ("place_of_worship", None) for head in (
        "room", "rooms", "hall", "halls", "house")},
    # a hall named for who uses it is a building of its own, not the church or the village
    **{(user, "hall"): ("building", None) for user in ("church", "village", "parish", "scout")},
}
# the car yard, the nature strip, the milk bar, the petrol bunk
COMPOUNDS.update(REGIONAL_COMPOUNDS)
