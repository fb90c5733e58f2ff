"""A keepaway keeper (seed 001, 4.2, 4.4.1): the token decides each frame whether it attacks or supports.

``Keeper`` is a robot's root. Each frame it reads the radio (the token protocol's messages
go to its :class:`~skills.keepaway.token.TokenAgent`), detects the referee's episode reset,
arbitrates the token, runs the role the token gives it (the holder is the
:class:`~skills.keepaway.attacker.Attacker`, everyone else a
:class:`~skills.keepaway.supporter.Supporter`) and writes the radio. Holding is judged by
``HoldSense`` (the chin, or a mouth *stopped* short of its command), takers by
``taker_estimates`` (the world model's fading duplicate tracks merged).

Token arbitration:

- passing announces ``{EXPECT: [receiver, x, y, heading]}`` and hands the token to the
  receiver the moment the tap fires; the passer is a supporter from then on;
- a supporter that would reach a loose ball first (meeting it on its roll,
  ``reach_frames``) by ``reach_margin`` requests the token; the attacker gives it up if it
  does not hold the ball, has had it ``keep_token`` frames, and agrees by its own world
  model. Reach time, not distance, and ``after_pass``, so a passer does not ask for its own
  pass back;
- after the referee's episode reset (this robot's pose jumps ``reset_jump``, or a teammate
  whose pose jumped says ``{RESET: 1}``) an attacker other than the first keeper, which
  starts at the ball, hands it the token.

The tuned values are :data:`KEEPER` (:class:`KeeperParams`), read when used, so a hot
reload of an edited value takes effect at once.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Optional

from actionkit import Decision

from ..contract import Percept
from ..radio_keys import RESET
from ..robot import RobotInfo
from ..skill import Skill
from .attacker import Attacker
from .common import HoldSense, ball_point, known_teammates
from .receive import ball_velocity, reach_frames
from .supporter import Supporter, expect_message, heard_expect
from .token import TokenAgent, token_messages

__all__ = ["KEEPER", "Keeper", "KeeperParams"]


@dataclass(frozen=True)
class KeeperParams:
    """When the token changes hands outside a pass (:class:`Keeper`)."""

    reach_margin: float = 10.0  # frames sooner at the loose ball than the attacker before the token
    # changes hands
    request_frames: int = 3  # frames that must hold before asking
    after_pass: int = 45  # frames after its own pass in which a passer does not ask for the token
    keep_token: int = 20  # frames a new attacker keeps the token before it may give it away (world
    # models lag the kick: for a moment the passer looks nearer its own pass)
    reset_jump: float = 0.5  # m: this robot's pose jumping this far in a frame is the referee's episode reset
    reset_say: int = 3  # frames a keeper that saw the reset says so ({RESET: 1}; a lost message is
    # likely re-sent)
    reset_handover: int = 30  # frames after a reset in which an attacker other than the first keeper
    # hands the token to it (it starts at the ball; tokens in flight at the reset land late)
    request_confidence: float = 0.4  # ball confidence under which a supporter does not ask for the token
    # (0f65ae1)
    default_region: float = 3.0  # m: the keepaway tasks' square (sim.task.KEEPAWAY_REGION), for a robot
    # told no region


KEEPER = KeeperParams()


class Keeper(Skill):
    """A keepaway keeper: the token decides its role each frame."""

    def __init__(self, info: RobotInfo) -> None:
        super().__init__()
        self.number = info.number
        self.region = info.region or KEEPER.default_region
        self.keepers = [n for n in range(1, info.team_size + 1)]
        self.taker_count = max(1, info.team_size - 1)  # the keepaway tasks: 2 v 1 and 3 v 2 (issue 6)
        self.token = TokenAgent.starting(self.number, first_holder=self.keepers[0])
        self.attacker = Attacker(self)
        self.supporter = Supporter(self)
        self.sense = HoldSense()
        self.holding = False  # this frame's HoldSense answer
        self._near_loose = 0
        self._passed_at = -KEEPER.after_pass  # frame of this robot's last pass
        self.last_passer: Optional[tuple[float, float]] = None  # where the last pass heard of came from
        self._attacker_since = 0  # frame this robot last became attacker
        self._was_attacker = self.token.attacker
        self._last_pose: Optional[tuple[float, float]] = None
        self._reset_at = -KEEPER.reset_handover  # frame of the last episode reset seen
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
        self.frame.command.say(expect_message(receiver, pose))
        self.token.give(receiver)
        self._passed_at = self.frame.percept.frame
        self.last_passer = (pose.x, pose.y)

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        self.holding = self.sense.update(percept)
        self._read_radio(percept)
        self._detect_reset(percept)
        self._arbitrate_token(percept)
        self._pick_role()
        self.runSubState()
        self._write_radio()
        return None

    # ----- the steps of a frame, in order ------------------------------------------------
    def _read_radio(self, percept: Percept) -> None:
        """Token messages to the TokenAgent first, then resets and expected passes heard of."""
        token = self.token
        for sender, payload in token_messages(percept.radio):
            token.receive(sender, payload)
        now = percept.frame
        for message in percept.radio:
            self._hear(message.payload, now)

    def _hear(self, payload: Any, now: int) -> None:
        if isinstance(payload, dict) and RESET in payload and now - self._reset_at > KEEPER.reset_handover:
            self._reset_at = now  # a teammate saw the episode reset
        heard = heard_expect(payload)
        if heard is not None:
            to, x, y, heading = heard
            self.last_passer = (x, y)  # the receiver will face back toward here
            if to == self.number:
                self.supporter.expect_pass(x, y, heading)

    def _detect_reset(self, percept: Percept) -> None:
        """A pose jump of ``reset_jump`` is the referee carrying this robot back: a new episode."""
        pose = percept.pose
        last = self._last_pose
        if last is not None and math.hypot(pose.x - last[0], pose.y - last[1]) > KEEPER.reset_jump:
            self._reset_at = percept.frame  # carried back to the start: a new episode
            self._say_reset = KEEPER.reset_say  # a teammate left standing near its start cannot tell
        self._last_pose = (pose.x, pose.y)

    def _arbitrate_token(self, percept: Percept) -> None:
        """Hand the token on after a reset or to a faster requester; as a supporter, maybe ask for it."""
        token = self.token
        now = percept.frame
        first = self.keepers[0]
        if (token.attacker and now - self._reset_at < KEEPER.reset_handover and self.number != first
                and not self.holding):
            token.give(first)  # the first keeper starts at the ball
        if token.attacker and not self._was_attacker:
            self._attacker_since = now
        self._was_attacker = token.attacker
        if not token.attacker:
            self._maybe_request(percept)
            return
        self.supporter.expecting = False  # an expected pass, if any, is ours to handle now
        faster = self._faster_requesters(percept)
        if faster:
            token.give(min(faster))

    def _pick_role(self) -> None:
        """The token holder attacks, everyone else supports."""
        self.subState = self.attacker if self.token.attacker else self.supporter

    def _write_radio(self) -> None:
        """Announce a reset seen, then whatever the token protocol has to send."""
        command = self.frame.command
        if self._say_reset > 0:
            self._say_reset -= 1
            try:
                command.say({RESET: 1})
            except ValueError:
                pass  # radio full this frame: said again next frame
        for payload in self.token.tick():
            try:
                command.say(payload)
            except ValueError:
                break  # radio full this frame; the protocol re-sends

    # ----- token arbitration ----------------------------------------------------------
    @staticmethod
    def _reach(percept: Percept, me: tuple[float, float]) -> float:
        """Frames a keeper at ``me`` needs to get the ball, by this robot's world model."""
        return reach_frames(me, ball_point(percept), ball_velocity(percept))

    def _faster_requesters(self, percept: Percept) -> list[int]:
        """Teammates asking for the token that would reach the loose ball ``reach_margin`` frames
        sooner, once this attacker has had the token ``keep_token`` frames and is only fetching."""
        token = self.token
        settled = percept.frame - self._attacker_since >= KEEPER.keep_token
        if not (settled and token.requests and not self.holding and self.attacker.subState in (
                self.attacker.fetch, self.attacker.trap)):
            return []
        mine = self._reach(percept, (percept.pose.x, percept.pose.y))
        return [t.number for t in known_teammates(percept) if t.number in token.requests
                and self._reach(percept, (t.x, t.y)) + KEEPER.reach_margin < mine]

    def _maybe_request(self, percept: Percept) -> None:
        """Ask for the token while this robot would reach the loose ball first, by a margin."""
        p = KEEPER
        if percept.ball.confidence < p.request_confidence or percept.frame - self._passed_at < p.after_pass:
            self._near_loose = 0  # unsure, or our own pass is on its way: do not ask for it back
            return
        mine = self._reach(percept, (percept.pose.x, percept.pose.y))
        first = all(mine + p.reach_margin < self._reach(percept, (t.x, t.y))
                    for t in known_teammates(percept))
        self._near_loose = self._near_loose + 1 if first else 0
        if self._near_loose >= p.request_frames:
            self.token.request()
