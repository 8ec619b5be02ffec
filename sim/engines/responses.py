"""The block engine's entry point: many systems and/or many inputs -> responses or extremes.

:func:`block_responses` checks its arguments, runs the cases of nearly defective systems by the
single-case solver (:func:`sim.engines.solver.simulate`, which falls back to ``expm`` for them), and
hands the others to the block engine: the full responses chunk by chunk (:mod:`sim.engines.block`),
or only their max and min (:mod:`sim.engines.block_extremes`, with ``extremes=``).  It lives apart
from both so that neither engine module imports the other's caller.

Example
-------
>>> from elevib.sim.model.params import load_parameters
>>> from elevib.sim.cases.run import Settings, case_inputs, case_system
>>> from elevib.sim.engines.solver import time_grid
>>> p, s = load_parameters(), Settings(duration=2.0)
>>> t = time_grid(2.0, 1000.0)
>>> u, sampled = case_inputs(p, "stepped", "unilateral", 1e-3, s)
>>> sys_ = case_system(p, s)
>>> y = block_responses([sys_, case_system(p.replace(k2=1.2e5), s)], [sampled, sampled], t)
>>> y.shape
(2, 2001)
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from elevib.sim.engines.batch import ModalPlan, check_grid
from elevib.sim.engines.block import BLOCK, BLOCK_CHUNK, _block_chunk, fill_modal_forms, modal_plans
from elevib.sim.engines.block_extremes import block_extremes
from elevib.sim.engines.request import Batch, by_chunks, finish
from elevib.sim.engines.solver import MAX_MODAL_CONDITION, SampledInput, simulate
from elevib.sim.model.system import LinearSystem

__all__ = ["block_responses", "run"]


def _with_fallback(sys_list, u_list, B, bad, t, x0, output, reduce, block, chunk) -> np.ndarray:
    """:func:`block_responses` with the cases of nearly defective systems (``bad``: their ids)
    run by the single-case solver, which falls back to its ``"expm"`` method for them."""
    x0 = None if x0 is None else np.asarray(x0, dtype=float)
    sys_of = (lambda i: sys_list[0]) if len(sys_list) == 1 else (lambda i: sys_list[i])
    u_of = (lambda i: u_list[0]) if len(u_list) == 1 else (lambda i: u_list[i])
    slow = [i for i in range(B) if id(sys_of(i)) in bad]
    fast = [i for i in range(B) if id(sys_of(i)) not in bad]
    parts = {}
    if fast:
        parts["fast"] = block_responses(
            [sys_of(i) for i in fast],
            u_list[0] if len(u_list) == 1 else [u_of(i) for i in fast],
            t,
            None if x0 is None else x0[fast],
            output,
            reduce,
            block,
            chunk,
        )
    y = np.stack(
        [
            simulate(
                sys_of(i),
                u_of(i),
                t,
                x0=None if x0 is None else x0[i],
                outputs=output,
                final_state=False,
            ).y[0]
            for i in slow
        ]
    )
    parts["slow"] = y if reduce is None else np.asarray(reduce(y))
    first = parts["slow"]
    out = np.empty((B, *first.shape[1:]), dtype=first.dtype)
    out[slow] = parts["slow"]
    if fast:
        out[fast] = parts["fast"]
    return out


def _checked(plans, u_list, t, h: float, x0, B: int):
    """Refuse plans made for another step, inputs of another shape and initial states of
    another shape than ``(B, n_states)``; ``x0`` as floats (or None)."""
    for p in plans:
        if abs(p.h - h) > 1e-12 * h:
            raise ValueError(f"a plan was made for a step of {p.h} s; t has {h} s")
    for s in u_list:
        if s.shape != (plans[0].Gm.shape[1], t.size):
            raise ValueError(
                f"an input has shape {s.shape}; expected ({plans[0].Gm.shape[1]}, {t.size})"
            )
    if x0 is None:
        return None
    x0 = np.asarray(x0, dtype=float)
    if x0.shape != (B, plans[0].W.shape[1]):
        raise ValueError(f"x0 must have shape ({B}, {plans[0].W.shape[1]}), got {x0.shape}")
    return x0


def block_responses(
    systems: LinearSystem | ModalPlan | Sequence[LinearSystem | ModalPlan],
    inputs: SampledInput | Sequence[SampledInput],
    t: np.ndarray,
    x0: np.ndarray | None = None,
    output: str = "a_h",
    reduce: Callable[[np.ndarray], np.ndarray] | None = None,
    block: int = BLOCK,
    chunk: int = BLOCK_CHUNK,
    extremes: int | None = None,
    cross: bool = False,
) -> np.ndarray:
    """Exact responses of many cases (systems and/or inputs), the recurrences as GEMMs.

    The discretisation of :func:`simulate_batch` (and of :func:`sim.engines.solver.simulate`),
    evaluated block by block (see the comment above :data:`BLOCK`): the same numbers up to rounding.

    Parameters
    ----------
    systems : LinearSystem, ModalPlan or a sequence of them
        One (shared by every case) or one per case.
    inputs : SampledInput or a sequence of them
        One (shared) or one per case, resolved on ``t``.
    t : ndarray, shape (N,)
        Uniform sample times.
    x0 : ndarray, shape (B, n_states), optional
        Initial states (zero by default).
    output : str
        Output name.
    reduce : callable, optional
        Applied to each chunk of responses ``(b, N)``; the results are stacked.
    block, chunk : int
        Samples per block and cases per chunk (with ``cross``: systems per chunk).
    extremes : int, optional
        Return only the max and min of each response over samples ``extremes .. N - 1``,
        ``(B, 2)``, taken block by block where the responses are formed (no ``(B, N)`` array
        is made; the numbers are those of the full responses).  Not with ``reduce``.
    cross : bool
        Every system with every input (sequences of each): ``B = len(inputs) * len(systems)``
        cases, input-major (case ``k * len(systems) + j`` is system ``j`` with input ``k``;
        ``x0`` in that order).  With ``extremes``, each system's weights and each input's
        blocks are made once for all the cases that pair them.

    Returns
    -------
    ndarray
        ``(B, N)`` responses, the stacked results of ``reduce``, or ``(B, 2)`` extremes.

    Examples
    --------
    >>> from elevib.sim.model.params import load_parameters
    >>> from elevib.sim.cases.run import Settings, case_inputs, case_system
    >>> from elevib.sim.engines.solver import simulate, time_grid
    >>> p, s = load_parameters(), Settings(duration=2.0)
    >>> t = time_grid(2.0, 1000.0)
    >>> systems = [case_system(p.replace(k2=k), s) for k in (6e4, 1e5, 1.5e5)]
    >>> _, u = case_inputs(p, "stepped", "unilateral", 1e-3, s)
    >>> y = block_responses(systems, u, t)  # one rail, three cars
    >>> ref = simulate(systems[1], u, t, outputs="a_h").y[0]
    >>> bool(abs(y[1] - ref).max() <= 1e-9 * abs(ref).max())
    True
    """
    t = np.asarray(t, dtype=float)
    h = check_grid(t)
    one_s = isinstance(systems, LinearSystem | ModalPlan)
    one_u = isinstance(inputs, SampledInput)
    sys_list = [systems] if one_s else list(systems)
    u_list = [inputs] if one_u else list(inputs)
    B = max(len(sys_list), len(u_list))
    if cross:
        if one_s or one_u:
            raise ValueError("cross: give a sequence of systems and a sequence of inputs")
        B = len(sys_list) * len(u_list)
    elif not one_s and not one_u and len(sys_list) != len(u_list):
        raise ValueError(f"{len(sys_list)} systems but {len(u_list)} inputs")
    if block < 2:
        raise ValueError(f"block = {block}: must be >= 2")
    if extremes is not None:
        if reduce is not None:
            raise ValueError("give reduce or extremes, not both")
        if not 0 <= extremes < t.size:
            raise ValueError(f"extremes = {extremes}: must be in [0, {t.size - 1}]")
        start = int(extremes)

        def reduce(y: np.ndarray) -> np.ndarray:  # the fallback's: the same numbers, row by row
            return np.stack((y[:, start:].max(axis=1), y[:, start:].min(axis=1)), axis=1)

    raw = [s for s in sys_list if isinstance(s, LinearSystem)]
    bad = set()
    if raw:
        fill_modal_forms(raw)
        bad = {id(s) for s in raw if not s.modal.condition <= MAX_MODAL_CONDITION}
    if cross and (extremes is None or bad or len(u_list) > chunk):  # the pairs spelled out
        n_s = len(sys_list)
        sys_list, u_list = sys_list * len(u_list), [u for u in u_list for _ in range(n_s)]
        raw, cross = [s for s in sys_list if isinstance(s, LinearSystem)], False
    if bad:
        return _with_fallback(sys_list, u_list, B, bad, t, x0, output, reduce, block, chunk)
    made = iter(modal_plans(raw, h, output)) if raw else iter(())
    plans = [s if isinstance(s, ModalPlan) else next(made) for s in sys_list]
    x0 = _checked(plans, u_list, t, h, x0, B)
    if extremes is not None:  # the reduction: its own path (:mod:`sim.engines.block_extremes`)
        return block_extremes(plans, u_list, one_s, one_u, cross, t, x0, block, chunk, start)
    out = []
    for i in range(0, B, chunk):
        j = min(i + chunk, B)
        ps = plans * (j - i) if one_s else plans[i:j]
        us = u_list if one_u else u_list[i:j]
        y = _block_chunk(ps, us, t, None if x0 is None else x0[i:j], block)
        out.append(y if reduce is None else np.asarray(reduce(y)))
    if not out:
        return np.zeros((0, t.size)) if reduce is None else np.zeros(0)
    return np.concatenate(out, axis=0)


def run(batch: Batch, reduce: Callable[[np.ndarray], np.ndarray] | None = None) -> np.ndarray:
    """The block backend (:mod:`sim.engines.dispatch`'s signature): :func:`block_responses` of
    ``batch`` (its extremes path for ``batch.extremes``).  ``batch.method`` is not used: the
    block engine has one algorithm.  A weighted batch runs :data:`BLOCK_CHUNK` cases at a time,
    each case's input formed (:func:`sim.engines.request.combine`); with ``batch.linear_map``
    the responses are formed and mapped, then reduced (no extremes path)."""
    if batch.weights is not None:
        return by_chunks(batch, run, reduce, BLOCK_CHUNK)
    one = batch.n_systems == 1 and not batch.cross
    one_u = batch.n_inputs == 1 and not batch.cross
    mapped = None if batch.linear_map is None else (lambda y: finish(y, batch, reduce))
    return block_responses(
        batch.systems[0] if one else list(batch.systems),
        batch.inputs[0] if one_u else list(batch.inputs),
        batch.t,
        x0=batch.x0,
        output=batch.output,
        reduce=reduce if mapped is None else mapped,
        extremes=batch.extremes if mapped is None else None,
        cross=batch.cross,
    )
