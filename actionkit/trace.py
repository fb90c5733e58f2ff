"""Tracing: what ran when, for people and tools (seed 001, 3.4's monitoring tool).

A Brain with observers reports four kinds of :class:`TraceEvent`: ``begin`` (a run
starts, before ``beginAction``), ``decide`` (after each ``decideNextAction``; detail
``continue``, ``handover`` or the Done), ``handover`` (detail: the successor's name) and
``finish`` (before ``finishAction``; reason a FinishReason value). :class:`TraceRecorder`
keeps them and writes JSON Lines. ``active_path`` and ``rich_tree`` show the actions
that are in a run now.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any, NamedTuple, Optional, Union

from .tree import defined_actions

if TYPE_CHECKING:
    from rich.tree import Tree

    from .action import Action
    from .brain import Brain

__all__ = [
    "TRACE_FORMAT",
    "TraceEvent",
    "TraceRecorder",
    "active_path",
    "load_jsonl",
    "read_jsonl",
    "rich_tree",
]


class TraceEvent(NamedTuple):
    """One engine event: frame, kind, path from the root, slot, counter, reason, detail."""

    frame: int
    kind: str
    path: tuple[str, ...]
    slot: str
    counter: int
    reason: Optional[str]
    detail: Optional[str]

    @property
    def action(self) -> str:
        """Name of the action the event is about (the last path element)."""
        return self.path[-1]

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready dict; ``path`` becomes a list."""
        d = self._asdict()
        d["path"] = list(self.path)
        return d

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> TraceEvent:
        """Inverse of :meth:`to_dict`."""
        return cls(
            int(d["frame"]),
            str(d["kind"]),
            tuple(d["path"]),
            str(d["slot"]),
            int(d["counter"]),
            d.get("reason"),
            d.get("detail"),
        )


TRACE_FORMAT = "actionkit-trace/1"
"""Value of the ``format`` key in a trace file's header line."""


class TraceRecorder:
    """An observer that keeps every event; ``write_jsonl`` saves them one JSON per line.

    >>> from actionkit import Action, Brain
    >>> brain = Brain(Action(name="Idle"))
    >>> rec = TraceRecorder.attach(brain)
    >>> _ = brain.step()
    >>> [e.kind for e in rec.events]
    ['begin', 'decide']
    """

    def __init__(self, brain_name: str = "brain", defined: Optional[list[str]] = None) -> None:
        self.brain_name = brain_name
        self.defined = defined or []
        self.events: list[TraceEvent] = []

    @classmethod
    def attach(cls, brain: Brain) -> TraceRecorder:
        """Make a recorder for ``brain`` (noting the actions its root defines) and add it."""
        recorder = cls(brain.name, defined_actions(brain.root))
        brain.add_observer(recorder)
        return recorder

    def __call__(self, event: TraceEvent) -> None:
        self.events.append(event)

    def __len__(self) -> int:
        return len(self.events)

    def __iter__(self) -> Iterator[TraceEvent]:
        return iter(self.events)

    def of_kind(self, kind: str) -> list[TraceEvent]:
        """The events of one kind, in order."""
        return [e for e in self.events if e.kind == kind]

    def write_jsonl(self, target: Union[str, Path, IO[str]]) -> None:
        """Write a header line, then one JSON object per event."""
        if isinstance(target, (str, Path)):
            with open(target, "w", encoding="utf-8") as fh:
                self._write(fh)
        else:
            self._write(target)

    def _write(self, fh: IO[str]) -> None:
        header = {"format": TRACE_FORMAT, "brain": self.brain_name, "actions": self.defined}
        fh.write(json.dumps(header) + "\n")
        for event in self.events:
            fh.write(json.dumps(event.to_dict(), separators=(",", ":")) + "\n")


def read_jsonl(source: Union[str, Path, Iterable[str]]) -> list[TraceEvent]:
    """Read events written by :meth:`TraceRecorder.write_jsonl` (header lines skipped)."""
    return load_jsonl(source)[1]


def load_jsonl(source: Union[str, Path, Iterable[str]]) -> tuple[dict[str, Any], list[TraceEvent]]:
    """The header (``{}`` if none) and the events of a JSON Lines trace."""
    if isinstance(source, (str, Path)):
        with open(source, encoding="utf-8") as fh:
            return load_jsonl(list(fh))
    header: dict[str, Any] = {}
    events = []
    for number, line in enumerate(source, 1):
        line = line.strip()
        if not line:
            continue
        try:
            d = json.loads(line)
        except json.JSONDecodeError as exc:
            raise ValueError(f"trace line {number} is not JSON: {exc}") from None
        if "format" in d:
            header = d
            continue
        try:
            events.append(TraceEvent.from_dict(d))
        except (KeyError, TypeError, ValueError) as exc:
            raise ValueError(f"trace line {number} is not a trace event: {exc!r}") from None
    return header, events


def _label(action: Action) -> str:
    return f"{action.name}[{action.counter}]"


def _path_of(action: Action) -> str:
    children = action.active_children()
    if not children:
        return _label(action)
    if len(children) == 1 and children[0][0] == "subState":
        return f"{_label(action)}>{_path_of(children[0][1])}"
    parts = ", ".join(
        _path_of(child) if slot == "subState" else f"{slot}: {_path_of(child)}"
        for slot, child in children
    )
    return f"{_label(action)}>{{{parts}}}"


def active_path(brain: Brain) -> str:
    """One line of the actions in a run, counters in brackets.

    ``Goalie[12]>DefendGoal[3]>TrackBall[3]``; parallel slots appear in braces:
    ``Player[5]>{legs: Chase[5], head: Track[2]}``. Empty string if nothing runs.
    """
    root = brain.active_root
    return _path_of(root) if root is not None else ""


def rich_tree(brain: Brain) -> Tree:
    """A ``rich`` Tree of the actions in a run, with slot names and counters."""
    from rich.tree import Tree

    tree = Tree(f"[bold]{brain.name}[/] frame {brain.frameID}")
    root = brain.active_root
    if root is not None:
        _grow(tree, "root", root)
    return tree


def _grow(node: Tree, slot: str, action: Action) -> None:
    label = f"[cyan]{action.name}[/] counter={action.counter}"
    if slot not in ("root", "subState"):
        label = f"[dim]{slot}:[/] {label}"
    branch = node.add(label)
    for child_slot, child in action.active_children():
        _grow(branch, child_slot, child)
