"""Per-frame cost of one behaviour in actionkit and in py_trees, side by side.

The behaviour (issue 2): a root that each frame picks one of three sub-behaviours by
condition; the third is the active one.

- py_trees: a memory-less Selector over three Sequences, each a condition and three
  leaves returning RUNNING (so per tick: three conditions and one leaf).
- actionkit: the root evaluates the same three conditions, puts the chosen
  sub-behaviour in its slot, and the sub-behaviour runs its three children (three
  slots) every frame: more work per frame than the py_trees tree does.

Prints µs per frame (median of RUNS runs of FRAMES frames) and the ratio; the last line
is JSON: {"bench": "frame", "actionkit_us", "py_trees_us", "ratio"}.
Run: python benchmarks/bench_frame.py [--quick]
"""

from __future__ import annotations

import argparse
import gc
import json
import statistics
import sys
import time
from collections.abc import Callable

from actionkit import Action, Brain

ACTIVE = 2  # index of the sub-behaviour whose condition holds


# ----- actionkit ----------------------------------------------------------------------
class Leaf(Action):
    def decideNextAction(self) -> None:
        return None


class Sub(Action):
    def __init__(self, name: str) -> None:
        super().__init__(name)
        self.leaves = [Leaf(f"{name}.leaf{i}") for i in range(3)]
        for i, leaf in enumerate(self.leaves):
            self.set_slot(f"leaf{i}", leaf)

    def decideNextAction(self) -> None:
        self.run_slot("leaf0")
        self.run_slot("leaf1")
        self.run_slot("leaf2")


class Chooser(Action):
    def __init__(self, state: list[int]) -> None:
        super().__init__("Chooser")
        self.state = state
        self.subs = [Sub(f"sub{i}") for i in range(3)]
        self.conditions: list[Callable[[], bool]] = [
            lambda: self.state[0] == 0,
            lambda: self.state[0] == 1,
            lambda: self.state[0] == 2,
        ]

    def decideNextAction(self) -> None:
        for condition, sub in zip(self.conditions, self.subs, strict=True):
            if condition():
                self.subState = sub
                self.runSubState()
                return


def actionkit_frames(frames: int) -> float:
    brain = Brain(Chooser([ACTIVE]))
    step = brain.step
    gc.collect()
    start = time.perf_counter()
    for _ in range(frames):
        step()
    return (time.perf_counter() - start) / frames * 1e6


# ----- the floor: the same calls as plain methods, no framework ------------------------
class _PlainSub:
    def __init__(self) -> None:
        self.leaves = [Leaf(f"leaf{i}") for i in range(3)]

    def decide(self) -> None:
        for leaf in self.leaves:
            leaf.decideNextAction()


def plain_frames(frames: int) -> float:
    state = [ACTIVE]
    subs = [_PlainSub() for _ in range(3)]
    conditions = [lambda: state[0] == 0, lambda: state[0] == 1, lambda: state[0] == 2]

    def frame() -> None:
        for condition, sub in zip(conditions, subs, strict=True):
            if condition():
                sub.decide()
                return

    gc.collect()
    start = time.perf_counter()
    for _ in range(frames):
        frame()
    return (time.perf_counter() - start) / frames * 1e6


# ----- py_trees -----------------------------------------------------------------------
def py_trees_frames(frames: int) -> float:
    import py_trees
    from py_trees.common import Status

    state = [ACTIVE]

    class Condition(py_trees.behaviour.Behaviour):  # type: ignore[misc]
        def __init__(self, name: str, index: int) -> None:
            super().__init__(name)
            self.index = index

        def update(self) -> Status:
            return Status.SUCCESS if state[0] == self.index else Status.FAILURE

    class Running(py_trees.behaviour.Behaviour):  # type: ignore[misc]
        def update(self) -> Status:
            return Status.RUNNING

    root = py_trees.composites.Selector("Chooser", memory=False)
    for i in range(3):
        seq = py_trees.composites.Sequence(f"sub{i}", memory=False)
        seq.add_children([Condition(f"cond{i}", i)] + [Running(f"leaf{i}.{j}") for j in range(3)])
        root.add_child(seq)
    root.setup_with_descendants()
    tick = root.tick_once
    gc.collect()
    start = time.perf_counter()
    for _ in range(frames):
        tick()
    return (time.perf_counter() - start) / frames * 1e6


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="3 runs of 10,000 frames")
    args = parser.parse_args(argv)
    runs, frames = (3, 10_000) if args.quick else (5, 100_000)
    try:
        from importlib.metadata import version as _version

        import py_trees  # noqa: F401

        version = _version("py_trees")
    except ImportError:
        print("py_trees is missing: pip install '.[bench]'", file=sys.stderr)
        return 2
    ours, theirs, floor = [], [], []
    for _ in range(runs):  # interleaved, so machine noise hits all alike
        ours.append(actionkit_frames(frames))
        theirs.append(py_trees_frames(frames))
        floor.append(plain_frames(frames))
    a, p, b = (statistics.median(x) for x in (ours, theirs, floor))
    print(f"frame cost, median of {runs} runs x {frames:,} frames")
    print(f"  {'actionkit':<26}{a:8.2f} us/frame")
    print(f"  {'py_trees ' + version:<26}{p:8.2f} us/frame")
    print(f"  {'plain method calls':<26}{b:8.2f} us/frame")
    print(f"  {'ratio actionkit/py_trees':<26}{a / p:8.3f}")
    print(f"  {'ratio actionkit/plain':<26}{a / b:8.3f}")
    print(json.dumps({"bench": "frame", "actionkit_us": round(a, 3), "py_trees_us": round(p, 3),
                      "ratio": round(a / p, 3), "plain_us": round(b, 3)}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
