"""Exceptions raised by actionkit.

Every message names the action (its path from the root where known), the frame, and what
to do about it. All of them derive from :class:`ActionError`.
"""

from __future__ import annotations

from typing import Optional

__all__ = [
    "ActionError",
    "ActionInitError",
    "BrainStateError",
    "ConditionError",
    "EmptySlotError",
    "HandoverCycleError",
    "InhibitionCycleError",
    "NotAnActionError",
    "ReactiveError",
    "SlotConflictError",
]


class ActionError(Exception):
    """Base class of every error that actionkit itself raises."""


class NotAnActionError(ActionError, TypeError):
    """Something that is not an Action was given where an Action is required."""


class ActionInitError(ActionError, TypeError):
    """An Action subclass did not call ``super().__init__()``; ``action_class`` is that subclass
    (a tool can point at its ``__init__``, the line to fix)."""

    def __init__(self, message: str, action_class: Optional[type] = None) -> None:
        super().__init__(message)
        self.action_class = action_class


class SlotConflictError(ActionError):
    """One action instance was executed twice in one frame (e.g. in two slots)."""


class HandoverCycleError(SlotConflictError):
    """A chain of handovers in one frame revisited an action or grew too long."""


class EmptySlotError(ActionError):
    """A slot was run while it holds no action."""


class ConditionError(ActionError, TypeError):
    """A hysteresis condition is not callable, or thresholds are inconsistent."""


class BrainStateError(ActionError, RuntimeError):
    """The Brain or an action was used at the wrong time (closed, re-entered, outside a frame)."""


class ReactiveError(ActionError):
    """A reactive behaviour, layer or stack (:mod:`actionkit.reactive`) was misused: a bad
    activation or actuator value, a write outside ``execute()``, a malformed layer."""


class InhibitionCycleError(ReactiveError):
    """A layer's inhibitions form a cycle, so no order applies them; the message names it."""
