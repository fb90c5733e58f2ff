"""Live player sessions (seed 001, chapter 5): play on field2d while editing the player.

A :class:`Session` plays a task with robots driven by a player module and, between frames:

- reloads the player and the project modules it imports when their files change, after
  checking them (``actionkit.reload``); running actions keep their state;
- isolates faults: an exception in a robot's behaviour is recorded with its traceback and
  action path, that robot gets the safe default command (freeze) for the frame, and its
  behaviour runs again next frame; a robot that keeps failing is retried with a growing
  back-off (up to ``MAX_BACKOFF`` frames) so errors cannot flood anything;
- obeys the seed's four pause levels (5.6.1) per robot: ``legs`` (the legs stop, the
  head still moves), ``pause`` (legs and head stop, the behaviour still thinks),
  ``nodna`` (``decideNextAction`` is not called; world model and radio still run) and
  ``stop`` (nothing runs for that robot); ``resume``; the world itself can be held and
  single-stepped N frames;
- answers commands from the keyboard and from :class:`~sim.channel.CommandChannel`, a
  JSON socket on 127.0.0.1 (the seed's base-station ``pyc/N`` commands): status, pause,
  resume, hold, step, reload, eval, exec, get, set, quit. eval, exec, get and set need the
  token the session prints at start.
"""

from __future__ import annotations

import os
import queue
import secrets
import threading
import time
import traceback
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

from actionkit.reload import ModuleWatcher, ReloadResult
from skills.contract import Command
from skills.robot import FRAME_RATE, Robot
from skills.worldmodel import Sensors

from .radio import RadioConfig
from .runner import PlayerModule, build_world, load_player

__all__ = ["PAUSE_LEVELS", "Session", "SessionError"]

PAUSE_LEVELS = ("legs", "pause", "nodna", "stop")
"""The seed's four levels (5.6.1): a legs only, b legs and head, c no decideNextAction, d everything."""
MAX_BACKOFF = 32  # frames a repeatedly failing robot waits between retries, at most
WATCH_PERIOD = 0.05  # s between looks at the watched files
ERRORS_KEPT = 20


class SessionError(Exception):
    """A session command that cannot be carried out (the reply says why)."""


@dataclass
class Fault:
    """One exception in a robot's behaviour."""

    frame: int
    robot: int
    path: str
    error: str
    traceback: str
    repeats: int = 1


@dataclass
class _Guard:
    """Per-robot fault state: consecutive failures and the frame of the next retry."""

    failures: int = 0
    retry_at: int = 0
    faults: int = 0


class SafeRobot:
    """Wraps a Robot for a session: pause levels, fault isolation and back-off."""

    def __init__(self, robot: Robot, session: Session) -> None:
        self.robot = robot
        self.session = session
        self.level: Optional[str] = None
        self.guard = _Guard()
        self.radio_out: list[Any] = []

    # The world and the trace writer read these from a controller.
    @property
    def brain(self) -> Any:
        return self.robot.brain

    @property
    def name(self) -> str:
        return self.robot.name

    @property
    def percept(self) -> Any:
        return self.robot.percept

    def close(self) -> None:
        self.robot.close()

    def step(self, sensors: Sensors) -> Command:
        robot = self.robot
        level = self.level
        frame = sensors.frame
        self.radio_out = []
        if level == "stop":
            return Command(robot.limits)
        if level == "nodna":  # world model and radio go on; the behaviour does not run
            robot.percept = robot.world.update(sensors, 1.0 / FRAME_RATE)
            return Command(robot.limits)
        if self.guard.failures and frame < self.guard.retry_at:
            robot.percept = robot.world.update(sensors, 1.0 / FRAME_RATE)
            return Command(robot.limits)
        try:
            command = robot.step(sensors)
        except Exception as exc:
            self._fault(frame, exc)
            return Command(robot.limits)  # freeze for this frame
        self.guard.failures = 0
        self.radio_out = robot.radio_out
        if level is None:
            return command
        # legs: keep only the head; pause: keep nothing (the behaviour still thought)
        frozen = Command(robot.limits)
        if level == "legs" and command.pan is not None:
            frozen.head(command.pan, command.tilt if command.tilt is not None else 0.0)
        return frozen

    def _fault(self, frame: int, exc: Exception) -> None:
        guard = self.guard
        guard.failures += 1
        guard.faults += 1
        guard.retry_at = frame + min(MAX_BACKOFF, 2 ** (guard.failures - 1))
        path = getattr(exc, "actionkit_path", "") or self.robot.brain.active_path()
        self.session.record_fault(Fault(frame, self.robot.number, path, f"{type(exc).__name__}: {exc}",
                                        "".join(traceback.format_exception(exc))))


@dataclass
class _Request:
    message: dict[str, Any]
    reply: dict[str, Any] = field(default_factory=dict)
    done: threading.Event = field(default_factory=threading.Event)


class Session:
    """A live game: ``run()`` plays until ``quit``; ``submit(message)`` is thread-safe."""

    def __init__(
        self,
        player: str,
        *,
        task: str = "game",
        robots: int = 1,
        opponents: Optional[str] = None,
        opponent_robots: int = 1,
        seed: int = 0,
        speed: float = 1.0,
        radio: RadioConfig = RadioConfig(),
        token: Optional[str] = None,
    ) -> None:
        if not speed > 0:
            raise ValueError(f"Session: speed={speed} must be positive (1.0 is real time)")
        self.player_spec = player
        self.player: PlayerModule = load_player(player)
        self.opponents = load_player(opponents) if opponents else (
            load_player("players.takers") if task != "game" else None)
        self.world = build_world(self.player, robots, self.opponents,
                                 opponent_robots if self.opponents else 0,
                                 seed=seed, radio=radio, task=task)
        self.task = task
        self.speed = speed
        self.token = token or secrets.token_hex(8)
        self.safe: dict[int, SafeRobot] = {}
        for number, controller in list(self.world.controllers.items()):
            wrapped = SafeRobot(controller, self)
            self.safe[number] = wrapped
            self.world.controllers[number] = wrapped  # type: ignore[assignment]
        folders = {str(Path(self.player.module.__file__ or ".").resolve().parent), os.getcwd()}
        self.watcher = ModuleWatcher(self.player.module, folders)
        self.faults: deque[Fault] = deque(maxlen=ERRORS_KEPT)
        self.fault_count = 0
        self.last_reload: Optional[ReloadResult] = None
        self.reloads = 0
        self.held = False
        self.steps_pending = 0
        self.running = False
        self.refused = 0
        self.log: deque[str] = deque(maxlen=200)
        self._requests: queue.Queue[_Request] = queue.Queue()
        self._last_watch = 0.0
        self.frame_rate = 0.0

    # ----- the loop ------------------------------------------------------------------
    def run(self, frames: Optional[int] = None) -> None:
        """Play (at ``speed`` x real time) until ``quit`` or ``frames`` frames."""
        self.running = True
        period = 1.0 / (FRAME_RATE * self.speed)
        next_time = time.perf_counter()
        played = 0
        window: deque[float] = deque(maxlen=30)
        try:
            while self.running and (frames is None or played < frames):
                self._serve()
                now = time.perf_counter()
                if now - self._last_watch >= WATCH_PERIOD:
                    self._last_watch = now
                    self.check_reload()
                if self.held and not self.steps_pending:
                    time.sleep(0.005)
                    next_time = time.perf_counter()
                    continue
                if self.steps_pending:
                    self.steps_pending -= 1
                self.world.step()
                played += 1
                window.append(time.perf_counter())
                if len(window) > 1:
                    self.frame_rate = (len(window) - 1) / (window[-1] - window[0] or 1e-9)
                next_time += period
                delay = next_time - time.perf_counter()
                if delay > 0:
                    time.sleep(delay)
                elif delay < -0.5:
                    next_time = time.perf_counter()  # too far behind: do not race to catch up
        finally:
            self.running = False
            self._serve()

    def check_reload(self) -> Optional[ReloadResult]:
        """Reload if a watched file changed; the result is also kept as ``last_reload``."""
        changed = self.watcher.changed()
        if not changed:
            return None
        roots = [s.robot.brain.root for s in self.safe.values()]
        result = self.watcher.reload(changed, roots)
        self.last_reload = result
        self.reloads += 1
        self.log.append(str(result))
        if result.ok and self.player.module.__name__ in result.reloaded:
            self.player.doc = (self.player.module.__doc__ or "").strip()
            first = self.player.doc.splitlines()[0] if self.player.doc else ""
            self.log.append(f"{self.player.name}: {first}")  # the docstring, on reload too (5.8)
        return result

    def record_fault(self, fault: Fault) -> None:
        self.fault_count += 1
        last = self.faults[-1] if self.faults else None
        if last is not None and last.robot == fault.robot and last.error == fault.error:
            last.repeats += 1  # the same error again: count it, do not list it again
            last.frame = fault.frame
        else:
            self.faults.append(fault)

    # ----- commands ------------------------------------------------------------------
    def submit(self, message: dict[str, Any], timeout: float = 5.0) -> dict[str, Any]:
        """Queue a command for the loop and wait for its reply (any thread)."""
        if not self.running:
            return self.execute(message)
        request = _Request(message)
        self._requests.put(request)
        if not request.done.wait(timeout):
            return {"ok": False, "error": "the session did not answer in time"}
        return request.reply

    def _serve(self) -> None:
        while True:
            try:
                request = self._requests.get_nowait()
            except queue.Empty:
                return
            request.reply = self.execute(request.message)
            request.done.set()

    def execute(self, message: dict[str, Any]) -> dict[str, Any]:
        """Carry out one command now (from the loop's thread); never raises."""
        try:
            return {"ok": True, **self._dispatch(message)}
        except SessionError as exc:
            return {"ok": False, "error": str(exc)}
        except Exception as exc:  # a user expression failed, or a bug: report, keep playing
            return {"ok": False, "error": f"{type(exc).__name__}: {exc}"}

    def _robots(self, message: dict[str, Any]) -> list[SafeRobot]:
        which = message.get("robot", "all")
        if which == "all":
            return list(self.safe.values())
        try:
            return [self.safe[int(which)]]
        except (KeyError, TypeError, ValueError):
            raise SessionError(f"no robot {which!r}; robots are {sorted(self.safe)} or 'all'") from None

    def _namespace(self, robot: SafeRobot) -> dict[str, Any]:
        return {"robot": robot.robot, "root": robot.brain.root, "brain": robot.brain,
                "world": self.world, "percept": robot.percept, "session": self}

    def _dispatch(self, m: dict[str, Any]) -> dict[str, Any]:
        cmd = m.get("cmd")
        if cmd in ("eval", "exec", "get", "set"):
            if not secrets.compare_digest(str(m.get("token", "")), self.token):
                self.refused += 1
                self.log.append(f"refused {cmd}: bad or missing token")
                raise SessionError(f"{cmd} needs the session token (printed when the session started)")
        if cmd == "status":
            return self.status()
        if cmd == "pause":
            level = m.get("level", "pause")
            if level not in PAUSE_LEVELS:
                raise SessionError(f"pause level {level!r}: use one of {', '.join(PAUSE_LEVELS)}")
            for r in self._robots(m):
                r.level = level
            return {"level": level}
        if cmd == "resume":
            for r in self._robots(m):
                r.level = None
            return {}
        if cmd == "hold":
            self.held = True
            return {"frame": self.world.frame}
        if cmd == "go":
            self.held = False
            self.steps_pending = 0
            return {"frame": self.world.frame}
        if cmd == "step":
            n = int(m.get("frames", 1))
            if not 0 < n <= 100_000:
                raise SessionError(f"step frames={n}: use 1 to 100000")
            self.held = True
            self.steps_pending += n
            return {"frame": self.world.frame, "pending": self.steps_pending}
        if cmd == "reload":
            result = self.check_reload()
            return {"reload": str(result) if result else "no file changed"}
        if cmd in ("eval", "exec", "get", "set"):
            robot = self._robots(m)[0]
            namespace = self.player.module.__dict__
            local = self._namespace(robot)
            if cmd == "eval":
                return {"value": repr(eval(str(m["expr"]), namespace, local))}
            if cmd == "exec":
                exec(str(m["code"]), namespace, local)
                return {}
            target = eval(str(m.get("object", "root")), namespace, local)
            if cmd == "get":
                return {"value": repr(getattr(target, str(m["name"])))}
            setattr(target, str(m["name"]), m["value"])
            return {}
        if cmd == "quit":
            self.running = False
            return {}
        raise SessionError(f"unknown command {cmd!r}; use status, pause, resume, hold, go, step, "
                           "reload, eval, exec, get, set or quit")

    def status(self) -> dict[str, Any]:
        """What the console shows: frame, rate, ball, robots' paths and levels, reloads, errors."""
        x, y, _, _ = self.world.ball_state
        return {
            "frame": self.world.frame,
            "frame_rate": round(self.frame_rate, 1),
            "held": self.held,
            "ball": [round(x, 3), round(y, 3)],
            "robots": [{"number": n, "name": r.name, "path": r.brain.active_path(),
                        "role": str(getattr(r.brain.root, "role", "") or ""),
                        "level": r.level, "faults": r.guard.faults} for n, r in self.safe.items()],
            "reloads": self.reloads,
            "last_reload": str(self.last_reload) if self.last_reload else None,
            "faults": [f"frame {f.frame} robot {f.robot} {f.path}: {f.error}"
                       + (f" (x{f.repeats})" if f.repeats > 1 else "") for f in self.faults],
            "refused": self.refused,
        }
