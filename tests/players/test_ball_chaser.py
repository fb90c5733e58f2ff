"""The ball chaser reaches a randomly placed ball: measured over 200 seeded trials."""

import math
import random

from sim.runner import build_world, load_player

TRIALS = 200
TIME_LIMIT = 30.0  # s
REACHED = 0.30  # m from the body centre, ball in front (|bearing| < 20 deg)


def _trial(player, seed):
    world = build_world(player, 1, seed=seed)
    rng = random.Random(seed)
    half_l, half_w = world.spec.length / 2 - 0.2, world.spec.width / 2 - 0.2
    world.place_ball(rng.uniform(-half_l, half_l), rng.uniform(-half_w, half_w))
    robot = world.robots[0]
    robot.reset((rng.uniform(-2.4, 2.4), rng.uniform(-1.5, 1.5), rng.uniform(-math.pi, math.pi)))
    for frame in range(int(TIME_LIMIT * 30)):
        world.step()
        lx, ly = robot.to_local(world.bx, world.by)
        if math.hypot(lx, ly) < REACHED and abs(math.atan2(ly, lx)) < math.radians(20):
            return frame / 30
    return None


def test_chaser_reaches_a_random_ball_in_at_least_95_percent_of_200_trials():
    player = load_player("players.ball_chaser")
    times = [_trial(player, seed) for seed in range(TRIALS)]
    reached = [t for t in times if t is not None]
    rate = len(reached) / TRIALS
    print(f"ball chaser: reached {len(reached)}/{TRIALS} ({rate:.1%}) within {TIME_LIMIT:.0f} s; "
          f"mean {sum(reached) / len(reached):.1f} s, slowest {max(reached):.1f} s; "
          f"failed seeds {[s for s, t in enumerate(times) if t is None]}")
    assert rate >= 0.95
