"""Size and opening time of a long game's replay page, in a real headless Chromium.

Plays a game of 3 robots on field2d (10 minutes; ``--quick``: 1 minute), writes the trace
and the replay page, then opens the page in Chromium and reads the page's own load time
(``performance.now()`` when the first frame and the timeline are drawn). The last line
is JSON: {"bench": "replay", "game_s", "trace_mb", "page_mb", "open_ms"}.
Run: python benchmarks/bench_replay.py [--quick]
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from sim.replay import write_replay
from sim.runner import build_world, load_player, play

ROOT = Path(__file__).resolve().parents[1]


def open_ms(page: Path, chromium: str, profile: Path) -> tuple[int, float]:
    """(the page's own load time in ms, the wall time of the whole browser run in s)."""
    start = time.perf_counter()
    out = subprocess.run(
        [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run",
         f"--user-data-dir={profile}", "--dump-dom", page.as_uri()],
        capture_output=True, text=True, timeout=300,
    ).stdout
    wall = time.perf_counter() - start
    match = re.search(r'data-load-ms="(\d+)"', out)
    if not match:
        raise RuntimeError("the replay page did not finish drawing in Chromium")
    return int(match.group(1)), wall


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a 1-minute game")
    args = parser.parse_args(argv)
    seconds = 60.0 if args.quick else 600.0
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        print("chromium is missing: apt-get install chromium", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        chaser = load_player(str(ROOT / "players" / "ball_chaser.py"))
        goalie = load_player(str(ROOT / "players" / "goalie.py"))
        world = build_world(chaser, 2, goalie, 1, seed=1)
        play(world, seconds, trace=str(tmp / "game.jsonl"))
        page = tmp / "replay.html"
        size = write_replay(tmp / "game.jsonl", page)
        trace_mb = (tmp / "game.jsonl").stat().st_size / 1e6
        load, wall = open_ms(page, chromium, tmp / "profile")
    print(f"replay of a {seconds / 60:.0f}-minute game of 3 robots")
    print(f"  trace       {trace_mb:8.2f} MB")
    print(f"  replay page {size / 1e6:8.2f} MB")
    print(f"  opens in    {load:8d} ms (page's own clock; whole headless browser run {wall:.1f} s)")
    print(json.dumps({"bench": "replay", "game_s": seconds, "trace_mb": round(trace_mb, 2),
                      "page_mb": round(size / 1e6, 2), "open_ms": load}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
