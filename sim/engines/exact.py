"""The exact backend: :func:`sim.engines.solver.simulate` case by case (the reference).

``run(batch, reduce)`` has the signature of every backend (:mod:`sim.engines.dispatch`): the
responses of ``batch``'s cases ``(B, N)``, their extremes ``(B, 2)`` or the stacked results of
``reduce``.  Each case is one call of the single-case solver with ``batch.method``, its modal
recurrence (lapack or lfilter), which takes its ``"expm"`` method for a nearly defective
system.  It is the slowest backend and the one the others are held to
(tests/test_engines.py).  It takes systems, and the modal plans of full systems (their
``system``); a plan restricted to some input channels (:func:`sim.engines.block.restrict_plan`)
belongs to the modal engines and is refused.

Example
-------
>>> from elevib.sim.model.params import load_parameters
>>> from elevib.sim.cases.run import Settings, case_inputs, case_system
>>> from elevib.sim.engines.request import Batch
>>> from elevib.sim.engines.solver import time_grid
>>> p, s = load_parameters(), Settings(duration=2.0)
>>> _, u = case_inputs(p, "stepped", "unilateral", 1e-3, s)
>>> run(Batch.of(case_system(p, s), u, time_grid(2.0, 1000.0)), None).shape
(1, 2001)
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from elevib.sim.engines.batch import CHUNK, ModalPlan
from elevib.sim.engines.request import Batch, empty, finish
from elevib.sim.engines.solver import simulate

__all__ = ["run"]


def _system(s):
    """The LinearSystem of a batch's system (a plan's own), refusing restricted plans."""
    if not isinstance(s, ModalPlan):
        return s
    if s.Gm.shape[1] != s.system.B.shape[1]:
        raise ValueError(
            "exact: a modal plan restricted to some input channels has no system of its own; "
            "give the LinearSystem and the full inputs"
        )
    return s.system


def run(batch: Batch, reduce: Callable[[np.ndarray], np.ndarray] | None = None) -> np.ndarray:
    """The cases of ``batch`` by the single-case solver, ``CHUNK`` cases at a time.

    Returns ``(B, N)`` responses, ``(B, 2)`` extremes (``batch.extremes``) or the stacked
    results of ``reduce`` on each chunk.
    """
    if batch.extremes is not None and reduce is not None:
        raise ValueError("give reduce or extremes, not both")
    out = []
    B = batch.n_cases
    for i in range(0, B, CHUNK):
        rows = []
        for c in range(i, min(i + CHUNK, B)):
            s, u, x0 = batch.case(c)
            r = simulate(
                _system(s),
                u,
                batch.t,
                x0=x0,
                outputs=batch.output,
                final_state=False,
                method=batch.method,
            )
            rows.append(r.y[0])
        out.append(finish(np.stack(rows), batch, reduce))
    return np.concatenate(out, axis=0) if out else empty(batch, reduce)
