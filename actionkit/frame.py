"""The frame context: what an action reads (``percept``) and writes (``command``) this frame."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Optional

if TYPE_CHECKING:
    from .brain import Brain

__all__ = ["Frame"]


class Frame:
    """This frame's context: ``id``, ``percept`` (input), ``command`` (output), ``brain``.

    A Brain reuses one Frame object, updated at the start of each ``step``: read it during
    the frame, don't keep it. An action that has never run holds a detached Frame whose
    ``brain``, ``percept`` and ``command`` are None.
    """

    __slots__ = ("brain", "command", "id", "percept")

    def __init__(self, brain: Optional[Brain] = None) -> None:
        self.brain = brain
        self.id = 0
        self.percept: Any = None
        self.command: Any = None

    def __repr__(self) -> str:
        return f"<Frame {self.id} percept={self.percept!r} command={self.command!r}>"
