"""RunToGrabBall on field2d over 200 seeded trials each: open field and near a wall."""

import random

from skills.runtograb import RunToGrabBall, StuckCheck

from .trials import TRIALS, open_field_start, wall_start, world_with

TIME_LIMIT = 300  # frames: 10 s


def _held_rate(start):
    held, reasons = 0, {}
    for seed in range(TRIALS):
        ball, pose = start(random.Random(seed))
        root = RunToGrabBall()
        world, _ = world_with(root, seed, ball, pose)
        body = world.robots[0]
        for _ in range(TIME_LIMIT):
            world.step()
            if not root.inRun:
                break
        ok = body.holding and root.outcome is not None and root.outcome.ok
        held += ok
        if not ok:
            why = root.outcome.reason if root.outcome is not None and not root.inRun else "timeout"
            reasons[why] = reasons.get(why, 0) + 1
    return held / TRIALS, reasons


def test_run_to_grab_ball_holds_the_ball_within_10_s_in_90_percent_of_open_field_trials():
    rate, reasons = _held_rate(open_field_start)
    print(f"RunToGrabBall, open field: held within 10 s in {rate:.1%} of {TRIALS}; misses {reasons}")
    assert rate >= 0.90


def test_run_to_grab_ball_near_a_wall_holds_in_75_percent():
    rate, reasons = _held_rate(wall_start)
    print(f"RunToGrabBall, ball within 0.1 m of a wall: held in {rate:.1%} of {TRIALS}; "
          f"misses {reasons}")
    assert rate >= 0.75


def test_stuck_check_needs_high_load_and_no_progress():
    stuck = StuckCheck(frames=10)
    assert not any(stuck.update(1.0, 1.0 - 0.05 * k) for k in range(20))  # progressing
    assert any(stuck.update(1.0, 0.0) for _ in range(12)) is True  # pushing, no progress
    stuck.reset()
    assert not any(stuck.update(0.1, 0.5) for _ in range(30))  # no load: just waiting
