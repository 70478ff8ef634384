"""Names: exact normalised names before fuzzy ones, then names within a typo distance. An
object's own names (name, alt_name, name:en, ...) name it; its address (addr:street "Rua do Sol")
names the street it stands on, so an address only answers a phrase nothing is named after."""

from __future__ import annotations

import re
from collections.abc import Callable

from worlds_flow.agents.grounding.person_names import people_in, person_named
from worlds_flow.agents.grounding.street_spellings import written_in_full
from worlds_flow.agents.reading.name_heads import (
    LEADING_HEADS,
    NAME_HEADS,
    NAME_LINKS,
    ROAD_HEADS,
    SQUARE_PREFIXES,
    STREET_PREFIXES,
)
from worlds_flow.agents.reading.owners import LIKENESSES, possessor
from worlds_flow.agents.reading.words import known, object_word
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.names import field_weight, normalize_name, trigrams
from worlds_flow.sws.state import StructuredWorldState
from worlds_flow.tools.sws import find_objects

NAME_MIN_SCORE = 0.72
# Who runs an object (operator=VR on a stop) names it no more exactly than its address does
# ("a road *operated by* St Paul's is not St Paul's"): no exact name, only a fuzzy one (0.85)
RUN_BY = field_weight("operator")
# A figure written before a capitalised word ("3 Store", "Platform 9 Cafe"): a name's words.
FIGURE_LED = re.compile(r"(?:^|\s)\d+\s+[A-Z]")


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


# Ways of writing "Saint" before a name, by language and abbreviation ("St John", "Sankt
# Johann", "Skt. Peter", "Sint Jan", "Sainte Anne"): one word for the comparison. Never the
# name's last word, where "St" is a street ("Elm St").
_SAINT_FORMS = {"saint": "st", "sankt": "st", "skt": "st", "sint": "st", "st": "st",
                "sainte": "ste", "ste": "ste"}


def saint_folded(norm: str) -> str:
    """The normalised name with its saint written one way ("sankt johann nepomuk" -> "st johann
    nepomuk"): a name written in English or abbreviated is the same name."""
    words = norm.split()
    return " ".join(_SAINT_FORMS.get(w, w) if k < len(words) - 1 else w
                    for k, w in enumerate(words))


# Words that link a name's parts ("Praça de Almeida Garrett", "Platz der Republik"): a name
# written with or without them is the same name
LINKING_PARTICLES = NAME_LINKS | {"von", "van", "der", "den", "vom"}


_SAINT_SPELLED = {"st": ("Saint",), "ste": ("Sainte",), "saint": ("St",), "sainte": ("Ste",)}


def saint_spellings(phrase: str) -> list[str]:
    """The phrase with its saint written the other way ("St. John's Gate" -> "Saint John's
    Gate", "Sankt Peter" -> "St Peter"): the name search ranks by letters, so in a city of many
    "St ..." names the best 40 for one spelling can all miss the object mapped with the other.
    Never the last word ("Elm St" is a street)."""
    words = phrase.split()
    out: list[str] = []
    for k, w in enumerate(words[:-1]):
        key = w.lower().rstrip(".")
        folded = _SAINT_FORMS.get(key)
        if folded is None:
            continue
        both = ("St", "Saint") if folded == "st" else ("Ste", "Sainte")  # "Sankt", "Skt."
        for other in _SAINT_SPELLED.get(key, both):
            out.append(" ".join([*words[:k], other, *words[k + 1:]]))
        break
    return out


def unlinked(norm: str) -> str:
    """The normalised name without its linking particles (`LINKING_PARTICLES`); a name of
    particles only stays as it is."""
    words = [w for w in norm.split() if w not in LINKING_PARTICLES]
    return " ".join(words) if words else norm


def word_variants(q: str, n: str) -> bool:
    """As many words, each the same or a variant of it that keeps its first three letters
    ("john" / "johann"), not another word ("bay" / "beach")."""
    a, b = q.split(), n.split()
    return len(a) == len(b) and all(x == y or x[:3] == y[:3] for x, y in zip(a, b, strict=True))


def phrase_forms(phrase: str) -> set[str]:
    """The normalised phrase, also without a leading article ("the Ateneum")."""
    q = normalize_name(phrase)
    forms = {q}
    for art in ("the ", "a ", "an "):
        if q.startswith(art):
            forms.add(q[len(art):])
    return {f for f in forms if f}


def bare_forms(forms: set[str]) -> set[str]:
    """The forms without a class noun at either end ("Mercure München Altstadt hotel" names the
    building "Mercure München Altstadt"; "Hotel Alpha" may be mapped as "Alpha"), and a
    likeness without its kind ("Bust of Mary Hale" is the bust the map names "Mary Hale")."""
    out: set[str] = set()
    for f in forms:
        words = f.split()
        if len(words) >= 3 and words[0] in LIKENESSES and words[1] == "of":
            out.add(" ".join(words[2:]))
        if len(words) >= 3 and object_word(words[-1]) is not None:
            out.add(" ".join(words[:-1]))
        if len(words) >= 3 and object_word(words[0]) is not None:
            out.add(" ".join(words[1:]))
    return out - forms


def _classes_of(word: str) -> set[str]:
    """The classes an English class noun may say ("gardens": a park, or a street's name)."""
    said = {object_word(word), NAME_HEADS.get(word)}
    return {c[0] for c in said if c is not None}


def _leading_class(word: str) -> str | None:
    """The class another language's leading class word says ("eglise", "jardins")."""
    head = LEADING_HEADS.get(word) or LEADING_HEADS.get(word[:-1] if word.endswith("s") else "")
    return head[0] if head is not None else None


def class_word_swapped(forms: set[str], name: str) -> bool:
    """The phrase names in English word order what the map names in its own language: the
    class noun last in the phrase ("St Joseph church", "the Café de Paris gardens") is the
    class word first in the name, of the same class ("Eglise Saint-Joseph", "Jardins du Cafe de
    Paris"), the rest the same (its saint written one way, the name's articles after the class
    word dropped). A name of another class ("Saint-Joseph" the bus stop) is no such match."""
    words = name.split()
    if len(words) < 2:
        return False
    cls = _leading_class(words[0])
    if cls is None:
        return False
    rest = words[1:]
    while len(rest) > 1 and rest[0] in NAME_LINKS:
        rest = rest[1:]
    own = saint_folded(" ".join(rest))
    for f in forms:
        fw = f.split()
        if len(fw) >= 2 and cls in _classes_of(fw[-1]) and saint_folded(" ".join(fw[:-1])) == own:
            return True
    return False


def swapped(forms: set[str], hits: list[tuple[WorldObject, float]]) -> set[str]:
    """The names among ``hits`` that are the phrase with its class word in the map's language
    (`class_word_swapped`): they come before the phrase without its class word, which a name
    of any class may carry ("Saint-Joseph" the bus stop beside "Eglise Saint-Joseph")."""
    return {n for o, _s in hits for n, _w in own_names(o) if class_word_swapped(forms, n)}


_STREET_WORDS = frozenset({*ROAD_HEADS, *STREET_PREFIXES, *SQUARE_PREFIXES})


def numbered_as(name: str, form: str) -> bool:
    """The normalised ``name`` is ``form`` with a house number before it: a place named after
    its address ("25 Cannon Street Gardens") is what the phrase without the number names."""
    words = name.split()
    return len(words) > 1 and words[0].isdigit() and " ".join(words[1:]) == form


def numbered(forms: set[str], hits: list[tuple[WorldObject, float]]) -> set[str]:
    """The names among ``hits`` numbered as one of ``forms``: they come before the class word
    is dropped from the phrase ("Cannon Street" is the street the gardens are on)."""
    return {n for o, _s in hits for n, _w in own_names(o) if any(numbered_as(n, f) for f in forms)}


def street_words_only(form: str) -> bool:
    """The phrase is only street-type words ("rue", "the avenue"): no street's own name."""
    words = [w for w in form.split() if w not in ("the", "a", "an")]
    return bool(words) and all(w in _STREET_WORDS for w in words)


def numbers_differ(q: str, n: str) -> bool:
    """A phrase and a name that both carry numbers and the phrase's are not all the name's
    ("bentall 4" / "bentall 3 bmo building", "terminal 2" / "terminal 1"): numbered siblings,
    so a different object however close the letters; never a fuzzy or typo match."""
    want = {w for w in q.split() if w.isdigit()}
    have = {w for w in n.split() if w.isdigit()}
    return bool(want and have and not want <= have)


def name_words_kept(words: list[str], k: int) -> bool:
    """The phrase's first ``k`` words still hold a capitalised word where the phrase has one: a
    name shortened by its generic last words ("Police Custody Suite parking") stays a name, its
    lower-case words alone ("old" of "the old Fischer square") are none."""
    return any(w[:1].isupper() for w in words[:k]) or not any(w[:1].isupper() for w in words)


def own_names(o: WorldObject) -> list[tuple[str, float]]:
    """The object's own names (normalised) with their field weight; no addr:* fields."""
    return [(normalize_name(v), field_weight(k)) for k, v in o.names.items()
            if not k.startswith("addr:")]


def naming(o: WorldObject) -> list[str]:
    """The own names that can name the object exactly: not who runs it (`RUN_BY`)."""
    return [n for n, w in own_names(o) if w > RUN_BY]


def own_name_score(forms: set[str], o: WorldObject) -> float:
    """The Find scoring rule (`sws.query`) over the object's own names only: 1 exact, 0.9 every
    word of the phrase is a word of the name, 0.8 a substring, else the trigram Dice x 0.75;
    times the field weight. Both with their saint written one way (`saint_folded`): "St.
    Andrew's-Wesley" holds every word of "Saint Andrews Wesley Church" but the class noun."""
    best = 0.0
    for n0, w in own_names(o):
        n = saint_folded(n0)
        for q0 in forms:
            q = saint_folded(q0)
            if numbers_differ(q, n):
                continue
            if n == q:
                s = 1.0
            elif set(q.split()) <= set(n.split()):
                s = 0.9
            elif q in n:
                s = 0.8
            else:
                a, b = trigrams(q), trigrams(n)
                s = 0.75 * 2 * len(a & b) / (len(a) + len(b)) if a and b else 0.0
            best = max(best, s * w)
    return best


def name_match(sws: StructuredWorldState, phrase: str,
                turns: list[int]) -> list[tuple[WorldObject, float]]:
    """Objects named ``phrase``: exact (normalised) names only when any exists, so a near-homonym
    never competes with the named object ("New Square" vs "New Street Square"); else fuzzy hits
    >= NAME_MIN_SCORE; else names within the typo budget of the phrase; own names first, an
    address last."""
    turns[0] += 1
    spelled = written_in_full(phrase)  # "W Hastings St": the map's "West Hastings Street"
    if spelled is not None:
        exact = [(o, 1.0) for o, _s in find_objects(sws, name=spelled, limit=40)
                 if any(n == spelled for n, _w in own_names(o))]
        if exact:
            return exact
    forms = phrase_forms(phrase)
    hits = [(o, s.score or 0.0) for o, s in find_objects(sws, name=phrase, limit=40)]
    for other in saint_spellings(phrase):  # "St. X" may be mapped "Saint X", past 40 "St ..."
        seen = {o.id for o, _s in hits}
        hits += [(o, sc.score or 0.0) for o, sc in find_objects(sws, name=other, limit=20)
                 if o.id not in seen]
    # The more exact form wins: the phrase as written ("The National Archives of Finland"),
    # then without its article, then without a class noun at either end.
    full = normalize_name(phrase)
    bare = bare_forms(forms)
    if bare:
        at = {o.id: k for k, (o, _s) in enumerate(hits)}
        for b in sorted(bare):
            for o, sc in find_objects(sws, name=b, limit=20):
                k = at.get(o.id)
                if k is None:
                    at[o.id] = len(hits)
                    hits.append((o, sc.score or 0.0))
                elif (sc.score or 0.0) > hits[k][1]:
                    hits[k] = (o, sc.score or 0.0)  # the better of its two matches
    # "the Abbey's": the owner a possessive names, exactly, when no name carries the 's
    owner = possessor(phrase.strip())
    owned = phrase_forms(owner) if owner is not None else set()
    if owned:
        seen = {o.id for o, _s in hits}
        hits += [(o, sc.score or 0.0) for o, sc in find_objects(sws, name=owner, limit=20)
                 if o.id not in seen]
    for tier in ({full}, forms - {full}, numbered(forms, hits), swapped(forms, hits), bare,
                 owned):
        exact = [(o, 1.0) for o, _s in hits if any(n in tier for n in naming(o))]
        if exact:
            return exact
    if all(street_words_only(f) for f in forms):
        return []  # "Rue", "Avenue": a word of hundreds of street names names none of them
    # The same name with its saint written otherwise ("Saint Peter" for "St. Peter")
    folded = {saint_folded(f) for f in forms | bare}
    same = [(o, 1.0) for o, _s in hits if any(saint_folded(n) in folded for n in naming(o))]
    if same:
        return same
    scored = [(o, own_name_score(forms, o)) for o, _s in hits]
    good = [(o, s) for o, s in scored if s >= NAME_MIN_SCORE]
    if good:
        return sorted(good, key=lambda t: (-t[1], t[0].id))
    # "W T Stead's", "Betjeman's": a person the map names in full ("William Thomas Stead"),
    # when no name holds the phrase as written ("London's first drinking fountain" does)
    people = in_full(sws, people_in(forms, owned))
    if people:
        return people
    # Within the typo budget of the phrase as written, or without its class noun, word for
    # word ("St John Nepomuk church" is Sankt Johann Nepomuk: the saint folded, "John" two
    # edits off "Johann"; "Monte Carlo Bay hotel" is no Monte Carlo Beach Hotel)
    whole = saint_folded(max(forms, key=len))
    qs = [(whole, False)] + [(saint_folded(b), True) for b in sorted(bare)]
    near = []
    for o, _s in hits:
        slack = max((typo_budget(q) - edit_distance(q, saint_folded(n)) for q, by_word in qs
                     for n, _w in own_names(o) if not numbers_differ(q, n)
                     and (not by_word or word_variants(q, saint_folded(n)))), default=-1)
        if slack >= 0:
            near.append((o, NAME_MIN_SCORE + 0.05 * slack))
    if near:
        return near
    # Nothing is named so: objects whose address is the phrase (find's 0.85 address weight),
    # or whose name only the phrase without its class noun matches
    return best_written(forms, bare, [(o, s) for o, s in hits if s >= NAME_MIN_SCORE])


def linked_namesakes(sws: StructuredWorldState, phrase: str, fits: Callable[[WorldObject], bool],
                     turns: list[int]) -> list[tuple[WorldObject, float]]:
    """The objects that ``fits`` (of the class the words say) whose own name is the phrase up to
    its linking particles ("Praça Almeida Garrett" is the square "Praça de Almeida Garrett"),
    its saint written one way: the same name, so exact (1.0)."""
    turns[0] += 1
    want = {saint_folded(unlinked(f)) for f in phrase_forms(phrase)}
    return [(o, 1.0) for o, _s in find_objects(sws, name=phrase, limit=40)
            if fits(o) and any(saint_folded(unlinked(n)) in want for n, _w in own_names(o))]


def in_full(sws: StructuredWorldState, people: list[tuple[list[str], str]],
            ) -> list[tuple[WorldObject, float]]:
    """The objects named in full after one of ``people`` (initials, surname): sought by the
    surname, kept when an own name is that person's (`person_named`)."""
    out: dict[str, WorldObject] = {}
    for initials, surname in people:
        for o, _sc in find_objects(sws, name=surname, limit=20):
            if any(person_named(initials, surname, n) for n, _w in own_names(o)):
                out.setdefault(o.id, o)
    return [(o, 1.0) for o in out.values()]


def best_written(forms: set[str], bare: set[str], hits: list[tuple[WorldObject, float]],
                 ) -> list[tuple[WorldObject, float]]:
    """Of objects whose own names the phrase without its class noun (``bare``) matches equally
    well, only those the phrase as written (``forms``) matches best: "Seminário Maior grounds"
    as "Seminário Maior" matches the seminary named "Seminário Maior de ..." as well as a
    church and a museum whose alt_name holds the words; the phrase itself is nearest the
    seminary's name, so no seed picks the church. Matches by address stay as they are."""
    own = {o.id for o, _s in hits if bare and own_name_score(bare, o) >= NAME_MIN_SCORE}
    written = {o.id: own_name_score(forms, o) for o, _s in hits if o.id in own}
    top: dict[float, float] = {}
    for o, s in hits:
        if o.id in own:
            top[s] = max(top.get(s, 0.0), written[o.id])
    return [(o, s) for o, s in hits if o.id not in own or written[o.id] >= top[s]]



def written_name(sws: StructuredWorldState, phrase: str, turns: list[int]) -> bool:
    """A phrase the reading took as generic that is a name all the same, written in lower case
    ("inside kaisaniemi park": the park the map names Kaisaniemi Park): it holds a word the
    reading's vocabulary does not know, and an object's own name is exactly the phrase (without
    its article). A phrase of known words only ("the playground", "the small park") names no
    one object, whatever the map calls so. A figure before a capitalised word is the name's, no
    count ("near to 3 Store": the shop the map names "3 Store", not some store)."""
    forms = phrase_forms(phrase)
    if all(known(w) for f in forms for w in f.split()) and not FIGURE_LED.search(phrase):
        return False
    return any(n in forms for o, _s in name_match(sws, phrase, turns) for n, _w in own_names(o))
