"""`datafile.no_gc` (the prior build and the cache load run inside it): what the block made
leaves it in the oldest GC generation, so the first allocations after a build or a warm load do
not scan the whole prior; garbage made by a block that raised stays young."""

from __future__ import annotations

import gc

import pytest

from worlds_flow.datafile import no_gc


class _Made:
    """A GC-tracked object (an instance with a __dict__) the test can find by identity."""


def _generation_of(obj: object) -> int | None:
    for g in range(3):
        if any(o is obj for o in gc.get_objects(generation=g)):
            return g
    return None


def test_block_objects_go_to_the_oldest_generation() -> None:
    assert gc.isenabled()
    with no_gc():
        made = _Made()
        assert not gc.isenabled()
    assert gc.isenabled()
    assert _generation_of(made) == 2


def test_a_raising_block_keeps_its_objects_young_and_the_gc_on() -> None:
    kept: list[_Made] = []
    with pytest.raises(RuntimeError), no_gc():
        kept.append(_Made())
        raise RuntimeError("boom")
    assert gc.isenabled()
    assert _generation_of(kept[0]) in (0, 1)


def test_nested_block_leaves_the_gc_to_the_outer_one() -> None:
    with no_gc():
        with no_gc():
            pass
        assert not gc.isenabled()
    assert gc.isenabled()
