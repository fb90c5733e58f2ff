"""Hypothesis strategies and invariant checks for property-testing action trees.

``action_trees()`` draws a random tree of :class:`ScriptedAction`: every node has a few
slots, each with a pool of candidate children, and a script of per-frame decisions (go
on, hand over to a sibling, end with DONE or a failure, raise; per slot run, skip,
switch to another child, clear). Every real hook call lands in a shared :class:`HookLog`,
and the ``check_*`` functions read that log and return the violations of one invariant
each (an empty list means it holds)::

    from hypothesis import given
    from actionkit.testing import action_trees, check_all, run_frames

    @given(action_trees(), st.integers(1, 30))
    def test_semantics_hold(tree, frames):
        run_frames(tree, frames)
        assert check_all(tree.log) == []

For :mod:`actionkit.reactive`, ``layer_specs()`` draws a layer of :class:`ScriptedBehaviour`
(raw activations and writes scripted per step) with a random acyclic inhibition graph, and
``build_layer(spec)`` builds it afresh, so a property can build the same layer twice.

Needs ``hypothesis`` (the ``test`` extra).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any, NamedTuple, Optional

from hypothesis import strategies as st

from .action import SUBSTATE, Action, Decision
from .brain import Brain
from .errors import ActionError
from .outcome import DONE, fail
from .reactive import Behaviour, Layer

__all__ = [
    "ACTUATOR_KINDS",
    "BehaviourSpec",
    "HookLog",
    "HookRecord",
    "LayerSpec",
    "NodeSpec",
    "ScriptedAction",
    "ScriptedBehaviour",
    "ScriptedError",
    "ScriptedTree",
    "Step",
    "action_trees",
    "behaviour_specs",
    "build_layer",
    "build_tree",
    "check_all",
    "check_begin_finish_alternate",
    "check_children_finish_first",
    "check_counter_counts_decides",
    "check_finish_in_last_frame_or_next",
    "check_last_frame_id",
    "check_nothing_open",
    "check_one_run_per_slot",
    "check_runs_consecutive",
    "layer_specs",
    "raw_activations",
    "reactive_layers",
    "run_frames",
    "steps",
    "tree_specs",
]

class ScriptedError(Exception):
    """Raised by a ScriptedAction whose script says ``raise``."""


class HookRecord(NamedTuple):
    """One hook call: frame, kind (begin/decide/finish), action, counter, reason, where."""

    frame: int
    kind: str
    name: str
    counter: int
    reason: Optional[str]
    parent: Optional[str]
    slot: Optional[str]


class HookLog(list[HookRecord]):
    """The hook calls of a tree, in call order."""


@dataclass(frozen=True)
class Step:
    """One scripted frame: a verdict and, per slot, an operation ``(op, child_index)``.

    ``catch`` makes the action swallow ScriptedError and ActionError raised by its
    children, to exercise the path where an ancestor goes on after an error.
    """

    verdict: str = "go"
    target: int = 0
    slot_ops: tuple[tuple[str, int], ...] = ()
    catch: bool = False


class ScriptedAction(Action):
    """An action whose every decision comes from ``script`` (cycled over its decides).

    ``raise_in="begin"`` (or ``"finish"``) makes every ``raise_every``-th call of that
    hook raise ScriptedError, after the call has been logged.
    """

    def __init__(
        self,
        name: str,
        script: Sequence[Step],
        log: HookLog,
        pools: Optional[dict[str, list[ScriptedAction]]] = None,
        raise_in: Optional[str] = None,
        raise_every: int = 3,
    ) -> None:
        super().__init__(name)
        if not script:
            raise ValueError(f"{name}: a script needs at least one step")
        self.script = list(script)
        self.log = log
        self.pools = pools or {}
        self.peers: list[ScriptedAction] = []
        self.calls = 0
        self.raise_in = raise_in
        self.raise_every = raise_every
        self.begins = 0
        self.finishes = 0

    def _record(self, kind: str, reason: Optional[str] = None) -> None:
        frame = self.frame.id if self.frame is not None else 0
        parent = self.parent
        where = parent.name if parent is not None else ("brain" if self.inRun else None)
        self.log.append(
            HookRecord(frame, kind, self.name, self.counter, reason, where, self.slot_name)
        )

    def beginAction(self) -> None:
        self._record("begin")
        self.begins += 1
        if self.raise_in == "begin" and self.begins % self.raise_every == 0:
            raise ScriptedError(f"{self.name}: scripted error in beginAction")
        for slot, pool in self.pools.items():
            if self.slot(slot) is None:
                self.set_slot(slot, pool[0])

    def decideNextAction(self) -> Decision:
        self._record("decide")
        step = self.script[self.calls % len(self.script)]
        self.calls += 1
        for (slot, pool), (op, index) in zip(self.pools.items(), step.slot_ops, strict=False):
            if op == "clear":
                self.set_slot(slot, None)
                continue
            if op == "skip":
                continue
            if op == "switch" or self.slot(slot) is None:
                self.set_slot(slot, pool[index % len(pool)])
            try:
                self.run_slot(slot)
            except (ScriptedError, ActionError):
                if not step.catch:
                    raise
        if step.verdict == "handover" and self.peers:
            return self.peers[step.target % len(self.peers)]
        if step.verdict == "done":
            return DONE
        if step.verdict == "fail":
            return fail("scripted failure")
        if step.verdict == "raise":
            raise ScriptedError(f"{self.name}: scripted error at frame {self.lastFrameID}")
        return None

    def finishAction(self) -> None:
        reason = self.finishReason.value if self.finishReason is not None else None
        frame = self.frame.id if self.frame is not None else 0
        self.log.append(HookRecord(frame, "finish", self.name, self.counter, reason, None, None))
        self.finishes += 1
        if self.raise_in == "finish" and self.finishes % self.raise_every == 0:
            raise ScriptedError(f"{self.name}: scripted error in finishAction")


@dataclass
class ScriptedTree:
    """A drawn tree: its root, every node by name, and the shared hook log."""

    root: ScriptedAction
    nodes: dict[str, ScriptedAction]
    log: HookLog = field(default_factory=HookLog)
    brain: Optional[Brain] = None
    errors: list[BaseException] = field(default_factory=list)


_VERDICTS = ("go",) * 4 + ("handover",) * 2 + ("done", "fail", "raise")
_OPS = ("run", "run", "skip", "skip", "switch", "clear")


def steps(n_slots: int, max_pool: int) -> st.SearchStrategy[Step]:
    """One scripted decision for an action with ``n_slots`` slots.

    Drawn as one integer read in mixed radix (verdict, target, each slot's op and
    index, catch), so a frame costs hypothesis one draw, and shrinking toward 0 gives
    the plainest step: go on, run every slot, catch nothing.
    """
    pool = max(max_pool, 1)
    size = len(_VERDICTS) * pool * (len(_OPS) * pool) ** n_slots * 2

    def decode(code: int) -> Step:
        code, verdict = divmod(code, len(_VERDICTS))
        code, target = divmod(code, pool)
        ops = []
        for _ in range(n_slots):
            code, op = divmod(code, len(_OPS))
            code, index = divmod(code, pool)
            ops.append((_OPS[op], index))
        return Step(_VERDICTS[verdict], target, tuple(ops), bool(code))

    return st.integers(0, size - 1).map(decode)


class NodeSpec(NamedTuple):
    """A node to build, in plain values, so that a failing tree prints as code to paste.

    ``pools`` holds one tuple of candidate children per slot (the first slot is
    ``subState``, then ``s1``, ``s2``, ...); with ``shared`` the second slot's pool also
    holds the first pool's first instance (one instance reachable from two slots).
    ``raise_in`` is None, ``"begin"`` or ``"finish"``, raising at every ``raise_every``-th
    call of that hook (see :class:`ScriptedAction`).
    """

    script: tuple[Step, ...]
    pools: tuple[tuple[NodeSpec, ...], ...] = ()
    shared: bool = False
    raise_in: Optional[str] = None
    raise_every: int = 3


@st.composite
def tree_specs(
    draw: Callable[[st.SearchStrategy[Any]], Any],
    max_depth: int = 3,
    max_slots: int = 3,
    max_pool: int = 2,
    max_script: int = 6,
    share_instances: bool = True,
) -> NodeSpec:
    """A random :class:`NodeSpec` of depth at most ``max_depth``; build it with :func:`build_tree`.

    Some nodes raise in every first, second or third ``beginAction`` or ``finishAction``. With
    ``share_instances`` a pool may also hold an instance from a sibling slot's pool,
    so a tree can run one instance in two slots (which must raise SlotConflictError).
    A failing example prints as a ``NodeSpec(...)`` expression, ready for ``@example``.
    """

    # Strategies are built once per call, not per node: building and validating them
    # cost hypothesis far more than drawing from them.
    slot_count, pool_size, coin = st.integers(0, max_slots), st.integers(1, max_pool), st.booleans()
    scripts = [
        st.lists(steps(n, max_pool), min_size=1, max_size=max_script).map(tuple)
        for n in range(max_slots + 1)
    ]
    raises = st.sampled_from((None, None, "begin", "finish", "finish"))
    every = st.integers(1, 3)

    def spec(depth: int) -> NodeSpec:
        n_slots = draw(slot_count) if depth < max_depth else 0
        pools = tuple(
            tuple(spec(depth + 1) for _ in range(draw(pool_size))) for _ in range(n_slots)
        )
        shared = bool(share_instances and len(pools) > 1 and draw(coin))
        script = draw(scripts[len(pools)])
        raise_in = draw(raises)
        return NodeSpec(script, pools, shared, raise_in, draw(every) if raise_in else 3)

    return spec(0)


def build_tree(spec: NodeSpec) -> ScriptedTree:
    """A fresh :class:`ScriptedTree` from ``spec``; nodes are named n0, n1, ... in pre-order."""
    log = HookLog()
    names = itertools.count()
    nodes: dict[str, ScriptedAction] = {}

    def build(node: NodeSpec) -> ScriptedAction:
        name = f"n{next(names)}"
        slot_names = [SUBSTATE, *(f"s{i}" for i in range(1, len(node.pools)))][: len(node.pools)]
        pools: dict[str, list[ScriptedAction]] = {}
        for slot, members in zip(slot_names, node.pools, strict=True):
            pool = [build(member) for member in members]
            for member in pool:
                member.peers = pool
            pools[slot] = pool
        if node.shared and len(pools) > 1:
            first, second = list(pools.values())[:2]
            second.append(first[0])
        action = ScriptedAction(name, node.script, log, pools, node.raise_in, node.raise_every)
        nodes[name] = action
        return action

    root = build(spec)
    return ScriptedTree(root, nodes, log)


def action_trees(
    max_depth: int = 3,
    max_slots: int = 3,
    max_pool: int = 2,
    max_script: int = 6,
    share_instances: bool = True,
) -> st.SearchStrategy[ScriptedTree]:
    """Random :class:`ScriptedTree` objects: :func:`tree_specs` built with :func:`build_tree`."""
    return tree_specs(max_depth, max_slots, max_pool, max_script, share_instances).map(build_tree)


def run_frames(tree: ScriptedTree, frames: int, *, close: bool = True) -> ScriptedTree:
    """Step a Brain over ``tree`` for ``frames`` frames, keeping errors; then close it."""
    brain = tree.brain if tree.brain is not None else Brain(tree.root)
    tree.brain = brain
    for _ in range(frames):
        try:
            brain.step()
        except (ScriptedError, ActionError) as exc:
            tree.errors.append(exc)
    if close:
        try:
            brain.close()
        except ScriptedError as exc:
            tree.errors.append(exc)
    return tree


# ----- invariant checks ---------------------------------------------------------------
def _by_action(log: Iterable[HookRecord]) -> dict[str, list[HookRecord]]:
    out: dict[str, list[HookRecord]] = {}
    for rec in log:
        out.setdefault(rec.name, []).append(rec)
    return out


def _runs(records: list[HookRecord]) -> list[list[HookRecord]]:
    """Split one action's records into runs (begin ... finish)."""
    runs: list[list[HookRecord]] = []
    for rec in records:
        if rec.kind == "begin" or not runs:
            runs.append([rec])
        else:
            runs[-1].append(rec)
    return runs


def check_begin_finish_alternate(log: Sequence[HookRecord]) -> list[str]:
    """Per action, begin and finish alternate, starting with begin."""
    problems = []
    for name, recs in _by_action(log).items():
        expect = "begin"
        for rec in recs:
            if rec.kind in ("begin", "finish"):
                if rec.kind != expect:
                    problems.append(
                        f"{name}: {rec.kind} at frame {rec.frame} where {expect} was due"
                    )
                expect = "finish" if rec.kind == "begin" else "begin"
    return problems


def check_counter_counts_decides(log: Sequence[HookRecord]) -> list[str]:
    """Every decide is inside a run; counter is 0 at begin and k at the run's k-th decide."""
    problems = []
    for name, recs in _by_action(log).items():
        open_run = False
        decides = 0
        for rec in recs:
            if rec.kind == "begin":
                open_run, decides = True, 0
                if rec.counter != 0:
                    problems.append(f"{name}: counter {rec.counter} at begin (frame {rec.frame})")
            elif rec.kind == "decide":
                decides += 1
                if not open_run:
                    problems.append(f"{name}: decide outside a run at frame {rec.frame}")
                if rec.counter != decides:
                    problems.append(
                        f"{name}: counter {rec.counter} at decide {decides} (frame {rec.frame})"
                    )
            else:
                open_run = False
    return problems


def check_runs_consecutive(log: Sequence[HookRecord]) -> list[str]:
    """A run's decides fall in consecutive frames, one per frame."""
    problems = []
    for name, recs in _by_action(log).items():
        for run in _runs(recs):
            frames = [r.frame for r in run if r.kind == "decide"]
            for a, b in zip(frames, frames[1:], strict=False):
                if b != a + 1:
                    problems.append(f"{name}: a run decided in frame {a} and then in frame {b}")
    return problems


def check_finish_in_last_frame_or_next(log: Sequence[HookRecord]) -> list[str]:
    """A run finishes in the frame of its last decide or, late, in the frame after."""
    problems = []
    for name, recs in _by_action(log).items():
        for run in _runs(recs):
            if run[-1].kind != "finish":
                continue
            last = max(r.frame for r in run[:-1])
            if run[-1].frame not in (last, last + 1):
                problems.append(
                    f"{name}: last executed in frame {last}, finished in frame {run[-1].frame}"
                )
    return problems


def check_one_run_per_slot(log: Sequence[HookRecord]) -> list[str]:
    """Per slot at most one action is in a run: the old one finishes before the new begins."""
    problems = []
    holder: dict[tuple[Optional[str], Optional[str]], str] = {}
    where: dict[str, tuple[Optional[str], Optional[str]]] = {}
    for rec in log:
        if rec.kind == "begin":
            key = (rec.parent, rec.slot)
            if key in holder:
                problems.append(
                    f"{rec.name} began in slot {key} at frame {rec.frame} while "
                    f"{holder[key]} was still in a run there"
                )
            holder[key] = rec.name
            where[rec.name] = key
        elif rec.kind == "finish" and rec.name in where:
            key = where.pop(rec.name)
            if holder.get(key) == rec.name:
                del holder[key]
    return problems


def check_children_finish_first(log: Sequence[HookRecord]) -> list[str]:
    """When an action finishes, none of the runs it started as parent is still open."""
    problems = []
    parent_of: dict[str, Optional[str]] = {}
    for rec in log:
        if rec.kind == "begin":
            parent_of[rec.name] = rec.parent
        elif rec.kind == "finish":
            parent_of.pop(rec.name, None)
            orphans = [child for child, parent in parent_of.items() if parent == rec.name]
            if orphans:
                problems.append(
                    f"{rec.name} finished at frame {rec.frame} before its children {orphans}"
                )
    return problems


def check_nothing_open(log: Sequence[HookRecord]) -> list[str]:
    """Every run that began has finished (use after ``Brain.close()``)."""
    open_runs: dict[str, int] = {}
    for rec in log:
        if rec.kind == "begin":
            open_runs[rec.name] = rec.frame
        elif rec.kind == "finish":
            open_runs.pop(rec.name, None)
    return [f"{name}: began at frame {frame}, never finished" for name, frame in open_runs.items()]


def check_last_frame_id(log: Sequence[HookRecord], nodes: dict[str, ScriptedAction]) -> list[str]:
    """Each action's ``lastFrameID`` is the frame of its last decide (0 if never decided)."""
    last: dict[str, int] = {}
    for rec in log:
        if rec.kind == "decide":
            last[rec.name] = rec.frame
    return [
        f"{name}: lastFrameID {node.lastFrameID}, last decide in frame {last.get(name, 0)}"
        for name, node in nodes.items()
        if node.lastFrameID != last.get(name, 0)
    ]


def check_all(log: Sequence[HookRecord]) -> list[str]:
    """All log-only checks together (not ``check_last_frame_id``, which needs the nodes)."""
    return [
        *check_begin_finish_alternate(log),
        *check_counter_counts_decides(log),
        *check_runs_consecutive(log),
        *check_finish_in_last_frame_or_next(log),
        *check_one_run_per_slot(log),
        *check_children_finish_first(log),
        *check_nothing_open(log),
    ]


# ----- reactive layers (actionkit.reactive) ---------------------------------------------------
ACTUATOR_KINDS: dict[str, str] = {"speed": "number", "gait": "vector", "kick": "flag"}
"""The actuators a drawn layer's behaviours write, and the kind of value each takes (R6, R7)."""


class BehaviourSpec(NamedTuple):
    """A scripted behaviour: raw activations and writes per step (both cycled)."""

    name: str
    activations: tuple[float, ...]
    writes: tuple[tuple[tuple[str, Any], ...], ...]


class LayerSpec(NamedTuple):
    """A drawn layer: its behaviours, inhibitions as index pairs (inhibitor, inhibited), period."""

    behaviours: tuple[BehaviourSpec, ...]
    inhibits: tuple[tuple[int, int], ...]
    period: int


class ScriptedBehaviour(Behaviour):
    """A behaviour whose raw activation and writes come from its spec, step by step.

    ``calls`` records ``(step, "execute" | "inhibited", just_activated, just_inhibited)``.
    """

    def __init__(self, spec: BehaviourSpec) -> None:
        super().__init__(spec.name)
        self.spec = spec
        self.step_no = 0
        self.calls: list[tuple[int, str, bool, bool]] = []

    def activation(self) -> float:
        a = self.spec.activations[self.step_no % len(self.spec.activations)]
        self.step_no += 1
        return a

    def execute(self) -> None:
        self.calls.append((self.step_no, "execute", self.just_activated, self.just_inhibited))
        for name, value in self.spec.writes[(self.step_no - 1) % len(self.spec.writes)]:
            self.write(name, value)

    def inhibited(self) -> None:
        self.calls.append((self.step_no, "inhibited", self.just_activated, self.just_inhibited))


_FINITE = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False)
_VALUES: dict[str, st.SearchStrategy[Any]] = {
    "number": _FINITE,
    "vector": st.tuples(_FINITE, _FINITE, _FINITE),
    "flag": st.sampled_from([True, False, "left", "right", None]),
}


def raw_activations() -> st.SearchStrategy[float]:
    """Raw activations as behaviours return them: mostly in [0, 1], with 0, 1 and values
    outside the interval (which R1 clamps)."""
    return st.one_of(st.floats(0.0, 1.0), st.sampled_from([0.0, 1.0, 0.0, 1.0]),
                     st.floats(-2.0, 3.0, allow_nan=False))


@st.composite
def behaviour_specs(draw: st.DrawFn, name: str, steps: int = 4) -> BehaviourSpec:
    """One scripted behaviour with ``steps`` steps of activations and writes."""
    activations = tuple(draw(st.lists(raw_activations(), min_size=1, max_size=steps)))
    writes = []
    for _ in range(draw(st.integers(1, steps))):
        names = draw(st.lists(st.sampled_from(sorted(ACTUATOR_KINDS)), unique=True, max_size=3))
        writes.append(tuple((n, draw(_VALUES[ACTUATOR_KINDS[n]])) for n in names))
    return BehaviourSpec(name, activations, tuple(writes))


@st.composite
def layer_specs(draw: st.DrawFn, max_behaviours: int = 7, max_period: int = 4) -> LayerSpec:
    """A layer of 1-``max_behaviours`` scripted behaviours and a random acyclic inhibition graph
    (edges go forward in a drawn permutation, so any DAG on the behaviours can come up)."""
    n = draw(st.integers(1, max_behaviours))
    behaviours = tuple(draw(behaviour_specs(f"b{i}")) for i in range(n))
    rank = draw(st.permutations(range(n)))
    pairs = [(i, j) for i in range(n) for j in range(n) if rank.index(i) < rank.index(j)]
    inhibits = tuple(draw(st.lists(st.sampled_from(pairs), unique=True, max_size=2 * n))) if pairs else ()
    return LayerSpec(behaviours, inhibits, draw(st.integers(1, max_period)))


def build_layer(spec: LayerSpec, name: str = "layer", drop: Optional[int] = None) -> Layer:
    """A fresh Layer of ScriptedBehaviours for ``spec``; ``drop`` leaves out that behaviour's
    inhibitions (to compare a layer with and without an inhibitor, R3)."""
    behaviours = [ScriptedBehaviour(b) for b in spec.behaviours]
    inhibits: dict[Behaviour, list[Behaviour]] = {}
    for i, j in spec.inhibits:
        if i != drop:
            inhibits.setdefault(behaviours[i], []).append(behaviours[j])
    return Layer(behaviours, inhibits=inhibits, period=spec.period, name=name)


def reactive_layers(max_behaviours: int = 7) -> st.SearchStrategy[Layer]:
    """Fresh random layers (see :func:`layer_specs`)."""
    return layer_specs(max_behaviours).map(build_layer)
