"""Hypothesis profiles, chosen by HYPOTHESIS_PROFILE (default: ``ci`` when CI is set, else ``dev``).

- ``dev``: fresh randomness every run (what the README's test command uses), 100 examples
  a property, the engine's invariants 10x that (tests/actionkit/test_properties.py).
- ``ci``: derandomized, so a CI run tries the same examples every time and a bug it
  finds once it finds every time; 100 examples a property, the engine's invariants 1000
  (150 and 1500 until the suite neared CI's 10 minutes on 2 cores: the soak is the thorough run).
- ``soak``: fresh randomness, 1000 examples a property (the engine's 10000); run it with
  ``python -m tests.soak --minutes 30`` (every property module of the repository in turn)
  before resolving an issue that touches a property.
"""

import os

from hypothesis import HealthCheck, settings

_COMMON = {
    "deadline": None,
    "suppress_health_check": [HealthCheck.too_slow, HealthCheck.data_too_large],
}
settings.register_profile("dev", max_examples=100, **_COMMON)
settings.register_profile("ci", max_examples=100, derandomize=True, database=None, **_COMMON)
settings.register_profile("soak", max_examples=1000, database=None, **_COMMON)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci" if os.environ.get("CI") else "dev"))


def pytest_collection_modifyitems(config, items):
    """``ACTIONKIT_PROPERTIES_ONLY=1`` (set by ``python -m tests.soak``): run the Hypothesis
    properties alone, deselecting the module's other tests."""
    if not os.environ.get("ACTIONKIT_PROPERTIES_ONLY"):
        return
    from hypothesis import is_hypothesis_test

    keep = [item for item in items if is_hypothesis_test(getattr(item, "obj", None))]
    dropped = [item for item in items if item not in keep]
    if dropped:
        config.hook.pytest_deselected(items=dropped)
        items[:] = keep
