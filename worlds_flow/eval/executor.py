"""The discrete executor (paper §IV-A, "Trajectory scoring"): replays recorded decisions with
CityNav's action space under an action budget, and never feeds back to the policy.

Action space (CityNav's public code; ``planning.contract.Motion`` holds the numbers):

    STOP          ends the episode (charged as one action, like CityNav's evaluation loop)
    MOVE_FORWARD  +5 m along the current yaw
    TURN_LEFT     yaw + 30°   (no translation: the turn is applied before the next move)
    TURN_RIGHT    yaw - 30°
    GO_UP         +2 m
    GO_DOWN       -2 m

Yaw is CityNav's convention: radians counter-clockwise from +x (east). ``records.Pose`` stores
degrees in the same convention; `ExecPose.from_pose` / `to_pose` convert explicitly.

How a leg turns a goal (x, y, z) into actions (deterministic, greedy, documented so results are
reproducible):

1. Horizontal. While the planar distance d to the goal exceeds half a forward step (2.5 m):
   if the bearing to the goal differs from the yaw by more than half a turn step (15°), turn
   toward it (TURN_LEFT when the goal lies counter-clockwise, ties to the left); otherwise
   MOVE_FORWARD if that strictly reduces d, else the leg is as close as a 30°/5 m lattice gets
   (this happens only for d <= 2.5 / cos 15° = 2.59 m, the paper's reported maximum arrival
   error).
2. Vertical. While the altitude error exceeds half a vertical step (1 m): GO_UP / GO_DOWN.

An episode's trajectory is: every recorded sensing stop in its original order (goal = the
view's centre and height), then a commitment leg to the committed target's planar position at
the altitude reached, when the target was committed before motion ended. Each leg starts where
the previous one ended. When the budget runs out mid-leg, the pose reached is the final pose.
The STOP that ends the episode is charged when budget remains.
"""

from __future__ import annotations

import math
import statistics
from collections.abc import Sequence
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Literal

from pydantic import BaseModel, ConfigDict

from worlds_flow.errors import ConfigError
from worlds_flow.planning.contract import Motion
from worlds_flow.records import Pose, View

DEFAULT_BUDGET = 200
SHORT_BUDGET = 100
_EPS = 1e-9


class Action(StrEnum):
    STOP = "STOP"
    MOVE_FORWARD = "MOVE_FORWARD"
    TURN_LEFT = "TURN_LEFT"
    TURN_RIGHT = "TURN_RIGHT"
    GO_UP = "GO_UP"
    GO_DOWN = "GO_DOWN"


@dataclass(frozen=True, slots=True)
class ExecPose:
    """Executor pose: local ENU metres, z above ground, yaw in radians CCW from +x (CityNav)."""

    x: float
    y: float
    z: float
    yaw: float = 0.0

    @classmethod
    def from_pose(cls, pose: Pose) -> ExecPose:
        return cls(pose.x, pose.y, pose.z, math.radians(pose.yaw_deg))

    def to_pose(self) -> Pose:
        return Pose(x=self.x, y=self.y, z=self.z, yaw_deg=math.degrees(self.yaw))

    def planar_to(self, x: float, y: float) -> float:
        return math.hypot(x - self.x, y - self.y)


def wrap_angle(a: float) -> float:
    """An angle in radians, wrapped to (-pi, pi]."""
    w = math.fmod(a + math.pi, 2.0 * math.pi)
    if w <= 0.0:
        w += 2.0 * math.pi
    return w - math.pi


def step(pose: ExecPose, action: Action, motion: Motion) -> ExecPose:
    """Apply one CityNav action."""
    turn = math.radians(motion.turn_deg)
    if action is Action.MOVE_FORWARD:
        return ExecPose(
            pose.x + motion.forward_m * math.cos(pose.yaw),
            pose.y + motion.forward_m * math.sin(pose.yaw),
            pose.z,
            pose.yaw,
        )
    if action is Action.TURN_LEFT:
        return ExecPose(pose.x, pose.y, pose.z, wrap_angle(pose.yaw + turn))
    if action is Action.TURN_RIGHT:
        return ExecPose(pose.x, pose.y, pose.z, wrap_angle(pose.yaw - turn))
    if action is Action.GO_UP:
        return ExecPose(pose.x, pose.y, pose.z + motion.vertical_m, pose.yaw)
    if action is Action.GO_DOWN:
        return ExecPose(pose.x, pose.y, pose.z - motion.vertical_m, pose.yaw)
    return pose


def next_action(pose: ExecPose, goal: tuple[float, float, float], motion: Motion) -> Action | None:
    """The leg policy's next action toward ``goal`` (x, y, z); None when the leg has arrived."""
    gx, gy, gz = goal
    d = pose.planar_to(gx, gy)
    if d > motion.forward_m / 2.0 + _EPS:
        err = wrap_angle(math.atan2(gy - pose.y, gx - pose.x) - pose.yaw)
        if abs(err) > math.radians(motion.turn_deg) / 2.0 + _EPS:
            return Action.TURN_LEFT if err > 0 else Action.TURN_RIGHT
        ahead = step(pose, Action.MOVE_FORWARD, motion)
        if ahead.planar_to(gx, gy) < d - _EPS:
            return Action.MOVE_FORWARD
    dz = gz - pose.z
    if abs(dz) > motion.vertical_m / 2.0 + _EPS:
        return Action.GO_UP if dz > 0 else Action.GO_DOWN
    return None


class LegReport(BaseModel):
    """One leg's outcome: where it was asked to go and where it got (arrival error)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    kind: Literal["sensing", "commitment"]
    label: str
    goal: tuple[float, float, float]
    start_step: int
    actions: int
    completed: bool  # False when the budget ran out during the leg (or before it began)
    planar_error_m: float
    altitude_error_m: float


@dataclass
class Trajectory:
    """Every pose the executor visited (start first), the actions taken and the legs' reports."""

    start: ExecPose
    budget: int
    poses: list[ExecPose] = field(default_factory=list)
    actions: list[Action] = field(default_factory=list)
    legs: list[LegReport] = field(default_factory=list)
    budget_exhausted: bool = False
    exhausted_during: Literal["sensing", "commitment", None] = None

    @property
    def final(self) -> ExecPose:
        return self.poses[-1]

    @property
    def path_length_m(self) -> float:
        """Planar travelled distance (what SPL uses)."""
        return sum(
            math.hypot(b.x - a.x, b.y - a.y)
            for a, b in zip(self.poses, self.poses[1:], strict=False)
        )

    def arrival_errors(self, kind: str = "sensing") -> dict[str, float | int]:
        """Median / max planar and max altitude error of the completed legs of ``kind``."""
        done = [g for g in self.legs if g.kind == kind and g.completed]
        if not done:
            return {"n": 0}
        pe = [g.planar_error_m for g in done]
        return {
            "n": len(done),
            "median_m": statistics.median(pe),
            "max_m": max(pe),
            "max_altitude_m": max(g.altitude_error_m for g in done),
        }


def execute(
    start: ExecPose | Pose,
    stops: Sequence[View | tuple[float, float, float]],
    commitment_xy: tuple[float, float] | None = None,
    *,
    budget: int = DEFAULT_BUDGET,
    motion: Motion | None = None,
) -> Trajectory:
    """Replay sensing stops in order, then the commitment leg, under ``budget`` actions."""
    if budget < 0:
        raise ConfigError(
            f"action budget must be >= 0, got {budget}",
            where="executor.budget",
            fix="use 200 (CityNav's default) or 100 (the short replay)",
        )
    motion = motion or Motion()
    pose = start if isinstance(start, ExecPose) else ExecPose.from_pose(start)
    traj = Trajectory(start=pose, budget=budget, poses=[pose])
    legs: list[tuple[Literal["sensing", "commitment"], str, tuple[float, float, float]]] = []
    for i, s in enumerate(stops):
        if isinstance(s, View):
            legs.append(("sensing", s.view_id, (s.x, s.y, s.alt)))
        else:
            legs.append(("sensing", f"stop{i}", (float(s[0]), float(s[1]), float(s[2]))))
    if commitment_xy is not None:
        legs.append(
            (
                "commitment",
                "commitment",
                (float(commitment_xy[0]), float(commitment_xy[1]), math.nan),
            )
        )

    used = 0
    for kind, label, goal in legs:
        if kind == "commitment":
            goal = (goal[0], goal[1], pose.z)  # planar leg: keep the altitude reached
        start_step = used
        completed = False
        while True:
            a = next_action(pose, goal, motion)
            if a is None:
                completed = True
                break
            if used >= budget:
                traj.budget_exhausted = True
                traj.exhausted_during = traj.exhausted_during or kind
                break
            pose = step(pose, a, motion)
            used += 1
            traj.actions.append(a)
            traj.poses.append(pose)
        traj.legs.append(
            LegReport(
                kind=kind,
                label=label,
                goal=goal,
                start_step=start_step,
                actions=used - start_step,
                completed=completed,
                planar_error_m=pose.planar_to(goal[0], goal[1]),
                altitude_error_m=abs(goal[2] - pose.z),
            )
        )
        if traj.budget_exhausted:
            break
    if not traj.budget_exhausted and used < budget:
        traj.actions.append(Action.STOP)
    return traj
