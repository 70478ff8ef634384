"""perception: concept lexicon, segmenters (OpenCV rules, SAM 3), mask projection, region
description, and the perception config with its service factories."""

from worlds_flow.perception.config import PerceptionConfig, make_observer, make_segmenter

__all__ = ["PerceptionConfig", "make_observer", "make_segmenter"]
