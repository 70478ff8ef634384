"""Transcribed speech read as the sentence the speaker meant: fillers ("uh", "um"), restarts
("the, the gas station", "it's a, it's a silver car"), a hedging "like" ("like on the top
deck"), openers and acknowledgements ("okay so", "Hi, yes,", "Roger,") and a radio call sign
("Tower, this is Helicopter two,"). None of these names an object of the map, and each, read
as a word, cuts a noun phrase off its relation or becomes a name of its own."""

from __future__ import annotations

import re

# Hesitation sounds: never a word of a description.
_FILLERS = r"(?:uh+|um+|uhm+|erm+|er|ah+|hmm+|mm+)"
_FILLER = re.compile(r"(\s*,\s*)?\b" + _FILLERS + r"\b(\s*,)?(?=\s|$)", re.I)
# A pause written as a comma after a word that cannot end a phrase ("behind the, Safeway", "on,
# Wattle Road", "it's, between"): the phrase runs on.
_OPEN_WORD = re.compile(r"\b(the|a|an|of|on|in|at|to|from|by|with|behind|between|and|or|for|"
                        r"into|onto|near|it's|there's|it is|there is)\s*,\s*(?=\w)", re.I)
# Words a spoken description opens with before its content ("okay so", "Hi, yes, so", "Roger,"):
# at the start of a sentence, before a comma, a lower-case word (a capital may begin a name) or
# the stop that ends it ("Hi! Could you ..."):
# "Copy shop ...", "Well kept garden ..." open with a word of the description itself.
_OPENER_WORDS = r"(?:okay|ok|yeah|yes|yep|so|alright|all right|hi|hello|hey|roger|copy that)"
_OPENER = re.compile(r"(^|[.!?]\s+)(?:(?i:" + _OPENER_WORDS +
                     r")\b(?:\s*,\s*|\s*[!.]+\s+|\s+(?=[a-z]|I\b|I')))+")
# A radio call: "<station>, this is <caller>[ <number>]," names the speakers, not the target.
_CALL_SIGN = re.compile(r"(^|[.!?]\s+)(?:[A-Z][\w-]*\s+){0,2}[A-Z][\w-]*\s*,\s*this is\s+"
                        r"(?:[A-Z][\w-]*\s+){0,2}[A-Z][\w-]*(?:\s+(?:[a-z]+|\d+))?\s*[,.]\s*")
# A hedging "like" before what it hedges ("parked it like on the deck", "like twelve floors",
# "it's, like, between"); a comparison ("looks like a BMW", "shaped like a T") keeps its "like".
_LIKE = re.compile(r"(\b[\w']+)?(\s*,?\s*)\blike\b\s*,?(?=\s+(?:the|a|an|on|in|at|by|near|next|"
                   r"between|behind|across|about|around|\d+|one|two|three|four|five|six|seven|"
                   r"eight|nine|ten|eleven|twelve|twenty|thirty)\b)", re.I)
# the words a hedging "like" follows: a comma, an object pronoun or a preposition; after a noun
# or a copula "like" compares ("a tower like a church", "it is like a castle")
_HEDGED_AFTER = frozenset({"it", "them", "of", "in", "on", "at", "by", "to", "from", "with",
                           "there"})
# A spoken hedge adverb ("like basically the tall block", "its literally the red one"): the
# speaker's manner, no word of what is described (a "like" right before it hedges too).
_MANNER = re.compile(r"(?:\s*,)?(?:\s*\blike\b\s*,?)?\s*\b(?:basically|literally|honestly)\b"
                     r"(?:\s*,)?(?=\s|$)", re.I)
# "I think", "you know": the speaker's comment on the sentence, not part of it.
_ASIDE = re.compile(r"(?:,\s*)?\b(?:I think|I guess|I believe|you know)\b(?:\s*,)?(?=\s|$)",
                    re.I)
_WORD = r"[\w'-]+"
# A restart repeats one to three whole words ("the, the", "on the, on the", "it's a, it's a"),
# not a word's start ("Find it, it's north of X" says "it" twice, no restart).
_RESTART = re.compile(r"(?<![\w'-])(" + _WORD + r"(?:\s+" + _WORD + r"){0,2})(?:\s*,\s*|\s+)(\1)"
                      r"(?![\w'-])", re.I)
# Capitalised words said twice may be a name ("Walla Walla"); a capitalised restart is a
# pronoun's or an article's.
_CAPITAL_RESTARTS = frozenset({"it", "it's", "its", "the", "we", "we're", "i", "i'm", "there",
                               "there's", "this", "that", "they", "they're", "a", "an"})


def _hedge(m: re.Match[str]) -> str:
    before = m.group(1) or ""
    if "," not in m.group(2) and before and before.lower() not in _HEDGED_AFTER:
        return m.group(0)
    return before + m.group(2)


def _restart(m: re.Match[str]) -> str:
    again = m.group(2)
    if again[:1].isupper() and again.split()[0].lower() not in _CAPITAL_RESTARTS:
        return m.group(0)
    return m.group(1)


def fluent(text: str) -> str:
    """The text without the disfluencies of speech (a written text passes unchanged unless it
    has a filler, a repeated word or a spoken opener)."""
    t = _FILLER.sub(lambda m: "," if m.group(1) or m.group(2) else " ", text)
    t = _CALL_SIGN.sub(lambda m: m.group(1), t)
    t = _ASIDE.sub(",", t)
    t = _MANNER.sub(" ", t)
    t = _LIKE.sub(_hedge, t)
    t = re.sub(r"\s*,(?:\s*,)+", ",", t)  # the commas a removed filler leaves
    prev = None
    while prev != t:  # "the, the, the" and a restart that a filler hid
        prev = t
        t = _RESTART.sub(_restart, t)
        t = re.sub(r"\s*,(?:\s*,)+", ",", t)
    t = _OPEN_WORD.sub(lambda m: m.group(1) + " ", t)
    t = re.sub(r"^\s*,\s*|(?<=[.!?])\s*,", " ", t).lstrip()
    t = _OPENER.sub(lambda m: m.group(1), t)
    return re.sub(r"[ \t]+", " ", re.sub(r"\s+,", ",", t)).strip()
