"""Many cases in one call: the exact solver of :mod:`sim.engines.solver`, vectorised across cases.

The discretisation is the one of :func:`sim.engines.solver.simulate` (its modal methods, one
output): first-order hold in modal coordinates with the ``phi``-function weights of
:func:`sim.engines.solver._foh_weights`, knots strictly between samples split their interval exactly
(:func:`sim.engines.solver._interior_corrections`), and per visible mode the real second-order
recurrence

``rho_j - 2 Re(a) rho_j-1 + |a|^2 rho_j-2 = r_j``,
``r_j = P0 u-_j + P1 u+_j-1 - P2 u-_j-1 - P3 u+_j-2``

(solver.py, "Few outputs").  What changes is only *how much* is done per call:

* :func:`simulate_batch` -- one system (parameter set), ``B`` inputs.  Everything that depends on
  the system alone (modes, hold weights, the FIR matrices ``P0..P3``) is computed once; the
  drives of all cases come from two BLAS products, and each mode's recurrence runs over all
  cases in one ``scipy.signal.lfilter`` call (``axis=-1``), or one banded LAPACK solve.
* many systems and/or many inputs through the engine interface
  (:func:`sim.engines.dispatch.responses`; its ``recurrence`` backend groups the cases by system
  and runs each group through :func:`simulate_batch`).
* :func:`sim.engines.responses.block_responses` -- many systems and/or many inputs (design maps, the
  sweeps of Figs. 11-14): the same recurrences evaluated block by block, so that nearly all the
  work is one matrix product per chunk of cases (its own module).
* :class:`Basis` -- one system and inputs that are linear combinations of ``K`` shared basis
  inputs (random rails with joints at fixed positions, amplitude sweeps).  The model is linear
  and the initial states used here (``"rest"``, ``"static"``) are linear in the input, so the
  response of a combination *is* the same combination of the basis responses, exactly (up to
  rounding): ``Y = coeffs @ Y_basis``, one matrix product (``2 N K`` flops a case) instead of
  ``B`` recurrences.  The basis responses themselves come from :func:`simulate_batch`.  Callers
  ask the engine interface for it (a weighted batch, ``Batch.of(..., weights=...)``), whose
  superposition backend (:mod:`sim.engines.superposition`) combines with :class:`Basis`.

Example
-------
>>> from elevib.sim.model.params import load_parameters
>>> from elevib.sim.cases.run import Settings, case_inputs, case_system
>>> from elevib.sim.engines.solver import time_grid
>>> p, s = load_parameters(), Settings(duration=2.0)
>>> sys_ = case_system(p, s)
>>> u, sampled = case_inputs(p, "stepped", "unilateral", 1e-3, s)
>>> y = simulate_batch(sys_, [sampled, sampled.scaled(2.0)], time_grid(2.0, 1000.0))
>>> bool(abs(y[1] - 2 * y[0]).max() <= 1e-12 * abs(y[0]).max())
True
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from elevib.sim.engines.solver import (
    RECURRENCES,
    SampledInput,
    _foh_weights,
    _interior_corrections,
    _recurrence,
)
from elevib.sim.model.system import LinearSystem

__all__ = [
    "Basis",
    "ModalPlan",
    "modal_plan",
    "simulate_batch",
    "CHUNK",
    "check_grid",
]

#: Cases processed together inside :func:`simulate_batch` (bounds the temporaries to about
#: ``CHUNK * n_modes * N * 8`` bytes, 2.6 MB for 20 s at 1 kHz: cache sized).
CHUNK = 4


@dataclass(frozen=True)
class ModalPlan:
    """What one system and one output contribute to every case (independent of the input).

    Attributes
    ----------
    system : LinearSystem
    row : int
        Output row of ``system``.
    h : float
        Sample step [s].
    lam, a, alpha, beta : ndarray, complex, shape (n_rep,)
        Visible modes, step factors ``exp(lam h)`` and hold weights (:func:`solver._foh_weights`).
    Gm : ndarray, complex, shape (n_rep, n_in)
        Modal input matrix ``W B``.
    Cm : ndarray, complex, shape (n_rep,)
        Modal output row ``C V weight``.
    W : ndarray, complex, shape (n_rep, n_states)
        Left eigenvectors (modal coordinates of an initial state).
    p_minus, p_plus : ndarray, shape (2 n_rep, n_in)
        ``[P0; P2]`` and ``[P1; P3]`` of the real second-order recurrences.
    c1, c2 : ndarray, shape (n_rep,)
        Recurrence coefficients ``-2 Re(a)`` and ``|a|^2``.
    d, e : ndarray, shape (n_in,)
        Feed-through rows ``D`` and ``E`` of the output.
    """

    system: LinearSystem
    row: int
    h: float
    lam: np.ndarray
    a: np.ndarray
    alpha: np.ndarray
    beta: np.ndarray
    Gm: np.ndarray
    Cm: np.ndarray
    W: np.ndarray
    p_minus: np.ndarray
    p_plus: np.ndarray
    c1: np.ndarray
    c2: np.ndarray
    d: np.ndarray
    e: np.ndarray

    @property
    def n_modes(self) -> int:
        """Number of visible modes integrated."""
        return self.lam.size


def modal_plan(system: LinearSystem, h: float, output: str = "a_h") -> ModalPlan:
    """The input-independent part of :func:`sim.engines.solver._simulate_modal` for one output.

    Modes the output cannot see (``|C V|`` at rounding level) are dropped exactly as the solver
    drops them.  Raises ``ValueError`` when ``A`` is too close to defective for the modal method
    (the solver would fall back to ``"expm"``; the batch engine has no such fallback).
    """
    from elevib.sim.engines.solver import MAX_MODAL_CONDITION

    mf = system.modal
    if not mf.condition <= MAX_MODAL_CONDITION:
        raise ValueError(
            f"the system's eigenvectors have condition {mf.condition:.3g} > "
            f"{MAX_MODAL_CONDITION:.0e}: use sim.engines.solver.simulate(method='expm') for it"
        )
    row = int(system.output_index(output)[0])
    Cm = (system.C[row] @ mf.V) * mf.weight
    mag = np.abs(Cm)
    keep = np.flatnonzero(mag > 1e-12 * np.max(mag))
    Cm = Cm[keep]
    lam = mf.lam[keep]
    a, alpha, beta = _foh_weights(lam, h)
    Gm = mf.W[keep] @ system.B
    c = Cm[:, None]
    ac = np.conj(a)[:, None] * c
    P0 = (c * beta[:, None] * Gm).real  # multiplies u-_j
    P1 = (c * alpha[:, None] * Gm).real  # multiplies u+_j-1
    P2 = (ac * beta[:, None] * Gm).real  # multiplies u-_j-1
    P3 = (ac * alpha[:, None] * Gm).real  # multiplies u+_j-2
    return ModalPlan(
        system=system,
        row=row,
        h=float(h),
        lam=lam,
        a=a,
        alpha=alpha,
        beta=beta,
        Gm=Gm,
        Cm=Cm,
        W=mf.W[keep],
        p_minus=np.ascontiguousarray(np.vstack((P0, P2))),
        p_plus=np.ascontiguousarray(np.vstack((P1, P3))),
        c1=-2.0 * a.real,
        c2=np.abs(a) ** 2,
        d=np.array(system.D[row], dtype=float),
        e=np.array(system.E[row], dtype=float),
    )


def check_grid(t: np.ndarray) -> float:
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 3:
        raise ValueError("t must be a 1-D grid of at least three samples")
    steps = np.diff(t)
    if np.ptp(steps) > 1e-9 * steps[0] or steps[0] <= 0:
        raise ValueError("t must be uniformly spaced and increasing (use solver.time_grid)")
    return float(steps[0])


def _chunk(
    plan: ModalPlan,
    t: np.ndarray,
    inputs: Sequence[SampledInput],
    x0: np.ndarray | None,
    method: str,
) -> np.ndarray:
    """Responses of ``len(inputs)`` cases of one system, shape ``(b, N)``."""
    b, N, n = len(inputs), t.size, plan.n_modes
    n_in = plan.Gm.shape[1]
    # Channel-major stacks (n_in, b, N), so that each tap is one BLAS product over all cases.
    minus = np.stack([s.minus for s in inputs], axis=1).reshape(n_in, b * N)
    plus = np.stack([s.plus for s in inputs], axis=1).reshape(n_in, b * N)
    qm = (plan.p_minus @ minus).reshape(2, n, b, N)
    qp = (plan.p_plus @ plus).reshape(2, n, b, N)
    r = np.empty((n, b, N))
    r[..., 0] = 0.0
    np.add(qm[0][..., 1:], qp[0][..., :-1], out=r[..., 1:])
    r[..., 2:] -= qm[1][..., 1:-1]
    r[..., 2:] -= qp[1][..., :-2]
    del qm, qp
    ca = np.conj(plan.a)
    if x0 is not None:
        g0 = plan.Cm[:, None] * (plan.W @ x0.T)  # (n, b)
        r[..., 0] += g0.real
        r[..., 1] -= (ca[:, None] * g0).real
    for i, s in enumerate(inputs):
        if s.sub_k.size == 0:
            continue
        corr_k, corr = _interior_corrections(t, s, plan.lam, plan.Gm, plan.alpha, plan.beta)
        dg = plan.Cm[:, None] * corr
        r[:, i, corr_k + 1] += dg.real
        inside = corr_k + 2 < N
        r[:, i, corr_k[inside] + 2] -= (ca[:, None] * dg[:, inside]).real
    if method == "lfilter":
        from scipy.signal import lfilter

        y = np.zeros((b, N))
        for m in range(n):
            y += lfilter([1.0], [1.0, plan.c1[m], plan.c2[m]], r[m], axis=-1)
    else:
        c1 = np.repeat(plan.c1, b)
        c2 = np.repeat(plan.c2, b)
        y = _recurrence([c1, c2], r.reshape(n * b, N), "lapack").reshape(n, b, N).sum(axis=0)
    slope = np.stack([s.slope for s in inputs], axis=1).reshape(n_in, b * N)
    y += (plan.d @ plus + plan.e @ slope).reshape(b, N)
    return y


def simulate_batch(
    system: LinearSystem | ModalPlan,
    inputs: Sequence[SampledInput],
    t: np.ndarray,
    x0: np.ndarray | None = None,
    output: str = "a_h",
    method: str = "lfilter",
    reduce: Callable[[np.ndarray], np.ndarray] | None = None,
    chunk: int = CHUNK,
) -> np.ndarray:
    """Exact responses of one system to many inputs, one output.

    Parameters
    ----------
    system : LinearSystem or ModalPlan
        The model (or its plan from :func:`modal_plan`, to reuse it across calls).
    inputs : sequence of SampledInput
        ``B`` inputs resolved on ``t`` (:func:`sim.engines.solver.sample_input`).
    t : ndarray, shape (N,)
        Uniform sample times.
    x0 : ndarray, shape (B, n_states), optional
        Initial states (zero by default).
    output : str
        Output name (``"a_h"`` by default).
    method : {"lfilter", "lapack"}
        The recurrences' algorithm, as in :data:`sim.engines.solver.RECURRENCES`.
    reduce : callable, optional
        Applied to each chunk of responses ``(b, N)``, returning one value (or row) per case;
        the full responses are then never held all at once.
    chunk : int
        Cases per chunk.

    Returns
    -------
    ndarray
        ``(B, N)`` responses, or the stacked results of ``reduce``.

    A system too close to defective for the modal method (eigenvector condition above
    :data:`sim.engines.solver.MAX_MODAL_CONDITION`, e.g. k2 = 100 N/mm with c2 = 2000 N s/m) is run
    case by case by :func:`sim.engines.solver.simulate`, which then takes its ``"expm"`` method.
    """
    t = np.asarray(t, dtype=float)
    h = check_grid(t)
    if method not in RECURRENCES:
        raise ValueError(f"method must be one of {', '.join(RECURRENCES)}, got {method!r}")
    if not isinstance(system, ModalPlan) and _nearly_defective(system):
        return _one_by_one(system, inputs, t, x0, output, reduce, chunk)
    plan = system if isinstance(system, ModalPlan) else modal_plan(system, h, output)
    if abs(plan.h - h) > 1e-12 * h:
        raise ValueError(f"the plan was made for a step of {plan.h} s; t has {h} s")
    B = len(inputs)
    n_states = plan.W.shape[1]
    for s in inputs:
        if s.plus.shape != (plan.Gm.shape[1], t.size):
            raise ValueError(
                f"an input has shape {s.plus.shape}; expected ({plan.Gm.shape[1]}, {t.size})"
            )
    if x0 is not None:
        x0 = np.asarray(x0, dtype=float)
        if x0.shape != (B, n_states):
            raise ValueError(f"x0 must have shape ({B}, {n_states}), got {x0.shape}")
    out = []
    for i in range(0, B, chunk):
        y = _chunk(
            plan, t, inputs[i : i + chunk], None if x0 is None else x0[i : i + chunk], method
        )
        out.append(y if reduce is None else np.asarray(reduce(y)))
    if not out:
        return np.zeros((0, t.size)) if reduce is None else np.zeros(0)
    return np.concatenate(out, axis=0)


def _nearly_defective(system: LinearSystem) -> bool:
    from elevib.sim.engines.solver import MAX_MODAL_CONDITION

    return not system.modal.condition <= MAX_MODAL_CONDITION


def _one_by_one(system, inputs, t, x0, output, reduce, chunk) -> np.ndarray:
    """:func:`simulate_batch`'s result from the single-case solver (its ``"expm"`` fallback)."""
    from elevib.sim.engines.solver import simulate

    out = []
    for i in range(0, len(inputs), chunk):
        y = np.stack(
            [
                simulate(
                    system,
                    u,
                    t,
                    x0=None if x0 is None else np.asarray(x0)[j],
                    outputs=output,
                    final_state=False,
                ).y[0]
                for j, u in enumerate(inputs[i : i + chunk], start=i)
            ]
        )
        out.append(y if reduce is None else np.asarray(reduce(y)))
    if not out:
        return np.zeros((0, t.size)) if reduce is None else np.zeros(0)
    return np.concatenate(out, axis=0)


@dataclass(frozen=True)
class Basis:
    """The responses of one system to ``K`` basis inputs; linear combinations cost one GEMM.

    Attributes
    ----------
    y : ndarray, shape (K, N)
        Response (one output) to each basis input, each with its own initial state.

    Notes
    -----
    The superposition ``coeffs @ y`` is exact for the linear model when each basis response was
    computed with an initial state that is linear in its input (``"rest"``: ``P = P' = 0``;
    ``"static"``: ``A X + B u0 = 0``), because then the combination's initial state is the same
    combination.  Cost: ``2 N K`` flops a case for the product, ``2 N`` comparisons for a
    peak-to-peak.
    """

    y: np.ndarray

    @classmethod
    def build(
        cls,
        system: LinearSystem,
        inputs: Sequence[SampledInput],
        t: np.ndarray,
        x0: np.ndarray | None = None,
        output: str = "a_h",
        method: str = "lfilter",
    ) -> Basis:
        """Basis responses by :func:`simulate_batch` (exact)."""
        return cls(simulate_batch(system, inputs, t, x0, output, method))

    @property
    def size(self) -> int:
        """Number of basis inputs ``K``."""
        return self.y.shape[0]

    def responses(self, coeffs: np.ndarray) -> np.ndarray:
        """``coeffs @ y``: the responses ``(B, N)`` to ``B`` combinations ``(B, K)``."""
        c = np.asarray(coeffs, dtype=float)
        if c.ndim != 2 or c.shape[1] != self.size:
            raise ValueError(f"coeffs must have shape (B, {self.size}), got {c.shape}")
        return c @ self.y

    def reduce(
        self, coeffs: np.ndarray, reduce: Callable[[np.ndarray], np.ndarray], chunk: int = 256
    ) -> np.ndarray:
        """``reduce`` applied to the responses of chunks of ``chunk`` combinations."""
        c = np.asarray(coeffs, dtype=float)
        if c.ndim != 2 or c.shape[1] != self.size:
            raise ValueError(f"coeffs must have shape (B, {self.size}), got {c.shape}")
        out = [np.asarray(reduce(c[i : i + chunk] @ self.y)) for i in range(0, c.shape[0], chunk)]
        return np.concatenate(out, axis=0) if out else np.zeros(0)

    def peak_to_peak(self, coeffs: np.ndarray, skip: int = 0, chunk: int = 256) -> np.ndarray:
        """Literal peak-to-peak ``max - min`` of each combination's response, from sample ``skip``
        on."""

        def ptp(y: np.ndarray) -> np.ndarray:
            y = y[:, skip:]
            return y.max(axis=1) - y.min(axis=1)

        return self.reduce(coeffs, ptp, chunk)
