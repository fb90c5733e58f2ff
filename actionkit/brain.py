"""The Brain: runs one frame of an action tree per ``step()`` and owns the run bookkeeping.

``Brain(root).step(percept)`` is one behaviour tick (one camera frame, 30 Hz on an
ERS-7). ``frameID`` counts frames from 1. The frame context ``brain.frame`` carries this
frame's input (``frame.percept``) and a fresh output (``frame.command``, made by
``command_factory``) which ``step()`` returns; actions read and write it as
``self.frame``. Nothing is global, so many Brains run side by side in one process.

Errors in hooks: if ``beginAction``, ``decideNextAction`` or ``finishAction`` of action X
raises in frame f, then

- X's run ends with FinishReason.ERROR (X's active children first, as always), and only
  X's: its ancestors stay in their runs and continue next frame;
- each ancestor's children that were in a run but not yet executed in frame f get their
  late finish (NOT_EXECUTED) as the exception passes the ancestor;
- the exception propagates out of ``step()`` unchanged in type, with a note and the
  attributes ``actionkit_path``, ``actionkit_hook`` and ``actionkit_frame``;
- the Brain stays usable: the next ``step()`` is frame f+1.

When several runs end at once (a late finish of several children, a parent's finish that
takes its children along, pre-emption, ``close()``, the unwinding of an error) every one
of them ends, in slot order and children before their parent, even when a
``finishAction`` raises; the first such error then propagates as above, the others are
attached to it as notes.

An ancestor that catches the exception goes on normally. Errors that actionkit raises
for misuse inside a hook (a SlotConflictError from ``runSubState()``, say) count as
raised by the hook that made the call; a bad return value counts as raised by the
action's ``decideNextAction``.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from typing import Any, Optional, Union

from .action import Action
from .errors import (
    ActionInitError,
    BrainStateError,
    EmptySlotError,
    HandoverCycleError,
    NotAnActionError,
    SlotConflictError,
)
from .frame import Frame
from .outcome import Done, FinishReason
from .trace import TraceEvent, active_path

__all__ = ["MAX_HANDOVERS", "ROOT_SLOT", "Brain", "Observer"]

MAX_HANDOVERS = 32
"""Longest chain of handovers allowed in one slot in one frame."""

ROOT_SLOT = "root"
"""Name of the Brain's own slot, which holds the root action."""

Observer = Callable[[TraceEvent], None]

_HANDOVER = FinishReason.HANDOVER
_DONE = FinishReason.DONE
_PREEMPTED = FinishReason.PREEMPTED
_NOT_EXECUTED = FinishReason.NOT_EXECUTED
_PARENT_ENDED = FinishReason.PARENT_ENDED
_ERROR = FinishReason.ERROR
_CLOSED = FinishReason.CLOSED


class Brain:
    """Runs ``root`` one frame per ``step()``; see the module docstring for the semantics.

    Its actions reach it through ``run_slot`` and ``finish``; it reaches them through the
    engine protocol of :mod:`actionkit.action` (``engine_begin``, ``engine_finish``).
    """

    def __init__(
        self,
        root: Action,
        *,
        command_factory: Callable[[], Any] = dict,
        name: str = "brain",
    ) -> None:
        if not isinstance(root, Action):
            raise NotAnActionError(
                f"Brain({root!r}): the root must be an Action instance, "
                f"not {type(root).__name__}; did you pass the class instead of an instance?"
            )
        if not callable(command_factory):
            raise TypeError(
                f"Brain(command_factory={command_factory!r}): "
                "pass a callable that makes an empty command"
            )
        self.name = name
        self.frameID = 0
        self.frame = Frame(self)
        self.outcome: Optional[Done] = None
        self._slots: dict[str, Optional[Action]] = {ROOT_SLOT: root}
        self._command_factory = command_factory
        self._observers: list[Observer] = []
        self._tracing = False
        self._stepping = False
        self._closed = False
        self._failing: Optional[BaseException] = None

    # ----- public API -----------------------------------------------------------------
    @property
    def root(self) -> Action:
        """The action in the root slot (after a root handover, the new one)."""
        root = self._slots[ROOT_SLOT]
        assert root is not None
        return root

    @root.setter
    def root(self, action: Action) -> None:
        if self._stepping:
            raise BrainStateError(
                f"{self.name}: the root cannot be replaced during frame {self.frameID}; "
                "hand over from the root's decideNextAction instead"
            )
        if not isinstance(action, Action):
            raise NotAnActionError(f"{self.name}.root = {action!r}: the root must be an Action")
        old = self._slots[ROOT_SLOT]
        self._slots[ROOT_SLOT] = action
        if old is not None and old is not action and old._runOwner is self:
            self.finish(old, _PREEMPTED)

    @property
    def active_root(self) -> Optional[Action]:
        """The root action while it is in a run in this Brain, else None (before the first
        frame, once the root ended with a Done until the next frame, after ``close()``)."""
        root = self._slots[ROOT_SLOT]
        return root if root is not None and root._runOwner is self else None

    @property
    def closed(self) -> bool:
        """True once ``close()`` has run."""
        return self._closed

    def step(self, percept: Any = None) -> Any:
        """Run one frame: execute the root with ``percept`` as input; return the command."""
        if self._stepping:
            raise BrainStateError(
                f"{self.name}.step() was called from inside frame {self.frameID}; "
                "a hook must not step its own Brain"
            )
        if self._closed:
            raise BrainStateError(
                f"{self.name} is closed (after frame {self.frameID}); make a new Brain to run again"
            )
        self._stepping = True
        self._failing = None
        self.frameID = f = self.frameID + 1
        frame = self.frame
        frame.id = f
        frame.percept = percept
        frame.command = command = self._command_factory()
        try:
            self.outcome = self.run_slot(self, ROOT_SLOT)
        finally:
            self._stepping = False
            self._failing = None
        return command

    def close(self) -> None:
        """Finish every run still open, deepest first, with FinishReason.CLOSED.

        Every run is closed even if some ``finishAction`` raises; the first such error is
        raised afterwards. Closing twice does nothing.
        """
        if self._stepping:
            raise BrainStateError(
                f"{self.name}.close() was called from inside frame {self.frameID}"
            )
        if self._closed:
            return
        self._closed = True
        root = self.active_root
        if root is not None:
            self.finish(root, _CLOSED)

    def __enter__(self) -> Brain:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def add_observer(self, observer: Observer) -> None:
        """Report every begin, decide, handover and finish to ``observer(event)``.

        An observer that raises is removed with a warning; it cannot break a frame.
        """
        if not callable(observer):
            raise TypeError(f"{self.name}.add_observer({observer!r}): an observer must be callable")
        self._observers.append(observer)
        self._tracing = True

    def remove_observer(self, observer: Observer) -> None:
        """Stop reporting to ``observer``."""
        self._observers.remove(observer)
        self._tracing = bool(self._observers)

    @property
    def tracing(self) -> bool:
        """True while some observer listens: skip building events nobody reads."""
        return self._tracing

    def active_path(self) -> str:
        """The active actions with their counters, e.g. ``Goalie[12]>DefendGoal[3]``."""
        return active_path(self)

    def __repr__(self) -> str:
        return f"<Brain {self.name!r} frame={self.frameID} root={self._slots[ROOT_SLOT]!r}>"

    # ----- the engine -----------------------------------------------------------------
    def run_slot(self, owner: Union[Action, Brain], name: str) -> Optional[Done]:
        """Execute the occupant of ``owner``'s slot ``name`` this frame, following its handovers.

        Steps 1-5 of the semantics (module :mod:`actionkit.action`): returns None while
        the occupant goes on, or the Done it ended with; after a handover the slot holds
        the successor. ``owner`` is this Brain (its root slot, from ``step``) or an action
        in a run here: ``Action.runSubState`` and ``Action.run_slot`` call it, and a
        behaviour calls those. Raises EmptySlotError for an empty slot, BrainStateError
        when ``owner`` is an action not in a run, SlotConflictError when the occupant was
        already executed this frame, and what the hooks raise (see the module docstring).
        """
        slots = owner._slots
        action = slots.get(name)
        if action is None:
            raise EmptySlotError(
                f"{_describe(owner)}: slot {name!r} is empty at frame {self.frameID}; "
                f"assign an action first (self.subState = X() or self.set_slot({name!r}, X()))"
            )
        if isinstance(owner, Action) and owner._runOwner is None:
            raise BrainStateError(
                f"{_describe(owner)} ran slot {name!r} at frame {self.frameID} while not in a "
                "run (from finishAction?); run children only from beginAction or decideNextAction"
            )
        f = self.frameID
        chain: Optional[list[Action]] = None
        while True:
            if action._runOwner is owner and action._runSlot == name:
                if action.lastFrameID == f:
                    raise SlotConflictError(
                        f"{action.path} was already executed in frame {f}; an action instance "
                        "runs at most once per frame, so use a second instance"
                    )
            else:
                self._begin(action, owner, name, f)
            action.counter += 1
            action.lastFrameID = f
            try:
                result = action.decideNextAction()
            except BaseException as exc:
                if exc is not self._failing:
                    self._fail(action, "decideNextAction", exc)
                elif action._slots:
                    self._sweep_during_error(action, f, exc)
                raise
            if result is None or result is action:
                children = action._slots
                if children:  # a late finish is due for a child in a run not executed now
                    for child in children.values():
                        if child is not None and child._runOwner is action and child.lastFrameID != f:
                            self._sweep(action, f)
                            break
                if self._tracing:
                    self._emit("decide", action, name, None, "continue")
                return None
            if isinstance(result, Action):
                if chain is None:
                    chain = [action]
                error = self._check_target(action, result, chain, f)
                if error is not None:
                    self._fail(action, "decideNextAction", error)
                    raise error
                chain.append(result)
                if self._tracing:
                    self._emit("decide", action, name, None, "handover")
                    self._emit("handover", action, name, None, result.name)
                self.finish(action, _HANDOVER)  # if finishAction raises, X stays in the slot
                slots[name] = result
                action = result
                continue
            if isinstance(result, Done):
                if self._tracing:
                    self._emit("decide", action, name, None, repr(result))
                action.outcome = result
                self.finish(action, _DONE, None if result.ok else result.reason)
                return result
            bad = NotAnActionError(
                f"{action.path}.decideNextAction() returned {result!r} at frame {f}; return "
                "None to go on, another Action to hand over, or DONE / fail(reason) to end"
            )
            self._fail(action, "decideNextAction", bad)
            raise bad

    def _check_target(
        self, action: Action, target: Action, chain: list[Action], f: int
    ) -> Optional[Exception]:
        """Why ``action`` may not hand over to ``target`` now, or None if it may."""
        if not target.engine_initialised:
            return ActionInitError(
                f"{action.path} handed over to a {type(target).__name__} whose __init__ did "
                "not call super().__init__(); add it as the first line of __init__", type(target)
            )
        if target._runOwner is not None and target._brain is not self:
            return BrainStateError(
                f"{action.path} handed over to {target.name}, which is in a run in another "
                "Brain; an action instance belongs to one Brain at a time"
            )
        if target.lastFrameID == f and target._brain is self:
            names = ">".join(a.name for a in chain) + f">{target.name}"
            if target in chain:
                return HandoverCycleError(
                    f"{action.path} handed over to {target.name} at frame {f}, closing the "
                    f"cycle {names}; end one of them with DONE or break the cycle with a "
                    "condition"
                )
            return SlotConflictError(
                f"{action.path} handed over to {target.name}, which was already executed in "
                f"frame {f} elsewhere; an action instance runs at most once per frame"
            )
        if len(chain) >= MAX_HANDOVERS:
            return HandoverCycleError(
                f"{action.path} made handover number {len(chain)} in one frame ({f}); more "
                f"than MAX_HANDOVERS={MAX_HANDOVERS} means the chain never settles "
                "(a new instance each time?); let one action go on or end with DONE"
            )
        return None

    def _begin(self, action: Action, owner: Union[Action, Brain], name: str, f: int) -> None:
        """Start a run of ``action`` in ``owner``'s slot ``name``."""
        if not isinstance(action, Action):
            raise NotAnActionError(
                f"{_describe(owner)}: slot {name!r} holds {action!r}, not an Action (frame {f})"
            )
        if not action.engine_initialised:
            raise ActionInitError(
                f"{type(action).__name__}.__init__ did not call super().__init__(); "
                "add it as the first line of __init__", type(action)
            )
        if action._brain is self and action.lastFrameID == f:
            where = action.path if action._runOwner is not None else action.name
            raise SlotConflictError(
                f"{where} was already executed in frame {f} and is now run again from slot "
                f"{name!r} of {_describe(owner)}; an action instance runs at most once per "
                "frame (one instance in two slots?), so use a second instance"
            )
        if action._runOwner is not None:
            if action._brain is not self:
                raise BrainStateError(
                    f"{action.path} is in a run in another Brain; an action instance belongs "
                    "to one Brain at a time"
                )
            self.finish(action, _PREEMPTED)
        action.engine_begin(owner, name, self)
        if self._tracing:
            self._emit("begin", action, name, None, None)
        try:
            action.beginAction()
        except BaseException as exc:
            if exc is not self._failing:
                self._fail(action, "beginAction", exc)
            raise

    def _sweep(self, action: Action, f: int) -> None:
        """Late finish: end the runs of ``action``'s children not executed in frame f."""
        stale: Optional[list[Action]] = None
        for child in action._slots.values():
            if child is not None and child._runOwner is action and child.lastFrameID != f:
                if stale is None:
                    stale = [child]
                else:
                    stale.append(child)
        if stale is not None:
            self._end_runs(action, stale, _NOT_EXECUTED)

    def _end_runs(
        self, owner: Action, children: list[Action], reason: Optional[FinishReason]
    ) -> None:
        """End every run in ``children`` still owned by ``owner``, in slot order.

        The one way a set of runs ends (late finish, a parent's finish, close, error
        unwinding): every run ends even when a ``finishAction`` raises, and the first
        error is raised once all have ended. ``reason`` None means PARENT_ENDED for a
        child executed this frame and NOT_EXECUTED otherwise.
        """
        f = self.frameID
        error: Optional[BaseException] = None
        for child in children:
            if child._runOwner is not owner:
                continue  # ended meanwhile, by a sibling's finishAction
            try:
                if reason is not None:
                    self.finish(child, reason)
                else:
                    self.finish(child, _PARENT_ENDED if child.lastFrameID == f else _NOT_EXECUTED)
            except BaseException as exc:
                if error is None:
                    error = exc
                elif exc is not error:
                    _note(error, f"actionkit: {child.name}'s finish raised too: {exc!r}")
        if error is not None:
            raise error

    def _sweep_during_error(self, action: Action, f: int, exc: BaseException) -> None:
        try:
            self._sweep(action, f)
        except BaseException as other:
            _note(exc, f"actionkit: while finishing {action.path}'s children: {other!r}")

    def finish(self, action: Action, reason: FinishReason, detail: Optional[str] = None) -> None:
        """End the run of ``action`` (in a run in this Brain) now, with ``reason``.

        Its active children end first (slot order, deepest first: PARENT_ENDED if
        executed this frame, else NOT_EXECUTED; CLOSED when ``reason`` is), then observers
        get the ``finish`` event (with ``detail``), then ``action.engine_finish(reason)``,
        then ``action.finishAction()``. Every run in the subtree ends even if a
        ``finishAction`` raises; the first exception is re-raised at the end. The engine
        calls it, and ``Action.set_slot`` with PREEMPTED; a behaviour assigns a slot instead.
        """
        error: Optional[BaseException] = None
        active = [c for c in action._slots.values() if c is not None and c._runOwner is action]
        if active:
            try:
                self._end_runs(action, active, _CLOSED if reason is _CLOSED else None)
            except BaseException as exc:
                error = exc
        if self._tracing:
            self._emit("finish", action, action._runSlot or "", reason, detail)
        action.engine_finish(reason)
        try:
            action.finishAction()
        except BaseException as exc:
            self._annotate(action, "finishAction", exc)
            if error is None:
                error = exc
        if error is not None:
            raise error

    def _fail(self, action: Action, hook: str, exc: BaseException) -> None:
        """``exc`` came out of ``action``'s ``hook``: attach the path, end the run with ERROR."""
        self._annotate(action, hook, exc)
        if action._runOwner is not None:
            try:
                self.finish(action, _ERROR, f"{type(exc).__name__}: {exc}")
            except BaseException as other:
                if other is not exc:
                    _note(exc, f"actionkit: while finishing {action.name} after it: {other!r}")

    def _annotate(self, action: Action, hook: str, exc: BaseException) -> None:
        if getattr(exc, "actionkit_path", None) is None:
            path = action.path
            try:
                exc.actionkit_path = path  # type: ignore[attr-defined]
                exc.actionkit_hook = hook  # type: ignore[attr-defined]
                exc.actionkit_frame = self.frameID  # type: ignore[attr-defined]
            except AttributeError:
                pass
            _note(exc, f"actionkit: raised in {path}.{hook}() at frame {self.frameID}")
        self._failing = exc

    def _emit(
        self,
        kind: str,
        action: Action,
        slot: str,
        reason: Optional[FinishReason],
        detail: Optional[str],
    ) -> None:
        names = [action.name]
        owner = action._runOwner
        while isinstance(owner, Action):
            names.append(owner.name)
            owner = owner._runOwner
        names.reverse()
        self.publish(TraceEvent(
            self.frameID,
            kind,
            tuple(names),
            slot,
            action.counter,
            reason.value if reason is not None else None,
            detail,
        ))

    def publish(self, event: TraceEvent) -> None:
        """Report ``event`` to every observer (the engine's events, and those of parts such
        as :mod:`actionkit.reactive` that run inside an action); an observer that raises is
        removed with a warning."""
        for observer in list(self._observers):
            try:
                observer(event)
            except Exception as exc:
                self.remove_observer(observer)
                warnings.warn(
                    f"{self.name}: observer {observer!r} raised {exc!r} at frame "
                    f"{self.frameID} and was removed",
                    RuntimeWarning,
                    stacklevel=2,
                )


def _describe(owner: Union[Action, Brain]) -> str:
    return owner.path if isinstance(owner, Action) else owner.name


def _note(exc: BaseException, text: str) -> None:
    try:
        exc.add_note(text)
    except Exception:
        pass
