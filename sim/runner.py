"""Load player modules and play them on any registered simulator: the engine behind ``actionkit run``.

A player module is plain Python: its docstring describes it (printed when it loads) and
it defines ``make_root(info: RobotInfo) -> Action``, called once per robot so robots
never share action state. ``load_player`` takes a file path (``players/ball_chaser.py``)
or a dotted module name (``players.ball_chaser``).

:func:`play` isolates faults as a live session does (``sim.fault``): a robot whose
behaviour raises freezes for that frame and plays on, and the run counts the faults.
A team fields at most :func:`max_team_size` robots (7 on the default field).
"""

from __future__ import annotations

import importlib
import importlib.util
import math
import os
import sys
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any, Optional

from actionkit import Action
from skills.contract import ERS7, FRAME_RATE, RobotLimits
from skills.robot import Robot, RobotInfo

from .fault import FaultGuard, FaultLog, error_line, fault_site, init_site, shown_file
from .field import FieldSpec
from .radio import Radio, RadioConfig
from .registry import SimulatorError
from .registry import simulator as get_simulator
from .registry import task as get_task
from .task import KEEPAWAY_REGION, max_team_size
from .trace import TraceWriter
from .world import World

__all__ = [
    "KEEPAWAY_REGION", "MatchResult", "PlayerError", "PlayerModule", "build_world", "load_player",
    "max_team_size", "play",
]


MODULES_SUGGESTED = 3  # player modules named when a folder is given instead of one
MODULES_SCANNED = 200  # .py files of that folder looked at, at most


class PlayerError(Exception):
    """A player module could not be loaded or does not follow the player contract."""


@dataclass
class PlayerModule:
    """A loaded player: its name, docstring and ``make_root`` factory."""

    name: str
    doc: str
    make_root: Callable[[RobotInfo], Action]
    module: ModuleType

    @property
    def robot(self) -> Optional[RobotLimits]:
        """The robot profile the module's ``ROBOT`` names (a NAO team's ``skills.nao.NAO``), if any."""
        robot = getattr(self.module, "ROBOT", None)
        if robot is not None and not isinstance(robot, RobotLimits):
            raise PlayerError(f"player {self.name}: ROBOT = {robot!r} is not a skills.contract.RobotLimits "
                              "profile; set it to one (skills.nao.NAO) or leave it out (an ERS-7)")
        return robot

    @property
    def folder(self) -> str:
        """The folder of the module's file: a fault's ``file:line`` is looked for there first."""
        return str(Path(self.module.__file__ or ".").resolve().parent)


def load_player(spec: str, role: str = "player") -> PlayerModule:
    """Import a player from a path or a dotted name and check its ``make_root``.

    ``role`` names what the module is for in error messages (``opponents``, ``takers``).
    """
    path = Path(spec)
    what = f"{role} module {spec!r}"
    try:
        if path.is_dir():
            raise PlayerError(f"{what} is a folder, not a player module; {_modules_in(path)}")
        if spec.endswith(".py") or path.exists():
            if not path.is_file():
                raise PlayerError(f"{what}: no such file; " + (
                    _players_hint(spec) or "give a path to a .py file or a dotted module name such "
                                           "as players.ball_chaser"))
            name = f"actionkit_player_{path.stem}"
            mod_spec = importlib.util.spec_from_file_location(name, path)
            if mod_spec is None or mod_spec.loader is None:
                raise PlayerError(f"{what}: cannot be imported as a module; give a .py file (a player "
                                  "module defining make_root(info))")
            module = importlib.util.module_from_spec(mod_spec)
            sys.modules[name] = module
            mod_spec.loader.exec_module(module)
            label = path.stem
        else:
            module = importlib.import_module(spec)
            label = spec.rsplit(".", 1)[-1]
    except PlayerError:
        raise
    except ImportError as exc:
        missing = isinstance(exc, ModuleNotFoundError) and exc.name == spec
        hint = _players_hint(spec) if missing else ""
        raise PlayerError(f"{what}: cannot import it ({exc})" + (f"; {hint}" if hint else "")) from exc
    except SyntaxError as exc:
        raise PlayerError(f"{what}: SyntaxError at {exc.filename}:{exc.lineno}: {exc.msg}; fix the "
                          "module and run again") from exc
    except SystemExit as exc:
        raise PlayerError(f"{what}: importing it called sys.exit({exc.code!r}) at "
                          f"{fault_site(exc.__traceback__)}; a player module only defines make_root(info) "
                          "(put a script's code under if __name__ == '__main__':)") from exc
    except Exception as exc:
        raise PlayerError(f"{what}: importing it raised {error_line(exc)} "
                          f"at {fault_site(exc.__traceback__)}") from exc
    make_root = getattr(module, "make_root", None)
    if not callable(make_root):
        raise PlayerError(
            f"{what} defines no make_root(info) function; add one that returns a "
            "fresh root Action for each robot"
        )
    return PlayerModule(label, (module.__doc__ or "").strip(), make_root, module)


def _modules_in(folder: Path) -> str:
    """What to give instead of ``folder``: up to MODULES_SUGGESTED of its .py files that define
    ``make_root`` (read as text, not imported), or to give a .py file."""
    found = []
    for file in sorted(folder.glob("*.py"))[:MODULES_SCANNED]:
        try:
            text = file.read_text(encoding="utf-8", errors="replace")
        except OSError:
            continue
        if "def make_root(" in text:
            found.append(str(file))
    if not found:
        return (f"no .py file in it defines make_root(info); give a player module, a .py file that "
                f"does, e.g. {folder / 'my_player.py'}")
    more = ", ..." if len(found) > MODULES_SUGGESTED else ""
    return f"give a player module in it: {', '.join(found[:MODULES_SUGGESTED])}{more}"


def _players_hint(spec: str) -> str:
    """``did you mean players.NAME?`` when ``spec`` (``goalie``, ``goalie.py``) names a module of
    the installed players package, else ``""``."""
    stem = spec[:-3] if spec.endswith(".py") else spec
    if not stem.isidentifier():
        return ""
    try:
        found = importlib.util.find_spec(f"players.{stem}")
    except (ImportError, ValueError):  # no players package, or a broken one
        return ""
    if found is None or not found.origin:
        return ""
    relative = os.path.relpath(found.origin)
    file = found.origin if relative.startswith("..") else relative
    return f"did you mean players.{stem} (the file {file})?"


@dataclass
class MatchResult:
    """What a run did: frames, wall time, score, per-robot stats."""

    frames: int
    seconds: float
    wall_time: float
    score: list[int]
    robots: list[dict[str, Any]] = field(default_factory=list)
    events: list[tuple[int, str]] = field(default_factory=list)
    episodes: list[float] = field(default_factory=list)  # keepaway episode durations (s)
    episodic: bool = False  # the task's referee counts episodes (keepaway) rather than goals
    faults: FaultLog = field(default_factory=FaultLog)  # exceptions in behaviours, per robot
    interrupted: bool = False  # stopped early (Ctrl-C): ``frames`` were played

    def episode_stats(self) -> tuple[float, float, int]:
        """(mean episode seconds, half-width of its 95 % confidence interval, episodes)."""
        return mean_ci(self.episodes)

    @property
    def realtime_factor(self) -> float:
        return self.seconds / self.wall_time if self.wall_time > 0 else math.inf


def mean_ci(values: list[float]) -> tuple[float, float, int]:
    """Mean, 95 % confidence half-width (normal approximation) and count of ``values``."""
    n = len(values)
    if n == 0:
        return math.nan, math.nan, 0
    mean = sum(values) / n
    if n == 1:
        return mean, math.inf, 1
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    return mean, 1.96 * sd / math.sqrt(n), n


def _make(player: PlayerModule, info: RobotInfo) -> Action:
    try:
        root = player.make_root(info)
    except (Exception, SystemExit) as exc:
        tb = exc.__traceback__
        if tb is not None and tb.tb_next is None:  # the call itself failed: make_root's signature
            code = getattr(player.make_root, "__code__", None)
            where = shown_file(code.co_filename, code.co_firstlineno) if code else player.name
        else:
            where = fault_site(tb, [player.folder], exc)
        raise PlayerError(
            f"player {player.name}: make_root(info) for robot {info.number} raised "
            f"{error_line(exc)} at {where}; fix make_root"
        ) from exc
    if not isinstance(root, Action):
        raise PlayerError(
            f"player {player.name}: make_root returned {root!r}, not an Action instance"
        )
    if not root.engine_initialised:
        cls = type(root)
        site = init_site(cls)
        where = shown_file(*site) if site else player.name
        raise PlayerError(
            f"player {player.name}: make_root returned a {cls.__name__} whose __init__ ({where}) did "
            f"not run Action.__init__; call super().__init__() in {cls.__name__}.__init__"
        )
    return root


def _robot(player: PlayerModule, root: Action, number: int, side: int, limits: RobotLimits) -> Robot:
    """The Robot (and its Brain) on ``root``; a PlayerError naming the player if it cannot be built."""
    try:
        return Robot(root, number, side, limits=limits, name=f"{player.name}{number}")
    except Exception as exc:
        raise PlayerError(
            f"player {player.name}: no Brain can be built on the {type(root).__name__} make_root "
            f"returned for robot {number}: {error_line(exc)} at "
            f"{fault_site(exc.__traceback__, [player.folder], exc)}; fix make_root"
        ) from exc


def build_world(
    team: PlayerModule,
    robots: int = 1,
    opponents: Optional[PlayerModule] = None,
    opponent_count: int = 0,
    *,
    seed: int = 0,
    spec: FieldSpec = FieldSpec(),
    radio: RadioConfig = RadioConfig(),
    task: str = "game",
    sim: str = "field2d",
    limits: RobotLimits = ERS7,
) -> World:
    """A field with ``robots`` of ``team`` (team 0) and ``opponent_count`` of ``opponents``.

    ``task`` and ``sim`` name a registered task and simulator (``sim.registry``: game,
    keepaway-2v1, keepaway-3v2; field2d, mujoco; or ones a package adds); a ValueError
    names the ones there are. A task that fixes its team sizes (keepaway) overrides the
    counts; its opponents are then the takers. ``limits`` is the robots' profile
    (``skills.contract.RobotLimits``), handed to the simulator, the Robot and ``RobotInfo``,
    except for a team whose module names its own in ``ROBOT`` (the NAO offender's).
    """
    try:
        simulator, setup_task = get_simulator(sim), get_task(task)
    except SimulatorError as exc:
        raise ValueError(str(exc)) from exc
    if setup_task.sizes is not None:
        robots, opponent_count = setup_task.sizes
    if setup_task.needs_opponents and opponents is None:
        raise ValueError(f"task {task}: needs an opponents player (--opponents)")
    setup = setup_task.setup(spec, robots, opponent_count if opponents is not None else 0)
    world = simulator.world(spec, seed=seed, radio=Radio(radio, seed=seed + 1))
    world.ball_start = setup.ball
    world.place_ball(*setup.ball)
    sides = [(0, team, setup.team)]
    if opponents is not None and setup.opponents:
        sides.append((1, opponents, setup.opponents))
    referee = setup.referee
    number = 1
    for side, player, poses in sides:
        count = len(poses)
        team_limits = world.profile(player.robot or limits)
        for index, pose in enumerate(poses):
            info = RobotInfo(number, side, index, count, spec.length, spec.width, spec.goal_width,
                             setup.region, team_limits, spec.penalty_width, spec.penalty_depth)
            root = _make(player, info)
            controller = _robot(player, root, number, side, team_limits)
            world.add_robot(number, side, pose, controller, team_limits)
            number += 1
    world.referee = referee
    referee.attach(world)
    return world


def play(
    world: World,
    seconds: float,
    *,
    trace: Optional[str] = None,
    players: Optional[dict[int, str]] = None,
    progress: Optional[Callable[[int, int], None]] = None,
    faults: Optional[FaultLog] = None,
    stop: Optional[Callable[[], bool]] = None,
    folders: Iterable[str] = (),
) -> MatchResult:
    """Run ``world`` for ``seconds`` of game time (less if its referee says the game is
    ``finished``: a match's full time); write a trace if asked.

    A behaviour that raises freezes its robot for that frame and goes on next frame; the
    fault goes to ``faults`` (a :class:`~sim.fault.FaultLog`: pass one with
    ``fail_fast=True`` to stop at the first, it then propagates as FailFastError after the
    trace is closed). ``stop()``, asked before every frame, ends the run early (Ctrl-C):
    the result then says ``interrupted`` and counts the frames played. A fault's file:line
    is looked for in ``folders`` first (the players' :attr:`PlayerModule.folder`).
    ``progress(i, n)`` is called every 30 frames. ``walked_m`` is the path a robot walked:
    the referee's placements (kick-off and episode resets) are jumps, not walking, and are
    left out.
    """
    if not (math.isfinite(seconds) and seconds > 0):
        raise ValueError(f"play: seconds={seconds} must be a finite number > 0")
    frames = max(1, int(round(seconds * FRAME_RATE)))
    log = faults if faults is not None else FaultLog()
    originals = dict(world.controllers)
    folders = tuple(folders)
    for number, controller in originals.items():
        if isinstance(controller, Robot):
            world.controllers[number] = FaultGuard(controller, log, folders)
    writer = TraceWriter(trace, world, players or {}) if trace else None
    if writer is not None:
        world.observers.append(writer)
    events: list[tuple[int, str]] = []
    robots = list(world.robots)
    walked = [0.0] * len(robots)  # path length per robot, in the order of ``robots``
    last = [r.pose for r in robots]
    since = [r.frames for r in robots]  # frames since the robot was last placed (0 after a reset)
    hypot = math.hypot
    referee: Any = world.referee
    ends = getattr(referee, "finished", None) is not None  # a match referee ends the game itself
    played = 0
    interrupted = False
    start = time.perf_counter()
    try:
        for i in range(frames):
            if stop is not None and stop():
                interrupted = True
                break
            world.step()
            played += 1
            for k, r in enumerate(robots):
                pose, placed = r.pose, r.frames
                if placed > since[k]:  # it walked; a placement by the referee resets the count
                    walked[k] += hypot(pose[0] - last[k][0], pose[1] - last[k][1])
                last[k], since[k] = pose, placed
            if world.events:
                events.extend((world.frame, e) for e in world.events)
                if ends and referee.finished:
                    break
            if progress is not None and i % 30 == 0:
                progress(i, frames)
    finally:
        wall = time.perf_counter() - start
        stats: list[dict[str, Any]] = []
        for r, distance in zip(robots, walked, strict=True):
            c = world.controllers.get(r.number)
            stats.append({"number": r.number, "team": r.team, "name": c.name if c else "",
                          "walked_m": distance, "path": c.brain.active_path() if c else ""})
        fail_fast, log.fail_fast = log.fail_fast, False  # a finishAction raising at close is counted
        for c in world.controllers.values():
            c.close()
        log.fail_fast = fail_fast
        for entry in stats:
            entry["faults"] = log.per_robot[entry["number"]]
        world.controllers.update(originals)
        if writer is not None:
            writer.close()
            world.observers.remove(writer)
    score = list(getattr(world.referee, "score", (0, 0)))
    episodic = hasattr(world.referee, "episodes")
    episodes = list(getattr(world.referee, "episodes", ()))
    return MatchResult(played, played / FRAME_RATE, wall, score, stats, events, episodes, episodic, log,
                       interrupted)
