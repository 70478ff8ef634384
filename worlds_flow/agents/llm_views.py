"""The Examiner's images: set-of-mark views (footprint outlined in yellow, detected masks in cyan
with their ids), as base64 PNG content parts for a multimodal model."""

from __future__ import annotations

import base64
from collections.abc import Sequence

import cv2
import numpy as np

from worlds_flow.agents.heuristic_examiner import area_geometry, full_mask
from worlds_flow.errors import AgentError
from worlds_flow.records import Observation
from worlds_flow.sws.runtime import Detection
from worlds_flow.sws.state import StructuredWorldState


def encode_png(image: np.ndarray, max_side: int = 1024) -> str:
    """Base64 PNG of an RGB image, downscaled so its longer side is at most `max_side`."""
    h, w = image.shape[:2]
    s = min(1.0, max_side / max(h, w))
    if s < 1.0:
        image = cv2.resize(image, (max(1, round(w * s)), max(1, round(h * s))),
                           interpolation=cv2.INTER_AREA)
    ok, buf = cv2.imencode(".png", cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
    if not ok:
        raise AgentError("could not encode the view as PNG", where="examiner")
    return base64.b64encode(buf.tobytes()).decode("ascii")


def set_of_mark_views(
    image: np.ndarray, observation: Observation, sws: StructuredWorldState, object_id: str,
    detections: Sequence[tuple[str, Detection]],
) -> list[np.ndarray]:
    """The stop's view and a crop around the object, footprint outlined (yellow), detected masks
    outlined (cyan) with their ids."""
    img = np.ascontiguousarray(image[..., :3]).copy()
    obj = sws.get(object_id)
    shape = img.shape[:2]
    fp = full_mask(area_geometry(obj.cls, obj.subtype, obj.footprint), observation, shape)
    thick = max(2, shape[0] // 400)
    cnts, _ = cv2.findContours(fp.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    cv2.drawContours(img, cnts, -1, (255, 230, 0), thick)
    for node_id, det in detections:
        m = full_mask(det.footprint, observation, shape)
        c2, _ = cv2.findContours(m.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        cv2.drawContours(img, c2, -1, (0, 230, 255), thick)
        if c2:
            x, y, _w, _h = cv2.boundingRect(c2[0])
            cv2.putText(img, node_id, (x, max(12, y - 4)), cv2.FONT_HERSHEY_SIMPLEX,
                        0.4 * thick, (0, 230, 255), max(1, thick // 2))
    views = [img]
    rows, cols = np.nonzero(fp)
    if rows.size:
        pad = max(32, int(0.25 * max(np.ptp(rows), np.ptp(cols))))
        r0, r1 = max(0, rows.min() - pad), min(shape[0], rows.max() + pad)
        c0, c1 = max(0, cols.min() - pad), min(shape[1], cols.max() + pad)
        if (r1 - r0) * (c1 - c0) < 0.6 * shape[0] * shape[1]:
            views.append(img[r0:r1, c0:c1])
    return views[:2]


__all__ = ["encode_png", "set_of_mark_views"]
