"""The simulator registry: every simulator ``actionkit run --sim NAME`` and sessions can use.

A simulator is registered as a :class:`Simulator` value under the entry-point group
``actionkit.simulators`` (``ENTRY_POINT_GROUP``), so an installed third-party package
adds one with a line in its ``pyproject.toml``::

    [project.entry-points."actionkit.simulators"]
    mysim = "mypackage.mysim:SIMULATOR"

This project registers ``field2d`` and ``mujoco`` the same way. :func:`register` adds one
for this process only (a notebook, a test). Names are listed without importing the
simulators (``simulator_names``); a simulator's module is imported when it is first asked
for by name (``simulator``), so a field2d run never loads MuJoCo.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from importlib import import_module
from importlib.metadata import entry_points
from typing import Any

from .field import FieldSpec
from .world import World

__all__ = ["ENTRY_POINT_GROUP", "Simulator", "SimulatorError", "register", "simulator", "simulator_names"]

ENTRY_POINT_GROUP = "actionkit.simulators"
_BUILT_IN = {"field2d": "sim.field2d:SIMULATOR", "mujoco": "sim.mujoco:SIMULATOR"}
# (the built-ins' entry points, also used when this project runs from a checkout without
# installed metadata)


class SimulatorError(LookupError):
    """No simulator by that name, or a registered one that does not load."""


@dataclass(frozen=True)
class Simulator:
    """A registered simulator: its ``name``, a one-line ``summary`` and ``make_world``.

    ``make_world(spec, seed=..., radio=...)`` returns a new, empty :class:`~sim.world.World`
    on field ``spec``: robots are added, then the runner attaches a referee. The world must
    pass the conformance suite (``sim.conformance.check_simulator``).
    """

    name: str
    summary: str
    make_world: Callable[..., World]

    def world(self, spec: FieldSpec = FieldSpec(), *, seed: int = 0, radio: Any = None) -> World:
        """A new empty world of this simulator (``make_world`` called, its result checked)."""
        world = self.make_world(spec, seed=seed, radio=radio)
        if not isinstance(world, World):
            raise SimulatorError(f"simulator {self.name!r}: make_world returned {type(world).__name__}, "
                                 "not a sim.world.World; subclass World (docs/extending.md)")
        return world


_registered: dict[str, Simulator] = {}


def register(sim: Simulator) -> None:
    """Make ``sim`` available by name in this process (replacing one of that name)."""
    if not isinstance(sim, Simulator):
        raise TypeError(f"register: {sim!r} is not a sim.registry.Simulator")
    _registered[sim.name] = sim


def _entry_points() -> dict[str, str]:
    found = dict(_BUILT_IN)
    for ep in entry_points(group=ENTRY_POINT_GROUP):
        found[ep.name] = ep.value
    return found


def simulator_names() -> list[str]:
    """Every simulator's name: installed entry points and :func:`register`'s, sorted (field2d first)."""
    names = set(_entry_points()) | set(_registered)
    return sorted(names, key=lambda n: (n != "field2d", n))


def simulator(name: str) -> Simulator:
    """The simulator called ``name``; SimulatorError lists the names there are."""
    if name in _registered:
        return _registered[name]
    target = _entry_points().get(name)
    if target is None:
        raise SimulatorError(f"sim {name!r}: unknown; use one of {', '.join(simulator_names())} "
                             f"(a package adds one under the entry-point group {ENTRY_POINT_GROUP!r})")
    module_name, _, attribute = target.partition(":")
    try:
        value = getattr(import_module(module_name), attribute)
    except (ImportError, AttributeError) as exc:
        raise SimulatorError(f"sim {name!r}: its entry point {target!r} does not load ({exc})") from exc
    if not isinstance(value, Simulator):
        raise SimulatorError(f"sim {name!r}: its entry point {target!r} is {type(value).__name__}, "
                             "not a sim.registry.Simulator")
    return value
