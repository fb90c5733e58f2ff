"""The Skill base class: the Brain's own Frame, typed for the checker, with nothing added at run time."""

from actionkit import Action, Brain, Frame
from skills.contract import NO_BALL, Command, Percept, Pose
from skills.skill import Skill, SkillFrame


class Stand(Skill):
    def decideNextAction(self) -> None:
        self.seen = (self.frame.percept, self.frame.command, self.frame.id)
        self.frame.command.walk(0.0, 0.0, 0.0)


def test_a_skill_reads_the_brains_frame_percept_and_command():
    percept = Percept(1, 0.0, NO_BALL, Pose(0, 0, 0), (), (), 0, 0, 0, False, 0.9, 0, 0, False, (), None)
    brain = Brain(Stand(), command_factory=Command)
    command = brain.step(percept)
    skill = brain.root
    assert isinstance(skill, Stand) and skill.frame is brain.frame
    assert skill.seen == (percept, command, 1) and command.commanded_walk


def test_the_typed_frame_is_an_annotation_only_so_the_per_frame_lookup_is_unchanged():
    assert "frame" not in vars(Skill) and "frame" in Skill.__annotations__
    assert issubclass(Skill, Action) and issubclass(SkillFrame, Frame) and SkillFrame.__slots__ == ()
