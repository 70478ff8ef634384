"""Perception settings (the ``perception:`` section of a mission YAML) and the service factories."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from worlds_flow.flight.config import FlightSettings


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class SceneDensity(_Strict):
    """Scene generator knobs (see `sim.scenegen.site.DEFAULT_DENSITY`)."""

    parking_occupancy: float = Field(0.55, ge=0, le=1)
    street_parking: float = Field(1.0, ge=0, le=3)
    pool_prob: float = Field(0.2, ge=0, le=1)
    park_trees_per_ha: float = Field(40.0, ge=0)
    forest_trees_per_ha: float = Field(120.0, ge=0)
    grass_trees_per_ha: float = Field(8.0, ge=0)
    street_trees: float = Field(0.35, ge=0, le=1)
    park_courts: float = Field(0.15, ge=0, le=1)


class Sam3Settings(_Strict):
    model_path: str | None = Field(None, description="local Sam3Model folder (from_pretrained)")
    tile_px: int = Field(1008, gt=0)
    overlap: float = Field(0.2, ge=0, lt=1)
    nms_iou: float = Field(0.5, gt=0, le=1)
    score_threshold: float = Field(0.5, ge=0, le=1)
    device: str = "cpu"


class PerceptionConfig(_Strict):
    observer: Literal["synthetic", "geotiff", "mavlink"] = "synthetic"
    geotiff_path: str | None = None
    mavlink: FlightSettings = Field(FlightSettings(), description="observer: mavlink (the "
                                    "synthetic scene rendered at the vehicle's reported pose)")
    segmenter: Literal["opencv", "sam3"] = "opencv"
    embed_routing: bool = Field(False, description="route free-text concepts to the lexicon with "
                                "the packaged sentence-embedding model (extra `embed`)")
    sam3: Sam3Settings = Sam3Settings()
    image_format: Literal["png", "jpeg"] = "png"
    scene: SceneDensity = SceneDensity()
    scene_extent: Literal["map", "reach"] = Field(
        "map", description="where the synthetic truth layer is generated: the whole map, or only "
        "the square the drone can reach and see within contract.action_budget around the start "
        "(`sim.window`: for city-sized maps; a scene-item target needs `map`, its id is numbered "
        "in the whole-map scene)")

    @model_validator(mode="after")
    def _geotiff(self) -> PerceptionConfig:
        if self.observer == "geotiff" and not self.geotiff_path:
            raise ValueError("observer: geotiff needs geotiff_path")
        if self.segmenter == "sam3" and not self.sam3.model_path:
            raise ValueError("segmenter: sam3 needs sam3.model_path (a local Sam3Model folder)")
        return self


def load_perception_config(path: str | Path) -> PerceptionConfig:
    """A PerceptionConfig from a YAML file (configs/perception/*.yaml); errors name the key."""
    from worlds_flow.yaml_io import load_model

    return load_model(path, PerceptionConfig, section="perception",
                      example="configs/perception/default.yaml")


def make_observer(cfg: PerceptionConfig, prior: Any, scene: Any = None, contract: Any = None,
                  run: Any = None):
    """The observer the config names (synthetic needs the scene; geotiff the raster path;
    mavlink a vehicle URL, and the run folder for its telemetry log and vehicle state)."""
    from worlds_flow.planning.contract import Contract

    contract = contract or Contract().with_frame(prior.frame)
    if cfg.observer == "mavlink":
        from worlds_flow.sim.scenegen.generate import generate_scene
        from worlds_flow.tools.mavlink.observer import FlightObserver

        if scene is None:
            scene = generate_scene(prior, 0, **cfg.scene.model_dump())
        return FlightObserver(cfg.mavlink, prior, scene, contract, run=run,
                              image_format=cfg.image_format)
    if cfg.observer == "geotiff":
        from worlds_flow.sim.observers import GeoTiffObserver

        return GeoTiffObserver(cfg.geotiff_path or "", prior.frame, contract, cfg.image_format)
    from worlds_flow.sim.observers import SyntheticObserver
    from worlds_flow.sim.scenegen.generate import generate_scene

    if scene is None:
        scene = generate_scene(prior, 0, **cfg.scene.model_dump())
    return SyntheticObserver(prior, scene, contract, image_format=cfg.image_format)


def make_segmenter(cfg: PerceptionConfig):
    if cfg.segmenter == "sam3":
        from worlds_flow.perception.sam3 import Sam3Segmenter

        s = cfg.sam3
        return Sam3Segmenter.from_pretrained(s.model_path or "", tile_px=s.tile_px,
                                             overlap=s.overlap, nms_iou=s.nms_iou,
                                             score_threshold=s.score_threshold, device=s.device)
    from worlds_flow.perception.segment_cv import OpenCVSegmenter

    if cfg.embed_routing:
        from worlds_flow.perception.embed import ConceptRouter

        return OpenCVSegmenter(router=ConceptRouter())
    return OpenCVSegmenter()
