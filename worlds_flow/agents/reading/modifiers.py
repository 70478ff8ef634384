"""The reading's modifier words: colours, sizes, shapes, roof shapes, materials, superlatives and
comparatives, numbers and ordinals, the extremes, sides and directions (and the relations each
inverts), storey words, denominations.

Colours and roof shapes are the perception lexicon's (`worlds_flow.perception.lexicon`), so the
concepts the Reasoners propose are the ones the segmenter knows. Entries are general English,
never words of one description.
"""

from __future__ import annotations

from worlds_flow.perception import lexicon

COLOUR_WORDS: dict[str, str] = lexicon.colour_words()  # word or two-word phrase -> palette name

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

# Church denominations: a capitalised adjective of a generic noun ("the Baptist chapel"), not a
# name of its own.
DENOMINATIONS = {"baptist", "methodist", "catholic", "anglican", "presbyterian", "lutheran",
                 "orthodox", "evangelical", "quaker", "unitarian", "pentecostal",
                 "congregational", "wesleyan", "protestant", "episcopal", "reformed"}
# Adjectives of a faith (the map's religion=*): like a denomination, a capitalised adjective of
# a generic noun ("the Buddhist temple", "the Sikh gurdwara"), not a name of its own
RELIGIONS = {"jewish": "jewish", "muslim": "muslim", "islamic": "muslim", "buddhist": "buddhist",
             "hindu": "hindu", "sikh": "sikh"}

# compass letters, as sides and directions are written out ("the NE corner", "W 42nd St",
# "Peachtree St NE", "S of X", "N-bound")
COMPASS = {"N": "north", "S": "south", "E": "east", "W": "west", "NE": "northeast",
           "NW": "northwest", "SE": "southeast", "SW": "southwest"}
