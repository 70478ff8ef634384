"""The reading's discourse words: determiners and pronouns, the function words that never belong
to a name, the labels of form-style writing, route and junction verbs, the modifiers of a generic
road, the words that open a clause. Entries are general English, never words of one description.
"""

from __future__ import annotations

DETERMINERS = {"a", "an", "the", "this", "that", "these", "those", "my", "your", "its", "their",
               "his", "her", "our", "another", "one", "some", "any", "each", "every", "said"}
OWNERS = {"my", "our", "your", "his", "her", "their"}  # determiners that say whose it is
PRONOUNS = {"it", "them", "they", "this", "these", "those", "itself"}
# Verbs that set a look-alike aside ("skip the huge stadium pitch; the nearest one ... is the
# target"): what they take is not sought, nor is its measure the target's
SET_ASIDE = frozenset({"skip", "ignore", "forget", "disregard"})
# Verbs that join two streets at a junction ("the corner where A meets B").
JUNCTION_VERBS = {"meets", "meet", "joins", "crosses"}
# Verbs by which a named place holds objects ("X has several courts", "X holds four ponds"): a
# verb after a name, never a word of it.
HOLDING_VERBS = {"has", "have", "contains", "contain", "holds", "hold"}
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
    "both", "either", "neither", "none", "each", "every", "all", "some", "any", "one", "ones",
    "two", "three",
    "first", "second", "third", "last", "final", "far", "close", "up", "down", "off", "out",
    "into", "onto", "over", "under", "above", "below", "along", "around", "toward", "towards",
    "through",
    "when", "where", "while", "if", "then", "than", "as", "so", "but", "because", "like",
    "looks", "look", "visible", "seen", "named", "called", "entrance", "opposite", "part",
    "section", "area", "type", "kind", "identically", "colored", "coloured", "color", "colour",
    "multi", "light", "dark", "bright", "big", "large", "small", "long", "narrow", "tall",
    "open", "massive", "aerially", "straight", "ahead", "inset", "marked", "respectively",
    "can", "will", "would", "should", "could", "get", "see", "find", "go", "fly", "take",
    "please", "lower", "upper", "roofed", "windows", "doors", "roof", "walls", "wall", "bin",
    "that's", "there's", "what's", "who's", "aren't", "isn't", "don't",
    # a question's contracted word ("Where's the X?", "How's ..."): asks for the name, no word of it
    "where's", "which's", "how's", "when's", "why's",
    "i'm", "im", "we're", "they're", "let's", "want", "need", "searching", "trying",
    # a speaker's contractions ("I'd say around 2300 m2", "You'll see it"): a pronoun, no name
    "i'd", "i'll", "i've", "we'd", "we'll", "we've", "you'd", "you'll", "you've", "they'd",
    "they'll", "they've", "he's", "she's", "it'll", "it'd",
    "public", "private", "pedestrian", "residential", "commercial", "historic", "modern",
    "shopping", "among", "amongst", "pick", "choose", "high", "storeys", "stories", "floors",
    "adjoining", "stands", "stand", "lies", "lie", "sits", "sit", "touch", "touches", "do",
    # their past forms, as British speech places a thing ("sat in the lay-by"): no name word
    "sat", "stood",
    # an adverb of place that opens a locating phrase ("Somewhere between A and B is ..."):
    # no name, though capitalised at a sentence's start
    "somewhere",
    "pass", "passing", "start", "turn", "keep", "reach", "reaches", "hit", "come", "arrive",
    "does", *JUNCTION_VERBS, *HOLDING_VERBS,
    # hedges and words of time: they open or follow a name, never belong to one ("About 50 m
    # north of ...", "until X ends", "I passed X earlier")
    "about", "approximately", "roughly", "nearly", "almost", "maybe", "perhaps", "probably",
    "until", "till", "earlier", "later", "today", "yesterday", "ago", "again", "already",
    "still", "now", "nowadays", "once", "tonight", "tomorrow",
    # how far along a way ("Halfway along X on the left, ..."): no name word at a sentence start
    "halfway", "midway", "partway",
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
# The lower-case words inside a proper name ("City of London", "Place de la Concorde")
CONNECTORS = {"of", "the", "and", "de", "la", "le", "du", "del", "da", "von", "der", "des", "do",
              "dos", "das"}
# Labels of form-style writing ("Target: black sedan. Location: 3rd spot ..."): before a colon
# (or "Target is ...") at a sentence start they name a field, not a place. The location labels
# open a clause about the target.
# The attribute labels ("Colour: blue", "Roof: grey") open a clause about the target too, and the
# value reads as if written before the label ("blue colour", "grey roof").
ATTRIBUTE_LABELS = {"colour", "color", "colours", "colors", "roof", "walls", "wall", "size",
                    "shape", "material", "storeys", "stories", "floors", "levels", "height"}
LABEL_WORDS = {"target", "object", "vehicle", "item", "location", "position", "where",
               "landmark", "landmarks", "details", "description", "notes", "note", "place",
               "spot", "subject", "what", "street", "road", "address",
               "point",  # "Meeting point:", "Drop-off Point:": a field, no place of the map
               *ATTRIBUTE_LABELS}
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
