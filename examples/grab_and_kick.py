"""A pipeline of skills on field2d: RunToGrabBall >> TurnKick toward a point, with a trace.

One robot starts away from the ball, runs to it, grabs it under the chin, turns holding
it until its kick points at the target, and fires on a good walk step (the seed's table,
4.3.1.8). It prints the active path whenever it changes and where the ball went, and
writes a trace (and a replay page) of the run.

Run: python examples/grab_and_kick.py [--seed N] [--trace grab_and_kick.jsonl]
"""

from __future__ import annotations

import argparse
import math

from actionkit import Action, Decision
from sim.field2d import Field2D
from sim.replay import write_replay
from sim.runner import play
from skills.kick import TurnKick
from skills.robot import Robot
from skills.runtograb import RunToGrabBall

TARGET = (1.8, -1.0)  # m, a point on the field to pass to


class Once(Action):
    """Run ``job`` once; when it ends, stand and watch (a Brain would restart its root)."""

    def __init__(self, job: Action) -> None:
        super().__init__("Once")
        self.subState = job
        self.finished = False

    def decideNextAction(self) -> Decision:
        if not self.finished and self.runSubState() is not None:
            self.finished = True
        if self.finished:
            self.frame.command.walk(0.0, 0.0, 0.0)
            self.frame.command.head(0.0, -0.3)
        return None


def _miss(points: list[tuple[float, float]]) -> float:
    """Closest the ball came to TARGET."""
    return min(math.hypot(x - TARGET[0], y - TARGET[1]) for x, y in points)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="RunToGrabBall >> TurnKick on field2d")
    parser.add_argument("--seed", type=int, default=3)
    parser.add_argument("--trace", default="grab_and_kick.jsonl")
    parser.add_argument("--replay", default="grab_and_kick.html")
    args = parser.parse_args(argv)

    world = Field2D(seed=args.seed)
    root = RunToGrabBall() >> TurnKick(TARGET)
    root.name = "GrabAndKick"
    robot = Robot(Once(root), 1, name="kicker")
    body = world.add_robot(1, 0, (-1.5, 0.6, 0.0), robot)
    world.place_ball(0.0, 0.0)
    shown = []

    def report(w: Field2D) -> None:
        path = robot.brain.active_path().split("[")[0:]
        label = "".join(part.split("]")[-1] for part in path)
        if not shown or shown[-1] != label:
            shown.append(label)
            held = "holding" if body.holding else ""
            print(f"frame {w.frame:4d}  {robot.brain.active_path():60s} {held}")

    world.observers.append(report)
    shots: list[tuple[float, float]] = []
    world.observers.append(lambda w: shots.append((w.bx, w.by)) if not body.holding else None)
    result = play(world, 12.0, trace=args.trace, players={1: "kicker"})
    bx, by = world.bx, world.by
    aim = math.degrees(math.atan2(TARGET[1] - 0.0, TARGET[0] - 0.0))
    print(f"\nball ended at ({bx:.2f}, {by:.2f}); target {TARGET}; pipeline outcome: {root.outcome}")
    print(f"ball passed {_miss(shots):.2f} m from the target" if shots else "no kick")
    print(f"{result.seconds:.0f} s simulated in {result.wall_time:.2f} s; trace: {args.trace}")
    size = write_replay(args.trace, args.replay)
    print(f"replay page: {args.replay} ({size / 1e3:.0f} kB); target bearing from the centre {aim:.0f} deg")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
