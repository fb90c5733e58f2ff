"""Anomaly reports from traces (the seed's monitoring idea, 001 3.4).

From a stream of begin/finish :class:`~actionkit.trace.TraceEvent` the report finds:

- actions defined in the behaviour but never executed (seed 3.4: "an action X is never
  executed may imply that something wrong may have happened");
- chattering: two actions taking turns in one slot with runs of at most
  ``chatter_frames`` frames, the pattern hysteresis exists to prevent (seed 3.3.5);
- runs that ended by an error, with the error;
- per action, the number of runs and their mean length in frames.

``defined_actions(root)`` (from :mod:`actionkit.tree`, kept here for existing imports)
lists the names of the actions :func:`~actionkit.tree.walk` finds from a root.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Optional

from .trace import TraceEvent
from .tree import defined_actions

__all__ = ["CHATTER_FRAMES", "Report", "Run", "anomaly_report", "defined_actions", "runs_from_events"]

CHATTER_FRAMES = 5  # a run this short that gives way to its predecessor's rival is a chatter


@dataclass(frozen=True)
class Run:
    """One run of an action: where (path, slot), from which frame, how long, how it ended."""

    path: tuple[str, ...]
    slot: str
    start: int
    length: int
    reason: Optional[str]
    detail: Optional[str] = None

    @property
    def name(self) -> str:
        return self.path[-1]

    @property
    def place(self) -> tuple[tuple[str, ...], str]:
        """The slot this run occupied: the parent's path and the slot name."""
        return self.path[:-1], self.slot

    @property
    def end(self) -> int:
        """Last frame the action was executed in (start - 1 if it never decided)."""
        return self.start + self.length - 1


def runs_from_events(events: Iterable[TraceEvent], last_frame: Optional[int] = None) -> list[Run]:
    """Pair begin and finish events into runs; runs still open end at ``last_frame``."""
    open_runs: dict[tuple[tuple[str, ...], str], TraceEvent] = {}
    runs: list[Run] = []
    frame = 0
    for e in events:
        frame = max(frame, e.frame)
        key = (e.path, e.slot)
        if e.kind == "begin":
            open_runs[key] = e
        elif e.kind == "finish":
            begin = open_runs.pop(key, None)
            start = begin.frame if begin is not None else e.frame - e.counter + 1
            runs.append(Run(e.path, e.slot, start, e.counter, e.reason, e.detail))
    end = last_frame if last_frame is not None else frame
    for (path, slot), begin in open_runs.items():
        runs.append(Run(path, slot, begin.frame, end - begin.frame + 1, None))
    runs.sort(key=lambda r: (r.start, len(r.path)))
    return runs


@dataclass
class Report:
    """What ``anomaly_report`` found; ``format()`` renders it as text."""

    never_executed: list[str]
    chattering: list[tuple[str, str, str, int]]  # (slot, action a, action b, quick switches)
    errors: list[Run]
    per_action: dict[str, tuple[int, float]]  # name -> (runs, mean length in frames)
    switches: list[tuple[str, str, str, int]] = field(default_factory=list)  # most frequent

    def format(self, title: str = "trace report") -> str:
        lines = [title, ""]
        lines.append("never executed: " + (", ".join(self.never_executed) or "none"))
        lines.append("")
        lines.append("chattering (quick back-and-forth switches in one slot):")
        if not self.chattering:
            lines.append("  none")
        for slot, a, b, n in self.chattering:
            lines.append(f"  {a} <-> {b} in {slot}: {n} switches")
        lines.append("")
        lines.append("most frequent switches:")
        if not self.switches:
            lines.append("  none")
        for slot, a, b, n in self.switches:
            lines.append(f"  {a} -> {b} in {slot}: {n}")
        lines.append("")
        lines.append(f"runs ended by an error: {len(self.errors)}")
        for run in self.errors[:20]:
            lines.append(f"  frame {run.end + 1}: {'>'.join(run.path)}: {run.detail or ''}")
        lines.append("")
        lines.append(f"{'action':<32}{'runs':>8}{'mean length':>14}")
        for name, (n, mean) in sorted(self.per_action.items(), key=lambda kv: -kv[1][0]):
            lines.append(f"{name:<32}{n:>8}{mean:>12.1f} f")
        return "\n".join(lines)


def anomaly_report(
    runs: Sequence[Run],
    defined: Iterable[str] = (),
    *,
    chatter_frames: int = CHATTER_FRAMES,
    top: int = 10,
) -> Report:
    """Find never-run actions, chattering pairs, error runs and run statistics."""
    executed = {r.name for r in runs}
    never = [name for name in defined if name not in executed]
    by_place: dict[tuple[tuple[str, ...], str], list[Run]] = defaultdict(list)
    for r in runs:
        by_place[r.place].append(r)
    switches: Counter[tuple[str, str, str]] = Counter()
    quick: Counter[tuple[str, str, str]] = Counter()
    for (parent, slot), seq in by_place.items():
        where = ">".join(parent) + (f".{slot}" if slot not in ("subState", "root") else "")
        where = where or "root"
        for before, after in zip(seq, seq[1:], strict=False):
            if before.name == after.name:
                continue
            switches[(where, before.name, after.name)] += 1
            if before.length <= chatter_frames:
                a, b = sorted((before.name, after.name))
                quick[(where, a, b)] += 1
    chattering = [(w, a, b, n) for (w, a, b), n in quick.most_common(top) if n >= 2]
    totals: dict[str, list[int]] = defaultdict(list)
    for r in runs:
        totals[r.name].append(r.length)
    per_action = {name: (len(v), sum(v) / len(v)) for name, v in totals.items()}
    errors = [r for r in runs if r.reason == "error"]
    top_switches = [(w, a, b, n) for (w, a, b), n in switches.most_common(top)]
    return Report(never, chattering, errors, per_action, top_switches)
