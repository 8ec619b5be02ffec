"""The block engine's extremes for rails of steps: the response as events, no input products.

A rail of steps (a piecewise-constant input: every slope zero, as the stepped and pulsed rails)
changes only at a few samples.  Written as a sum of steps, ``u+_r = sum_{q <= r} Delta_q``
(``Delta_0 = u+_0``, ``Delta_q = u+_q - u+_q-1``), the causal convolution of the block engine
(see the derivation above :data:`sim.block.BLOCK`) is a sum of step responses,

    sum_{r <= j} h[j - r] u+_r = sum_{q <= j} Delta_q S(j - q),   S(d) = sum_{e <= d} h[e],

and with ``h[e] = Re(sum_m kappa_m a_m^(e-1))`` for ``e >= 1`` the step response is a constant
and one modal term a mode:

    S(d) = K + Re(sum_m Q_m a_m^d),   K = h[0] + Re(sum_m kappa_m / (1 - a_m)),
                                       Q_m = -kappa_m / (1 - a_m).

So the response of a case is ``K . u+_j`` plus the modal impulses of :mod:`sim.block_impulses`
(initial state, jumps, cut intervals) and one more a step, ``eps = Q . Delta_q`` at ``q``.  The
modal state is carried from event to event, ``E_e = a^(q_e - q_e-1) E_e-1 + eps_e`` (a scan over
the few events, not over the blocks), and the carry of block ``b`` is that of its last earlier
event, ``X_b = E_e a^(bL - q_e)``: ``a^(s L - q_e)`` once an event, ``aL^(b - s)`` from a table
a system.  Each case's samples are then one product ``[X_b | K-weighted u+ before b] @ [Re a^i;
-Im a^i; K]`` and the events' in-block parts, as in :mod:`sim.block_extremes`, with no blocks
of the input, no ``[T^T | Gamma^T]`` weights and no scan over blocks.  The numbers are those of
the block engine to rounding (it sums the same series in another order); a mode with ``a``
within :data:`NEAR_ONE` of 1 (``1 / (1 - a)`` would amplify rounding) leaves the cases to it.
"""

from __future__ import annotations

import numpy as np

from elevib.sim.block import _live_channels, _stack_plans
from elevib.sim.block_impulses import SHIFT_MAX, _summed_rows
from elevib.sim.solver import SampledInput, _phi1, _phi2

#: Smallest ``|1 - a|`` of a visible mode for which :func:`step_extremes` runs (else None).
NEAR_ONE = 1e-6


def step_changes(s: SampledInput, cols: np.ndarray) -> np.ndarray | None:
    """The samples ``q > 0`` where ``u+`` of the rows ``cols`` may change, sorted, when every
    slope of those rows is zero (a rail of steps); None otherwise.

    From the builder's word where it gives it (an array of zero strides for the slopes and the
    list of jumps: ``u+`` may change only at a jump or after a cut interval, see
    :func:`sim.block._constant_blocks`), else from exact comparisons of the samples.
    """
    sl = s.slope
    N = s.plus.shape[1]
    if s.jumps is not None and sl.size and not any(sl.strides) and sl.flat[0] == 0.0:
        q = np.concatenate((s.jumps, s.sub_k + 1))
        return np.unique(q[(q > 0) & (q < N)])
    if np.any(sl[cols]):
        return None
    x = s.plus[cols]
    return np.flatnonzero(np.any(x[:, 1:] != x[:, :-1], axis=0)) + 1


def _step_terms(sp: dict, cols: np.ndarray):
    """``K`` (B, C) and ``Q`` (B, n, C) of each system (see above); None when a visible mode
    has ``|1 - a| < NEAR_ONE``."""
    lam, cm, h = sp["lam"], sp["Cm"], float(sp["h"])
    g = sp["Gm"][:, :, cols]  # (B, n, C)
    a = np.exp(lam * h)
    kappa = cm[..., None] * g * (sp["beta"] * a + sp["alpha"])[..., None]
    gap = 1.0 - a
    seen = np.abs(cm) > 0.0  # padded modes carry Cm = G = 0 (and a = 1)
    if np.any(seen & (np.abs(gap) < NEAR_ONE)):
        return None
    safe = np.where(seen, gap, 1.0)[..., None]
    Q = -kappa / safe
    h0 = (cm[..., None] * sp["beta"][..., None] * g).sum(axis=1).real + sp["d"][:, cols]
    return h0 - Q.sum(axis=1).real, Q


def step_extremes(plans, inputs, sys_of, inp_of, t, x0, L: int, start: int, changes):
    """Max and min ``(cases, 2)`` over samples ``start`` .. N - 1 of the cases
    ``(plans[sys_of[c]], inputs[inp_of[c]])`` whose inputs are rails of steps (``changes``:
    :func:`step_changes` of each input), computed as events (see the module docstring); None
    when a system has a mode too close to ``a = 1`` for it."""
    Bs, Bc, N = len(plans), sys_of.size, t.size
    nb = -(-N // L)
    sp = _stack_plans(plans)
    lam, h = sp["lam"], float(sp["h"])
    n = lam.shape[1]
    cols = _live_channels(inputs)
    terms = _step_terms(sp, cols)
    if terms is None:
        return None
    K, Q = terms
    case, q, eps, kstep, before = _events(t, inputs, sp, sys_of, inp_of, cols, x0, K, Q, L, changes)
    # The events of each case summed by sample, sorted by case then sample.
    key, eps = _summed_rows(case * N + q, eps)
    kstep = _summed_rows(case * N + q, kstep[:, None])[1]  # the same keys, the same order
    case, q = key // N, key % N
    j = sys_of[case]
    ps = q % L
    shift = -lam[j] * (h * ps)[:, None]  # a^-d of each event's place d in its block
    if np.max(shift.real, initial=0.0) > SHIFT_MAX:
        return None  # |a^-d| could overflow: the block engine's own in-block sums take them
    first = np.r_[0, np.flatnonzero(case[1:] != case[:-1]) + 1]
    dq = np.diff(np.r_[0, q])
    dq[first] = 0
    E = _event_states(first, np.exp(lam[j] * (h * dq)[:, None]), eps)
    # Carries: block b (b >= 1) takes the last event before bL: X_b = E a^(sL - q) aL^(b - s),
    # every case's blocks 1 .. nb - 1 in one flat array.
    s_blk = q // L + 1
    nxt = np.r_[q[1:] // L, 0]
    nxt[np.r_[case[1:] != case[:-1], True]] = nb - 1
    runs = np.maximum(nxt - (s_blk - 1), 0)  # blocks s .. nxt
    ev = np.repeat(np.arange(case.size), runs)
    lag = np.arange(ev.size) - np.repeat(np.cumsum(runs) - runs, runs)
    table = np.empty((Bs, nb, n), complex)
    table[:, 0] = 1.0
    table[:, 1:] = np.exp(lam * (h * L))[:, None, :]
    np.cumprod(table, axis=1, out=table)  # aL^k, k = 0 .. nb - 1
    Ge = E * np.exp(lam[j] * (h * (s_blk * L - q))[:, None])
    # Each case's blocks 1 .. nb - 1, one row a block: [X_b (Re, Im) | K . u+ before b].
    Xa = np.empty((Bc, nb - 1, 2 * n + 1))
    Xa[..., 2 * n] = np.einsum("cbk,ck->cb", before[inp_of, 1:], K[sys_of])
    Xa = Xa.reshape(Bc * (nb - 1), 2 * n + 1)
    np.multiply(
        np.take(Ge, ev, axis=0),
        np.take(table.reshape(Bs * nb, n), j[ev] * nb + lag, axis=0),
        out=Xa[:, : 2 * n].view(complex),
    )
    # [Re a^i; -Im a^i; 1] of each system.
    pw = np.exp(lam[..., None] * (h * np.arange(L)))  # (Bs, n, L)
    tab = np.empty((Bs, 2 * n + 1, L))
    tab[:, : 2 * n].reshape(Bs, n, 2, L)[:, :, 0] = pw.real
    tab[:, : 2 * n].reshape(Bs, n, 2, L)[:, :, 1] = -pw.imag
    tab[:, 2 * n] = 1.0
    # Each event's in-block row: Re((eps a^-d) . a^i) + K . Delta, from i = d on; the rows of
    # events in one block are added in turns (rank: the events before it in its block).
    es = np.empty((case.size, 2 * n + 1))
    es[:, : 2 * n].view(complex)[...] = eps * np.exp(shift)
    es[:, 2 * n] = kstep[:, 0]
    tri = np.ascontiguousarray(np.tril(np.ones((L, L))).T)  # tri[d, i] = 1 for i >= d
    rb = np.r_[first, case.size]
    blk = q // L
    same = np.r_[False, (blk[1:] == blk[:-1]) & (case[1:] == case[:-1])]
    rank = np.arange(case.size) - np.maximum.accumulate(np.where(same, 0, np.arange(case.size)))
    y = np.empty((nb, L))
    flat = y.reshape(nb * L)[start:N]
    ext = np.empty((Bc, 2))
    w = nb - 1
    for c in range(Bc):
        jc = sys_of[c]
        y[0] = 0.0
        np.matmul(Xa[c * w : (c + 1) * w], tab[jc], out=y[1:])
        r0, r1 = rb[c], rb[c + 1]
        R = es[r0:r1] @ tab[jc]
        R *= tri[ps[r0:r1]]
        b = blk[r0:r1]
        if rank[r0:r1].any():
            rk = rank[r0:r1]
            for r in range(int(rk.max()) + 1):
                y[b[rk == r]] += R[rk == r]
        else:
            y[b] += R
        ext[c] = flat.max(), flat.min()
    return ext


#: Rows (events times cases) of the padded arrays of one pass of :func:`_event_states`.
SCAN_ROWS = 1 << 16


def _event_states(first: np.ndarray, f: np.ndarray, eps: np.ndarray) -> np.ndarray:
    """The modal state after each event, ``E_e = f_e E_e-1 + eps_e`` within each case (events
    flat, case by case from the offsets ``first``; ``E = eps`` at a case's first event).

    A step a place in the cases' event lists, over all the cases of a pass at once (padded with
    no change); the cases go in passes of at most :data:`SCAN_ROWS` padded rows.
    """
    M, n = eps.shape
    counts = np.diff(np.r_[first, M])
    E = np.empty_like(eps)
    c0 = 0
    while c0 < first.size:
        c1, most = c0 + 1, counts[c0]
        while c1 < first.size and max(most, counts[c1]) * (c1 + 1 - c0) <= SCAN_ROWS:
            most = max(most, counts[c1])
            c1 += 1
        lo, hi = first[c0], first[c1] if c1 < first.size else M
        case = np.repeat(np.arange(c1 - c0), counts[c0:c1])
        pos = np.arange(hi - lo) - np.repeat(first[c0:c1] - lo, counts[c0:c1])
        F = np.ones((most, c1 - c0, n), complex)
        P = np.zeros((most, c1 - c0, n), complex)
        F[pos, case] = f[lo:hi]
        P[pos, case] = eps[lo:hi]
        for p in range(1, most):
            P[p] += F[p] * P[p - 1]
        E[lo:hi] = P[pos, case]
        c0 = c1
    return E


def _jump_candidates(s: SampledInput, cols: np.ndarray) -> np.ndarray:
    """The samples ``q > 0`` where ``u+`` and ``u-`` may differ (see :func:`_impulses`)."""
    if s.jumps is not None:  # the builder's candidates
        return np.unique(s.jumps[s.jumps > 0])
    jumps = np.zeros(s.plus.shape[1], bool)
    for c in cols:  # exact: u+ - u- is zero exactly where u+ == u- (finite values)
        jumps |= s.plus[c] != s.minus[c]
    jumps[0] = False  # u-_0 is never used
    return np.flatnonzero(jumps)


def _pairs(rows_input: np.ndarray, first: np.ndarray, count: np.ndarray):
    """Every (row, case) pair of rows of inputs (``rows_input``: each row's input) and the cases
    of each input (input ``k``: cases ``first[k] .. first[k] + count[k] - 1``)."""
    rep = count[rows_input]
    row = np.repeat(np.arange(rows_input.size), rep)
    within = np.arange(row.size) - np.repeat(np.cumsum(rep) - rep, rep)
    return row, first[rows_input][row] + within


def _events(t, inputs, sp, sys_of, inp_of, cols, x0, K, Q, L, changes):
    """Every event of every case, flat: case, sample ``q``, modal impulse ``eps`` (n), the
    constant part of the steps ``K . Delta`` and, a row an input, ``u+`` before each block.

    The impulses of :func:`sim.block_impulses._impulses` (the value at ``q = 0``, the jumps on
    the grid, the cut intervals as the exact forcing minus the plain hold's,
    :func:`sim.solver._interior_corrections`) and the steps ``Q . Delta_q``, read from each
    input in a few gathers and computed for all the cases at once.
    """
    N = t.size
    nb = -(-N // L)
    C = cols.size
    lam, cm, gm = sp["lam"], sp["Cm"], sp["Gm"][:, :, cols]
    n_in = len(inputs)
    # The samples each input is read at, flat over the inputs (input k: its own offsets).
    jq = [_jump_candidates(s, cols) for s in inputs]
    ks = [np.unique(s.sub_k) for s in inputs]
    nj = np.array([x.size for x in jq])
    nd = np.array([x.size for x in changes])
    nk = np.array([x.size for x in ks])
    ends = np.arange(L - 1, N, L)[: nb - 1]  # the last sample before each block b >= 1
    plus_at, minus_at = [], []
    for k, s in enumerate(inputs):
        at = cols[:, None] * N
        idx = np.concatenate(([0], jq[k], changes[k], changes[k] - 1, ks[k], ends))
        plus_at.append(np.ascontiguousarray(s.plus).take(at + idx))
        minus_at.append(np.ascontiguousarray(s.minus).take(at + np.concatenate((jq[k], ks[k] + 1))))
    vp = np.concatenate(plus_at, axis=1)  # (C, sum of the sizes)
    vm = np.concatenate(minus_at, axis=1)
    # Where each part of each input sits in vp and vm.
    part = np.stack((np.ones(n_in, np.int64), nj, nd, nd, nk, np.full(n_in, ends.size)), axis=1)
    off = (np.cumsum(part.ravel()) - part.ravel()).reshape(n_in, 6)
    moff = np.cumsum(np.r_[0, nj + nk])[:-1]

    def rows(k_of: np.ndarray, n_of: np.ndarray, o_of: np.ndarray):
        """Flat positions of the parts of sizes n_of at offsets o_of, and the input of each."""
        ri = np.repeat(k_of, n_of)
        pos = np.repeat(o_of - (np.cumsum(n_of) - n_of), n_of) + np.arange(ri.size)
        return ri, pos

    ar = np.arange(n_in)
    before = np.zeros((n_in, nb, C))  # zero before block 0: u+_0 is the step at q = 0
    before[:, 1:] = (
        vp[:, (off[:, 5, None] + np.arange(ends.size)).ravel()]
        .reshape(C, n_in, ends.size)
        .transpose(1, 2, 0)
    )
    first = np.searchsorted(inp_of, ar)
    count = np.diff(np.r_[first, inp_of.size])
    jcat = np.concatenate(jq)
    dcat = np.concatenate(changes)
    cases, qs, es, kc = [], [], [], []
    # -beta G v at q: u+_0 at 0 and the jumps (u+ - u-) at theirs.
    ri, pos = rows(
        np.repeat(ar, 2),
        np.stack((np.ones(n_in, np.int64), nj), 1).ravel(),
        np.stack((off[:, 0], off[:, 1]), 1).ravel(),
    )
    vals = vp[:, pos]
    qv = np.zeros(pos.size, np.int64)
    isj = np.repeat(
        np.tile([False, True], n_in), np.stack((np.ones(n_in, np.int64), nj), 1).ravel()
    )
    jpos = rows(ar, nj, moff)[1]
    vals[:, isj] -= vm[:, jpos]
    qv[isj] = jcat
    row, case = _pairs(ri, first, count)
    j = sys_of[case]
    es.append(-cm[j] * sp["beta"][j] * np.einsum("rnc,cr->rn", gm[j], vals[:, row]))
    cases.append(case), qs.append(qv[row]), kc.append(np.zeros(case.size))
    # Q Delta at q (u+_0 at 0), and K Delta from q on.
    ri, pos = rows(ar, nd, off[:, 2])
    d = np.concatenate((vp[:, off[:, 0]], vp[:, pos] - vp[:, rows(ar, nd, off[:, 3])[1]]), axis=1)
    ri = np.concatenate((ar, ri))
    qv = np.concatenate((np.zeros(n_in, np.int64), dcat))
    row, case = _pairs(ri, first, count)
    j = sys_of[case]
    es.append(np.einsum("rnc,cr->rn", Q[j], d[:, row]))
    cases.append(case), qs.append(qv[row]), kc.append(np.einsum("rc,cr->r", K[j], d[:, row]))
    if nk.any():
        # The plain hold over each cut interval, removed: -(alpha G u+_k + beta G u-_k+1).
        ri, pos = rows(ar, nk, off[:, 4])
        mpos = rows(ar, nk, moff + nj)[1]
        row, case = _pairs(ri, first, count)
        j = sys_of[case]
        g1 = np.einsum("rnc,cr->rn", gm[j], vp[:, pos][:, row])
        g2 = np.einsum("rnc,cr->rn", gm[j], vm[:, mpos][:, row])
        es.append(-cm[j] * (sp["alpha"][j] * g1 + sp["beta"][j] * g2))
        cases.append(case), qs.append(np.concatenate(ks)[row] + 1), kc.append(np.zeros(case.size))
        # The exact forcing of each sub-interval [a, b] of interval k, decayed to t_k+1.
        sk = np.concatenate([s.sub_k for s in inputs])
        ri = np.repeat(ar, [s.sub_k.size for s in inputs])
        v1 = np.concatenate([s.sub_start[cols] for s in inputs], axis=1)
        v2 = np.concatenate([s.sub_end[cols] for s in inputs], axis=1)
        sa = np.concatenate([s.sub_a for s in inputs])
        sb = np.concatenate([s.sub_b for s in inputs])
        row, case = _pairs(ri, first, count)
        j = sys_of[case]
        hs = (sb - sa)[row][:, None]
        z = lam[j] * hs
        p2 = _phi2(z) * hs
        p1 = _phi1(z) * hs
        g1 = np.einsum("rnc,cr->rn", gm[j], v1[:, row])
        g2 = np.einsum("rnc,cr->rn", gm[j], v2[:, row])
        decay = np.exp(lam[j] * (t[sk + 1] - sb)[row][:, None])
        es.append(cm[j] * decay * ((p1 - p2) * g1 + p2 * g2))
        cases.append(case), qs.append(sk[row] + 1), kc.append(np.zeros(case.size))
    if x0 is not None:  # the initial state, at q = 0
        c = np.arange(sys_of.size)
        es.append(cm[sys_of] * np.einsum("bmk,bk->bm", sp["W"][sys_of], x0))
        cases.append(c), qs.append(np.zeros(c.size, np.int64)), kc.append(np.zeros(c.size))
    return (
        np.concatenate(cases),
        np.concatenate(qs),
        np.concatenate(es),
        np.concatenate(kc),
        before,
    )
