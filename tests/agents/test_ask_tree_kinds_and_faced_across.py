"""A tree's kind is not asked by eye (the map's genus or species tag says it; a look passes any
tree, and the untagged trees it passed out-ranked the one the map tags with the kind), and "it
faces Y across X" reads as "across X from Y" (issue 11, porto-unseen-v8). Invented sentences on
an invented map."""

from __future__ import annotations

from shapely.geometry import Point, box

from tests.agents.invented_maps import mapped, tagged, world
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction
from worlds_flow.sws.classify import classify_point


def test_a_tree_kind_gets_no_visual_question() -> None:
    """Before: each untagged tree was asked "Is it a ginkgo?" by eye and passed."""
    park = mapped("w:park", box(0, 0, 100, 100), {"leisure": "park", "name": "Jardim Velho"})
    trees = [tagged(f"n:t{i}", Point(10 + 10 * i, 50), classify_point, natural="tree")
             for i in range(6)]
    trees.append(tagged("n:gink", Point(50, 80), classify_point, natural="tree",
                        species="ginkgo_biloba"))
    sws = world([park, *trees], "askkinds01")
    text = "The ginkgo in the Jardim Velho."
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    reqs = ask(interp.model_copy(update={"anchors": tuple(g.anchors)}), tuple(g.anchors),
               tuple(g.candidates), sws, reasoner_id="r0")
    assert reqs and all(r.kind == "geometric" for r in reqs), [r.question for r in reqs]


def test_faces_y_across_x_is_across_x_from_y() -> None:
    """Before: the street came out "across from" the target and the faced place "facing"."""
    p = parse_instruction("The chapel on Largo Novo -- it faces the museum across Rua Velha.")
    got = [(a.phrase, a.relation, a.second.phrase if a.second else None) for a in p.anchors]
    assert ("museum", "across_from", "Rua Velha") in got, got
    assert all(a.phrase != "Rua Velha" for a in p.anchors), got
