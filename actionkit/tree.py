"""Walking an action tree: every action a behaviour defines, found from its root.

:func:`walk` is the one traversal that the trace header (:func:`defined_actions`), the
anomaly report and hot reload use. It follows what an action holds, not what is running:
slots and their occupants, the ``outState`` pipe and every attribute (also inside lists,
tuples, sets and dict values), so a child that has never run is found too. For what runs
now, follow ``Action.active_children()`` from ``Brain.active_root``.

>>> from actionkit import Action, walk
>>> root = Action(name="Root")
>>> root.subState = Action(name="Leaf")
>>> [a.name for a in walk(root)]
['Root', 'Leaf']
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from .action import Action

__all__ = ["defined_actions", "walk", "walk_all"]


def walk(*roots: Action) -> Iterator[Action]:
    """Yield every Action reachable from ``roots``, each once, depth first, parents first.

    From an action the walk goes to its slots' occupants (in slot order), then its
    ``outState``, then its attributes in definition order; lists, tuples, sets and dict
    values are looked into, and so is what an object's ``actionkit_children()`` returns
    (a reactive behaviour's attributes, a ReactiveAction's behaviours); other objects are
    not. An action reached twice (or through a cycle) is yielded the first time only.

    It is lazy (slots and containers are looked into when the walk reaches them): to
    change the tree while walking it, as a reload swapping classes does, take
    ``list(walk(...))`` first.
    """
    for obj in _walk(roots):
        if isinstance(obj, Action):
            yield obj


def walk_all(*roots: Action) -> Iterator[Any]:
    """What :func:`walk` yields and, in walk order among them, the other objects it looks
    into through their ``actionkit_children()`` (reactive behaviours), each once: hot reload
    moves both to new code."""
    return _walk(roots)


def _walk(roots: tuple[Action, ...]) -> Iterator[Any]:
    seen: set[int] = set()
    stack: list[Any] = list(reversed(roots))
    while stack:
        obj = stack.pop()
        if isinstance(obj, Action):
            if id(obj) in seen:
                continue
            seen.add(id(obj))
            children: list[Any] = list(obj.slots.values())
            children.append(obj.outState)
            children.extend(vars(obj).values())
            more = getattr(obj, "actionkit_children", None)
            if more is not None:
                children.extend(more())
            stack.extend(reversed(children))
            yield obj
        elif hasattr(obj, "actionkit_children"):  # a part that holds actions (a reactive behaviour)
            if id(obj) not in seen:
                seen.add(id(obj))
                stack.extend(reversed(list(obj.actionkit_children())))
                yield obj
        elif isinstance(obj, (list, tuple, set)):
            stack.extend(reversed(list(obj)))
        elif isinstance(obj, dict):
            stack.extend(reversed(list(obj.values())))


def defined_actions(root: Action) -> list[str]:
    """Names of every action :func:`walk` finds from ``root``, root first, each name once."""
    return list(dict.fromkeys(a.name for a in walk(root)))
