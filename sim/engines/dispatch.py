"""One engine interface: :func:`responses` of a :class:`~sim.engines.request.Batch`.

Every backend is a module with one function of one signature, ``run(batch, reduce) -> ndarray``
(the responses ``(B, N)``, the extremes ``(B, 2)`` of ``batch.extremes`` or the stacked results
of ``reduce`` on chunks of responses):

=============  =======================================================================
``"exact"``    :mod:`sim.engines.exact`: the single-case solver, case by case (the
               reference; ``expm`` for nearly defective systems)
``"recurrence"``  :mod:`sim.engines.recurrence`: the solver's recurrences vectorised over
               the cases of one system (:func:`sim.engines.batch.simulate_batch`)
``"block"``    :mod:`sim.engines.responses`: the recurrences as matrix products over
               blocks of samples, with its own extremes path (no ``(B, N)`` array)
``"superposition"``  :mod:`sim.engines.superposition`: a weighted batch's cases (linear
               combinations of ``K`` basis inputs of one system) as the same combinations
               of the ``K`` basis responses (the recurrences'), one GEMM
=============  =======================================================================

All four compute the same discretisation (first-order hold, knots between samples split
exactly), so they agree to rounding, and how far rounding goes depends on the case: against an
mpmath truth of that discretisation (tests/test_conformance.py), every backend is within 1e-12
of the response's range on the Table 1 cases from rest (1.3e-13 at most), but the modal engines
carry the float64 eigen-decomposition's rounding times the cancellation ratio (modal parts /
range, up to about 2000 from a periodic start), and the solver's real second-order recurrence
(exact and recurrence backends) amplifies rounding by about ``1 / sin(h omega)`` of the slow
modes: up to 3e-10 of the range on random cases of 1000 samples.  tests/test_engines.py holds
each backend to the exact one within twice a rounding bound computed per case (never tighter
than 1e-12 of the range), and within 1e-12 on the Table 1 cases from rest; weighted batches
against the exact solver on each case's input formed explicitly.  Every backend takes every
batch: the others run a weighted batch by forming each case's input
(:func:`sim.engines.request.combine`), the superposition backend runs a batch without weights
by the recurrences (its own basis).

The word ``backend`` names the engine; ``batch.method`` the recurrence algorithm inside the
engines that have one (lapack|lfilter).

With ``backend="auto"`` the dispatcher chooses (:func:`choose`), by the batch alone (the same
call gives the same bits in any process): the block engine for extremes and for cases reduced
chunk by chunk or spread over several systems; the recurrences for the full responses of one
system; superposition for weighted batches.  A caller says what it needs (full responses, a
reduction, extremes), not how.

Example
-------
>>> from elevib.sim.model.params import load_parameters
>>> from elevib.sim.cases.run import Settings, case_inputs, case_system
>>> from elevib.sim.engines.solver import time_grid
>>> p, s = load_parameters(), Settings(duration=2.0)
>>> _, u = case_inputs(p, "stepped", "unilateral", 1e-3, s)
>>> b = Batch.of([case_system(p, s), case_system(p.replace(k2=1.2e5), s)], u,
...              time_grid(2.0, 1000.0), extremes=0)
>>> choose(b)
'block'
>>> ext = responses(b)
>>> ref = responses(b, backend="exact")
>>> bool(abs(ext - ref).max() <= 1e-12 * (ref[:, 0] - ref[:, 1]).max())
True
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from elevib.sim.engines import exact, recurrence, superposition
from elevib.sim.engines import responses as block
from elevib.sim.engines.request import Batch

__all__ = ["BACKENDS", "Batch", "choose", "responses"]

#: Backend name -> its ``run(batch, reduce)``.
BACKENDS: dict[str, Callable] = {
    "exact": exact.run,
    "recurrence": recurrence.run,
    "block": block.run,
    "superposition": superposition.run,
}


def choose(batch: Batch, reduce: Callable | None = None) -> str:
    """The backend ``"auto"`` takes for ``batch`` (and whether a ``reduce`` is given).

    * weights (cases combined from a shared basis): ``"superposition"``, whatever else (the
      others form every case's input, with the knots of all its basis inputs, and run it: at
      least a basis response's work a case, where superposition spends ``K`` basis responses,
      kept across the batches of one basis, and a row of one GEMM a case);
    * extremes: ``"block"`` (its extremes path forms no ``(B, N)`` array);
    * the full responses of one system (no ``cross``): ``"recurrence"``;
    * otherwise (several systems, ``cross``, or a reduction): ``"block"``.
    """
    if batch.weights is not None:
        return "superposition"
    if batch.extremes is not None:
        return "block"
    if reduce is None and not batch.cross and batch.n_distinct_systems == 1:
        return "recurrence"
    return "block"


def responses(
    batch: Batch,
    reduce: Callable[[np.ndarray], np.ndarray] | None = None,
    backend: str = "auto",
) -> np.ndarray:
    """The responses of ``batch``'s cases by one backend.

    Parameters
    ----------
    batch : Batch
        The cases (:meth:`Batch.of`).
    reduce : callable, optional
        Applied to chunks of responses ``(b, N)``, one value (or row) a case; the results are
        stacked.  Not with ``batch.extremes``.
    backend : {"auto", "exact", "recurrence", "block", "superposition"}
        Which engine; ``"auto"``: :func:`choose`.

    Returns
    -------
    ndarray
        ``(B, N)`` responses, ``(B, 2)`` max and min (``batch.extremes``), or the stacked
        results of ``reduce``.
    """
    if backend != "auto" and backend not in BACKENDS:
        raise ValueError(f"backend = {backend!r}: must be 'auto' or one of {', '.join(BACKENDS)}")
    if batch.extremes is not None and reduce is not None:
        raise ValueError("give reduce or extremes, not both")
    name = choose(batch, reduce) if backend == "auto" else backend
    return BACKENDS[name](batch, reduce)
