"""Pipelines: ``a >> b >> c`` runs a, then b, then c (seed 001, 3.3.7).

Each stage hands over with ``return self.outState``. The pipeline is itself an Action:
it begins at its first stage, runs the current stage each frame, ends with its own
``outState`` when a stage ends with DONE, and ends with the failure when a stage fails.
Wiring can change while it runs (the seed's Dynamic Architecture): a stage hands over to
whatever its outState is at that moment.
"""

from __future__ import annotations

from typing import Optional

from .action import Action, Decision
from .errors import NotAnActionError

__all__ = ["Pipeline"]


class Pipeline(Action):
    """An Action running ``stages`` in order through their outState pipes.

    >>> p = Action(name="a") >> Action(name="b")
    >>> p.stages[0].outState is p.stages[1]
    True
    """

    def __init__(self, *stages: Action, name: Optional[str] = None) -> None:
        super().__init__(name if name is not None else "Pipeline")
        if not stages:
            raise ValueError("Pipeline() needs at least one stage")
        self.stages: list[Action] = []
        for stage in stages:
            self._append(stage)

    def _append(self, stage: Action) -> None:
        if not isinstance(stage, Action):
            raise NotAnActionError(
                f"{self.name}: a pipeline stage must be an Action, not {stage!r}; "
                "write `A() >> B()` with instances"
            )
        if self.stages:
            self.stages[-1].setOutState(stage)
        self.stages.append(stage)

    def __rshift__(self, other: Action) -> Pipeline:
        """``pipeline >> c`` wires the last stage to ``c`` and extends this pipeline in place."""
        self._append(other)
        return self

    def beginAction(self) -> None:
        self.subState = self.stages[0]

    def decideNextAction(self) -> Decision:
        end = self.runSubState()
        if end is None:
            return None
        return self.outState if end.ok else end
