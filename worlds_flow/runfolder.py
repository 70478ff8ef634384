"""The run folder: everything a person needs to look at one run without the checkpoint database.

``runs/<run_id>/``: ``config.yaml`` (the exact config, overrides applied), ``run.json`` (status,
hashes, times), ``trace.jsonl`` (every decision with the ids of its inputs, one line per node call),
``result.json``, ``images/`` (observation images: the state keeps only their paths and hashes) and
``map.png`` (the prior around the search area, candidates per Reasoner, requested objects, the tour
and its stops, runtime detections, the committed target, the start pose).
"""

from __future__ import annotations

import hashlib
import io
import json
import re
import threading
import time
from collections import Counter
from pathlib import Path
from typing import Any

from worlds_flow.errors import ConfigError, StorageError
from worlds_flow.fileio import atomic_write_bytes, atomic_write_text, dumps_json
from worlds_flow.paths import runs_dir

USAGE_DIR = "usage"  # one JSON per process that drove the run: its model usage
_RUN_ID = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,127}")


def check_run_id(run_id: str) -> str:
    if not isinstance(run_id, str) or not _RUN_ID.fullmatch(run_id):
        raise ConfigError(
            f"run id {run_id!r} is not a valid name",
            where="--run-id",
            fix="use letters, digits, '.', '_' or '-' (at most 128 characters)",
        )
    return run_id


class RunFolder:
    """One run's folder; the trace writer is thread-safe (Reasoners run in parallel)."""

    def __init__(self, run_id: str, base: Path | None = None) -> None:
        self.run_id = check_run_id(run_id)
        self.root = (base or runs_dir()) / run_id
        self._lock = threading.Lock()
        self._usage_written: dict[str, str] = {}  # session -> last usage snapshot written

    # --- paths -----------------------------------------------------------------------------
    @property
    def config_path(self) -> Path:
        return self.root / "config.yaml"

    @property
    def manifest_path(self) -> Path:
        return self.root / "run.json"

    @property
    def trace_path(self) -> Path:
        return self.root / "trace.jsonl"

    @property
    def result_path(self) -> Path:
        return self.root / "result.json"

    @property
    def images_dir(self) -> Path:
        d = self.root / "images"
        d.mkdir(parents=True, exist_ok=True)
        return d

    @property
    def map_path(self) -> Path:
        return self.root / "map.png"

    def exists(self) -> bool:
        return self.manifest_path.is_file()

    # --- writing ---------------------------------------------------------------------------
    def create(self, config_yaml: str, manifest: dict[str, Any]) -> None:
        """Write config.yaml and run.json (with the config file's sha256, so a later edit of the
        copy is detected by `worlds resume`)."""
        self.root.mkdir(parents=True, exist_ok=True)
        atomic_write_text(self.config_path, config_yaml)
        self.write_manifest({
            "run_id": self.run_id,
            "created": time.time(),
            "config_sha256": self.config_sha256(),
            **manifest,
        })

    def config_sha256(self) -> str | None:
        if not self.config_path.is_file():
            return None
        return hashlib.sha256(self.config_path.read_bytes()).hexdigest()

    def write_manifest(self, manifest: dict[str, Any]) -> None:
        atomic_write_text(self.manifest_path, dumps_json(manifest, indent=2))

    def update_manifest(self, **changes: Any) -> dict[str, Any]:
        m = self.manifest()
        m.update(changes)
        self.write_manifest(m)
        return m

    def manifest(self) -> dict[str, Any]:
        if not self.manifest_path.is_file():
            return {"run_id": self.run_id}
        return self._read_json(self.manifest_path)

    def _read_json(self, path: Path) -> dict[str, Any]:
        try:
            doc = json.loads(path.read_text(encoding="utf-8"))
        except (json.JSONDecodeError, UnicodeDecodeError) as e:
            raise StorageError(
                f"{path.name} is not valid JSON ({e})",
                where=str(path),
                fix=f"restore it from a backup, or remove the run: rm -r {self.root}",
            ) from None
        except OSError as e:
            raise StorageError(f"cannot read {path.name}: {e.strerror}", where=str(path),
                               fix="check the file's permissions") from None
        if not isinstance(doc, dict):
            raise StorageError(f"{path.name} holds a {type(doc).__name__}, not an object",
                               where=str(path), fix=f"remove the run: rm -r {self.root}")
        return doc

    def trace(self, node: str, **entry: Any) -> None:
        """Append one decision record: node, wall time, and the ids of its inputs/outputs."""
        line = dumps_json({"t": round(time.time(), 4), "node": node, **entry})
        with self._lock:
            self.root.mkdir(parents=True, exist_ok=True)
            with self.trace_path.open("a", encoding="utf-8") as f:
                f.write(line + "\n")
                f.flush()

    def save_usage(self, session: str, usage: dict[str, Any]) -> None:
        """One process's model usage on this run so far, rewritten at every step: a resumed
        run's usage adds up every process that worked on it, killed ones included."""
        text = dumps_json(usage)
        if self._usage_written.get(session) == text:
            return  # unchanged since this process's last step (no model call in between)
        (self.root / USAGE_DIR).mkdir(parents=True, exist_ok=True)
        # No fsync (~1.5 ms, ~20 per demo episode): a killed process leaves the old snapshot or
        # the new one, and the step it counts is in a checkpoint no more durable than this.
        atomic_write_text(self.root / USAGE_DIR / f"{session}.json", text, sync=False)
        self._usage_written[session] = text

    def usage_sessions(self) -> list[dict[str, Any]]:
        out = []
        for f in sorted((self.root / USAGE_DIR).glob("*.json")):
            try:
                doc = json.loads(f.read_text(encoding="utf-8"))
            except (OSError, ValueError):
                continue  # a snapshot cut by a crash: that process's last step re-ran anyway
            if isinstance(doc, dict):
                out.append(doc)
        return out

    def write_result(self, result: dict[str, Any]) -> None:
        atomic_write_text(self.result_path, dumps_json(result, indent=2))

    # --- reading ---------------------------------------------------------------------------
    def read_trace(self) -> list[dict[str, Any]]:
        if not self.trace_path.is_file():
            return []
        out = []
        for ln in self.trace_path.read_text(encoding="utf-8").splitlines():
            if ln.strip():
                try:
                    out.append(json.loads(ln))
                except json.JSONDecodeError:  # a line cut by a kill -9: ignore it
                    continue
        return out

    def node_counts(self) -> Counter[str]:
        """How many times each node ran (a resume must not add to a completed stage's count)."""
        return Counter(e["node"] for e in self.read_trace())

    def result(self) -> dict[str, Any] | None:
        if not self.result_path.is_file():
            return None
        return self._read_json(self.result_path)


def _created(r: RunFolder) -> float:
    try:
        c = r.manifest().get("created", 0)
        return float(c) if isinstance(c, int | float) else 0.0
    except StorageError:  # listed (as broken) by its folder's time
        return r.root.stat().st_mtime


def list_run_folders(base: Path | None = None) -> list[RunFolder]:
    """Run folders oldest first; one with a corrupt run.json is still listed (callers show it as
    broken) and a folder whose name is no valid run id is skipped."""
    root = base or runs_dir()
    if not root.is_dir():
        return []
    out = [
        RunFolder(p.name, root)
        for p in sorted(root.iterdir())
        if p.is_dir() and (p / "run.json").is_file() and _RUN_ID.fullmatch(p.name)
    ]
    return sorted(out, key=_created)


# --------------------------------------------------------------------------------------------
# The PNG map of a run
# --------------------------------------------------------------------------------------------
_REASONER_COLOURS = (
    "tab:blue",
    "tab:orange",
    "tab:green",
    "tab:purple",
    "tab:brown",
    "tab:pink",
    "tab:olive",
    "tab:cyan",
)


def render_run_map(
    out: Path,
    prior: Any,
    values: dict[str, Any],
    *,
    title: str = "",
    scoring_target_xy: tuple[float, float] | None = None,
) -> Path:
    """Draw the run on the prior (local ENU metres). ``values`` is the final graph state."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import shapely
    from matplotlib.patches import Rectangle

    start = values.get("start")
    records = values.get("records") or {}
    stops = values.get("stops") or []
    runtime = values.get("runtime")
    result = values.get("result")

    pts: list[tuple[float, float]] = []
    if start is not None:
        pts.append((start.x, start.y))
    for s in stops:
        pts += [
            (s.view.x - s.view.alt, s.view.y - s.view.alt),
            (s.view.x + s.view.alt, s.view.y + s.view.alt),
        ]
    cand_ids: dict[str, list[str]] = {}
    requested: set[str] = set()
    for rid, rec in records.items():
        cand_ids[rid] = [c.object_id for c in rec.candidates[:5]]
        requested.update(r.object_id for r in rec.requests)

    def obj(oid: str):
        o = prior.get(oid)
        if o is None and runtime is not None:
            n = runtime.get(oid)
            return n.as_world_object() if n is not None else None
        return o

    for oid in {*requested, *(i for ids in cand_ids.values() for i in ids)}:
        o = obj(oid)
        if o is not None:
            pts.append(o.centroid)
    if result is not None and result.target_xy is not None:
        pts.append(result.target_xy)
    if scoring_target_xy is not None:
        pts.append(scoring_target_xy)
    if not pts:
        pts = [(0.0, 0.0)]
    xs, ys = zip(*pts, strict=True)
    pad = 60.0
    x0, x1, y0, y1 = min(xs) - pad, max(xs) + pad, min(ys) - pad, max(ys) + pad

    fig, ax = plt.subplots(figsize=(9, 9), dpi=110)
    area = shapely.box(x0, y0, x1, y1)
    for o in prior.query_geometry(area):
        g = o.footprint
        colour = {
            "building": "#c9c2b8",
            "road": "#ffffff",
            "parking": "#d8d8e8",
            "water": "#a8c8f0",
            "park": "#c8e6c0",
            "grass": "#d4ecc8",
        }.get(o.cls, "#eeeeee")
        if g.geom_type in ("Polygon", "MultiPolygon"):
            for poly in getattr(g, "geoms", [g]):
                ax.fill(*poly.exterior.xy, fc=colour, ec="#999999", lw=0.3, zorder=1)
        elif g.geom_type in ("LineString", "MultiLineString"):
            for ln in getattr(g, "geoms", [g]):
                ax.plot(*ln.xy, color="#bbbbbb", lw=1.0, zorder=1)
    for oid in sorted(requested):
        o = obj(oid)
        if o is not None and o.footprint.geom_type in ("Polygon", "MultiPolygon"):
            for poly in getattr(o.footprint, "geoms", [o.footprint]):
                ax.plot(*poly.exterior.xy, color="black", lw=1.6, zorder=3)
    for k, (rid, ids) in enumerate(sorted(cand_ids.items())):
        c = _REASONER_COLOURS[k % len(_REASONER_COLOURS)]
        cs = [obj(i).centroid for i in ids if obj(i) is not None]
        if cs:
            ax.scatter(
                *zip(*cs, strict=True),
                s=[120 - 18 * j for j in range(len(cs))],
                color=c,
                alpha=0.7,
                label=f"{rid} candidates",
                zorder=4,
                marker="o",
            )
    if stops:
        path = ([(start.x, start.y)] if start is not None else []) + [
            (s.view.x, s.view.y) for s in stops
        ]
        ax.plot(*zip(*path, strict=True), color="tab:red", lw=1.2, ls="--", zorder=5, label="tour")
        for s in stops:
            ax.add_patch(
                Rectangle(
                    (s.view.x - s.view.alt, s.view.y - s.view.alt),
                    2 * s.view.alt,
                    2 * s.view.alt,
                    fill=False,
                    ec="tab:red",
                    lw=0.8,
                    zorder=5,
                )
            )
            ax.annotate(f"{s.index}", (s.view.x, s.view.y), color="tab:red", fontsize=8, zorder=6)
    if runtime is not None and runtime.nodes:
        for n in runtime.nodes:
            g = n.footprint
            if g.geom_type == "Polygon":
                ax.fill(*g.exterior.xy, fc="gold", ec="darkgoldenrod", lw=0.6, zorder=6)
        ax.plot([], [], color="gold", lw=4, label="runtime detections")
    if start is not None:
        ax.scatter([start.x], [start.y], marker="^", s=140, color="black", zorder=8, label="start")
    if result is not None and result.target_xy is not None:
        ax.scatter(
            [result.target_xy[0]],
            [result.target_xy[1]],
            marker="*",
            s=320,
            color="crimson",
            ec="black",
            zorder=9,
            label=f"committed ({result.via})",
        )
    if scoring_target_xy is not None:
        ax.scatter(
            [scoring_target_xy[0]],
            [scoring_target_xy[1]],
            marker="x",
            s=120,
            color="black",
            zorder=9,
            label="true target (scoring)",
        )
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    ax.set_title(title, fontsize=9)
    ax.legend(loc="upper right", fontsize=7)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    atomic_write_bytes(out, buf.getvalue())
    return out
