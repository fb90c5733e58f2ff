"""The Elliptical Walk (seed 001, 2.3): paw loci from the 12 walk parameters, trot phasing, IK.

Each paw follows a half-ellipse in the air (swing) and a straight line on the carpet
(stance) around its *home position*. A cycle is ``2 * pg`` joint frames (the seed's
"one step cycle has 2*PG steps", 4.3.1.8); diagonal legs move together (a trot): the
front-left and rear-right paws are on the carpet for the first half of the cycle
(``step_phase`` in [0, 0.5)), the other pair for the second half.

A walk command (forward, left m/s; turn rad/s, times TA) re-plans the current half step
if it is less than half done, else it waits for the next one (the seed's "EllipticalWalk
... only allows the dog to control in each half step", 4.3.1.1). Over one stance each paw
slides by ``(v + turn x p) * T`` (``p`` its home position, ``T`` the half-step time) so
the body moves at the command on a carpet that does not slip. The stride is capped by the
ellipse widths. Positions are continuous: every half-step segment starts where the paw
is; a swing eases to its end with a cosine profile
(the half-ellipse), a stance slides at constant speed (the body does not surge and pitch).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

from . import params as P
from .kinematics import leg_ik

__all__ = ["DEFAULT_WALK", "LEARNED_WALK", "EllipticalWalk", "WalkParams", "WalkParamsError", "joint_speed"]


class WalkParamsError(ValueError):
    """A walk parameter outside the range a leg can do; the message names the field."""


@dataclass(frozen=True)
class WalkParams:
    """The seed's 12 Elliptical Walk parameters (2.3), in m, joint frames and a factor.

    Ellipse (4): ``front_width``/``rear_width`` are the longest stride a paw slides per
    stance (the ellipse's width at full speed), ``front_height``/``rear_height`` the step
    heights (the seed's hdF, hdB). Home position (6): ``ffo``/``bfo`` paw forward offsets
    from the hip, ``fso``/``bso`` outward offsets, ``hf``/``hb`` hip heights over the
    carpet (the seed's ffO, fsO, bfO, bsO, hF, hB). ``pg``: joint frames per half step
    (PG; larger is slower). ``ta``: turning adjustment, the factor from the commanded turn
    to the loci's turn (TA). ``dataclasses.replace`` makes a changed copy, for a learner.
    """

    front_width: float = 0.085
    front_height: float = 0.015
    rear_width: float = 0.085
    rear_height: float = 0.015
    ffo: float = 0.02
    fso: float = 0.015
    bfo: float = -0.005
    bso: float = 0.015
    hf: float = 0.105
    hb: float = 0.105
    pg: int = 30  # hand-set; the seed's NormalWalk has PG = 40 (4.3.1.6, Table 1)
    ta: float = 1.3  # hand-set: commanded turns of about 1 rad/s come out right

    def __post_init__(self) -> None:
        for name in ("front_width", "rear_width"):
            if not 0.0 <= getattr(self, name) <= 0.14:
                raise WalkParamsError(f"WalkParams.{name}={getattr(self, name)}: must be in [0, 0.14] m")
        for name in ("front_height", "rear_height"):
            if not 0.0 <= getattr(self, name) <= 0.06:
                raise WalkParamsError(f"WalkParams.{name}={getattr(self, name)}: must be in [0, 0.06] m")
        for name in ("ffo", "bfo", "fso", "bso"):
            if not -0.06 <= getattr(self, name) <= 0.06:
                raise WalkParamsError(f"WalkParams.{name}={getattr(self, name)}: must be in [-0.06, 0.06] m")
        for name in ("hf", "hb"):
            if not 0.05 <= getattr(self, name) <= P.THIGH + P.SHANK + P.PAW_RADIUS - 0.005:
                raise WalkParamsError(f"WalkParams.{name}={getattr(self, name)}: hip height out of the "
                                      f"leg's reach [0.05, {P.THIGH + P.SHANK + P.PAW_RADIUS - 0.005:.3f}] m")
        if not isinstance(self.pg, int) or not 4 <= self.pg <= 200:
            raise WalkParamsError(f"WalkParams.pg={self.pg!r}: must be an int in [4, 200] joint frames")
        if not 0.0 < self.ta <= 5.0:
            raise WalkParamsError(f"WalkParams.ta={self.ta}: must be in (0, 5]")

    def as_vector(self) -> list[float]:
        """The 12 parameters in field order, for a learner."""
        return [float(getattr(self, f.name)) for f in fields(self)]

    @property
    def top_speed(self) -> float:
        """Top forward speed in m/s: a full ellipse width slid per half step (hand-set: 0.34).

        ``EllipticalWalk`` caps a stance's slide at the ellipse width, so a faster command
        walks the same; the MuJoCo robot profile's ``max_forward`` is this (issue 15).
        """
        return min(self.front_width, self.rear_width) / (self.pg * P.JOINT_FRAME)


def joint_speed(params: WalkParams, forward: float | None = None, left: float = 0.0,
                turn: float = 0.0) -> float:
    """The fastest any leg joint target moves, in rad/s, walking (``forward``, ``left``, ``turn``).

    Read off the gait's own joint targets (inverse kinematics, no physics) over the third
    cycle of a walk started from standing, ``forward`` defaulting to the top speed: what
    the walk asks of the leg servos, a property of the 12 parameters alone.
    """
    gait = EllipticalWalk(params)
    gait.command(params.top_speed if forward is None else forward, left, turn)
    cycle = 2 * params.pg
    for _ in range(2 * cycle):
        gait.tick()
    previous = gait.tick()
    fastest = 0.0
    for _ in range(cycle):
        targets = gait.tick()
        fastest = max(fastest, max(abs(a - b) for a, b in zip(targets, previous, strict=True)))
        previous = targets
    return fastest / P.JOINT_FRAME


DEFAULT_WALK = WalkParams()

LEARNED_WALK = WalkParams(
    front_width=0.10932264881311121, front_height=0.006139837742843159, rear_width=0.07118468883462391,
    rear_height=0.005738609757198698, ffo=-0.024408976932710384, fso=-0.022526423931485542,
    bfo=0.0261701852896647, bso=0.02204726139085675, hf=0.11222776248532651, hb=0.1086581845555412,
    pg=16, ta=0.9068148697065006)
"""The best walk CMA-ES learned on the walk trial (issue 15), its turning calibrated.

``python benchmarks/bench_walk_learning.py --save walk.json`` (1000 evaluations x 3 courses,
CMA-ES seed 2 of 3 learnings per algorithm): 0.554 m/s over 20 fresh courses, no falls
(the hand-set walk: 0.317 on the same), asking the servos no more than the hand-set walk
(``walk_trial.MAX_JOINT_SPEED``). Quick low steps (16 joint frames a half step, 6 mm high).
"""

REPLAN_UNTIL = 0.5  # share of a half step up to which a new command re-plans it (PWalk has
# no step-complete delay, seed 4.3.1.2); later, it waits for the next half step (4.3.1.1)
_REAR_SHARE = 1.0  # share of a posture's front raise the rear hips take too (1: the body stays level)
_LEG_FRONT = (True, True, False, False)
_LEG_LEFT = (True, False, True, False)
_PAIR_A = (True, False, False, True)  # fl and rr: on the carpet in the first half cycle
_pi, _cos, _sin, _hypot = math.pi, math.cos, math.sin, math.hypot


class EllipticalWalk:
    """One robot's gait generator: ``command`` sets the walk, ``tick`` gives 12 joint targets."""

    __slots__ = (
        "_changed", "_cmd", "_end", "_home", "_hip", "_latched", "_legs", "_stand", "_start", "_sx", "_sy",
        "front_raise", "j", "params", "walking",
    )

    def __init__(self, params: WalkParams = DEFAULT_WALK) -> None:
        self.params = params
        self._cmd = (0.0, 0.0, 0.0)
        self._changed = False
        self._latched = (0.0, 0.0, 0.0)
        self.j = 0  # joint frame within the cycle, 0 .. 2 pg - 1
        self.front_raise = 0.0  # m the front hips stand above hf (a posture, e.g. the grab's)
        self.walking = False
        self.set_params(params)

    def set_params(self, params: WalkParams) -> None:
        """Use new walk parameters; the paws go to the new home positions over the next step."""
        self.params = params
        home, hip = [], []
        for front, left in zip(_LEG_FRONT, _LEG_LEFT, strict=True):
            side = 1.0 if left else -1.0
            hx = P.HIP_X_FRONT if front else -P.HIP_X_REAR
            hy = side * P.HIP_Y
            fo, so = (params.ffo, params.fso) if front else (params.bfo, params.bso)
            home.append((hx + fo, hy + side * so))
            hip.append((hx, hy))
        self._home = tuple(home)
        self._hip = tuple(hip)
        # Per leg, for the frame loop: front?, hip x, hip y, paw z on the carpet, step height,
        # on the carpet in the first half cycle?
        self._legs = tuple(
            (front, hx, hy, P.PAW_RADIUS - (params.hf if front else params.hb),
             params.front_height if front else params.rear_height, pair_a)
            for front, (hx, hy), pair_a in zip(_LEG_FRONT, hip, _PAIR_A, strict=True))
        self._stand: list[float] | None = None
        if not hasattr(self, "_sx"):
            self._sx = [h[0] for h in home]
            self._sy = [h[1] for h in home]
            self._start = [(h[0], h[1]) for h in home]
            self._end = [(h[0], h[1]) for h in home]
        self.walking = True  # step once so the paws reach the new home

    def raise_front(self, height: float) -> None:
        """Stand the front hips ``height`` m above ``hf`` (negative: crouch), from the next frame."""
        if height != self.front_raise:
            self.front_raise = height
            self._stand = None

    def command(self, forward: float, left: float, turn: float) -> None:
        """The walk to do: m/s forward and left, rad/s counter-clockwise.

        Taken at once while the half step is less than ``REPLAN_UNTIL`` done (the loci are
        re-planned from where the paws are), else at the next half step.
        """
        if (forward, left, turn) != self._cmd:
            self._cmd = (forward, left, turn)
            self._changed = True

    def stop(self) -> None:
        """Stand: the paws go home over the next half steps."""
        self.command(0.0, 0.0, 0.0)

    @property
    def step_phase(self) -> float:
        """Position in the walk cycle, [0, 1): [0, 0.5) front-left and rear-right paws down."""
        return self.j / (2 * self.params.pg)

    def in_stance(self, leg: int) -> bool:
        """Whether leg 0-3 (fl, fr, rl, rr) is meant to be on the carpet now."""
        first_half = self.j < self.params.pg
        return first_half == _PAIR_A[leg]

    @property
    def latched(self) -> tuple[float, float, float]:
        """The walk the legs are doing this half step (forward, left, turn)."""
        return self._latched

    def _boundary(self) -> None:
        p = self.params
        fwd, left, turn = self._cmd
        turn *= p.ta
        home = self._home
        if fwd == 0.0 and left == 0.0 and turn == 0.0 and self.j % p.pg == 0:
            sx, sy = self._sx, self._sy
            if all(abs(sx[i] - home[i][0]) < 1e-4 and abs(sy[i] - home[i][1]) < 1e-4 for i in range(4)):
                self.walking = False
                self._latched = (0.0, 0.0, 0.0)
                return
        self.walking = True
        self._latched = (fwd, left, turn / p.ta)
        t = p.pg * P.JOINT_FRAME
        strides = []
        scale = 1.0
        for i in range(4):
            hx, hy = home[i]
            dx, dy = (fwd - turn * hy) * t, (left + turn * hx) * t
            strides.append((dx, dy))
            width = p.front_width if _LEG_FRONT[i] else p.rear_width
            n = _hypot(dx, dy)
            if n > width:
                scale = min(scale, width / n)
        pg = p.pg
        stance_a = self.j < pg
        done = self.j % pg / pg  # share of this half step already walked (0 at a boundary)
        eased = 0.5 - 0.5 * _cos(_pi * done)
        for i in range(4):
            dx, dy = strides[i]
            dx *= 0.5 * scale
            dy *= 0.5 * scale
            hx, hy = home[i]
            stance = stance_a == _PAIR_A[i]
            end = (hx - dx, hy - dy) if stance else (hx + dx, hy + dy)
            self._end[i] = end
            # Re-based so the locus goes on from where the paw is: start + (end - start) * s.
            s = done if stance else eased
            x, y = self._sx[i], self._sy[i]
            self._start[i] = ((x - end[0] * s) / (1 - s), (y - end[1] * s) / (1 - s))

    def tick(self) -> list[float]:
        """Advance one joint frame; the 12 joint targets (per leg: abductor, rotator, knee)."""
        pg = self.params.pg
        j = self.j
        k = j % pg
        if k == 0 or (self._changed and self.walking and k < REPLAN_UNTIL * pg):
            self._changed = False
            self._boundary()
        ik = leg_ik
        sx, sy = self._sx, self._sy
        out: list[float] = []
        if not self.walking:
            stand = self._stand
            if stand is None:
                raise_ = self.front_raise
                for i, (front, hx, hy, z, _h, _a) in enumerate(self._legs):
                    z -= raise_ if front else raise_ * _REAR_SHARE
                    out += ik(sx[i] - hx, sy[i] - hy, z, front)
                stand = self._stand = out
            return stand
        self._stand = None
        u = (k + 1) / pg
        eased = 0.5 - 0.5 * _cos(_pi * u)
        lift = _sin(_pi * u)
        stance_a = j < pg
        start, end = self._start, self._end
        raise_ = self.front_raise
        for i, (front, hx, hy, z, height, pair_a) in enumerate(self._legs):
            z -= raise_ if front else raise_ * _REAR_SHARE
            (x0, y0), (x1, y1) = start[i], end[i]
            if stance_a != pair_a:  # swing: the half-ellipse
                x = sx[i] = x0 + (x1 - x0) * eased
                y = sy[i] = y0 + (y1 - y0) * eased
                out += ik(x - hx, y - hy, z + height * lift, front)
            else:
                x = sx[i] = x0 + (x1 - x0) * u
                y = sy[i] = y0 + (y1 - y0) * u
                out += ik(x - hx, y - hy, z, front)
        self.j = (j + 1) % (2 * pg)
        return out
