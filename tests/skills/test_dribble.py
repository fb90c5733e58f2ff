"""DribbleTowardTeammate: grab and turn-kick to where the world model says a teammate is."""

import math

from actionkit import Action
from sim.field2d import Field2D
from sim.radio import Radio, RadioConfig
from sim.runner import play
from skills.dribble import DribbleTowardTeammate
from skills.robot import Robot


def test_dribble_passes_toward_the_teammate_the_radio_reported():
    hits = 0
    trials = 10
    for seed in range(trials):
        world = Field2D(seed=seed, radio=Radio(RadioConfig(loss=0.1), seed=seed))
        root = DribbleTowardTeammate()
        world.add_robot(1, 0, (-1.0, 0.0, 0.0), Robot(root, 1))
        world.add_robot(2, 0, (0.5, -1.2, 1.5), Robot(Action(name="Stand"), 2))
        world.place_ball(-0.4, 0.3)
        play(world, 12.0)
        mate = world.robots[1]
        # the ball ended nearer the teammate than it started
        before = math.hypot(-0.4 - mate.x, 0.3 - mate.y)
        hits += math.hypot(world.bx - mate.x, world.by - mate.y) < before - 0.7
    print(f"DribbleTowardTeammate: ball moved toward the teammate in {hits}/{trials}")
    assert hits >= 7
