"""Supporter positioning (seed 001, 4.4.2) and open-space helpers for keepaway.

``support_position`` is the seed's final mix: right-triangle positioning in the general
case (the right angle at the teammate with the ball, so the supporter sees teammate and
opponent within 90 degrees), marking when the opponent is far, hanging back when the
teammate is in danger, and pre-defined places when the opponent is in a corner. The
rejected two-circle method is not built. Points are kept inside the keepaway square.
"""

from __future__ import annotations

import math
from typing import Optional

from .passing import TAKER_SPEED, lane_margin

__all__ = [
    "DANGER_DISTANCE",
    "MARK_DISTANCE",
    "PASS_DISTANCE",
    "clamp_to_region",
    "coming_takers",
    "open_position",
    "support_position",
]

PASS_DISTANCE = 1.3  # m from the passer: the seed's D_KICK is 1.0 m (4.4.3); a tap rolls ~1.6 m
MARK_DISTANCE = 1.6  # m: an opponent farther than this from the ball is marked instead
DANGER_DISTANCE = 0.5  # m: an opponent this close to the teammate means "teammate in danger"
HANG_BACK = 1.1  # m behind the teammate, away from the opponent
MARK_SHARE = 0.45  # how far from the opponent toward the ball the marker stands
CORNER = 0.5  # m from a region corner: the opponent is "in the corner"
INSET = 0.3  # m kept from the region's edge


Point = tuple[float, float]


def clamp_to_region(p: Point, region: float, inset: float = INSET) -> Point:
    """``p`` moved inside the square of side ``region`` centred at the origin."""
    h = region / 2 - inset
    return max(-h, min(h, p[0])), max(-h, min(h, p[1]))


def support_position(ball: Point, opponent: Optional[Point], region: float, me: Point,
                     side: int = 0) -> Point:
    """Where a supporter should stand; ``side`` (0 or 1) picks one of the two triangle corners.

    With two supporters, give them different sides so they spread out.
    """
    if opponent is None:
        return clamp_to_region(_triangle(ball, (0.0, 0.0), me, side, region), region)
    bx, by = ball
    ox, oy = opponent
    gap = math.hypot(ox - bx, oy - by)
    h = region / 2
    if abs(abs(ox) - h) < CORNER and abs(abs(oy) - h) < CORNER:
        # Opponent in a corner: the two mid-edges away from it; the nearer of them.
        spots = [(-math.copysign(h - INSET, ox), 0.0), (0.0, -math.copysign(h - INSET, oy))]
        spots.sort(key=lambda s: math.hypot(s[0] - me[0], s[1] - me[1]))
        return spots[0] if side == 0 else spots[-1]
    if gap > MARK_DISTANCE:
        # Marking: stand in the opponent's way to the ball.
        return clamp_to_region((ox + MARK_SHARE * (bx - ox), oy + MARK_SHARE * (by - oy)), region)
    if gap < DANGER_DISTANCE:
        # Teammate in danger: hang back, keeping away from the opponent.
        ux, uy = (bx - ox) / max(gap, 1e-6), (by - oy) / max(gap, 1e-6)
        return clamp_to_region((bx + HANG_BACK * ux, by + HANG_BACK * uy), region)
    return clamp_to_region(_triangle(ball, opponent, me, side, region), region)


def _triangle(ball: Point, opponent: Point, me: Point, side: int, region: float) -> Point:
    """The right-triangle point: PASS_DISTANCE from the ball, at right angles to the opponent's line."""
    bx, by = ball
    dx, dy = opponent[0] - bx, opponent[1] - by
    n = math.hypot(dx, dy) or 1.0
    px, py = -dy / n, dx / n  # perpendicular to ball -> opponent
    a = (bx + PASS_DISTANCE * px, by + PASS_DISTANCE * py)
    b = (bx - PASS_DISTANCE * px, by - PASS_DISTANCE * py)
    h = region / 2 - INSET

    def inside(p: Point) -> bool:
        return abs(p[0]) <= h and abs(p[1]) <= h

    options = [a, b] if side == 0 else [b, a]
    good = [p for p in options if inside(p)] or options
    if len(good) == 2 and side == 0:
        return min(good, key=lambda p: math.hypot(p[0] - me[0], p[1] - me[1]))
    return good[0]


OPEN_RADII = (1.3, 1.6, 2.0)  # m from the ball: the rings a supporter gets open on (a tap rolls ~1.6 m;
# farther receivers make the takers walk farther per pass: 12.2 -> 12.5 s with the 2 m ring, 20 seeds x 300 s)
OPEN_STEP = math.radians(15)  # candidate spacing around the ball
OPEN_INSET = 0.45  # m kept from the region's edge: a missed trap there must not leave the region
LANE_CAP = 0.8  # m: a lane this clear is clear enough
TRIANGLE_BONUS = 0.1  # the seed's right-triangle corners win a tie
CROWD = 2.0  # m: closer than this to the other supporter costs (per metre short): spread out, the
# takers cannot shadow both lanes (1.0 -> 2.0 m: 12.6 -> 16.4 s, 3v2, 40 seeds x 300 s)
WALK_COST = 0.35  # per metre to walk there
TURN_COST = 0.15  # per radian the holder must turn to pass here
LOOKAHEAD = 1.0  # s: lanes are judged against the takers as they will be by then ...
CLOSEST = 0.35  # ... walking at the ball, but no nearer it than this (the holder's body is in the way)
KEEP_BONUS = 0.15  # the spot chosen last frame wins unless another beats it by this (hysteresis)


def coming_takers(ball: Point, takers: list[Point], seconds: float = LOOKAHEAD) -> list[Point]:
    """The takers as they will be ``seconds`` from now, walking straight at the ball
    (the hand-coded takers do), but no nearer it than ``CLOSEST``."""
    out = []
    for tx, ty in takers:
        d = math.hypot(tx - ball[0], ty - ball[1])
        step = max(0.0, min(TAKER_SPEED * seconds, d - CLOSEST))
        out.append((tx + step * (ball[0] - tx) / d, ty + step * (ball[1] - ty) / d) if d > 1e-6 else (tx, ty))
    return out


def open_position(ball: Point, takers: list[Point], me: Point, mates: list[Point], region: float,
                  previous: Optional[Point] = None, side: int = 0, facing: Optional[Point] = None) -> Point:
    """Where a supporter is open for a pass with two (or more) takers about.

    Right-triangle positioning (4.4.2) checked against every taker: points on rings
    around the ball, the two triangle corners among them, scored by the pass lane's
    margin (:func:`skills.keepaway.passing.lane_margin`) against all takers as they will
    be when the holder passes (:func:`coming_takers`: by the traces, lanes judged against
    where the takers are now were shut by the time the pass came), distance from
    the takers, the walk there, and crowding the other supporters; the last choice is
    kept unless beaten by ``KEEP_BONUS``. ``facing``: a point the ball holder faces (it
    received the ball from there); spots it must turn far to pass to cost ``TURN_COST``
    per radian, so the three keepers keep a triangle the ball goes round.
    """
    h = region / 2 - OPEN_INSET
    candidates: list[tuple[Point, float]] = []
    coming = coming_takers(ball, takers)
    if takers:
        nearest = min(takers, key=lambda t: math.hypot(t[0] - ball[0], t[1] - ball[1]))
        for corner in (_triangle(ball, nearest, me, s, region) for s in (side, 1 - side)):
            candidates.append((corner, TRIANGLE_BONUS))
    for radius in OPEN_RADII:
        for k in range(round(2 * math.pi / OPEN_STEP)):
            a = k * OPEN_STEP
            candidates.append(((ball[0] + radius * math.cos(a), ball[1] + radius * math.sin(a)), 0.0))
    if previous is not None:
        candidates.append((previous, KEEP_BONUS))

    def score(p: Point, bonus: float) -> float:
        if abs(p[0]) > h or abs(p[1]) > h:
            return -math.inf
        lane = min(lane_margin(ball, p, coming), LANE_CAP)
        guard = min((math.hypot(p[0] - t[0], p[1] - t[1]) for t in takers), default=1.5)
        crowd = sum(max(0.0, CROWD - math.hypot(p[0] - m[0], p[1] - m[1])) for m in mates)
        walk = math.hypot(p[0] - me[0], p[1] - me[1])
        turn = 0.0
        if facing is not None:
            turn = abs(_wrap(math.atan2(p[1] - ball[1], p[0] - ball[0])
                             - math.atan2(facing[1] - ball[1], facing[0] - ball[0])))
        return lane + 0.3 * min(guard, 1.5) - crowd - WALK_COST * walk - TURN_COST * turn + bonus

    best, best_score = None, -math.inf
    for p, bonus in candidates:
        value = score(p, bonus)
        if value > best_score:
            best, best_score = p, value
    return best if best is not None else clamp_to_region(ball, region, OPEN_INSET)


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi
