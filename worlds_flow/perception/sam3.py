"""SAM 3 adapter (extra ``sam3``): transformers' `Sam3Model` with our own pre- and post-processing.

transformers' `Sam3Processor` imports torchvision, which the CPU torch here lacks, so this module
does what the paper's "Implementation" paragraph says directly: the image is cut into 1008 px tiles
with 20 % overlap (`tile_grid`); each tile is resized to the model's input size and normalised
(mean 0.5, std 0.5); the vision features of a tile are computed once and reused for every
concept, the text features of a concept once for every tile; a query's score is
sigmoid(pred_logits) x sigmoid(presence_logits); kept masks are upsampled to the tile, placed in
image coordinates, and duplicates across tiles are removed by mask-IoU NMS at 0.5
(`mask_nms`). Instances carry the lexicon's class when the concept parses (SAM 3 is open-vocabulary,
so a concept outside the lexicon is still segmented, as class "object" with the text as subtype).

Weights are not shipped: `Sam3Segmenter.from_pretrained(folder)` loads a local checkpoint. The tests
run the whole path on a tiny randomly initialised model, which exercises tiling, scoring, NMS and
projection but, of course, says nothing about segmentation quality.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from worlds_flow.errors import ConfigError
from worlds_flow.perception.lexicon import parse_concept
from worlds_flow.perception.types import Instance, SegmentResult, check_inputs

Tokenize = Callable[[str], tuple[Any, Any]]  # text -> (input_ids, attention_mask) tensors (1, L)


def tile_grid(height: int, width: int, tile_px: int = 1008, overlap: float = 0.2) -> list[
        tuple[int, int, int, int]]:
    """Tiles (row0, col0, row1, col1) covering the image, neighbours overlapping >= ``overlap``.

    Along each axis n = ceil((size - tile) / (tile * (1 - overlap))) + 1 tiles are spread evenly,
    the last one flush with the edge; an image smaller than a tile is one (clipped) tile."""

    def starts(size: int) -> list[int]:
        if size <= tile_px:
            return [0]
        stride = tile_px * (1.0 - overlap)
        n = math.ceil((size - tile_px) / stride) + 1
        return [round(v) for v in np.linspace(0, size - tile_px, n)]

    return [(r, c, min(r + tile_px, height), min(c + tile_px, width))
            for r in starts(height) for c in starts(width)]


def _mask_iou(a: Instance, b: Instance) -> float:
    ac0, ar0, ac1, ar1 = a.bbox
    bc0, br0, bc1, br1 = b.bbox
    c0, r0, c1, r1 = max(ac0, bc0), max(ar0, br0), min(ac1, bc1), min(ar1, br1)
    if c1 <= c0 or r1 <= r0:
        return 0.0
    ma = a.crop[r0 - ar0:r1 - ar0, c0 - ac0:c1 - ac0]
    mb = b.crop[r0 - br0:r1 - br0, c0 - bc0:c1 - bc0]
    inter = int((ma & mb).sum())
    union = a.area_px + b.area_px - inter
    return inter / union if union else 0.0


def mask_nms(instances: Sequence[Instance], iou: float = 0.5) -> list[Instance]:
    """Greedy non-maximum suppression by mask IoU, highest score first (per concept)."""
    keep: list[Instance] = []
    for inst in sorted(instances, key=lambda i: -i.score):
        if all(k.concept != inst.concept or _mask_iou(k, inst) <= iou for k in keep):
            keep.append(inst)
    return keep


class Sam3Segmenter:
    """Open-vocabulary segmentation with a transformers `Sam3Model` (see the module doc)."""

    name = "sam3"

    def __init__(self, model: Any, tokenize: Tokenize, *, tile_px: int = 1008,
                 overlap: float = 0.2, nms_iou: float = 0.5, score_threshold: float = 0.5,
                 mask_threshold: float = 0.0, device: str = "cpu") -> None:
        import torch

        self.torch = torch
        self.model = model.to(device).eval()
        self.tokenize = tokenize
        self.tile_px = tile_px
        self.overlap = overlap
        self.nms_iou = nms_iou
        self.score_threshold = score_threshold
        self.mask_threshold = mask_threshold
        self.device = device
        self.input_px = int(model.config.vision_config.backbone_config.image_size)

    @classmethod
    def from_pretrained(cls, path: str, **kw: Any) -> Sam3Segmenter:
        """A local Sam3Model folder (config + weights + tokenizer files)."""
        try:
            from transformers import AutoTokenizer, Sam3Model
        except ImportError as e:
            raise ConfigError("the SAM 3 segmenter needs torch and transformers",
                              where="perception.segmenter", fix="pip install 'worlds-flow[sam3]'"
                              ) from e
        try:
            model = Sam3Model.from_pretrained(path)
            tok = AutoTokenizer.from_pretrained(path)
        except (OSError, ValueError) as e:
            raise ConfigError(f"cannot load a Sam3Model from {path!r} ({e})",
                              where="perception.sam3.model_path",
                              fix="point it at a local folder with config.json, weights and "
                                  "tokenizer files") from e

        def tokenize(text: str) -> tuple[Any, Any]:
            enc = tok([text], padding="max_length", max_length=32, truncation=True,
                      return_tensors="pt")
            return enc["input_ids"], enc["attention_mask"]

        return cls(model, tokenize, **kw)

    # --- pipeline ----------------------------------------------------------------------------
    def _pixels(self, tile: np.ndarray) -> Any:
        import cv2

        torch = self.torch
        rgb = np.zeros((self.tile_px, self.tile_px, 3), dtype=np.uint8)
        rgb[:tile.shape[0], :tile.shape[1]] = tile  # edge tiles are padded, not stretched
        x = cv2.resize(rgb, (self.input_px, self.input_px), interpolation=cv2.INTER_AREA)
        t = torch.from_numpy(x).float().div_(255.0).sub_(0.5).div_(0.5)
        return t.permute(2, 0, 1).unsqueeze(0).to(self.device)

    def segment(self, image: np.ndarray, concepts: Sequence[str], *,
                gsd_m: float | None = None) -> SegmentResult:
        check_inputs(image, concepts)
        torch = self.torch
        h, w = image.shape[:2]
        texts = [str(c) for c in concepts if str(c).strip()]
        found: list[Instance] = []
        with torch.no_grad():
            prompts = {}  # text features once per concept, reused on every tile
            for c in texts:
                ids, mask = (t.to(self.device) for t in self.tokenize(c))
                prompts[c] = (self.model.get_text_features(input_ids=ids, attention_mask=mask),
                              mask)
            for r0, c0, r1, c1 in tile_grid(h, w, self.tile_px, self.overlap):
                vision = self.model.get_vision_features(pixel_values=self._pixels(
                    image[r0:r1, c0:c1]))
                for c in texts:
                    text, mask = prompts[c]
                    out = self.model(vision_embeds=vision, text_embeds=text, attention_mask=mask)
                    found += self._instances(c, out, (r0, c0, r1, c1), (h, w))
        return SegmentResult(mask_nms(found, self.nms_iou), [])

    def _instances(self, concept: str, out: Any, tile: tuple[int, int, int, int],
                   shape: tuple[int, int]) -> list[Instance]:
        torch = self.torch
        r0, c0, r1, c1 = tile
        logits = out.pred_logits[0].sigmoid()
        presence = out.presence_logits[0].sigmoid() if out.presence_logits is not None else 1.0
        scores = (logits * presence).float().cpu().numpy().reshape(-1)
        keep = np.flatnonzero(scores >= self.score_threshold)
        if len(keep) == 0:
            return []
        masks = out.pred_masks[0, torch.as_tensor(keep)].unsqueeze(1).float()
        up = torch.nn.functional.interpolate(masks, size=(self.tile_px, self.tile_px),
                                             mode="bilinear", align_corners=False)
        bins = (up[:, 0] > self.mask_threshold).cpu().numpy()[:, :r1 - r0, :c1 - c0]
        spec = parse_concept(concept)
        cls_name = spec.cls if spec else "object"
        subtype = (spec.subtype if spec else concept)
        attrs = {"colour": spec.colour} if spec and spec.colour else {}
        out_list = []
        for k, m in zip(keep, bins, strict=True):
            if not m.any():
                continue
            rows = np.flatnonzero(m.any(axis=1))
            cols = np.flatnonzero(m.any(axis=0))
            rr0, rr1, cc0, cc1 = rows[0], rows[-1] + 1, cols[0], cols[-1] + 1
            out_list.append(Instance(
                concept, cls_name, subtype, {**attrs, "segmenter": "sam3"},
                np.ascontiguousarray(m[rr0:rr1, cc0:cc1]), float(scores[k]),
                (int(c0 + cc0), int(r0 + rr0), int(c0 + cc1), int(r0 + rr1)), shape))
        return out_list
