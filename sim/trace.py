"""Run traces: one JSON Lines file per run, written by :class:`TraceWriter`, read by :func:`read_trace`.

Format ``actionkit-sim-trace/1``. The first line is a header::

    {"format": "actionkit-sim-trace/1", "sim": "field2d", "frame_rate": 30, "seed": 7,
     "field": {"length": 5.4, ...}, "robots": [{"number": 1, "team": 0, "player": "..."}],
     "ball_fields": [...], "robot_fields": [...]}

then one line per frame::

    {"f": 12, "ball": [x, y, vx, vy, holder], "robots": [[...], ...], "events": [...]}

``ball`` follows ``ball_fields`` (holder: robot number or null) and each robot entry
follows ``robot_fields``: x, y, theta, head pan, tilt, mouth, special action (or null),
the command's fields (a dict) and the active action path (``Chaser[12]>ChaseBall[3]``).
Positions in m rounded to 1 mm, angles in rad to 1 mrad. A 60 s, 3-robot run is about
0.5 MB.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import IO, Any, Optional, Union

__all__ = ["BALL_FIELDS", "ROBOT_FIELDS", "TRACE_FORMAT", "Trace", "TraceWriter", "read_trace"]

TRACE_FORMAT = "actionkit-sim-trace/1"
BALL_FIELDS = ("x", "y", "vx", "vy", "holder")
ROBOT_FIELDS = ("x", "y", "theta", "pan", "tilt", "mouth", "special", "command", "path")


class TraceWriter:
    """A Field2D observer that writes one line per frame to ``target``."""

    def __init__(self, target: Union[str, Path, IO[str]], world: Any, players: dict[int, str]) -> None:
        self._own = isinstance(target, (str, Path))
        self._fh: IO[str]
        if isinstance(target, (str, Path)):
            self._fh = open(target, "w", encoding="utf-8")  # noqa: SIM115 (closed in close())
        else:
            self._fh = target
        header = {
            "format": TRACE_FORMAT,
            "sim": "field2d",
            "frame_rate": 30,
            "seed": world.seed,
            "field": asdict(world.spec),
            "robots": [{"number": r.number, "team": r.team, "player": players.get(r.number, "")}
                       for r in world.robots],
            "ball_fields": list(BALL_FIELDS),
            "robot_fields": list(ROBOT_FIELDS),
        }
        self._fh.write(json.dumps(header) + "\n")

    def __call__(self, world: Any) -> None:
        x, y, vx, vy = world.ball_state
        holder = world.holder()
        robots = []
        for r in world.robots:
            rx, ry, th = r.pose
            command = world.commands.get(r.number)
            controller = world.controllers.get(r.number)
            robots.append([
                round(rx, 3), round(ry, 3), round(th, 3), round(r.pan, 3), round(r.tilt, 3),
                round(r.mouth, 3), r.special, command.as_dict() if command is not None else {},
                controller.brain.active_path() if controller is not None else "",
            ])
        line = {"f": world.frame, "ball": [round(x, 3), round(y, 3), round(vx, 3), round(vy, 3),
                                           holder.number if holder is not None else None],
                "robots": robots, "events": world.events}
        self._fh.write(json.dumps(line, separators=(",", ":")) + "\n")

    def close(self) -> None:
        if self._own:
            self._fh.close()
        else:
            self._fh.flush()


@dataclass
class Trace:
    """A run read back: its header and its frames (dicts as written)."""

    header: dict[str, Any]
    frames: list[dict[str, Any]]

    def robot(self, frame: int, number: int) -> dict[str, Any]:
        """Robot ``number``'s entry at frame index ``frame`` as a dict keyed by ROBOT_FIELDS."""
        numbers = [r["number"] for r in self.header["robots"]]
        entry = self.frames[frame]["robots"][numbers.index(number)]
        return dict(zip(self.header["robot_fields"], entry, strict=True))


def read_trace(path: Union[str, Path]) -> Trace:
    """Read a trace written by TraceWriter; errors name the line that is wrong."""
    header: Optional[dict[str, Any]] = None
    frames = []
    with open(path, encoding="utf-8") as fh:
        for number, line in enumerate(fh, 1):
            if not line.strip():
                continue
            try:
                data = json.loads(line)
            except json.JSONDecodeError as exc:
                raise ValueError(f"{path}:{number}: not JSON ({exc})") from None
            if header is None:
                if data.get("format") != TRACE_FORMAT:
                    raise ValueError(f"{path}:1: not a {TRACE_FORMAT} trace (format={data.get('format')!r})")
                header = data
            else:
                frames.append(data)
    if header is None:
        raise ValueError(f"{path}: empty trace")
    return Trace(header, frames)
