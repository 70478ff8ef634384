"""Two streets named together after "at" ("the corner house at A Close and B Road"; the golds
read "the gas station at Pellicott and Yarnell" so too, heldout31 #4): the place where they
meet, so the target is at their corner (`at_corner_of` A, B the second way), not along each of
them. Read one by one, each street was a way the target runs along. Only names the words type
as streets are joined (bare names keep their reading)."""

from __future__ import annotations

from dataclasses import replace

from worlds_flow.agents.reading.sentence import Found, SentenceParse

# Relations the street was read with on its own, which the corner replaces
_ALONG_ONE = ("along", "near", "next_to")


def _a_street(f: Found) -> bool:
    return f.mention.kind == "name" and f.mention.cls == "road" and f.second is None and \
        f.relation in _ALONG_ONE


def street_corners(sents: list[SentenceParse], anchors: list[Found]) -> None:
    """Rewrites, in place, each pair of streets read "at A and B" as one corner anchor."""
    for sp in sents:
        low = [t.low for t in sp.toks]
        said = [f for f in anchors if any(f.mention is m for m in sp.mentions) and _a_street(f)]
        for a in said:
            b = next((f for f in said if f.mention.start == a.mention.end + 1), None)
            k = a.mention.start
            if b is None or low[a.mention.end] != "and" or k == 0 or low[k - 1] != "at" or \
                    a not in anchors or b not in anchors:
                continue
            anchors[anchors.index(a)] = replace(a, relation="at_corner_of", second=b.mention)
            anchors.remove(b)
