"""The unseen mission sets (configs/bench/london-unseen*.yaml (v1-v17),
vancouver-unseen*.yaml (v1-v10), monaco-unseen*.yaml (v1-v8), munich-unseen-v1-v10.yaml,
helsinki-unseen-v1-v10.yaml, porto-unseen-v1-v9.yaml): every mission's stated facts hold on the
map and single out its target (and its target_xy is the target's scoring point), the sets share
no target with each other or with the generated london_city-v1 set, and all are scored under
the suite's CityNav protocol budget."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from worlds_flow.eval.episodes import load_episode_set
from worlds_flow.eval.mission_check import check_episode_set
from worlds_flow.eval.suite import load_bench_config
from worlds_flow.paths import REPO_ROOT

BENCH = REPO_ROOT / "configs" / "bench"
V2 = BENCH / "episodes" / "london_city-unseen-v2.json"
V3 = BENCH / "episodes" / "london_city-unseen-v3.json"
VAN1 = BENCH / "episodes" / "vancouver-unseen-v1.json"
MON1 = BENCH / "episodes" / "monaco-unseen-v1.json"
VAN2 = BENCH / "episodes" / "vancouver-unseen-v2.json"
MON2 = BENCH / "episodes" / "monaco-unseen-v2.json"
V4 = BENCH / "episodes" / "london_city-unseen-v4.json"
VAN3 = BENCH / "episodes" / "vancouver-unseen-v3.json"
V5 = BENCH / "episodes" / "london_city-unseen-v5.json"
V6 = BENCH / "episodes" / "london_city-unseen-v6.json"
V7 = BENCH / "episodes" / "london_city-unseen-v7.json"
MUN1 = BENCH / "episodes" / "munich_altstadt-unseen-v1.json"
HEL1 = BENCH / "episodes" / "helsinki_centre-unseen-v1.json"
POR1 = BENCH / "episodes" / "porto_centre-unseen-v1.json"
VAN4 = BENCH / "episodes" / "vancouver-unseen-v4.json"
MUN2 = BENCH / "episodes" / "munich_altstadt-unseen-v2.json"
HEL2 = BENCH / "episodes" / "helsinki_centre-unseen-v2.json"
POR2 = BENCH / "episodes" / "porto_centre-unseen-v2.json"
MON3 = BENCH / "episodes" / "monaco-unseen-v3.json"
VAN5 = BENCH / "episodes" / "vancouver-unseen-v5.json"
HEL3 = BENCH / "episodes" / "helsinki_centre-unseen-v3.json"
MUN3 = BENCH / "episodes" / "munich_altstadt-unseen-v3.json"
V8 = BENCH / "episodes" / "london_city-unseen-v8.json"
POR3 = BENCH / "episodes" / "porto_centre-unseen-v3.json"
V9 = BENCH / "episodes" / "london_city-unseen-v9.json"
MUN4 = BENCH / "episodes" / "munich_altstadt-unseen-v4.json"
V10 = BENCH / "episodes" / "london_city-unseen-v10.json"
HEL4 = BENCH / "episodes" / "helsinki_centre-unseen-v4.json"
V11 = BENCH / "episodes" / "london_city-unseen-v11.json"
VAN6 = BENCH / "episodes" / "vancouver-unseen-v6.json"
MON4 = BENCH / "episodes" / "monaco-unseen-v4.json"
V12 = BENCH / "episodes" / "london_city-unseen-v12.json"
POR4 = BENCH / "episodes" / "porto_centre-unseen-v4.json"
MUN5 = BENCH / "episodes" / "munich_altstadt-unseen-v5.json"
HEL5 = BENCH / "episodes" / "helsinki_centre-unseen-v5.json"
VAN7 = BENCH / "episodes" / "vancouver-unseen-v7.json"
V13 = BENCH / "episodes" / "london_city-unseen-v13.json"
POR5 = BENCH / "episodes" / "porto_centre-unseen-v5.json"
V14 = BENCH / "episodes" / "london_city-unseen-v14.json"
HEL6 = BENCH / "episodes" / "helsinki_centre-unseen-v6.json"
MUN6 = BENCH / "episodes" / "munich_altstadt-unseen-v6.json"
MON5 = BENCH / "episodes" / "monaco-unseen-v5.json"
POR6 = BENCH / "episodes" / "porto_centre-unseen-v6.json"
HEL7 = BENCH / "episodes" / "helsinki_centre-unseen-v7.json"
VAN8 = BENCH / "episodes" / "vancouver-unseen-v8.json"
MUN7 = BENCH / "episodes" / "munich_altstadt-unseen-v7.json"
MON6 = BENCH / "episodes" / "monaco-unseen-v6.json"
POR7 = BENCH / "episodes" / "porto_centre-unseen-v7.json"
HEL8 = BENCH / "episodes" / "helsinki_centre-unseen-v8.json"
V15 = BENCH / "episodes" / "london_city-unseen-v15.json"
VAN9 = BENCH / "episodes" / "vancouver-unseen-v9.json"
MUN8 = BENCH / "episodes" / "munich_altstadt-unseen-v8.json"
POR8 = BENCH / "episodes" / "porto_centre-unseen-v8.json"
HEL9 = BENCH / "episodes" / "helsinki_centre-unseen-v9.json"
V16 = BENCH / "episodes" / "london_city-unseen-v16.json"
MON7 = BENCH / "episodes" / "monaco-unseen-v7.json"
MUN9 = BENCH / "episodes" / "munich_altstadt-unseen-v9.json"
POR9 = BENCH / "episodes" / "porto_centre-unseen-v9.json"
VAN10 = BENCH / "episodes" / "vancouver-unseen-v10.json"
HEL10 = BENCH / "episodes" / "helsinki_centre-unseen-v10.json"
V17 = BENCH / "episodes" / "london_city-unseen-v17.json"
MON8 = BENCH / "episodes" / "monaco-unseen-v8.json"
MUN10 = BENCH / "episodes" / "munich_altstadt-unseen-v10.json"
# Each hand-written set: its map and the fewest missions it holds.
SETS = {V2: ("london_city", 20), V3: ("london_city", 20), VAN1: ("vancouver", 15),
        MON1: ("monaco", 12), VAN2: ("vancouver", 15), MON2: ("monaco", 12),
        V4: ("london_city", 15), VAN3: ("vancouver", 15), V5: ("london_city", 15),
        MUN1: ("munich_altstadt", 15), HEL1: ("helsinki_centre", 15),
        POR1: ("porto_centre", 15), V6: ("london_city", 20),
        VAN4: ("vancouver", 15), MUN2: ("munich_altstadt", 15),
        HEL2: ("helsinki_centre", 15), V7: ("london_city", 20),
        POR2: ("porto_centre", 15), MON3: ("monaco", 15),
        VAN5: ("vancouver", 20), HEL3: ("helsinki_centre", 15),
        MUN3: ("munich_altstadt", 15),
        V8: ("london_city", 20), POR3: ("porto_centre", 15),
        V9: ("london_city", 20), MUN4: ("munich_altstadt", 15),
        V10: ("london_city", 20), HEL4: ("helsinki_centre", 15),
        V11: ("london_city", 20), VAN6: ("vancouver", 15),
        MON4: ("monaco", 15), V12: ("london_city", 20),
        POR4: ("porto_centre", 15), MUN5: ("munich_altstadt", 15),
        HEL5: ("helsinki_centre", 15), VAN7: ("vancouver", 15),
        V13: ("london_city", 20), POR5: ("porto_centre", 15),
        V14: ("london_city", 20), HEL6: ("helsinki_centre", 15),
        MUN6: ("munich_altstadt", 20), MON5: ("monaco", 15),
        POR6: ("porto_centre", 20), HEL7: ("helsinki_centre", 15),
        VAN8: ("vancouver", 20), MUN7: ("munich_altstadt", 15),
        MON6: ("monaco", 20), POR7: ("porto_centre", 15),
        HEL8: ("helsinki_centre", 20), V15: ("london_city", 15),
        VAN9: ("vancouver", 20), MUN8: ("munich_altstadt", 15),
        POR8: ("porto_centre", 20), HEL9: ("helsinki_centre", 15),
        V16: ("london_city", 20), MON7: ("monaco", 15),
        MUN9: ("munich_altstadt", 15), POR9: ("porto_centre", 15),
        VAN10: ("vancouver", 20), HEL10: ("helsinki_centre", 15),
        V17: ("london_city", 15),
        MON8: ("monaco", 15),
        MUN10: ("munich_altstadt", 15)}
SET_IDS = ["v2", "v3", "vancouver-v1", "monaco-v1", "vancouver-v2", "monaco-v2", "v4",
           "vancouver-v3", "v5", "munich-v1", "helsinki-v1", "porto-v1", "v6",
           "vancouver-v4", "munich-v2", "helsinki-v2", "v7", "porto-v2",
           "monaco-v3", "vancouver-v5", "helsinki-v3",
           "munich-v3", "v8", "porto-v3", "v9", "munich-v4", "v10", "helsinki-v4", "v11",
           "vancouver-v6", "monaco-v4", "v12", "porto-v4",
           "munich-v5", "helsinki-v5", "vancouver-v7", "v13", "porto-v5", "v14",
           "helsinki-v6", "munich-v6", "monaco-v5", "porto-v6", "helsinki-v7",
           "vancouver-v8", "munich-v7", "monaco-v6", "porto-v7",
           "helsinki-v8", "v15", "vancouver-v9", "munich-v8", "porto-v8",
           "helsinki-v9", "v16", "monaco-v7", "munich-v9", "porto-v9",
           "vancouver-v10", "helsinki-v10",
           "v17",
           "monaco-v8",
           "munich-v10"]
_COLOUR = re.compile(r"\b(red|blue|grey|gray|white|brown|green|black|yellow|orange|beige|silver)\b")


@pytest.mark.parametrize("path", list(SETS), ids=SET_IDS)
def test_shape_and_map_only_cues(path: Path) -> None:
    es = load_episode_set(path)
    map_name, fewest = SETS[path]
    assert len(es.episodes) >= fewest
    assert {e.map for e in es.episodes} == {map_name}
    assert {e.meta["difficulty"] for e in es.episodes} == {"easy", "medium", "hard"}
    for e in es.episodes:
        assert e.target_id and e.target_id.startswith("osm:") and e.meta.get("facts"), e.episode_id
        assert e.start.z == 50.0, e.episode_id
        # no colour cue (a colour word inside a capitalised name, "Gray's Inn", is a name)
        assert not _COLOUR.search(e.instruction), e.episode_id


def test_unseen_sets_reuse_no_target() -> None:
    """Each set's targets are distinct, and no target of a set appears in any set before it."""
    sets = [load_episode_set(BENCH / "episodes" / f) for f in (
        "london_city-v1.json", "london_city-unseen-v1.json", "london_city-unseen-v2.json",
        "london_city-unseen-v3.json", "vancouver-unseen-v1.json", "monaco-unseen-v1.json",
        "vancouver-unseen-v2.json", "monaco-unseen-v2.json", "london_city-unseen-v4.json",
        "vancouver-unseen-v3.json", "london_city-unseen-v5.json",
        "munich_altstadt-unseen-v1.json", "helsinki_centre-unseen-v1.json",
        "porto_centre-unseen-v1.json", "london_city-unseen-v6.json",
        "vancouver-unseen-v4.json", "munich_altstadt-v1.json", "munich_altstadt-unseen-v2.json",
        "helsinki_centre-unseen-v2.json", "london_city-unseen-v7.json",
        "porto_centre-unseen-v2.json", "monaco-unseen-v3.json",
        "vancouver-unseen-v5.json", "helsinki_centre-unseen-v3.json",
        "munich_altstadt-unseen-v3.json",
        "london_city-unseen-v8.json", "porto_centre-unseen-v3.json",
        "london_city-unseen-v9.json", "munich_altstadt-unseen-v4.json",
        "london_city-unseen-v10.json", "helsinki_centre-unseen-v4.json",
        "london_city-unseen-v11.json", "vancouver-unseen-v6.json",
        "monaco-unseen-v4.json", "london_city-unseen-v12.json",
        "porto_centre-unseen-v4.json", "munich_altstadt-unseen-v5.json",
        "helsinki_centre-unseen-v5.json", "vancouver-unseen-v7.json",
        "london_city-unseen-v13.json", "porto_centre-unseen-v5.json",
        "london_city-unseen-v14.json", "helsinki_centre-unseen-v6.json",
        "munich_altstadt-unseen-v6.json", "monaco-unseen-v5.json",
        "porto_centre-unseen-v6.json", "helsinki_centre-unseen-v7.json",
        "vancouver-unseen-v8.json", "munich_altstadt-unseen-v7.json",
        "monaco-unseen-v6.json", "porto_centre-unseen-v7.json",
        "helsinki_centre-unseen-v8.json", "london_city-unseen-v15.json",
        "vancouver-unseen-v9.json", "munich_altstadt-unseen-v8.json",
        "porto_centre-unseen-v8.json", "helsinki_centre-unseen-v9.json",
        "london_city-unseen-v16.json", "monaco-unseen-v7.json",
        "munich_altstadt-unseen-v9.json", "porto_centre-unseen-v9.json",
        "vancouver-unseen-v10.json", "helsinki_centre-unseen-v10.json",
        "london_city-unseen-v17.json",
        "monaco-unseen-v8.json",
        "munich_altstadt-unseen-v10.json")]
    older: set[str | None] = set()
    for s in sets:
        ids = [e.target_id for e in s.episodes]
        assert len(set(ids)) == len(ids), s.name
        assert not set(ids) & older, s.name
        older |= set(ids)


def test_unseen_configs_use_the_protocol_budget() -> None:
    for name in ("london-unseen.yaml", "london-unseen-v2.yaml", "london-unseen-v3.yaml",
                 "vancouver-unseen.yaml", "monaco-unseen.yaml", "vancouver-unseen-v2.yaml",
                 "monaco-unseen-v2.yaml", "london-unseen-v4.yaml",
                 "vancouver-unseen-v3.yaml", "london-unseen-v5.yaml", "munich-unseen-v1.yaml",
                 "helsinki-unseen-v1.yaml", "porto-unseen-v1.yaml", "london-unseen-v6.yaml",
                 "vancouver-unseen-v4.yaml", "munich-unseen-v2.yaml", "helsinki-unseen-v2.yaml",
                 "london-unseen-v7.yaml", "porto-unseen-v2.yaml",
                 "monaco-unseen-v3.yaml", "vancouver-unseen-v5.yaml",
                 "helsinki-unseen-v3.yaml", "munich-unseen-v3.yaml",
                 "london-unseen-v8.yaml", "porto-unseen-v3.yaml",
                 "london-unseen-v9.yaml", "munich-unseen-v4.yaml",
                 "london-unseen-v10.yaml", "helsinki-unseen-v4.yaml",
                 "london-unseen-v11.yaml", "vancouver-unseen-v6.yaml",
                 "monaco-unseen-v4.yaml", "london-unseen-v12.yaml",
                 "porto-unseen-v4.yaml", "munich-unseen-v5.yaml",
                 "helsinki-unseen-v5.yaml", "vancouver-unseen-v7.yaml",
                 "london-unseen-v13.yaml", "porto-unseen-v5.yaml",
                 "london-unseen-v14.yaml", "helsinki-unseen-v6.yaml",
                 "munich-unseen-v6.yaml", "monaco-unseen-v5.yaml",
                 "porto-unseen-v6.yaml", "helsinki-unseen-v7.yaml",
                 "vancouver-unseen-v8.yaml", "munich-unseen-v7.yaml",
                 "monaco-unseen-v6.yaml", "porto-unseen-v7.yaml",
                 "helsinki-unseen-v8.yaml", "london-unseen-v15.yaml",
                 "vancouver-unseen-v9.yaml", "munich-unseen-v8.yaml",
                 "porto-unseen-v8.yaml", "helsinki-unseen-v9.yaml",
                 "london-unseen-v16.yaml", "monaco-unseen-v7.yaml",
                 "munich-unseen-v9.yaml", "porto-unseen-v9.yaml",
                 "vancouver-unseen-v10.yaml", "helsinki-unseen-v10.yaml",
                 "london-unseen-v17.yaml",
                 "monaco-unseen-v8.yaml",
                 "munich-unseen-v10.yaml"):
        cfg, _ = load_bench_config(BENCH / name)
        assert cfg.budgets == (200,), name
        assert cfg.mission["contract"]["action_budget"] == 200, name
        assert cfg.mission["agents"] == {"backend": "heuristic"}, name


@pytest.mark.parametrize("path", list(SETS), ids=SET_IDS)
def test_missions_state_true_and_unique_facts(path: Path, shared_data_dir: Path) -> None:
    """`worlds bench check-missions` on the set: facts hold, no look-alike satisfies them all,
    start 150-500 m away at 50 m AGL (needs ../shared's map of the set)."""
    map_name, _fewest = SETS[path]
    if not (shared_data_dir / "osm" / f"{map_name}.osm.pbf").is_file():
        pytest.skip(f"../shared/data/osm/{map_name}.osm.pbf is absent")
    results = check_episode_set(load_episode_set(path).episodes)
    bad = [(r.episode_id, r.problems) for r in results if not r.ok]
    assert not bad
