"""The superposition backend: the responses of a weighted batch as combinations of its basis's.

``run(batch, reduce)`` has the signature of every backend (:mod:`sim.engines.dispatch`).  A
weighted batch (:class:`~sim.engines.request.Batch` with ``weights`` ``(B, K)``: one system, the
``K`` basis inputs and their start states) has the cases ``weights[i] @ (inputs, x0)``.  The
model is linear and its response is linear in the input and the start state together, so case
``i``'s response *is* ``weights[i] @ Y``, ``Y`` the ``K`` basis responses, exactly up to
rounding: one matrix product (``2 N K`` flops a case) instead of a recurrence a case.  This is
how the tolerance study (random rails: unit steps and kinks at the joints), the amplitude
sweep (a unit rail scaled) and the Fig. 9 target (the same) are computed.

* The basis responses come from the recurrence backend (:mod:`sim.engines.recurrence`, the
  batched solver), :data:`~sim.engines.batch.CHUNK` basis inputs at a time (the chunk it works
  in: the same numbers as one call with all of them), so that a basis given as a sequence that
  makes its inputs when read (:meth:`Batch.of` keeps one as given) never holds more than a chunk
  of sampled inputs.  They are kept in the batch's ``kept`` and shared by every batch made from
  it by :meth:`~sim.engines.request.Batch.weighted` (a study's batches: one basis a process).
* With ``linear_map`` (a frequency weighting, linear and time-invariant), the basis responses
  are mapped once, :data:`MAP_ROWS` rows at a time, and combined: ``weights @ map(Y)``, the
  map of each case's response to round-off.
* The combinations are made and finished (``reduce``, ``extremes``) :func:`reduce_chunk` cases
  at a time (at most :data:`REDUCE_BYTES` of responses held).

A batch without weights is its own basis (weights ``I``): the recurrence backend's responses.

Example
-------
>>> from elevib.sim.model.params import load_parameters
>>> from elevib.sim.cases.run import Settings, case_inputs, case_system
>>> from elevib.sim.engines.request import Batch
>>> from elevib.sim.engines.solver import time_grid
>>> p, s = load_parameters(), Settings(duration=2.0)
>>> _, u = case_inputs(p, "stepped", "unilateral", 1e-3, s)
>>> b = Batch.of(case_system(p, s), u, time_grid(2.0, 1000.0), weights=[[1.0], [2.5]])
>>> top = run(b, lambda y: y.max(axis=1))
>>> bool(abs(top[1] - 2.5 * top[0]) <= 1e-12 * top[0])
True
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from elevib.sim.engines import recurrence
from elevib.sim.engines.batch import CHUNK, Basis
from elevib.sim.engines.request import Batch, empty, finish

__all__ = ["MAP_ROWS", "REDUCE_BYTES", "REDUCE_CHUNK", "basis_responses", "reduce_chunk", "run"]

#: Most combinations whose responses are held at once; fewer for long records, so that a
#: chunk holds at most :data:`REDUCE_BYTES`.
REDUCE_CHUNK = 256
REDUCE_BYTES = 64 << 20
#: Basis responses mapped at a time by a batch's ``linear_map`` (each row as alone).
MAP_ROWS = 16


def reduce_chunk(samples: int) -> int:
    """Combinations whose responses (``samples`` each) are made and finished together."""
    return int(max(1, min(REDUCE_CHUNK, REDUCE_BYTES // (8 * samples))))


def basis_responses(batch: Batch) -> np.ndarray:
    """The ``K`` basis responses ``(K, N)`` of a weighted batch (``batch.linear_map`` applied),
    computed once and kept with the batch (``batch.kept``, shared by :meth:`Batch.weighted`; of
    the maps, the last one's)."""
    kept = batch.kept
    if "y" not in kept:
        system, K, N = batch.systems[0], batch.n_inputs, batch.t.size
        y = np.empty((K, N))
        for i in range(0, K, CHUNK):
            j = min(i + CHUNK, K)
            part = Batch.of(
                system,
                [batch.inputs[k] for k in range(i, j)],
                batch.t,
                x0=None if batch.x0 is None else batch.x0[i:j],
                output=batch.output,
                method=batch.method,
            )
            y[i:j] = recurrence.run(part, None)
        kept["y"] = y
    f = batch.linear_map
    if f is None:
        return kept["y"]
    if kept.get("map", (None,))[0] is not f:  # the last map only (a caller keeps its map)
        y = kept["y"]
        z = np.empty_like(y)
        for i in range(0, y.shape[0], MAP_ROWS):
            z[i : i + MAP_ROWS] = f(y[i : i + MAP_ROWS])
        kept["map"] = (f, z)
    return kept["map"][1]


def run(batch: Batch, reduce: Callable[[np.ndarray], np.ndarray] | None = None) -> np.ndarray:
    """The cases of ``batch``: ``weights @ Y`` by :func:`reduce_chunk` cases, each chunk finished
    (``reduce``, ``batch.extremes``); a batch without weights by the recurrence backend.

    Returns ``(B, N)`` responses, ``(B, 2)`` extremes or the stacked results of ``reduce``.
    """
    if batch.extremes is not None and reduce is not None:
        raise ValueError("give reduce or extremes, not both")
    if batch.weights is None:
        return recurrence.run(batch, reduce)
    if batch.n_cases == 0:
        return empty(batch, reduce)
    basis = Basis(basis_responses(batch))
    rows = reduce_chunk(batch.t.size)
    return basis.reduce(batch.weights, lambda y: finish(y, batch, reduce, mapped=True), rows)
