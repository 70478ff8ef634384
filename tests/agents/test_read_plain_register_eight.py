"""Reading classes that blind set 18 found misread (issue 11), on invented sentences: a
"<goods> bank" (bottle bank, clothes bank) is a recycling container, street furniture as a bin
is, and no bank to locate the target by."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of, flat_anchors


@pytest.mark.parametrize("text", [
    "Silver car in the front row of the car park of the Red Lion, near the bottle bank",
    "The blue van parked beside the clothes banks at the back of the Tesco car park.",
])
def test_a_goods_bank_is_a_container_not_an_anchor(text: str) -> None:
    got = anchors_of(text)
    assert not any("bank" in p.lower() for p, _r, _c in got), got
    assert not any(c == "amenity" for _p, _r, c in got), got


def test_a_bank_is_still_a_bank() -> None:
    assert ("bank", "next_to") in flat_anchors("The building next to the bank on Mill Street.")
