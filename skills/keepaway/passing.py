"""Passing under pressure: pass lanes against every taker, the pass itself, and carrying the ball away.

The traces showed where our episodes went: the holder turned on the spot toward a
receiver (20-55 frames) while the takers walked up and took the ball, or passed through a
lane a second taker stood in. This module gives the attacker

- :func:`lane_margin`: by how many metres every taker misses a pass lane, counting what
  a taker can walk while the ball rolls to the point of the lane nearest it;
- :func:`pass_score`: a receiver's worth: lane margin, how open it is on arrival, the
  turn the passer needs, the pass length;
- :class:`WalkingPass`: the seed's TurnKick (4.3.1.6) while walking: keeps walking (away
  from the takers) as it turns toward the receiver, fires the tap at a good walk step
  (4.3.1.8);
- :class:`KeepAwayCarry`: the seed's KeepAway (4.3.2.5) with the ball held: turn the
  ball away from the takers and walk away, keeping off the region's edge, until a lane
  opens;
- :class:`Dribble`: KeepAwayCarry that taps the ball a short way ahead (a tap at the walk
  step where it is weakest rolls ~0.4 m) and takes it again: a fresh grab, so a fresh 3 s
  hold clock, for a holder with no lane open.

The tuned values are :data:`PASSING` (:class:`PassingParams`), read when used, so a hot
reload of an edited value takes effect at once.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Optional

from actionkit import Decision, fail

from ..approach import turn_to
from ..contract import Percept
from ..holdturn import hold_ball
from ..kick import HELD_BALL_AHEAD, after_kick, good_step
from ..positioning import wrap_angle
from ..skill import Skill

__all__ = [
    "PASSING",
    "Dribble",
    "KeepAwayCarry",
    "PassingParams",
    "WalkingPass",
    "away_heading",
    "lane_margin",
    "pass_score",
]

Point = tuple[float, float]


@dataclass(frozen=True)
class PassingParams:
    """Pass lanes, the pass and the carry (:func:`lane_margin`, :class:`WalkingPass`,
    :class:`KeepAwayCarry`)."""

    taker_speed: float = 0.34  # m/s: a taker walks as fast as we do (ERS-7 top speed, issue 3)
    pass_speed: float = 1.1  # m/s: a tap's mean speed over a 1-1.5 m pass (it starts at 1.3 m/s)
    control_reach: float = 0.25  # m: a taker whose chest gets this near the ball takes it (referee + a
    # margin)
    trap_time: float = 0.6  # s a receiver needs to take the ball once it arrives
    pass_length: float = 1.5  # m: the best pass; a full-strength tap rolls about 1.6 m
    turn_cost: float = 0.25  # m of margin one radian of turning with the ball costs (about 0.6 s)
    length_cost: float = 0.3  # m of margin per metre of pass length off pass_length
    open_cap: float = 1.0  # m: a receiver more open than this is open enough
    aim_tolerance: float = 0.10  # rad: aimed (TurnKick's tolerance)
    aim_gain: float = 4.0  # 1/s: turn rate per radian still to turn, so the last radian is quick ...
    aim_min_turn: float = 0.8  # rad/s: ... and never slower than this until aimed
    keep_turning: float = 2.6  # rad: a receiver this far round the other way is still turned to the way we
    # were turning (else noise near the back flips the turn back and forth)
    hurry: float = 0.5  # s left: from here a pass fires within hurried_aim of its line ...
    hurried_aim: float = 0.25  # rad
    last_moment: float = 0.15  # s left: ... and from here at any step (a weaker tap beats losing the ball)
    step_on: float = 0.05  # m/s: aimed, keep stepping (the walk phase only advances while walking)
    pass_timeout: int = 90  # frames of turning without a shot
    edge_keep: float = 0.55  # m from the region's edge where carrying turns back toward the middle
    edge_push: float = 4.0  # how hard the edge (at the line) pushes the away heading, against a taker's
    # 1/d; set by hand with the carry (58487bc)
    near_floor: float = 0.1  # m: a taker nearer than this pushes as if this far (58487bc)
    carry_speed: float = 0.30  # m/s walking away with the ball
    edge_lookahead: float = 0.5  # m: a point this far ahead of a carrying keeper ...
    edge_guard: float = 0.2  # ... must stay this far inside the region's edge
    away_step: float = math.radians(15)  # the carry's heading is turned in steps of this ...
    away_steps: int = 13  # ... up to this many (0-180 degrees either way) to keep inside (58487bc)
    soft_steps: tuple[float, ...] = (0.25, 0.75)  # walk phases farthest from the tap's good steps (0, 40
    # of 80, 4.3.1.8): a tap there is the weakest (~0.35 of 1.3 m/s) ...
    soft_window: float = 0.06  # ... within this much phase either way
    dribble_aim: float = 0.35  # rad: Dribble taps once this near its heading ...
    dribble_reach: float = 0.3  # m: ... and the point this far ahead of the ball is ...
    dribble_guard: float = 0.1  # ... this far inside the region's edge (a soft tap rolls ~0.3-0.5 m)


PASSING = PassingParams()


def _to_segment(p: Point, a: Point, b: Point) -> tuple[float, float]:
    """(distance along a->b of the point nearest p, distance from p to it)."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    length = math.hypot(dx, dy)
    if length < 1e-9:
        return 0.0, math.hypot(p[0] - a[0], p[1] - a[1])
    s = max(0.0, min(length, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length))
    qx, qy = a[0] + dx * s / length, a[1] + dy * s / length
    return s, math.hypot(p[0] - qx, p[1] - qy)


def lane_margin(frm: Point, to: Point, takers: Sequence[Point]) -> float:
    """Metres by which the nearest-coming taker misses the pass lane ``frm`` -> ``to`` (inf: none).

    For each taker: its distance to the lane's nearest point, less its reach and what it
    walks while the ball rolls there; at the receiver's end the trap time counts too.
    """
    p = PASSING
    margin = math.inf
    length = math.hypot(to[0] - frm[0], to[1] - frm[1])
    for taker in takers:
        s, d = _to_segment(taker, frm, to)
        along = d - p.control_reach - p.taker_speed * s / p.pass_speed
        end = (math.hypot(taker[0] - to[0], taker[1] - to[1]) - p.control_reach
               - p.taker_speed * (length / p.pass_speed + p.trap_time))
        margin = min(margin, along, end)
    return margin


def pass_score(frm: Point, heading: float, to: Point, takers: Sequence[Point]) -> float:
    """A pass's worth in metres of margin: lane, less the turn it needs and its length's error."""
    p = PASSING
    length = math.hypot(to[0] - frm[0], to[1] - frm[1])
    turn = abs(wrap_angle(math.atan2(to[1] - frm[1], to[0] - frm[0]) - heading))
    return (min(lane_margin(frm, to, takers), p.open_cap) - p.turn_cost * turn
            - p.length_cost * abs(length - p.pass_length))


def away_heading(me: Point, takers: Sequence[Point], region: float) -> float:
    """The field heading away from the takers (nearer ones count more) and off the region's edge."""
    p = PASSING
    fx = fy = 0.0
    for tx, ty in takers:
        dx, dy = me[0] - tx, me[1] - ty
        d = max(math.hypot(dx, dy), p.near_floor)
        fx, fy = fx + dx / d ** 2, fy + dy / d ** 2
    h = region / 2
    for axis in (0, 1):
        gap = h - abs(me[axis])
        if gap < p.edge_keep:
            push = (p.edge_keep - gap) / p.edge_keep * p.edge_push * -math.copysign(1.0, me[axis])
            if axis == 0:
                fx += push
            else:
                fy += push
    heading = math.atan2(fy, fx) if fx or fy else math.atan2(-me[1], -me[0])
    # Never walk the ball out: the least turn that keeps a point ahead inside the region.
    inside = h - p.edge_guard
    for k in range(p.away_steps):
        for sign in ((1.0,) if k == 0 else (1.0, -1.0)):
            a = heading + sign * k * p.away_step
            px, py = me[0] + p.edge_lookahead * math.cos(a), me[1] + p.edge_lookahead * math.sin(a)
            if abs(px) <= inside and abs(py) <= inside:
                return a
    return math.atan2(-me[1], -me[0])


class WalkingPass(Skill):
    """From a held ball: turn toward teammate ``receiver`` while walking ``forward`` m/s, then tap.

    Set ``time_left`` (s before the ball is lost, e.g. to the hold limit): under ``hurry`` the
    aim may be off by ``hurried_aim``, under ``last_moment`` the tap fires at any step
    (:data:`PASSING`).

    ``fired`` once the kick is triggered; DONE when the ball is away, fails when the ball
    is lost before the kick, the kick missed, or no line-up came in time.
    """

    def __init__(self, name: Optional[str] = None) -> None:
        super().__init__(name)
        self.receiver = 0
        self.forward = 0.0
        self.time_left = math.inf  # s the caller has before it loses the ball (the hold limit)
        self.fired_at = 0
        self.turn_sign = 1.0

    @property
    def fired(self) -> bool:
        return self.fired_at > 0

    def beginAction(self) -> None:
        self.fired_at = 0
        self.turn_sign = 0.0

    def target(self, percept: Percept) -> Optional[Point]:
        for t in percept.teammates:
            if t.number == self.receiver:
                return t.x, t.y
        return None

    def decideNextAction(self) -> Decision:
        p = PASSING
        percept = self.frame.percept
        command = self.frame.command
        if self.fired:
            return after_kick(self, self.fired_at, "the pass missed the ball")
        target = self.target(percept)
        if target is None:
            return fail(f"receiver {self.receiver} unknown")
        if self.counter > p.pass_timeout:
            return fail("could not line up the pass")
        pose = percept.pose
        bx = pose.x + HELD_BALL_AHEAD * math.cos(pose.theta)
        by = pose.y + HELD_BALL_AHEAD * math.sin(pose.theta)
        err = wrap_angle(math.atan2(target[1] - by, target[0] - bx) - pose.theta)
        if self.turn_sign * err < 0.0 and abs(err) > p.keep_turning:
            err += math.copysign(2 * math.pi, self.turn_sign)  # just past the back: go on the same way
        hold_ball(command)
        if abs(err) > p.aim_tolerance / 2:
            self.turn_sign = 1.0 if err > 0 else -1.0
        tolerance = p.aim_tolerance if self.time_left > p.hurry else p.hurried_aim
        on_step = self.time_left < p.last_moment or good_step("tap", self.turn_sign < 0, percept.step_phase)
        if abs(err) < tolerance and on_step:
            command.special_action("tap")
            self.fired_at = self.counter
            return None
        limits = command.limits
        if abs(err) < p.aim_tolerance:  # aimed: hold the heading, step on until a good step comes
            command.walk(max(self.forward, p.step_on), 0.0, turn_to(err, limits))
            return None
        turn = max(-limits.max_turn, min(limits.max_turn, p.aim_gain * err))
        if abs(turn) < p.aim_min_turn:
            turn = math.copysign(p.aim_min_turn, err)
        command.walk(self.forward * max(0.0, math.cos(err)), 0.0, turn)
        return None


class KeepAwayCarry(Skill):
    """Holding the ball, turn away from the takers and walk away, keeping inside the region.

    Set ``heading`` (field, rad) each frame; walks when roughly facing it.
    """

    def __init__(self, name: str = "KeepAway") -> None:
        super().__init__(name)
        self.heading = 0.0

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        command = self.frame.command
        hold_ball(command)
        err = wrap_angle(self.heading - percept.pose.theta)
        forward = PASSING.carry_speed * max(0.0, math.cos(err)) ** 2
        command.walk(forward, 0.0, turn_to(err, command.limits))
        return None


def _soft_step(step_phase: float) -> bool:
    """Is the walk at a step where a tap is weakest (``soft_steps`` +- ``soft_window``)?"""
    p = PASSING
    return any(min(abs(step_phase - g) % 1.0, 1.0 - abs(step_phase - g) % 1.0) <= p.soft_window
               for g in p.soft_steps)


class Dribble(KeepAwayCarry):
    """KeepAwayCarry that taps the ball a short way ahead at a soft step, to take it again
    with a fresh hold clock (the referee's limit counts per grab).

    Set ``heading`` each frame. Taps once facing it within ``dribble_aim`` with the ball's
    roll (``dribble_reach``) inside the region; the caller takes the ball again (TrapBall).
    By the traces (2 v 1, 6 seeds x 300 s) the ball rolls ~0.4 m and is held again ~1.5 s
    later in 9 dribbles of 10. ``fired`` once the tap is triggered; DONE when the ball is
    away, fails when the tap missed it.
    """

    def __init__(self, region: float, name: str = "Dribble") -> None:
        super().__init__(name)
        self.region = region
        self.fired_at = 0

    @property
    def fired(self) -> bool:
        return self.fired_at > 0

    def beginAction(self) -> None:
        self.fired_at = 0

    def decideNextAction(self) -> Decision:
        if self.fired:
            return after_kick(self, self.fired_at, "the dribble missed the ball")
        percept = self.frame.percept
        p = PASSING
        pose = percept.pose
        err = wrap_angle(self.heading - pose.theta)
        reach = HELD_BALL_AHEAD + p.dribble_reach
        ahead = pose.x + reach * math.cos(pose.theta), pose.y + reach * math.sin(pose.theta)
        inside = max(abs(ahead[0]), abs(ahead[1])) <= self.region / 2 - p.dribble_guard
        if abs(err) < p.dribble_aim and inside and _soft_step(percept.step_phase):
            hold_ball(self.frame.command)
            self.frame.command.special_action("tap")
            self.fired_at = self.counter
            return None
        return super().decideNextAction()
