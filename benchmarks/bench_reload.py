"""Edit-to-new-code latency of a live session, over 50 edits of a running player.

A session plays a small player at real time (30 frames/s); the benchmark rewrites the
player file 50 times, each with a new VERSION, and measures the time from the write until
a running action reports that version (check, reload, migrate, and the next frame). The
seed's best fix-a-bug cycle by reloading on the dog was 7 s (chapter 5). Last line JSON:
{"bench": "reload", "median_s", "p95_s", "edits"}.
Run: python benchmarks/bench_reload.py [--quick]
"""

from __future__ import annotations

import argparse
import json
import random
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

from sim.session import Session

PLAYER = '''"""Reload benchmark player."""
from actionkit import Action

VERSION = {version}


class Probe(Action):
    def decideNextAction(self):
        self.version = VERSION
        self.frame.command.walk(0.1, 0.0, 0.2)


def make_root(info):
    return Probe()
'''
SEED_BEST_CYCLE = 7.0  # s, the seed's quickest reload-based fix cycle (chapter 5)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="10 edits")
    args = parser.parse_args(argv)
    edits = 10 if args.quick else 50
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "probe.py"
        path.write_text(PLAYER.format(version=0))
        session = Session(str(path), seed=0, speed=1.0)
        loop = threading.Thread(target=session.run, daemon=True)
        loop.start()
        root = session.safe[1].brain.root
        while getattr(root, "version", None) != 0:
            time.sleep(0.001)
        latencies = []
        pause = random.Random(1)
        for version in range(1, edits + 1):
            time.sleep(pause.uniform(0.1, 0.35))  # random phase against the frame and watch clocks
            start = time.perf_counter()
            path.write_text(PLAYER.format(version=version))
            while getattr(root, "version", None) != version:
                if time.perf_counter() - start > 5.0:
                    raise RuntimeError(f"edit {version} never took effect: {session.last_reload}")
                time.sleep(0.001)
            latencies.append(time.perf_counter() - start)
        session.running = False
        loop.join(2)
    median = statistics.median(latencies)
    p95 = sorted(latencies)[max(0, int(round(0.95 * len(latencies))) - 1)]
    print(f"{edits} edits of a running player (30 frames/s, files watched every 50 ms)")
    print(f"  median {median * 1000:6.0f} ms   95th percentile {p95 * 1000:6.0f} ms   "
          f"max {max(latencies) * 1000:6.0f} ms")
    print(f"  {SEED_BEST_CYCLE / median:.0f}x faster than the seed's best 7 s cycle")
    print(json.dumps({"bench": "reload", "median_s": round(median, 4), "p95_s": round(p95, 4),
                      "edits": edits}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
