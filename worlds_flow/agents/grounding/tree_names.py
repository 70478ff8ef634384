"""A tree's kind as people say it ("the maple", "the old oak", "the ginkgo") against the map's
botanical tags: mappers tag a tree's genus or species in Latin (genus=Acer,
species=Ginkgo biloba or ginkgo_biloba, taxon=Quercus robur), sometimes its English name
(species:en, taxon:en), and often only its leaf type. Without this a stated "maple" matched
no tree's subtype ("Acer"), and a tree tagged with its genus ranked below every untagged one."""

from __future__ import annotations

import re

from worlds_flow.sws.model import WorldObject

# The genus each common tree word names (a sycamore is Acer pseudoplatanus; a chestnut either
# the sweet chestnut, Castanea, or the horse chestnut, Aesculus)
GENERA: dict[str, frozenset[str]] = {
    "oak": frozenset({"quercus"}), "beech": frozenset({"fagus"}),
    "sycamore": frozenset({"acer"}), "chestnut": frozenset({"castanea", "aesculus"}),
    "birch": frozenset({"betula"}), "willow": frozenset({"salix"}),
    "elm": frozenset({"ulmus"}), "poplar": frozenset({"populus"}),
    "yew": frozenset({"taxus"}), "pine": frozenset({"pinus"}), "cedar": frozenset({"cedrus"}),
    "maple": frozenset({"acer"}), "ginkgo": frozenset({"ginkgo"}),
    "hawthorn": frozenset({"crataegus"}), "rowan": frozenset({"sorbus"}),
    "alder": frozenset({"alnus"}), "hornbeam": frozenset({"carpinus"}),
    "hazel": frozenset({"corylus"}), "holly": frozenset({"ilex"}), "larch": frozenset({"larix"}),
    "spruce": frozenset({"picea"}), "fir": frozenset({"abies", "pseudotsuga"}),
    "cypress": frozenset({"cupressus", "chamaecyparis", "cuprocyparis", "cupressocyparis"}),
    "linden": frozenset({"tilia"})}
# Leaf types of the needle-bearing kinds; every other kind in GENERA is broadleaved
_NEEDLED = frozenset({"yew", "pine", "cedar", "larch", "spruce", "fir", "cypress"})
# A kind said by its leaves ("a tall conifer"): any needled genus names it, and so does the
# map's leaf type, which is all many trees carry
GENERA["conifer"] = frozenset().union(*(GENERA[k] for k in _NEEDLED))
_LEAF_KINDS = {"conifer": "needleleaved"}
_NEEDLED |= frozenset(_LEAF_KINDS)
_LATIN_KEYS = ("genus", "species", "taxon")
_ENGLISH_KEYS = ("species:en", "taxon:en", "genus:en")
KIND_TAGS = (*_LATIN_KEYS, *_ENGLISH_KEYS)  # the tags that say a tree's kind


def tree_kind_fact(o: WorldObject, kind: str) -> float | None:
    """1 when the tree's botanical or English tags name the stated kind (the genus, or a species
    of it), 0.1 when they name another or its leaf type is the other one, None when its tags
    leave the kind open (the caller weighs an open tree) or the word is no tree kind known."""
    genera = GENERA.get(kind)
    if genera is None:
        return None
    latin = [_first_word(o.tags[k]) for k in _LATIN_KEYS if o.tags.get(k)]
    english = [o.tags[k].lower() for k in _ENGLISH_KEYS if o.tags.get(k)]
    if any(g in genera for g in latin) or any(kind in re.findall(r"[a-z]+", e)
                                              for e in english):
        return 1.0
    if latin or english:
        return 0.1
    leaf = o.tags.get("leaf_type")
    if kind in _LEAF_KINDS and leaf in ("broadleaved", "needleleaved"):
        return 1.0 if leaf == _LEAF_KINDS[kind] else 0.1
    if leaf in ("broadleaved", "needleleaved"):
        return 0.1 if (leaf == "needleleaved") != (kind in _NEEDLED) else None
    return None


def _first_word(value: str) -> str:
    """The genus a genus, species or taxon value begins with ("Ginkgo biloba", "ginkgo_biloba",
    "Acer"), in lower case."""
    return re.split(r"[\s_;]+", value.strip().lower(), maxsplit=1)[0]
