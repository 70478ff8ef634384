"""Executor legs against hand-computed CityNav action sequences."""

from __future__ import annotations

import math
import random

import pytest

from worlds_flow.errors import ConfigError
from worlds_flow.eval.executor import (
    Action,
    ExecPose,
    execute,
    next_action,
    plan_leg,
    step,
    wrap_angle,
)
from worlds_flow.planning.contract import Motion
from worlds_flow.records import Pose, View

F, L, R, U, D, S = (
    Action.MOVE_FORWARD,
    Action.TURN_LEFT,
    Action.TURN_RIGHT,
    Action.GO_UP,
    Action.GO_DOWN,
    Action.STOP,
)
START = ExecPose(0.0, 0.0, 50.0, 0.0)


def _xy(p: ExecPose) -> tuple[float, float]:
    return (round(p.x, 6), round(p.y, 6))


def test_straight_ahead_four_forwards_then_stop() -> None:
    t = execute(START, [(20.0, 0.0, 50.0)])
    assert t.actions == [F, F, F, F, S]
    assert _xy(t.final) == (20.0, 0.0)
    assert t.path_length_m == pytest.approx(20.0)


def test_goal_to_the_left_turns_left_three_times_before_moving() -> None:
    t = execute(START, [(0.0, 10.0, 50.0)])
    assert t.actions == [L, L, L, F, F, S]
    assert _xy(t.final) == (0.0, 10.0)
    assert t.final.yaw == pytest.approx(math.pi / 2)


def test_goal_to_the_right_turns_right() -> None:
    t = execute(START, [(0.0, -10.0, 50.0)])
    assert t.actions == [R, R, R, F, F, S]


def test_goal_behind_turns_left_six_times() -> None:
    # Bearing error is exactly pi: wrapped to +pi, so the tie goes left.
    t = execute(START, [(-10.0, 0.0, 50.0)])
    assert t.actions == [L] * 6 + [F, F, S]
    assert _xy(t.final) == (-10.0, 0.0)


def test_sixty_degree_goal_two_turns_four_moves() -> None:
    gx, gy = 20 * math.cos(math.radians(60)), 20 * math.sin(math.radians(60))
    t = execute(START, [(gx, gy, 50.0)])
    assert t.actions == [L, L, F, F, F, F, S]
    assert t.legs[0].planar_error_m == pytest.approx(0.0, abs=1e-6)


def test_vertical_steps_stop_within_half_a_step() -> None:
    t = execute(START, [(0.0, 0.0, 55.0)])
    assert t.actions == [U, U, S]
    assert t.final.z == 54.0
    assert t.legs[0].altitude_error_m == pytest.approx(1.0)
    t = execute(START, [(0.0, 0.0, 43.0)])
    assert t.actions == [D, D, D, S]  # 50 -> 44, error 1 m


def test_horizontal_before_vertical_and_legs_chain() -> None:
    t = execute(START, [(10.0, 0.0, 54.0), (10.0, 10.0, 54.0)])
    assert t.actions == [F, F, U, U, L, L, L, F, F, S]
    assert [g.actions for g in t.legs] == [4, 5]
    assert all(g.completed for g in t.legs)
    assert (t.final.x, t.final.y, t.final.z) == pytest.approx((10.0, 10.0, 54.0))


def test_views_are_accepted_as_stops() -> None:
    t = execute(START, [View(view_id="p0s0", x=15.0, y=0.0, alt=50.0)])
    assert t.legs[0].label == "p0s0" and t.actions == [F, F, F, S]


def test_commitment_leg_keeps_altitude_and_follows_sensing() -> None:
    t = execute(START, [(20.0, 0.0, 54.0)], commitment_xy=(40.0, 0.0))
    assert [g.kind for g in t.legs] == ["sensing", "commitment"]
    assert t.actions == [F, F, F, F, U, U, F, F, F, F, S]
    assert t.final.z == 54.0


def test_budget_exhausted_during_sensing_scores_the_reached_pose() -> None:
    t = execute(START, [(50.0, 0.0, 50.0)], commitment_xy=(100.0, 0.0), budget=5)
    assert t.actions == [F] * 5  # no STOP: the budget ended the episode
    assert _xy(t.final) == (25.0, 0.0)
    assert t.budget_exhausted and t.exhausted_during == "sensing"
    assert len(t.legs) == 1 and not t.legs[0].completed


def test_budget_exhausted_during_commitment() -> None:
    t = execute(START, [(20.0, 0.0, 50.0)], commitment_xy=(60.0, 0.0), budget=6)
    assert _xy(t.final) == (30.0, 0.0)
    assert t.exhausted_during == "commitment"
    assert [g.completed for g in t.legs] == [True, False]


def test_budget_exhausted_exactly_at_a_leg_boundary() -> None:
    t = execute(START, [(20.0, 0.0, 50.0)], commitment_xy=(60.0, 0.0), budget=4)
    assert _xy(t.final) == (20.0, 0.0)
    assert t.exhausted_during == "commitment" and t.legs[1].actions == 0


def test_no_decisions_stays_at_start() -> None:
    t = execute(START, [])
    assert t.poses == [START] and t.actions == [S]


def test_pose_yaw_degrees_converted_to_citynav_radians() -> None:
    p = ExecPose.from_pose(Pose(x=0, y=0, z=50, yaw_deg=90.0))
    assert p.yaw == pytest.approx(math.pi / 2)
    moved = step(p, F, Motion())
    assert (moved.x, moved.y) == pytest.approx((0.0, 5.0))
    assert p.to_pose().yaw_deg == pytest.approx(90.0)


def test_wrap_angle_range() -> None:
    assert wrap_angle(math.pi) == pytest.approx(math.pi)
    assert wrap_angle(-math.pi) == pytest.approx(math.pi)
    assert wrap_angle(3 * math.pi / 2) == pytest.approx(-math.pi / 2)


def test_arrival_error_bounded_by_the_lattice() -> None:
    """Any completed leg ends within 2.5 / cos 15° m planar and 1 m vertically of its goal."""
    rng = random.Random(7)
    bound = 2.5 / math.cos(math.radians(15)) + 1e-6
    for _ in range(300):
        start = ExecPose(
            rng.uniform(-50, 50), rng.uniform(-50, 50), 50.0, rng.uniform(-math.pi, math.pi)
        )
        goal = (rng.uniform(-300, 300), rng.uniform(-300, 300), rng.uniform(20, 120))
        t = execute(start, [goal], budget=10_000)
        leg = t.legs[0]
        assert leg.completed
        assert leg.planar_error_m <= bound
        assert leg.altitude_error_m <= 1.0 + 1e-9
        assert next_action(t.final, goal, Motion()) is None


def test_negative_budget_is_a_config_error() -> None:
    with pytest.raises(ConfigError):
        execute(START, [], budget=-1)


def test_off_lattice_bearing_uses_two_runs_and_one_turn() -> None:
    # Goal 100 m at bearing 15°, exactly between the 0° and 30° headings: D = 51.76 m along each.
    # Step counts (10, 11) end at (97.63, 27.50), 1.922 m from (96.59, 25.88); (11, 10) end at
    # (98.30, 25.00), 1.925 m away; (10, 10) 3.41 m; (11, 11) 6.3 m.
    g = (100 * math.cos(math.radians(15)), 100 * math.sin(math.radians(15)), 50.0)
    t = execute(START, [g])
    assert t.actions == [F] * 10 + [L] + [F] * 11 + [S]
    assert t.legs[0].planar_error_m == pytest.approx(1.922, abs=0.001)


def test_long_legs_spend_few_turns() -> None:
    """No zig-zag: a leg's turns are the initial alignment (<= 6), one switch and a short
    correction, whatever its length."""
    rng = random.Random(11)
    for _ in range(200):
        goal = (rng.uniform(-600, 600), rng.uniform(-600, 600), 50.0)
        acts = plan_leg(START, goal, Motion())
        turns = sum(a in (L, R) for a in acts)
        assert turns <= 12, (goal, turns)
