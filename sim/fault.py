"""Faults: an exception in a robot's behaviour, isolated to that robot and told in one line.

A run (``actionkit run``, :func:`sim.runner.play`) treats a raising behaviour the way a live
session does: the robot whose behaviour raised freezes for that frame (a frame in which
nothing is commanded freezes the robot) and its behaviour runs again next frame, so the
game, the trace and the replay go on. :class:`Fault` says where: the robot, the frame, the
action and hook (``Chaser>Kick.decideNextAction``), the error's first line and the
``file:line`` in the behaviour's own code (not in the engine that raised on its behalf).
A live session (:mod:`sim.session`) makes its faults with the same :func:`fault_from`.

    log = FaultLog(on_new=print)                     # each distinct fault once
    world.controllers[1] = FaultGuard(robot, log)    # a raising step() freezes the robot
"""

from __future__ import annotations

import os
import sysconfig
import traceback
from collections import Counter
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType
from typing import Any, Optional

import actionkit
import skills.contract
import skills.robot
import skills.worldmodel
from skills.contract import Command
from skills.robot import Robot
from skills.worldmodel import Sensors

__all__ = ["FailFastError", "Fault", "FaultGuard", "FaultLog", "error_line", "fault_from", "fault_site",
           "init_site", "shown_file"]

_ENGINE = tuple(str(p) + os.sep for p in (
    Path(__file__).resolve().parent,  # sim/
    Path(actionkit.__file__ or ".").resolve().parent,
    *(Path(sysconfig.get_paths()[k]).resolve() for k in ("stdlib", "platstdlib", "purelib", "platlib")),
))  # the engine: a fault's file:line is the innermost frame outside these and the contract
_ENGINE_FILES = {str(Path(m.__file__ or "").resolve())
                 for m in (skills.contract, skills.robot, skills.worldmodel)}
_resolved_names: dict[str, str] = {}


def _resolved(filename: str) -> str:
    known = _resolved_names.get(filename)
    if known is None:
        known = _resolved_names[filename] = str(Path(filename).resolve())
    return known


def _engine(filename: str) -> bool:
    resolved = _resolved(filename)
    return filename.startswith("<frozen") or resolved in _ENGINE_FILES or resolved.startswith(_ENGINE)


def shown_file(filename: str, line: Optional[int]) -> str:
    """``file:line``, the file relative to the working folder when it is inside it."""
    try:
        relative = os.path.relpath(filename)
    except ValueError:  # another drive (Windows)
        relative = filename
    return f"{filename if relative.startswith('..') else relative}:{line}"


def init_site(cls: type) -> Optional[tuple[str, int]]:
    """Where ``cls.__init__`` is written (file, first line), or None for one not written in Python."""
    code = getattr(getattr(cls, "__init__", None), "__code__", None)
    return (code.co_filename, code.co_firstlineno) if code is not None else None


def fault_site(tb: Optional[TracebackType], folders: Iterable[str] = (),
               exc: Optional[BaseException] = None) -> str:
    """Where a fault happened, as ``file:line`` (see :func:`shown_file`).

    The innermost frame in one of ``folders`` (the player's own folder), else the innermost
    frame in behaviour code (not the engine: actionkit, sim, the robot contract, the standard
    library, installed packages), else the innermost frame. An ``ActionInitError`` (``exc``)
    the engine raised after the user's code returned (no frame in ``folders``) is placed at
    the ``__init__`` that skipped ``super().__init__()``, when that is in ``folders``.
    ``(raised in file:line)`` follows when the exception was raised elsewhere, e.g.
    ``me.py:12 (raised in skills/contract.py:80)`` for a ``CommandError`` that ``Command.walk``
    raised for line 12. ``""`` with no frames.
    """
    frames = [(frame.f_code.co_filename, line) for frame, line in traceback.walk_tb(tb)]
    if not frames:
        return ""
    own = tuple(_resolved(f) + os.sep for f in folders)
    order = range(len(frames) - 1, -1, -1)
    chosen = next((i for i in order if own and _resolved(frames[i][0]).startswith(own)), None)
    raised = shown_file(*frames[-1])
    cls = getattr(exc, "action_class", None) if isinstance(exc, actionkit.ActionInitError) else None
    site = init_site(cls) if chosen is None and own and cls is not None else None
    if site is not None and _resolved(site[0]).startswith(own):  # where the refused action is made
        return f"{shown_file(*site)} (raised in {raised})"
    if chosen is None:
        chosen = next((i for i in order if not _engine(frames[i][0])), len(frames) - 1)
    where = shown_file(*frames[chosen])
    if chosen != len(frames) - 1:
        where += f" (raised in {raised})"
    return where


def error_line(exc: BaseException) -> str:
    """``Type: first line of the message`` (just ``Type`` when there is no message)."""
    text = str(exc).strip()
    return f"{type(exc).__name__}: {text.splitlines()[0]}" if text else type(exc).__name__


@dataclass
class Fault:
    """One exception in a robot's behaviour (``robot`` 0: in the world itself), in a run or a session."""

    frame: int
    robot: int
    path: str  # the action and hook that raised: "Chaser>Kick.decideNextAction"
    error: str  # "CommandError: command walk.forward=nan: must be finite ..."
    repeats: int = 1
    where: str = ""  # file:line in the behaviour's code, see fault_site
    name: str = ""  # the robot's name, "ball_chaser1"

    @property
    def key(self) -> tuple[str, str, str]:
        """Faults with the same key are the same fault (in any robot, at any frame)."""
        return self.path, self.error, self.where

    def describe(self) -> str:
        """One line: who, which frame, what, and where in the behaviour, e.g.
        ``robot 1 (raiser1), frame 6: RuntimeError: boom in Boom.decideNextAction() at raiser.py:8``.
        """
        who = ("the world" if not self.robot else f"robot {self.robot}") + (
            f" ({self.name})" if self.name else "")
        at = " at ".join(filter(None, (self.path and f"{self.path}()", self.where)))
        return f"{who}, frame {self.frame}: {self.error}" + (f" in {at}" if at else "")

    def __str__(self) -> str:
        """:meth:`describe`, with ``(x3)`` when it happened again since."""
        return self.describe() + (f" (x{self.repeats})" if self.repeats > 1 else "")


def fault_from(exc: BaseException, frame: int, robot: int, brain: Any = None, name: str = "", *,
               path: str = "", folders: Iterable[str] = ()) -> Fault:
    """The Fault for ``exc``, raised in robot ``robot``'s behaviour in ``frame``.

    Its path is ``path`` if given, else the action and hook the Brain tagged ``exc`` with,
    else ``brain``'s active path; its place is :func:`fault_site` in ``folders`` first.
    """
    if not path:
        path = getattr(exc, "actionkit_path", "") or ""
        hook = getattr(exc, "actionkit_hook", "")
        if path and hook:
            path = f"{path}.{hook}"
        elif not path and brain is not None:
            path = brain.active_path()
    return Fault(frame, robot, path, error_line(exc), where=fault_site(exc.__traceback__, folders, exc),
                 name=name)


class FailFastError(Exception):
    """A behaviour raised and the run was asked to stop at the first fault (``--fail-fast``)."""

    def __init__(self, fault: Fault) -> None:
        super().__init__(fault.describe())
        self.fault = fault


class FaultLog:
    """A run's faults: counted per robot, each distinct fault kept (its first occurrence) once.

    ``on_new(fault)`` is called for each distinct fault as it first happens; with
    ``fail_fast`` the first fault raises :class:`FailFastError` instead.
    """

    def __init__(self, on_new: Optional[Callable[[Fault], None]] = None, *, fail_fast: bool = False) -> None:
        self.on_new = on_new
        self.fail_fast = fail_fast
        self.distinct: dict[tuple[str, str, str], Fault] = {}
        self.per_robot: Counter[int] = Counter()

    @property
    def total(self) -> int:
        return sum(self.per_robot.values())

    def add(self, fault: Fault) -> None:
        self.per_robot[fault.robot] += 1
        if self.fail_fast:
            raise FailFastError(fault)
        seen = self.distinct.get(fault.key)
        if seen is not None:
            seen.repeats += 1
            return
        self.distinct[fault.key] = fault
        if self.on_new is not None:
            self.on_new(fault)


class FaultGuard:
    """Wraps a Robot: an exception in its step freezes it for the frame and goes to ``log``.

    The world and the trace writer read ``brain``, ``name``, ``percept`` and ``radio_out``
    from a controller; this forwards them. The guard costs a try block per robot per frame.
    A fault's ``file:line`` is in ``folders`` (the player's) first, see :func:`fault_site`.
    """

    def __init__(self, robot: Robot, log: FaultLog, folders: Iterable[str] = ()) -> None:
        self.robot = robot
        self.log = log
        self.folders = tuple(folders)  # the player's folder: see fault_site
        self.number = robot.number
        self.limits = robot.limits
        self.brain = robot.brain
        self.name = robot.name
        self.radio_out: list[Any] = []

    @property
    def percept(self) -> Any:
        return self.robot.percept

    def step(self, sensors: Sensors) -> Command:
        try:
            command = self.robot.step(sensors)
        except (Exception, SystemExit) as exc:  # the behaviour's bug: freeze this robot this frame
            self.radio_out = []
            self.log.add(fault_from(exc, sensors.frame, self.number, self.brain, self.name,
                                    folders=self.folders))
            return Command(self.limits)
        self.radio_out = self.robot.radio_out
        return command

    def close(self) -> None:
        """Finish the Brain's open runs; a ``finishAction`` that raises is a fault too."""
        try:
            self.robot.close()
        except (Exception, SystemExit) as exc:
            self.log.add(fault_from(exc, self.brain.frameID, self.number, self.brain, self.name,
                                    folders=self.folders))
