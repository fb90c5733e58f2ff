"""rUNSWift: the 2004 report's action-based team (seed 001) for a whole match.

- The goalie (each team's first robot) is the seed's goalie of 3.3.5
  (``skills.goalkeeping.Goalie``): it guards its line and attacks a ball nearer than 0.30 m,
  going back once it is farther than 0.70 m.
- The field players share two roles (4.2): one **attacker**, who handles the ball, and
  **supporters**. The role switching (4.4.1) goes by who would reach the ball first (the
  world model's teammates, shared by radio), with a margin before a robot gives the ball
  up, so roles do not flicker (the seed's hysteresis, 3.3.5, on the role).
- The attacker gets the ball under its chin with RunToGrabBall (4.3.1.3: hover, approach,
  grab once it is 13.5 cm off and lined up for 3 frames) and shoots with TurnKick (4.3.1.6
  and 4.3.1.8: turn holding the ball until the forward or a side kick points at the goal,
  fire at a good step), the two pipelined (3.3.7). It aims at the side of the goal the
  keeper it sees leaves open, and fires before the league's 3 s hold limit.
- Supporters position themselves (4.4.2): one between the ball and its own goal, outside
  its penalty area (an illegal defender is off the field for 30 s), the other beside and
  ahead of the ball for the rebound; both face the ball, head on it.
- No field player goes into its own penalty area: a ball in or near it is the goalie's, and a
  field player that finds itself inside (pushed, or cutting a corner) walks straight out.
"""

from __future__ import annotations

import math
from typing import Optional

from actionkit import Action, Band, Decision
from skills.chase import FindBall, look_at_ball
from skills.contract import FRAME_RATE, HOLD_LIMIT, Percept
from skills.goalkeeping import Goalie
from skills.kick import SHOTS, TurnKick
from skills.positioning import GoToPose, wrap_angle
from skills.robot import RobotInfo
from skills.runtograb import RunToGrabBall
from skills.skill import Skill

BALL_KNOWN = 0.3  # ball confidence under which a field player looks for the ball
ROLE_MARGIN = 0.35  # m: the attacker keeps the ball until a teammate is this much nearer (ours)
TURN_COST = 0.12  # m a radian: reaching a ball behind costs a turn (ours)
SHOOT_BY = HOLD_LIMIT - 0.5  # s after the grab began: fire whatever the aim (the ball is held from
# some frames into GrabBall, the mouth being shut before; the kick needs a few frames to let go; ours)
AIM_INSET = 0.12  # m inside a post: where a shot past the keeper is aimed (ours)
DEFEND_SHARE = 0.35  # of the way from its own goal to the ball: the defender's spot (4.4.2, ours)
AREA_CLEAR = 0.25  # m outside its own penalty area, at least, for a field player's spot (ours)
SELF_AREA_MARGIN = 0.12  # m: a field player this near its own penalty area steps out (ours)
SUPPORT_AHEAD = 0.6  # m goalward of the ball: the rebound supporter's spot ...
SUPPORT_SIDE = 0.7  # m across from the ball, toward the field's middle (ours)


class Shoot(TurnKick):
    """TurnKick at the goal (4.3.1.6), fired at once ``SHOOT_BY`` after the grab began."""

    def __init__(self, info: RobotInfo) -> None:
        super().__init__(self.aim, kicks=SHOTS, name="Shoot")
        self.goal_x = info.attack_direction * info.field_length / 2
        self.post = info.goal_width / 2 - AIM_INSET
        self.grabbed_at = 0  # the frame the grab that got this ball began (set by the Attacker)

    def aim(self, percept: Percept) -> tuple[float, float]:
        """The goal's side the keeper leaves open (the centre if no keeper is seen)."""
        keeper = min((o for o in percept.opponents if o.confidence > BALL_KNOWN),
                     key=lambda o: abs(o.x - self.goal_x) + abs(o.y), default=None)
        if keeper is None or abs(keeper.x - self.goal_x) > 0.6:
            return self.goal_x, 0.0
        return self.goal_x, -self.post if keeper.y > 0 else self.post

    def decideNextAction(self) -> Decision:
        late = self.frame.percept.frame - self.grabbed_at >= SHOOT_BY * FRAME_RATE
        if not self.fired_at and self.kick is not None and late:
            self.frame.command.special_action(self.kick)  # late: the hold limit is near
            self.fired_at = self.counter
            return None
        return super().decideNextAction()


class Attacker(Skill):
    """Handle the ball (4.2.1): RunToGrabBall >> Shoot, again and again."""

    def __init__(self, info: RobotInfo) -> None:
        super().__init__()
        self.info = info
        self.fetch = RunToGrabBall(info.field_length, info.field_width)
        self.shoot = Shoot(info)
        self.play = self.fetch >> self.shoot
        self.wait = GoToPose(0.0, 0.0, 0.0, name="WaitAtArea")
        self.subState = self.play

    def decideNextAction(self) -> None:
        percept = self.frame.percept
        bx, by = percept.ball.field_x, percept.ball.field_y
        if _in_own_area(self.info, bx, by) and not self.shoot.inRun:
            x, y = _outside_own_area(self.info, bx, by)
            self.wait.target = (x, y, math.atan2(by - y, bx - x))
            self.subState = self.wait  # the goalie's ball: wait at the area's edge
            self.runSubState()
            look_at_ball(self.frame.command, percept)
            return
        self.subState = self.play
        self.runSubState()  # a shot (or a failed grab) ends the run: the next frame starts again
        grab = self.fetch.grab
        if grab.inRun and grab.counter == 1 and self.fetch.tries == 0:  # a retry may hold it already
            self.shoot.grabbed_at = percept.frame


class Supporter(Skill):
    """Position for the team (4.4.2): ``defend`` between ball and own goal, else beside and ahead."""

    def __init__(self, info: RobotInfo) -> None:
        super().__init__()
        self.info = info
        self.defend = True
        self.go = GoToPose(0.0, 0.0, 0.0, name="Position")
        self.subState = self.go

    def decideNextAction(self) -> None:
        info, percept = self.info, self.frame.percept
        bx, by = percept.ball.field_x, percept.ball.field_y
        d = info.attack_direction
        half_l, half_w = info.field_length / 2 - 0.25, info.field_width / 2 - 0.25
        if self.defend:
            own_x = -d * info.field_length / 2
            x, y = own_x + DEFEND_SHARE * (bx - own_x), DEFEND_SHARE * by
        else:  # ahead of the ball, across toward the middle of the field
            x, y = bx + d * SUPPORT_AHEAD, by - math.copysign(SUPPORT_SIDE, by)
        x, y = max(-half_l, min(half_l, x)), max(-half_w, min(half_w, y))
        if _in_own_area(info, x, y, AREA_CLEAR):
            x, y = _outside_own_area(info, x, y)
        self.go.target = (x, y, math.atan2(by - y, bx - x))
        self.runSubState()
        look_at_ball(self.frame.command, percept)


class FieldPlayer(Skill):
    """Attacker or supporter by who reaches the ball first (4.4.1), FindBall while it is lost."""

    def __init__(self, info: RobotInfo) -> None:
        super().__init__()
        self.info = info
        self.find = FindBall()
        self.attacker = Attacker(info)
        self.supporter = Supporter(info)
        self.unsure = Band(lambda: self.frame.percept.ball.confidence, BALL_KNOWN / 2, BALL_KNOWN)
        self.subState = self.find

    def decideNextAction(self) -> None:
        percept = self.frame.percept
        pose = percept.pose
        holding = self.attacker.shoot.inRun  # the ball under the chin, being turned to the goal
        if _in_own_area(self.info, pose.x, pose.y, SELF_AREA_MARGIN) and not holding:
            self._step_out(percept)  # pushed in, or cutting a corner: out, the shortest way
            return
        if self.unsure():
            self.subState = self.find
            self.runSubState()
            return
        attacking = self.subState is self.attacker
        mine = _reach(pose.x, pose.y, pose.theta, percept) - (ROLE_MARGIN if attacking else 0.0)
        goalie = self.info.number - self.info.team_index  # each team's first robot
        mates = [t for t in percept.teammates if t.confidence > BALL_KNOWN and t.number != goalie]
        reach = {t.number: _reach(t.x, t.y, None, percept) for t in mates}
        first = min(mates, key=lambda t: reach[t.number], default=None)
        if first is None or mine <= reach[first.number] or (attacking and holding):
            self.subState = self.attacker  # first to the ball (a ball under the chin is never given up)
        else:
            self.subState = self.supporter
            # of the field players not attacking, the one nearest its own goal defends
            back = -self.info.attack_direction
            self.supporter.defend = all(pose.x * back >= t.x * back for t in mates if t is not first)
        self.runSubState()

    def _step_out(self, percept: Percept) -> None:
        """Walk out of its own penalty area (and its margin) by the nearest edge, not turning."""
        info, pose, command = self.info, percept.pose, self.frame.command
        goal_x = -info.attack_direction * info.field_length / 2
        out_x = info.penalty_depth + SELF_AREA_MARGIN + 0.05 - abs(pose.x - goal_x)  # to the front edge
        out_y = info.penalty_width / 2 + SELF_AREA_MARGIN + 0.05 - abs(pose.y)  # to a side edge
        if out_x <= out_y:
            dx, dy = info.attack_direction, 0.0
        else:
            dx, dy = 0.0, 1.0 if pose.y >= 0 else -1.0
        c, s = math.cos(pose.theta), math.sin(pose.theta)
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        limits = command.limits
        scale = min(limits.max_forward / max(abs(lx), 1e-6), limits.max_left / max(abs(ly), 1e-6))
        command.walk(scale * lx, scale * ly, 0.0)
        look_at_ball(command, percept)


def _reach(x: float, y: float, theta: Optional[float], percept: Percept) -> float:
    """A field player's way to the ball: the distance, and a turn if its heading is known."""
    bx, by = percept.ball.field_x, percept.ball.field_y
    d = math.hypot(bx - x, by - y)
    if theta is None:
        return d
    return d + TURN_COST * abs(wrap_angle(math.atan2(by - y, bx - x) - theta))


def _in_own_area(info: RobotInfo, x: float, y: float, margin: float = 0.0) -> bool:
    goal_x = -info.attack_direction * info.field_length / 2
    return abs(x - goal_x) < info.penalty_depth + margin and abs(y) < info.penalty_width / 2 + margin


def _outside_own_area(info: RobotInfo, x: float, y: float) -> tuple[float, float]:
    """The nearest point to (x, y) at least ``AREA_CLEAR`` in front of its own penalty area."""
    goal_x = -info.attack_direction * info.field_length / 2
    return goal_x + info.attack_direction * (info.penalty_depth + AREA_CLEAR), y


def make_root(info: RobotInfo) -> Action:
    """The seed's goalie for the team's first robot, a field player for every other."""
    return Goalie(info) if info.team_index == 0 else FieldPlayer(info)
