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

How a leg turns a goal (x, y, z) into actions (`plan_leg`; deterministic, documented so results
are reproducible and budgets comparable):

1. Planar, few turns. The yaw can only take the current heading plus multiples of 30°. The two
   lattice headings that bracket the bearing to the goal span the displacement D: solve
   D = a·u1 + b·u2 (a, b >= 0 metres) and round a/5, b/5 to the integer step counts (floor or
   ceil each) whose end point lies closest to the goal (ties: fewer actions). Turn to the heading
   that needs fewer turns (TURN_LEFT for counter-clockwise, ties to the left), fly its steps, turn
   once (30°) and fly the other's. A goal on a lattice heading is one straight run.
2. Planar correction (greedy). While the planar distance d exceeds half a forward step (2.5 m):
   if the bearing differs from the yaw by more than half a turn step (15°), turn toward it;
   otherwise MOVE_FORWARD if that strictly reduces d, else stop: the leg is as close as the
   lattice gets (only for d <= 2.5 / cos 15° = 2.59 m, the paper's reported maximum arrival
   error). Re-aiming at every step instead (greedy from the start) zig-zags between the two
   bracketing headings and spends about one turn per two or three forward steps.
3. Vertical. While the altitude error exceeds half a vertical step (1 m): GO_UP / GO_DOWN.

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


def _lattice_run(pose: ExecPose, goal: tuple[float, float, float], motion: Motion) -> list[Action]:
    """Step 1 of a leg: turns and forward steps along the two bracketing lattice headings."""
    gx, gy, _ = goal
    dx, dy = gx - pose.x, gy - pose.y
    if math.hypot(dx, dy) <= motion.forward_m / 2.0 + _EPS:
        return []
    turn = math.radians(motion.turn_deg)
    err = wrap_angle(math.atan2(dy, dx) - pose.yaw)
    k1 = math.floor(err / turn + _EPS)
    best: tuple[float, int, list[Action]] | None = None
    h1, h2 = pose.yaw + k1 * turn, pose.yaw + (k1 + 1) * turn
    u1, u2 = (math.cos(h1), math.sin(h1)), (math.cos(h2), math.sin(h2))
    det = u1[0] * u2[1] - u1[1] * u2[0]
    a = (dx * u2[1] - dy * u2[0]) / det
    b = (u1[0] * dy - u1[1] * dx) / det
    f = motion.forward_m
    for n1 in {max(0, math.floor(a / f)), max(0, math.ceil(a / f))}:
        for n2 in {max(0, math.floor(b / f)), max(0, math.ceil(b / f))}:
            ex = dx - f * (n1 * u1[0] + n2 * u2[0])
            ey = dy - f * (n1 * u1[1] + n2 * u2[1])
            runs = [(k, n) for k, n in ((k1, n1), (k1 + 1, n2)) if n > 0]
            if len(runs) == 2 and abs(runs[1][0]) < abs(runs[0][0]):
                runs.reverse()  # start with the heading that needs fewer turns
            acts: list[Action] = []
            yaw_k = 0
            for k, n in runs:
                dk = k - yaw_k
                acts += [Action.TURN_LEFT if dk > 0 else Action.TURN_RIGHT] * abs(dk)
                acts += [Action.MOVE_FORWARD] * n
                yaw_k = k
            key = (round(math.hypot(ex, ey), 9), len(acts), acts)
            if best is None or key[:2] < best[:2]:
                best = key
    return best[2] if best else []


def plan_leg(
    pose: ExecPose, goal: tuple[float, float, float], motion: Motion, *, max_actions: int = 100_000
) -> list[Action]:
    """The full action sequence of one leg (see the module doc), simulated from ``pose``."""
    acts = _lattice_run(pose, goal, motion)
    p = pose
    for a in acts:
        p = step(p, a, motion)
    while len(acts) < max_actions:
        a = next_action(p, goal, motion)
        if a is None:
            break
        acts.append(a)
        p = step(p, a, motion)
    return acts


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
        completed = True
        for a in plan_leg(pose, goal, motion):
            if used >= budget:
                completed = False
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
