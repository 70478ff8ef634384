""""It faces the station across Rua Nova": what the target faces across a street is the place
across that street from it, as "across Rua Nova from the station" says (one anchor, the station,
its second the street between them). Read as two anchors, the street came out "across from"
the target (the street lies right beside it, not across from it) and the faced place only
"facing"."""

from __future__ import annotations

import re
from dataclasses import replace

from worlds_flow.agents.reading.sentence import Found


def faced_across(found: list[Found], text: str) -> list[Found]:
    """The faced place and the street across which it is faced made one across-from anchor
    (see the module); ``found`` unchanged where the text does not say "faces Y across X"."""
    low = text.lower()
    for k in range(len(found) - 1):
        faced, street = found[k], found[k + 1]
        if faced.relation != "facing" or street.relation != "across_from" or \
                faced.second is not None or street.second is not None:
            continue
        said = re.search(re.escape(faced.mention.phrase.lower()) + r"\s+(?:right\s+)?across"
                         r"\s+(?:the\s+)?" + re.escape(street.mention.phrase.lower()), low)
        if said is None:
            continue
        merged = replace(faced, relation="across_from", second=street.mention)
        return [*found[:k], merged, *found[k + 2:]]
    return found
