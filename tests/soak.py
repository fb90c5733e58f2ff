"""Soak the property tests: rounds of fresh Hypothesis randomness until the time is up.

``python -m tests.soak --minutes 30`` runs every Hypothesis property in the repository (each
test module under tests/ with an ``@given`` test: the engine's, the composites', the skills',
the keepaway roles' and token's, the simulators') under the ``soak`` profile
(tests/conftest.py: 1000 examples a property, the engine's invariants 10000). The modules
take turns: round k runs the k-th module of the rotation, only its properties
(``ACTIONKIT_PROPERTIES_ONLY``), with a new random ``--hypothesis-seed`` that it prints
first, so the whole rotation is covered again and again however long the soak lasts. It
stops at the first failure with the command that reproduces it, and stops a round that
outlasts ``--round-limit`` minutes (a stall is a failure too). Give test paths to soak only
those (a given file without a property is named and left out). Run it before resolving an
issue that touches a property; CI runs the derandomized
``ci`` profile instead.
"""

from __future__ import annotations

import argparse
import ast
import os
import random
import subprocess
import sys
import time
from pathlib import Path

TESTS = Path(__file__).resolve().parent
REPO = TESTS.parent
ROUND_LIMIT = 30.0  # min: one module's round under the soak profile takes 0.1-15 min here (ours)


def _is_property(node: ast.AST) -> bool:
    if isinstance(node, ast.ClassDef):
        return any(getattr(b, "id", getattr(b, "attr", "")) == "RuleBasedStateMachine" for b in node.bases)
    if not isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
        return False
    for decorator in node.decorator_list:
        call = decorator.func if isinstance(decorator, ast.Call) else decorator
        if getattr(call, "id", getattr(call, "attr", "")) == "given":
            return True
    return False


def has_property(path: Path) -> bool:
    """True if the module at ``path`` has a Hypothesis property among its tests (a ``@given``
    nested inside a test is no property of the module)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
    tops = [*tree.body, *(n for c in tree.body if isinstance(c, ast.ClassDef) for n in c.body)]
    return any(_is_property(node) for node in tops)


def property_modules() -> list[str]:
    """Every test module (a path relative to the repository) with a Hypothesis property, sorted."""
    return [str(path.relative_to(REPO)) for path in sorted(TESTS.rglob("test_*.py")) if has_property(path)]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tests.soak", description=__doc__.splitlines()[0])
    parser.add_argument("paths", nargs="*",
                        help="test modules to soak (default: every module with a property)")
    parser.add_argument("--minutes", type=float, default=30.0, help="how long to soak (default 30)")
    parser.add_argument("--round-limit", type=float, default=ROUND_LIMIT,
                        help="minutes one round may take before it counts as a stall "
                             f"(default {ROUND_LIMIT:g})")
    args = parser.parse_args(argv)
    if not args.minutes > 0:
        parser.error(f"argument --minutes: {args.minutes}: give a duration > 0, e.g. 30")
    rotation = property_modules()
    if args.paths:  # the given modules that hold properties; the others have nothing to soak
        given = [p for p in args.paths if Path(p).suffix == ".py" and (REPO / p).is_file()]
        missing = sorted(set(args.paths) - set(given))
        if missing:
            parser.error(f"no such test module: {', '.join(missing)}; give .py paths relative to "
                         "the repository")
        rotation = [p for p in given if has_property(REPO / p)]
        skipped = [p for p in given if p not in rotation]
        if skipped:
            print(f"soak: no property in {', '.join(skipped)}: not soaked", flush=True)
        if not rotation:
            parser.error(f"no Hypothesis property in {', '.join(given)}; give a module with a @given test")
    env = {**os.environ, "HYPOTHESIS_PROFILE": "soak", "ACTIONKIT_PROPERTIES_ONLY": "1"}
    env.pop("CI", None)
    print(f"soak: {len(rotation)} modules in the rotation: {', '.join(rotation)}", flush=True)
    start = time.monotonic()
    end = start + args.minutes * 60
    rounds = 0
    covered: set[str] = set()
    while time.monotonic() < end:
        module = rotation[rounds % len(rotation)]
        seed = random.SystemRandom().getrandbits(64)
        command = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-x",
                   f"--hypothesis-seed={seed}", module]
        print(f"soak round {rounds + 1}: HYPOTHESIS_PROFILE=soak ACTIONKIT_PROPERTIES_ONLY=1 "
              f"{' '.join(command[1:])}", flush=True)
        began = time.monotonic()
        try:
            done = subprocess.run(command, env=env, capture_output=True, text=True, cwd=REPO,
                                  timeout=args.round_limit * 60)
        except subprocess.TimeoutExpired as exc:
            out = exc.stdout.decode(errors="replace") if isinstance(exc.stdout, bytes) else (exc.stdout or "")
            print(out[-20000:])
            print(f"soak: round {rounds + 1} STALLED: still running after {args.round_limit:g} min; "
                  "reproduce with the command above")
            return 1
        last = done.stdout.strip().splitlines()[-1:] or ["(no output)"]
        print(f"  {last[0]} ({(time.monotonic() - began) / 60:.1f} min)", flush=True)
        if done.returncode != 0:
            print(done.stdout[-20000:], done.stderr[-5000:], sep="\n")
            print(f"soak: FAILED in round {rounds + 1}; reproduce with the command above")
            return 1
        rounds += 1
        covered.add(module)
    minutes = (time.monotonic() - start) / 60
    print(f"soak: {rounds} rounds in {minutes:.1f} min, no failure; {len(covered)} of {len(rotation)} "
          f"modules covered ({rounds // len(rotation)} full rotations)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
