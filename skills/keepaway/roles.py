"""Our keepaway keepers (seed 001, 4.2-4.4): Attacker and Supporter roles switched by a token.

``Keeper`` is a robot's root. It feeds the radio to its :class:`TokenAgent`; the token
holder is the Attacker, everyone else a Supporter. Holding is judged by ``HoldSense``
(the chin, or a mouth *stopped* short of its command), takers by ``taker_estimates``
(the world model's fading duplicate tracks merged).

Attacker (4.2.1): get the ball (``TrapBall``: meet it on its roll and take it under the
chin as it arrives; RunToGrabBall when it is lost); holding it, pick a high-level ball
state (4.3.2) by the nearest taker's distance through a hysteresis ladder (so a distance
near a threshold cannot make it chatter):

- Panic (taker very close) and SmartPassing (taker coming, or the hold limit near): pass
  (``WalkingPass``: turn toward the receiver while walking on, tap at a good step) as
  soon as the best receiver's lane is open against every taker (``lane_margin``), or at
  once to a receiver the holder already faces whose lane is not clearly shut; else
  KeepAway (``KeepAwayCarry``: walk the ball away from the takers, bent toward the
  receiver, never out of the region); once even the quickest pass needs all the time
  left before the 3 s hold limit, the most open pass that still fits (:meth:`SmartPassing._choose`).
  A started pass is given up only when its lane reads shut ``SHUT_FRAMES`` running;
- Normal (takers far): hold, turned toward the best receiver, unless the ball is at the
  Edge (turn toward the middle) or a teammate is too close (TeammateTooClose: BlockingDog);
  pass after ``PASS_AFTER``, or earlier once the best lane would shut within
  ``CLOSING_LOOKAHEAD`` of the takers walking in.

Passing announces ``{EXPECT: [receiver, x, y, heading]}`` and hands the token to the
receiver the moment the tap fires; the passer is a supporter from then on.

Supporter (4.2.2): stand where the seed's positioning says (right triangle, marking,
hanging back, corners) against one taker; against two, right-triangle spots and rings
around the ball checked for a lane clear of both takers as they will be in 1 s
(``open_position``), head alternating between ball and opponent, mouth
shut; on an "expect" message run to where the pass should land and, once the ball is
seen, trap it (ExpectBallFromTeammate, 4.4.3: 1.0 m ahead of the passer, 2 s). A
supporter that would reach a loose ball first (meeting it on its roll, ``reach_frames``)
by ``REACH_MARGIN`` requests the token; the attacker gives it up if it does not hold the
ball, has had it ``KEEP_TOKEN`` frames, and agrees by its own world model. Reach time, not
distance, and ``AFTER_PASS``, so a passer does not ask for its own pass back. After the
referee's episode reset (this robot's pose jumps ``RESET_JUMP``, or a teammate whose pose
jumped says ``{RESET: 1}``) an attacker other than the first keeper, which starts at the
ball, hands it the token.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple, Optional

from actionkit import Decision, Ladder

from ..approach import turn_to
from ..chase import look_at_ball
from ..contract import FRAME_RATE, HOLD_LIMIT, Percept
from ..holdturn import hold_ball
from ..kick import HELD_BALL_AHEAD
from ..positioning import wrap_angle
from ..radio_keys import EXPECT, RESET
from ..robot import RobotInfo
from ..runtograb import RunToGrabBall
from ..skill import Skill
from .common import (
    BlockingHold,
    GoTo,
    HoldSense,
    ball_point,
    known_teammates,
    nearest_to_ball,
    taker_estimates,
)
from .passing import CARRY_SPEED, KeepAwayCarry, WalkingPass, away_heading, lane_margin, pass_score
from .positioning import PASS_DISTANCE, coming_takers, open_position, support_position
from .receive import ROLLING, TrapBall, ball_velocity, reach_frames
from .token import TokenAgent, token_messages

__all__ = ["Attacker", "ExpectBallFromTeammate", "Keeper", "Supporter"]

PANIC_BAND = (0.60, 0.75)  # m, opponent distance: Panic below 0.60, back above 0.75
PASS_BAND = (0.95, 1.20)  # m: SmartPassing below 0.95, Normal above 1.20
PASS_AFTER = 1.6  # s holding with the takers far: start passing (the referee takes the ball at 3 s)
HOLD_SAFE = 2.7  # s: a pass must be away by then (the referee takes the ball at 3 s) ...
PASS_TURN_RATE = 1.8  # rad/s: ... so it starts, through the best lane open or not, when the turn
AIM_SLACK = 0.35  # s: ... at this rate plus the wait for a good step would take the rest
LANE_GOOD = 0.2  # m of lane margin from which passes are caught ~90 % of the time (by traces) ...
CLOSING_LOOKAHEAD = 1.0  # s: ... a holder in Normal passes once its best lane would fall below it by then
LIMIT_SLACK = HOLD_LIMIT - HOLD_SAFE  # s between HOLD_SAFE and the referee's limit
AIMED = 0.3  # rad: a receiver this near the holder's heading is passed to without turning
STICK_LATE = 0.6  # s before HOLD_SAFE from which a started pass keeps its receiver, lane or not
SHUT_FRAMES = 5  # frames a started pass's lane must read shut before the pass is given up
DROP_FRAMES = 20  # frames a receiver whose started pass was given up is not chosen again
CARRY_SWAY = math.radians(60)  # carrying away may bend this far toward the best receiver
LANE_CLOSED = -0.1  # m of lane margin under which a started pass is given up ...
LANE_OPEN = 0.0  # m of lane margin over which SmartPassing passes ...
LANE_PANIC = -0.05  # ... and a panicking holder
CARRY_WHEN = 1.0  # m: a taker this near makes the holder walk away as it turns
EDGE = 0.45  # m from the region's edge: turn toward the middle before anything else
TOO_CLOSE = 0.6  # m: a teammate this close is too close (TeammateTooCloseState)
MIN_PASS = 1.0  # m: a tap (1.3 m/s) to a nearer teammate arrives too fast to trap
EXPECT_TIME = 60  # frames (2 s, seed 4.4.3) before giving up on an expected pass
TRAP_CONFIDENCE = 0.3  # ball confidence from which the attacker traps it instead of searching
REACH_MARGIN = 10.0  # frames sooner at the loose ball than the attacker before the token changes hands
REQUEST_FRAMES = 3  # frames that must hold before asking
AFTER_PASS = 45  # frames after its own pass in which a passer does not ask for the token
KEEP_TOKEN = 20  # frames a new attacker keeps the token before it may give it away (world
# models lag the kick: for a moment the passer looks nearer its own pass)
RUN_BEYOND = 0.6  # m: a supporter farther than this from its spot walks there nose first
RESET_JUMP = 0.5  # m: this robot's pose jumping this far in a frame is the referee's episode reset
RESET_SAY = 3  # frames a keeper that saw the reset says so ({RESET: 1}; a lost message is likely re-sent)
RESET_HANDOVER = 30  # frames after a reset in which an attacker other than the first keeper
# hands the token to it (it starts at the ball; tokens in flight at the reset land late)
LOOK_OPPONENT_EVERY = 45  # frames: the supporter glances at the opponent this often ...
LOOK_OPPONENT_FOR = 12  # ... for this many frames


def _takers(percept: Percept, count: int) -> list[tuple[float, float]]:
    return [(o.x, o.y) for o in taker_estimates(percept, count)]


def _held_ball(percept: Percept) -> tuple[float, float]:
    pose = percept.pose
    return pose.x + HELD_BALL_AHEAD * math.cos(pose.theta), pose.y + HELD_BALL_AHEAD * math.sin(pose.theta)


class PassOption(NamedTuple):
    """One possible pass from the held ball (see :func:`pass_options`)."""

    receiver: int
    score: float  # :func:`pass_score`, m
    margin: float  # :func:`lane_margin` against the takers now, m
    turn: float  # rad the holder must turn to aim


def pass_options(percept: Percept, region: float, count: int,
                 exclude: frozenset[int] | set[int] = frozenset()) -> list[PassOption]:
    """Every pass the holder could make, against the ``count`` takers' estimates.

    Teammates too close (``MIN_PASS``), outside the region, or in ``exclude`` are left out.
    """
    frm = _held_ball(percept)
    takers = _takers(percept, count)
    theta = percept.pose.theta
    options = []
    for t in known_teammates(percept):
        d = math.hypot(t.x - frm[0], t.y - frm[1])
        if d < MIN_PASS or max(abs(t.x), abs(t.y)) > region / 2 or t.number in exclude:
            continue
        turn = abs(wrap_angle(math.atan2(t.y - frm[1], t.x - frm[0]) - theta))
        options.append(PassOption(t.number, pass_score(frm, theta, (t.x, t.y), takers),
                                  lane_margin(frm, (t.x, t.y), takers), turn))
    return options


def best_pass(percept: Percept, region: float, count: int,
              exclude: frozenset[int] | set[int] = frozenset()) -> Optional[PassOption]:
    """The best-scored of :func:`pass_options`, or None."""
    return max(pass_options(percept, region, count, exclude), key=lambda o: o.score, default=None)


def _best_receiver(percept: Percept, region: float, count: int) -> Optional[int]:
    best = best_pass(percept, region, count)
    return best[0] if best is not None else None


class Attacker(Skill):
    """Handle the ball: fetch it, then hold, pass or keep it away (see the module docstring)."""

    def __init__(self, keeper: Keeper) -> None:
        super().__init__()
        self.keeper = keeper
        self.fetch = RunToGrabBall()
        self.trap = TrapBall()
        self.normal = AimedHold(keeper)
        self.too_close = BlockingHold("TeammateTooCloseState")
        self.edge = EdgeBallState(keeper.region)
        self.smart = SmartPassing(keeper)
        self.panic = PanicBallState(keeper)
        self.states = Ladder(self._opponent_distance, [self.panic, self.smart, self.normal],
                             [PANIC_BAND, PASS_BAND])
        self.held = 0

    def _opponent_distance(self) -> float:
        takers = taker_estimates(self.frame.percept, self.keeper.taker_count)
        return min((o.distance for o in takers), default=math.inf)

    def beginAction(self) -> None:
        self.held = 0
        self.subState = self.fetch

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        holding = self.keeper.holding
        self.held = self.held + 1 if holding else 0  # counted on every frame, passing or not
        passing = self.subState if self.subState in (self.smart, self.panic) else None
        if passing is not None and passing.inRun and (passing.fired or holding and passing.committed):
            end = self.runSubState()  # a pass in progress runs to its end
            if end is None:
                return None
        if not holding:
            if percept.ball.confidence >= TRAP_CONFIDENCE:
                self.subState = self.trap  # meet the ball, rolling or not, and take it on arrival
            elif self.subState is not self.fetch or not self.fetch.inRun:
                self.fetch = RunToGrabBall()  # lost: RunToGrabBall searches for it first
                self.subState = self.fetch
            self.runSubState()
            return None
        state = self.states.apply(self)
        if state is self.normal:
            mates = known_teammates(percept)
            bx, by = ball_point(percept)
            h = self.keeper.region / 2
            if self.held / FRAME_RATE >= PASS_AFTER or self._closing(percept):
                self.subState = self.smart
            elif h - max(abs(bx), abs(by)) < EDGE and self.edge.counter < 45:
                self.subState = self.edge
            elif any(t.distance < TOO_CLOSE for t in mates):
                self.subState = self.too_close
        self.runSubState()
        return None

    def _closing(self, percept: Percept) -> bool:
        """Is the best pass open now but about to shut (against the takers ``CLOSING_LOOKAHEAD``
        s on, walking at the ball)? Then waiting longer in Normal would lose it."""
        best = best_pass(percept, self.keeper.region, self.keeper.taker_count)
        if best is None or best.margin < LANE_GOOD:
            return False
        frm = _held_ball(percept)
        mate = next((t for t in percept.teammates if t.number == best.receiver), None)
        if mate is None:
            return False
        coming = coming_takers(frm, _takers(percept, self.keeper.taker_count), CLOSING_LOOKAHEAD)
        return lane_margin(frm, (mate.x, mate.y), coming) < LANE_GOOD


class AimedHold(Skill):
    """NormalBallState (4.3.2.1): hold and wait, already turned toward the best receiver,
    so a pass needs little turning when the opponent comes."""

    def __init__(self, keeper: Keeper) -> None:
        super().__init__("NormalBallState")
        self.keeper = keeper

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        command = self.frame.command
        hold_ball(command)
        receiver = _best_receiver(percept, self.keeper.region, self.keeper.taker_count)
        mate = next((t for t in percept.teammates if t.number == receiver), None)
        if mate is None:
            command.walk(0.0, 0.0, 0.0)
            return None
        err = wrap_angle(mate.heading)
        command.walk(0.0, 0.0, turn_to(err, command.limits, gain=1.5) if abs(err) > 0.15 else 0.0)
        return None


class EdgeBallState(Skill):
    """Holding the ball near the region's edge: turn toward the middle (4.3.2.2)."""

    def __init__(self, region: float) -> None:
        super().__init__("EdgeBallState")
        self.region = region

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        command = self.frame.command
        hold_ball(command)
        pose = percept.pose
        err = wrap_angle(math.atan2(-pose.y, -pose.x) - pose.theta)
        command.walk(0.0, 0.0, turn_to(err, command.limits) if abs(err) > 0.3 else 0.0)
        return None


class SmartPassing(Skill):
    """SmartPassing (4.3.2.6): pass to the best teammate once its lane is open; until then
    KeepAway (4.3.2.5), carrying the ball away from the takers. The token goes to the
    receiver as the tap fires.

    A lane opens above ``open_lane`` m of margin and a started pass is given up below
    ``LANE_CLOSED`` (hysteresis); once turning to the best receiver would take the time left
    before ``HOLD_SAFE``, any lane will do.
    """

    def __init__(self, keeper: Keeper, name: str = "SmartPassing", open_lane: Optional[float] = None) -> None:
        super().__init__(name)
        self.keeper = keeper
        self.open_lane = LANE_OPEN if open_lane is None else open_lane
        self.kick = WalkingPass("Pass")
        self.carry = KeepAwayCarry()
        self.given = False
        self.shut_for = 0  # frames the started pass's lane has been shut
        self.dropped: dict[int, int] = {}  # receiver -> frame its started pass was given up

    @property
    def committed(self) -> bool:
        """A pass has been started (it is turning toward its receiver, or has fired)."""
        return self.subState is self.kick and self.kick.inRun

    @property
    def fired(self) -> bool:
        """The tap is away (or on its way): the pass must run to its end."""
        return self.committed and self.kick.fired

    def beginAction(self) -> None:
        self.given = False
        self.kick.fired_at = 0
        self.subState = self.carry

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        takers = _takers(percept, self.keeper.taker_count)
        threatened = any(math.hypot(x - percept.pose.x, y - percept.pose.y) < CARRY_WHEN for x, y in takers)
        if self.fired:
            end = self.runSubState()
            if not self.given:
                self.keeper.pass_to(self.kick.receiver)
                self.given = True
            return end
        now = percept.frame
        late = self.keeper.attacker.held / FRAME_RATE >= HOLD_SAFE - STICK_LATE
        if self.committed:
            target = self.kick.target(percept)
            shut_now = target is None or lane_margin(_held_ball(percept), target, takers) < LANE_CLOSED
            self.shut_for = self.shut_for + 1 if shut_now else 0
            open_ = self.shut_for < SHUT_FRAMES  # a lane must stay shut a moment: estimates flicker
            if not open_ and not late:
                self.dropped[self.kick.receiver] = now  # its lane shut: not again for a while
            if target is not None and (open_ or late):  # late: no time to turn elsewhere
                self.kick.forward = CARRY_SPEED if threatened else 0.0
                self.kick.time_left = HOLD_LIMIT - self.keeper.attacker.held / FRAME_RATE
                end = self.runSubState()
                if self.fired and not self.given:
                    self.keeper.pass_to(self.kick.receiver)
                    self.given = True
                return end if end is None or end.ok else None
        shut = {n for n, f in self.dropped.items() if now - f < DROP_FRAMES}
        options = pass_options(percept, self.keeper.region, self.keeper.taker_count, exclude=shut)
        me = (percept.pose.x, percept.pose.y)
        away = away_heading(me, takers, self.keeper.region)
        choice = self._choose(options)
        if choice is not None:
            self.shut_for = 0
            self.kick.receiver = choice.receiver
            self.kick.forward = CARRY_SPEED if threatened else 0.0
            self.kick.time_left = HOLD_LIMIT - self.keeper.attacker.held / FRAME_RATE
            self.subState = self.kick
        else:
            best = max(options, key=lambda o: o.score, default=None)
            self.carry.heading = away
            if best is not None:  # walk away, but as near the receiver's bearing as away allows
                target = next((t.x, t.y) for t in percept.teammates if t.number == best.receiver)
                off = wrap_angle(math.atan2(target[1] - me[1], target[0] - me[0]) - away)
                self.carry.heading = away + max(-CARRY_SWAY, min(CARRY_SWAY, off))
            self.subState = self.carry
        end = self.runSubState()
        if self.fired and not self.given:
            self.keeper.pass_to(self.kick.receiver)
            self.given = True
        return None if end is None or not end.ok else end

    def _choose(self, options: list[PassOption]) -> Optional[PassOption]:
        """The pass to start now, or None to keep the ball away a while longer.

        The best-scored pass once its lane is open; else a receiver the holder already
        faces (within ``AIMED``) whose lane is not clearly shut (turning elsewhere costs more
        time than the takers need); else, once even the quickest pass needs all the time
        left before ``HOLD_SAFE``, the most open of those that can still be made in time.
        """
        if not options:
            return None
        best = max(options, key=lambda o: o.score)
        if best.margin >= self.open_lane:
            return best
        aimed = [o for o in options if o.turn < AIMED and o.margin >= LANE_PANIC]
        if aimed:
            return max(aimed, key=lambda o: o.margin)
        left = HOLD_SAFE - self.keeper.attacker.held / FRAME_RATE  # s before the referee takes the ball
        quickest = min(options, key=lambda o: o.turn)
        if quickest.turn / PASS_TURN_RATE + AIM_SLACK < left:
            return None  # there is still time to wait for a lane
        fits = [o for o in options if o.turn / PASS_TURN_RATE + AIM_SLACK <= left + LIMIT_SLACK]
        return max(fits, key=lambda o: o.margin) if fits else quickest


class PanicBallState(SmartPassing):
    """Opponent on top of us (4.3.2.3): pass through any lane not clearly shut, else KeepAway."""

    def __init__(self, keeper: Keeper) -> None:
        super().__init__(keeper, "PanicBallState", open_lane=LANE_PANIC)


class ExpectBallFromTeammate(Skill):
    """Run to where a pass should land (4.4.3); once the ball is seen, meet it (TrapBall).

    DONE after 2 s (``EXPECT_TIME``): by then the token has come, or the pass went elsewhere.
    """

    def __init__(self) -> None:
        super().__init__()
        self.go = GoTo("ToLanding")
        self.trap = TrapBall()
        self.subState = self.go
        self.landing = (0.0, 0.0)

    def beginAction(self) -> None:
        self.subState = self.go

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        if self.counter > EXPECT_TIME:
            return self.outState
        if percept.ball.seen and self.counter > 3:
            if math.hypot(*ball_velocity(percept)) < ROLLING and not nearest_to_ball(percept):
                return self.outState  # the ball is at rest nearer a teammate: the pass went to it
            self.subState = self.trap  # "pre-attacking": the ball is on its way
        if self.subState is self.trap:
            self.runSubState()
            return None
        self.go.target = self.landing
        self.runSubState()
        if not percept.ball.seen:  # sweep the head toward where the ball comes from
            command = self.frame.command
            command.head(0.6 * math.sin(self.counter / 4), -0.35)
        return None


class Supporter(Skill):
    """Position to receive (4.4.2), track ball and opponent, expect passes (4.4.3)."""

    def __init__(self, keeper: Keeper) -> None:
        super().__init__()
        self.keeper = keeper
        self.position = GoTo("SmartSupporter", face_target_beyond=RUN_BEYOND)
        self.expect = ExpectBallFromTeammate()
        self.expecting = False
        self.spot: Optional[tuple[float, float]] = None  # the open spot chosen last frame

    def expect_pass(self, x: float, y: float, heading: float) -> None:
        self.expect.landing = (x + PASS_DISTANCE * math.cos(heading), y + PASS_DISTANCE * math.sin(heading))
        self.expecting = True
        self.subState = self.expect

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        if self.keeper.holding:  # took the ball before the token came: keep it, the token follows
            hold_ball(self.frame.command)
            self.frame.command.walk(0.0, 0.0, 0.0)
            return None
        if self.expecting:
            if self.runSubState() is None:
                return None
            self.expecting = False
        ball = ball_point(percept)
        estimates = taker_estimates(percept, self.keeper.taker_count)
        opponent = min(estimates, key=lambda o: math.hypot(o.x - ball[0], o.y - ball[1]), default=None)
        me = (percept.pose.x, percept.pose.y)
        side = self.keeper.side()
        takers = [(o.x, o.y) for o in estimates]
        if self.keeper.taker_count < 2 or not takers:
            # One taker (2 v 1), or none known: the seed's positioning as it stands.
            self.spot = None
            self.position.target = support_position(ball, (opponent.x, opponent.y) if opponent else None,
                                                    self.keeper.region, me, side)
        else:
            # Two takers (3 v 2): right-triangle spots checked for a lane clear of both as they
            # come at the ball (marking a far taker, the seed's choice, kept lanes shut: 10 seeds
            # x 300 s, 11.4 -> 11.9 s without it; judging lanes against the coming takers: 12.8 s).
            mates = [(t.x, t.y) for t in known_teammates(percept)
                     if math.hypot(t.x - ball[0], t.y - ball[1]) > 0.5]  # the other supporters
            self.spot = open_position(ball, takers, me, mates, self.keeper.region, self.spot, side,
                                      facing=self.keeper.last_passer)
            self.position.target = self.spot
        self.subState = self.position
        self.runSubState()
        self.frame.command.mouth(0.0)  # a supporter's open mouth would grab a ball it walks into
        phase = self.counter % LOOK_OPPONENT_EVERY
        if opponent is not None and phase < LOOK_OPPONENT_FOR:
            command = self.frame.command
            command.head(wrap_angle(opponent.heading), -0.25)  # glance at the opponent
        elif percept.ball.confidence > 0.3:
            look_at_ball(self.frame.command, percept)  # HelpTrackingBall (4.4.4)
        return None


class Keeper(Skill):
    """A keepaway keeper: the token decides its role each frame."""

    def __init__(self, info: RobotInfo) -> None:
        super().__init__()
        self.number = info.number
        self.region = info.region or 3.0
        self.keepers = [n for n in range(1, info.team_size + 1)]
        self.taker_count = max(1, info.team_size - 1)  # the keepaway tasks: 2 v 1 and 3 v 2 (issue 6)
        self.token = TokenAgent.starting(self.number, first_holder=self.keepers[0])
        self.attacker = Attacker(self)
        self.supporter = Supporter(self)
        self.sense = HoldSense()
        self.holding = False  # this frame's HoldSense answer
        self._near_loose = 0
        self._passed_at = -AFTER_PASS  # frame of this robot's last pass
        self.last_passer: Optional[tuple[float, float]] = None  # where the last pass heard of came from
        self._attacker_since = 0  # frame this robot last became attacker
        self._was_attacker = self.token.attacker
        self._last_pose: Optional[tuple[float, float]] = None
        self._reset_at = -RESET_HANDOVER  # frame of the last episode reset seen
        self._say_reset = 0  # frames left to announce it

    @property
    def role(self) -> str:
        """"attacker" while this robot holds the token, else "supporter"."""
        return "attacker" if self.token.attacker else "supporter"

    def side(self) -> int:
        """Which of the two supporting spots this robot takes (spreads two supporters)."""
        return self.number % 2

    def pass_to(self, receiver: int) -> None:
        """The pass is away: tell the receiver where to expect it and give it the token."""
        pose = self.frame.percept.pose
        self.frame.command.say({EXPECT: [receiver, round(pose.x, 2), round(pose.y, 2), round(pose.theta, 2)]})
        self.token.give(receiver)
        self._passed_at = self.frame.percept.frame
        self.last_passer = (pose.x, pose.y)

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        self.holding = self.sense.update(percept)
        token = self.token
        for sender, payload in token_messages(percept.radio):
            token.receive(sender, payload)
        for message in percept.radio:
            self._expect(message.payload)
        now = percept.frame
        pose = percept.pose
        if self._last_pose is not None and math.hypot(pose.x - self._last_pose[0],
                                                      pose.y - self._last_pose[1]) > RESET_JUMP:
            self._reset_at = now  # carried back to the start: a new episode
            self._say_reset = RESET_SAY  # a teammate left standing near its start cannot tell
        self._last_pose = (pose.x, pose.y)
        first = self.keepers[0]
        if (token.attacker and now - self._reset_at < RESET_HANDOVER and self.number != first
                and not self.holding):
            token.give(first)  # the first keeper starts at the ball
        if token.attacker and not self._was_attacker:
            self._attacker_since = now
        self._was_attacker = token.attacker
        if token.attacker:
            self.supporter.expecting = False  # an expected pass, if any, is ours to handle now
            self.subState = self.attacker
            settled = now - self._attacker_since >= KEEP_TOKEN
            if settled and token.requests and not self.holding and self.attacker.subState in (
                    self.attacker.fetch, self.attacker.trap):
                mine = self._reach(percept, (percept.pose.x, percept.pose.y))
                faster = [t.number for t in known_teammates(percept) if t.number in token.requests
                          and self._reach(percept, (t.x, t.y)) + REACH_MARGIN < mine]
                if faster:
                    token.give(min(faster))
                    self.subState = self.supporter
        else:
            self.subState = self.supporter
            self._maybe_request(percept)
        self.runSubState()
        command = self.frame.command
        if self._say_reset > 0:
            self._say_reset -= 1
            try:
                command.say({RESET: 1})
            except ValueError:
                pass  # radio full this frame: said again next frame
        for payload in token.tick():
            try:
                command.say(payload)
            except ValueError:
                break  # radio full this frame; the protocol re-sends
        return None

    def _expect(self, payload: Any) -> None:
        now = self.frame.percept.frame
        if isinstance(payload, dict) and RESET in payload and now - self._reset_at > RESET_HANDOVER:
            self._reset_at = now  # a teammate saw the episode reset
        if isinstance(payload, dict) and EXPECT in payload:
            try:
                to, x, y, heading = payload[EXPECT]
            except (TypeError, ValueError):
                return
            self.last_passer = (float(x), float(y))  # the receiver will face back toward here
            if to == self.number:
                self.supporter.expect_pass(float(x), float(y), float(heading))

    @staticmethod
    def _reach(percept: Percept, me: tuple[float, float]) -> float:
        """Frames a keeper at ``me`` needs to get the ball, by this robot's world model."""
        return reach_frames(me, ball_point(percept), ball_velocity(percept))

    def _maybe_request(self, percept: Percept) -> None:
        """Ask for the token while this robot would reach the loose ball first, by a margin."""
        if percept.ball.confidence < 0.4 or percept.frame - self._passed_at < AFTER_PASS:
            self._near_loose = 0  # unsure, or our own pass is on its way: do not ask for it back
            return
        mine = self._reach(percept, (percept.pose.x, percept.pose.y))
        first = all(mine + REACH_MARGIN < self._reach(percept, (t.x, t.y)) for t in known_teammates(percept))
        self._near_loose = self._near_loose + 1 if first else 0
        if self._near_loose >= REQUEST_FRAMES:
            self.token.request()

