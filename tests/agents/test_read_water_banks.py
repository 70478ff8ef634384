"""A water's bank said as a compound (issue 11, munich-unseen-v8): "the canal bank", "the river
banks", "the riverbank" are the bank of that water, as "the bank of the river" is read: the
anchor is the water, never a bank (the amenity) the water word modifies. Invented sentences."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of


@pytest.mark.parametrize(("text", "water"), [
    ("the bench right on the canal bank, near the lock", "canal"),
    ("A boathouse on the stream banks behind the mill.", "stream"),
    ("the kiosk on the riverbank", "river"),
    ("The little lawn on the river-bank by the footbridge.", "river"),
])
def test_a_water_word_before_bank_is_the_water_the_bank_is_of(text: str, water: str) -> None:
    anchors = anchors_of(text)
    assert any(ph == water and cls == "waterway" for ph, _rel, cls in anchors), anchors
    assert not any(cls == "amenity" for _ph, _rel, cls in anchors), anchors


def test_a_bank_named_by_its_owner_stays_a_bank() -> None:
    anchors = anchors_of("the cafe next to the Savings bank on the high street")
    assert not any(cls == "waterway" for _ph, _rel, cls in anchors), anchors


def test_a_capitalised_river_bank_is_a_name() -> None:
    anchors = anchors_of("the van parked outside The River Bank on Mill Road")
    assert not any(ph == "river" for ph, _rel, _cls in anchors), anchors
