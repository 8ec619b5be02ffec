"""An extended-precision reference for the engines' discretisation (tests only; sim never
imports mpmath).

The engines all compute one discrete model (sim/engines/solver.py): the first-order hold of
``X' = A X + B u`` on a uniform grid of step ``h``, a knot strictly between two samples
splitting its interval exactly, ``X_0 = x0`` and ``Y = C X + D u+ + E u'``.  :func:`truth`
computes that same model in mpmath at :data:`DPS` digits, from the float64 numbers the engines
are given (``A``, ``B``, ``C``, ``D``, ``E``, ``x0`` and the sampled input, each taken as an
exact binary number), without their eigen-decomposition: each step's matrices come from the
matrix exponential of the augmented matrix ``[[A tau, B tau, 0], [0, 0, I], [0, 0, 0]]``
(mpmath's Taylor series with scaling and squaring), and the state recurrence runs in mpmath.
The step is the grid's mathematical one, ``(t[-1] - t[0]) / (N - 1)`` evaluated exactly.

:func:`modal_parts` gives, from float64, what the rounding bound of the conformance test needs
of a case: the visible modes' contributions to the output, their frequencies and damping.
"""

from __future__ import annotations

from dataclasses import dataclass

import mpmath as mp
import numpy as np

#: Working digits of the reference (float64 carries about 16).
DPS = 30


def _foh(A: mp.matrix, B: mp.matrix, tau: mp.mpf) -> tuple[mp.matrix, mp.matrix, mp.matrix]:
    """``(Ad, Bd0, Bd1)`` of a step ``tau``: ``x1 = Ad x0 + Bd0 u0 + Bd1 u1`` for ``u`` linear
    from ``u0`` to ``u1`` (as :func:`sim.engines.solver.foh_matrices`, in mpmath)."""
    n, m = A.rows, B.cols
    M = mp.zeros(n + 2 * m, n + 2 * m)
    for i in range(n):
        for j in range(n):
            M[i, j] = A[i, j] * tau
        for j in range(m):
            M[i, n + j] = B[i, j] * tau
    for j in range(m):
        M[n + j, n + m + j] = mp.mpf(1)
    e = mp.expm(M)
    Ad = e[:n, :n]
    Bd1 = e[:n, n + m :]
    Bd0 = e[:n, n : n + m] - Bd1
    return Ad, Bd0, Bd1


def _rows(M: mp.matrix) -> list[list]:
    return [[M[i, j] for j in range(M.cols)] for i in range(M.rows)]


def _step(x: list, Ad: list, Bd0: list, Bd1: list, u0: list, u1: list) -> list:
    rows = zip(Ad, Bd0, Bd1, strict=True)
    return [mp.fdot(a, x) + mp.fdot(b0, u0) + mp.fdot(b1, u1) for a, b0, b1 in rows]


def truth(system, s, t: np.ndarray, x0: np.ndarray | None, output: str) -> np.ndarray:
    """The response of ``system`` to the sampled input ``s`` on ``t`` from ``x0``, output
    ``output``, computed at :data:`DPS` digits and rounded to float64 at the end.

    Parameters
    ----------
    system : LinearSystem
    s : SampledInput
        The input resolved on ``t`` (:func:`sim.engines.solver.sample_input`).
    t : ndarray, shape (N,)
        The uniform grid.
    x0 : ndarray, shape (n_states,), optional
        Start state (zero by default).
    output : str
        One output name.
    """
    with mp.workdps(DPS):
        f = mp.mpf
        N = t.size
        h = (f(t[-1]) - f(t[0])) / (N - 1)
        A, B = mp.matrix(system.A.tolist()), mp.matrix(system.B.tolist())
        Ad, Bd0, Bd1 = (_rows(M) for M in _foh(A, B, h))
        row = int(system.output_index(output)[0])
        c, d, e = ([f(v) for v in M[row]] for M in (system.C, system.D, system.E))
        plus = [[f(v) for v in col] for col in s.plus.T]
        minus = [[f(v) for v in col] for col in s.minus.T]
        slope = [[f(v) for v in col] for col in s.slope.T]
        cuts: dict[int, list[int]] = {}
        for i, k in enumerate(s.sub_k.tolist()):
            cuts.setdefault(k, []).append(i)
        x = [f(v) for v in (np.zeros(system.n_states) if x0 is None else x0)]
        y = np.empty(N)
        for k in range(N):
            y[k] = float(mp.fdot(c, x) + mp.fdot(d, plus[k]) + mp.fdot(e, slope[k]))
            if k == N - 1:
                break
            if k not in cuts:
                x = _step(x, Ad, Bd0, Bd1, plus[k], minus[k + 1])
                continue
            subs = sorted(cuts[k], key=lambda i: s.sub_a[i])
            ends = [f(s.sub_b[i]) for i in subs]
            ends[-1] = f(t[0]) + (k + 1) * h  # the interval's end, exactly
            start = f(t[0]) + k * h
            for i, end in zip(subs, ends, strict=True):
                a_, b0, b1 = (_rows(M) for M in _foh(A, B, end - start))
                u0 = [f(v) for v in s.sub_start[:, i]]
                u1 = [f(v) for v in s.sub_end[:, i]]
                x = _step(x, a_, b0, b1, u0, u1)
                start = end
    return y


@dataclass(frozen=True)
class ModalParts:
    """What a case's rounding depends on (float64; see :func:`rounding_scale`).

    Attributes
    ----------
    size : ndarray, shape (n_rep,)
        Each visible mode's largest contribution to the output over the record, counting each
        input channel and the start state apart: ``max_j sum_c |Re(Cm eta_c,j)|`` (parts that
        cancel, such as the cabin's response to rails that move symmetrically, are rounded
        before they cancel).
    feed : float
        The largest feed-through ``sum_c |D_c u+_c| + |E_c u'_c|``, channels apart.
    theta : ndarray, shape (n_rep,)
        ``|Im(lam)| h``: each mode's turn per step.
    decay : ndarray, shape (n_rep,)
        ``|a| = exp(Re(lam) h)`` per step.
    cond : ndarray, shape (n_rep,)
        Each mode's eigenvalue condition number ``|v| |w|`` (``w v = 1``).
    n : int
        Samples of the record.
    """

    size: np.ndarray
    feed: float
    theta: np.ndarray
    decay: np.ndarray
    cond: np.ndarray
    n: int

    def gains(self) -> tuple[np.ndarray, np.ndarray]:
        """``(g1, g2)`` per mode: ``sum_k<N |a|^k``, how a rounding error of a complex
        first-order recurrence adds up over the record, and ``sum_k<N |a|^k |sin((k+1) theta) /
        sin(theta)|``, the same for the real second-order recurrence of the solver's
        few-outputs path (its impulse response; about ``1 / sin(theta)`` times the first for a
        slowly turning mode)."""
        k = np.arange(self.n)
        pw = self.decay[:, None] ** k
        th = self.theta[:, None]
        safe = np.where(th > 1e-6, th, 1.0)
        ratio = np.where(th > 1e-6, np.sin((k + 1) * safe) / np.sin(safe), k + 1.0)
        return pw.sum(axis=1), (pw * np.abs(ratio)).sum(axis=1)


def modal_parts(system, s, t: np.ndarray, x0: np.ndarray | None, output: str) -> ModalParts:
    """The sizes of the visible modes' contributions to ``output`` (each input channel and the
    start state apart; complex first-order recurrence of each mode in float64, the solver's
    weights and corrections) and what else :func:`rounding_scale` needs."""
    from dataclasses import replace

    from elevib.sim.engines.solver import (
        _cmatmul,
        _foh_weights,
        _interior_corrections,
        _recurrence,
        _visible_modes,
        grid_step,
    )

    h = grid_step(t)
    rows = system.output_index(output)
    row = int(rows[0])
    Cm, keep = _visible_modes(system, rows, False)
    mf = system.modal
    lam = mf.lam[keep]
    a, alpha, beta = _foh_weights(lam, h)
    Gm = mf.W[keep] @ system.B
    x0 = np.zeros(system.n_states) if x0 is None else x0
    size = np.zeros((lam.size, t.size))
    feed = np.zeros(t.size)
    for c in range(-1, system.n_inputs):  # -1: the start state alone
        drive = np.zeros((lam.size, t.size), dtype=complex)
        if c < 0:
            drive[:, 0] = mf.W[keep] @ x0
        else:
            mask = (np.arange(system.n_inputs) == c)[:, None] * 1.0
            sc = replace(
                s,
                plus=s.plus * mask,
                minus=s.minus * mask,
                sub_start=s.sub_start * mask,
                sub_end=s.sub_end * mask,
            )
            corr_k, corr = _interior_corrections(t, sc, lam, Gm, alpha, beta)
            drive[:, 1:] = _cmatmul(Gm * alpha[:, None], sc.plus[:, :-1]) + _cmatmul(
                Gm * beta[:, None], sc.minus[:, 1:]
            )
            drive[:, corr_k + 1] += corr
            feed += np.abs(system.D[row, c] * s.plus[c]) + np.abs(system.E[row, c] * s.slope[c])
        size += np.abs((Cm[0][:, None] * _recurrence([-a], drive, "lapack")).real)
    cond = np.linalg.norm(mf.V[:, keep], axis=0) * np.linalg.norm(mf.W[keep], axis=1)
    return ModalParts(
        size=size.max(axis=1),
        feed=float(feed.max()),
        theta=np.abs(lam.imag) * h,
        decay=np.abs(a),
        cond=cond,
        n=t.size,
    )


#: The constant of :func:`rounding_bound`, fixed once: the largest error of any engine against
#: :func:`truth`, divided by ``eps`` times the sum it multiplies, was 1.83 over 82 cases (the
#: named cases of tests/test_conformance.py and 60 drawn as the conformance test draws them:
#: every engine, 1000 samples); 4 leaves a margin of two.
C_ROUND = 4.0


def rounding_bound(system, s, t: np.ndarray, x0: np.ndarray | None, output: str) -> float:
    """How far an engine's float64 response may lie from :func:`truth` by rounding, in the
    output's units: ``C_ROUND eps (sum_m size_m (g2_m + cond_m g1_m) + feed)``.

    Each visible mode's part of the output (its size counted channel by channel, so parts that
    cancel count at their own size) carries rounding of ``eps`` times its size a step; the real
    second-order recurrence sums those errors with its impulse response (``g2``, about ``N /
    sin(h omega)`` for a slowly turning mode that does not decay over the record), and the
    eigen-decomposition's rounding, ``eps`` times the mode's eigenvalue condition, acts on every
    step's part alike (``cond g1``); the feed-through adds its own rounding.  See
    :class:`ModalParts`.
    """
    m = modal_parts(system, s, t, x0, output)
    g1, g2 = m.gains()
    return float(C_ROUND * np.finfo(float).eps * ((m.size * (g2 + m.cond * g1)).sum() + m.feed))
