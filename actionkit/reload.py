"""Hot reload of behaviour modules that keeps the running actions' state (seed 001, chapter 5).

The seed reloaded Python on a running dog and listed what went wrong: imported modules
were not reloaded (a hand-kept Reload.py), ``from module import *`` broke, state was
lost, and typos showed only at run time. Here:

- :class:`ModuleWatcher` watches a root module and every module it imports from the
  allowed folders (the project, the player's folder), transitively;
- a changed file is checked first (:func:`check_source`: syntax and undefined names, via
  pyflakes); if the check fails nothing is reloaded and the error names file and line;
- otherwise the changed modules and every watched module that imports them are reloaded,
  dependencies first, so ``import m``, ``from m import name`` and ``from m import *`` all
  see the new code;
- :func:`migrate` moves live Action instances onto the new classes of the same name: the
  instance keeps its ``__dict__`` (counter, outState, subState, its own fields); a class
  may define ``on_reload(self, old_class)`` to migrate its state further.
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import sys
import time
import traceback
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any, Optional

from .action import Action
from .report import reachable_actions

__all__ = ["CheckError", "ModuleWatcher", "ReloadResult", "check_source", "migrate"]


@dataclass
class CheckError:
    """A problem found before reloading: file, line and message."""

    path: str
    line: int
    message: str

    def __str__(self) -> str:
        return f"{self.path}:{self.line}: {self.message}"


def check_source(path: str) -> list[CheckError]:
    """Syntax errors and undefined names in ``path`` (empty list: fine to reload)."""
    try:
        source = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        return [CheckError(path, 0, f"cannot read: {exc}")]
    try:
        tree = compile(source, path, "exec", flags=0x400, dont_inherit=True)  # PyCF_ONLY_AST
    except SyntaxError as exc:
        return [CheckError(path, exc.lineno or 0, f"syntax error: {exc.msg}")]
    from pyflakes import checker, messages  # type: ignore[import-untyped]

    found = checker.Checker(tree, filename=path)
    fatal = (messages.UndefinedName, messages.UndefinedExport, messages.UndefinedLocal)
    problems = [CheckError(path, m.lineno, m.message % m.message_args)
                for m in found.messages if isinstance(m, fatal)]
    for m in found.messages:
        # Behind `from m import *` pyflakes cannot tell; the imported modules are loaded, so look.
        if isinstance(m, messages.ImportStarUsage):
            name, sources = m.message_args
            if not any(_exports(source, name) for source in str(sources).split(", ")):
                problems.append(CheckError(path, m.lineno, f"undefined name {name!r}"))
    return sorted(problems, key=lambda p: p.line)


def _exports(module_name: str, name: str) -> bool:
    """Does ``from module_name import *`` provide ``name`` (the module is assumed loaded)?"""
    module = sys.modules.get(module_name.strip())
    if module is None:
        return True  # cannot know: do not block the reload
    public = getattr(module, "__all__", None)
    if public is not None:
        return name in public
    return not name.startswith("_") and hasattr(module, name)


@dataclass
class ReloadResult:
    """What one reload attempt did: modules reloaded (in order), errors, instances moved, time."""

    reloaded: list[str] = field(default_factory=list)
    errors: list[CheckError] = field(default_factory=list)
    migrated: int = 0
    seconds: float = 0.0
    when: float = 0.0

    @property
    def ok(self) -> bool:
        return not self.errors

    def __str__(self) -> str:
        if self.errors:
            return "reload refused, old code kept: " + "; ".join(str(e) for e in self.errors)
        return (f"reloaded {', '.join(self.reloaded) or 'nothing'} in {self.seconds * 1000:.0f} ms, "
                f"{self.migrated} actions moved to the new code")


class ModuleWatcher:
    """The modules behind a root module, their files' change times, and reloading them."""

    def __init__(self, root: ModuleType, folders: Iterable[str | os.PathLike[str]]) -> None:
        self.root_name = root.__name__
        self.folders = [os.path.realpath(f) for f in folders]
        self.modules: dict[str, str] = {}  # name -> file
        self.mtimes: dict[str, tuple[int, int]] = {}
        self.deps: dict[str, set[str]] = {}
        self.rescan()

    def _allowed(self, module: Any) -> Optional[str]:
        path = getattr(module, "__file__", None)
        if not isinstance(path, str) or not path.endswith(".py"):
            return None
        real = os.path.realpath(path)
        if "site-packages" in real.split(os.sep) and not any(real.startswith(f) for f in self.folders):
            return None
        return real if any(real.startswith(f + os.sep) for f in self.folders) else None

    def rescan(self) -> None:
        """Find the watched modules again, from the root, through what each one references."""
        modules: dict[str, str] = {}
        deps: dict[str, set[str]] = {}
        todo = [self.root_name]
        while todo:
            name = todo.pop()
            if name in modules:
                continue
            module = sys.modules.get(name)
            path = self._allowed(module) if module is not None else None
            if module is None or path is None:
                continue
            modules[name] = path
            refs: set[str] = set()
            for value in vars(module).values():
                other = value if isinstance(value, ModuleType) else sys.modules.get(
                    getattr(value, "__module__", "") or "")
                if other is not None and other is not module and self._allowed(other):
                    refs.add(other.__name__)
            deps[name] = refs
            todo.extend(refs)
        self.modules, self.deps = modules, deps
        for name, path in modules.items():
            if name not in self.mtimes:
                self.mtimes[name] = _mtime(path)

    def changed(self) -> list[str]:
        """Watched modules whose file changed since the last look (updates the record)."""
        out = []
        for name, path in self.modules.items():
            t = _mtime(path)
            if t != self.mtimes.get(name):
                self.mtimes[name] = t
                out.append(name)
        return out

    def order(self, changed: Iterable[str]) -> list[str]:
        """``changed`` and every module depending on them, dependencies first."""
        wanted = set(changed)
        grew = True
        while grew:
            grew = False
            for name, refs in self.deps.items():
                if name not in wanted and refs & wanted:
                    wanted.add(name)
                    grew = True
        ordered: list[str] = []
        seen: set[str] = set()

        def visit(name: str) -> None:
            if name in seen:
                return
            seen.add(name)
            for dep in sorted(self.deps.get(name, ())):
                if dep in wanted:
                    visit(dep)
            ordered.append(name)

        for name in sorted(wanted):
            visit(name)
        return ordered

    def reload(self, changed: list[str], roots: Iterable[Action]) -> ReloadResult:
        """Check, reload and migrate for ``changed`` modules; roots are the live action trees."""
        start = time.perf_counter()
        result = ReloadResult(when=time.time())
        for name in changed:
            result.errors += check_source(self.modules[name])
        if result.errors:
            result.seconds = time.perf_counter() - start
            return result
        names = self.order(changed)
        importlib.invalidate_caches()
        for name in names:
            path = self.modules[name]
            try:
                _reload(sys.modules[name], path)
            except Exception as exc:  # the check passed but running the module failed
                lines = [f.lineno for f in traceback.extract_tb(exc.__traceback__) if f.filename == path]
                result.errors.append(CheckError(path, (lines[-1] or 0) if lines else 0,
                                                f"{type(exc).__name__} while reloading: {exc}"))
                break
            result.reloaded.append(name)
        result.migrated = migrate(roots, set(result.reloaded))
        self.rescan()
        result.seconds = time.perf_counter() - start
        return result


def _reload(module: ModuleType, path: str) -> None:
    """Run the module's new code in the same module object (as importlib.reload does).

    A module loaded from a file path (a player given as ``players/x.py``) cannot be found
    again by name, so it is re-executed from its file.
    """
    try:
        importlib.reload(module)
        return
    except ModuleNotFoundError as exc:
        if exc.name not in (None, module.__name__) and module.__name__ not in str(exc):
            raise
    spec = importlib.util.spec_from_file_location(module.__name__, path)
    if spec is None or spec.loader is None:
        raise ImportError(f"cannot load {path}")
    spec.loader.exec_module(module)


def _mtime(path: str) -> tuple[int, int]:
    """(modification time in ns, size): a change of either means the file changed."""
    try:
        st = os.stat(path)
    except OSError:
        return (-1, -1)
    return st.st_mtime_ns, st.st_size


def migrate(roots: Iterable[Action], modules: set[str]) -> int:
    """Move instances of classes from ``modules`` onto the reloaded classes; return how many."""
    moved = 0
    for obj in reachable_actions(roots):
        old = type(obj)
        if old.__module__ not in modules:
            continue
        new: Any = sys.modules.get(old.__module__)
        for part in old.__qualname__.split("."):
            new = getattr(new, part, None)
        if isinstance(new, type) and new is not old and issubclass(new, Action):
            try:
                obj.__class__ = new
            except TypeError:
                continue  # incompatible layout (__slots__ changed): keep the old class
            moved += 1
            hook = getattr(obj, "on_reload", None)
            if callable(hook):
                hook(old)
    return moved
