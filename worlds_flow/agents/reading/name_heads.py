"""Name heads: the last word of a proper name says its class ("Priory Road", "St Mary's
Church", "Marienplatz"), and the street and square words other languages write before or
into a name. Part of the reading's vocabulary (`vocab`), whose trades (`nouns`) a name may end in.
"""

from __future__ import annotations

import unicodedata

from worlds_flow.agents.reading.nouns import TRADE_NOUNS

ROAD_HEADS = {"road", "roads", "street", "st", "drive", "lane", "avenue", "ave", "way", "close",
              "place", "crescent", "terrace", "gardens", "grove", "walk", "row", "hill",
              "parade", "causeway", "boulevard", "highway", "mews", "rd", "pl", "cres", "ter",
              # British street types that are ordinary words elsewhere ("Station Approach",
              # "Church Rise", "Mill Vale", "Lapwing Quay"): they end a capitalised name only
              "approach", "rise", "vale", "quay",
              # the North-American street suffixes, written out and abbreviated
              "blvd", "dr", "ln", "ct", "hwy", "pkwy", "parkway", "freeway", "expressway",
              # "Str." as German and English writers shorten Straße and Street after a name
              "str"}
# Words that make a route number a road's name ("Route 9", "Rt. 30", "Hwy 101").
ROUTE_WORDS = {"route", "rt", "rte", "hwy", "highway", "interstate", "us", "sr"}
# Street names that carry their class in the word itself (Klenzestraße, Keskuskatu,
# Mannerheimintie, Kalverstraat) or lead with it (Rua do Sol, Avenida da Liberdade, Rue de Rivoli).
STREET_SUFFIXES = ("straße", "strasse", "gasse", "allee", "katu", "tie", "kuja", "straat", "gatan",
                   "vägen", "gade", "vej")
# Bridge names that carry their class in the word itself (Pitkäsilta, Oberbaumbrücke,
# Magere Brug, Västerbron): a bridge, a way of the map as "X Bridge" is
BRIDGE_SUFFIXES = ("silta", "brücke", "bruecke", "brug", "bron")
# "-gate" is the same Norse street word, but only where it is the whole name: the one-word street
# names of northern English towns (Westgate, Kirkgate, Briggate); in a longer or hyphenated name it
# is a place or a dedication ("St Giles-without-Cripplegate" is a church).
ONE_WORD_STREET_SUFFIXES = ("gate",)
STREET_PREFIXES = {"rua", "avenida", "travessa", "calçada", "rue", "via", "calle", "viale",
                   "alameda", "estrada", "viela", "beco", "paseo", "carrer", "avinguda", "strada",
                   "corso", "boulevard", "chemin"}
# Square names that carry their class in a leading word or a suffix (Piazza Navona, Praça do
# Comércio, Marienplatz, Rembrandtplein, Kauppatori)
SQUARE_PREFIXES = {"piazza", "piazzale", "plaza", "praça", "plaça", "largo", "plac", "placa"}
SQUARE_SUFFIXES = ("platz", "plein", "torget", "tori", "plads")
# Class words other languages write before a name (Jardim de João Chagas, Igreja de São
# Francisco, Parc de la Tête d'Or, Chiesa di San Marco): the first word says its class.
# ("Parque" is no such word: a "Parque Estacionamento" is a car park.)
LEADING_HEADS: dict[str, tuple[str, str | None]] = {
    **{w: ("park", None) for w in ("jardim", "jardín", "jardin", "giardino", "giardini",
                                   "parc", "parco")},
    **{w: ("place_of_worship", None) for w in (
        "igreja", "iglesia", "église", "eglise", "chiesa", "capela", "capilla", "chapelle",
        "cappella", "basílica", "basilique", "catedral", "cathédrale", "cattedrale")},
    **{w: ("water", "fountain") for w in ("chafariz", "fuente", "fontaine", "fontana")},
    **{w: ("school", None) for w in ("escola", "escuela", "école", "scuola", "liceu", "liceo")},
}

def _unaccented(word: str) -> str:
    """The word as written without its accents ("praca" for "praça")."""
    return "".join(c for c in unicodedata.normalize("NFD", word) if not unicodedata.combining(c))


# Annotators drop the accents of another language's class words ("praca dos poveiros", "calcada
# de ...", "basilica de ..."): the plain spelling leads a name as the accented one does.
STREET_PREFIXES |= {_unaccented(w) for w in STREET_PREFIXES}
SQUARE_PREFIXES |= {_unaccented(w) for w in SQUARE_PREFIXES}
LEADING_HEADS |= {_unaccented(w): head for w, head in LEADING_HEADS.items()}
# Class words German writes into a compound name (Merkurbrunnen, Frauenkirche, Justizgebäude):
# the name's last word, or the first of a longer one ("Justizgebäude Maxburgstraße": the court
# building on that street, not the street), says its class.
COMPOUND_HEADS: dict[str, tuple[str, str | None]] = {
    "brunnen": ("water", "fountain"), "kirche": ("place_of_worship", None),
    "gebäude": ("building", None), "gebaeude": ("building", None),
}
# The articles and prepositions inside such names ("do Campo", "della Signoria", "du Marché")
NAME_LINKS = frozenset({"de", "do", "da", "dos", "das", "du", "des", "del", "della", "delle",
                        "dello", "dei", "degli", "di", "la", "le", "les", "el", "los", "las"})
NAME_HEADS: dict[str, tuple[str, str | None]] = {
    **{w: ("road", None) for w in ROAD_HEADS},
    "square": ("plaza", None), "plaza": ("plaza", None), "bridge": ("road", None),
    "building": ("building", None), "buildings": ("building", None), "house": ("building", None),
    "hall": ("building", None), "tower": ("building", None), "lodge": ("building", None),
    "cottage": ("building", None), "court": ("building", None), "suite": ("building", None),
    "centre": ("building", None), "center": ("building", None), "hotel": ("building", "hotel"),
    "station": ("building", "train_station"), "market": ("building", None),
    "hospital": ("building", "hospital"), "yard": ("building", None),
    "library": ("building", None), "museum": ("building", None), "gallery": ("building", None),
    "laboratory": ("building", None), "school": ("school", None), "college": ("school", None),
    "university": ("school", None), "church": ("place_of_worship", None),
    "chapel": ("place_of_worship", None), "cathedral": ("place_of_worship", None),
    "mosque": ("place_of_worship", None), "temple": ("place_of_worship", None),
    "park": ("park", None), "garden": ("park", None), "gardens_park": ("park", None),
    "rec": ("park", None),  # "Ashfield Rec": a recreation ground
    "common": ("grass", None),  # "Midsummer Common": common land, leisure=common (grass)
    "river": ("waterway", "river"),
    "canal": ("waterway", "canal"), "lake": ("water", None), "pond": ("water", None),
    "store": ("shop", None), "shop": ("shop", None), "supermarket": ("shop", "supermarket"),
    "pub": ("amenity", "pub"), "inn": ("amenity", "pub"), "cafe": ("amenity", "cafe"),
    "restaurant": ("amenity", "restaurant"), "motors": ("shop", "car"),
    "ground": ("pitch", None),  # "X Recreation Ground", "X Cricket Ground": a sports ground
    # "the Bretherdale estate", "Fenwick Industrial Estate": a named estate is land of one use
    # (landuse=residential / =industrial), the use left to the map
    "estate": ("landuse", None),
    **TRADE_NOUNS,
}
