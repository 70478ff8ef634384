"""The passes over the raw text before it is tokenised. Each rewrites one way of writing that
the grammar would misread into the plain form it reads; the last takes a stated area out of
the text. They run in one fixed order, because some read what an earlier one leaves: the
capitals as written, the sentence ends, the text's start."""

from __future__ import annotations

from collections.abc import Callable

from worlds_flow.agents.reading.asked_after_naming import asked_after_naming
from worlds_flow.agents.reading.door_counts import doors_as_reach
from worlds_flow.agents.reading.enclosed_participles import enclosures_joined
from worlds_flow.agents.reading.measures import read_area
from worlds_flow.agents.reading.name_asides import name_asides_dropped
from worlds_flow.agents.reading.numbered_steps import unnumbered
from worlds_flow.agents.reading.set_off_contents import contents_set_off
from worlds_flow.agents.reading.short_forms import spelt_out
from worlds_flow.agents.reading.shouted import unshouted
from worlds_flow.agents.reading.walking_times import walks_as_reach

# The rewrites, in the order they run.
TEXT_PASSES: tuple[Callable[[str], str], ...] = (
    # "by St X (a Wren church)": an aside on the name before it. First, while the text is as
    # written: the aside is told from a bracket after a common noun by that name's capital,
    # which `unshouted` would take away from a text in capitals.
    name_asides_dropped,
    # "a minute's walk from X": within 80 m of X. Blind to case and to the others' rewrites;
    # early, so that no later pass reads the possessive before "walk" as a name.
    walks_as_reach,
    # "a few doors down from X": within 60 m of X. Beside the walks, for the same reason: the
    # reach is read from the plain "within N m of X" (a counted "two doors down" is left).
    doors_as_reach,
    # "RED BRICK HALL ON THE CORNER OF A AND B": read in lower case, where names are found
    # without capitals. Before `spelt_out`, whose "&" between lower-case words then reads a
    # text in capitals as it reads one in lower case.
    unshouted,
    # "the fenced in tennis court": one adjective, "fenced-in". Blind to case; before the
    # passes that read sentence ends and starts, as it only joins two words.
    enclosures_joined,
    # "i.e." / "e.g." end no sentence; "A Rd & B St" are two streets. Before `unnumbered`,
    # which finds its step marks after sentence ends: a restating period is none.
    spelt_out,
    # "1) cross the bridge. 2) find X": the step marks go. Before `contents_set_off`, which
    # reads its place from the text's start, where a first step's mark would stand.
    unnumbered,
    # "X is a statue in Y -- which bench stands nearest it?": the bench, nearest the X statue.
    # Whole-text like `contents_set_off`, on the plain text; they never both match (its text
    # opens with an article and a place, this one with a name and "is a").
    asked_after_naming,
    # "the park at X -- the tree in it nearest Y": the tree, in the park. Last of the rewrites:
    # it matches the whole text, so it reads the text the others have made plain.
    contents_set_off,
)


def prepared(text: str) -> tuple[str, str | None]:
    """The text after every pass, and the area it states (``"LO..HI"`` m², or None). The area
    ("about 700 m2") is read last, from the plain text, and taken out of it so that its figure
    is no count and its unit no object."""
    for rewrite in TEXT_PASSES:
        text = rewrite(text)
    return read_area(text)
