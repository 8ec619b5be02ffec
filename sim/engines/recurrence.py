"""The recurrence backend: :func:`sim.engines.batch.simulate_batch`, the cases grouped by system.

``run(batch, reduce)`` has the signature of every backend (:mod:`sim.engines.dispatch`).  The
cases of one system object run together (its modes, hold weights and FIR matrices made once,
the drives of all its cases from two BLAS products, each mode's recurrence over all of them in
one call); ``batch.method`` picks that call, ``scipy.signal.lfilter`` or a banded LAPACK
solve.  A nearly defective system is run case by case by the single-case solver, which takes its
``"expm"`` method (inside :func:`~sim.engines.batch.simulate_batch`).  It takes systems and
modal plans, restricted ones too (their inputs then hold the plan's channels only), and weighted
batches, each case's input formed (:func:`sim.engines.request.combine`), ``CHUNK`` at a time.

Example
-------
>>> from elevib.sim.model.params import load_parameters
>>> from elevib.sim.cases.run import Settings, case_inputs, case_system
>>> from elevib.sim.engines.request import Batch
>>> from elevib.sim.engines.solver import time_grid
>>> p, s = load_parameters(), Settings(duration=2.0)
>>> _, u = case_inputs(p, "stepped", "unilateral", 1e-3, s)
>>> b = Batch.of(case_system(p, s), [u, u.scaled(2.0)], time_grid(2.0, 1000.0), extremes=0)
>>> top = run(b, None)[:, 0]
>>> bool(abs(top[1] - 2 * top[0]) <= 1e-12 * top[0])
True
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from elevib.sim.engines.batch import CHUNK, simulate_batch
from elevib.sim.engines.request import Batch, by_chunks, empty, finish

__all__ = ["run"]


def run(batch: Batch, reduce: Callable[[np.ndarray], np.ndarray] | None = None) -> np.ndarray:
    """The cases of ``batch``, those of one system object in one :func:`simulate_batch` call
    (results in case order).

    Returns ``(B, N)`` responses, ``(B, 2)`` extremes (``batch.extremes``) or the stacked
    results of ``reduce`` on each chunk of a system's cases.
    """
    if batch.extremes is not None and reduce is not None:
        raise ValueError("give reduce or extremes, not both")
    B = batch.n_cases
    if B == 0:
        return empty(batch, reduce)
    if batch.weights is not None:  # each case's input formed, a chunk at a time
        return by_chunks(batch, run, reduce, CHUNK)
    systems, inputs = batch.pairs()
    groups: dict[int, list[int]] = {}
    for i, s in enumerate(systems):
        groups.setdefault(id(s), []).append(i)
    parts: list[tuple[list[int], np.ndarray]] = []
    for idx in groups.values():
        y = simulate_batch(
            systems[idx[0]],
            [inputs[i] for i in idx],
            batch.t,
            x0=None if batch.x0 is None else batch.x0[idx],
            output=batch.output,
            method=batch.method,
            reduce=lambda y: finish(y, batch, reduce),
        )
        parts.append((idx, y))
    if len(parts) == 1:
        return parts[0][1]
    first = parts[0][1]
    out = np.empty((B, *first.shape[1:]), dtype=first.dtype)
    for idx, y in parts:
        out[idx] = y
    return out
