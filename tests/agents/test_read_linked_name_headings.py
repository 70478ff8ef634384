"""Issue 11 (helsinki-unseen-v7 003's class, once "sculpture" became an object noun): a heading
before a colon that is a name with lower-case links ("Quillfish and the Kettle: sculpture on
X", "Vessa of the Rocks: the little sculpture by Y") is a name, as a heading of capitalised words
only already was; before, its "and the" made it a form's field label whenever an object noun
followed the colon, and the name was dropped. A label of the vocabulary's words with a link
("Point of interest:") stays a label. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "name"), [
    ("Quillfish and the Kettle: sculpture on Lark Lane.", "Quillfish"),
    ("Vessa of the Rocks: the little sculpture by Lark Lane.", "Vessa"),
])
def test_a_linked_name_before_a_colon_is_a_name(text: str, name: str) -> None:
    interp, _p = interpret(text)
    said = [a.phrase for a in interp.anchors] + [interp.target_name or ""]
    assert any(p.startswith(name) for p in said), said


def test_a_linked_label_stays_a_label() -> None:
    interp, _p = interpret("Point of interest: the small fountain by Lark Lane.")
    assert interp.target_class is not None and interp.target.endswith("fountain"), interp
    assert not any(a.phrase.lower().startswith("point") for a in interp.anchors), interp.anchors
