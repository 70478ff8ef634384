"""Stated areas ("about 700 square metres", "more than a hectare", "under 1,000 m2"): a measure
of the target, read as bounds on its map area before the rest of the reading, so that its
number is no count and its "square" no square (a plaza) the target stands on.

The bounds are the attribute ``area`` as ``"LO..HI"`` in square metres, either end open
(``"10000.."``: at least a hectare); a bare or hedged figure ("about 700") is a band around it.
"""

from __future__ import annotations

import re

from worlds_flow.agents.reading import vocab as V

# Square metres per unit as people write them.
_UNITS: tuple[tuple[str, float], ...] = (
    (r"square\s+(?:metres?|meters?)", 1.0), (r"sq\.?\s*(?:metres?|meters?|m)\b\.?", 1.0),
    (r"sqm\b", 1.0), (r"m2\b", 1.0), (r"m\u00b2", 1.0), (r"hectares?|ha\b", 10000.0),
    (r"acres?", 4046.86), (r"square\s+(?:feet|foot)|sq\.?\s*ft\b\.?", 0.0929),
)
_UNIT = "|".join(f"(?:{u})" for u, _f in _UNITS)
_AT_LEAST = ("more than", "over", "at least", "above", "bigger than", "larger than",
             "greater than", "upwards of", "in excess of", "no less than", "not less than")
_AT_MOST = ("less than", "under", "below", "smaller than", "at most", "no more than",
            "not more than", "up to")
# A share or figure the words say the target does not reach: at most it ("not even a third the
# size of X"), close below it where it falls just short ("not quite half")
_SHORT_OF = {"not even": False, "not quite": True}
_ABOUT = ("about", "around", "roughly", "approximately", "some", "nearly", "almost", "circa",
          "approx.", "approx", "~")
_ABOUT_RE = "|".join(re.escape(b) for b in sorted(_ABOUT, key=len, reverse=True))
_BOUND = "|".join(re.escape(b) for b in sorted((*_AT_LEAST, *_AT_MOST, *_ABOUT), key=len,
                                               reverse=True))
_WORD_NUMBERS = {k: v for k, v in V.NUMBER_WORDS.items() if k not in ("single",)}
# A figure said in words of hundreds or thousands ("roughly a thousand square metres", "two
# hundred m2", "a few thousand square metres"): the count times the scale word
_SCALES = {"hundred": 100.0, "thousand": 1000.0}
_SCALED = re.compile(rf"(?P<count>a\s+few|{'|'.join(sorted(_WORD_NUMBERS, key=len, reverse=True))})"
                     rf"\s+(?P<scale>{'|'.join(_SCALES)})", re.IGNORECASE)
_NUMBER = _SCALED.pattern.replace("?P<count>", "?:").replace("?P<scale>", "?:") + \
    r"|\d[\d,]*(?:\.\d+)?|half\s+an?|" + "|".join(sorted(_WORD_NUMBERS, key=len, reverse=True))
# A part of one unit said in words ("three quarters of a hectare", "a third of an acre", or
# straight before the unit, "a quarter hectare"): its count and the part of the unit each is;
# matched before the "a" of the unit alone
_PARTS = {"half": 2, "halves": 2, "third": 3, "thirds": 3, "quarter": 4, "quarters": 4,
          "fifth": 5, "fifths": 5}
_PART_COUNTS = {"a": 1, "one": 1, "two": 2, "three": 3, "four": 4}
# ("three and a half hectares" is no half: the part straight before the unit follows no "and")
_PART_OF_A_UNIT = (rf"(?:{'|'.join(_PART_COUNTS)})\s+(?:{'|'.join(_PARTS)})\s+of\s+an?|"
                   rf"(?<!\band\s)(?:{'|'.join(_PART_COUNTS)})\s+(?:{'|'.join(_PARTS)})")
# A whole number and a part of a unit ("three and a half hectares", "2 and a quarter acres"):
# the whole and the part, matched before the whole alone
_WHOLE = r"\d+|" + "|".join(sorted(_WORD_NUMBERS, key=len, reverse=True))
_AND_A_PART = rf"(?:{'|'.join(_PART_COUNTS)})\s+(?:{'|'.join(_PARTS)})"
_MIXED = re.compile(rf"(?P<whole>{_WHOLE})\s+and\s+(?P<part>{_AND_A_PART})", re.IGNORECASE)
_NUMBER = _MIXED.pattern.replace("?P<whole>", "?:").replace("?P<part>", "?:") + "|" + \
    _PART_OF_A_UNIT + "|" + _NUMBER
# Words that keep a bound close to its figure ("not much over 100 m2", "just under a hectare")
_CLOSE = r"not\s+much|just|only\s+just|a\s+little|a\s+bit|slightly"
# A bound denied ("none over 300 m2", "none of them bigger than", "not over"): the other side
# of the figure bounds the target (and each of a group the words set out)
_DENIED = r"none(?:\s+of\s+(?:them|which|these|those|the\s+\w+))?(?:\s+(?:is|are))?|not|neither"
_MEASURE = re.compile(
    rf"(?:,\s*)?\b(?:(?:of|covering|measuring|with\s+an\s+area\s+of|an\s+area\s+of)\s+)?"
    rf"(?:(?P<denied>{_DENIED})\s+)?(?:(?P<close>{_CLOSE})\s+)?"
    rf"(?:(?P<bound>{_BOUND})\s+)?(?P<num>{_NUMBER})\s*(?P<unit>{_UNIT})",
    re.IGNORECASE)
BAND = 0.3  # a figure stated without a bound ("about 700 m2") holds within 30 % of it
# Things of a standard size people measure a place by ("about as big as a football pitch":
# 105 x 68 m; a tennis court 23.77 x 10.97 m; a basketball court 28 x 15 m; an Olympic pool
# 50 x 25 m), in square metres
KNOWN_SIZES = {"football pitch": 7140.0, "football field": 7140.0, "soccer pitch": 7140.0,
               "soccer field": 7140.0, "tennis court": 261.0, "basketball court": 420.0,
               "olympic pool": 1250.0, "olympic swimming pool": 1250.0}
_SHARE_WORDS = {"half": 0.5, "a third": 1 / 3, "a third of": 1 / 3, "a quarter": 0.25,
                "a quarter of": 0.25, "twice": 2.0, "two": 2.0, "three": 3.0, "four": 4.0}
_SHARES_RE = "|".join(sorted(_SHARE_WORDS, key=len, reverse=True))
_THINGS_RE = "|".join(sorted(KNOWN_SIZES, key=len, reverse=True))
_YARDSTICK = re.compile(
    rf"(?:,\s*)?\b(?:(?P<bound>(?:(?:{_CLOSE})\s+)?(?:{_BOUND}|not\s+even|not\s+quite))\s+)?"
    rf"(?:(?P<share>{_SHARES_RE})\s+)?"
    r"(?:the\s+size\s+of|as\s+(?:big|large)\s+as)\s+(?P<count>an?|one|two|three|four)\s+"
    rf"(?P<thing>{_THINGS_RE})(?:e?s)?\b", re.IGNORECASE)


def scaled_number(text: str) -> float | None:
    """A figure of hundreds or thousands said in words ("a thousand": 1000, "a few hundred":
    300, "two thousand"), or None."""
    m = _SCALED.fullmatch(" ".join(text.lower().split()))
    if m is None:
        return None
    count = m.group("count")
    return (3.0 if count.startswith("a ") else float(_WORD_NUMBERS[count])) * \
        _SCALES[m.group("scale")]


def _number(text: str) -> float | None:
    t = text.lower().strip()
    if (mixed := _MIXED.fullmatch(" ".join(t.split()))) is not None:
        whole, part = _number(mixed.group("whole")), part_of_a_unit(mixed.group("part"))
        return whole + part if whole is not None and part is not None else None
    part = part_of_a_unit(t)
    if part is not None:
        return part
    if (scaled := scaled_number(t)) is not None:
        return scaled
    if t.startswith("half"):
        return 0.5
    if t in _WORD_NUMBERS:
        return float(_WORD_NUMBERS[t])
    try:
        return float(t.replace(",", ""))
    except ValueError:
        return None


def part_of_a_unit(text: str) -> float | None:
    """The share of one unit "three quarters of a" (0.75), "a third of an" or "a quarter" (before
    its unit) says; None for other words."""
    words = text.lower().split()
    if len(words) not in (2, 4) or words[0] not in _PART_COUNTS or words[1] not in _PARTS:
        return None
    return _PART_COUNTS[words[0]] / _PARTS[words[1]]


def _factor(unit: str) -> float:
    for pattern, f in _UNITS:
        if re.fullmatch(pattern, unit.strip(), re.IGNORECASE):
            return f
    return 1.0


def _set_aside(text: str, at: int) -> bool:
    """The clause the measure at ``at`` ends in sets a look-alike aside ("skip the huge pitch of
    about 3 hectares; ..."): the measure is that look-alike's."""
    clause = re.split(r"[,;:.!?()]", text[:at])[-1]
    return any(w in V.SET_ASIDE for w in re.findall(r"[a-z]+", clause.lower()))


def _said_as_a_name(text: str, m: re.Match[str]) -> bool:
    """The measure's words are capitalised as a name's ("Ten Acre Wood", "Half Hectare Farm"):
    its unit, or its figure where no sentence opens ("A quarter of a hectare, the lawn by X"
    is a measure, its capital the sentence's)."""
    if m.group("unit")[:1].isupper():
        return True
    opens = re.search(r"(?:^|[.!?]\s+)$", text[:m.start("num")]) is not None
    return m.group("num")[:1].isupper() and not opens


def read_area(text: str) -> tuple[str, str | None]:
    """The text without its first stated area, and that area's bounds (``"LO..HI"`` m²), or the
    text unchanged and None. A trailing comma pair of an aside ("the walk, over 1000 square
    metres, between ...") keeps one comma. A measure of a look-alike set aside is dropped from
    the text and the next one read."""
    m = _MEASURE.search(text)
    while m is not None and _set_aside(text, m.start()):
        text = (text[:m.start()] + " " + text[m.end():]).replace("  ", " ")
        m = _MEASURE.search(text)
    if m is None:
        text, sides = dimensions_area(text)
        return (text, sides) if sides is not None else yardstick_area(text)
    if _said_as_a_name(text, m):
        return text, None  # a name ("Ten Acre Wood", "Half Hectare Farm"), no measure
    value = _number(m.group("num"))
    if value is None or value <= 0:
        return text, None
    sq_m = value * _factor(m.group("unit"))
    bound = (m.group("bound") or "").lower()
    # a bound kept close to its figure is a band on that side of it: "a small one, not much
    # over 100 m2" is no 200 m2 building
    close = m.group("close") is not None
    if m.group("denied") and bound in (*_AT_LEAST, *_AT_MOST):
        # "none over 300 m2": at most 300; "not under a hectare": at least one (no band: the
        # words deny one side, they do not put the figure near)
        close = False
        bound = _AT_MOST[0] if bound in _AT_LEAST else _AT_LEAST[0]
    bounds = bounds_said(sq_m, bound, close)
    rest = text[:m.start()] + ("," if m.group(0).startswith(",") else " ") + text[m.end():]
    rest = re.sub(r",\s*,", ",", rest)
    rest = re.sub(r"\s+([,.;])", r"\1", rest)
    return re.sub(r"\s{2,}", " ", rest).strip(), bounds


# Metres (or feet) per unit of a side's length ("15 by 12 metres", "10 m x 9 m", "50 by 30 ft")
_SIDE_UNITS = {"m": 1.0, "metre": 1.0, "metres": 1.0, "meter": 1.0, "meters": 1.0,
               "ft": 0.3048, "foot": 0.3048, "feet": 0.3048}
_SIDE_UNIT = "|".join(sorted(_SIDE_UNITS, key=len, reverse=True))
_SIDE = r"\d+(?:\.\d+)?|" + "|".join(sorted(_WORD_NUMBERS, key=len, reverse=True))
_DIMENSIONS = re.compile(
    rf"(?:,\s*)?\b(?:(?:of|measuring)\s+)?(?:(?P<bound>{_BOUND})\s+)?(?P<a>{_SIDE})\s*"
    rf"(?:(?:{_SIDE_UNIT})\b\.?\s*)?(?:by|x|\u00d7)\s*(?P<b>{_SIDE})\s*(?P<unit>{_SIDE_UNIT})\b",
    re.IGNORECASE)


def dimensions_area(text: str) -> tuple[str, str | None]:
    """The text without a size stated by its two sides ("roughly 10 by 9 metres", "about 15 m x
    12 m"), and the band around their product (``"LO..HI"`` m²), or the text unchanged and
    None: the sides of a place are its area in other words, so the second figure is no
    distance and neither is a count."""
    m = _DIMENSIONS.search(text)
    if m is None:
        return text, None
    a, b = _number(m.group("a")), _number(m.group("b"))
    if a is None or b is None or a <= 0 or b <= 0:
        return text, None
    side = _SIDE_UNITS[m.group("unit").lower()]
    rest = text[:m.start()] + ("," if m.group(0).startswith(",") else " ") + text[m.end():]
    rest = re.sub(r",\s*([,.;!?]|$)", r"\1", rest)  # (the clause it ended)
    rest = re.sub(r"\s+([,.;])", r"\1", rest)
    return re.sub(r"\s{2,}", " ", rest).strip(), \
        bounds_said(a * side * b * side, (m.group("bound") or "").lower(), False)


def yardstick_area(text: str) -> tuple[str, str | None]:
    """The text without a size stated against a thing of standard size ("about as big as a
    football pitch", "the size of two tennis courts", "half the size of a football pitch"), and
    the band around that size (``"LO..HI"`` m²), or the text unchanged and None: a known size
    is a figure the words give in other units."""
    m = _YARDSTICK.search(text)
    if m is None:
        return text, None
    share = _SHARE_WORDS.get(" ".join((m.group("share") or "").lower().split()), 1.0)
    count = _SHARE_WORDS.get(m.group("count").lower(), 1.0)
    sq_m = share * count * KNOWN_SIZES[" ".join(m.group("thing").lower().split())]
    rest = text[:m.start()] + ("," if m.group(0).startswith(",") else " ") + text[m.end():]
    rest = re.sub(r",\s*([,.;!?]|$)", r"\1", rest)  # (the clause it ended)
    rest = re.sub(r"\s+([,.;])", r"\1", rest)
    return re.sub(r"\s{2,}", " ", rest).strip(), \
        bounds_said(sq_m, *bound_before((m.group("bound") or "").lower().split()))


def bounds_said(value: float, bound: str, close: bool, digits: str = "g") -> str:
    """``"LO..HI"`` around ``value`` said with ``bound`` (a phrase of `_AT_LEAST` / `_AT_MOST`,
    else none: a band around it), kept ``close`` to it or not: "over 100" is "100..", "a bit
    over 100" "100..130", "about 100" "70..130". ``digits``: the format of each end."""
    lo: float | None = value * (1 - BAND)
    hi: float | None = value * (1 + BAND)
    if bound in _AT_LEAST:
        lo, hi = value, (hi if close else None)
    elif bound in _AT_MOST:
        lo, hi = (lo if close else None), value
    return f"{'' if lo is None else format(lo, digits)}..{'' if hi is None else format(hi, digits)}"


def bound_before(words: list[str]) -> tuple[str, bool]:
    """The bound (a phrase of `_AT_LEAST` / `_AT_MOST`, or "") the words just before a figure or
    a share end in, and whether a word keeps it close: "a bit over twice the size of X" is a
    band above twice, "just under half" one below half, "well over twice" open above it, "not
    even a third" at most a third."""
    said = " ".join(words)
    for bound in sorted((*_AT_LEAST, *_AT_MOST, *_SHORT_OF), key=len, reverse=True):
        if said == bound or said.endswith(" " + bound):
            if bound in _SHORT_OF:
                return _AT_MOST[0], _SHORT_OF[bound]
            before = said[:len(said) - len(bound)].strip()
            return bound, re.search(rf"(?:^|\s)(?:{_CLOSE})$", before) is not None
    return "", False


def area_bounds(value: str) -> tuple[float | None, float | None]:
    """``"LO..HI"`` as numbers (None for an open end)."""
    lo, _sep, hi = value.partition("..")
    return (float(lo) if lo else None), (float(hi) if hi else None)
