"""A pair said first and the member meant told apart after it: "The white car and the black car
beside it in front of X, I mean the black one", "A grey pickup and a white minibus outside X,
it's the minibus I mean, not the pickup". The member meant is the target, with its own colour
and kind; the other is context beside it. Read as written, the first member said was the
target. The text is said again with the member meant first and the pick left out, as "The black
car and the white car beside it in front of X" reads. Apart from `corrections` because nothing
is taken back: both members are there, one is picked."""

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
        if object_word(noun1) is None or object_word(noun2) is None:
            continue
        word = pick.group("word").lower()
        second = (word == noun2 and noun1 != noun2) or (word in mods2 and word not in mods1)
        if not second:
            continue
        if one[:1].isupper():
            one, two = one[:1].lower() + one[1:], two[:1].upper() + two[1:]
        return text[:m.start()] + two + " and " + one + text[stop:pick.start()] + \
            text[pick.end():]
    return text
