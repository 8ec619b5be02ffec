"""sample_input against its definition, sample by sample and bit for bit (signed zeros too).

Its fast paths (flat segments, a knot on every sample, few knots repeated by runs, no knot
between samples) must give exactly what the general formula gives: the value ``R_j + s_j (t -
T_j)`` on the segment ``j`` of each sample, and at a knot on the grid that knot's own limits.
The reference here evaluates that per sample in plain Python floats (the same IEEE operations).
"""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from elevib.sim.engines.solver import grid_step, grid_tolerance, sample_input, time_grid
from elevib.sim.rails.excitation import PiecewiseLinear


def _reference(u: PiecewiseLinear, t: np.ndarray):
    """plus, minus, slope of every sample from the definition, one sample at a time."""
    T, L, R = u.t.tolist(), u.left.tolist(), u.right.tolist()
    K, n = len(T), len(L)
    h = grid_step(t)
    tol = grid_tolerance(t, h)
    slopes = [[(L[c][k + 1] - R[c][k]) / (T[k + 1] - T[k]) for k in range(K - 1)] for c in range(n)]
    on = {}  # sample -> knot on it (the last one, as an assignment leaves it)
    for k, tk in enumerate(T):
        g = int(np.rint((tk - t[0]) / h))
        if 0 <= g < t.size and abs(tk - t[g]) <= tol:
            on[g] = k
    out = np.zeros((3, n, t.size))
    for i, ti in enumerate(t.tolist()):
        j = min(max(sum(tk <= ti for tk in T) - 1, 0), K - 2)
        for c in range(n):
            v = R[c][j] + slopes[c][j] * (ti - T[j])
            out[:, c, i] = v, v, slopes[c][j]
            if i in on:
                k = on[i]
                out[0, c, i], out[1, c, i] = R[c][k], L[c][k]
                if k + 1 < K:
                    out[2, c, i] = slopes[c][k]
    return out


values = st.sampled_from([0.0, -0.0, 1e-3, -2.5e-3, 0.7])


@settings(max_examples=60, deadline=None)
@given(
    cuts=st.lists(st.integers(1, 59), min_size=0, max_size=8, unique=True),
    off_grid=st.lists(st.floats(0.05, 0.95), min_size=0, max_size=3),
    flat=st.booleans(),
    data=st.data(),
    start=st.sampled_from(["at", "after", "every"]),
)
def test_sampled_input_is_its_definition_bit_for_bit(cuts, off_grid, flat, data, start):
    fs = 10.0
    t = time_grid(6.0, fs)
    knots = sorted(
        {
            0.0,
            6.0,
            *(c / fs for c in cuts),
            *((c + f) / fs for c, f in zip(cuts, off_grid, strict=False)),
        }
    )
    if start == "every":  # a knot on every sample: a smooth rail on its grid
        knots = sorted(set(knots) | set(t.tolist()))
    T = np.array(knots)
    right = np.array([[data.draw(values) for _ in T] for _ in range(4)])
    left = right.copy()
    if flat:  # each segment flat: the left limit at a knot is the right one before it
        left[:, 1:] = right[:, :-1]
    else:
        left = np.array([[data.draw(values) for _ in T] for _ in range(4)])
    right[2:] = 0.0  # two channels of +0.0 (a unilateral rail's other side)
    left[2:] = 0.0
    u = PiecewiseLinear(T, left, right)
    grid = t[1:] if start == "after" else t
    s = sample_input(u, grid)
    ref = _reference(u, grid)
    for name, want in zip(("plus", "minus", "slope"), ref, strict=True):
        got = getattr(s, name)
        assert got.flags.c_contiguous
        assert got.tobytes() == want.tobytes(), name
    between = min(len(cuts), len(off_grid))  # knots between two samples
    assert (s.sub_k.size == 0) == (between == 0)


def test_the_flat_path_is_taken_and_agrees_on_a_stepped_rail():
    from elevib.sim.cases.run import Settings, case_rails
    from elevib.sim.model.params import load_parameters

    s = Settings(duration=4.0, fs=50.0)
    u = case_rails(load_parameters(), "stepped", "symmetrical", 1e-3, s)
    t = time_grid(s.duration, s.fs)
    assert not np.any(u.slopes)  # every segment flat: the path without the products
    got = sample_input(u, t)
    for name, want in zip(("plus", "minus", "slope"), _reference(u, t), strict=True):
        assert getattr(got, name).tobytes() == want.tobytes(), name
