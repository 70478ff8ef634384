"""The name index of a prior: normalised names of every object, an exact map and trigram postings.

Built once with the prior (`sws.osm` builds it eagerly, `sws.cache` stores it as plain arrays), so
the first name query of a run pays nothing. The scoring rule is documented in `sws.query`.
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Iterable, Mapping
from functools import lru_cache
from itertools import chain

import numpy as np

FUZZY_MIN = 0.3
_WORD = re.compile(r"[^\w]+", re.UNICODE)
_FIELD_WEIGHT = {"ref": 0.95, "brand": 0.95, "operator": 0.85}


@lru_cache(maxsize=1 << 15)
def normalize_name(s: str) -> str:
    """Case-, accent- and punctuation-insensitive form of a name ("Café  Müller" -> "cafe muller",
    "St Paul's" -> "st pauls"). Kept per name: every Reasoner's plan normalises the names of the
    same few hundred objects again (`NameIndex.build` normalises each of a map's once, uncached)."""
    return _normalized(s)


def _normalized(s: str) -> str:
    if s.isascii():  # 99 % of a city's names: NFKD changes nothing, no marks, casefold is lower
        d = s.lower()
    else:
        d = unicodedata.normalize("NFKD", s)
        d = "".join(ch for ch in d if not unicodedata.combining(ch)).casefold()
    d = d.replace("'", "").replace("\u2019", "")  # St Paul's == St Pauls
    return " ".join(_WORD.sub(" ", d).split())


def field_weight(key: str) -> float:
    """How much a match on this name field counts: the object's own names 1, ref/brand 0.95,
    operator and addr:* 0.85 (a road *operated by* St Paul's is not St Paul's)."""
    if key.startswith("addr:"):
        return 0.85
    return _FIELD_WEIGHT.get(key, 1.0)


def trigrams(norm: str) -> set[str]:
    p = f"  {norm} "
    return {p[i : i + 3] for i in range(len(p) - 2)}


class NameIndex:
    """Name entries (one per distinct normalised name of an object) with trigram postings.

    ``pos[e]`` is the object position of entry ``e``; postings are CSR arrays over the sorted
    trigram list (``tri_keys``, ``post_ptr``, ``post_idx``), which is what the cache stores."""

    def __init__(
        self,
        n_objects: int,
        pos: np.ndarray,
        norms: list[str],
        weights: np.ndarray,
        ntri: np.ndarray,
        tri_keys: list[str],
        post_ptr: np.ndarray,
        post_idx: np.ndarray,
    ) -> None:
        self.n_objects = n_objects
        self.pos = pos
        self.norms = norms
        self.weight_arr = weights
        self.ntri = ntri
        self.tri_keys = tri_keys
        self.post_ptr = post_ptr
        self.post_idx = post_idx
        self._tri = {t: k for k, t in enumerate(tri_keys)}
        self.exact: dict[str, list[int]] = {}
        for e, n in enumerate(norms):
            self.exact.setdefault(n, []).append(e)

    @classmethod
    def build(cls, names: Iterable[Mapping[str, str]], n_objects: int) -> NameIndex:
        """From each object's name fields (aligned with the prior's objects). A city repeats its
        names (street names in ``addr:street``, cities, postcodes): each distinct value is
        normalised once and each distinct name's trigrams are found once, and the postings are
        one sort of (trigram, entry) pairs instead of a dict of Python lists."""
        pos: list[int] = []
        norms: list[str] = []
        weights: list[float] = []
        norm_of: dict[str, str] = {}
        for i, nm in enumerate(names):
            if not nm:  # most objects of a city (buildings, roads) carry no name field
                continue
            seen: dict[str, int] = {}
            for key, v in nm.items():
                n = norm_of.get(v)
                if n is None:
                    n = norm_of[v] = _normalized(v)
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
        # trigram ids of each distinct name, then of each entry
        tri_id: dict[str, int] = {}
        name_tris: dict[str, list[int]] = {}
        for n in norms:
            if n not in name_tris:
                name_tris[n] = [tri_id.setdefault(t, len(tri_id)) for t in trigrams(n)]
        per_entry = [name_tris[n] for n in norms]
        ntri = np.array([len(t) for t in per_entry], dtype=np.int64)
        keys = sorted(tri_id)
        rank = np.zeros(len(keys), dtype=np.int64)
        rank[[tri_id[k] for k in keys]] = np.arange(len(keys))
        flat = np.fromiter(chain.from_iterable(per_entry), dtype=np.int64, count=int(ntri.sum()))
        tri = rank[flat]
        entry = np.repeat(np.arange(len(norms), dtype=np.int64), ntri)
        order = np.lexsort((entry, tri))  # by trigram, entries ascending within each
        ptr = np.zeros(len(keys) + 1, dtype=np.int64)
        np.cumsum(np.bincount(tri, minlength=len(keys)), out=ptr[1:])
        return cls(
            n_objects,
            np.array(pos, dtype=np.int64),
            norms,
            np.array(weights, dtype=float),
            ntri,
            keys,
            ptr,
            entry[order],
        )

    def postings(self, tri: str) -> np.ndarray | None:
        k = self._tri.get(tri)
        if k is None:
            return None
        return self.post_idx[self.post_ptr[k] : self.post_ptr[k + 1]]

    def scores(self, query: str, fuzzy: bool) -> np.ndarray:
        """Best name score per object position for ``query`` (0 = no match)."""
        out = np.zeros(self.n_objects)
        q = normalize_name(query)
        if not q:
            return out
        for e in self.exact.get(q, ()):
            p = int(self.pos[e])
            out[p] = max(out[p], float(self.weight_arr[e]))
        if not fuzzy or not self.norms:
            return out
        qt = trigrams(q)
        lists = [pl for t in qt if (pl := self.postings(t)) is not None]
        if not lists:
            return out
        shared = np.bincount(np.concatenate(lists), minlength=len(self.norms))
        # trigram similarity for every name at once
        entry = 0.75 * 2.0 * shared / (len(qt) + self.ntri)
        entry[entry < FUZZY_MIN] = 0.0
        # word / substring matches need every inner trigram of the query: check only those
        inner = {q[i : i + 3] for i in range(max(len(q) - 2, 0))} or {q}
        qwords = set(q.split())
        for e in np.flatnonzero(shared >= len(inner)).tolist():
            n = self.norms[e]
            if n == q:
                entry[e] = 1.0
            elif qwords <= set(n.split()):
                entry[e] = 0.9
            elif q in n:
                entry[e] = 0.8
        entry *= self.weight_arr
        np.maximum.at(out, self.pos, entry)
        return out
