"""Blending reactive behaviours (seed 002, VII.2 and VII.6): walk to the ball around a robot in the way.

A robot starts 1.3 m behind a standing robot, the ball 1.2 m beyond it, all three nearly in
line (seeded offsets of a few centimetres). Three walkers try, on the same seeds:

- *walk*: WalkToBall alone, which walks straight into the robot in the way;
- *avoid*: AvoidObstacle (and its Sidestep) alone, which never goes for the ball;
- *blend*: both in one soccer layer (``players/reactive_walker.py``): the robot slows as the
  obstacle comes close, the two gait targets blend by activation, and it steers around.

A trial is *clean* when the robot reaches the ball (body centre within ``REACHED`` of it)
without touching the other robot (the two pymunk bodies in contact on any frame).

Run: python examples/avoid_obstacle.py [--trials N] [--seconds S] [--trace FILE] [--sim mujoco]
"""

from __future__ import annotations

import argparse
import math
import random
from typing import Any, NamedTuple, Optional

from rich.console import Console
from rich.table import Table

from players.reactive_walker import ReactiveWalker
from sim.registry import simulator as get_simulator
from sim.trace import TraceWriter
from skills.contract import ERS7
from skills.robot import Robot, RobotInfo

REACHED = 0.35  # m from the ball to the body centre: in front of it (skills.chase stops at 0.24)
SECONDS = 20.0  # s a trial may take (the head may need a few seconds to find the ball first)
MODES = {"walk": (True, False), "avoid": (False, True), "blend": (True, True)}
TOUCH_DISTANCE = 0.26  # m between body centres: ERS-7 bodies (0.30 x 0.18 m) touching, where a
# simulator has no shape query (MuJoCo); field2d asks pymunk


class Outcome(NamedTuple):
    """One trial: did it touch the other robot, reach the ball, when (s, or None), and did the
    Sidestep (VII.6's way out of a stuck blend) ever take over."""

    touched: bool
    reached: bool
    seconds: Optional[float]
    sidestepped: bool = False

    @property
    def clean(self) -> bool:
        return self.reached and not self.touched


def scene(seed: int) -> tuple[tuple[float, float, float], tuple[float, float, float], tuple[float, float]]:
    """The seeded start: walker pose, the standing robot's pose, the ball."""
    rng = random.Random(seed)
    y = rng.uniform(-0.5, 0.5)
    walker = (-1.3, y, rng.uniform(-0.3, 0.3))
    standing = (0.0, y * 0.5 + rng.uniform(-0.1, 0.1), rng.uniform(-math.pi, math.pi))
    ball = (1.2, rng.uniform(-0.15, 0.15))
    return walker, standing, ball


def _touching(me: Any, other: Any) -> bool:
    """The two robots' bodies in contact: field2d's pymunk shapes, else (MuJoCo) centres
    closer than ``TOUCH_DISTANCE``."""
    if hasattr(me, "shape"):
        return any(q.shape is other.shape for q in me.space.shape_query(me.shape))
    return math.hypot(me.x - other.x, me.y - other.y) < TOUCH_DISTANCE


def trial(seed: int, mode: str = "blend", seconds: float = SECONDS, trace: Optional[str] = None,
          sim: str = "field2d") -> Outcome:
    """Play one seeded trial of ``mode`` (walk, avoid or blend) on simulator ``sim``."""
    walk, avoid = MODES[mode]
    walker, standing, ball = scene(seed)
    world = get_simulator(sim).world(seed=seed)
    limits = world.profile(ERS7)
    info = RobotInfo(1, 0, 0, 1, world.spec.length, world.spec.width, world.spec.goal_width, None, limits)
    root = ReactiveWalker(info, walk=walk, avoid=avoid)
    world.add_robot(1, 0, walker, Robot(root, 1, limits=limits, name="walker1"), limits)
    other = world.add_robot(2, 1, standing)
    world.place_ball(*ball)
    me = world.robot(1)
    sidestep = next((b for layer in root.legs.stack.layers for b in layer.behaviours
                     if b.name == "Sidestep"), None)
    writer = TraceWriter(trace, world, {1: f"{mode} walker", 2: "standing robot"}) if trace else None
    touched = sidestepped = False
    try:
        for frame in range(1, round(seconds * 30) + 1):
            world.step()
            if writer is not None:
                writer(world)
            touched = touched or _touching(me, other)
            sidestepped = sidestepped or (sidestep is not None and sidestep.final_activation > 0.0)
            bx, by, _, _ = world.ball_state
            if math.hypot(me.x - bx, me.y - by) < REACHED:
                return Outcome(touched, True, frame / 30, sidestepped)
        return Outcome(touched, False, None, sidestepped)
    finally:
        if writer is not None:
            writer.close()


def main(argv: Optional[list[str]] = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=20)
    parser.add_argument("--seconds", type=float, default=SECONDS)
    parser.add_argument("--trace", help="also write the first blend trial's trace here (for the replay)")
    parser.add_argument("--sim", default="field2d", help="a registered simulator (field2d, mujoco)")
    args = parser.parse_args(argv)
    if args.trials < 1:
        parser.error(f"--trials {args.trials}: give at least 1")
    table = Table(title=f"walking to the ball past a standing robot on {args.sim}, "
                        f"{args.trials} seeded trials")
    for column in ("walker", "touched", "reached", "clean", "sidestepped", "mean time to the ball"):
        table.add_column(column)
    for mode in MODES:
        results = [trial(seed, mode, args.seconds, args.trace if mode == "blend" and seed == 0 else None,
                         args.sim) for seed in range(args.trials)]
        times = [r.seconds for r in results if r.seconds is not None]
        table.add_row(mode, str(sum(r.touched for r in results)), str(sum(r.reached for r in results)),
                      str(sum(r.clean for r in results)), str(sum(r.sidestepped for r in results)),
                      f"{sum(times) / len(times):.1f} s" if times else "-")
    Console().print(table)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
