"""Every engine against an extended-precision truth (tests/mp_truth.py: the engines' own
first-order-hold discretisation, computed in mpmath at 30 digits from the same float64 system
and input), and the rounding bound that tests/test_engines.py holds the engines to, proved
here on named cases rather than assumed.

Measured over 82 cases (these and 60 drawn as the conformance test draws them; 1000 samples;
error / range of the truth, over the 72 whose range is not itself rounding, as the cabin's on
symmetrical rails is): ``method="expm"`` is the closest to the truth everywhere (2e-16 ..
4e-12, median 6e-15); the modal engines share the error of the float64 eigen-decomposition
(block 9e-16 .. 2e-10, median 7e-14), which grows with the cancellation ratio (modal parts /
range, up to about 2000 from the periodic start); the solver's real second-order recurrence
(exact and recurrence backends, 9e-16 .. 3e-10, median 1.4e-13) adds about ``1 / sin(h
omega)`` of the slow modes to it, growing with N for undamped shoes and as fs rises.  76 % of
those cases are within 1e-12 by every recurrence, 81 % by the block engine, 92 % by expm.
"""

import mpmath as mp
import numpy as np
import pytest
from mp_truth import rounding_bound, truth

from elevib.sim.cases.run import Settings, case_inputs, case_system, initial_state
from elevib.sim.engines.dispatch import BACKENDS, Batch, responses
from elevib.sim.engines.solver import simulate, time_grid
from elevib.sim.model.params import load_parameters

P = load_parameters()
S = Settings(duration=2.5, fs=400.0)
T = time_grid(S.duration, S.fs)
#: Where float64 resolves the issue's 1e-12 of the range: measured on the Table 1 cases from
#: rest below, every engine within 1.3e-13 of the truth (their bounds are 3e-12 .. 1.1e-11,
#: so this is a measurement, asserted, not a consequence of the bound).
RESOLVED = 1e-12


def _case(v0, k2, c2, ex, dist, state, output):
    p = P.replace(v0=v0, k2=k2, c2=c2)
    s = S.replace(initial_state=state)
    sys_ = case_system(p, s)
    u, sampled = case_inputs(p, ex, dist, 1e-3, s)
    return sys_, sampled, initial_state(sys_, u, p, ex, s), output


def _engines(sys_, u, x0, output) -> dict[str, np.ndarray]:
    """Every engine's response of the case: each backend by each recurrence method, the
    block engine's extremes path, and the solver's state-space method."""
    out = {}
    for method in ("lapack", "lfilter"):
        b = Batch.of(sys_, u, T, x0=x0[None], output=output, method=method)
        for name in BACKENDS:
            out[f"{name}/{method}"] = responses(b, backend=name)[0]
    out["expm"] = simulate(sys_, u, T, x0=x0, outputs=output, method="expm").y[0]
    return out


def _extremes(sys_, u, x0, output) -> np.ndarray:
    """The block engine's extremes path (its own arithmetic): (max, min) over the record."""
    b = Batch.of(sys_, u, T, x0=x0[None], output=output, extremes=0)
    return responses(b, backend="block")[0]


TABLE1_FROM_REST = [
    (P.v0, P.k2, P.c2, ex, "unilateral", "rest", "a_h")
    for ex in ("sinusoidal", "triangular", "stepped", "pulsed")
]
NAMED = [
    # Table 1 from the periodic start: cancellation ratio about 35.
    (P.v0, P.k2, P.c2, "sinusoidal", "unilateral", "periodic", "a_h"),
    # The worst case test_engines names: ratio about 1000, errors near 5e-11 of the range.
    (0.76, 5.8e5, 2213.0, "sinusoidal", "unilateral", "periodic", "a_h"),
    (0.76, 5.8e5, 2213.0, "sinusoidal", "parallel", "periodic", "theta_ddot"),
    # Undamped shoes: rounding that does not decay (the N / sin(h omega) of the recurrence).
    (P.v0, P.k2, 0.0, "sinusoidal", "unilateral", "periodic", "a_h"),
    # Knots between samples (cut intervals), a shoe force.
    (6.0, 3e5, 800.0, "stepped", "parallel", "static", "F4"),
    # Symmetrical rails: the cabin's turn is zero but for rounding (range ~ 1e-16 of its parts).
    (0.76, 5.8e5, 2213.0, "sinusoidal", "symmetrical", "periodic", "theta_ddot"),
]


@pytest.mark.parametrize("args", TABLE1_FROM_REST + NAMED)
def test_every_engine_is_within_the_rounding_bound_of_the_truth(args):
    """|engine - truth| <= rounding_bound for every engine; on the Table 1 cases from rest also
    within :data:`RESOLVED` of the truth's range; and the bound is not vacuous there (under
    1e-10 of the range) nor on the cases that do not cancel (under 1e-7)."""
    sys_, u, x0, output = _case(*args)
    y = truth(sys_, u, T, x0, output)
    span = np.ptp(y)
    bound = rounding_bound(sys_, u, T, x0, output)
    for name, got in _engines(sys_, u, x0, output).items():
        err = float(np.max(np.abs(got - y)))
        assert err <= bound, (name, err / span, bound / span)
        if args in TABLE1_FROM_REST:
            assert err <= RESOLVED * span, (name, err / span)
    ext = np.abs(_extremes(sys_, u, x0, output) - (y.max(), y.min()))
    assert np.max(ext) <= bound, ("block extremes", np.max(ext) / span)
    if args in TABLE1_FROM_REST:
        assert bound <= 1e-10 * span
    elif args[4] != "symmetrical":
        assert bound <= 1e-7 * span


def test_the_truth_does_not_depend_on_its_digits():
    """The reference at 30 digits equals the reference at 45 to the rounding of its float64
    result (a case with knots between samples: the split intervals too)."""
    import mp_truth

    sys_, u, x0, output = _case(*NAMED[4])
    assert u.sub_k.size > 0
    dps = mp.mp.dps
    y = truth(sys_, u, T, x0, output)
    old = mp_truth.DPS
    try:
        mp_truth.DPS = 45
        y45 = truth(sys_, u, T, x0, output)
    finally:
        mp_truth.DPS = old
    assert np.max(np.abs(y45 - y)) <= 2 * np.spacing(np.max(np.abs(y)))
    assert mp.mp.dps == dps  # the caller's working precision is restored
