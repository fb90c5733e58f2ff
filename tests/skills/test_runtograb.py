"""RunToGrabBall and its HoverToBall on field2d over 200 seeded trials each: open field and near a wall."""

import math
import random

from skills.contract import FRAME_RATE
from skills.runtograb import HoverToBall, RunToGrabBall, StuckCheck

from ..rates import check_rate
from .trials import TRIALS, open_field_start, wall_start, world_with

TIME_LIMIT = 300  # frames: 10 s


def _held(start):
    """(trials held within TIME_LIMIT, miss reasons) over TRIALS seeded starts."""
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
    return held, reasons


def test_run_to_grab_ball_holds_the_ball_within_10_s_in_85_percent_of_open_field_trials():
    # 188/200 = 94 % (95 % interval 89.8-96.5 %); threshold 85 % (it was 90 %, inside the interval)
    held, reasons = _held(open_field_start)
    check_rate("RunToGrabBall, open field, held within 10 s", held, TRIALS, 0.85, f"misses {reasons}")


def test_run_to_grab_ball_near_a_wall_holds_in_75_percent():
    # 169/200 = 84.5 % (95 % interval 78.8-88.9 %); threshold 75 %
    held, reasons = _held(wall_start)
    check_rate("RunToGrabBall, ball within 0.1 m of a wall, held within 10 s", held, TRIALS, 0.75,
               f"misses {reasons}")


REACHED = 0.30  # m from the body centre, ball in front (|bearing| < 20 deg): the ball chaser's mark


def _hover(seed):
    """HoverToBall from 0.6-2.0 m, the ball in view (facing it +-0.4 rad): seconds to reach it, or None."""
    rng = random.Random(seed)
    bx, by = rng.uniform(-1.5, 1.5), rng.uniform(-0.8, 0.8)
    for _ in range(1000):
        a, r = rng.uniform(0, 2 * math.pi), rng.uniform(0.6, 2.0)
        x, y = bx + r * math.cos(a), by + r * math.sin(a)
        if abs(x) < 2.45 and abs(y) < 1.55:
            break
    facing = math.atan2(by - y, bx - x) + rng.uniform(-0.4, 0.4)
    world, _ = world_with(HoverToBall(), seed, (bx, by), (x, y, facing))
    body = world.robots[0]
    for frame in range(TIME_LIMIT):
        world.step()
        lx, ly = body.to_local(world.bx, world.by)
        if math.hypot(lx, ly) < REACHED and abs(math.atan2(ly, lx)) < math.radians(20):
            return (frame + 1) / FRAME_RATE
    return None


def test_hover_to_ball_reaches_a_ball_in_view_within_10_s_in_92_percent_of_200_trials():
    # 197/200 = 98.5 % (95 % interval 95.7-99.5 %); threshold 92 %. The misses start 0.6-0.8 m away.
    times = [_hover(seed) for seed in range(TRIALS)]
    reached = sorted(t for t in times if t is not None)
    check_rate(f"HoverToBall reaches a ball in view ({REACHED} m, in front) within 10 s", len(reached),
               TRIALS, 0.92, f"median {reached[len(reached) // 2]:.1f} s, slowest {reached[-1]:.1f} s; "
               f"missed seeds {[s for s, t in enumerate(times) if t is None]}")


def test_stuck_check_needs_high_load_and_no_progress():
    stuck = StuckCheck(frames=10)
    assert not any(stuck.update(1.0, 1.0 - 0.05 * k) for k in range(20))  # progressing
    assert any(stuck.update(1.0, 0.0) for _ in range(12)) is True  # pushing, no progress
    stuck.reset()
    assert not any(stuck.update(0.1, 0.5) for _ in range(30))  # no load: just waiting
