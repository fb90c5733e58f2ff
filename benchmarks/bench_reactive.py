"""Per-frame cost of a 3-layer reactive stack of 16 behaviours: actionkit.reactive, actions, py_trees.

The behaviour (issue 17), the same in all three, checked equal frame by frame before timing:
three layers, top first each frame — *tactics* (4 behaviours) writes two plan actuators,
*soccer* (6) reads them and writes three targets, *body* (6) reads those and writes three
commands. Each behaviour's raw activation is a clamped linear function of one sensor; it
writes one or two actuators that other behaviours of its layer write too, so most values are
blends; each layer has inhibitions (5 in all). Every layer steps every frame, so all 16
behaviours are evaluated per frame (the NimbRo periods 1, 2, 4 would cost less).

- reactive: ``actionkit.reactive.Stack`` of three ``Layer``s (rules R1-R9).
- actions: each behaviour an ``Action`` in a slot of its layer's ``Action``, which computes
  the activations, runs the active behaviours' slots and blends; a root runs the layers.
- py_trees: each behaviour's activation a leaf, then one arbiter leaf per layer (inhibition,
  shares, the active behaviours' writes, the blend), in a memory-less Sequence per layer
  under a root Sequence: the leanest py_trees tree that computes the same values.

Prints µs per frame (median of RUNS interleaved runs of FRAMES frames) and the ratios; the
last line is JSON: {"bench": "reactive", "reactive_us", "actions_us", "py_trees_us", ...}.
Run: python benchmarks/bench_reactive.py [--quick]
"""

from __future__ import annotations

import argparse
import gc
import json
import math
import statistics
import sys
import time
from collections.abc import Callable, Mapping
from typing import Any, NamedTuple

from actionkit import Action, Behaviour, Brain, Layer, Stack


class Spec(NamedTuple):
    """One behaviour: activation = gain * sensors[key] + bias (clamped); writes actuator =
    scale * sensors[source] (0 before a layer above wrote it) for each (actuator, source, scale)."""

    name: str
    key: str
    gain: float
    bias: float
    writes: tuple[tuple[str, str, float], ...]


# bottom first, as a Stack lists them; inhibitions as (inhibitor, inhibited) names
LAYERS: tuple[tuple[str, tuple[Spec, ...], tuple[tuple[str, str], ...]], ...] = (
    ("body", (
        Spec("Balance", "x0", 0.8, 0.1, (("cmd0", "target0", 1.0),)),
        Spec("Step", "x1", 0.6, 0.3, (("cmd0", "target1", 0.5), ("cmd1", "target1", 1.0))),
        Spec("Lean", "x2", 0.5, 0.2, (("cmd1", "target2", 0.8),)),
        Spec("Kick", "x3", 0.9, -0.2, (("cmd2", "target0", 1.2),)),
        Spec("Turn", "x4", 0.4, 0.4, (("cmd2", "target2", -0.6), ("cmd0", "x4", 0.1))),
        Spec("Hold", "x5", 0.3, 0.1, (("cmd1", "x5", 0.2),)),
    ), (("Kick", "Step"), ("Kick", "Lean"))),
    ("soccer", (
        Spec("Search", "x0", -0.7, 0.5, (("target0", "plan0", 0.3),)),
        Spec("Approach", "x1", 0.9, 0.0, (("target0", "plan0", 1.0), ("target1", "plan1", 0.5))),
        Spec("Position", "x2", 0.7, 0.1, (("target1", "plan1", 1.0),)),
        Spec("Dribble", "x3", 0.8, -0.1, (("target2", "plan0", 0.7),)),
        Spec("Avoid", "x4", 0.6, 0.0, (("target2", "x4", -0.5), ("target0", "x4", 0.2))),
        Spec("Gaze", "x5", 0.5, 0.3, (("target1", "x5", 0.3),)),
    ), (("Dribble", "Approach"), ("Avoid", "Position"))),
    ("tactics", (
        Spec("Attack", "x0", 0.9, 0.1, (("plan0", "x0", 1.0),)),
        Spec("Defend", "x1", 0.8, 0.0, (("plan0", "x1", -1.0), ("plan1", "x1", 0.5))),
        Spec("Support", "x2", 0.6, 0.2, (("plan1", "x2", 1.0),)),
        Spec("Keep", "x3", 0.5, 0.1, (("plan1", "x3", 0.4),)),
    ), (("Defend", "Support"),)),
)


def sensors_at(frame: int) -> dict[str, float]:
    """The base sensors of frame ``frame``: six slowly varying signals in [-1, 1]."""
    return {f"x{i}": math.sin(0.05 * frame * (i + 1) + i) for i in range(6)}


def _clamp(a: float) -> float:
    return 0.0 if a < 0.0 else 1.0 if a > 1.0 else a


def arbitrate(raws: list[float], plan: Plan,
              execute: Callable[[int], dict[str, float]]) -> tuple[list[float], dict[str, float]]:
    """Rules R2, R3, R6 written plainly (for the actions and py_trees versions): the final
    activations and the blended values; ``execute(i)`` returns behaviour i's writes."""
    t = list(raws)
    for i, inhibitors in plan:
        for k in inhibitors:
            t[i] *= 1.0 - t[k]
    total = sum(t)
    finals = [x / total if total > 0.0 else 0.0 for x in t]
    sums: dict[str, list[float]] = {}
    for i, level in enumerate(finals):
        if level > 0.0:
            for name, value in execute(i).items():
                entry = sums.get(name)
                if entry is None:
                    sums[name] = [level * value, level, value, value]
                else:
                    entry[0] += level * value
                    entry[1] += level
                    entry[2] = min(entry[2], value)
                    entry[3] = max(entry[3], value)
    return finals, {name: min(max(s / w, lo), hi) for name, (s, w, lo, hi) in sums.items()}


Plan = list[tuple[int, tuple[int, ...]]]  # (inhibited behaviour, its inhibitors) by index


def _plan(specs: tuple[Spec, ...], inhibits: tuple[tuple[str, str], ...]) -> Plan:
    index = {s.name: i for i, s in enumerate(specs)}
    by_target: dict[int, list[int]] = {}
    for a, b in inhibits:
        by_target.setdefault(index[b], []).append(index[a])
    return sorted((j, tuple(i)) for j, i in by_target.items())  # no chains here: any order


def _writes(spec: Spec, sensors: Mapping[str, float]) -> dict[str, float]:
    return {name: scale * sensors.get(source, 0.0) for name, source, scale in spec.writes}


# ----- actionkit.reactive ----------------------------------------------------------------------
class SpecBehaviour(Behaviour):
    def __init__(self, spec: Spec) -> None:
        super().__init__(spec.name)
        self.spec = spec

    def activation(self) -> float:
        s = self.spec
        return s.gain * self.sensors[s.key] + s.bias

    def execute(self) -> None:
        sensors = self.sensors
        for name, source, scale in self.spec.writes:
            self.write(name, scale * sensors.get(source, 0.0))


def reactive_stack() -> Stack:
    layers = []
    for name, specs, inhibits in LAYERS:
        behaviours = {s.name: SpecBehaviour(s) for s in specs}
        table: dict[Behaviour, list[Behaviour]] = {}
        for a, b in inhibits:
            table.setdefault(behaviours[a], []).append(behaviours[b])
        layers.append(Layer(list(behaviours.values()), inhibits=table, name=name))
    return Stack(layers)


def reactive_run(frames: int, first: int = 1) -> Callable[[], Any]:
    stack = reactive_stack()
    inputs = [sensors_at(f) for f in range(first, first + frames)]

    def go() -> list[dict[str, Any]]:
        step = stack.step
        return [step(s) for s in inputs]

    return go


# ----- actions ---------------------------------------------------------------------------------
class BehaviourAction(Action):
    """A behaviour as an action: its layer runs it while active; it leaves its writes there."""

    def __init__(self, spec: Spec, layer: LayerAction) -> None:
        super().__init__(spec.name)
        self.spec = spec
        self.layer = layer

    def decideNextAction(self) -> None:
        self.layer.written = _writes(self.spec, self.layer.sensors)


class LayerAction(Action):
    def __init__(self, name: str, specs: tuple[Spec, ...], inhibits: tuple[tuple[str, str], ...]) -> None:
        super().__init__(name)
        self.specs = specs
        self.plan = _plan(specs, inhibits)
        self.children = [BehaviourAction(s, self) for s in specs]
        for child in self.children:
            self.set_slot(child.name, child)
        self.sensors: Mapping[str, float] = {}
        self.written: dict[str, float] = {}
        self.output: dict[str, float] = {}
        self.actuators: dict[str, float] = {}

    def execute(self, i: int) -> dict[str, float]:
        self.run_slot(self.children[i].name)
        return self.written

    def decideNextAction(self) -> None:
        sensors = self.sensors
        raws = [_clamp(s.gain * sensors[s.key] + s.bias) for s in self.specs]
        _, self.output = arbitrate(raws, self.plan, self.execute)
        self.actuators.update(self.output)


class StackAction(Action):
    def __init__(self) -> None:
        super().__init__("Stack")
        self.layers = [LayerAction(name, specs, inhibits) for name, specs, inhibits in LAYERS]
        for layer in self.layers:
            self.set_slot(layer.name, layer)

    def decideNextAction(self) -> None:
        percept = self.frame.percept
        above: dict[str, float] = {}
        for layer in reversed(self.layers):
            layer.sensors = {**percept, **above} if above else percept
            self.run_slot(layer.name)
            above = layer.actuators
        self.frame.command = self.layers[0].output


def actions_run(frames: int, first: int = 1) -> Callable[[], Any]:
    root = StackAction()
    brain = Brain(root)
    inputs = [sensors_at(f) for f in range(first, first + frames)]

    def go() -> list[dict[str, Any]]:
        out = []
        for s in inputs:
            brain.step(s)
            out.append(brain.frame.command)
        return out

    return go


# ----- py_trees --------------------------------------------------------------------------------
def py_trees_run(frames: int, first: int = 1) -> Callable[[], Any]:
    import py_trees
    from py_trees.common import Status

    class Board:
        """The layer's shared state, as plain attributes (faster than py_trees' Blackboard)."""

        def __init__(self, specs: tuple[Spec, ...], inhibits: tuple[tuple[str, str], ...]) -> None:
            self.specs = specs
            self.plan = _plan(specs, inhibits)
            self.raws = [0.0] * len(specs)
            self.sensors: Mapping[str, float] = {}
            self.output: dict[str, float] = {}
            self.actuators: dict[str, float] = {}

    class ActivationLeaf(py_trees.behaviour.Behaviour):  # type: ignore[misc]
        def __init__(self, board: Board, i: int) -> None:
            super().__init__(board.specs[i].name)
            self.board, self.i, self.spec = board, i, board.specs[i]

        def update(self) -> Status:
            s = self.spec
            self.board.raws[self.i] = _clamp(s.gain * self.board.sensors[s.key] + s.bias)
            return Status.SUCCESS

    class ArbiterLeaf(py_trees.behaviour.Behaviour):  # type: ignore[misc]
        def __init__(self, board: Board, below: Board | None, base: list[Mapping[str, float]]) -> None:
            super().__init__("Arbiter")
            self.board, self.below, self.base = board, below, base

        def update(self) -> Status:
            b = self.board
            sensors = b.sensors
            _, b.output = arbitrate(b.raws, b.plan, lambda i: _writes(b.specs[i], sensors))
            b.actuators.update(b.output)
            if self.below is not None:  # the next layer down reads these actuators
                self.below.sensors = {**self.base[0], **b.actuators}
            return Status.SUCCESS

    boards = [Board(specs, inhibits) for _, specs, inhibits in LAYERS]
    base: list[Mapping[str, float]] = [{}]
    root = py_trees.composites.Sequence("Stack", memory=False)
    for k in range(len(LAYERS) - 1, -1, -1):
        board = boards[k]
        layer = py_trees.composites.Sequence(LAYERS[k][0], memory=False)
        layer.add_children([ActivationLeaf(board, i) for i in range(len(board.specs))]
                           + [ArbiterLeaf(board, boards[k - 1] if k else None, base)])
        root.add_child(layer)
    root.setup_with_descendants()
    inputs = [sensors_at(f) for f in range(first, first + frames)]
    top = boards[-1]

    def go() -> list[dict[str, Any]]:
        out = []
        tick = root.tick_once
        for s in inputs:
            base[0] = s
            top.sensors = s
            tick()
            out.append(boards[0].output)
        return out

    return go


def _timed(run: Callable[[], Any], frames: int) -> float:
    gc.collect()
    start = time.perf_counter()
    run()
    return (time.perf_counter() - start) / frames * 1e6


def _same(a: list[dict[str, Any]], b: list[dict[str, Any]]) -> bool:
    return all(x.keys() == y.keys() and all(math.isclose(x[k], y[k], abs_tol=1e-12) for k in x)
               for x, y in zip(a, b, strict=True))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="3 runs of 2,000 frames")
    args = parser.parse_args(argv)
    runs, frames = (3, 2_000) if args.quick else (7, 20_000)
    try:
        from importlib.metadata import version as _version

        import py_trees  # noqa: F401

        version = _version("py_trees")
    except ImportError:
        print("py_trees is missing: pip install '.[bench]'", file=sys.stderr)
        return 2
    check = [maker(600)() for maker in (reactive_run, actions_run, py_trees_run)]
    if not (_same(check[0], check[1]) and _same(check[0], check[2])):
        print("the three versions disagree: not the same behaviour, so no timing", file=sys.stderr)
        return 1
    blended = sum(1 for out in check[0] for _ in out) / len(check[0])
    times: dict[str, list[float]] = {"reactive": [], "actions": [], "py_trees": []}
    for _ in range(runs):  # interleaved, so machine noise hits all alike
        for name, maker in (("reactive", reactive_run), ("actions", actions_run), ("py_trees", py_trees_run)):
            times[name].append(_timed(maker(frames), frames))
    r, a, p = (statistics.median(times[k]) for k in ("reactive", "actions", "py_trees"))
    print(f"16 behaviours in 3 layers per frame ({blended:.1f} actuators out of the bottom layer a frame), "
          f"median of {runs} runs x {frames:,} frames; the three agree on 600 frames")
    print(f"  {'actionkit.reactive':<28}{r:8.2f} us/frame")
    print(f"  {'as actionkit actions':<28}{a:8.2f} us/frame")
    print(f"  {'py_trees ' + version:<28}{p:8.2f} us/frame")
    print(f"  {'ratio reactive/py_trees':<28}{r / p:8.3f}  (issue 17 wants <= 0.5)")
    print(f"  {'ratio reactive/actions':<28}{r / a:8.3f}")
    print(json.dumps({"bench": "reactive", "reactive_us": round(r, 3), "actions_us": round(a, 3),
                      "py_trees_us": round(p, 3), "ratio_vs_py_trees": round(r / p, 3),
                      "ratio_vs_actions": round(r / a, 3)}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
