"""People's names: the map names a memorial, a plaque or a statue after a person in full ("Sir
John Betjeman", "William Thomas Stead"), while people write the surname, bare or after
initials ("Betjeman's plaque", "W T Stead's memorial"). Such a phrase names the objects whose
own name ends in that surname after given names the initials open, in order."""

from __future__ import annotations

from worlds_flow.agents.reading.name_heads import NAME_HEADS
from worlds_flow.agents.reading.words import known

# Words before a person's given names that are no given name ("Sir John Betjeman", "Dr Samuel
# Johnson", "St Thomas Becket"): skipped when the initials are matched.
TITLES = frozenset({
    "sir", "dame", "lord", "lady", "dr", "doctor", "rev", "reverend", "revd", "st", "saint",
    "king", "queen", "prince", "princess", "duke", "duchess", "earl", "captain", "capt",
    "admiral", "general", "mr", "mrs", "ms", "miss", "professor", "prof"})


def person_phrase(form: str) -> tuple[list[str], str] | None:
    """The initials and the surname of a normalised phrase that may be a person's short name
    ("w t stead" -> (["w", "t"], "stead"); "betjeman" -> ([], "betjeman")), else None: a surname
    is one word of letters that no class noun or known word is ("the church" is no one)."""
    words = form.split()
    if not words:
        return None
    *initials, surname = words
    if len(surname) < 3 or not surname.isalpha() or not all(
            len(w) == 1 and w.isalpha() for w in initials):
        return None
    if surname in NAME_HEADS or known(surname):
        return None
    return initials, surname


def people_in(forms: set[str], owned: set[str]) -> list[tuple[list[str], str]]:
    """The short names of people among a phrase's forms: an owner a possessive names
    ("Betjeman's") or a surname after initials ("W T Stead"); a bare word that is no owner
    ("near Holborn") is a place's name, not a person's."""
    out = []
    for f in sorted(owned | forms):
        p = person_phrase(f)
        if p is not None and (f in owned or p[0]) and p not in out:
            out.append(p)
    return out


def person_named(initials: list[str], surname: str, name: str) -> bool:
    """The normalised ``name`` is a person's full name with that surname last, after at least one
    given name (titles skipped), each initial opening one of them in order ("w t" / "william
    thomas stead"; "t" / the same, known by a middle name; none / "sir john betjeman"); never
    the surname alone, which the
    exact tiers answer, nor a name that goes on after it ("John Wesley Highwalk"), nor a
    place's name of a vocabulary word and the surname ("West Smithfield": no given name)."""
    words = name.split()
    if len(words) < 2 or words[-1] != surname:
        return False
    given = [w for w in words[:-1] if w not in TITLES]
    if not given or not all(w.isalpha() and not known(w) for w in given) or \
            len(initials) > len(given):
        return False
    left = iter(given)
    return all(any(g.startswith(i) for g in left) for i in initials)
