"""Names: exact normalised names before fuzzy ones, then names within a typo distance."""

from __future__ import annotations

from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.names import normalize_name
from worlds_flow.sws.state import StructuredWorldState
from worlds_flow.tools.sws import find_objects

NAME_MIN_SCORE = 0.72


def edit_distance(a: str, b: str) -> int:
    """Levenshtein distance (insert, delete, substitute: 1 each)."""
    if len(a) < len(b):
        a, b = b, a
    prev = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        cur = [i]
        for j, cb in enumerate(b, 1):
            cur.append(min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (ca != cb)))
        prev = cur
    return prev[-1]


def typo_budget(norm: str) -> int:
    """Edits a name may carry and still be the same name: 1 up to 8 letters, 2 up to 16, 3 beyond
    ("Marstalplatz" is Marstallplatz; "Hotel Alfa" is Hotel Alpha)."""
    n = len(norm)
    return 1 if n <= 8 else (2 if n <= 16 else 3)


def phrase_forms(phrase: str) -> set[str]:
    """The normalised phrase, also without a leading article ("the Ateneum")."""
    q = normalize_name(phrase)
    forms = {q}
    for art in ("the ", "a ", "an "):
        if q.startswith(art):
            forms.add(q[len(art):])
    return {f for f in forms if f}


def name_match(sws: StructuredWorldState, phrase: str,
                turns: list[int]) -> list[tuple[WorldObject, float]]:
    """Objects named ``phrase``: exact (normalised) names only when any exists, so a near-homonym
    never competes with the named object ("New Square" vs "New Street Square"); else fuzzy hits
    >= NAME_MIN_SCORE; else names within the typo budget of the phrase."""
    turns[0] += 1
    forms = phrase_forms(phrase)
    hits = [(o, s.score or 0.0) for o, s in find_objects(sws, name=phrase, limit=40)]
    exact = [(o, 1.0) for o, _s in hits
             if any(normalize_name(v) in forms for v in o.names.values())]
    if exact:
        return exact
    good = [(o, s) for o, s in hits if s >= NAME_MIN_SCORE]
    if good:
        return good
    q = max(forms, key=len)
    near = []
    for o, _s in hits:
        d = min((edit_distance(q, normalize_name(v)) for v in o.names.values()), default=99)
        if d <= typo_budget(q):
            near.append((o, NAME_MIN_SCORE + 0.05 * (typo_budget(q) - d)))
    return near

