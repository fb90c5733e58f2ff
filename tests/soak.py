"""Soak the property tests: rounds of fresh Hypothesis randomness until the time is up.

``python -m tests.soak --minutes 30`` runs the engine's property tests
(tests/actionkit/test_properties.py, test_hysteresis.py and test_reactive.py) again and again under the
``soak`` profile (tests/conftest.py: 1000 examples a property, the engine's invariants
10000), each round with a new random ``--hypothesis-seed`` that it prints first, and
stops at the first failure with the command that reproduces it. Give other test paths to
soak those instead. Run it before resolving an issue that touches the engine; CI runs
the derandomized ``ci`` profile instead.
"""

from __future__ import annotations

import argparse
import os
import random
import subprocess
import sys
import time

ENGINE_TESTS = ["tests/actionkit/test_properties.py", "tests/actionkit/test_hysteresis.py",
                "tests/actionkit/test_reactive.py"]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tests.soak", description=__doc__.splitlines()[0])
    parser.add_argument("paths", nargs="*", default=ENGINE_TESTS, help="test files (default: the engine's)")
    parser.add_argument("--minutes", type=float, default=30.0, help="how long to soak (default 30)")
    args = parser.parse_args(argv)
    if not args.minutes > 0:
        parser.error(f"argument --minutes: {args.minutes}: give a duration > 0, e.g. 30")
    env = {**os.environ, "HYPOTHESIS_PROFILE": "soak"}
    env.pop("CI", None)
    start = time.monotonic()
    end = start + args.minutes * 60
    rounds = 0
    while time.monotonic() < end:
        seed = random.SystemRandom().getrandbits(64)
        command = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-x",
                   f"--hypothesis-seed={seed}", *args.paths]
        print(f"soak round {rounds + 1}: HYPOTHESIS_PROFILE=soak {' '.join(command[1:])}", flush=True)
        done = subprocess.run(command, env=env, capture_output=True, text=True)
        last = done.stdout.strip().splitlines()[-1:] or ["(no output)"]
        print(f"  {last[0]}", flush=True)
        if done.returncode != 0:
            print(done.stdout[-20000:], done.stderr[-5000:], sep="\n")
            print(f"soak: FAILED in round {rounds + 1}; reproduce with the command above")
            return 1
        rounds += 1
    minutes = (time.monotonic() - start) / 60
    print(f"soak: {rounds} rounds in {minutes:.1f} min, no failure ({', '.join(args.paths)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
