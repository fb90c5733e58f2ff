"""The walk trial (seed 001, 2.4): seconds to walk a straight course on MuJoCo, for the pool.

``walk_time(policy, seed)`` is an ``Evaluate`` (``sim.learning.pool``): the 12 numbers of
``policy`` become a ``WalkParams`` (``walk_of``), one robot stands at a seeded start pose and
walks straight ahead at the walk's top speed until its torso has gone ``COURSE_LENGTH`` along
its start heading; the value is that time in s (lower is better). A policy outside
``WALK_BOUNDS`` or rejected by ``WalkParams``, a fall, a step out of the corridor or a course
not done within ``TIME_LIMIT`` scores ``TOO_SLOW``. Only the walk is learned: the robot
(masses, servo limits) is the scene's ERS-7 as it is::

    walk_time(DEFAULT_POLICY, 0)             # about 4.7 s: 1.5 m at about 0.32 m/s
    walk_of(policy_of(DEFAULT_WALK)) == DEFAULT_WALK

The command: the contract clamps a forward walk at ``RobotLimits.max_forward`` (0.34 m/s, the
seed's figure), so a learned walk could never show more. The top speed must come from the
walk (issue 15): the trial commands the gait itself at ``top_speed(walk)``, the speed at which
a stance slides a full ellipse width (``EllipticalWalk`` caps the stride there; a larger
command walks the same). For the hand-set walk that is exactly 0.34 m/s, the contract's top
command. The robot still takes a contract ``Command`` each frame (head level); only its
forward speed is set on the gait after ``apply``, before the physics.
"""

from __future__ import annotations

import math
import random
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields
from types import MappingProxyType
from typing import Optional

from skills.contract import ERS7, Command

from ..learning.algorithm import Policy
from ..learning.pool import TOO_SLOW
from . import params as P
from .body import MjRobot
from .gait import DEFAULT_WALK, WalkParams, WalkParamsError
from .world import MujocoWorld

__all__ = [
    "CORRIDOR_HALF_WIDTH", "COURSE_LENGTH", "DEFAULT_POLICY", "START_BOX", "TIME_LIMIT", "WALK_BOUNDS",
    "WalkRun", "in_bounds", "policy_of", "run_course", "top_speed", "walk_of", "walk_time",
]

COURSE_LENGTH = 1.5  # m along the start heading: ~5 s at the hand-set speed, 10 cycles and more
CORRIDOR_HALF_WIDTH = 0.3  # m either side of the start line: about the ERS-7's body length (0.31 m);
# the hand-set walk veers up to 0.25 m over the course (seeds 0-11 and 100-159)
TIME_LIMIT = 10.0  # s: the course at 0.15 m/s, the straight-walk test's floor (tests/sim/mujoco)
START_BOX = ((-1.0, -0.6), (-0.4, 0.4), (-0.3, 0.3))  # x, y (m) and heading (rad) ranges of the start:
# the course, corridor and body stay 1 m and more inside the 5.4 x 3.6 m field's walls

_W = P.THIGH + P.SHANK + P.PAW_RADIUS - 0.005  # WalkParams' own top hip height (the leg's reach)

WALK_BOUNDS: Mapping[str, tuple[float, float]] = MappingProxyType({
    # Ellipse widths, the stride per stance: under 2 cm the course takes over the time limit at
    # any pg in bounds; 0.14 m is WalkParams' cap (half a stride, 7 cm, either side of home).
    "front_width": (0.02, 0.14),
    # Step heights: a swing paw must clear the carpet by more than nothing (5 mm); 5 cm lifts
    # the paw a third of the leg's length, 1 cm inside WalkParams' 6 cm.
    "front_height": (0.005, 0.05),
    "rear_width": (0.02, 0.14),
    "rear_height": (0.005, 0.05),
    # Forward offsets of home: 4 cm plus half the widest stride (7 cm) is 11 cm, the leg's
    # horizontal reach at the hand-set hip height (sqrt(0.145^2 - 0.093^2)).
    "ffo": (-0.04, 0.04),
    # Outward offsets: inward by more than 3 cm the paws of a side-by-side pair come within
    # 4 cm of each other under the 10 cm wide body (hips 5 cm out); 5 cm out splays a leg
    # 28 degrees at the hand-set hip height, WalkParams allows 6 cm.
    "fso": (-0.03, 0.05),
    "bfo": (-0.04, 0.04),
    "bso": (-0.03, 0.05),
    # Hip heights: at 6 cm the torso's belly is 5 cm over the carpet (hip 2.5 cm below the
    # torso centre, 3.5 cm half height), room for a 5 cm step; WalkParams' top (the leg near
    # straight) less 2 cm, so a stance paw can still reach out half a stride.
    "hf": (0.06, _W - 0.02),
    "hb": (0.06, _W - 0.02),
    # Joint frames per half step (rounded to an int): 10 (83 ms, a third of the hand-set 30)
    # to 60 (0.5 s, a stroll; the seed's NormalWalk has 40), inside WalkParams' [4, 200].
    "pg": (10.0, 60.0),
    # Turning adjustment: a straight walk does not use it; bounded around the hand-set 1.3 so
    # the learned walk still turns near the commanded rate.
    "ta": (0.5, 3.0),
})
"""Each WalkParams field's (low, high) bound for learning, in field order, inside WalkParams' own."""

_NAMES = tuple(f.name for f in fields(WalkParams))
assert _NAMES == tuple(WALK_BOUNDS), "WALK_BOUNDS must list WalkParams' fields in order"


def policy_of(walk: WalkParams) -> Policy:
    """The 12-number policy of ``walk``, in WalkParams' field order (``pg`` as a float)."""
    return tuple(walk.as_vector())


def walk_of(policy: Sequence[float]) -> WalkParams:
    """The WalkParams of a 12-number policy (``pg`` rounded to an int); WalkParamsError if it rejects them."""
    if len(policy) != len(_NAMES):
        raise ValueError(f"walk_of: a walk policy has {len(_NAMES)} numbers ({', '.join(_NAMES)}), "
                         f"got {len(policy)}")
    values: dict[str, float | int] = {name: float(v) for name, v in zip(_NAMES, policy, strict=True)}
    if not math.isfinite(values["pg"]):
        raise WalkParamsError(f"WalkParams.pg={values['pg']}: must be an int in [4, 200] joint frames")
    values["pg"] = round(values["pg"])
    return WalkParams(**values)  # type: ignore[arg-type]


def in_bounds(policy: Sequence[float]) -> bool:
    """Whether every number of ``policy`` lies within its ``WALK_BOUNDS``."""
    return len(policy) == len(_NAMES) and all(
        lo <= float(v) <= hi for v, (lo, hi) in zip(policy, WALK_BOUNDS.values(), strict=True))


def top_speed(walk: WalkParams) -> float:
    """The walk's top forward speed in m/s: a full ellipse width slid per half step (0.34 hand-set)."""
    return min(walk.front_width, walk.rear_width) / (walk.pg * P.JOINT_FRAME)


DEFAULT_POLICY: Policy = policy_of(DEFAULT_WALK)
"""The hand-set walk's policy."""


class _CourseWorld(MujocoWorld):
    """A MujocoWorld whose one robot's gait walks straight at ``forward`` m/s past the contract's clamp."""

    forward = 0.0

    def _physics(self) -> None:
        robot = self.bodies[0]
        if robot.special is None and not robot.fallen:
            robot.gait.command(self.forward, 0.0, 0.0)
        super()._physics()


def _command() -> Command:
    c = Command(ERS7)
    c.walk(ERS7.max_forward, 0.0, 0.0)  # the contract's top command; the gait is then set faster
    c.head(0.0, 0.0)
    return c


@dataclass(frozen=True)
class WalkRun:
    """One walk over the course: ``seconds`` to finish it, or None with why it failed."""

    seconds: Optional[float]
    fell: bool = False
    left_corridor: bool = False
    along: float = 0.0  # m gone along the course when it ended

    @property
    def speed(self) -> float:
        """Mean speed over the course in m/s (0 if it did not finish)."""
        return COURSE_LENGTH / self.seconds if self.seconds else 0.0


def run_course(walk: WalkParams, seed: int) -> WalkRun:
    """Walk the course once with ``walk`` from the start pose of ``seed`` (``random.Random(seed)``)."""
    rng = random.Random(seed)
    (x_lo, x_hi), (y_lo, y_hi), (a_lo, a_hi) = START_BOX
    pose = (rng.uniform(x_lo, x_hi), rng.uniform(y_lo, y_hi), rng.uniform(a_lo, a_hi))
    world = _CourseWorld(seed=seed, walk=walk)
    world.forward = top_speed(walk)
    robot = world.add_robot(1, 0, pose)
    assert isinstance(robot, MjRobot)
    world.place_ball(2.5, 1.6)  # out of the way, in a corner
    world.build()
    x0, y0 = robot.x, robot.y
    c, s = math.cos(pose[2]), math.sin(pose[2])
    command = _command()
    last = 0.0
    for frame in range(1, int(TIME_LIMIT / P.FRAME_TIME) + 1):
        world.step({1: command})
        dx, dy = robot.x - x0, robot.y - y0
        along, across = c * dx + s * dy, -s * dx + c * dy
        if robot.fallen:
            return WalkRun(None, fell=True, along=along)
        if not abs(across) <= CORRIDOR_HALF_WIDTH:  # a NaN pose leaves it too
            return WalkRun(None, left_corridor=True, along=along)
        if along >= COURSE_LENGTH:  # the time it crossed the line, between two frames
            share = (COURSE_LENGTH - last) / (along - last) if along > last else 1.0
            return WalkRun((frame - 1 + share) * P.FRAME_TIME, along=along)
        last = along
    return WalkRun(None, along=last)


def walk_time(policy: Sequence[float], seed: int) -> float:
    """Seconds the walk ``policy`` takes over the course from start ``seed``; ``TOO_SLOW`` if it fails.

    An ``Evaluate`` for ``sim.learning.EvaluationPool``: out of ``WALK_BOUNDS``, rejected by
    WalkParams, fallen, out of the corridor or over ``TIME_LIMIT`` all score ``TOO_SLOW``.
    """
    if not in_bounds(policy):
        return TOO_SLOW
    try:
        walk = walk_of(policy)
    except WalkParamsError:
        return TOO_SLOW
    run = run_course(walk, seed)
    return TOO_SLOW if run.seconds is None else run.seconds
