"""Class words of another language left untranslated as common nouns ("the jardim by Largo X",
"the one with the chafariz in it", "the praca behind the market"): annotators of a foreign city
keep the local word for the kind of place. `nouns` takes them into the reading's vocabulary, so
they are read as the English words for the same places are. Only words that are no English word
(not "place", "parc", "via"); the church words are left to the possessive church names
(`owners`), which read them inside a name.
"""

from __future__ import annotations

# Single words -> (SWS class, subtype), with and without their accents
BORROWED_NOUNS: dict[str, tuple[str, str | None]] = {
    # a garden or small park (Portuguese, Spanish, Italian)
    **{w: ("park", "garden") for w in ("jardim", "jardín", "giardino")},
    # a town square
    **{w: ("plaza", None) for w in ("praça", "praca", "piazza", "plaça")},
    # a public fountain (Portuguese chafariz, Spanish fuente, Italian fontana)
    **{w: ("water", "fountain") for w in ("chafariz", "fuente", "fontana")},
}
