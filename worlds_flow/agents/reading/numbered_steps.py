"""A description written as numbered steps ("1) cross the bridge. 2) find X. 3) the square in
front of it is the target."): the step numbers are list marks, not counts or names, and each
step is a sentence of its own. Left in, a mark read as a count or cut the sentence around it,
and the place a step finds ("find X", what "it" names in the next step) was lost."""

from __future__ import annotations

import re

# A step mark where a step opens: "1)", "(2)", "3." or "Step 4:", at the text's start or after
# a sentence's end (or a line break), followed by the step's words
_MARK = re.compile(r"(^|(?<=[.;!?:])\s+|\n\s*)"
                   r"(?:\(?(\d{1,2})\)|(\d{1,2})\.(?!\d)|step\s+(\d{1,2})\s*:)\s+(?=\S)",
                   re.IGNORECASE)


def unnumbered(text: str) -> str:
    """The text without its step marks when it numbers at least two steps 1, 2, ... in order;
    else the text as written (one "2." may end a sentence about a count)."""
    marks = list(_MARK.finditer(text))
    nums = [int(next(g for g in m.groups()[1:] if g is not None)) for m in marks]
    if len(nums) < 2 or nums != list(range(nums[0], nums[0] + len(nums))) or nums[0] > 1:
        return text
    out = _MARK.sub(lambda m: m.group(1) if m.group(1) and not m.group(1).isspace() else (
        " " if m.start() else ""), text)
    return out.strip()
