"""Small recording actions shared by the actionkit tests."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from actionkit import Action

Log = list[tuple[int, str, str, Any]]


class Rec(Action):
    """Logs (frame, hook, name, detail); ``decide`` picks the return value per call."""

    def __init__(self, name: str, log: Log, decide: Callable[[Rec], Any] | None = None):
        super().__init__(name)
        self.log = log
        self.decide = decide

    def beginAction(self):
        self.log.append((self.frame.id, "begin", self.name, self.counter))

    def decideNextAction(self):
        self.log.append((self.frame.id, "decide", self.name, self.counter))
        return self.decide(self) if self.decide else None

    def finishAction(self):
        self.log.append((self.frame.id, "finish", self.name, self.finishReason.value))


class Parent(Rec):
    """Runs ``self.subState`` each frame unless ``skip`` says otherwise."""

    def __init__(self, name: str, log: Log, child: Action | None = None, **kw: Any):
        super().__init__(name, log, **kw)
        self.subState = child
        self.skip: Callable[[Parent], bool] = lambda p: False
        self.result: Any = None

    def decideNextAction(self):
        self.log.append((self.frame.id, "decide", self.name, self.counter))
        if not self.skip(self):
            self.result = self.runSubState()
        return self.decide(self) if self.decide else None
