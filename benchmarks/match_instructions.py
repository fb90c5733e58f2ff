"""What a field2d match costs in instructions, which a busy neighbour on a shared machine cannot change.

Runs valgrind's callgrind (``apt-get install valgrind``) on three short programs for each
team size: build a chasers match and stop (``none``), build it and play ``--seconds``
(``game``), build it and step its bare physics as long (``bare``, the scene of
``bench_soccer.bare_scene``). Game and bare instructions, less ``none``'s, per robot-frame;
their ratio; and the cost a robot-frame at each size over that at 4 robots. Run it from a
non-editable install to count the compiled build.

The last line is JSON: ``instructions_per_robot_frame_<robots>``, ``bare_<robots>``,
``ratio_<robots>`` and ``growth_<robots>_vs_4``.
Run: python benchmarks/match_instructions.py [--seconds S] [--sizes 2 4 11]
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Optional

PLAYER = Path(__file__).resolve().parents[1] / "players" / "chasers.py"
PROGRAM = """
import sys
sys.path.insert(0, sys.argv[5])
from bench_soccer import bare_scene
from sim.runner import build_world, load_player, play
per_side, mode, seconds = int(sys.argv[1]), sys.argv[2], float(sys.argv[3])
chasers = load_player(sys.argv[4])
world = build_world(chasers, per_side, chasers, per_side, seed=0, task="match")
world.referee.set_half_seconds(seconds)
if mode == "game":
    play(world, seconds)
elif mode == "bare":
    bare_scene(world)
    world.physics_only(round(seconds * 30))
"""


def count(per_side: int, mode: str, seconds: float, folder: str) -> int:
    """Instructions callgrind counts for one program run."""
    out = os.path.join(folder, f"cg.{per_side}.{mode}")
    subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", sys.executable, "-c",
                    PROGRAM, str(per_side), mode, str(seconds), str(PLAYER), str(Path(__file__).parent)],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                   env={**os.environ, "PYTHONHASHSEED": "0"})  # the same dict layouts every run
    with open(out) as f:
        for line in f:
            if line.startswith(("summary:", "totals:")):
                return int(line.split()[1])
    raise RuntimeError(f"match_instructions: no instruction total in {out}")


def main(argv: Optional[list[str]] = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=10.0, help="seconds of game played (default 10)")
    parser.add_argument("--sizes", type=int, nargs="+", default=[2, 4, 11],
                        help="robots a side to count (default 2 4 11)")
    args = parser.parse_args(argv)
    if shutil.which("valgrind") is None:
        parser.error("valgrind is not installed: apt-get install valgrind")
    if 2 not in args.sizes:
        parser.error("--sizes: include 2 (2 a side: the 4-robot cost the growth is measured against)")
    out: dict[str, float] = {}
    per_frame: dict[int, float] = {}
    with tempfile.TemporaryDirectory() as folder:
        for per_side in args.sizes:
            none, game, bare = (count(per_side, mode, args.seconds, folder)
                                for mode in ("none", "game", "bare"))
            robot_frames = 2 * per_side * round(args.seconds * 30)
            g, b = (game - none) / robot_frames, (bare - none) / robot_frames
            per_frame[2 * per_side] = g
            out[f"instructions_per_robot_frame_{2 * per_side}"] = round(g)
            out[f"bare_{2 * per_side}"] = round(b)
            out[f"ratio_{2 * per_side}"] = round(g / b, 3)
            print(f"{2 * per_side:2d} robots: {g / 1e3:7.1f}k instructions a robot-frame, bare physics "
                  f"{b / 1e3:6.1f}k, ratio {g / b:5.2f}", flush=True)
    for robots, g in per_frame.items():
        out[f"growth_{robots}_vs_4"] = round(g / per_frame[4], 3)
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
