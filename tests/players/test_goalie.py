"""The goalie on field2d: it saves shots an empty goal lets in, without chattering."""

import math
import random

from sim.runner import build_world, load_player

TRIALS = 30


def _shot(player, seed, goalie):
    world = build_world(player, 1, seed=seed)
    robot = world.robots[0]
    if not goalie:
        world.controllers.clear()
        robot.reset((0.0, 1.7, 0.0))
    for _ in range(30):
        world.step()
    rng = random.Random(seed)
    x0, y0, aim = -1.2, rng.uniform(-1.0, 1.0), rng.uniform(-0.35, 0.35)
    dx, dy = -2.7 - x0, aim - y0
    speed = rng.uniform(1.5, 2.2) / math.hypot(dx, dy)
    world.place_ball(x0, y0, speed * dx, speed * dy)
    switches, previous = 0, None
    for _ in range(150):
        world.step()
        if world.referee.score[1]:
            return False, switches
        if goalie:
            current = world.controllers[1].brain.root.subState
            switches += previous is not None and current is not previous
            previous = current
    return True, switches


def test_goalie_saves_more_than_an_empty_goal_and_switches_rarely():
    player = load_player("players.goalie")
    with_goalie = [_shot(player, s, True) for s in range(TRIALS)]
    empty = [_shot(player, s, False) for s in range(TRIALS)]
    saves = sum(ok for ok, _ in with_goalie)
    empty_saves = sum(ok for ok, _ in empty)
    most = max(n for _, n in with_goalie)
    print(f"goalie: {saves}/{TRIALS} shots saved, empty goal {empty_saves}/{TRIALS}; "
          f"at most {most} Defend/Clear switches in a 5 s shot")
    assert saves >= empty_saves + TRIALS // 4 and most <= 6
