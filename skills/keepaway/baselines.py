"""Keepaway reference players: hand-coded takers and the keepaway benchmark's keeper policies.

Takers (the benchmark's hand-coded takers): the two takers nearest the ball go for it;
any others mark, standing between the ball and the keeper farthest from it.

Keepers follow the benchmark's structure: the keeper with the ball picks a macro action
(hold, or pass to teammate k) every ``decision_frames``; a keeper without the ball goes to
the ball if it is the nearest keeper, otherwise it gets open. The policies:

- ``random``: hold or pass to a random teammate, uniformly;
- ``hold``: always hold (it loses the ball at the hold limit);
- ``handcoded``: hold if no taker is within ``hold_if_clear`` (the benchmark's 10 m in a
  20 m square, scaled to this region); otherwise score each pass by the receiver's
  distance to its nearest taker and the smallest angle at the passer between the pass
  lane and a taker, and take the best.

They use the same low-level skills as our own keepers (RunToGrabBall, TurnKick), so a
comparison measures the decisions and the team play, not the kicking.

The tuned values are :data:`BASELINES` (:class:`BaselinesParams`), read when used, so a hot
reload of an edited value takes effect at once.
"""

from __future__ import annotations

import math
import random
from collections.abc import Callable
from dataclasses import dataclass
from typing import Optional

from actionkit import Decision

from ..chase import FindBall
from ..contract import FRAME_RATE, Percept, RobotSeen
from ..kick import PASSES, TurnKick
from ..runtograb import HoverToBall, RunToGrabBall
from ..skill import Skill
from .common import (
    COMMON,
    BlockingHold,
    GetOpen,
    GoTo,
    HoldSense,
    ball_point,
    known_teammates,
    lane_angle,
    nearest_to_ball,
)

__all__ = ["BASELINES", "POLICIES", "BaselinesParams", "BenchmarkKeeper", "Taker", "choose"]

POLICIES = ("random", "hold", "handcoded")


@dataclass(frozen=True)
class BaselinesParams:
    """The reference keepers' and the hand-coded takers' tuned values."""

    decision_frames: int = 15  # a keeper with the ball decides twice a second
    hold_if_clear: float = 1.0  # m: the benchmark's 10 m (half its 20 m square), scaled to the 3 m region
    pass_before: float = 2.5  # s of holding after which any keeper passes (the referee takes the ball at 3 s)
    free_guard: float = 2.0  # m: a receiver's distance to its nearest taker with no taker known (0f65ae1)
    ball_confidence: float = 0.3  # below this a taker searches for the ball and a keeper fetches it (0f65ae1)
    chasers: int = 2  # the takers nearest the ball that go for it (the benchmark's hand-coded takers)
    mark_share: float = 0.5  # a marker stands this far from the keeper toward the ball ("between", 0f65ae1)


BASELINES = BaselinesParams()


def choose(policy: str, percept: Percept, rng: random.Random, held: float) -> Optional[int]:
    """The macro action of the keeper with the ball: None to hold, or a teammate's number."""
    mates = known_teammates(percept)
    if not mates:
        return None
    if policy == "hold":
        return None
    if policy == "random":
        pick = rng.randrange(len(mates) + 1)
        return None if pick == len(mates) else mates[pick].number
    p = BASELINES
    me = (percept.pose.x, percept.pose.y)
    takers = [o for o in percept.opponents if o.confidence > COMMON.known]
    near = min((o.distance for o in takers), default=math.inf)
    if near > p.hold_if_clear and held < p.pass_before:
        return None

    def score(t: RobotSeen) -> float:
        mx, my = t.x, t.y
        guard = min((math.hypot(mx - o.x, my - o.y) for o in takers), default=p.free_guard)
        angle = min((lane_angle(me, (mx, my), (o.x, o.y)) for o in takers), default=math.pi)
        return guard + angle

    return max(mates, key=score).number


class Taker(Skill):
    """Hand-coded taker: chase the ball if one of the two nearest takers, else mark."""

    def __init__(self) -> None:
        super().__init__()
        self.find = FindBall()
        self.chase = HoverToBall(name="ChaseBall")
        self.mark = MarkKeeper()

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        if percept.ball.confidence < BASELINES.ball_confidence:
            self.subState = self.find
        else:
            bx, by = ball_point(percept)
            mine = math.hypot(bx - percept.pose.x, by - percept.pose.y)
            closer = sum(math.hypot(bx - t.x, by - t.y) < mine for t in known_teammates(percept))
            self.subState = self.chase if closer < BASELINES.chasers else self.mark
        self.runSubState()
        return None


class MarkKeeper(Skill):
    """Stand between the ball and the keeper the chasers leave most open."""

    def __init__(self) -> None:
        super().__init__()
        self.chase = HoverToBall()
        self.go = GoTo("Mark")

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        keepers = [o for o in percept.opponents if o.confidence > COMMON.known]
        bx, by = ball_point(percept)
        if not keepers:
            self.subState = self.chase
            self.runSubState()
            return None
        target = max(keepers, key=lambda k: math.hypot(k.x - bx, k.y - by))
        share = BASELINES.mark_share
        self.go.target = (target.x + share * (bx - target.x), target.y + share * (by - target.y))
        self.subState = self.go
        self.runSubState()
        return None


class BenchmarkKeeper(Skill):
    """A keeper of the keepaway benchmark with one of ``POLICIES`` deciding for the ball holder."""

    def __init__(self, policy: str, region: float, seed: int = 0) -> None:
        if policy not in POLICIES:
            raise ValueError(f"BenchmarkKeeper: policy {policy!r} unknown; use one of {POLICIES}")
        super().__init__(f"Keeper[{policy}]")
        self.policy = policy
        self.rng = random.Random(seed)
        self.fetch = RunToGrabBall()
        self.open = GetOpen(region)
        self.hold = BlockingHold("HoldBall")
        self.passing: Optional[TurnKick] = None
        self.held_frames = 0
        self.sense = HoldSense()

    def decideNextAction(self) -> Decision:
        p = BASELINES
        percept = self.frame.percept
        holding = self.sense.update(percept)
        if self.passing is not None and self.subState is self.passing and self.passing.inRun:
            if self.runSubState() is None:
                return None
        self.held_frames = self.held_frames + 1 if holding else 0
        if holding:
            if self.held_frames % p.decision_frames == 1:
                receiver = choose(self.policy, percept, self.rng, self.held_frames / FRAME_RATE)
                if receiver is not None:
                    self.passing = TurnKick(_teammate(receiver), kicks=PASSES, name="Pass")
                    self.subState = self.passing
                    self.runSubState()
                    return None
            self.subState = self.hold
        elif percept.ball.confidence < p.ball_confidence or nearest_to_ball(percept):
            self.subState = self.fetch
        else:
            self.subState = self.open
        end = self.runSubState()
        if end is not None and self.subState is self.fetch:
            self.fetch = RunToGrabBall()  # start over next frame
        return None


def _teammate(number: int) -> Callable[[Percept], Optional[tuple[float, float]]]:
    """A TurnKick target: where the world model has teammate ``number``."""
    def target(percept: Percept) -> Optional[tuple[float, float]]:
        for t in percept.teammates:
            if t.number == number:
                return t.x, t.y
        return None

    return target

