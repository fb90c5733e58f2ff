"""NimbRo: the 2007 humanoid team's reactive soccer (seed 002, VII and VIII) on ERS-7s, for a match.

Each robot's legs, head and kicks are a three-layer reactive stack
(``skills.reactive_soccer.nimbro_stack``, run by a ``ReactiveAction``): a body layer every
frame (gait, kick motion fired at a good walk step, gaze keeping the ball in view, VII.7), a
soccer layer every 2nd frame (searching VII.1, walking to VII.2 and positioning behind the
ball VII.3, kicking VII.4, dribbling that inhibits kicking VII.5, avoiding obstacles VII.6,
goalkeeping VII.8) and a tactics layer every 4th frame (VIII: roles negotiated by
ball-control claims with a positioning utility sent over the radio, ``skills.roles``; the
attacker's ball-target is the opponent goal's open side, the defender's its own goal). The
paper's teams had two field players, one defending while the other claims the ball; of our
three, the non-claimer nearer its own goal defends and the other attacks too (ours). The
team's first robot is the goalkeeper, which becomes a field player while the ball is near
(goal clearance, VIII). The radio is heard and the claim said every frame; the negotiation
steps with the tactics layer.
"""

from __future__ import annotations

from actionkit import Action, ReactiveAction
from skills.reactive_soccer import nimbro_stack, soccer_actuators, soccer_sensors
from skills.robot import RobotInfo
from skills.roles import BallControl
from skills.skill import Skill


class NimbRoPlayer(Skill):
    """Root: the reactive stack, with the ball-control claim heard and said every frame."""

    def __init__(self, info: RobotInfo) -> None:
        super().__init__()
        self.control = BallControl(info.number, goalie=info.team_index == 0)
        self.subState = ReactiveAction(nimbro_stack(info, self.control), sensors=soccer_sensors(info),
                                       actuate=soccer_actuators, name="Soccer")

    def decideNextAction(self) -> None:
        self.control.hear(self.frame.percept.radio)
        self.runSubState()
        for message in self.control.messages():
            try:
                self.frame.command.say(message)
            except ValueError:
                break  # the radio is full this frame; the claim goes out again next frame


def make_root(info: RobotInfo) -> Action:
    """A NimbRo player for each robot (the team's first is its goalkeeper)."""
    return NimbRoPlayer(info)
