"""What a robot's head camera and infrared sensor report, with noise, misses and blur.

The camera model of every simulator: it reads one small value, an :class:`Eye` (where the
robot and its camera are, where the camera looks, how fast it turns, whether the ball is
under the chin, the field of view), so field2d, MuJoCo or any other simulator uses it by
building an Eye from its own bodies each frame.

The ball is seen only inside the camera's horizontal and vertical field of view (the
vertical one follows the head tilt and the camera height, so a head pushed down sees
only the carpet right in front), within range, and not while held under the chin. A
sighting misses more often, and is noisier, far away and while the camera turns fast
(motion blur). Distance noise grows with distance (``DIST_SD``). The ERS-7 camera's
numbers are ``sim.ers7``'s.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Final, NamedTuple, Optional, final

from skills.worldmodel import BallSighting, RobotSighting

from . import ers7 as P
from .field import BALL_RADIUS, FieldSpec
from .noise import Noise

__all__ = [
    "HFOV", "VFOV", "Eye", "FieldGeometry", "goal_fill", "infrared_at", "see_ball", "see_robots",
]

HFOV: Final[float] = P.HFOV
"""The ERS-7 camera's horizontal field of view (rad): an :class:`Eye`'s default."""
VFOV: Final[float] = P.VFOV
"""Its vertical field of view (rad)."""


_EYE_FIELDS = ("x", "y", "heading", "cam_x", "cam_y", "cam_z", "pan", "tilt", "spin", "held", "team",
               "hfov", "vfov")


@final
class Eye:
    """Where one robot and its head camera are this frame: all the camera model reads.

    ``x``, ``y``, ``heading``: the robot's body on the field (sightings are measured from
    it, and other robots are seen there); ``cam_x``, ``cam_y``, ``cam_z``: the camera's
    position, ``cam_z`` its height over the carpet; ``pan``, ``tilt``: where it looks
    relative to the body; ``spin``: how fast it turns (rad/s, body turn plus pan rate: the
    motion blur); ``held``: the ball is under the chin; ``team``; ``hfov``, ``vfov``: the
    field of view. A value: its fields are ``Final`` (mypy checks; compiled, they cannot
    be written). A slotted class rather than a NamedTuple: its fields read as fast as a
    robot's, and compiled it is a C struct.

    >>> Eye(0.0, 0.0, 0.0, 0.17, 0.0, 0.2, 0.0, -0.3, 0.0, False, 0).hfov == HFOV
    True
    """

    __slots__ = _EYE_FIELDS

    def __init__(self, x: float, y: float, heading: float, cam_x: float, cam_y: float, cam_z: float,
                 pan: float, tilt: float, spin: float, held: bool, team: int,
                 hfov: float = HFOV, vfov: float = VFOV) -> None:
        self.x: Final = x
        self.y: Final = y
        self.heading: Final = heading
        self.cam_x: Final = cam_x
        self.cam_y: Final = cam_y
        self.cam_z: Final = cam_z
        self.pan: Final = pan
        self.tilt: Final = tilt
        self.spin: Final = spin
        self.held: Final = held
        self.team: Final = team
        self.hfov: Final = hfov
        self.vfov: Final = vfov

    def __repr__(self) -> str:
        return "Eye(" + ", ".join(f"{name}={getattr(self, name)!r}" for name in _EYE_FIELDS) + ")"


# Bearings are wrapped to [-pi, pi) inline, as (angle + _PI) % _TWO_PI - _PI, and the
# module's constants are module-level names: this code runs for every robot every frame.
# They are Final, so compiled code reads them as C constants (a module global that is not
# Final is a dictionary lookup and an unboxing per read), and math.cos, sin, tan and sqrt
# are called as math.<name>: compiled, that is the C library call (the same function the
# math module calls), where an alias (_cos = math.cos) is a Python call with boxed floats.
_PI: Final[float] = math.pi
_TWO_PI: Final[float] = 2 * math.pi
_BALL_CENTRE: Final[float] = BALL_RADIUS  # m above the carpet
_ROBOT_CENTRE: Final[float] = 0.15  # m above the carpet: where the camera aims at a robot
_BALL_RANGE: Final[float] = P.BALL_RANGE
_ROBOT_RANGE: Final[float] = P.ROBOT_RANGE
_MISS_BASE: Final[float] = P.MISS_BASE
_MISS_PER_METRE: Final[float] = P.MISS_PER_METRE
_BLUR_ONSET: Final[float] = P.BLUR_ONSET
_BLUR_MISS: Final[float] = P.BLUR_MISS
_DIST_SD_0: Final[float] = P.DIST_SD[0]
_DIST_SD_1: Final[float] = P.DIST_SD[1]
_DIST_SD_2: Final[float] = P.DIST_SD[2]
_HEADING_SD_0: Final[float] = P.HEADING_SD[0]
_HEADING_SD_1: Final[float] = P.HEADING_SD[1]
_IR_RANGE: Final[float] = P.IR_RANGE
_IR_SD: Final[float] = P.IR_SD
_BALL_R2: Final[float] = BALL_RADIUS * BALL_RADIUS
_atan2: Final = math.atan2  # no C counterpart in mypyc: a Python call, from a C static
_hypot: Final = math.hypot
_FOV_BAND: Final[float] = 1e-7  # rad either side of a field of view's edge: the exact test decides
_QUICK_FOV: Final[float] = 1.5  # rad: a half field of view below this has the quick test first
_CHIN_BLIND_TILT: Final[float] = P.CHIN_BLIND_TILT
_CHIN_BLIND_RANGE: Final[float] = P.CHIN_BLIND_RANGE
_GOAL_SIGHT: Final[float] = P.GOAL_SIGHT
_N_GOAL_RAYS: Final[int] = P.GOAL_RAYS


def _goal_rays(hfov: float) -> tuple[float, ...]:
    """The goal-colour rays' bearings off the camera's axis, evenly across ``hfov``."""
    return tuple((i / (_N_GOAL_RAYS - 1) - 0.5) * hfov for i in range(_N_GOAL_RAYS))


_GOAL_RAYS: Final[tuple[float, ...]] = _goal_rays(HFOV)
# NamedTuples built in the frame loop: tuple.__new__(Cls, fields) makes the same tuple as
# Cls(*fields) without the Python-level __new__ that namedtuple generates (all fields given).
_new: Final = tuple.__new__


def see_ball(eye: Eye, bx: float, by: float, rng: Noise) -> Optional[BallSighting]:
    """A noisy sighting of the ball at (bx, by), or None if it is not seen this frame.

    Seen only inside the field of view (horizontal: around the head's pan; vertical:
    around its tilt, at the ball centre's depression angle) and range; a sighting misses
    with a probability growing with distance and motion blur.
    """
    if eye.held:
        return None  # under the chin, out of the camera's sight
    dx, dy = bx - eye.cam_x, by - eye.cam_y
    d_cam = _hypot(dx, dy)
    if d_cam > _BALL_RANGE or d_cam < 1e-6:
        return None
    a = eye.heading
    if abs((_atan2(dy, dx) - a - eye.pan + _PI) % _TWO_PI - _PI) > eye.hfov / 2:
        return None
    tilt = eye.tilt
    if abs(-_atan2(eye.cam_z - _BALL_CENTRE, d_cam) - tilt) > eye.vfov / 2:
        return None
    if tilt < _CHIN_BLIND_TILT and d_cam < _CHIN_BLIND_RANGE:
        return None  # head pushed down: the chin and mouth hide a ball right below
    rate = abs(eye.spin)
    blur = rate - _BLUR_ONSET if rate > _BLUR_ONSET else 0.0
    blur_miss = _BLUR_MISS * blur
    if rng.uniform() < _MISS_BASE + _MISS_PER_METRE * d_cam + (blur_miss if blur_miss < 0.8 else 0.8):
        return None
    dx, dy = bx - eye.x, by - eye.y
    d = _hypot(dx, dy)
    heading = (_atan2(dy, dx) - a + _PI) % _TWO_PI - _PI
    sd_d = _DIST_SD_0 + _DIST_SD_1 * d + _DIST_SD_2 * d * d
    sd_h = _HEADING_SD_0 + _HEADING_SD_1 * d + 0.05 * blur
    normal = rng.normal
    seen_d = d + normal() * sd_d
    return _new(BallSighting, (seen_d if seen_d > 0.0 else 0.0, heading + normal() * sd_h, sd_d, sd_h))


def see_robots(eye: Eye, others: Sequence[Eye], rng: Noise) -> tuple[RobotSighting, ...]:
    """Noisy sightings of the other robots (their Eyes: where their bodies are, their team)
    inside the field of view (as for the ball)."""
    cx, cy, x, y, a = eye.cam_x, eye.cam_y, eye.x, eye.y, eye.heading
    pan, tilt, team = eye.pan, eye.tilt, eye.team
    half_hfov, half_vfov = eye.hfov / 2, eye.vfov / 2
    drop = eye.cam_z - _ROBOT_CENTRE  # camera height over a robot's centre
    uniform, normal = rng.uniform, rng.normal
    # A robot well outside the horizontal field of view is told by the sine and cosine of its
    # bearing off the camera's axis, without the arctangent: only a bearing within _FOV_BAND
    # of the edge takes the exact test, so every decision is the exact test's.
    quick = half_hfov < _QUICK_FOV
    ca, sa = math.cos(a + pan), math.sin(a + pan)
    tan_out = math.tan(half_hfov + _FOV_BAND) if quick else 0.0
    tan_in = math.tan(half_hfov - _FOV_BAND) if quick else 0.0
    out = []
    for other in others:
        ox, oy = other.x, other.y
        dx, dy = ox - cx, oy - cy
        inside = False
        if quick:
            along = ca * dx + sa * dy
            across = sa * dx - ca * dy
            if across < 0.0:
                across = -across
            if along <= 0.0 or across > tan_out * along:
                continue  # behind the camera, or well beside its field of view
            inside = across < tan_in * along
        d_cam = _hypot(dx, dy)
        if d_cam > _ROBOT_RANGE or d_cam < 1e-6:
            continue
        if not inside and abs((_atan2(dy, dx) - a - pan + _PI) % _TWO_PI - _PI) > half_hfov:
            continue
        if abs(-_atan2(drop, d_cam) - tilt) > half_vfov:
            continue
        if uniform() < _MISS_BASE + _MISS_PER_METRE * d_cam:
            continue
        dx, dy = ox - x, oy - y
        d = _hypot(dx, dy)
        seen_d = d + normal() * (0.03 + 0.05 * d)
        out.append(_new(RobotSighting, (-1, other.team == team, seen_d if seen_d > 0.0 else 0.0,
                                        (_atan2(dy, dx) - a + _PI) % _TWO_PI - _PI + normal() * 0.03)))
    return tuple(out)


ROBOT_IR_RADIUS: Final[float] = 0.12  # m: a robot's body as the infrared beam sees it
_ROBOT_R2: Final[float] = ROBOT_IR_RADIUS * ROBOT_IR_RADIUS


class FieldGeometry(NamedTuple):
    """The numbers of a FieldSpec the infrared ray needs, computed once per field."""

    half_length: float
    half_width: float
    half_goal: float
    goal_depth: float
    walls: bool

    @classmethod
    def of(cls, spec: FieldSpec) -> FieldGeometry:
        """The geometry of ``spec``."""
        return cls(spec.length / 2, spec.width / 2, spec.goal_width / 2, spec.goal_depth, spec.walls)


def infrared_at(eye: Eye, others: Sequence[Eye], bx: float, by: float,
                field: FieldGeometry, rng: Noise) -> float:
    """Distance along the head's pointing direction to a wall, a robot, the ball (at bx, by)
    or the carpet. Robots count as circles of ``ROBOT_IR_RADIUS`` around their bodies;
    through a goal mouth the ray meets the goal's back."""
    ox, oy = eye.cam_x, eye.cam_y
    a = eye.heading + eye.pan
    dx, dy = math.cos(a), math.sin(a)
    t = _IR_RANGE  # the nearest hit so far
    tilt = eye.tilt
    if tilt < -0.05:  # pointing down: the beam meets the carpet
        carpet = eye.cam_z / math.tan(-tilt)
        if carpet < t:
            t = carpet
    half_l, half_w, half_goal, goal_depth, walls = field
    if dx > 1e-9:
        tx = (half_l - ox) / dx
    elif dx < -1e-9:
        tx = (-half_l - ox) / dx
    else:
        tx = math.inf
    if dy > 1e-9:
        ty = (half_w - oy) / dy
    elif dy < -1e-9:
        ty = (-half_w - oy) / dy
    else:
        ty = math.inf
    if tx < ty and abs(oy + tx * dy) < half_goal:
        tx += goal_depth / abs(dx)  # through the goal mouth to the goal's back
    if walls:
        if tx < t:
            t = tx
        if ty < t:
            t = ty
    # The first circle the unit ray meets at a distance t' >= 0 (t' = -b - sqrt(b^2 - c)).
    for other in others:
        fx, fy = ox - other.x, oy - other.y
        b = fx * dx + fy * dy
        disc = b * b - (fx * fx + fy * fy - _ROBOT_R2)
        if disc >= 0.0:
            hit = -b - math.sqrt(disc)
            if 0.0 <= hit < t:
                t = hit
    if not eye.held:
        fx, fy = ox - bx, oy - by
        b = fx * dx + fy * dy
        disc = b * b - (fx * fx + fy * fy - _BALL_R2)
        if disc >= 0.0:
            hit = -b - math.sqrt(disc)
            if 0.0 <= hit < t:
                t = hit
    t += rng.normal() * _IR_SD
    t = t if t > 0.0 else 0.0
    return t if t < _IR_RANGE else _IR_RANGE


def goal_fill(eye: Eye, field: FieldGeometry) -> float:
    """Share of the camera's width that sees a goal's coloured walls up close (0 to 1).

    ``GOAL_RAYS`` rays across the horizontal field of view; a ray counts when the first
    wall it meets within ``GOAL_SIGHT`` is a goal's back or side wall. Inside a goal box,
    facing its back, this is 1 (the seed's "sees almost nothing except the goal colour").
    """
    ox, oy = eye.cam_x, eye.cam_y
    half_l, _half_w, half_goal, depth, _walls = field
    if abs(ox) < half_l - _GOAL_SIGHT:
        return 0.0
    side = 1.0 if ox > 0 else -1.0
    back = side * (half_l + depth)
    heading = eye.heading + eye.pan
    hfov = eye.hfov
    rays = _GOAL_RAYS if hfov == HFOV else _goal_rays(hfov)
    hits = 0
    for offset in rays:
        a = heading + offset
        dx, dy = math.cos(a), math.sin(a)
        best = _GOAL_SIGHT
        coloured = False
        if dx * side > 1e-9:  # toward the goal end: the back wall, or the field wall beside the mouth
            t = (back - ox) / dx
            if 0.0 <= t < best and abs(oy + t * dy) <= half_goal:
                best, coloured = t, True
            t = (side * half_l - ox) / dx
            if 0.0 <= t < best and abs(oy + t * dy) > half_goal:
                best, coloured = t, False
        if abs(dy) > 1e-9:  # the goal's side walls
            for wall_y in (half_goal, -half_goal):
                t = (wall_y - oy) / dy
                if 0.0 <= t < best:
                    x = ox + t * dx
                    if side * half_l <= side * x <= side * half_l + depth:
                        best, coloured = t, True
        hits += coloured
    return hits / len(rays)
