"""The nonlinear limit amplitudes of the report (reports/data/compute_contact.py `_limits`).

The limit is read off the curves' own records, interpolated in the amplitude, instead of one
more simulation per rail model; a simulation is added only where the bracket's upper end lifts
off.  Checked against roots found by Brent's method on direct simulations (a tighter tolerance,
one case at a time), and the interpolation against records whose dependence on the amplitude is
known exactly.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from elevib.reports.data import compute_contact as cc
from elevib.sim.cases.run import Settings, metric
from elevib.sim.contact import hertz as hz
from elevib.sim.contact.contact_stepper import simulate_many
from elevib.sim.engines.solver import time_grid
from elevib.sim.model.params import load_parameters
from elevib.sim.readings.metrics import LIMIT

P = load_parameters(None)
#: 1 s holds the largest peaks of all four rails at every amplitude of the curves (the second
#: joint of the stepped rail is at 2.0 s), and the sinusoid's bracket ends past lift-off.
S = Settings(duration=1.0)


@pytest.fixture(scope="module")
def limits():
    calls: list = []
    orig = cc._simulate

    def spy(p, s, cases, keep=(), records=None):
        calls.append(list(cases))
        return orig(p, s, cases, keep, records)

    mp = pytest.MonkeyPatch()
    mp.setattr(cc, "_simulate", spy)
    try:
        out = {ex: v for st in cc._stacks() for ex, v in cc._stack_task((P, S, st, {})).items()}
    finally:
        mp.undo()
    return out, calls


def direct_root(ex: str, lo: float, hi: float) -> float:
    """The amplitude [mm] where the metric of a direct simulation is LIMIT (rtol 1e-9)."""
    sysm = hz.HertzSystem.from_parameters(P)
    t = time_grid(S.duration, S.fs)

    def g(h_mm: float) -> float:
        rail = hz.Rail.build(P, ex, cc.DISTRIBUTION, h_mm * 1e-3, S.duration)
        return metric(simulate_many(sysm, [rail], t, rtol=1e-9)[0].a_h, S) - LIMIT

    return brentq(g, lo, hi, xtol=1e-10, rtol=1e-12)


@pytest.mark.parametrize("ex", ["pulsed", "stepped", "sinusoidal", "triangular"])
def test_limit_amplitudes_are_roots_of_direct_simulations(limits, ex):
    out, _ = limits
    lim = out[ex]["limit_mm"]
    root = direct_root(ex, 0.99 * lim, 1.01 * lim)
    assert abs(lim / root - 1.0) < 1e-5  # module doc: <= 4e-6 measured on Table 1, 20 s


def test_only_a_bracket_past_lift_off_costs_a_simulation(limits):
    out, calls = limits
    by = out["sinusoidal"]["by"]
    assert sum(by[1.5]["liftoffs"]) > 0 and sum(by[1.0]["liftoffs"]) == 0  # the bracket
    # the two stacks, then the sinusoid's one more case and nothing else
    assert [len(c) for c in calls] == [18, 18, 1]
    assert calls[2][0][0] == "sinusoidal" and 1.0 < calls[2][0][1] < 1.5


def test_interpolated_root_is_exact_for_records_polynomial_in_the_amplitude():
    # a_h(t; H) = H g(t) + H^3 q(t): a stencil of 5 reproduces it exactly, so the root is that
    # of the exact family (found here by Brent's method on the family itself).
    t = np.linspace(0.0, 1.0, 1001)
    g, q = np.sin(7 * t) + 0.3 * np.cos(23 * t), 0.05 * np.cos(5 * t + 1)
    rec = {h: h * g + h**3 * q for h in (0.01, 0.25, 0.5, 1.0, 1.5)}
    rec[0.0] = np.zeros_like(t)
    s = Settings(duration=1.0)

    def exact(h):
        return metric(h * g + h**3 * q, s) - LIMIT

    want = brentq(exact, 0.01, 1.5, xtol=1e-14)
    lo = max(h for h in rec if exact(h) < 0)
    hi = min(h for h in rec if exact(h) > 0)
    got = cc._interpolated_root(s, rec, lo, hi)
    assert got == pytest.approx(want, rel=1e-10)
    # no sign change of the interpolant on the interval: no root
    assert cc._interpolated_root(s, rec, 0.0, 0.01) is None
