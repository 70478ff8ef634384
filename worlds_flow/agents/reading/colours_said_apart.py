"""A vehicle's colour said apart from its noun phrase: "a seven-seater in dark navy" (the colour
it is in, right after its noun or a verb of painting) and a description that ends on its colour
alone ("..., its the fourth one from the left, black"). Both read into `attributes.Attrs` like
the target's modifiers; names are `<name>` in the clause words, so a capitalised "White Hart
Lane" is never a colour here."""

from __future__ import annotations

from worlds_flow.agents.reading.attributes import DEGREE, SURFACES, Attrs, colour_runs
from worlds_flow.agents.reading.words import object_word

# Verbs of finishing a body in a colour ("painted in dark green", "done in white")
_FINISHED = {"painted", "finished", "done", "resprayed", "sprayed"}
# What may end the colour run after "in": the clause's end or a word that opens something else
_AFTER = {",", ".", ";", "!", "with", "and", "parked", "sat", "stood", "on", "outside", "near",
          "by", "at", "next", "in", "behind", "beside", "opposite", "across"}


def colour_it_is_in(words: list[str], head: str) -> Attrs:
    """"A big seven-seater in dark navy, parked ...", "the van painted in white": "in" and a
    colour right after the target's head word (or a verb of painting after it), followed by
    no noun of its own ("in green park", "in red brick" are not its colour)."""
    a = Attrs()
    if head not in words:
        return a
    k = words.index(head) + 1
    if k < len(words) and words[k] in _FINISHED:
        k += 1
    if words[k:k + 1] != ["in"]:
        return a
    run = next((r for r in colour_runs(words[k + 1:]) if r[0] == 0), None)
    if run is None:
        return a
    nxt = words[k + 1 + run[1]] if k + 1 + run[1] < len(words) else ","
    if nxt in _AFTER or nxt in SURFACES:
        a.colours = run[2][:1] if run[3] else run[2]
        a.colour_options = run[2] if run[3] and len(run[2]) > 1 else []
    return a


def closing_colour(words: list[str]) -> Attrs:
    """"Counting along the cars ... its the fourth one from the left, black": the clause's last
    comma fragment is a colour alone (a degree word before it at most), after a word that is
    no noun of another thing ("next to the vans, white" would colour the vans)."""
    a = Attrs()
    if "," not in words:
        return a
    cut = len(words) - 1 - words[::-1].index(",")
    seg = [w for w in words[cut + 1:] if w not in DEGREE and w not in (".", "!")]
    before = words[cut - 1] if cut else ""
    run = next((r for r in colour_runs(seg) if r[0] == 0), None)
    if run is None or run[1] != len(seg) or object_word(before) is not None or before == "<name>":
        return a
    a.colours = run[2][:1] if run[3] else run[2]
    a.colour_options = run[2] if run[3] and len(run[2]) > 1 else []
    return a
