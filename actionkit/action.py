"""The Action: a series of decisions made in consecutive frames (seed 001, 3.3.2).

Executing action X in frame f (done by the :class:`~actionkit.brain.Brain`):

1. If X is not in a run, a run starts: ``counter = 0``, then ``X.beginAction()``.
2. ``counter += 1``, ``lastFrameID = f``, then ``result = X.decideNextAction()``.
3. ``None`` (or X itself): X goes on and continues next frame if executed again.
4. Another Action Y: X hands over. ``X.finishAction()`` runs now, Y takes X's place in
   its slot and is executed in the same frame. A handover to an action already executed
   this frame, or more than ``MAX_HANDOVERS`` in one chain, raises HandoverCycleError.
5. A :class:`~actionkit.outcome.Done`: X ends with no successor; the parent gets the Done
   back from ``runSubState()`` and can read it later as ``child.outcome``.

*Late finish*: an action executed in frame f-1 and not in frame f gets ``finishAction()``
in frame f, when the parent's ``decideNextAction`` returns (or when its slot is given to
another action, whichever is first), so always before another action begins in that
slot. Children finish before their parent. An instance runs at most once per frame.

Inside ``finishAction()``, ``self.finishReason`` says why the run ended.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from types import MappingProxyType
from typing import TYPE_CHECKING, Optional, Union

from .errors import BrainStateError, ConditionError, NotAnActionError
from .frame import Frame
from .outcome import DONE, Done, FinishReason

if TYPE_CHECKING:
    from .brain import Brain
    from .pipeline import Pipeline

__all__ = ["SUBSTATE", "Action", "Condition", "Decision"]

_DETACHED = Frame()  # the frame of an action that has never run

SUBSTATE = "subState"
"""Name of the default slot, the one ``self.subState`` and ``runSubState()`` use."""

Decision = Optional[Union["Action", Done]]
"""What ``decideNextAction()`` returns: None (go on), an Action (hand over) or a Done."""

Condition = Callable[[], object]
"""A hysteresis condition: called with no arguments, its truth value is used."""


class Action:
    """Base class of every behaviour; override the three hooks.

    Attributes the framework maintains (seed names): ``counter`` is 0 in ``beginAction``
    and k during the k-th ``decideNextAction`` of a run; ``lastFrameID`` is the frame of
    the last ``decideNextAction``; ``finishReason`` is set before ``finishAction``;
    ``outcome`` holds the Done this action last ended with. ``frame`` is the Brain's frame
    context (``frame.percept`` in, ``frame.command`` out) while the action runs.

    >>> class Hello(Action):
    ...     def decideNextAction(self):
    ...         self.frame.command["say"] = f"hello {self.counter}"
    """

    # Class-level defaults keep the engine's fast path valid before __init__ has run.
    _runOwner: Optional[Union[Action, Brain]] = None
    _runSlot: Optional[str] = None
    _brain: Optional[Brain] = None
    lastFrameID: int = 0

    def __init__(self, name: Optional[str] = None) -> None:
        self.name: str = name if name is not None else type(self).__name__
        self.counter: int = 0
        self.lastFrameID: int = 0
        self.finishReason: Optional[FinishReason] = None
        self.outcome: Optional[Done] = None
        self.frame: Frame = _DETACHED
        self._outState: Union[Action, Done] = DONE
        self._slots: dict[str, Optional[Action]] = {}
        self._brain: Optional[Brain] = None

    # ----- hooks (seed 3.3.3) ---------------------------------------------------------
    def beginAction(self) -> None:
        """Called at the start of a run, just before the first ``decideNextAction``."""

    def decideNextAction(self) -> Decision:
        """Called once per frame of the run; return None, an Action or a Done."""
        return None

    def finishAction(self) -> None:
        """Called once when the run ends; ``self.finishReason`` says why."""

    # ----- run state ------------------------------------------------------------------
    @property
    def inRun(self) -> bool:
        """True between this action's ``beginAction`` and its ``finishAction``."""
        return self._runOwner is not None

    @property
    def parent(self) -> Optional[Action]:
        """The action whose slot runs this one (None for the root or when not in a run)."""
        owner = self._runOwner
        return owner if isinstance(owner, Action) else None

    @property
    def slot_name(self) -> Optional[str]:
        """Name of the slot this action is running in, None when not in a run."""
        return self._runSlot

    @property
    def path(self) -> str:
        """``Root>Child>Leaf``: names from the root to this action while it runs."""
        names = [self.name]
        owner = self._runOwner
        while isinstance(owner, Action):
            names.append(owner.name)
            owner = owner._runOwner
        return ">".join(reversed(names))

    def active_children(self) -> list[tuple[str, Action]]:
        """``(slot, child)`` for each slot whose occupant is in a run under this action."""
        return [
            (name, child)
            for name, child in self._slots.items()
            if child is not None and child._runOwner is self
        ]

    # ----- outState pipes (seed 3.3.7) ------------------------------------------------
    @property
    def outState(self) -> Union[Action, Done]:
        """The next stage; ``return self.outState`` hands over to it (DONE if unconnected)."""
        return self._outState

    @outState.setter
    def outState(self, action: Union[Action, Done, None]) -> None:
        self.setOutState(action)

    def setOutState(self, action: Union[Action, Done, None]) -> None:
        """Connect the next stage; ``None`` disconnects (outState becomes DONE)."""
        if action is None:
            action = DONE
        elif not isinstance(action, (Action, Done)):
            raise NotAnActionError(
                f"{self.name}.setOutState({action!r}): the out state must be an Action, a "
                f"Done marker or None (to disconnect), not {type(action).__name__}"
            )
        self._outState = action

    def getOutState(self) -> Union[Action, Done]:
        """The next stage, or DONE when this stage is not connected."""
        return self._outState

    def __rshift__(self, other: Action) -> Pipeline:
        """``a >> b`` wires ``a.outState = b`` and returns a Pipeline running a, then b."""
        from .pipeline import Pipeline

        return Pipeline(self, other)

    # ----- slots ----------------------------------------------------------------------
    @property
    def subState(self) -> Optional[Action]:
        """Occupant of the default slot; assigning a different action finishes the old one."""
        return self._slots.get(SUBSTATE)

    @subState.setter
    def subState(self, action: Optional[Action]) -> None:
        self.set_slot(SUBSTATE, action)

    @property
    def slots(self) -> Mapping[str, Optional[Action]]:
        """Read-only view of this action's slots and their occupants."""
        return MappingProxyType(self._slots)

    def slot(self, name: str) -> Optional[Action]:
        """Occupant of slot ``name`` (None if empty or unknown)."""
        return self._slots.get(name)

    def set_slot(self, name: str, action: Optional[Action]) -> None:
        """Put ``action`` into slot ``name``; an old occupant in a run there finishes first.

        The old occupant finishes with PREEMPTED (its own active children before it). The
        assignment takes effect even if that ``finishAction`` raises.
        """
        slots = self._slots
        old = slots.get(name)
        if old is action:
            return
        if action is not None and not isinstance(action, Action):
            raise NotAnActionError(
                f"{self.path}: slot {name!r} was given {action!r}, which is not an Action "
                f"(frame {self._frame_id()}); put an Action instance or None there"
            )
        slots[name] = action
        if old is not None and old._runOwner is self and old._runSlot == name:
            assert self._brain is not None
            self._brain._finish(old, FinishReason.PREEMPTED)

    def runSubState(self) -> Optional[Done]:
        """Execute the default slot's occupant this frame, following its handovers.

        Returns None while the occupant goes on, or the Done it ended with this frame.
        After a handover ``self.subState`` is the new occupant.
        """
        brain = self._brain
        if brain is None:
            raise BrainStateError(
                f"{self.name}.runSubState() was called outside a frame; call it from "
                "beginAction or decideNextAction while a Brain runs this action"
            )
        return brain._run_slot(self, SUBSTATE)

    def run_slot(self, name: str, action: Optional[Action] = None) -> Optional[Done]:
        """Execute slot ``name`` (after putting ``action`` there, if given); see runSubState."""
        if action is not None:
            self.set_slot(name, action)
        brain = self._brain
        if brain is None:
            raise BrainStateError(
                f"{self.name}.run_slot({name!r}) was called outside a frame; call it from "
                "beginAction or decideNextAction while a Brain runs this action"
            )
        return brain._run_slot(self, name)

    # ----- hysteresis (seed 3.3.5) ----------------------------------------------------
    def doHysteresis(
        self,
        action1: Action,
        condition1: Condition,
        action2: Action,
        condition2: Condition,
        *,
        slot: str = SUBSTATE,
        min_dwell: int = 0,
    ) -> Optional[Action]:
        """Parent-side hysteresis between two children, to the letter of seed 3.3.5.

        If the slot holds ``action1`` and ``condition1()`` is true, switch to ``action2``;
        otherwise, if ``condition2()`` is true, switch to ``action1``. It only assigns the
        slot; run it with ``runSubState()``. With ``min_dwell`` = n, an occupant that has
        run fewer than n frames is not switched. Returns the slot's occupant.
        """
        if not callable(condition1) or not callable(condition2):
            bad = condition2 if callable(condition1) else condition1
            raise ConditionError(
                f"{self.path}.doHysteresis at frame {self._frame_id()}: condition {bad!r} "
                "is not callable; pass a function such as `lambda: dist < 0.3` (not its value)"
            )
        slots = self._slots
        current = slots.get(slot)
        if min_dwell and current is not None and current._runOwner is self:
            if current.counter < min_dwell:
                return current
        if current is action1:
            if condition1():
                self.set_slot(slot, action2)
        elif condition2():
            self.set_slot(slot, action1)
        return slots.get(slot)

    # ----- helpers --------------------------------------------------------------------
    def _frame_id(self) -> int:
        brain = self._brain
        return brain.frameID if brain is not None else 0

    def __repr__(self) -> str:
        state = f"in run, counter={self.counter}" if self._runOwner is not None else "idle"
        return f"<{type(self).__name__} {self.name!r} {state}>"
