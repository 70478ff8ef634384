"""`NameIndex.build` (memoised normalisation, postings from one sort) equals the plain build it
replaced: one normalisation per value and a dict of posting lists, entry by entry."""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from types import MappingProxyType

import numpy as np

from worlds_flow import paths
from worlds_flow.sws.names import NameIndex, field_weight, normalize_name, trigrams


def _plain(names: Sequence[Mapping[str, str]], n_objects: int) -> NameIndex:
    pos: list[int] = []
    norms: list[str] = []
    weights: list[float] = []
    for i, nm in enumerate(names):
        seen: dict[str, int] = {}
        for key, v in nm.items():
            n = normalize_name(v)
            if not n:
                continue
            w = field_weight(key)
            e = seen.get(n)
            if e is None:
                seen[n] = len(norms)
                pos.append(i)
                norms.append(n)
                weights.append(w)
            elif w > weights[e]:
                weights[e] = w
    post: dict[str, list[int]] = {}
    ntri = np.zeros(len(norms), dtype=np.int64)
    for e, n in enumerate(norms):
        tris = trigrams(n)
        ntri[e] = len(tris)
        for t in tris:
            post.setdefault(t, []).append(e)
    keys = sorted(post)
    ptr = np.zeros(len(keys) + 1, dtype=np.int64)
    np.cumsum([len(post[k]) for k in keys], out=ptr[1:])
    idx = np.array([e for k in keys for e in post[k]], dtype=np.int64)
    return NameIndex(
        n_objects, np.array(pos, dtype=np.int64), norms, np.array(weights), ntri, keys, ptr, idx
    )


def _same(a: NameIndex, b: NameIndex) -> None:
    assert a.n_objects == b.n_objects and a.norms == b.norms and a.tri_keys == b.tri_keys
    for x, y in (
        (a.pos, b.pos),
        (a.weight_arr, b.weight_arr),
        (a.ntri, b.ntri),
        (a.post_ptr, b.post_ptr),
        (a.post_idx, b.post_idx),
    ):
        assert x.dtype == y.dtype and np.array_equal(x, y)
    assert a.exact == b.exact


def test_build_equals_the_plain_build() -> None:
    names = [
        {"name": "Café Müller", "addr:street": "Rue de la Paix", "brand": "café  müller"},
        {},
        {"name": "St Paul's", "operator": "St Pauls", "ref": "!!"},
        {"addr:street": "Rue de la Paix", "addr:city": "Monaco"},
        {"name": "Rue de la Paix", "addr:street": "Rue de la Paix"},
        {"name": "a"},
        {"ref": "X 1", "name": "x-1", "operator": "X1", "addr:street": "x 1"},  # best weight
        {"name": "\U00020000\U00020001 Tower", "alt_name": "\U0001f5fc", "brand": "ß"},  # astral
        {"name": "!!", "ref": "--"},  # only names that normalise to nothing
    ]
    _same(NameIndex.build(names, 11), _plain(names, 11))
    _same(NameIndex.build([], 0), _plain([], 0))
    _same(NameIndex.build([{}, {"name": "?"}], 2), _plain([{}, {"name": "?"}], 2))
    views = (MappingProxyType(n) for n in names)  # what a hand-built prior passes
    _same(NameIndex.build(views, 11), _plain(names, 11))


def test_build_equals_the_plain_build_on_a_city() -> None:
    from worlds_flow.sws.osm import build_prior

    m = paths.shared_map("monaco") or paths.demo_map()
    prior = build_prior(m, None)
    names = [dict(o.names) for o in prior.objects]
    assert sum(map(len, names)) > 500
    _same(NameIndex.build(names, len(names)), _plain(names, len(names)))


def test_a_name_is_normalised_once_per_process_and_the_build_keeps_out_of_that_memo() -> None:
    """The agents normalise the same names on every plan: kept per name. A map's build
    normalises each distinct value once already and must not fill (or evict) that memo."""
    normalize_name.cache_clear()
    NameIndex.build([{"name": "Café Müller"}, {"name": "St Paul's"}], 2)
    assert normalize_name.cache_info().currsize == 0
    assert normalize_name("Café  Müller") == normalize_name("Café  Müller") == "cafe muller"
    info = normalize_name.cache_info()
    assert (info.hits, info.misses) == (1, 1)


def test_ascii_names_normalise_as_unicode_ones() -> None:
    """The ASCII shortcut of the normaliser gives what the NFKD / casefold path gives."""
    import string
    import unicodedata

    from worlds_flow.sws.names import _normalized

    def full(s: str) -> str:
        d = unicodedata.normalize("NFKD", s)
        d = "".join(ch for ch in d if not unicodedata.combining(ch)).casefold()
        return " ".join(re.sub(r"[^\w]+", " ", d.replace("'", "")).split())

    samples = [string.printable, "ST. PAUL'S  Cathedral", "A_B-c/D 12", "\x00\x7f x"]
    samples += list(string.printable)
    for s in samples:
        assert _normalized(s) == full(s), s
    assert _normalized("Café  Müller") == "cafe muller"
    assert _normalized("Straße") == "strasse"
