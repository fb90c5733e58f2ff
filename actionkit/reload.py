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
- then the live actions (everything reachable from the roots, parents before children)
  move to the new code, in three passes:

  1. **class swap**: each instance of a reloaded class (an Action, or a reactive
     :class:`~actionkit.reactive.Behaviour` held by one) gets the new class
     of the same qualified name and keeps its whole ``__dict__`` (counter, lastFrameID,
     outState, slots and their occupants, its own fields). Methods are new from now on;
     values ``__init__`` computed (a :class:`~actionkit.hysteresis.Band`'s thresholds, a
     speed derived from a constant) are *not* recomputed.
  2. **rebuild** (:func:`rebuild`), only for instances whose construction changed - the
     code of ``__init__`` in the class or its bases, their defaults, or a constant or
     helper function they name (a module global or class attribute) - and whose new
     class opts in with ``reload_rebuild = True``. The new ``__init__`` runs again on the
     same object (so every reference to it stays valid), with the arguments from
     ``reload_args()`` if the class defines it, else each parameter's value stored on the
     instance under the parameter's own name (``self.power = power``), else its default.
     Then:

     - kept: the engine's run state (``counter``, ``lastFrameID``, ``finishReason``,
       ``outcome``, ``frame``, ``outState``, the in-run status and owner, and the slots
       with their occupants; a slot the new ``__init__`` adds is added); every child
       Action held in an attribute, when the new ``__init__`` puts an Action of the same
       class there (references to the new one inside lists, dicts and helper objects such
       as a :class:`~actionkit.hysteresis.Ladder` are pointed back at the kept child,
       which is rebuilt in its own turn if it opts in); every attribute the new
       ``__init__`` does not set (state set while running);
     - rebuilt: every other attribute ``__init__`` sets (a Band is a new Band: its
       ``active`` flag starts again; ``name`` too, which stays the same when ``__init__``
       takes a ``name`` parameter, since the stored ``self.name`` is passed);
     - last, ``on_rebuild(self, old_state)`` runs if defined, with the old ``__dict__``
       copy, to carry anything else over.

     If a rebuild raises, that instance gets its whole old ``__dict__`` back and the
     result's ``rebuild_errors`` says why. An instance whose construction changed but
     whose class does not opt in keeps its old ``__init__`` state and is listed in
     ``stale`` (and stays listed on later reloads until it is rebuilt).
  3. **hooks**: ``on_reload(self, old_class)`` runs for every instance that moved, after
     all swaps and rebuilds; one that raises is listed in ``rebuild_errors`` (the reload
     goes on).

:func:`rebuild` can also be called by hand (``exec 1 rebuild(root)`` in a session).
"""

from __future__ import annotations

import importlib
import importlib.util
import inspect
import os
import sys
import time
import traceback
import weakref
from collections.abc import Hashable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from types import BuiltinFunctionType, CodeType, FunctionType, MethodType, ModuleType
from typing import Any, Optional

from .action import Action
from .errors import ActionError
from .reactive import Behaviour
from .tree import walk, walk_all

__all__ = ["CheckError", "ModuleWatcher", "RebuildError", "ReloadResult", "check_source",
           "rebuild"]

REBUILD_FLAG = "reload_rebuild"
"""Class attribute by which an action opts in to having ``__init__`` re-run on reload."""


class RebuildError(ActionError):
    """An action's ``__init__`` cannot be re-run: its arguments are unknown."""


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
    """What one reload attempt did: modules reloaded (in order), errors, instances moved, time.

    ``rebuilt``: classes whose live instances re-ran ``__init__``; ``stale``: classes whose
    live instances kept old ``__init__`` state (construction changed, no opt-in);
    ``rebuild_errors``: rebuilds (those instances kept their old state) or hooks that raised.
    """

    reloaded: list[str] = field(default_factory=list)
    errors: list[CheckError] = field(default_factory=list)
    migrated: int = 0
    seconds: float = 0.0
    when: float = 0.0
    rebuilt: list[str] = field(default_factory=list)
    stale: list[str] = field(default_factory=list)
    rebuild_errors: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.errors

    def __str__(self) -> str:
        if self.errors:
            return "reload refused, old code kept: " + "; ".join(str(e) for e in self.errors)
        text = (f"reloaded {', '.join(self.reloaded) or 'nothing'} in {self.seconds * 1000:.0f} ms, "
                f"{self.migrated} actions moved to the new code")
        if self.rebuilt:
            text += f"; rebuilt __init__ of {', '.join(self.rebuilt)}"
        if self.stale:
            text += (f"; kept old __init__ state: {', '.join(self.stale)} (construction changed; "
                     f"set `{REBUILD_FLAG} = True` in the class to rebuild on reload)")
        if self.rebuild_errors:
            text += "; problems: " + "; ".join(self.rebuild_errors)
        return text


class ModuleWatcher:
    """The modules behind a root module, their files' change times, and reloading them."""

    def __init__(self, root: ModuleType, folders: Iterable[str | os.PathLike[str]]) -> None:
        self.root_name = root.__name__
        self.folders = [os.path.realpath(f) for f in folders]
        self.modules: dict[str, str] = {}  # name -> file
        self.mtimes: dict[str, tuple[int, int]] = {}
        self.deps: dict[str, set[str]] = {}
        # instances left with old __init__ state: id -> (the instance, key of what built it)
        self._stale: dict[int, tuple[weakref.ref[Action], Hashable]] = {}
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
        roots = list(roots)
        built = {id(a): (a, _init_key(type(a))) for a in walk(*roots)
                 if type(a).__module__ in names}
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
        moved = _swap_classes(roots, set(result.reloaded))
        result.migrated = len(moved)
        self._rebuild_changed(moved, built, result)
        _run_reload_hooks(moved, result)
        self.rescan()
        result.seconds = time.perf_counter() - start
        return result


    def _rebuild_changed(self, moved: list[tuple[Action, type]],
                         built: dict[int, tuple[Action, Hashable]], result: ReloadResult) -> None:
        """Pass 2: rebuild (or list as stale) each moved instance whose construction changed."""
        self._stale = {k: v for k, v in self._stale.items() if v[0]() is not None}
        rebuilt: dict[str, None] = {}
        stale: dict[str, None] = {}
        for action, _ in moved:
            record = self._stale.get(id(action))
            if record is not None and record[0]() is action:
                old_key = record[1]
            elif id(action) in built:
                old_key = built[id(action)][1]
            else:
                continue
            if _init_key(type(action)) == old_key:
                self._stale.pop(id(action), None)
                continue
            name = type(action).__qualname__
            if not getattr(type(action), REBUILD_FLAG, False):
                stale[name] = None
                self._stale[id(action)] = (weakref.ref(action), old_key)
                continue
            try:
                rebuild(action)
            except Exception as exc:
                result.rebuild_errors.append(f"{_label(action)}: rebuild failed ({type(exc).__name__}: "
                                             f"{_first_line(exc)}), old state kept")
                self._stale[id(action)] = (weakref.ref(action), old_key)
                continue
            self._stale.pop(id(action), None)
            rebuilt[name] = None
        result.rebuilt, result.stale = list(rebuilt), list(stale)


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


def _swap_classes(roots: Iterable[Action], modules: set[str]) -> list[tuple[Action, type]]:
    """Pass 1: give each instance of a reloaded class its new class; return (instance, old class)."""
    moved: list[tuple[Action, type]] = []
    for obj in list(walk_all(*roots)):  # one walk: the actions and the behaviours they hold
        old = type(obj)
        if old.__module__ not in modules:
            continue
        new: Any = sys.modules.get(old.__module__)
        for part in old.__qualname__.split("."):
            new = getattr(new, part, None)
        if isinstance(new, type) and new is not old and issubclass(new, (Action, Behaviour)):
            try:
                obj.__class__ = new
            except TypeError:
                continue  # incompatible layout (__slots__ changed): keep the old class
            moved.append((obj, old))
    return moved


def _run_reload_hooks(moved: list[tuple[Action, type]], result: ReloadResult) -> None:
    """Pass 3: ``on_reload(old_class)`` for every moved instance; errors are recorded."""
    for obj, old in moved:
        hook = getattr(obj, "on_reload", None)
        if callable(hook):
            try:
                hook(old)
            except Exception as exc:
                result.rebuild_errors.append(f"{_label(obj)}: on_reload raised "
                                             f"{type(exc).__name__}: {_first_line(exc)}")


def rebuild(action: Action) -> None:
    """Re-run ``type(action).__init__`` on ``action``, keeping its run state (module docstring).

    Raises :class:`RebuildError` when an ``__init__`` argument is unknown; whatever
    ``__init__`` raises is re-raised after the old state is put back.
    """
    args, kwargs = _rebuild_args(action)
    state = vars(action)
    old = dict(state)
    engine = action.engine_detach()  # a fresh object to __init__: it cannot touch the live run
    try:
        type(action).__init__(action, *args, **kwargs)
    except BaseException:
        state.clear()
        state.update(old)
        raise
    kept: dict[int, Action] = {}  # id(new child) -> the old child kept in its place
    for key, value in list(state.items()):
        before = old.get(key)
        if (isinstance(value, Action) and isinstance(before, Action) and value is not before
                and type(value).__qualname__ == type(before).__qualname__):
            kept[id(value)] = before
            state[key] = before
    action.engine_reattach(engine, lambda occupant: kept.get(id(occupant), occupant))
    if kept:
        for key, value in state.items():
            if old.get(key) is not value:
                state[key] = _point_back(value, kept, set(), 4)
    hook = getattr(action, "on_rebuild", None)
    if callable(hook):
        hook(old)


def _rebuild_args(action: Action) -> tuple[tuple[Any, ...], dict[str, Any]]:
    """The arguments to re-run ``__init__`` with: ``reload_args()``, else stored same-name values."""
    explicit = getattr(action, "reload_args", None)
    if callable(explicit):
        given_args, given_kwargs = explicit()
        return tuple(given_args), dict(given_kwargs)
    cls = type(action)
    try:
        params = list(inspect.signature(cls.__init__).parameters.values())[1:]
    except (TypeError, ValueError):
        return (), {}
    state = vars(action)
    args: list[Any] = []
    kwargs: dict[str, Any] = {}
    for p in params:
        if p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
            continue
        if p.name in state:
            value = state[p.name]
        elif p.default is not p.empty:
            continue
        else:
            raise RebuildError(
                f"{cls.__qualname__} {action.name!r}: cannot rebuild, __init__ needs {p.name!r} "
                f"and the instance does not store it as self.{p.name}; store it under that name "
                "or define reload_args(self) returning (args, kwargs)")
        if p.kind == p.POSITIONAL_ONLY:
            args.append(value)
        else:
            kwargs[p.name] = value
    return tuple(args), kwargs


def _point_back(value: Any, kept: dict[int, Action], seen: set[int], depth: int) -> Any:
    """``value`` with references to new children replaced by the kept old ones (in place where
    mutable), through lists, tuples, sets, dicts and plain helper objects, ``depth`` levels."""
    if isinstance(value, Action):
        return kept.get(id(value), value)
    if depth <= 0 or id(value) in seen or isinstance(value, (str, bytes, int, float, type, ModuleType)):
        return value
    seen.add(id(value))
    if isinstance(value, list):
        value[:] = [_point_back(v, kept, seen, depth - 1) for v in value]
    elif isinstance(value, tuple) and not hasattr(value, "_fields"):
        return tuple(_point_back(v, kept, seen, depth - 1) for v in value)
    elif isinstance(value, set):
        items = {_point_back(v, kept, seen, depth - 1) for v in value}
        value.clear()
        value.update(items)
    elif isinstance(value, dict):
        for k, v in list(value.items()):
            value[k] = _point_back(v, kept, seen, depth - 1)
    elif hasattr(value, "__dict__") and not isinstance(value, _CODE_TYPES):
        fields = vars(value)
        for k, v in list(fields.items()):
            fields[k] = _point_back(v, kept, seen, depth - 1)
    return value


def _init_key(cls: type) -> Hashable:
    """What construction depends on, for comparing before and after a reload: the code and
    defaults of every ``__init__`` in the MRO (line numbers aside) and the simple constants
    (numbers, strings, tuples of them) and helper functions named in that code."""
    parts: list[Hashable] = []
    for klass in cls.__mro__:
        if klass is Action or klass is object:
            continue
        init = vars(klass).get("__init__")
        func = getattr(init, "__func__", init)
        if not isinstance(func, FunctionType):
            continue
        code = func.__code__
        names: set[str] = set()
        _names(code, names)
        values: list[Hashable] = []
        for name in sorted(names):
            value = _lookup(name, func, cls)
            if _is_constant(value):
                values.append((name, repr(value)))
            elif isinstance(value, FunctionType):
                values.append((name, _code_key(value.__code__), repr(value.__defaults__)))
        parts.append((klass.__qualname__, _code_key(code), repr(func.__defaults__),
                      repr(func.__kwdefaults__), tuple(values)))
    return tuple(parts)


_MISSING = object()
_CODE_TYPES = (FunctionType, MethodType, BuiltinFunctionType)  # not walked by _point_back


def _lookup(name: str, func: FunctionType, cls: type) -> Any:
    """``name`` as a class attribute (``self.NAME``) or as a global of ``func``'s module."""
    for klass in cls.__mro__:
        if name in vars(klass):
            return vars(klass)[name]
    return func.__globals__.get(name, _MISSING)


def _is_constant(value: Any) -> bool:
    if isinstance(value, (bool, int, float, complex, str, bytes)) or value is None:
        return True
    return isinstance(value, (tuple, frozenset)) and all(_is_constant(v) for v in value)


def _names(code: CodeType, out: set[str]) -> None:
    out.update(code.co_names)
    out.update(code.co_freevars)
    for const in code.co_consts:
        if isinstance(const, CodeType):
            _names(const, out)


def _code_key(code: CodeType) -> Hashable:
    """Code identity without positions: bytecode, names and constants (nested code too)."""
    consts = tuple(_code_key(c) if isinstance(c, CodeType) else (type(c).__name__, repr(c))
                   for c in code.co_consts)
    return (code.co_code, code.co_names, code.co_varnames, code.co_freevars, consts)


def _label(action: Action) -> str:
    return f"{type(action).__qualname__} {action.name!r}" if action.name != type(action).__name__ \
        else type(action).__qualname__


def _first_line(exc: BaseException) -> str:
    text = str(exc)
    return text.splitlines()[0] if text else ""
