"""Find / Inspect on the small world: names, filters, relations, distances, bearings, runtime
nodes."""

from __future__ import annotations

import pytest

from worlds_flow.errors import QueryError, UnknownIdError
from worlds_flow.sws import StructuredWorldState, find, inspect
from worlds_flow.sws.runtime import Detection, PerceptionWriter

TOL = 0.05


def ids(hits) -> list[str]:
    return [h.id for h in hits]


def test_name_exact_fuzzy_accents(small_sws: StructuredWorldState) -> None:
    assert ids(find(small_sws, name="beta hall", fuzzy=False)) == [
        "osm:way/2"
    ]  # accent/case-insensitive
    assert ids(find(small_sws, name="CAFE MÜLLER", fuzzy=False)) == ["osm:node/501"]
    assert find(small_sws, name="Beta", fuzzy=False) == []
    hits = find(small_sws, name="Beta")
    assert hits[0].id == "osm:way/2" and hits[0].score == pytest.approx(0.9)
    typo = find(small_sws, name="Gren Prak")
    assert typo and typo[0].id == "osm:way/4" and 0 < (typo[0].score or 0) < 0.8
    # every name field is searched: addr:street of Béta Hall, and the road itself
    ms = find(small_sws, name="Main Street", fuzzy=False)
    assert ids(ms) == ["osm:way/6", "osm:way/2"] and ms[1].score == pytest.approx(0.85)


def test_class_subtype_tag_area(small_sws: StructuredWorldState) -> None:
    b = ids(find(small_sws, cls="building"))
    assert set(b) == {
        "osm:way/1",
        "osm:way/2",
        "osm:way/3",
        "osm:relation/10",
        "osm:way/9",
    }  # garage too
    assert b[0] == "osm:relation/10"  # no name, no anchor: largest first
    assert ids(find(small_sws, cls="parking", subtype="multi-storey")) == ["osm:way/9"]
    assert ids(find(small_sws, tags={"building": "house"})) == ["osm:way/2"]
    assert set(ids(find(small_sws, tags=["highway"]))) == {"osm:way/6", "osm:way/7", "osm:way/11"}
    assert set(ids(find(small_sws, cls="building", min_area=500))) == {
        "osm:relation/10",
        "osm:way/9",
    }
    assert ids(find(small_sws, cls="building", max_area=90)) == ["osm:way/3"]
    assert len(find(small_sws, limit=3)) == 3


def test_relations_and_metric(small_sws: StructuredWorldState) -> None:
    assert ids(find(small_sws, relation="inside", anchors=["osm:way/4"])) == ["osm:way/5"]
    assert ids(find(small_sws, relation="contains", anchors=["osm:way/5"])) == ["osm:way/4"]
    assert ids(find(small_sws, cls="road", relation="overlaps", anchors="osm:way/4")) == [
        "osm:way/7"
    ]
    assert set(ids(find(small_sws, relation="adjacent", anchors=["osm:way/6"]))) == {
        "osm:way/4",
        "osm:way/7",
    }
    # several anchors: any of them
    both = find(small_sws, relation="inside", anchors=["osm:way/4", "osm:way/1"])
    assert set(ids(both)) == {"osm:way/5", "osm:node/501"}
    near = find(small_sws, cls="building", relation="near", anchors=["osm:way/1"], within_m=11)
    assert set(ids(near)) == {"osm:way/2", "osm:way/3"}  # footprint gaps 10 m and 2 m
    w = find(small_sws, cls="building", anchors=["osm:way/1"], within_m=20.5)
    assert ids(w) == ["osm:way/3", "osm:way/2"]  # sorted by centroid distance (11 m, 20 m)
    assert w[0].distance_m == pytest.approx(11.0, abs=TOL) and w[1].distance_m == pytest.approx(
        20.0, abs=TOL
    )


def test_bearings(small_sws: StructuredWorldState) -> None:
    east = find(small_sws, cls="building", anchors=["osm:way/1"], bearing="E", within_m=25)
    assert ids(east) == ["osm:way/2"] and east[0].bearing == "E"
    assert ids(
        find(small_sws, cls="building", anchors=["osm:way/1"], bearing="n", within_m=25)
    ) == ["osm:way/3"]
    sw = find(small_sws, cls="water", anchors=["osm:way/4"], bearing="SW")
    assert ids(sw) == ["osm:way/5"]
    assert sw[0].distance_m == pytest.approx(14.14, abs=TOL)
    assert ids(find(small_sws, cls="building", anchors=["osm:way/1"], bearing="W")) == []


def test_bad_queries(small_sws: StructuredWorldState) -> None:
    with pytest.raises(QueryError, match="unknown class") as e:
        find(small_sws, cls="castle")
    assert "building" in (e.value.fix or "")
    with pytest.raises(QueryError, match="unknown relation") as e:
        find(small_sws, relation="beside", anchors=["osm:way/1"])
    assert "adjacent" in (e.value.fix or "")
    with pytest.raises(QueryError, match="unknown bearing"):
        find(small_sws, bearing="NNE", anchors=["osm:way/1"])
    with pytest.raises(QueryError, match="unknown provenance"):
        find(small_sws, provenance="imagined")
    with pytest.raises(QueryError, match="need at least one anchor"):
        find(small_sws, relation="inside")
    with pytest.raises(UnknownIdError) as u:
        find(small_sws, relation="inside", anchors=["osm:way/44"])
    assert "osm:way/4" in u.value.close_matches
    with pytest.raises(UnknownIdError) as u:
        inspect(small_sws, "way/4")
    assert u.value.close_matches[0] == "osm:way/4"


def test_inspect(small_sws: StructuredWorldState) -> None:
    r = inspect(small_sws, "osm:way/1")
    assert (
        r.cls == "building"
        and r.names == {"name": "Alpha House"}
        and r.area_m2 == pytest.approx(100, abs=0.2)
    )
    assert r.relations["contains"] == ["osm:node/501"] and r.relations["adjacent"] == ["osm:way/3"]
    nb = {n.id: n for n in r.neighbours}
    assert nb["osm:node/501"].distance_m == pytest.approx(0.0, abs=TOL)
    assert (
        nb["osm:way/3"].distance_m == pytest.approx(11.0, abs=TOL)
        and nb["osm:way/3"].bearing == "N"
    )
    assert (
        nb["osm:way/2"].distance_m == pytest.approx(20.0, abs=TOL)
        and nb["osm:way/2"].bearing == "E"
    )
    assert [n.distance_m for n in r.neighbours] == sorted(n.distance_m for n in r.neighbours)
    lon, lat = r.centroid_wgs84
    assert lon == pytest.approx(25.0, abs=1e-3) and lat == pytest.approx(60.0, abs=1e-3)
    d = r.model_dump(mode="json")
    assert d["evidence"]["observation_count"] == 0
    assert len(inspect(small_sws, "osm:way/1", k=2).neighbours) == 2


def test_runtime_nodes_searchable(small_sws: StructuredWorldState) -> None:
    det = Detection(
        concept="red suv",
        cls="vehicle",
        subtype="suv",
        attributes={"colour": "red"},
        footprint_wkt="POLYGON ((110 10, 114 10, 114 12, 110 12, 110 10))",
        score=0.8,
        observation_ref="p0s1",
    )
    layer, assigned = PerceptionWriter().apply(small_sws.runtime, [det])
    sws = small_sws.with_runtime(layer)
    rt = assigned[0]
    assert ids(find(sws, cls="vehicle")) == [rt]
    assert ids(find(sws, provenance="runtime")) == [rt]
    assert rt not in ids(find(sws, provenance="prior"))
    assert ids(find(sws, cls="vehicle", relation="inside", anchors=["osm:way/9"])) == [rt]
    assert ids(find(sws, tags={"colour": "red"})) == [rt]
    # a runtime anchor: prior objects related to it, computed on the fly
    assert ids(find(sws, relation="contains", anchors=[rt])) == ["osm:way/9"]
    assert "osm:way/9" in ids(find(sws, anchors=[rt], within_m=10))
    # Inspect: observation context of the garage and relations of the runtime node
    g = inspect(sws, "osm:way/9")
    assert [o.id for o in g.observed] == [rt] and g.observed[0].relation == "contains"
    assert g.observed[0].evidence.observation_count == 1
    r = inspect(sws, rt)
    assert r.provenance == "runtime" and r.relations["inside"] == ["osm:way/9"]


def test_find_answers_kept_on_the_prior(small_world_path, monkeypatch) -> None:
    """States over one prior without runtime objects (the L Reasoners of a stage) find each
    thing once; a state with runtime objects is searched afresh; callers get their own lists."""
    from worlds_flow.sws import load_prior
    from worlds_flow.sws.names import NameIndex

    prior = load_prior(small_world_path, use_cache=False)
    calls: list[str] = []
    scores = NameIndex.scores
    monkeypatch.setattr(NameIndex, "scores",
                        lambda self, name, fuzzy: calls.append(name) or scores(self, name, fuzzy))
    def beta(**more):
        return find(StructuredWorldState(prior), name="Beta", **more)

    first = beta(anchors=["osm:way/4"])
    again = beta(anchors=("osm:way/4",))
    assert again == first and again is not first and calls == ["Beta"]
    again.clear()
    assert ids(beta(anchors=["osm:way/4"])) == ids(first)
    assert beta(anchors=["osm:way/4"], limit=1) == first[:1]
    assert calls == ["Beta", "Beta"]  # other filters: another answer
    det = Detection(concept="beta sign", cls="vehicle", attributes={"name": "Beta"},
                    footprint_wkt="POLYGON ((110 10, 114 10, 114 12, 110 12, 110 10))",
                    score=0.8, observation_ref="p0s1")
    layer, assigned = PerceptionWriter().apply(StructuredWorldState(prior).runtime, [det])
    seen = find(StructuredWorldState(prior, layer), name="Beta", anchors=["osm:way/4"])
    assert calls == ["Beta", "Beta", "Beta"] and assigned[0] in ids(seen)


def test_parallel_askers_of_one_question_wait_for_the_first(small_world_path, monkeypatch) -> None:
    """The L Reasoners run in parallel threads and ask the same question at once: it is
    computed once, and every asker gets that answer."""
    import threading
    import time

    from worlds_flow.sws import load_prior
    from worlds_flow.sws.names import NameIndex

    prior = load_prior(small_world_path, use_cache=False)
    calls: list[str] = []
    scores = NameIndex.scores

    def slow(self, name, fuzzy):
        calls.append(name)
        time.sleep(0.05)  # the others arrive while the first computes
        return scores(self, name, fuzzy)

    monkeypatch.setattr(NameIndex, "scores", slow)
    start = threading.Barrier(5)
    answers: list[list[str]] = []

    def ask() -> None:
        start.wait()
        answers.append(ids(find(StructuredWorldState(prior), name="Beta")))

    threads = [threading.Thread(target=ask) for _ in range(5)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert calls == ["Beta"] and answers == [["osm:way/2"]] * 5


def test_an_asker_waits_for_a_slow_first_asker_only_so_long(small_world_path, monkeypatch) -> None:
    """Every wait is bounded: behind a first asker slower than FIND_WAIT_S, the others compute
    the answer themselves (the same answer) instead of waiting on."""
    import threading
    import time

    from worlds_flow.sws import load_prior, query
    from worlds_flow.sws.names import NameIndex

    prior = load_prior(small_world_path, use_cache=False)
    monkeypatch.setattr(query, "FIND_WAIT_S", 0.05)
    calls: list[float] = []
    scores = NameIndex.scores
    first_in = threading.Event()

    def slow_first(self, name, fuzzy):
        calls.append(time.monotonic())
        if len(calls) == 1:
            first_in.set()
            time.sleep(0.5)  # far beyond the wait
        return scores(self, name, fuzzy)

    monkeypatch.setattr(NameIndex, "scores", slow_first)
    answers: dict[str, list[str]] = {}
    first = threading.Thread(target=lambda: answers.__setitem__(
        "first", ids(find(StructuredWorldState(prior), name="Beta"))))
    first.start()
    assert first_in.wait(5)
    t0 = time.monotonic()
    answers["second"] = ids(find(StructuredWorldState(prior), name="Beta"))
    waited = time.monotonic() - t0
    first.join(5)
    assert len(calls) == 2 and waited < 0.4  # computed itself after the bounded wait
    assert answers == {"first": ["osm:way/2"], "second": ["osm:way/2"]}
