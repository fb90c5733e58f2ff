"""Powell's method (scipy) as a LearningAlgorithm, through the thread adapter (2.8.2).

The seed adapted its ``fminPowell`` in ``PowellDescent.py``; here the optimiser is
``scipy.optimize.minimize(method="Powell")``, a derivative-free line-search method that
suits noisy, expensive evaluations such as a robot's walk.

>>> from sim.learning.rosenbrock import ROSENBROCK_START, rosenbrock
>>> powell = Powell(max_evaluations=2000)
>>> powell.setParameters(ROSENBROCK_START)
>>> while (step := powell.getNextEvaluation())[0] != FINISHED:
...     powell.setEvaluation(step[0], rosenbrock(step[1]))
>>> [round(v, 2) for v in powell.getBestParameters()]
[1.0, 1.0]
"""

from __future__ import annotations

import os
from collections.abc import Sequence

from .adapter import Objective, OptimiserAdapter
from .algorithm import FINISHED, Policy

__all__ = ["FINISHED", "Powell"]


class Powell(OptimiserAdapter):
    """Powell's method from ``scipy.optimize.minimize``, driven by the evaluation pool.

    ``bounds`` (one ``(low, high)`` pair per parameter, ``None`` for unbounded) keeps every
    policy inside them; ``xtol`` and ``ftol`` are scipy's stopping tolerances;
    ``max_evaluations`` caps the policies evaluated (scipy's ``maxfev`` and the adapter's).
    """

    def __init__(self, *, bounds: Sequence[tuple[float | None, float | None]] | None = None,
                 xtol: float = 1e-4, ftol: float = 1e-4, max_evaluations: int | None = None,
                 startFromScratch: bool = True, logFileName: str | os.PathLike[str] | None = None):
        super().__init__(self._powell, max_evaluations=max_evaluations,
                         startFromScratch=startFromScratch, logFileName=logFileName)
        self.bounds = None if bounds is None else list(bounds)
        self.xtol, self.ftol = xtol, ftol

    def _powell(self, f: Objective, x0: Policy) -> object:
        from scipy.optimize import minimize  # type: ignore[import-untyped]  # imported when a learning starts

        options: dict[str, float | int] = {"xtol": self.xtol, "ftol": self.ftol}
        if self.max_evaluations is not None:
            options["maxfev"] = self.max_evaluations
        return minimize(f, list(x0), method="Powell", bounds=self.bounds, options=options)
