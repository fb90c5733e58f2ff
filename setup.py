"""Build: the simulator's per-frame modules compiled with mypyc, pure Python as a fallback.

Everything else lives in pyproject.toml. The modules in ``COMPILED`` run for every robot
every frame (sensing, bodies, world model, radio, referee); mypyc turns the same typed
source into C extensions: a field2d game runs about 1.6 times as fast
(benchmarks/bench_field2d.py). Builds stay pure Python when:

- the install is editable (``pip install -e .``): a compiled module would shadow edits
  to its source, so a developer's checkout always runs the ``.py`` files;
- ``ACTIONKIT_PURE=1`` is set;
- mypyc refuses the modules (a newer mypy finding a type error) or compiling fails (no C
  compiler): the build warns, the extensions are optional, the ``.py`` files remain.

Player code, the skills, the robot contract (``skills.contract``: its setters must turn bad
input into a ``CommandError`` naming the field, where compiled code would raise a bare
``TypeError``) and ``actionkit`` itself are never compiled, so hot reload and tracebacks
work as for any Python code. ``sim.compiled_modules()`` tells which ran compiled.
"""

from __future__ import annotations

import os
import sys

from setuptools import setup

COMPILED = [
    "sim/camera.py", "sim/noise.py", "sim/radio.py", "sim/world.py", "sim/field2d/body.py",
    "sim/referee.py", "sim/field2d/world.py", "skills/worldmodel.py",
]


def _extensions() -> list[object]:
    if os.environ.get("ACTIONKIT_PURE") == "1" or "editable_wheel" in sys.argv:
        return []
    try:
        from mypyc.build import mypycify
    except ImportError:
        return []
    # Only the compiled modules' own type errors stop the build: the build environment has
    # pymunk and numpy (they shape the compiled code) but not every package the rest imports.
    try:
        extensions = mypycify(["--follow-imports=silent", *COMPILED], opt_level="3")
    except (Exception, SystemExit) as exc:  # mypyc exits on a type error
        print(f"actionkit: not compiling the per-frame modules ({exc!r}); they run as Python",
              file=sys.stderr)
        return []
    for ext in extensions:
        ext.optional = True  # a failed compile leaves the pure-Python module in place
    return list(extensions)


setup(ext_modules=_extensions())
