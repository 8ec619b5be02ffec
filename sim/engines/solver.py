"""Exact response of the linear model to piecewise-linear rail inputs.

What "exact" means here
-----------------------
For an input ``u(t)`` that is linear between knots (and may jump at a knot), the state at every
sample is the exact solution of ``X' = A X + B u`` up to rounding: over each sub-interval the
variation-of-constants integral ``int exp(A (t1 - s)) B u(s) ds`` is evaluated in closed form
(the first-order hold of ``scipy.signal.lsim``, with ``phi``-functions).  Knots that fall between
two samples (the switching instants of the stepped and pulsed rails) split that interval, so a
jump acts at its true instant rather than being smeared over a sample.  The stepped, pulsed and
triangular rails are piecewise linear, so their responses are exact; the sinusoidal rail is
represented by its piecewise-linear interpolant on the sampling grid, whose response is exact (the
interpolant differs from the sine by at most ``h^2 w^2 H / 8``).

Three methods (:data:`METHODS`) share that definition:

``"lapack"`` (default) and ``"lfilter"``, the modal recurrences
    Diagonalize ``A`` once; each mode is then a first-order recurrence with a constant factor
    (for one or two outputs, a real second-order one per mode), run in C with no Python loop over
    samples: by LAPACK's banded triangular solve or by ``scipy.signal.lfilter`` (see
    :data:`RECURRENCES`).  Used when the eigenvector matrix is well conditioned (it is for
    positive damping; repeated eigenvalues of the symmetric roller pairs are fine).
``"expm"``
    Block matrix exponential as in ``scipy.signal.lsim`` and a Python loop over samples: slower,
    independent of the eigen-decomposition, and the fallback for nearly defective ``A``.

Outputs are ``Y = C X + D u + E u'``.  At a sample that coincides with a jump of ``u`` the output
uses the value after the jump (right limit), and ``u'`` is the slope of the segment that starts at
the sample.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np
from scipy.linalg import expm, lapack

from elevib.sim.model.system import LinearSystem

#: Condition number of the eigenvector matrix above which the modal method is not used.
MAX_MODAL_CONDITION = 1e8

#: Records longer than this many samples, given as knots (not pre-sampled), are simulated block
#: by block (:func:`_simulate_streamed`), so that memory per sample is the requested outputs.
STREAM_BLOCK = 1 << 15

#: The algorithms that run the modal recurrences (both exact, the same arithmetic up to rounding):
#: ``"lapack"`` solves them as one banded triangular system (``?tbtrs``, no extra import);
#: ``"lfilter"`` runs ``scipy.signal.lfilter`` per mode (about 1.8x faster per sample, but
#: importing ``scipy.signal`` costs about 0.6 s, so sweeps use it and single runs do not).
RECURRENCES = ("lapack", "lfilter")
#: The methods of :func:`simulate`: a modal recurrence (:data:`RECURRENCES`), or ``"expm"``,
#: the state-space discretisation by the block matrix exponential (the reference).
METHODS = (*RECURRENCES, "expm")


def _recurrence(coeffs: list[np.ndarray], drive: np.ndarray, method: str) -> np.ndarray:
    """Solve ``y_j + c1 y_j-1 + ... + cp y_j-p = drive_j`` row by row, with ``y_-1.. = 0``.

    Parameters
    ----------
    coeffs : list of ndarray, each shape (rows,)
        ``[c1, ..., cp]``, one value per row.
    drive : ndarray, shape (rows, N)
        Real or complex right-hand sides.
    method : {"lapack", "lfilter"}
        See :data:`RECURRENCES`.
    """
    rows, n = drive.shape
    if method == "lfilter":
        from scipy.signal import lfilter

        out = np.empty_like(drive)
        for i in range(rows):
            out[i] = lfilter([1.0], [1.0, *(c[i] for c in coeffs)], drive[i])
        return out
    p = len(coeffs)
    complex_ = np.iscomplexobj(drive) or any(np.iscomplexobj(c) for c in coeffs)
    dtype = complex if complex_ else float
    ab = np.zeros((p + 1, rows, n), dtype=dtype)
    ab[0] = 1.0
    for d, c in enumerate(coeffs, start=1):
        # Band row d holds A[j + d, j]: the coefficient of y_j in equation j + d (same row only).
        ab[d, :, : n - d] = np.asarray(c, dtype=dtype)[:, None]
    solve = lapack.ztbtrs if complex_ else lapack.dtbtrs
    y, info = solve(ab.reshape(p + 1, rows * n), drive.astype(dtype).reshape(-1, 1), uplo="L")
    if info != 0:  # pragma: no cover - unit diagonal: cannot happen
        raise RuntimeError(f"LAPACK ?tbtrs failed with info = {info}")
    return y.reshape(rows, n)


class PiecewiseLinearLike(Protocol):
    """What the solver needs of an input: knot times and the one-sided limits at each knot."""

    t: np.ndarray  # (K,) strictly increasing
    left: np.ndarray  # (n_in, K) limits from the left
    right: np.ndarray  # (n_in, K) limits from the right


@dataclass(frozen=True)
class Response:
    """A simulated response.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Sample times [s].
    y : ndarray, shape (n_out, N)
        Outputs, rows named by ``names``.
    names : tuple of str
        Output names.
    final_state : ndarray, shape (n_states,), or None
        State ``X`` at the last sample (``None`` when not asked for).
    """

    t: np.ndarray
    y: np.ndarray
    names: tuple[str, ...]
    final_state: np.ndarray | None

    def __getitem__(self, name: str) -> np.ndarray:
        """The samples of the output called ``name``."""
        if name not in self.names:
            raise KeyError(f"{name!r} is not in this response; it has {', '.join(self.names)}")
        return self.y[self.names.index(name)]


@dataclass(frozen=True)
class SampledInput:
    """An input resolved on a uniform grid.

    Attributes
    ----------
    plus, minus : ndarray, shape (n_in, N)
        Right and left limits of the input at each sample.
    slope : ndarray, shape (n_in, N)
        Slope of the segment that starts at each sample.
    sub_k : ndarray of int, shape (S,)
        For knots strictly between two samples: the interval ``k`` (between samples ``k`` and
        ``k + 1``) of each sub-interval that such knots cut it into.
    sub_a, sub_b : ndarray, shape (S,)
        Start and end time of each sub-interval.
    sub_start, sub_end : ndarray, shape (n_in, S)
        Input at the start (right limit) and end (left limit) of each sub-interval.
    channels : ndarray of int, optional
        What the builder knows: the only channels that may be non-zero (every other row of
        every array is exactly zero).  ``None``: unknown (the engines look at the arrays).
    jumps : ndarray of int, optional
        What the builder knows: the only samples where ``plus`` and ``minus`` may differ,
        sorted.  ``None``: unknown.
    """

    plus: np.ndarray
    minus: np.ndarray
    slope: np.ndarray
    sub_k: np.ndarray
    sub_a: np.ndarray
    sub_b: np.ndarray
    sub_start: np.ndarray
    sub_end: np.ndarray
    channels: np.ndarray | None = None
    jumps: np.ndarray | None = None

    @property
    def shape(self) -> tuple[int, int]:
        """``(n_in, N)``: channels and samples."""
        return self.plus.shape

    def at(self, rows: np.ndarray, samples: np.ndarray, side: str = "plus") -> np.ndarray:
        """``u+`` (``side="plus"``), ``u-`` (``"minus"``) or the slope (``"slope"``) of the
        channels ``rows`` at ``samples``: (rows, samples)."""
        a = np.ascontiguousarray(getattr(self, side))
        return a.take(np.asarray(rows)[:, None] * a.shape[1] + np.asarray(samples)[None, :])

    def sampled(self) -> SampledInput:
        """This input as a plain :class:`SampledInput` (itself)."""
        return self

    def scaled(self, factor: float) -> SampledInput:
        """The same input multiplied by ``factor`` (the knots do not move)."""
        return SampledInput(
            self.plus * factor,
            self.minus * factor,
            self.slope * factor,
            self.sub_k,
            self.sub_a,
            self.sub_b,
            self.sub_start * factor,
            self.sub_end * factor,
        )


def grid_step(t: np.ndarray) -> float:
    """The step of a uniform grid, from its ends (``t[1] - t[0]`` loses digits far from 0)."""
    return float((t[-1] - t[0]) / (t.size - 1))


def grid_tolerance(t: np.ndarray, h: float) -> float:
    """How far from ``t[0] + k h`` a sample or knot may lie and still count as on the grid.

    ``1e-9`` of a step, plus the rounding of a time as large as the record's end (a few ulps of
    ``max |t|``): sample times ``k / fs`` of a long record differ from exact multiples by that.
    """
    return 1e-9 * h + 8.0 * np.finfo(float).eps * max(abs(float(t[0])), abs(float(t[-1])))


def time_grid(t_end: float, fs: float, t_start: float = 0.0) -> np.ndarray:
    """Uniform sample times ``t_start + k / fs`` that lie in ``[t_start, t_end]``."""
    if not (np.isfinite(fs) and fs > 0):
        raise ValueError(f"sampling rate fs = {fs} Hz: must be a finite number > 0")
    if not (np.isfinite(t_end) and t_end > t_start):
        raise ValueError(f"record end t_end = {t_end} s: must be finite and > t_start = {t_start}")
    n = int(np.floor((t_end - t_start) * fs * (1 + 1e-12))) + 1
    return t_start + np.arange(n) / fs


def sample_input(u: PiecewiseLinearLike, t: np.ndarray, h: float | None = None) -> SampledInput:
    """Resolve a piecewise-linear input on the uniform grid ``t`` (step ``h``, default from ``t``).

    Knots closer to a sample than :func:`grid_tolerance` are taken as on that sample; the others
    cut their interval into sub-intervals (see :class:`SampledInput`).
    """
    T = np.asarray(u.t, dtype=float)
    L = np.asarray(u.left, dtype=float)
    R = np.asarray(u.right, dtype=float)
    if T.ndim != 1 or L.ndim != 2 or L.shape != R.shape or L.shape[1] != T.size or T.size < 2:
        raise ValueError(
            "input must have knot times t (K,) and left/right limits (n_in, K), K >= 2"
        )
    if np.any(np.diff(T) <= 0):
        raise ValueError("input knot times must be strictly increasing")
    h = grid_step(t) if h is None else h
    tol = grid_tolerance(t, h)
    if t[0] < T[0] - tol or t[-1] > T[-1] + tol:
        raise ValueError(
            f"the record [{t[0]}, {t[-1]}] s is not inside the input's knots [{T[0]}, {T[-1]}] s"
        )
    # Each sample's segment (right-continuous), by runs: one a knot, from its first sample at or
    # after it, run i on segment i - 1 (clipped); repeat and take give C order, [:, j] does not.
    runs = np.diff(np.searchsorted(t, T), prepend=0, append=t.size)
    seg = np.clip(np.arange(-1, T.size), 0, T.size - 2)
    seg_slope = (L[:, 1:] - R[:, :-1]) / np.diff(T)
    g = np.rint((T - t[0]) / h).astype(np.int64)
    on_grid = (g >= 0) & (g < t.size) & (np.abs(T - t[np.clip(g, 0, t.size - 1)]) <= tol)
    kk = np.flatnonzero(on_grid)
    if kk.size == t.size and np.array_equal(g[kk], np.arange(t.size)):  # a knot on each sample
        plus, minus = R.take(kk, axis=1), L.take(kk, axis=1)  # (a smooth rail on its grid)
        slope = seg_slope.take(np.minimum(kk, T.size - 2), axis=1)
    else:  # R_j + slope_j (t - T_j); every slope +0.0 and t - T_j >= +0.0 (stepped): R_j + 0.0
        flat = not (seg_slope.view(np.int64).any() or runs[0] or np.signbit(t[0]))
        slope = np.repeat(seg_slope[:, seg], runs, axis=1)
        plus = np.repeat(R[:, seg] + 0.0 if flat else R[:, seg], runs, axis=1)
        if not flat:
            plus += slope * (t - np.repeat(T[seg], runs))
        minus = plus.copy()  # and at a knot on the grid, its own limits
        plus[:, g[kk]], minus[:, g[kk]] = R.take(kk, axis=1), L.take(kk, axis=1)
        slope[:, g[kk[kk + 1 < T.size]]] = seg_slope.take(kk[kk + 1 < T.size], axis=1)
    # Knots strictly inside an interval cut it into sub-intervals.
    idx = np.flatnonzero(~on_grid & (T > t[0]) & (T < t[-1]))
    if idx.size == 0:  # every knot on the grid: no sub-intervals
        return SampledInput(plus, minus, slope, idx, *np.zeros((2, 0)), *np.zeros((2, len(L), 0)))
    ks = np.floor((T[idx] - t[0]) / h).astype(np.int64)
    first = np.r_[True, ks[1:] != ks[:-1]]
    last = np.r_[ks[1:] != ks[:-1], True]
    prev = np.r_[0, idx[:-1]]
    # One sub-interval ending at each interior knot ...
    a1 = np.where(first, t[ks], T[prev])
    s1 = np.where(first[None, :], plus[:, ks], R[:, prev])
    # ... and one from the last interior knot of each interval to the interval's end.
    kl = ks[last]
    sub_k = np.concatenate((ks, kl))
    order = np.argsort(sub_k, kind="stable")
    return SampledInput(
        plus=plus,
        minus=minus,
        slope=slope,
        sub_k=sub_k[order],
        sub_a=np.concatenate((a1, T[idx[last]]))[order],
        sub_b=np.concatenate((T[idx], t[kl + 1]))[order],
        sub_start=np.concatenate((s1, R[:, idx[last]]), axis=1)[:, order],
        sub_end=np.concatenate((L[:, idx], minus[:, kl + 1]), axis=1)[:, order],
    )


def _phi1(z: np.ndarray) -> np.ndarray:
    """``(exp(z) - 1) / z``, accurate near ``z = 0``."""
    z = np.asarray(z, dtype=complex)
    small = np.abs(z) < 1e-2
    zs = np.where(small, 1.0, z)
    out = np.expm1(zs) / zs
    series = 1 + z / 2 + z**2 / 6 + z**3 / 24 + z**4 / 120 + z**5 / 720
    return np.where(small, series, out)


def _phi2(z: np.ndarray) -> np.ndarray:
    """``(exp(z) - 1 - z) / z^2``, accurate near ``z = 0``."""
    z = np.asarray(z, dtype=complex)
    small = np.abs(z) < 1e-2
    zs = np.where(small, 1.0, z)
    out = (np.expm1(zs) - zs) / zs**2
    series = 0.5 + z / 6 + z**2 / 24 + z**3 / 120 + z**4 / 720 + z**5 / 5040
    return np.where(small, series, out)


def _cmatmul(G: np.ndarray, U: np.ndarray) -> np.ndarray:
    """Complex matrix times real matrix with two real BLAS products (much faster)."""
    return (np.ascontiguousarray(G.real) @ U) + 1j * (np.ascontiguousarray(G.imag) @ U)


def _foh_weights(lam: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per-mode step factor ``a = exp(lam h)`` and first-order-hold weights.

    Over one step with ``u`` linear from ``u0`` to ``u1`` the modal forcing is
    ``alpha * (G u0) + beta * (G u1)`` with ``alpha = h (phi1 - phi2)`` and ``beta = h phi2``.
    """
    z = lam * h
    p2 = _phi2(z) * h
    return np.exp(z), _phi1(z) * h - p2, p2


def _interior_corrections(
    t: np.ndarray,
    s: SampledInput,
    lam: np.ndarray,
    Gm: np.ndarray,
    alpha: np.ndarray,
    beta: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Exact modal forcing minus the plain hold's, for every interval with knots inside it.

    Returns the interval indices (M,) and the corrections (n_rep, M).  ``lam``, ``alpha``,
    ``beta`` may carry leading (case) axes, ``(..., n_rep)`` with ``Gm`` ``(..., n_rep, n_in)``;
    the corrections are then ``(..., n_rep, M)`` (for :mod:`sim.engines.batch`).  Over a
    sub-interval ``[a, b]`` of interval ``k`` the exact forcing is ``exp(lam (t[k+1] - b))`` times
    the hold formula for a step ``b - a``; the sub-intervals of one interval are summed.
    """
    if s.sub_k.size == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(lam.shape + (0,), dtype=complex)
    ks, inverse = np.unique(s.sub_k, return_inverse=True)
    hs = s.sub_b - s.sub_a
    z = lam[..., None] * hs
    p2 = _phi2(z) * hs
    p1 = _phi1(z) * hs
    decay = np.exp(lam[..., None] * (t[s.sub_k + 1] - s.sub_b))
    contrib = decay * ((p1 - p2) * _cmatmul(Gm, s.sub_start) + p2 * _cmatmul(Gm, s.sub_end))
    exact = np.zeros(lam.shape + (ks.size,), dtype=complex)
    np.add.at(exact.T, inverse, contrib.T)
    plain = alpha[..., None] * _cmatmul(Gm, s.plus[:, ks]) + beta[..., None] * _cmatmul(
        Gm, s.minus[:, ks + 1]
    )
    return ks, exact - plain


def _visible_modes(
    system: LinearSystem, rows: np.ndarray, want_final: bool
) -> tuple[np.ndarray, np.ndarray]:
    """``C V`` (weighted) of the modes to integrate and their indices.

    Modes the requested outputs cannot see (|C V| at rounding level: e.g. the antiphase roller
    modes, which leave the cabin exactly at rest) are not integrated unless the final state is
    asked for.
    """
    mf = system.modal
    Cm = (system.C[rows] @ mf.V) * mf.weight[None, :]
    keep = np.arange(mf.lam.size)
    if not want_final:
        mag = np.max(np.abs(Cm), axis=0)
        keep = np.flatnonzero(mag > 1e-12 * np.max(mag))
    return Cm[:, keep], keep


@dataclass(frozen=True)
class _Knots:
    t: np.ndarray
    left: np.ndarray
    right: np.ndarray


def _simulate_streamed(
    system: LinearSystem,
    u: PiecewiseLinearLike,
    t: np.ndarray,
    h: float,
    x0: np.ndarray,
    rows: np.ndarray,
    want_final: bool,
    method: str,
    block: int | None = None,
) -> tuple[np.ndarray, np.ndarray | None]:
    """The modal method block by block: memory per sample is the requested outputs only.

    ``u`` has knots (``t``, ``left``, ``right``) or makes them for a window (``u.window(t0, t1)``).
    Block ``[i0, i1]`` resolves only the knots near it, runs the complex first-order recurrence
    of each mode from the modal state at ``t[i0]`` (the last sample of the block before) and
    writes the outputs of its samples; the state at ``t[i1]`` starts the next block.  Exactly the
    arithmetic of the whole-record method, cut at sample boundaries.
    """
    block = block or STREAM_BLOCK
    mf = system.modal
    Cm, keep = _visible_modes(system, rows, want_final)
    lam = mf.lam[keep]
    a, alpha, beta = _foh_weights(lam, h)
    Gm = mf.W[keep] @ system.B
    Ga, Gb = Gm * alpha[:, None], Gm * beta[:, None]
    Dr, Er = system.D[rows], system.E[rows]
    lazy = hasattr(u, "window")  # inputs made per window (a smooth rail, see run.SmoothRails)
    if not lazy:
        T = np.asarray(u.t, dtype=float)
        L = np.asarray(u.left, dtype=float)
        R = np.asarray(u.right, dtype=float)
    N = t.size
    y = np.empty((len(rows), N))
    eta = mf.W[keep] @ x0
    i0 = 0
    while True:
        i1 = min(i0 + block, N - 1)
        tb = t[i0 : i1 + 1]
        if lazy:
            s = sample_input(u.window(tb[0], tb[-1]), tb, h)
        else:
            lo = max(int(np.searchsorted(T, tb[0], side="right")) - 3, 0)
            hi = min(int(np.searchsorted(T, tb[-1], side="left")) + 3, T.size)
            s = sample_input(_Knots(T[lo:hi], L[:, lo:hi], R[:, lo:hi]), tb, h)
        corr_k, corr = _interior_corrections(tb, s, lam, Gm, alpha, beta)
        drive = np.empty((lam.size, tb.size), dtype=complex)
        drive[:, 0] = eta
        drive[:, 1:] = _cmatmul(Ga, s.plus[:, :-1]) + _cmatmul(Gb, s.minus[:, 1:])
        drive[:, corr_k + 1] += corr
        etab = _recurrence([-a], drive, method)
        y[:, i0 : i1 + 1] = (
            (Cm.real @ etab.real) - (Cm.imag @ etab.imag) + Dr @ s.plus + Er @ s.slope
        )
        eta = etab[:, -1]
        if i1 == N - 1:
            break
        i0 = i1
    x_last = ((mf.V[:, keep] * mf.weight[None, keep]) @ eta).real if want_final else None
    return y, x_last


def _simulate_modal(
    system: LinearSystem,
    t: np.ndarray,
    s: SampledInput,
    x0: np.ndarray,
    rows: np.ndarray,
    want_final: bool,
    method: str,
) -> tuple[np.ndarray, np.ndarray | None]:
    if want_final and rows.size <= 2:  # few outputs: their fast path, and the last state alone
        y, _ = _simulate_modal(system, t, s, x0, rows, False, method)
        return y, _final_state(system, t, s, x0)
    mf = system.modal
    h = grid_step(t)
    Cm, keep = _visible_modes(system, rows, want_final)
    lam = mf.lam[keep]
    a, alpha, beta = _foh_weights(lam, h)
    Gm = mf.W[keep] @ system.B
    corr_k, corr = _interior_corrections(t, s, lam, Gm, alpha, beta)
    eta0 = mf.W[keep] @ x0
    n_out, n_rep = Cm.shape
    N = t.size
    y = np.zeros((n_out, N))
    x_last = None
    if n_out <= 2 and not want_final:
        # Few outputs: for each (output, mode) the real part rho of c * eta obeys a *real*
        # second-order recurrence  rho_j - 2 Re(a) rho_j-1 + |a|^2 rho_j-2 = r_j  driven by a real
        # FIR of the real inputs, so no complex array of the record's length is ever formed.
        r = np.zeros((n_out, n_rep, N))
        for o in range(n_out):
            c = Cm[o][:, None]
            ac = np.conj(a)[:, None] * c
            # (.real of a complex array is a strided view: copy it so that @ goes to BLAS.)
            P0 = np.ascontiguousarray((c * beta[:, None] * Gm).real)  # multiplies u-_j
            P1 = np.ascontiguousarray((c * alpha[:, None] * Gm).real)  # multiplies u+_j-1
            P2 = np.ascontiguousarray((ac * beta[:, None] * Gm).real)  # multiplies u-_j-1
            P3 = np.ascontiguousarray((ac * alpha[:, None] * Gm).real)  # multiplies u+_j-2
            ro = r[o]
            ro[:, 1:] = P0 @ s.minus[:, 1:]
            ro[:, 1:] += P1 @ s.plus[:, :-1]
            ro[:, 2:] -= P2 @ s.minus[:, 1:-1]
            ro[:, 2:] -= P3 @ s.plus[:, :-2]
            g0 = Cm[o] * eta0
            ro[:, 0] += g0.real
            ro[:, 1] -= (np.conj(a) * g0).real
            dg = Cm[o][:, None] * corr
            ro[:, corr_k + 1] += dg.real
            inside = corr_k + 2 < N
            ro[:, corr_k[inside] + 2] -= (np.conj(a)[:, None] * dg[:, inside]).real
        c1 = np.tile(-2.0 * a.real, n_out)
        c2 = np.tile(np.abs(a) ** 2, n_out)
        rho = _recurrence([c1, c2], r.reshape(n_out * n_rep, N), method)
        y = rho.reshape(n_out, n_rep, N).sum(axis=1)
        return y, x_last
    # General case: modal states, one complex first-order recurrence per mode.
    f = _cmatmul(Gm * alpha[:, None], s.plus[:, :-1]) + _cmatmul(Gm * beta[:, None], s.minus[:, 1:])
    f[:, corr_k] += corr
    drive = np.empty((n_rep, N), dtype=complex)
    drive[:, 0] = eta0
    drive[:, 1:] = f
    eta = _recurrence([-a], drive, method)
    y += (Cm.real @ eta.real) - (Cm.imag @ eta.imag)
    x_last = ((mf.V * mf.weight[None, :]) @ eta[:, -1]).real if want_final else None
    return y, x_last


#: Samples per block of :func:`_final_state`'s sums.
FINAL_BLOCK = 256


def _final_state(
    system: LinearSystem, t: np.ndarray, s: SampledInput, x0: np.ndarray
) -> np.ndarray:
    """The state at the last sample, without the record: the modal recurrence summed in closed form.

    ``eta_j = a eta_j-1 + f_j`` (``f_j = alpha G u+_j-1 + beta G u-_j``, plus the corrections of
    the cut intervals) gives ``eta_N-1 = a^(N-1) eta_0 + sum_j a^(N-1-j) f_j``.  Each sum
    ``sum_i a^(M-1-i) x_i`` is taken by blocks of :data:`FINAL_BLOCK` samples: one real product
    of the blocks with the in-block powers ``a^(L-1-r)``, then the blocks weighted by
    ``(a^L)^(nb-1-b)``: ``4 n_in n N`` flops, no array of the record's length per mode.  The
    same numbers as the recurrence up to rounding (tests/test_solver.py).
    """
    mf = system.modal
    h = grid_step(t)
    a, alpha, beta = _foh_weights(mf.lam, h)
    Gm = mf.W @ system.B
    corr_k, corr = _interior_corrections(t, s, mf.lam, Gm, alpha, beta)
    N = t.size
    L = FINAL_BLOCK
    nb = -(-(N - 1) // L)
    r = np.arange(L - 1, -1, -1)
    pw = np.exp(np.outer(r, mf.lam * h))  # a^(L-1-r), shape (L, n)
    outer = np.exp(np.outer(np.arange(nb - 1, -1, -1) * L, mf.lam * h))  # (a^L)^(nb-1-b)

    def summed(x: np.ndarray) -> np.ndarray:  # sum_i a^(M-1-i) x_i for each row of x, (rows, n)
        padded = np.zeros((x.shape[0], nb * L))
        padded[:, nb * L - x.shape[1] :] = x
        blocks = padded.reshape(x.shape[0], nb, L)
        inner = (blocks @ pw.real) + 1j * (blocks @ pw.imag)  # (rows, nb, n)
        return np.einsum("cbm,bm->cm", inner, outer)

    P, Q = summed(s.plus[:, :-1]), summed(s.minus[:, 1:])
    eta = np.exp(mf.lam * h * (N - 1)) * (mf.W @ x0)
    eta += np.einsum("mc,cm->m", Gm * alpha[:, None], P) + np.einsum(
        "mc,cm->m", Gm * beta[:, None], Q
    )
    if corr_k.size:
        eta += (corr * np.exp(np.outer(mf.lam * h, N - 2 - corr_k))).sum(axis=1)
    return ((mf.V * mf.weight[None, :]) @ eta).real


def foh_matrices(A: np.ndarray, B: np.ndarray, h: float) -> tuple[np.ndarray, ...]:
    """First-order-hold discretization over a step ``h`` (as ``scipy.signal.lsim`` builds it).

    Returns ``(Ad, Bd0, Bd1)`` with ``x1 = Ad x0 + Bd0 u0 + Bd1 u1`` exact for ``u`` linear from
    ``u0`` to ``u1`` over the step.
    """
    n, m = B.shape
    blk = np.zeros((n + 2 * m, n + 2 * m))
    blk[:n, :n] = A * h
    blk[:n, n : n + m] = B * h
    blk[n : n + m, n + m :] = np.eye(m)
    e = expm(blk)
    Ad = e[:n, :n]
    Bd1 = e[:n, n + m :]
    Bd0 = e[:n, n : n + m] - Bd1
    return Ad, Bd0, Bd1


def _simulate_expm(
    system: LinearSystem, t: np.ndarray, s: SampledInput, x0: np.ndarray, rows: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    h = t[1] - t[0]
    Ad, Bd0, Bd1 = foh_matrices(system.A, system.B, h)
    N = t.size
    X = np.empty((system.n_states, N))
    X[:, 0] = x0
    cut = set(s.sub_k.tolist())
    for k in range(N - 1):
        if k in cut:
            xk = X[:, k]
            for i in np.flatnonzero(s.sub_k == k):
                a_, b0, b1 = foh_matrices(system.A, system.B, s.sub_b[i] - s.sub_a[i])
                xk = a_ @ xk + b0 @ s.sub_start[:, i] + b1 @ s.sub_end[:, i]
            X[:, k + 1] = xk
        else:
            X[:, k + 1] = Ad @ X[:, k] + Bd0 @ s.plus[:, k] + Bd1 @ s.minus[:, k + 1]
    y = system.C[rows] @ X
    return y, X[:, -1]


def simulate(
    system: LinearSystem,
    u: PiecewiseLinearLike | SampledInput,
    t: np.ndarray,
    x0: np.ndarray | None = None,
    outputs: str | tuple[str, ...] | None = None,
    method: str = "lapack",
    final_state: bool = True,
) -> Response:
    """Exact response of ``system`` to the piecewise-linear input ``u``, sampled at ``t``.

    Parameters
    ----------
    system : LinearSystem
        The model.
    u : PiecewiseLinear or SampledInput
        Input with knot times ``u.t`` and one-sided limits ``u.left``, ``u.right`` of shape
        ``(n_inputs, K)``; linear between knots.  It must cover ``t``.  An input already
        resolved on ``t`` by :func:`sample_input` is used as it is (sweeps reuse one).
    t : ndarray
        Uniform sample times (see :func:`time_grid`).
    x0 : ndarray, optional
        State at ``t[0]``; zero (the system at rest) by default.
    outputs : str or tuple of str, optional
        Output names to return (all by default).
    method : {"lapack", "lfilter", "expm"}
        The modal recurrences by LAPACK or by ``lfilter`` (fast, :data:`RECURRENCES`; they agree
        to rounding), or ``"expm"`` (the reference).  A modal method falls back to ``"expm"``
        when ``A`` is nearly defective (condition of its eigenvectors above
        :data:`MAX_MODAL_CONDITION`).
    final_state : bool
        Also return the state at the last sample (costs one pass; sweeps switch it off).

    Returns
    -------
    Response
    """
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 2:
        raise ValueError("t must be a 1-D grid of at least two samples")
    h = grid_step(t)
    if not h > 0:
        raise ValueError("t must be uniformly spaced and increasing (use time_grid)")
    if np.max(np.abs(t - (t[0] + h * np.arange(t.size)))) > grid_tolerance(t, h):
        raise ValueError("t must be uniformly spaced and increasing (use time_grid)")
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    rows = system.output_index(outputs)
    x0 = np.zeros(system.n_states) if x0 is None else np.asarray(x0, dtype=float)
    if x0.shape != (system.n_states,):
        raise ValueError(f"x0 must have shape ({system.n_states},), got {x0.shape}")
    modal = method in RECURRENCES and system.modal.condition <= MAX_MODAL_CONDITION
    if modal and not isinstance(u, SampledInput) and t.size > STREAM_BLOCK:
        y, x_last = _simulate_streamed(system, u, t, h, x0, rows, final_state, method)
        names = tuple(system.output_names[i] for i in rows)
        return Response(t=t, y=y, names=names, final_state=x_last)
    s = u if isinstance(u, SampledInput) else sample_input(u, t, h)
    if s.plus.shape[1] != t.size:
        raise ValueError(f"the sampled input has {s.plus.shape[1]} samples; t has {t.size}")
    if s.plus.shape[0] != system.n_inputs:
        raise ValueError(
            f"input has {s.plus.shape[0]} channels; the system takes {system.n_inputs}"
        )
    if modal:
        y, x_last = _simulate_modal(system, t, s, x0, rows, want_final=final_state, method=method)
    else:
        y, x_last = _simulate_expm(system, t, s, x0, rows)
    y = y + system.D[rows] @ s.plus + system.E[rows] @ s.slope
    names = tuple(system.output_names[i] for i in rows)
    return Response(t=t, y=y, names=names, final_state=x_last)


def free_response(
    system: LinearSystem,
    x0: np.ndarray,
    t: np.ndarray,
    outputs: str | tuple[str, ...] | None = None,
) -> np.ndarray:
    """Outputs ``C exp(A (t - t[0])) x0`` of the unforced system from each initial state of
    ``x0`` ``(B, n_states)``: ``(B, n_out, N)``.

    In modal form, ``exp(A t) = V diag(exp(lam t)) V^-1``: each output is
    ``Re(sum_m (C V)_m weight_m exp(lam_m t) (W x0)_m)`` (one member of each conjugate pair,
    weight 2), the exponentials evaluated at every sample (no recurrence).  The response of
    a linear system from ``x0`` to an input is the response from rest plus this.  A nearly
    defective ``A`` (see :data:`MAX_MODAL_CONDITION`) is run by :func:`simulate` with zero
    input instead.
    """
    t = np.asarray(t, dtype=float)
    x0 = np.atleast_2d(np.asarray(x0, dtype=float))
    rows = system.output_index(outputs)
    mf = system.modal
    if not mf.condition <= MAX_MODAL_CONDITION:
        zero = _Knots(
            np.array([t[0], t[-1]]),
            np.zeros((system.n_inputs, 2)),
            np.zeros((system.n_inputs, 2)),
        )
        return np.array(
            [simulate(system, zero, t, x0=x, outputs=outputs, final_state=False).y for x in x0]
        )
    cv = (system.C[rows] @ mf.V) * mf.weight[None, :]  # (n_out, n_rep)
    modal0 = x0 @ mf.W.T  # (B, n_rep)
    e = np.exp(mf.lam[:, None] * (t - t[0])[None, :])  # (n_rep, N)
    g = (cv[None, :, :] * modal0[:, None, :]).reshape(-1, mf.lam.size)  # (B n_out, n_rep)
    y = np.ascontiguousarray(g.real) @ e.real - np.ascontiguousarray(g.imag) @ e.imag
    return y.reshape(x0.shape[0], rows.size, t.size)
