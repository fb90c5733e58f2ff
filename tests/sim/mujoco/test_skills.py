"""The skills and players, unchanged, on MuJoCo's legged robot: rates over seeded trials.

The trials are short (a chase of at most 30 s, a grab of 12 s, a kick of 8 s) so the three
rates cost well under a minute together. Each test prints its rate with its Wilson 95 %
interval and threshold (``pytest -s``); each threshold sits below the interval's lower bound.
Measured on MuJoCo 4.1.0 (and 3.5.0, which gave the same grab and kick trials seed for seed
and a chase rate within noise of 4.1's: 548/600 against 539/600 over seeds 0-599).
"""

import math
import random

from sim.mujoco import DEFAULT_WALK, MujocoWorld
from sim.mujoco import params as P
from sim.runner import build_world, load_player
from skills.contract import ERS7
from skills.grab import GRAB_TILT, GRABBING_MOUTH_OPEN
from skills.kick import TurnKick
from skills.robot import Robot
from skills.runtograb import RunToGrabBall

from ...rates import check_rate
from ...skills.trials import open_field_start
from ..helpers import cmd

CHASE_TRIALS = 50  # the chase is the slow one: about 0.15 s a trial
GRAB_TRIALS = KICK_TRIALS = 100


def _chase(player, seed, sim="mujoco"):
    world = build_world(player, 1, seed=seed, sim=sim)
    rng = random.Random(seed)
    half_l, half_w = world.spec.length / 2 - 0.2, world.spec.width / 2 - 0.2
    world.place_ball(rng.uniform(-half_l, half_l), rng.uniform(-half_w, half_w))
    world.place_robot(1, (rng.uniform(-2.4, 2.4), rng.uniform(-1.5, 1.5), rng.uniform(-math.pi, math.pi)))
    robot = world.robots[0]
    for frame in range(30 * 30):
        world.step()
        lx, ly = robot.to_local(world.bx, world.by)
        if math.hypot(lx, ly) < 0.30 and abs(math.atan2(ly, lx)) < math.radians(20):
            return frame / 30
    return None


def test_ball_chaser_reaches_the_ball_in_at_least_74_percent_of_50_trials():
    # MuJoCo 4.1, sensing through sim.world (issue 14): 45/50 = 90 % (95 % interval 78.6-95.7 %),
    # seeds 0-599: 539/600 = 89.8 % (87.2-92.0 %); threshold 74 %. Before it: 44/50 and 539/600
    # too. The misses: a far ball found late, or the closed jaw, jutting out like a
    # snout, nudges the ball on just past the 0.30 m mark while the camera cannot see it there.
    player = load_player("players.ball_chaser")
    times = [_chase(player, seed) for seed in range(CHASE_TRIALS)]
    reached = [t for t in times if t is not None]
    detail = (f"within 30 s, mean {sum(reached) / max(1, len(reached)):.1f} s; failed seeds "
              f"{[s for s, t in enumerate(times) if t is None]}")
    check_rate("ball chaser on MuJoCo reaches the ball", len(reached), CHASE_TRIALS, 0.74, detail)


def _grab(seed, walk=DEFAULT_WALK):
    ball, pose = open_field_start(random.Random(seed))
    root = RunToGrabBall()
    world = MujocoWorld(seed=seed, walk=walk)
    limits = world.profile(ERS7)
    body = world.add_robot(1, 0, pose, Robot(root, 1, limits=limits), limits)
    world.place_ball(*ball)
    for _ in range(12 * 30):
        world.step()
        if not root.inRun:
            break
    ok = body.holding and root.outcome is not None and root.outcome.ok
    return ok, (root.outcome.reason if root.outcome is not None and not root.inRun else "timeout")


def test_run_to_grab_ball_holds_the_ball_in_at_least_65_percent_of_100_trials():
    # MuJoCo 4.1, sensing through sim.world (issue 14: noise drawn in field2d's order): 78/100 =
    # 78 % (95 % interval 68.9-85.0 %); threshold 65 % (seeds 0-199: 163/200 = 81.5 %, 75.5-86.3 %).
    # Before it: 82/100 (73.3-88.3 %), 169/200 = 84.5 % (78.8-88.9 %): the same within the intervals.
    # The 200- and 600-seed figures: python -m tests.sim.mujoco.more_trials.
    results = [_grab(seed) for seed in range(GRAB_TRIALS)]
    misses: dict[str, int] = {}
    for ok, why in results:
        if not ok:
            misses[why] = misses.get(why, 0) + 1
    check_rate("RunToGrabBall on MuJoCo holds the ball within 12 s", sum(ok for ok, _ in results),
               GRAB_TRIALS, 0.65, f"misses {misses}")


def holding_world(seed, heading, walk=DEFAULT_WALK):
    """A robot at the centre facing ``heading``, the ball taken under its chin by the grab posture.

    The ball is put where the robot's own grab leaves it (``HELD_BALL_X``), as field2d's
    skill tests put it in the hold slot.
    """
    world = MujocoWorld(seed=seed, walk=walk)
    body = world.add_robot(1, 0, (0.0, 0.0, heading), limits=world.profile(ERS7))
    world.place_ball(P.HELD_BALL_X * math.cos(heading), P.HELD_BALL_X * math.sin(heading))
    for _ in range(20):
        world.step({1: cmd(head=(0.0, GRAB_TILT), mouth=GRABBING_MOUTH_OPEN)})
    return world, body


def _turn_kick(seed, walk=DEFAULT_WALK):
    rng = random.Random(seed)
    world, body = holding_world(seed, rng.uniform(-math.pi, math.pi), walk)
    held = body.chin or GRABBING_MOUTH_OPEN - body.mouth > 0.15
    a, d = rng.uniform(-math.pi, math.pi), rng.uniform(1.5, 2.5)
    target = (d * math.cos(a), d * math.sin(a))
    root = TurnKick(target)
    world.controllers[1] = Robot(root, 1, limits=body.limits)
    start = None
    for _ in range(8 * 30):
        world.step()
        if start is None and root.fired_at:
            start = (world.bx, world.by)
        if start is not None and math.hypot(world.bx - start[0], world.by - start[1]) > 0.4:
            break
    if start is None:
        return held, None
    moved = math.hypot(world.bx - start[0], world.by - start[1])
    path = math.atan2(world.by - start[1], world.bx - start[0])
    want = math.atan2(target[1] - start[1], target[0] - start[0])
    error = abs(math.degrees((path - want + math.pi) % (2 * math.pi) - math.pi))
    return held, (moved, error)


def test_turn_kick_moves_a_held_ball_toward_the_target_in_at_least_85_percent_of_100_trials():
    # MuJoCo 4.1 and 3.5 alike: 95/100 = 95 % (95 % interval 88.8-97.8 %); threshold 85 %
    # (seeds 0-199: 190/200 = 95 %, 91.0-97.3 %).
    results = [_turn_kick(seed) for seed in range(KICK_TRIALS)]
    assert all(held for held, _ in results), "the grab posture should hold a ball put at the chest"
    good = [k for _, k in results if k is not None and k[0] >= 0.3 and k[1] <= 45.0]
    kicked = [k for _, k in results if k is not None]
    errors = sorted(e for _, e in kicked)
    detail = (f"ball sent >= 0.3 m within 45 deg of the target; {len(kicked)} kicked, median heading "
              f"error {errors[len(errors) // 2] if errors else float('nan'):.0f} deg")
    check_rate("TurnKick on MuJoCo sends a held ball toward its target", len(good), KICK_TRIALS, 0.85,
               detail)
