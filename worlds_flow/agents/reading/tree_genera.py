"""A tree's botanical genus written, as botany writes it, with a capital ("twelve Robinia trees",
"the Platanus tree by the gate", "a Tilia cordata tree"): the kind of tree, no proper name. Read
as written, the capital made the genus a named anchor and cut the counted trees off the clause
("X has twelve Robinia trees round it; I want the one closest to Y" read X as the target). The
genus and its species word are lowered before a tree noun, as "twelve lime trees" is read.
So is an English tree kind that takes a capital only because it opens a sentence ("Yew tree,
one of the two called X"): read as written, "Yew" became the tree's name and the name given
after "called" was lost."""

from __future__ import annotations

import re

from worlds_flow.agents.reading.nouns import TREE_WORDS

# Latin genera of trees planted in towns and parks (general botany, not one description's)
LATIN_GENERA = frozenset({
    "abies", "acer", "aesculus", "ailanthus", "alnus", "amelanchier", "araucaria", "betula",
    "carpinus", "castanea", "catalpa", "cedrus", "celtis", "cercis", "chamaecyparis",
    "cornus", "corylus", "crataegus", "cupressus", "eucalyptus", "fagus", "fraxinus",
    "ginkgo", "gleditsia", "ilex", "juglans", "koelreuteria", "larix", "liquidambar",
    "liriodendron", "magnolia", "malus", "metasequoia", "morus", "ostrya", "paulownia",
    "picea", "pinus", "platanus", "populus", "prunus", "pseudotsuga", "pterocarya", "pyrus",
    "quercus", "robinia", "salix", "sequoia", "sequoiadendron", "sophora", "sorbus",
    "styphnolobium", "taxodium", "taxus", "thuja", "tilia", "ulmus", "zelkova",
})
_TREE_NOUNS = r"(?:trees?|saplings?)"
_GENUS_BEFORE_TREE = re.compile(
    rf"\b(?P<genus>[A-Z][a-z]+)(?P<species>\s+[a-z]+)?(?=\s+{_TREE_NOUNS}\b)")
# an English kind right before a tree noun where a sentence starts (mid-sentence a capital there is
# a name's: "the Royal Oak tree")
_KIND_OPENING = re.compile(
    rf"(?:^|(?<=[.!?]\s)|(?<=\n))\s*(?P<kind>[A-Z][a-z]+)(?=\s+{_TREE_NOUNS}\b)")


def genera_lowered(text: str) -> str:
    """The text with each capitalised tree genus (and the species word after it) that stands
    before a tree noun in lower case; every other capital as written."""
    def lowered(m: re.Match[str]) -> str:
        if m.group("genus").lower() not in LATIN_GENERA:
            return m.group(0)
        return m.group(0).lower()
    def kind_lowered(m: re.Match[str]) -> str:
        return m.group(0).lower() if m.group("kind").lower() in TREE_WORDS else m.group(0)
    return _KIND_OPENING.sub(kind_lowered, _GENUS_BEFORE_TREE.sub(lowered, text))
