"""A pair said first and the member meant told apart after it: "The white car and the black car
beside it in front of X, I mean the black one", "A grey pickup and a white minibus outside X,
it's the minibus I mean, not the pickup". The member meant is the target, with its own colour
and kind; the other is context beside it. Read as written, the first member said was the
target. Of cars the text is said again with the member meant first and the pick left out, as
"The black car and the white car beside it in front of X" reads (a neighbour car is visual
context). Of other kinds the member not meant, with what places it by the one meant, is said
after the rest, as "The carport behind X, not the shed next to it" reads: context, not an
anchor (a shed is no look-alike of a carport, so it read as a next_to anchor). Apart from
`corrections` because nothing is taken back: both members are there, one is picked."""

from __future__ import annotations

import re

from worlds_flow.agents.reading.words import object_word

_MEMBER = r"(?:the|a|an)(?:\s+[a-z-]+){1,4}"
# "the white car and the black car", "a grey pickup and a white minibus"
_PAIR = re.compile(r"\b(?P<one>" + _MEMBER + r"?)\s+and\s+(?P<two>" + _MEMBER + r")\b", re.I)
_MARK = r"(?:(?:I|we)\s+(?:mean|want|need)|it'?s|it\s+is)"
# ", I mean the black one", ", it's the minibus I mean, not the pickup": at a sentence's end
_PICK = re.compile(
    r"\s*[,;]\s*(?P<pre>" + _MARK + r"\s+)?the\s+(?P<word>[a-z-]+)(?:\s+one)?"
    r"(?P<post>\s+(?:I|we)\s+(?:mean|want|need))?(?:\s*,?\s*not\s+the\s+[a-z-]+(?:\s+one)?)?"
    r"\s*(?=[.!?]|$)", re.I)
# "next to it", "right beside it": what places the second member by the first
_BY_IT = re.compile(r"\s+(?:[a-z]+\s+){1,3}?it\b(?!')")


def _words(member: str) -> tuple[list[str], str]:
    """(the words before the noun, the noun) of "the white car"."""
    low = member.lower().split()[1:]
    return low[:-1], low[-1]


def meant_member_first(text: str) -> str:
    """Say a pair's member meant first, the pick left out, where the pick tells the second
    member from the first by a word of it (its colour, its noun) the first lacks."""
    for m in _PAIR.finditer(text):
        two_words = m.group("two").split()
        end = next((k for k in range(1, len(two_words)) if object_word(two_words[k].lower())),
                   None)
        if end is None:
            continue
        two = " ".join(two_words[:end + 1])  # "the black car beside": up to its noun
        stop = m.start("two") + len(two)
        before = text[:m.start()].rstrip()
        if before and before[-1] not in ".!?;:":
            continue  # the pair opens a sentence ("... near a bank and a school" lists places)
        pick = next((p for p in _PICK.finditer(text, stop) if p.group("pre") or
                     p.group("post")), None)
        if pick is None or re.search(r"[.!?]", text[stop:pick.start()]):
            continue
        one = m.group("one")
        (mods1, noun1), (mods2, noun2) = _words(one), _words(two)
        kind1, kind2 = object_word(noun1), object_word(noun2)
        if kind1 is None or kind2 is None:
            continue
        word = pick.group("word").lower()
        second = (word == noun2 and noun1 != noun2) or (word in mods2 and word not in mods1)
        first = (word == noun1 and noun1 != noun2) or (word in mods1 and word not in mods2)
        if not (first or second):
            continue
        if kind1[0] == "vehicle" == kind2[0]:  # a neighbour car is context however placed
            if first:
                return text[:pick.start()] + text[pick.end():]
            if one[:1].isupper():
                one, two = one[:1].lower() + one[1:], two[:1].upper() + two[1:]
            return text[:m.start()] + two + " and " + one + text[stop:pick.start()] + \
                text[pick.end():]
        # the member not meant, with what places it by the one meant ("next to it"), is said
        # after the rest as ", not the shed next to it", which places nothing
        near = _BY_IT.match(text, stop, pick.start())
        by_it = near.group(0) if near else ""
        rest = text[stop + len(by_it):pick.start()]
        meant, other = (one, two) if first else (two, one)
        if one[:1].isupper():
            meant, other = meant[:1].upper() + meant[1:], other[:1].lower() + other[1:]
        return text[:m.start()] + meant + rest + ", not " + other + by_it + text[pick.end():]
    return text
