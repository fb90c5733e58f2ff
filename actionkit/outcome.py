"""How a run ends: the :class:`Done` marker an action returns, and :class:`FinishReason`.

``decideNextAction()`` returns ``None`` to go on, another Action to hand over, or a
``Done`` to end with no successor. ``DONE`` is the plain success marker; ``fail(reason)``
builds a failure the parent can read (``child.outcome.reason``).
"""

from __future__ import annotations

from enum import StrEnum

__all__ = ["DONE", "Done", "FinishReason", "fail"]


class Done:
    """End of a run with no successor; ``ok`` tells success from failure, ``reason`` says why.

    A ``Done`` is always truthy, so a parent can write ``if self.runSubState(): ...``.
    """

    __slots__ = ("ok", "reason")

    def __init__(self, reason: str = "", ok: bool = True) -> None:
        self.ok = ok
        self.reason = reason

    def __repr__(self) -> str:
        if self.ok and not self.reason:
            return "DONE"
        kind = "Done" if self.ok else "fail"
        return f"{kind}({self.reason!r})"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Done) and other.ok == self.ok and other.reason == self.reason

    def __hash__(self) -> int:
        return hash((self.ok, self.reason))


DONE = Done()
"""Successful end with no successor; also the outState of an unconnected stage."""


def fail(reason: str) -> Done:
    """A failed end: ``return fail("ball too far")`` in ``decideNextAction``."""
    return Done(reason, ok=False)


class FinishReason(StrEnum):
    """Why a run ended; read it as ``self.finishReason`` inside ``finishAction()``."""

    HANDOVER = "handover"
    """``decideNextAction`` returned another action, which takes this one's place."""
    DONE = "done"
    """``decideNextAction`` returned a :class:`Done`; see ``self.outcome``."""
    PREEMPTED = "preempted"
    """The parent put a different action into the slot (or another slot took this one)."""
    NOT_EXECUTED = "not_executed"
    """Executed in the previous frame but not in this one (the seed's *late finish*)."""
    PARENT_ENDED = "parent_ended"
    """The parent's run ended during a frame in which this action had run."""
    ERROR = "error"
    """One of this action's hooks raised; the exception propagates out of ``step()``."""
    CLOSED = "closed"
    """``Brain.close()`` ended every open run."""
