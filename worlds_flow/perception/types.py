"""What a segmenter returns, and the interface every segmenter backend implements."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np


@dataclass(frozen=True, eq=False)
class Instance:
    """One segmented object in an image.

    ``bbox`` is (col0, row0, col1, row1) in pixels, exclusive at the high end; ``crop`` the bool
    mask inside the bbox and ``image_shape`` the image's (H, W), so ``mask`` (the bool HxW array
    over the whole image) is materialised only when asked for: a stop can have hundreds of
    instances. ``concept`` is the prompt that produced it, ``cls``/``subtype`` the SWS class and
    subtype it stands for. Masks are kept in memory only, never serialised."""

    concept: str
    cls: str
    subtype: str | None
    attributes: dict[str, str]
    crop: np.ndarray
    score: float
    bbox: tuple[int, int, int, int]
    image_shape: tuple[int, int]

    @property
    def mask(self) -> np.ndarray:
        m = np.zeros(self.image_shape, dtype=bool)
        c0, r0, c1, r1 = self.bbox
        m[r0:r1, c0:c1] = self.crop
        return m

    @classmethod
    def from_mask(cls, concept: str, cls_name: str, subtype: str | None,
                  attributes: dict[str, str], mask: np.ndarray, score: float) -> Instance:
        """Build from a full-image bool mask (cropped to its bounding box)."""
        rows = np.flatnonzero(mask.any(axis=1))
        cols = np.flatnonzero(mask.any(axis=0))
        if len(rows) == 0:
            bbox = (0, 0, 0, 0)
        else:
            bbox = (int(cols[0]), int(rows[0]), int(cols[-1]) + 1, int(rows[-1]) + 1)
        c0, r0, c1, r1 = bbox
        return cls(concept, cls_name, subtype, dict(attributes),
                   np.ascontiguousarray(mask[r0:r1, c0:c1]).astype(bool), float(score), bbox,
                   (int(mask.shape[0]), int(mask.shape[1])))

    @property
    def area_px(self) -> int:
        return int(self.crop.sum())

    def summary(self) -> dict[str, object]:
        """Serialisable view (no mask)."""
        return {
            "concept": self.concept,
            "cls": self.cls,
            "subtype": self.subtype,
            "attributes": dict(self.attributes),
            "score": round(float(self.score), 4),
            "bbox": list(self.bbox),
            "area_px": self.area_px,
        }


@dataclass(frozen=True)
class SegmentResult:
    """Instances found, and the concepts this backend cannot segment (reported, never dropped)."""

    instances: list[Instance] = field(default_factory=list)
    unsupported: list[str] = field(default_factory=list)

    def by_concept(self, concept: str) -> list[Instance]:
        return [i for i in self.instances if i.concept == concept]


@runtime_checkable
class Segmenter(Protocol):
    """``segment(image, concepts)``: RGB uint8 HxWx3 image and text concepts -> instances.

    ``gsd_m`` (metres per pixel) may be passed when known; backends that reason about object size
    (the OpenCV rules) use it, open-vocabulary models ignore it."""

    name: str

    def segment(
        self, image: np.ndarray, concepts: Sequence[str], *, gsd_m: float | None = None
    ) -> SegmentResult: ...


def check_inputs(image: object, concepts: Sequence[str]) -> np.ndarray:
    """Validate a segmenter's inputs; raise SensingError with a fix otherwise."""
    from worlds_flow.errors import SensingError

    if not isinstance(image, np.ndarray) or image.ndim != 3 or image.shape[2] != 3:
        shape = getattr(image, "shape", type(image).__name__)
        raise SensingError(
            f"expected an RGB image array HxWx3, got {shape}",
            where="segment(image)",
            fix="pass the RGB array the observer returned (or cv2.imread(...)[..., ::-1])",
        )
    if image.dtype != np.uint8:
        raise SensingError(
            f"expected a uint8 image, got {image.dtype}",
            where="segment(image)",
            fix="convert with np.clip(img, 0, 255).astype(np.uint8)",
        )
    if isinstance(concepts, str) or not concepts or not any(str(c).strip() for c in concepts):
        raise SensingError(
            "empty concept list" if not isinstance(concepts, str) else "concepts must be a list",
            where="segment(concepts)",
            fix='pass at least one concept, e.g. ["red suv"]',
        )
    return image
