"""The base class of every skill: an Action whose frame carries the robot contract's types.

``actionkit`` knows nothing of robots, so its :class:`~actionkit.Frame` has ``percept`` and
``command`` typed ``Any``. A :class:`Skill` reads the same Frame object, declared as a
:class:`SkillFrame` for the type checker only: ``self.frame.percept`` is a
:class:`~skills.contract.Percept` and ``self.frame.command`` a :class:`~skills.contract.Command`,
with no cast and no annotation at each use. The declaration is a bare class-level
annotation, so nothing changes at run time (no descriptor, no extra lookup per frame).

>>> class Stand(Skill):
...     def decideNextAction(self):
...         self.frame.command.walk(0.0, 0.0, 0.0)  # mypy knows walk's signature
"""

from __future__ import annotations

from actionkit import Action, Frame

from .contract import Command, Percept

__all__ = ["Skill", "SkillFrame"]


class SkillFrame(Frame):
    """A :class:`~actionkit.Frame` as a robot's Brain fills it: the contract's Percept in, its Command out.

    Never instantiated: it only names the types of the Frame a Brain hands a :class:`Skill`
    (``id`` and ``brain`` as in Frame).
    """

    __slots__ = ()
    percept: Percept
    command: Command


class Skill(Action):
    """An Action for a robot: ``self.frame`` is a :class:`SkillFrame` (typed percept and command)."""

    frame: SkillFrame
