"""`worlds scene make`, `worlds observe`, `worlds segment` and `worlds bench perception`.

    worlds scene make london_city --seed 3 scene.geojson
    worlds observe scene.geojson --at 120,-40,60 view.png   # also writes view.png.json
    worlds segment view.png --concept "red SUV" --concept pool  # prints; writes an overlay

A scene file records the map it was made on (path, bbox option, content hash), so `observe` finds
the map again (``--map`` overrides). Bad input (unreadable image, a view outside the map, an empty
concept list, a scene file that is not one) is a WorldsError: what / where / fix, exit 2.
"""

from __future__ import annotations

import dataclasses
import math
import sys
from pathlib import Path
from typing import Annotated

import typer

from worlds_flow.cli.app import app, bench_app
from worlds_flow.errors import ConfigError, SensingError
from worlds_flow.fileio import dumps_json

scene_app = typer.Typer(help="Scene truth layers (synthetic vehicles, roofs, pools, trees).",
                        no_args_is_help=True)
app.add_typer(scene_app, name="scene")


def _parse_density(items: list[str]) -> dict[str, float]:
    out: dict[str, float] = {}
    for it in items:
        k, sep, v = it.partition("=")
        try:
            if not sep:
                raise ValueError
            out[k.strip()] = float(v)
        except ValueError:
            raise ConfigError(f"bad density setting {it!r}", where="--density",
                              fix="write KEY=NUMBER, e.g. --density parking_occupancy=0.8",
                              ) from None
    return out


@scene_app.command("make")
def scene_make(
    map_spec: Annotated[str, typer.Argument(help="map file, 'demo' or a ../shared map stem")],
    out: Annotated[Path, typer.Argument(help="output GeoJSON (WGS84, opens in QGIS)")],
    seed: Annotated[int, typer.Option("--seed", help="scene seed")] = 0,
    bbox: Annotated[str | None, typer.Option("--bbox", help="area W,S,E,N")] = None,
    density: Annotated[list[str] | None, typer.Option(
        "--density", help="generator knob KEY=VALUE (repeatable)")] = None,
) -> None:
    """Generate the seeded truth layer of a map and save it as GeoJSON."""
    from worlds_flow.config import MAX_SEED
    from worlds_flow.fileio import check_output_path
    from worlds_flow.sim.scenegen.generate import generate_scene
    from worlds_flow.sws import load_prior, parse_bbox

    if not 0 <= seed <= MAX_SEED:
        raise ConfigError(f"seed {seed} is out of range", where="--seed",
                          fix=f"use an integer in [0, {MAX_SEED}]")
    check_output_path(out, where="OUT")
    box = parse_bbox(bbox, where="--bbox")
    prior = load_prior(map_spec, box)
    scene = generate_scene(prior, seed, **_parse_density(density or []))
    if box is not None:
        scene = dataclasses.replace(scene, map_bbox=tuple(box))
    scene.save_geojson(out, prior.frame)
    counts = ", ".join(f"{v} {k}s" for k, v in scene.counts().items())
    typer.echo(f"scene seed {seed} on {prior.source} ({prior.content_hash[:12]}): {counts}")
    typer.echo(f"wrote {out}  (map data (c) OpenStreetMap contributors, ODbL)")


def _parse_at(at: str) -> tuple[float, float, float]:
    try:
        x, y, alt = (float(v) for v in at.split(","))
    except ValueError:
        raise ConfigError(f"bad view {at!r}", where="--at",
                          fix="write x,y,alt in local metres, e.g. --at 120,-40,60") from None
    if not all(math.isfinite(v) for v in (x, y, alt)):
        raise ConfigError(f"view {at!r} has a non-finite number", where="--at",
                          fix="write finite x,y,alt in local metres, e.g. --at 120,-40,60")
    if alt <= 0:
        raise ConfigError(f"view altitude {alt:g} m is not above ground", where="--at",
                          fix="alt is the height above ground in metres (> 0), e.g. 60")
    return x, y, alt


def _scene_and_prior(scene_path: Path, map_spec: str | None):
    from worlds_flow.sim.scene import Scene
    from worlds_flow.sws import load_prior

    head = Scene.header(scene_path)
    prior = load_prior(map_spec or head["map_source"], head.get("map_bbox"))
    if prior.content_hash != head.get("map_hash"):
        print(f"warning: {scene_path} was made on map {str(head.get('map_hash'))[:12]}, this map "
              f"is {prior.content_hash[:12]} (another file, bbox or loader version)",
              file=sys.stderr)
    return Scene.load_geojson(scene_path, prior.frame), prior


@app.command("observe")
def observe_cmd(
    scene_path: Annotated[Path, typer.Argument(help="scene GeoJSON from `worlds scene make`")],
    out: Annotated[Path, typer.Argument(help="output image (.png or .jpg)")],
    at: Annotated[str, typer.Option("--at", help="view x,y,alt (local metres)")],
    map_spec: Annotated[str | None, typer.Option("--map", help="map (default: the scene's)")]
    = None,
    geotiff: Annotated[Path | None, typer.Option(
        "--geotiff", help="crop this orthophoto instead of rendering")] = None,
) -> None:
    """Render (or crop) one north-up view; writes OUT and OUT.json (the observation record)."""
    import tempfile

    from worlds_flow.fileio import check_output_path
    from worlds_flow.planning.contract import Contract
    from worlds_flow.records import View
    from worlds_flow.sim.observers import GeoTiffObserver, SyntheticObserver

    x, y, alt = _parse_at(at)
    check_output_path(out, where="OUT")
    fmt = "jpeg" if out.suffix.lower() in (".jpg", ".jpeg") else "png"
    scene, prior = _scene_and_prior(scene_path, map_spec)
    contract = Contract().with_frame(prior.frame)
    observer = (GeoTiffObserver(geotiff, prior.frame, contract, fmt) if geotiff else
                SyntheticObserver(prior, scene, contract, image_format=fmt))
    view = View(view_id="cli", x=x, y=y, alt=alt)
    with tempfile.TemporaryDirectory() as tmp:
        obs, _ = observer.observe(view, ref=out.stem, out_dir=Path(tmp))
        out.parent.mkdir(parents=True, exist_ok=True)
        Path(obs.image_path).replace(out)
    obs = obs.model_copy(update={"image_path": str(out)})
    meta = out.with_suffix(out.suffix + ".json")
    meta.write_text(obs.model_dump_json(indent=2))
    typer.echo(f"wrote {out} ({obs.width_px} px, {obs.gsd_m:.4f} m/px, x_min {obs.x_min:.1f}, "
               f"y_max {obs.y_max:.1f}) and {meta}")


@app.command("segment")
def segment_cmd(
    image: Annotated[Path, typer.Argument(help="image file (PNG/JPEG)")],
    concept: Annotated[list[str] | None, typer.Option(
        "--concept", "-c", help="segmentation concept (repeatable), e.g. 'red SUV'")] = None,
    gsd: Annotated[float | None, typer.Option(
        "--gsd", help="metres per pixel (default: from IMAGE.json, else 0.1)")] = None,
    overlay: Annotated[Path | None, typer.Option(
        "--overlay", help="overlay PNG (default: IMAGE.overlay.png)")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print JSON")] = False,
) -> None:
    """Segment an image with the OpenCV rules; print instances (map positions when IMAGE.json,
    the observation record `worlds observe` writes, is present) and write an overlay."""
    import cv2
    import numpy as np

    from worlds_flow.fileio import atomic_write_bytes, check_output_path
    from worlds_flow.perception.project import project
    from worlds_flow.perception.segment_cv import OpenCVSegmenter
    from worlds_flow.records import Observation
    from worlds_flow.sim.observers import load_image

    if not concept:
        raise SensingError("empty concept list", where="--concept",
                           fix='pass at least one, e.g. --concept "red SUV"')
    if gsd is not None and (not math.isfinite(gsd) or gsd <= 0):
        raise ConfigError(f"ground sampling distance {gsd} is not a positive number",
                          where="--gsd", fix="metres per pixel > 0, e.g. --gsd 0.1")
    out = overlay or image.with_name(image.stem + ".overlay.png")
    if out.suffix.lower() != ".png":
        raise ConfigError(f"overlay {out} is not a .png file", where="--overlay",
                          fix="name a .png file")
    check_output_path(out, where="--overlay")
    rgb = load_image(image)
    meta = image.with_suffix(image.suffix + ".json")
    obs = Observation.model_validate_json(meta.read_text()) if meta.is_file() else None
    if gsd is None and obs is not None:
        gsd = obs.gsd_m
    res = OpenCVSegmenter().segment(rgb, concept, gsd_m=gsd)
    dets = project(res.instances, obs) if obs is not None else []
    rows = []
    for k, inst in enumerate(res.instances):
        row = inst.summary()
        if dets:
            c = dets[k].footprint.centroid
            row["map_xy"] = [round(c.x, 2), round(c.y, 2)]
        rows.append(row)
    vis = rgb.copy()
    for inst in res.instances:
        c0, r0, c1, r1 = inst.bbox
        sub = vis[r0:r1, c0:c1]
        sub[inst.crop] = (0.5 * sub[inst.crop] + np.array([255, 0, 255]) * 0.5).astype(np.uint8)
        cv2.rectangle(vis, (c0, r0), (c1 - 1, r1 - 1), (255, 0, 255), 2)
    ok, buf = cv2.imencode(".png", np.ascontiguousarray(vis[..., ::-1]))
    if not ok:
        raise SensingError("the overlay could not be encoded", where=str(out),
                           fix="check the image (its size and channels)")
    atomic_write_bytes(out, buf.tobytes())  # only after this is the overlay reported written
    if as_json:
        typer.echo(dumps_json({"instances": rows, "unsupported": res.unsupported}, indent=2))
        return
    for r in rows:
        where = f" at {tuple(r['map_xy'])}" if "map_xy" in r else ""
        attrs = ", ".join(f"{k}={v}" for k, v in r["attributes"].items() if k != "concept_kind")
        typer.echo(f"{r['concept']!r}: {r['cls']}/{r['subtype']} score {r['score']:.2f} "
                   f"bbox {r['bbox']}{where} ({attrs})")
    typer.echo(f"{len(rows)} instances; unsupported: {res.unsupported or 'none'}; overlay {out}")


@bench_app.command("perception")
def bench_perception(
    map_spec: Annotated[str, typer.Option("--map", help="map (default london_city, else demo)")]
    = "london_city",
    seeds: Annotated[int, typer.Option("--seeds", help="scenes (seeds 0..N-1)")] = 2,
    views: Annotated[int, typer.Option(
        "--views", help="vehicle-centred view pairs per scene (plus courts, pools, buses)")] = 6,
    alt: Annotated[float, typer.Option("--alt", help="view altitude (m)")] = 60.0,
    as_json: Annotated[bool, typer.Option("--json", help="print JSON")] = False,
) -> None:
    """Per-concept precision/recall (IoU >= 0.5) against the truth layer, localisation error,
    merge correctness across overlapping views, render and segment time per view (p50)."""
    from worlds_flow.bench.perception import format_table, run_perception_bench

    report = run_perception_bench(map_spec, seeds=seeds, views=views, alt=alt, say=typer.echo)
    typer.echo(dumps_json(report, indent=2) if as_json else format_table(report))
