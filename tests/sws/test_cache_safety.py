"""The prior cache is data only (issue 12 item 7) and bounded (item 10): a planted pickle never
runs, a corrupt or tampered entry is a miss with a warning, and least recently used entries go
first once the cache is over its size bound."""

from __future__ import annotations

import os
import pickle
import time
from pathlib import Path

import ormsgpack
import pytest

from worlds_flow import paths
from worlds_flow.errors import ConfigError
from worlds_flow.sws import cache as cache_mod
from worlds_flow.sws import load_prior
from worlds_flow.sws.cache import MAGIC, CacheWarning, cache_path, prune
from worlds_flow.sws.model import WorldObject, prior_objects
from worlds_flow.sws.osm import content_hash


class _Planted:
    """Unpickling this would create the marker file."""

    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self):  # type: ignore[no-untyped-def]
        return (Path.touch, (self.marker,))


def test_planted_pickle_never_runs(small_world_path: Path, tmp_path: Path) -> None:
    marker = tmp_path / "pwned"
    payload = pickle.dumps({"format": 1, "x": _Planted(marker)})
    assert not marker.exists()
    key = content_hash(small_world_path, None)
    # the old predictable path (format 1) and the new one both hold the planted pickle
    legacy = paths.cache_dir() / f"prior-{key[:32]}.pkl"
    legacy.write_bytes(payload)
    cache_path(key).write_bytes(payload)
    with pytest.warns(CacheWarning, match="not usable"):
        prior = load_prior(small_world_path)
    assert prior.stats["cache"] == "miss" and not marker.exists()
    # the rebuilt entry replaced the planted one, and the legacy pickle was removed unread
    assert cache_path(key).read_bytes().startswith(MAGIC) and not legacy.exists()
    assert load_prior(small_world_path).stats["cache"] == "hit" and not marker.exists()


def _doc(path: Path) -> dict:
    return ormsgpack.unpackb(path.read_bytes()[len(MAGIC) :])


def _write(path: Path, doc: dict) -> None:
    path.write_bytes(MAGIC + ormsgpack.packb(doc))


@pytest.mark.parametrize(
    "tamper",
    [
        "truncate",
        "ext_type",
        "object_dtype",
        "bad_index",
        "tag_not_str",
        "wrong_hash",
        "short_ids",
        "bad_offsets",
        "bad_wkb",
    ],
)
def test_tampered_entry_is_a_miss_with_a_warning(small_world_path: Path, tamper: str) -> None:
    first = load_prior(small_world_path)
    p = cache_path(first.content_hash)
    doc = _doc(p)
    if tamper == "truncate":
        p.write_bytes(p.read_bytes()[: p.stat().st_size // 2])
    elif tamper == "ext_type":  # a MessagePack extension type is refused by the decoder
        p.write_bytes(MAGIC + ormsgpack.packb(ormsgpack.Ext(1, b"\x80\x04K\x01.")))
    else:
        if tamper == "object_dtype":
            doc["arrays"]["centroids"]["dtype"] = "|O"
        elif tamper == "bad_index":
            a = doc["arrays"]["names.post_idx"]
            a["data"] = (10**6).to_bytes(8, "little") * (len(a["data"]) // 8)
        elif tamper == "tag_not_str":
            doc["tags"][0]["name"] = 7
        elif tamper == "wrong_hash":
            doc["content_hash"] = "0" * 64
        elif tamper == "short_ids":
            doc["ids"] = doc["ids"][:-1]
        elif tamper == "bad_offsets":  # a polygon's rings run past its coordinates
            o = doc["footprints"]["polygon"]["offsets"][0]
            o["data"] = o["data"][:-8] + (10**6).to_bytes(8, "little")
        elif tamper == "bad_wkb":  # every footprint kept as (broken) WKB
            fp = doc["footprints"]
            fp["wkb"] = [b"\x01\x02"] * len(doc["ids"])
            fp["type"]["data"] = (-1).to_bytes(4, "little", signed=True) * len(doc["ids"])
        _write(p, doc)
    with pytest.warns(CacheWarning):
        again = load_prior(small_world_path)
    assert again.stats["cache"] == "miss" and len(again) == len(first)
    assert load_prior(small_world_path).stats["cache"] == "hit"  # rewritten


def test_cache_is_bounded_lru(small_world_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    first = load_prior(small_world_path)
    w, s, e, n = first.bbox_wgs84 or (0, 0, 0, 0)
    second = load_prior(small_world_path, (w, s, e, n - 0.0002))
    sizes = [cache_path(q.content_hash).stat().st_size for q in (first, second)]
    now = time.time()
    os.utime(cache_path(first.content_hash), (now - 100, now - 100))
    os.utime(cache_path(second.content_hash), (now - 50, now - 50))
    assert load_prior(small_world_path).stats["cache"] == "hit"  # first is now the most recent
    # room for two entries, not three: writing a third evicts the least recently used (second)
    monkeypatch.setenv("WORLDS_CACHE_MAX_MB", str((sum(sizes) + max(sizes) // 2) / 1e6))
    third = load_prior(small_world_path, (w, s, e, n - 0.0004))
    present = [cache_path(q.content_hash).exists() for q in (first, second, third)]
    assert present == [True, False, True]
    total = sum(p.stat().st_size for p in paths.cache_dir().glob("prior-*.wfp"))
    assert total <= sum(sizes) + max(sizes) // 2
    rep = prune(0)
    assert not list(paths.cache_dir().glob("prior-*.wfp")) and rep.kept == 0
    monkeypatch.setenv("WORLDS_CACHE_MAX_MB", "lots")
    with pytest.raises(ConfigError, match="WORLDS_CACHE_MAX_MB"):
        cache_mod.max_bytes()


def test_prior_objects_equal_dataclass_objects(small_prior) -> None:  # type: ignore[no-untyped-def]
    objs = small_prior.objects
    fast = prior_objects(
        [o.id for o in objs],
        [o.cls for o in objs],
        [o.subtype for o in objs],
        [o.footprint for o in objs],
        [dict(o.names) for o in objs],
        [dict(o.tags) for o in objs],
        [o.also for o in objs],
        [o.centroid for o in objs],
    )
    for a, b in zip(objs, fast, strict=True):
        ref = WorldObject(
            id=a.id,
            cls=a.cls,
            subtype=a.subtype,
            footprint=a.footprint,
            names=a.names,
            tags=a.tags,
            also=a.also,
            centroid_xy=a.centroid,
        )
        for f in ref.__slots__:
            assert getattr(ref, f) == getattr(b, f), f


def test_cache_cli(small_world_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from worlds_flow.cli import main

    prior = load_prior(small_world_path)
    assert main(["cache", "info"]) == 0
    out = capsys.readouterr().out
    assert "1 entries" in out and cache_path(prior.content_hash).name in out
    assert main(["cache", "prune", "--max-mb", "-1"]) == 2
    assert "--max-mb" in capsys.readouterr().err
    assert main(["cache", "prune", "--max-mb", "0"]) == 0
    assert "removed 1 entries" in capsys.readouterr().out
    assert not cache_path(prior.content_hash).exists()


def test_unusable_cache_folder_is_a_warning_not_an_error(
    small_world_path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    blocker = tmp_path / "not-a-dir"
    blocker.write_text("a file where the cache folder should be")
    monkeypatch.setenv("WORLDS_CACHE", str(blocker / "cache"))
    with pytest.warns(CacheWarning, match="unavailable"):
        prior = load_prior(small_world_path)
    assert prior.stats["cache"] == "unavailable" and len(prior) > 0
