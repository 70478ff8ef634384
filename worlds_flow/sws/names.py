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
from operator import methodcaller

import numpy as np

FUZZY_MIN = 0.3
_WORD = re.compile(r"[^\w]+", re.UNICODE)
_FIELD_WEIGHT = {"ref": 0.95, "brand": 0.95, "operator": 0.85}
_values = methodcaller("values")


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


def name_trigrams(norms: list[str]) -> tuple[list[str], np.ndarray, np.ndarray]:
    """The `trigrams` of each name at once: (the sorted distinct trigrams, CSR pointers per name,
    each name's trigram ranks ascending). A trigram is three code points (< 2**21 each), so one
    int64 per trigram orders exactly as the strings do, and the sets are sorts of those."""
    pad = [f"  {n} " for n in norms]
    lens = np.fromiter(map(len, pad), dtype=np.int64, count=len(pad))
    cp = np.frombuffer("".join(pad).encode("utf-32-le", "surrogatepass"), dtype=np.uint32)
    cp = cp.astype(np.int64)
    nwin = lens - 2  # each padded name has 3 chars at least
    win_ptr = np.zeros(len(pad) + 1, dtype=np.int64)
    np.cumsum(nwin, out=win_ptr[1:])
    at = np.arange(int(win_ptr[-1]), dtype=np.int64)
    at += np.repeat(np.cumsum(lens) - lens - win_ptr[:-1], nwin)
    code = (cp[at] << 42) | (cp[at + 1] << 21) | cp[at + 2]
    ucode = np.sort(code)
    ucode = ucode[np.r_[True, ucode[1:] != ucode[:-1]]] if len(ucode) else ucode
    rank = np.searchsorted(ucode, code)
    owner = np.repeat(np.arange(len(pad), dtype=np.int64), nwin)
    pairs = np.sort(owner * len(ucode) + rank)
    pairs = pairs[np.r_[True, pairs[1:] != pairs[:-1]]] if len(pairs) else pairs
    p_owner, p_rank = np.divmod(pairs, max(len(ucode), 1))
    ptr = np.zeros(len(pad) + 1, dtype=np.int64)
    np.cumsum(np.bincount(p_owner, minlength=len(pad)), out=ptr[1:])
    chars = np.stack([ucode >> 42, (ucode >> 21) & 0x1FFFFF, ucode & 0x1FFFFF], axis=1)
    s = chars.astype(np.uint32).tobytes().decode("utf-32-le", "surrogatepass")
    return [s[i : i + 3] for i in range(0, len(s), 3)], ptr, p_rank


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
        self._tri = dict(zip(tri_keys, range(len(tri_keys)), strict=True))
        # the entries of each distinct name, ascending: grouped by one sort, sliced in C (a cache
        # load builds this too, so no per-entry Python step)
        distinct = list(dict.fromkeys(norms))
        of = dict(zip(distinct, range(len(distinct)), strict=True))
        ids = np.fromiter(map(of.__getitem__, norms), dtype=np.int64, count=len(norms))
        grouped = np.argsort(ids, kind="stable").tolist()
        ends = np.cumsum(np.bincount(ids, minlength=len(distinct))).tolist()
        entries = map(grouped.__getitem__, map(slice, [0, *ends[:-1]], ends))
        self.exact: dict[str, list[int]] = dict(zip(distinct, entries, strict=True))

    @classmethod
    def build(cls, names: Iterable[Mapping[str, str]], n_objects: int) -> NameIndex:
        """From each object's name fields (aligned with the prior's objects). A city repeats its
        names (street names in ``addr:street``, cities, postcodes): each distinct value is
        normalised once, and the rest is array work over all fields at once (entries, trigrams,
        postings), with no Python step per field or per trigram."""
        names = names if isinstance(names, list) else list(names)
        keys = list(chain.from_iterable(names))
        vals = list(chain.from_iterable(map(_values, names)))
        # each distinct value normalised once; each distinct non-empty name gets an id (-1: none)
        name_id: dict[str, int] = {}
        values = list(dict.fromkeys(vals))
        value_id = {
            v: name_id.setdefault(n, len(name_id)) if n else -1
            for v, n in zip(values, map(_normalized, values), strict=True)
        }
        distinct = list(name_id)
        if not distinct:
            empty = np.zeros(0, dtype=np.int64)
            return cls(n_objects, empty, [], np.zeros(0), empty, [], np.zeros(1, np.int64), empty)
        nid = np.fromiter(map(value_id.__getitem__, vals), dtype=np.int64, count=len(vals))
        weight_of = {k: field_weight(k) for k in dict.fromkeys(keys)}
        w = np.fromiter(map(weight_of.__getitem__, keys), dtype=float, count=len(keys))
        counts = np.fromiter(map(len, names), dtype=np.int64, count=len(names))
        obj = np.repeat(np.arange(len(names), dtype=np.int64), counts)
        named = nid >= 0
        nid, w, obj = nid[named], w[named], obj[named]
        # one entry per (object, name), where its first field is, weighted by its best field
        nf = len(nid)
        field = np.arange(nf, dtype=np.int64)
        by_pair = np.sort((obj * len(distinct) + nid) * nf + field)
        pair, at = np.divmod(by_pair, nf)
        first = np.flatnonzero(np.r_[True, pair[1:] != pair[:-1]])
        best = np.maximum.reduceat(w[at], first)
        slot = np.full(nf, -1, dtype=np.int64)
        slot[at[first]] = np.arange(len(first))
        order = slot[slot >= 0]  # the entries in field order
        take = at[first][order]
        e_nid = nid[take]
        norms = list(map(distinct.__getitem__, e_nid.tolist()))
        tri_keys, name_ptr, name_tri = name_trigrams(distinct)
        # each entry's trigrams: its name's slice of name_tri
        ntri = np.diff(name_ptr)[e_nid]
        e_ptr = np.zeros(len(ntri) + 1, dtype=np.int64)
        np.cumsum(ntri, out=e_ptr[1:])
        src = np.arange(int(e_ptr[-1]), dtype=np.int64)
        src += np.repeat(name_ptr[:-1][e_nid] - e_ptr[:-1], ntri)
        tri = name_tri[src]
        # postings: (trigram, entry) pairs in order, as one sort of a combined key
        n_e = len(norms)
        post = np.sort(tri * n_e + np.repeat(np.arange(n_e, dtype=np.int64), ntri))
        ptr = np.zeros(len(tri_keys) + 1, dtype=np.int64)
        np.cumsum(np.bincount(tri, minlength=len(tri_keys)), out=ptr[1:])
        return cls(n_objects, obj[take], norms, best[order], ntri, tri_keys, ptr, post % n_e)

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
