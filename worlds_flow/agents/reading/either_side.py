"""A thing said to stand on either side of the target ("with a tennis court either side of it",
"either side of it are car parks", "with sheds on both sides"): the target is between two of
them, one generic anchor (`between`), as if written "between two tennis courts"."""

from __future__ import annotations

import re

# The thing on each side: one to three words ("a white van", "tennis court", "car parks")
_THING = r"((?:[\w'-]+\s+){0,2}?[\w'-]+)"
_SIDES = r"(?:on\s+)?(?:either|each|both)\s+sides?"
# "with a tennis court either side of it", "with car parks on both sides" (a way "lined with
# trees on both sides" is edged by them, no place between two)
_WITH = re.compile(r"(?<!lined )(?<!edged )(?<!bordered )\bwith\s+(?:(an?|one|two)\s+)?"
                   + _THING + r"\s+" + _SIDES + r"(?:\s+of\s+(?:it|them|the\s+\w+))?\b", re.I)
# "either side of it are car parks", "on both sides of it there are sheds"
_SAID_FIRST = re.compile(_SIDES + r"\s+of\s+(?:it|them)\s+(?:there\s+)?(?:are|is)\s+"
                         r"(?:(an?|one|two|some)\s+)?" + _THING + r"(?=\s*(?:[,.;!?)]|$))",
                         re.I)


def _between(m: re.Match[str]) -> str:
    return f"between {'two ' if (m.group(1) or '').lower() in ('a', 'an', 'one') else ''}" \
           f"{m.group(2)}"


def flanked(text: str) -> str:
    """The text with a thing on either side of the target said as "between" two of them."""
    return _SAID_FIRST.sub(_between, _WITH.sub(_between, text))
