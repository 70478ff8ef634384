"""Street types shortened before a Portuguese street name ("R. do X", "av. dom y", "Pc. Z") and
trees by their common kind against the map's botanical tags (genus=Acer for "the maple")
(issue 11, porto-unseen-v8). Invented sentences on invented maps (no ../shared needed)."""

from __future__ import annotations

from shapely.geometry import Point, box

from tests.agents.invented_maps import mapped, tagged, world
from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction
from worlds_flow.sws.classify import classify_point


def test_a_shortened_street_type_is_read_as_its_word_and_keeps_the_name() -> None:
    """Before: the abbreviation's period ended the sentence in mid-name, so the anchor was "R"
    or "Pc" and the name was lost."""
    anchors = [a for a, _r, _c in anchors_of("The kiosk in Pc. do Infante, on R. das Flores.")]
    assert anchors == ["Praça do Infante", "Rua das Flores"], anchors
    anchors = [a for a, _r, _c in anchors_of("the bench along av. dom pedro ii, by the pond")]
    assert anchors[0].lower() == "avenida dom pedro ii", anchors
    # Guard: an initial before a surname is no street ("Fly to the shop by A. Silva & R. Costa.")
    assert "Rua Costa" not in str(anchors_of("Fly to the shop by A. Silva & R. Costa."))


def test_a_tree_kind_in_the_plural_and_the_ginkgo_are_trees() -> None:
    """Before: "the five maples" and "the ginkgo" read no target class."""
    p = parse_instruction("the second of the three maples along Rua Nova, the one nearest the bank")
    assert (p.target_class, p.target_subtype) == ("tree", "maple"), p.target
    p = parse_instruction("The ginkgo in the Jardim Velho, the tall one.")
    assert (p.target_class, p.target_subtype) == ("tree", "ginkgo"), p.target


def test_a_tree_kind_finds_the_tree_its_genus_or_species_tag_names() -> None:
    """Before: a stated maple matched no tree's subtype "Acer" (0.1), below every untagged tree,
    so among many trees the maple was never a candidate."""
    park = mapped("w:park", box(0, 0, 200, 200), {"leisure": "park", "name": "Jardim Velho"})
    trees = [tagged(f"n:t{i}", Point(10 + 9 * (i % 20), 10 + 9 * (i // 20)), classify_point,
                    natural="tree") for i in range(60)]
    trees.append(tagged("n:oak", Point(150, 150), classify_point, natural="tree", genus="Quercus"))
    trees.append(tagged("n:maple", Point(160, 160), classify_point, natural="tree", genus="Acer"))
    trees.append(tagged("n:gink", Point(170, 150), classify_point, natural="tree",
                        species="ginkgo_biloba"))
    sws = world([park, *trees], "treegenera01")
    for text, want in (("The maple in the Jardim Velho.", "n:maple"),
                       ("The ginkgo in the Jardim Velho.", "n:gink")):
        interp, parse = interpret(text)
        ids = [c.object_id for c in ground(interp, parse, sws, seed=0, instruction=text).candidates]
        assert ids[:1] == [want], (text, ids[:5])


def test_r_before_a_name_of_two_capitalised_words_is_a_street() -> None:
    """Before: "R. Inês Barata" (no particle: a street named after a person) read as a river.
    A one-word name after "R." stays a river ("over R. Cam", as the gold reads it), and so does
    a name a river word follows."""
    anchors = anchors_of("the kiosk on R. Inês Barata, by the school")
    assert [(a, c) for a, _r, c in anchors][:1] == [("Rua Inês Barata", "road")], anchors
    assert anchors_of("the bar on R. Inês dos Santos")[0][0] == "Rua Inês dos Santos"
    anchors = anchors_of("the footbridge over R. Wendle, near the lock")
    assert [a for a, _r, _c in anchors][:1] == ["River Wendle"], anchors
    assert "Rua" not in str(anchors_of("Fly to the shop by A. Silva & R. Costa Lima."))
    assert "Rua" not in str(anchors_of("the weir on the R. Little Wendle river"))
