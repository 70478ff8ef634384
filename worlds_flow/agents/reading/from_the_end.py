"""A place counted back from the end of a row, said without "from the end": "the second-to-last
house", "the penultimate lorry", "the one before last", "last but one of the four sheds", "third
from last". Each is said here as the count the ordinal reader knows ("the 2nd house from the
end"), so it is an ordinal (counted from the end) and its capitalised first word ("Penultimate
lorry ...") is no name of an anchor. Apart from `ordinals` because it rewrites the text before
it is tokenised, as the other ways of saying a thing are."""

from __future__ import annotations

import re

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.words import object_word

_ORDINAL = r"(?:" + "|".join(V.ORDINAL_WORDS) + r"|\d+(?:st|nd|rd|th))"
# "second-to-last", "next to last", "third from last", "penultimate"; "last but one / two";
# "the one before (the) last" ("next to the last house" is a place beside it, no count)
_FROM_LAST = re.compile(
    r"\b(?:(?P<ord>" + _ORDINAL + r")[\s-]+(?:to|from)[\s-]+(?:the[\s-]+)?last"
    r"|(?P<next>next)[\s-]+to[\s-]+last"
    r"|(?P<pen>penultimate)"
    r"|last[\s-]+but[\s-]+(?P<but>one|two|three|\d+)"
    r"|(?P<one>one|1)[\s-]+before[\s-]+(?:the[\s-]+)?last)\b(?![\s-]+(?:week|year|time|night)\b)",
    re.I)
_BUT = {"one": 1, "two": 2, "three": 3}
_GROUP = re.compile(r"\s+of\s+(?:the|these|those)\s+(?:(?:\d+|" + "|".join(
    w for w in V.NUMBER_WORDS if w not in ("a", "an")) + r")\s+)?", re.I)
_WORD = re.compile(r"\s+([a-z][a-z-]*)\b")


def _count(m: re.Match[str]) -> int:
    if m.group("pen") or m.group("one") or m.group("next"):
        return 2
    if m.group("but"):
        w = m.group("but").lower()
        return (int(w) if w.isdigit() else _BUT[w]) + 1
    w = m.group("ord").lower()
    return V.ORDINAL_WORDS.get(w) or int(re.match(r"\d+", w).group(0))  # type: ignore[union-attr]


def _noun_end(text: str, at: int) -> int | None:
    """Where the counted noun ends in the up to three lower-case words after `at` ("the
    penultimate red car": after "car"; "last but one of the four sheds": after "sheds")."""
    g = _GROUP.match(text, at)
    k = g.end() - 1 if g is not None else at
    for _ in range(3):
        w = _WORD.match(text, k)
        if w is None:
            return None
        low = w.group(1).lower()
        if low in V.UNIT_WORDS or object_word(low) is not None or low in ("one", "ones"):
            return w.end()
        if g is None and low in ("of", "in", "on", "at", "from", "along", "and", "to"):
            return None
        k = w.end()
    return None


def counted_from_the_end(text: str) -> str:
    """Say each count back from the end as "the Nth (noun) from the end"."""
    out: list[str] = []
    last = 0
    for m in _FROM_LAST.finditer(text):
        n = _count(m)
        ordinal = f"{n}{'st' if n == 1 else 'nd' if n == 2 else 'rd' if n == 3 else 'th'}"
        out.append(text[last:m.start()])
        if m.group("one"):  # "the one before last": the one sought
            out.append(f"{ordinal} one from the end")
            last = m.end()
            continue
        noun = _noun_end(text, m.end())
        if noun is None:
            out.append(f"{ordinal} from the end")
            last = m.end()
            continue
        out.append(ordinal + text[m.end():noun] + " from the end")
        last = noun
    out.append(text[last:])
    return "".join(out)
