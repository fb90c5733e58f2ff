"""The seed's goalie (rUNSWift 2004, 3.3.5): parent-side hysteresis on a noisy ball distance.

The goalie attacks the ball once it is nearer than 0.30 m and goes back to its goal once
the ball is farther than 0.70 m. A scripted ball comes in, hovers around 0.50 m (where a
single threshold chatters), comes close, and leaves; the distance carries sensor noise.
Each switch is printed with the active path; at the end the same signal is replayed
through a single 0.50 m threshold to show the chattering hysteresis prevents.

Run: python examples/goalie.py [--seed N] [--noise METRES]
"""

from __future__ import annotations

import argparse
import math
import random

from rich.console import Console

from actionkit import Action, Band, Brain, rich_tree

ATTACK_UNDER = 0.30  # m, seed 3.3.5: "only attack the ball when the distance < 30 cm"
DEFEND_OVER = 0.70  # m, seed 3.3.5: "only when the ball distance > 70 cm"
NAIVE_THRESHOLD = 0.50  # m, the single threshold of the seed's first attempt
NOISE = 0.02  # m, seed 3.3.5: at 50 cm "the distance fluctuates from 49cm-51cm"


def scripted_distance(frame: int) -> float:
    """Ball distance without noise: in from 1.2 m, hover near 0.5 m, come close, leave."""
    if frame < 60:
        return 1.2 - 0.7 * frame / 60
    if frame < 150:
        return 0.5 + 0.015 * math.sin(frame / 5)
    if frame < 200:
        return 0.5 - 0.35 * (frame - 150) / 50
    if frame < 230:
        return 0.15
    return min(1.2, 0.15 + 0.02 * (frame - 230))


class TrackBall(Action):
    """Point the head at the ball."""

    def decideNextAction(self) -> None:
        self.frame.command["head"] = "track ball"


class DefendGoal(Action):
    """Stay on the goal line and watch the ball."""

    def __init__(self) -> None:
        super().__init__()
        self.subState = TrackBall()

    def decideNextAction(self) -> None:
        self.frame.command["walk"] = (0.0, 0.0, 0.0)
        self.runSubState()


class AttackBall(Action):
    """Walk at the ball."""

    def decideNextAction(self) -> None:
        self.frame.command["walk"] = (0.2, 0.0, 0.0)


class Goalie(Action):
    """Switches between DefendGoal and AttackBall with the seed's 30/70 cm hysteresis."""

    def __init__(self) -> None:
        super().__init__()
        self.attack = AttackBall()
        self.defend = DefendGoal()
        self.near = Band(lambda: self.frame.percept["ball_distance"], ATTACK_UNDER, DEFEND_OVER)
        self.subState = self.defend

    def decideNextAction(self) -> None:
        self.doHysteresis(self.attack, self.near.leaving, self.defend, self.near.entering)
        self.runSubState()


def naive_switches(distances: list[float]) -> int:
    """How often a single threshold would have switched on the same signal."""
    attacking = False
    switches = 0
    for d in distances:
        now = d < NAIVE_THRESHOLD
        switches += now != attacking
        attacking = now
    return switches


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="The seed's goalie with hysteresis.")
    parser.add_argument("--seed", type=int, default=2004, help="noise seed")
    parser.add_argument("--noise", type=float, default=NOISE, help="distance noise sd, m")
    parser.add_argument("--frames", type=int, default=300, help="frames at 30 Hz")
    args = parser.parse_args(argv)
    if args.frames < 1 or not args.noise >= 0:
        parser.error("--frames must be >= 1 and --noise >= 0")

    rng = random.Random(args.seed)
    goalie = Goalie()
    brain = Brain(goalie, name="goalie")
    distances = []
    switches = 0
    previous = None
    for frame in range(1, args.frames + 1):
        d = max(0.0, scripted_distance(frame) + rng.gauss(0.0, args.noise))
        distances.append(d)
        brain.step({"ball_distance": d})
        current = goalie.subState
        if current is not previous:
            if previous is not None:
                switches += 1
            print(f"frame {frame:4d}  ball {d:5.2f} m  {brain.active_path()}")
            previous = current
    print()
    print(f"{args.frames} frames: {switches} switches with the 30/70 cm hysteresis, "
          f"{naive_switches(distances)} with a single {NAIVE_THRESHOLD:.2f} m threshold")
    Console().print(rich_tree(brain))
    brain.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
