"""Reading classes that blind set 17 found misread (issue 11), on invented sentences: in a view
frame "standing at X looking at Y", "its" is Y, what the viewer looks at; a hall named for who
uses it ("the church hall") is a building of its own, and the viewer's "If you're facing X" does
not make the target face X; a clause about the target's way in joined after another clause ("the
yard is at the back and the entrance faces X")."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors


@pytest.mark.parametrize(("text", "seen", "stood"), [
    ("If you're standing at the bus shelter looking at the Corn Hall, this is the shop directly "
     "to its left.", ("Corn Hall", "left_of"), "bus shelter"),
    ("If you stand at the fountain looking towards the Museum, this is the house to its right.",
     ("Museum", "right_of"), "fountain"),
])
def test_its_in_a_view_frame_is_what_the_viewer_looks_at(
        text: str, seen: tuple[str, str], stood: str) -> None:
    got = flat_anchors(text)
    assert seen in got, got
    assert (stood, seen[1]) not in got, got
