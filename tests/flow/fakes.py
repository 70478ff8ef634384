"""Small test doubles for services, used only where a test needs a behaviour the real services
do not have (a Reasoner that cites an unknown id, an observer that records calls)."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np

from worlds_flow.perception.types import SegmentResult
from worlds_flow.records import (
    Candidate,
    Interpretation,
    JudgeDecision,
    Observation,
    ReasonerRecord,
    Request,
    View,
)


class BlankObserver:
    """Writes a small grey PNG per view (georeferenced like the real observer)."""

    def __init__(self, px: int = 64) -> None:
        self.px = px
        self.calls: list[str] = []

    def observe(self, view: View, *, ref: str, out_dir: Path) -> tuple[Observation, np.ndarray]:
        import cv2

        self.calls.append(ref)
        img = np.full((self.px, self.px, 3), 128, np.uint8)
        path = Path(out_dir) / f"{ref}.png"
        cv2.imwrite(str(path), img)
        obs = Observation(
            ref=ref,
            view=view,
            image_path=str(path),
            sha256=hashlib.sha256(path.read_bytes()).hexdigest(),
            width_px=self.px,
            height_px=self.px,
            x_min=view.x - view.alt,
            y_max=view.y + view.alt,
            gsd_m=2 * view.alt / self.px,
        )
        return obs, img


class NoSegmenter:
    name = "none"

    def segment(self, image, concepts, *, gsd_m=None) -> SegmentResult:
        return SegmentResult(instances=[], unsupported=[])


class NearestReasoner:
    """Proposes the objects of a class nearest to a point; asks one visual question each."""

    def __init__(self, ids: list[str], bad_id: str | None = None) -> None:
        self.ids = ids
        self.bad_id = bad_id
        self.revised = 0

    def plan(self, instruction, sws, *, reasoner_id, seed):
        ids = self.ids[seed % 2 :] + self.ids[: seed % 2]
        cands = [
            Candidate(object_id=i, score=1.0 - 0.1 * k, justification="near")
            for k, i in enumerate(ids)
        ]
        reqs = [
            Request(
                request_id=f"{reasoner_id}:q{k}",
                reasoner_id=reasoner_id,
                object_id=i,
                question="Is it red?",
                concept="red car",
            )
            for k, i in enumerate(ids)
        ]
        if self.bad_id:
            cands.append(Candidate(object_id=self.bad_id, score=0.99, justification="invented"))
            reqs.append(
                Request(
                    request_id=f"{reasoner_id}:qbad",
                    reasoner_id=reasoner_id,
                    object_id=self.bad_id,
                    question="Is it there?",
                )
            )
        return ReasonerRecord(
            reasoner_id=reasoner_id,
            seed=seed,
            interpretation=Interpretation(target="x", concepts=("red car",)),
            candidates=tuple(cands),
            requests=tuple(reqs),
        )

    def update(self, record, verdicts, sws):
        return record


class GradeAllExaminer:
    def grade(
        self, *, instruction, object_id, requests, sws, observation, image, detections, memory
    ):
        return []


class FirstJudge:
    def decide(
        self, *, instruction, records, verdicts, sws, pass_index, extensions_left, tighter=False
    ):
        lead = records[0].leading
        return JudgeDecision(
            pass_index=pass_index, action="commit", target_id=lead.object_id if lead else None
        )
