"""A name many places carry, said with a street ("the one nearest the Banco Azul, along Rua
Nova": the branch on that street), a terse lower-case label of a long name and the side it is
on ("parque x y z, lapa side, along rua nova"), and a tree of a stated kind among many
untagged trees (issue 11, porto-unseen-v8). Invented sentences on invented maps."""

from __future__ import annotations

from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import mapped, tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction
from worlds_flow.sws.classify import classify_line, classify_point


def _ground(objs, text: str, tag: str):
    interp, parse = interpret(text)
    return ground(interp, parse, world(objs, tag, (41.15, -8.61)), seed=0, instruction=text)


def test_a_namesake_said_with_a_street_only_is_the_one_on_that_street() -> None:
    """Before: with no other place but streets named, the bank's first namesake (a large
    building 600 m off) stood for it, and the tree nearest that one was picked; and of the
    trees along the street, an untagged one (it only may be a maple) was "the nearest"."""
    street = tagged("w:rua", LineString([(0, 0), (0, 300)]), classify_line, highway="residential",
                    name="Rua Nova")
    far = mapped("w:hq", box(600, 900, 660, 960), {"building": "office", "name": "Banco Azul"})
    branch = tagged("n:branch", Point(12, 200), classify_point, amenity="bank", name="Banco Azul")
    trees = [tagged(f"n:m{k}", Point(-4, 150 + 12 * k), classify_point, natural="tree",
                    genus="Acer") for k in range(5)]
    # untagged trees nearer the branch may be maples, but the map tags the five
    trees += [tagged(f"n:u{k}", Point(4, 196 + 4 * k), classify_point, natural="tree")
              for k in range(3)]
    g = _ground([street, far, branch, *trees],
                "the second of the five maples along Rua Nova, the one nearest the Banco Azul",
                "namesakes01")
    bank = next(a for a in g.anchors if a.phrase == "Banco Azul")
    assert bank.object_ids[:1] == ("n:branch",), g.anchors
    assert g.candidates[0].object_id == "n:m4", [c.object_id for c in g.candidates[:5]]


def test_a_terse_lower_case_label_names_its_object_in_up_to_five_words() -> None:
    """Before: four name words ran past the three a lone lower-case name may have, and "lapa
    side" was no item of a terse label, so no name was read."""
    p = parse_instruction("parque velho santa rita, lapa side, along rua nova -- about an acre")
    assert p.target_name == "parque velho santa rita", (p.target, p.target_name)


def test_a_tree_of_a_stated_kind_joins_among_many_untagged_nearer_trees() -> None:
    """Before: only the trees nearest the park joined the pool, and the one ginkgo at the far
    end of a park of 400 untagged trees was never a candidate."""
    park = mapped("w:park", box(0, 0, 400, 400), {"leisure": "park", "name": "Jardim Velho"})
    trees = [tagged(f"n:t{i}", Point(5 + 10 * (i % 20), 5 + 10 * (i // 20)), classify_point,
                    natural="tree") for i in range(400)]
    gink = tagged("n:gink", Point(395, 395), classify_point, natural="tree",
                  species="ginkgo_biloba")
    g = _ground([park, *trees, gink], "The ginkgo in the Jardim Velho.", "treepool01")
    assert g.candidates[0].object_id == "n:gink", [c.object_id for c in g.candidates[:5]]
