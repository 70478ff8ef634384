"""The reading's vocabulary, gathered for the call sites that read it as one table
(`from worlds_flow.agents.reading import vocab as V`, in some thirty modules): the object nouns
(`nouns`), the multi-word nouns (`compounds`), the modifier words (`modifiers`) and the discourse
words (`discourse`). New code imports from the module that holds the word; the heads of proper
names are `name_heads`.
"""

from __future__ import annotations

from worlds_flow.agents.reading.compounds import COMPOUNDS
from worlds_flow.agents.reading.discourse import (
    ATTRIBUTE_LABELS,
    CLAUSE_WORDS,
    COMMON,
    DETERMINERS,
    JUNCTION_VERBS,
    LABEL_WORDS,
    LOCATION_LABELS,
    PRONOUNS,
    ROAD_LABELS,
    ROAD_MODIFIERS,
    ROUTE_VERBS,
    SET_ASIDE,
)
from worlds_flow.agents.reading.modifiers import (
    COLOUR_WORDS,
    COMPARATIVE_WORDS,
    COMPASS,
    DENOMINATIONS,
    DIRECTIONS,
    EXTREME_WORDS,
    INVERSE,
    LEVEL_WORDS,
    MATERIAL_WORDS,
    NUMBER_WORDS,
    ORDINAL_WORDS,
    ROOF_SHAPE_WORDS,
    SHAPE_WORDS,
    SIDE_ADJECTIVES,
    SIDE_WORDS,
    SIZE_WORDS,
    SUPERLATIVE_WORDS,
)
from worlds_flow.agents.reading.nouns import (
    _PRIOR,
    _VEHICLES,
    BARRIERS,
    CAR_MAKES,
    ELLIPTIC_NOUNS,
    FEATURE_NOUNS,
    FIELD_SPORTS,
    GROUP_NOUNS,
    MEASURE_NOUNS,
    MEASURE_PLURALS,
    PART_NOUNS,
    STANDING_FEATURES,
    TRADE_NOUNS,
    TREE_WORDS,
    UNCLASSING_NAME_ENDS,
    UNIT_WORDS,
    USE_ADJECTIVES,
    USE_KINDS,
    VEHICLE_NOUNS,
    VEHICLE_PLACES,
    VEHICLE_TYPES,
    building_use,
)

__all__ = [
    "ATTRIBUTE_LABELS", "BARRIERS", "CAR_MAKES", "CLAUSE_WORDS", "COLOUR_WORDS", "COMMON",
    "COMPARATIVE_WORDS", "COMPASS", "COMPOUNDS", "DENOMINATIONS", "DETERMINERS", "DIRECTIONS",
    "ELLIPTIC_NOUNS", "EXTREME_WORDS", "FEATURE_NOUNS", "FIELD_SPORTS", "GROUP_NOUNS",
    "INVERSE", "JUNCTION_VERBS", "LABEL_WORDS", "LEVEL_WORDS", "LOCATION_LABELS",
    "MATERIAL_WORDS", "MEASURE_NOUNS", "MEASURE_PLURALS", "NUMBER_WORDS", "ORDINAL_WORDS",
    "PART_NOUNS", "PRONOUNS", "ROAD_LABELS", "ROAD_MODIFIERS", "ROOF_SHAPE_WORDS",
    "ROUTE_VERBS", "SET_ASIDE", "SHAPE_WORDS", "SIDE_ADJECTIVES", "SIDE_WORDS", "SIZE_WORDS",
    "STANDING_FEATURES", "SUPERLATIVE_WORDS", "TRADE_NOUNS", "TREE_WORDS",
    "UNCLASSING_NAME_ENDS", "UNIT_WORDS",
    "USE_ADJECTIVES", "USE_KINDS", "VEHICLE_NOUNS", "VEHICLE_PLACES", "VEHICLE_TYPES",
    "_PRIOR", "_VEHICLES", "building_use",
]
