"""NimbRo's soccer behaviours and tactics (seed 002, VII and VIII) as reactive layers, for a match.

Three layers on :mod:`actionkit.reactive`, at NimbRo's rates' ratios on our 30 Hz frame
(83.3 / 41.7 / 20.8 Hz there: every frame, every 2nd, every 4th here):

- **body** (every frame): :class:`Gait` walks at the soccer layer's ``gait_target``,
  :class:`KickMotion` fires the ``kick`` it asks for, :class:`Gaze` (VII.7) keeps the head
  on the ball, or sweeps for it.
- **soccer** (every 2nd frame, VII.1-8): :class:`SearchBall`, :class:`WalkToBall` (VII.2),
  :class:`PositionBehindBall` (VII.3), :class:`KickBall` (VII.4), :class:`DribbleBall`
  (VII.5, which inhibits kicking), ``AvoidObstacle`` and ``Sidestep`` (VII.6, from
  :mod:`skills.reactive`), :class:`Goalkeeping` (VII.8), over a ``Stand`` they all inhibit.
  :class:`LeaveOwnArea` (ours: the match referee's illegal-defender rule) inhibits them all.
- **tactics** (every 4th frame, VIII): :class:`RoleAssignment` negotiates roles by ball-control
  claims (:mod:`skills.roles`) and configures the soccer layer through abstract actuators:
  ``role`` (offensive, defensive, goalie) and ``ball_target`` (the opponent goal's open side
  for an attacker, its own goal for a defender, VII). NimbRo played two field players: while
  one claims the ball the other defends. With three, only the non-claimer nearer its own goal
  defends and the other attacks as well (ours: over six games of 2 x 120 s against the
  chasers, seeds 300-302, the third player positioned ahead of the ball made 0.0 goals a
  game, attacking +1.8).

The sensors (:func:`soccer_sensors`) are the world model's ball, pose and obstacles in
field and robot coordinates, and the game geometry. An ERS-7 kicks with both front legs
(the forward kick), so VII.3's choice of kicking leg becomes the choice of the side the
robot goes round the ball on, made as NimbRo makes it: from the side of the ball-to-target
line it approaches from, and only while it is farther from that line than a threshold.
The seed gives the structure, not the numbers: distances, angles and times are ours.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any, Optional

from actionkit import Behaviour, Frame, Layer, Stack

from .chase import SCAN_PAN, SCAN_PERIOD, SCAN_TILT, TURN_ADJUSTMENT, head_at, walk_to_ball
from .contract import FRAME_RATE, Command, Percept, RobotLimits
from .goalkeeping import GOAL_LINE_OFFSET
from .kick import good_step
from .positioning import wrap_angle
from .reactive import AvoidObstacle, Gait, Sidestep, Stand
from .robot import RobotInfo
from .roles import BallControl, positioning_utility

__all__ = [
    "BEHIND_DISTANCE", "DEFEND_DISTANCE", "DribbleBall", "Gaze", "Goalkeeping", "KickBall", "KickMotion",
    "LeaveOwnArea", "PositionBehindBall", "RoleAssignment", "SearchBall", "WalkToBall", "nimbro_stack",
    "soccer_actuators", "soccer_sensors",
]

SOCCER_PERIOD = 2  # base frames a soccer-layer step (41.7 of 83.3 Hz)
TACTICS_PERIOD = 4  # base frames a tactics step (20.8 of 83.3 Hz)
BALL_SURE, BALL_UNSURE = 0.5, 0.1  # ball confidence: fully known / lost (ours)
WALK_FAR = 1.2  # m: walking to the ball is fully active beyond this, off within WALK_NEAR (ours)
WALK_NEAR = 0.8
OWN_GOAL_NEAR = 1.0  # m of its own goal line: no walking to the ball there (VII.2; ours)
BEHIND_DISTANCE = 0.24  # m: body centre behind the ball on the ball-to-target line: the ball at the paws
DEFEND_DISTANCE = 1.0  # m from the ball toward its own goal: the defender's spot (VII, Fig. 6; ours)
ROTATE_FAR = 0.6  # m from the spot: face the spot beyond, the ball-target within ALIGN_NEAR (VII.3)
ALIGN_NEAR = 0.15
ROUND_OFFSET = 0.30  # m beside the ball: the waypoint when the ball lies between robot and spot
SIDE_LOCK = 0.25  # m from the ball-to-target line: the side is decided only beyond this (VII.3)
KICK_AIM = 0.25  # rad off the ball-target: "reached with a certain precision" (VII.4; ours)
KICK_REACH = 0.27  # m from the body centre, and KICK_HEADING rad: the ball is at the paws
KICK_HEADING = 0.22
CONTESTED_AIM = 0.9  # rad off the ball-target: a kick at the paws with an opponent within ...
CONTESTED_DISTANCE = 0.45  # m (ours)
KICK_CREEP = 0.04  # m/s forward while waiting for a good step to kick at (ours)
DRIBBLE_AFTER = 4.0  # s of positioning without a kick: dribble instead (VII.5 "for a longer time")
DRIBBLE_TIME = 2.0  # s a dribble lasts (VII.5 "for some time"); also after a kick-off
DRIBBLE_CLOSE = 0.35  # m: near, align the ball by lateral motion; far, steer at it (VII.5)
AREA_MARGIN = 0.12  # m: a field player this near its own penalty area steps out (ours)
BALL_AREA_MARGIN = 0.05  # m: a ball this near its own penalty area is the goalie's (ours)
AVOID_REACH, AVOID_FULL = 0.45, 0.30  # m: obstacle avoidance in a game, short of a ball fight (ours)
GAZE_LOWEST = -0.95  # rad of head tilt: an ERS-7's chin and mouth hide a ball right below a head
# pushed lower than -1.0 rad (sim.ers7.CHIN_BLIND_TILT); above it the ball at the paws is in view
SPOT_MARGIN = 0.12  # m inside the field's lines: a spot a robot's body can reach (ours)
KICK = "forward_kick"


# ----- sensors and actuators ------------------------------------------------------------------
def soccer_sensors(info: RobotInfo) -> Any:
    """The body layer's sensors from the frame's Percept (a function for ``ReactiveAction``)."""
    d = info.attack_direction
    geometry = {"attack": d, "half_length": info.field_length / 2, "half_width": info.field_width / 2,
                "goal_half": info.goal_width / 2, "area_depth": info.penalty_depth,
                "area_half": info.penalty_width / 2, "goalie": info.team_index == 0,
                "goalie_number": info.number - info.team_index}
    goal_x = d * info.field_length / 2

    def sensors(frame: Frame) -> dict[str, Any]:
        p: Percept = frame.percept
        ball, pose = p.ball, p.pose
        nearest = (math.inf, 0.0)
        keeper = None  # the opponent nearest the middle of the goal it guards
        for r in p.opponents:
            if r.confidence >= 0.3:
                if r.distance < nearest[0]:
                    nearest = (r.distance, r.heading)
                if abs(r.x - goal_x) < 0.6 and (keeper is None or abs(r.y) < abs(keeper[1])):
                    keeper = (r.x, r.y)
        opponent = nearest[0]
        for r in p.teammates:
            if r.confidence >= 0.3 and r.distance < nearest[0]:
                nearest = (r.distance, r.heading)
        mates = tuple((r.number, r.x, r.y) for r in p.teammates if r.confidence >= 0.3)
        return {**geometry, "frame": p.frame, "mates": mates, "ball_confidence": ball.confidence,
                "ball_distance": ball.distance, "ball_heading": ball.heading,
                "ball_x": ball.field_x, "ball_y": ball.field_y,
                "x": pose.x, "y": pose.y, "theta": pose.theta, "fallen": p.fallen, "special": p.special,
                "step_phase": p.step_phase, "obstacle_distance": nearest[0], "obstacle_heading": nearest[1],
                "opponent_distance": opponent, "keeper": keeper}

    return sensors


def soccer_actuators(frame: Frame, output: Mapping[str, Any]) -> None:
    """The body layer's output into the Command: ``walk``, ``head`` and a ``special`` kick."""
    command: Command = frame.command
    walk, head, special = output.get("walk"), output.get("head"), output.get("special")
    if walk is not None:
        command.walk(*walk)
    if head is not None:
        command.head(*head)
    if special:
        command.special_action(special)


def _ball_target(s: Mapping[str, Any]) -> tuple[float, float]:
    """The tactics layer's ``ball_target``, the opponent goal's centre until it writes one."""
    target: Optional[tuple[float, float]] = s.get("ball_target")
    return target if target is not None else (s["attack"] * s["half_length"], 0.0)


def _ramp(x: float, zero: float, one: float) -> float:
    t = (x - zero) / (one - zero)
    return 0.0 if t <= 0.0 else 1.0 if t >= 1.0 else t


def _to_robot(s: Mapping[str, Any], x: float, y: float) -> tuple[float, float]:
    """Field point -> this robot's frame (forward, left)."""
    c, sn = math.cos(s["theta"]), math.sin(s["theta"])
    dx, dy = x - s["x"], y - s["y"]
    return c * dx + sn * dy, -sn * dx + c * dy


def _in_own_area(s: Mapping[str, Any], x: float, y: float, margin: float) -> bool:
    own_x = -s["attack"] * s["half_length"]
    return bool(abs(x - own_x) < s["area_depth"] + margin and abs(y) < s["area_half"] + margin)


def _behind(bx: float, by: float, tx: float, ty: float, distance: float) -> tuple[float, float, float, float]:
    """The point ``distance`` behind the ball (bx, by) on the line from the target (tx, ty), and the
    unit direction ball -> target."""
    ux, uy = tx - bx, ty - by
    n = math.hypot(ux, uy) or 1.0
    ux, uy = ux / n, uy / n
    return bx - ux * distance, by - uy * distance, ux, uy


def _on_field(s: Mapping[str, Any], x: float, y: float) -> bool:
    return bool(abs(x) <= s["half_length"] - SPOT_MARGIN and abs(y) <= s["half_width"] - SPOT_MARGIN)


def _spot_on_field(s: Mapping[str, Any], bx: float, by: float, facing: float) -> tuple[float, float, float]:
    """A ball at a line has its spot behind it off the field: the spot ``BEHIND_DISTANCE`` from
    the ball turned the least way round it onto the field, the kick then along the line; of two
    turns alike, the one kicking more toward the opponent goal, then away from the middle (ours)."""
    best: Optional[tuple[float, float, float, float]] = None
    for k in range(1, 13):
        for sign in (1.0, -1.0):
            a = facing + sign * k * math.pi / 12
            x, y = bx - BEHIND_DISTANCE * math.cos(a), by - BEHIND_DISTANCE * math.sin(a)
            if _on_field(s, x, y):
                score = s["attack"] * math.cos(a) + 0.5 * math.copysign(1.0, by) * math.sin(a)
                if best is None or score > best[3]:
                    best = (x, y, a, score)
        if best is not None:
            return best[0], best[1], best[2]
    return bx, by, facing


def _walk_to(s: Mapping[str, Any], x: float, y: float, facing: float, limits: RobotLimits,
             far: float = ROTATE_FAR, near: float = ALIGN_NEAR) -> tuple[float, float, float]:
    """VII.3's walk to a spot: face the spot while far, turn to ``facing`` when near,
    interpolated between; omnidirectional steps toward the spot, slowing on arrival."""
    lx, ly = _to_robot(s, x, y)
    distance = math.hypot(lx, ly)
    to_spot = math.atan2(ly, lx) if distance > 1e-6 else 0.0
    to_facing = wrap_angle(facing - s["theta"])
    w = _ramp(distance, near, far)  # 1: far (face the spot), 0: near (face the target)
    turn = TURN_ADJUSTMENT * (w * to_spot + (1.0 - w) * to_facing)
    turn = max(-limits.max_turn, min(limits.max_turn, turn))
    if distance < 1e-6:
        return 0.0, 0.0, turn
    speed = min(1.0, distance / 0.3)
    forward = limits.max_forward * speed * lx / distance
    left = limits.max_left * speed * ly / distance
    return (max(-limits.max_backward, forward), left, turn)


# ----- body layer ---------------------------------------------------------------------------
class KickMotion(Behaviour):
    """Body layer: fire the kick the soccer layer asks for, once a request, at a good walk step
    (seed 001 4.3.1.8: an ERS-7 kick fired off its good steps is weak and wild; the soccer layer
    keeps the robot stepping meanwhile). Its ``kick`` actuator is (kick name, the frame asked):
    an abstract actuator keeps its value between writes (R8), so a request is only good until
    the soccer layer's next step."""

    def __init__(self) -> None:
        super().__init__()
        self.fired = -1

    def activation(self) -> float:
        s = self.sensors
        kick = s.get("kick")
        if kick is None or kick[1] == self.fired or s["frame"] - kick[1] >= SOCCER_PERIOD:
            return 0.0
        return 1.0 if good_step(kick[0], False, s["step_phase"]) else 0.0

    def execute(self) -> None:
        name, self.fired = self.sensors["kick"]
        self.write("special", name)


class Gaze(Behaviour):
    """VII.7, gaze control: the head on the ball while it is known (tilted no lower than
    ``GAZE_LOWEST``, so a ball at the paws stays in view), else sweeping for it."""

    def __init__(self, limits: RobotLimits) -> None:
        super().__init__()
        self.limits = limits

    def execute(self) -> None:
        s, limits = self.sensors, self.limits
        if s["ball_confidence"] >= BALL_UNSURE:
            d, h = s["ball_distance"], s["ball_heading"]
            pan, tilt = head_at(d * math.cos(h), d * math.sin(h), limits)
            self.write("head", (pan, tilt if tilt > GAZE_LOWEST else GAZE_LOWEST))
        else:
            phase = 2 * math.pi * s["frame"] / (SCAN_PERIOD * FRAME_RATE)
            self.write("head", (SCAN_PAN * math.sin(phase), SCAN_TILT))


# ----- soccer layer -------------------------------------------------------------------------
class SearchBall(Behaviour):
    """VII.1: the ball lost, turn on the spot to find it (the head sweeps, VII.7)."""

    def __init__(self, limits: RobotLimits) -> None:
        super().__init__()
        self.turn = 0.6 * limits.max_turn

    def activation(self) -> float:
        if self.sensors.get("role") == "goalie":
            return 0.0  # a goalkeeper that lost the ball stands between the goals (VII.8)
        return 1.0 - _ramp(self.sensors["ball_confidence"], BALL_UNSURE, BALL_SURE)

    def execute(self) -> None:
        self.write("gait_target", (0.0, 0.0, self.turn))


class WalkToBall(Behaviour):
    """VII.2: keep close to a far ball (not near its own goal, nor for the goalkeeper)."""

    def __init__(self, limits: RobotLimits) -> None:
        super().__init__()
        self.max_forward = limits.max_forward

    def activation(self) -> float:
        s = self.sensors
        if s.get("role") != "offensive":
            return 0.0
        own_x = -s["attack"] * s["half_length"]
        if abs(s["x"] - own_x) < OWN_GOAL_NEAR:
            return 0.0
        known = _ramp(s["ball_confidence"], BALL_UNSURE, BALL_SURE)
        return known * _ramp(s["ball_distance"], WALK_NEAR, WALK_FAR)

    def execute(self) -> None:
        s = self.sensors
        self.write("gait_target", walk_to_ball(s["ball_heading"], s["ball_distance"], self.max_forward))


class PositionBehindBall(Behaviour):
    """VII.3: go to the spot behind the ball on the ball-to-target line (a defender: between ball
    and own goal, facing the ball), round the ball on the chosen side if it is in the way; a
    spot off the field (a ball at a line) turns round the ball onto it (``_spot_on_field``)."""

    def __init__(self, limits: RobotLimits) -> None:
        super().__init__()
        self.limits = limits
        self.side = 1.0
        self.positioning_steps = 0  # steps active without a kick: DribbleBall reads it

    def spot(self) -> tuple[float, float, float]:
        """(x, y, facing) of the target pose now."""
        s = self.sensors
        bx, by = s["ball_x"], s["ball_y"]
        tx, ty = _ball_target(s)
        role = s.get("role")
        if role == "defensive":  # toward its own goal: "behind" the ball by -DEFEND_DISTANCE
            x, y, _, _ = _behind(bx, by, tx, ty, -DEFEND_DISTANCE)
            facing = math.atan2(by - y, bx - x)
        else:
            x, y, ux, uy = _behind(bx, by, tx, ty, BEHIND_DISTANCE)
            facing = math.atan2(uy, ux)
            if not _on_field(s, x, y):
                x, y, facing = _spot_on_field(s, bx, by, facing)
        if not s["goalie"] and _in_own_area(s, x, y, AREA_MARGIN + 0.05):  # stay outside (ours)
            own_x = -s["attack"] * s["half_length"]
            x = own_x + s["attack"] * (s["area_depth"] + AREA_MARGIN + 0.1)
        return x, y, facing

    def activation(self) -> float:
        s = self.sensors
        if s.get("role") == "goalie" or (not s["goalie"] and _in_own_area(s, s["ball_x"], s["ball_y"],
                                                                       BALL_AREA_MARGIN)):
            return 0.0
        return _ramp(s["ball_confidence"], BALL_UNSURE, BALL_SURE)

    def execute(self) -> None:
        s = self.sensors
        x, y, facing = self.spot()
        self.positioning_steps += 1
        bx, by = s["ball_x"], s["ball_y"]
        if s.get("role") == "offensive":
            # the side of the ball-to-target line the robot is on, decided only when clearly on one
            lx, ly = math.cos(facing), math.sin(facing)
            across = (s["x"] - bx) * -ly + (s["y"] - by) * lx
            if abs(across) > SIDE_LOCK:
                self.side = 1.0 if across > 0 else -1.0
            along = (s["x"] - bx) * lx + (s["y"] - by) * ly
            if along > -0.05 and math.hypot(s["x"] - bx, s["y"] - by) < 0.8:  # the ball is in the way
                x = bx - self.side * ly * ROUND_OFFSET - lx * 0.1
                y = by + self.side * lx * ROUND_OFFSET - ly * 0.1
        self.write("gait_target", _walk_to(s, x, y, facing, self.limits))

    def inhibited(self) -> None:
        self.positioning_steps = 0


class KickBall(Behaviour):
    """VII.4: at the spot behind the ball, aimed at the ball-target, stop and kick; the ball at
    the paws by chance, kick it if aimed roughly at the opponent goal: an attacker when an
    opponent contests the ball, a defender always (a clearance)."""

    def __init__(self, position: PositionBehindBall) -> None:
        super().__init__()
        self.position = position
        self.aim = 0.0  # rad from the heading to the target, as this step's activation found it

    def _target(self) -> tuple[float, float]:
        s = self.sensors
        if s.get("role") == "offensive":
            return _ball_target(s)
        return s["attack"] * s["half_length"], 0.0

    def activation(self) -> float:
        s = self.sensors
        role = s.get("role")
        if role == "goalie" or s["ball_confidence"] < BALL_SURE or s["special"]:
            return 0.0
        if not (s["ball_distance"] < KICK_REACH and abs(s["ball_heading"]) < KICK_HEADING):
            return 0.0  # not at the paws
        tx, ty = self._target()
        self.aim = wrap_angle(math.atan2(ty - s["y"], tx - s["x"]) - s["theta"])  # execute() turns by it
        aim = abs(self.aim)
        if role == "offensive":
            if aim < KICK_AIM:
                return 1.0
            contested = s["opponent_distance"] < CONTESTED_DISTANCE
            return 1.0 if aim < CONTESTED_AIM and contested else 0.0  # beats losing the ball (ours)
        return 1.0 if aim < CONTESTED_AIM else 0.0

    def execute(self) -> None:
        s = self.sensors
        # creep on, so the walk phase reaches a good step, turning onto the target
        self.write("gait_target", (KICK_CREEP, 0.0, TURN_ADJUSTMENT * self.aim))
        self.write("kick", (KICK, s["frame"]))
        self.position.positioning_steps = 0


class DribbleBall(Behaviour):
    """VII.5: after positioning failed for ``DRIBBLE_AFTER`` (or at a kick-off), dribble toward
    the ball-target for ``DRIBBLE_TIME``: steer at the ball while far; near, centre it by lateral
    motion and turn to the target, faster the better aligned. Inhibits kicking."""

    def __init__(self, position: PositionBehindBall, limits: RobotLimits) -> None:
        super().__init__()
        self.position = position
        self.limits = limits
        self.left = 0  # steps of dribbling left

    def activation(self) -> float:
        s = self.sensors
        if s.get("role") != "offensive" or s["ball_confidence"] < BALL_UNSURE:
            self.left = 0
            return 0.0
        if self.left > 0:
            self.left -= 1
            return 1.0
        steps = FRAME_RATE / SOCCER_PERIOD
        if self.position.positioning_steps >= DRIBBLE_AFTER * steps or s.get("kickoff"):
            self.left = round(DRIBBLE_TIME * steps)
            self.position.positioning_steps = 0
            return 1.0
        return 0.0

    def execute(self) -> None:
        s, limits = self.sensors, self.limits
        tx, ty = _ball_target(s)
        d, h = s["ball_distance"], s["ball_heading"]
        if d > DRIBBLE_CLOSE:
            self.write("gait_target", walk_to_ball(h, d, limits.max_forward))
            return
        to_target = wrap_angle(math.atan2(ty - s["y"], tx - s["x"]) - s["theta"])
        align = max(0.0, math.cos(to_target))
        lateral = max(-limits.max_left, min(limits.max_left, 2.0 * d * math.sin(h)))
        turn = max(-limits.max_turn, min(limits.max_turn, TURN_ADJUSTMENT * to_target))
        self.write("gait_target", (limits.max_forward * align * align, lateral, turn))


class Goalkeeping(Behaviour):
    """VII.8: on its goal line between goal and ball (between the goals if the ball is lost),
    facing the field; active in the goalie role."""

    def __init__(self, limits: RobotLimits) -> None:
        super().__init__()
        self.limits = limits

    def activation(self) -> float:
        return 1.0 if self.sensors.get("role") == "goalie" else 0.0

    def execute(self) -> None:
        s = self.sensors
        a = s["attack"]
        x = -a * (s["half_length"] - GOAL_LINE_OFFSET)
        y = 0.0
        if s["ball_confidence"] >= BALL_UNSURE:
            gx = -a * s["half_length"]
            t = (x - gx) / (s["ball_x"] - gx) if abs(s["ball_x"] - gx) > 1e-6 else 0.0
            y = max(-s["goal_half"], min(s["goal_half"], t * s["ball_y"]))
        facing = 0.0 if a > 0 else math.pi
        self.write("gait_target", _walk_to(s, x, y, facing, self.limits, far=0.5, near=0.2))


class LeaveOwnArea(Behaviour):
    """Ours, for the match referee: a field player in (or at the edge of) its own penalty area
    steps straight out by the nearest edge; it inhibits every other soccer behaviour."""

    def __init__(self, limits: RobotLimits) -> None:
        super().__init__()
        self.limits = limits

    def activation(self) -> float:
        s = self.sensors
        if s["goalie"]:
            return 0.0  # the goalkeeper's own area
        return 1.0 if _in_own_area(s, s["x"], s["y"], AREA_MARGIN) else 0.0

    def execute(self) -> None:
        s, limits = self.sensors, self.limits
        own_x = -s["attack"] * s["half_length"]
        out_front = s["area_depth"] + AREA_MARGIN + 0.05 - abs(s["x"] - own_x)
        out_side = s["area_half"] + AREA_MARGIN + 0.05 - abs(s["y"])
        if out_front <= out_side:
            tx, ty = s["x"] + s["attack"] * out_front, s["y"]
        else:
            tx, ty = s["x"], s["y"] + (out_side if s["y"] >= 0 else -out_side)
        lx, ly = _to_robot(s, tx, ty)
        n = math.hypot(lx, ly) or 1.0
        self.write("gait_target", (limits.max_forward * lx / n, limits.max_left * ly / n, 0.0))


# ----- tactics ------------------------------------------------------------------------------
class RoleAssignment(Behaviour):
    """VIII.1: role negotiation by ball-control claims (``skills.roles.BallControl``), the
    positioning utility from the deviation from the spot behind the ball; writes ``role`` (the
    claim's, but a defender with another non-claiming field player nearer its own goal
    attacks: ours, for three field players) and ``ball_target`` (the opponent goal's side its
    keeper leaves open, or its own goal for a defender) and, the first ``DRIBBLE_TIME`` after
    a kick-off, ``kickoff``."""

    def __init__(self, control: BallControl) -> None:
        super().__init__()
        self.control = control
        self.last_pose: Optional[tuple[float, float]] = None
        self.kickoff_until = 0

    def execute(self) -> None:
        s = self.sensors
        a, frame = s["attack"], s["frame"]
        goal = (a * s["half_length"], 0.0)
        keeper = s["keeper"]
        if keeper is not None:
            goal = (goal[0], (s["goal_half"] - 0.12) * (-1.0 if keeper[1] > 0 else 1.0))
        sx, sy, _, _ = _behind(s["ball_x"], s["ball_y"], goal[0], goal[1], BEHIND_DISTANCE)
        utility = positioning_utility(math.hypot(s["x"] - sx, s["y"] - sy))
        if s["ball_confidence"] < BALL_UNSURE:
            utility = 0.0
        kicked = s["special"] == KICK
        role = self.control.step(frame, s["ball_distance"], s["ball_heading"], utility, (),
                                 fallen=s["fallen"], kicked=kicked)
        here = (s["x"], s["y"])
        last = self.last_pose
        if last is not None and math.hypot(here[0] - last[0], here[1] - last[1]) > 0.5:
            self.kickoff_until = frame + round(DRIBBLE_TIME * FRAME_RATE)  # placed: a kick-off
        self.last_pose = here
        if role == "defensive" and self._behind_mate(s):
            role = "offensive"  # of two non-claimers, only the one nearer its own goal defends (ours)
        self.write("role", role)
        own = (-a * s["half_length"], 0.0)
        self.write("ball_target", own if role == "defensive" else goal)
        self.write("kickoff", frame < self.kickoff_until and role == "offensive")

    def _behind_mate(self, s: Mapping[str, Any]) -> bool:
        """Another field player that does not claim the ball is nearer its own goal than this one."""
        claim = self.control.known_claim(s["frame"])
        skip = (s["goalie_number"], claim[1] if claim is not None else -1)
        back = -s["attack"]
        return any(x * back > s["x"] * back for n, x, _ in s["mates"] if n not in skip)


def nimbro_stack(info: RobotInfo, control: BallControl) -> Stack:
    """The three layers for one player (see the module)."""
    limits = info.limits
    position = PositionBehindBall(limits)
    kick = KickBall(position)
    dribble = DribbleBall(position, limits)
    stand, sidestep, leave = Stand(), Sidestep(limits), LeaveOwnArea(limits)
    soccer: list[Behaviour] = [stand, SearchBall(limits), WalkToBall(limits), position, kick, dribble,
                               AvoidObstacle(AVOID_REACH, AVOID_FULL), sidestep, Goalkeeping(limits), leave]
    inhibits: dict[Behaviour, list[Behaviour]] = {b: [stand] for b in soccer if b not in (stand, leave)}
    inhibits[dribble] = [stand, kick, position]  # VII.5: inhibits kicking; replaces positioning
    inhibits[kick] = [stand, position]  # kicking, the robot stops positioning
    inhibits[sidestep] = [b for b in soccer if b not in (sidestep, leave)]
    inhibits[leave] = [b for b in soccer if b is not leave]
    body = Layer([Gait(), KickMotion(), Gaze(limits)], name="body")
    layer = Layer(soccer, inhibits=inhibits, period=SOCCER_PERIOD, name="soccer")
    tactics = Layer([RoleAssignment(control)], period=TACTICS_PERIOD, name="tactics")
    return Stack([body, layer, tactics], name="nimbro")
