"""Seeded field2d trial set-ups shared by the skill tests."""

from __future__ import annotations

import math
import random

from actionkit import Action
from sim.field2d import Field2D
from sim.field2d import params as P
from skills.contract import Command
from skills.grab import GRAB_TILT, GRABBING_MOUTH_OPEN
from skills.robot import Robot

TRIALS = 200
HALF_L, HALF_W = 2.7, 1.8


def open_field_start(rng: random.Random) -> tuple[tuple[float, float], tuple[float, float, float]]:
    """A ball in the open and a robot pose 0.4-1.5 m from it, any heading."""
    bx, by = rng.uniform(-1.5, 1.5), rng.uniform(-0.8, 0.8)
    return (bx, by), _robot_near(rng, bx, by)


def wall_start(rng: random.Random) -> tuple[tuple[float, float], tuple[float, float, float]]:
    """A ball within 0.1 m of a wall (not in a goal mouth) and a robot 0.4-1.5 m from it."""
    side = rng.choice(("x+", "x-", "y+", "y-"))
    gap = rng.uniform(0.0, 0.1)
    sign = 1.0 if side[1] == "+" else -1.0
    if side[0] == "x":
        by = rng.uniform(0.5, 1.6) * rng.choice((-1.0, 1.0))
        bx = sign * (HALF_L - P.BALL_RADIUS - gap)
    else:
        bx = rng.uniform(-2.5, 2.5)
        by = sign * (HALF_W - P.BALL_RADIUS - gap)
    return (bx, by), _robot_near(rng, bx, by)


def _robot_near(rng: random.Random, bx: float, by: float) -> tuple[float, float, float]:
    for _ in range(1000):
        a, r = rng.uniform(0, 2 * math.pi), rng.uniform(0.4, 1.5)
        x, y = bx + r * math.cos(a), by + r * math.sin(a)
        if abs(x) < HALF_L - 0.25 and abs(y) < HALF_W - 0.25:
            return x, y, rng.uniform(-math.pi, math.pi)
    raise RuntimeError("no start pose found")


def world_with(root: Action, seed: int, ball: tuple[float, float],
               pose: tuple[float, float, float]) -> tuple[Field2D, Robot]:
    world = Field2D(seed=seed)
    robot = Robot(root, 1)
    world.add_robot(1, 0, pose, robot)
    world.place_ball(*ball)
    return world, robot


def holding_world(seed: int, heading: float) -> Field2D:
    """A robot at the centre facing ``heading`` with the ball already under its chin."""
    world = Field2D(seed=seed)
    body = world.add_robot(1, 0, (0.0, 0.0, heading))
    reach = P.BODY_LENGTH / 2 + P.BALL_RADIUS + 0.01
    world.place_ball(reach * math.cos(heading), reach * math.sin(heading))
    for _ in range(20):
        c = Command()
        c.head(0.0, GRAB_TILT)
        c.mouth(GRABBING_MOUTH_OPEN)
        world.step({1: c})
    assert body.holding
    return world
