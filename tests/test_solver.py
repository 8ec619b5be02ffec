"""The exact solver against independent integrators, and the properties the physics demands."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import simpson, solve_ivp
from scipy.signal import lsim

from elevib.sim.cases.run import EXCITATIONS, Settings, peak_to_peak, response
from elevib.sim.engines.solver import foh_matrices, sample_input, simulate, time_grid
from elevib.sim.model import kernels as _kernels
from elevib.sim.model.params import load_parameters
from elevib.sim.model.system import LinearSystem
from elevib.sim.rails.excitation import PiecewiseLinear, rail_inputs

DISTRIBUTIONS = ("parallel", "symmetrical", "unilateral")


@pytest.fixture(scope="module")
def params():
    return load_parameters()


def second_order_reference(
    params, u: PiecewiseLinear, t: np.ndarray, outputs=("x", "theta", "x1", "x_ddot")
) -> np.ndarray:
    """Integrate M P'' + R P' + K P = Ku u + Cu u' with DOP853 between the input's knots.

    Independent of the state-space transformation: at a jump of u the roller velocities jump by
    M^-1 Cu du (impulse of the c1 dampers), positions are continuous.
    """
    M, R, K, Ku, Cu = _kernels.linear_matrices(*params.kernel_args())
    Minv = np.linalg.inv(M)
    n = 6
    state = np.zeros(2 * n)
    knots = np.asarray(u.t)
    L, Rt = np.asarray(u.left), np.asarray(u.right)
    out = np.full((len(outputs), t.size), np.nan)

    def accel(P, Pd, uu, ud):
        return Minv @ (Ku @ uu + Cu @ ud - R @ Pd - K @ P)

    def evaluate(X, uu, ud):
        P, Pd = X[:n], X[n:]
        Pdd = accel(P, Pd, uu, ud)
        vals = {"x": P[0], "theta": P[1], "x1": P[2], "x_ddot": Pdd[0], "x1_dot": Pd[2]}
        return [vals[o] for o in outputs]

    for j in range(knots.size - 1):
        a, b = knots[j], knots[j + 1]
        if j > 0:  # jump at knot a
            state[n:] += Minv @ Cu @ (Rt[:, j] - L[:, j])
        slope = (L[:, j + 1] - Rt[:, j]) / (b - a)

        def rhs(tt, X, a=a, j=j, slope=slope):
            uu = Rt[:, j] + slope * (tt - a)
            return np.concatenate((X[n:], accel(X[:n], X[n:], uu, slope)))

        sel = np.flatnonzero((t >= a - 1e-12) & (t < b - 1e-12))
        sol = solve_ivp(
            rhs,
            (a, b),
            state,
            method="DOP853",
            rtol=1e-12,
            atol=1e-16,
            t_eval=t[sel] if sel.size else None,
            dense_output=False,
        )
        if sel.size:
            for i, k in enumerate(sel):
                uu = Rt[:, j] + slope * (t[k] - a)
                out[:, k] = evaluate(sol.y[:, i], uu, slope)
        end = solve_ivp(rhs, (a, b), state, method="DOP853", rtol=1e-12, atol=1e-16)
        state = end.y[:, -1]
    last = t.size - 1
    if np.isnan(out[0, last]):
        out[:, last] = evaluate(state, Rt[:, -1], np.zeros(4))
    return out


def left_limits(u: PiecewiseLinear, times: np.ndarray) -> np.ndarray:
    """Left limits of ``u`` at ``times``: its own left value at its knots, else its value."""
    idx = np.clip(np.searchsorted(u.t, times), 0, u.t.size - 1)
    at_knot = u.t[idx] == times
    return np.where(at_knot[None, :], np.asarray(u.left)[:, idx], u(times))


def rel_err(a, b):
    return np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-300)


CASES = [(e, d) for e in EXCITATIONS for d in DISTRIBUTIONS if d != "symmetrical"]


@pytest.mark.parametrize(("excitation", "distribution"), CASES)
@pytest.mark.parametrize("c1", [0.0, 300.0])
def test_matches_solve_ivp_with_switching_breakpoints(params, excitation, distribution, c1):
    """Exact solver vs DOP853 (rtol 1e-12) integrated knot to knot: 1e-8 relative."""
    p = params.replace(c1=c1)
    fs = 200.0 if excitation != "sinusoidal" else 50.0
    duration = 6.0
    # Off-grid switching: a sampling rate that does not divide the switching instants.
    fs = fs * 1.0137
    u = rail_inputs(excitation, distribution, 1e-3, p, duration, fs)
    t = time_grid(duration, fs)
    outs = ("x", "theta", "x1", "x_ddot")
    ref = second_order_reference(p, u, t, outs)
    sys_ = LinearSystem.from_parameters(p)
    x0 = sys_.state(np.zeros(6), np.zeros(6), np.asarray(u.right)[:, 0])
    got = simulate(sys_, u, t, x0=x0, outputs=outs)
    for i, name in enumerate(outs):
        assert rel_err(got[name], ref[i]) < 1e-8, name


def test_switching_instants_are_not_smeared(params):
    """A stepped rail whose jumps fall between samples: the exact solver agrees with a run on a
    grid that contains the jumps, sampled at common instants."""
    p = params.replace(v0=2.4137)
    u = rail_inputs("stepped", "unilateral", 1e-3, p, 10.0, 1000.0)
    assert sample_input(u, time_grid(10.0, 100.0)).sub_k.size > 0
    coarse = simulate(LinearSystem.from_parameters(p), u, time_grid(10.0, 100.0), outputs="x")
    fine = simulate(LinearSystem.from_parameters(p), u, time_grid(10.0, 1000.0), outputs="x")
    assert rel_err(coarse["x"], fine["x"][::10]) < 1e-9


@pytest.mark.parametrize(("excitation", "distribution"), CASES)
def test_matches_lsim_on_the_same_piecewise_linear_input(params, excitation, distribution):
    """scipy.signal.lsim is exact for the linear interpolation of its samples: give both
    solvers that same input and they agree to 1e-8 relative."""
    fs, duration = 500.0, 8.0
    t = time_grid(duration, fs)
    exact = rail_inputs(excitation, distribution, 1e-3, params, duration, fs)
    samples = sample_input(exact, t).plus
    u = PiecewiseLinear(t, samples, samples)
    sys_ = LinearSystem.from_parameters(params)
    rows = sys_.output_index(("a_h", "x1", "F1"))
    _, y_lsim, _ = lsim((sys_.A, sys_.B, sys_.C[rows], sys_.D[rows]), samples.T, t)
    got = simulate(sys_, u, t, outputs=("a_h", "x1", "F1"))
    # E u' (contact force with c1 = 0) vanishes; lsim has no E term.
    for i in range(3):
        assert rel_err(got.y[i], y_lsim[:, i]) < 1e-8


@pytest.mark.parametrize("excitation", EXCITATIONS)
def test_modal_and_expm_methods_agree(params, excitation):
    p = params.replace(c1=150.0)
    u = rail_inputs(excitation, "parallel", 1e-3, p, 5.0, 400.0)
    t = time_grid(5.0, 397.0)
    sys_ = LinearSystem.from_parameters(p)
    a = simulate(sys_, u, t, method="lapack")
    b = simulate(sys_, u, t, method="expm")
    assert rel_err(a.y, b.y) < 1e-9
    assert rel_err(a.final_state, b.final_state) < 1e-9


def test_engines_agree(params):
    u = rail_inputs("pulsed", "unilateral", 1e-3, params, 10.0, 1000.0)
    t = time_grid(10.0, 1000.0)
    sys_ = LinearSystem.from_parameters(params)
    a = simulate(sys_, u, t, outputs="a_h", method="lapack", final_state=False)
    b = simulate(sys_, u, t, outputs="a_h", method="lfilter", final_state=False)
    c = simulate(sys_, u, t, outputs=("a_h", "x", "x1"), method="lfilter")
    assert rel_err(a.y[0], b.y[0]) < 1e-11
    assert rel_err(a.y[0], c.y[0]) < 1e-11


def test_foh_matrices_match_closed_form():
    """For u constant, x(h) = A^-1 (e^{Ah} - I) B u: Bd0 + Bd1 equals that."""
    from scipy.linalg import expm

    sys_ = LinearSystem.from_parameters(load_parameters())
    h = 3e-3
    Ad, Bd0, Bd1 = foh_matrices(sys_.A, sys_.B, h)
    np.testing.assert_allclose(Ad, expm(sys_.A * h), rtol=1e-12, atol=1e-14)
    ref = np.linalg.solve(sys_.A, (expm(sys_.A * h) - np.eye(12)) @ sys_.B)
    np.testing.assert_allclose(Bd0 + Bd1, ref, rtol=1e-9, atol=1e-14)


@pytest.mark.parametrize("excitation", EXCITATIONS)
def test_symmetrical_distribution_gives_no_cabin_translation(params, excitation):
    r = response(params, excitation, "symmetrical", 1e-3, outputs=("x", "x_ddot", "a_h"))
    one_side = response(params, excitation, "unilateral", 1e-3, outputs=("x", "x_ddot", "a_h"))
    # Zero up to rounding (the modal sums cancel to ~1e-16 of the one-sided response).
    assert np.all(np.max(np.abs(r.y), axis=1) < 1e-12 * np.max(np.abs(one_side.y), axis=1))
    # ... although the rollers move (the rails do act, with opposite signs).
    x1 = response(params, excitation, "symmetrical", 1e-3, outputs="x1")["x1"]
    assert np.max(np.abs(x1)) > 1e-5


@pytest.mark.parametrize("excitation", EXCITATIONS)
def test_parallel_is_twice_unilateral(params, excitation):
    a = response(params, excitation, "parallel", 1e-3, outputs="a_h")["a_h"]
    b = response(params, excitation, "unilateral", 1e-3, outputs="a_h")["a_h"]
    np.testing.assert_allclose(a, 2 * b, rtol=1e-10, atol=1e-12 * np.max(np.abs(a)))


@settings(max_examples=20, deadline=None)
@given(h1=st.floats(0.1, 5.0), h2=st.floats(0.1, 5.0), excitation=st.sampled_from(EXCITATIONS))
def test_response_is_linear_in_amplitude(h1, h2, excitation):
    p = load_parameters()
    s = Settings(duration=4.0, fs=250.0)
    y1 = response(p, excitation, "unilateral", h1 * 1e-3, s)["a_h"]
    y2 = response(p, excitation, "unilateral", h2 * 1e-3, s)["a_h"]
    np.testing.assert_allclose(y1 * h2, y2 * h1, rtol=1e-9, atol=1e-12)


@settings(max_examples=10, deadline=None)
@given(shift=st.floats(0.05, 3.0))
def test_superposition_of_two_rails(shift):
    """Response to u_a + u_b equals the sum of the responses (same knots)."""
    p = load_parameters()
    t = time_grid(4.0, 200.0)
    ua = rail_inputs("stepped", "unilateral", 1e-3, p, 4.0, 200.0)
    ub = rail_inputs("triangular", "parallel", 1e-3, p.replace(v0=shift), 4.0, 200.0)
    knots = np.union1d(ua.t, ub.t)
    both = PiecewiseLinear(
        knots, left_limits(ua, knots) + left_limits(ub, knots), ua(knots) + ub(knots)
    )
    sys_ = LinearSystem.from_parameters(p)
    ya = simulate(sys_, ua, t, outputs="x")["x"]
    yb = simulate(sys_, ub, t, outputs="x")["x"]
    yab = simulate(sys_, both, t, outputs="x")["x"]
    assert rel_err(yab, ya + yb) < 1e-6


def test_energy_balance_with_roller_damping(params):
    """Work done by the rails = change of stored energy + energy dissipated (c1 > 0)."""
    p = params.replace(c1=200.0)
    fs, duration = 4000.0 * 1.0137, 6.0
    u = rail_inputs("triangular", "unilateral", 2e-3, p, duration, fs)
    t = time_grid(duration, fs)
    names = (
        "x",
        "theta",
        "x1",
        "x2",
        "x3",
        "x4",
        "x_dot",
        "theta_dot",
        "x1_dot",
        "x2_dot",
        "x3_dot",
        "x4_dot",
        "F1",
        "F2",
        "F3",
        "F4",
    )
    r = simulate(LinearSystem.from_parameters(p), u, t, outputs=names)
    P, Pd, F = r.y[:6], r.y[6:12], r.y[12:]
    M, R, K, Ku, _ = _kernels.linear_matrices(*p.kernel_args())
    uu = u(t)
    ud = u.rate(t)
    # Stored: T + V, with V including the k1 springs to the moving rails.
    T = 0.5 * np.einsum("in,ij,jn->n", Pd, M, Pd)
    V2 = 0.5 * np.einsum("in,ij,jn->n", P, K, P) - np.einsum("in,ij,jn->n", P, Ku, uu)
    V = V2 + 0.5 * p.k1 * np.sum(uu**2, axis=0)
    power_in = np.sum(F * ud, axis=0)
    dissipated = (
        np.einsum("in,ij,jn->n", Pd, R, Pd)
        - 2 * p.c1 * np.sum(Pd[2:] * ud, axis=0)
        + p.c1 * np.sum(ud**2, axis=0)
    )

    # Simpson's rule; no sample sits on a kink of u (fs below), where the integrand's one-sided
    # values would cost O(h); the roller modes (2 ms) make the trapezoidal rule's error ~1e-3.
    def integral(f):
        return simpson(f, x=t)

    work = integral(power_in - dissipated)
    stored = (T + V)[-1] - (T + V)[0]
    # Measured: 8e-6 (quadrature over the kinks); a missing c1 impulse or a wrong sign is O(0.1).
    assert abs(stored - work) < 5e-5 * integral(np.abs(power_in))


def test_zero_input_from_rest_stays_at_rest(params):
    u = rail_inputs("stepped", "unilateral", 0.0, params, 2.0, 100.0)
    r = simulate(LinearSystem.from_parameters(params), u, time_grid(2.0, 100.0))
    assert np.max(np.abs(r.y)) == 0.0


def test_free_decay_matches_matrix_exponential(params):
    sys_ = LinearSystem.from_parameters(params)
    x0 = np.zeros(12)
    x0[0] = 1e-3
    u = rail_inputs("stepped", "unilateral", 0.0, params, 3.0, 100.0)
    t = time_grid(3.0, 100.0)
    r = simulate(sys_, u, t, x0=x0, outputs="x")
    from scipy.linalg import expm

    want = [(expm(sys_.A * tk) @ x0)[0] for tk in t[::37]]
    np.testing.assert_allclose(r["x"][::37], want, rtol=1e-9, atol=1e-15)


def test_periodic_initial_state_removes_the_transient(params):
    s = Settings(initial_state="periodic", duration=8.0, fs=500.0)
    r = response(params, "sinusoidal", "unilateral", 1e-3, s, outputs="x")
    period = 2 * params.delta_l / params.v0
    n = int(round(period * s.fs))
    np.testing.assert_allclose(r["x"][n : 2 * n], r["x"][:n], rtol=1e-7, atol=1e-12)


def test_peak_to_peak_literal_is_max_minus_min(params):
    s = Settings(duration=6.0)
    a = response(params, "stepped", "unilateral", 1e-3, s)["a_h"]
    assert peak_to_peak(params, "stepped", "unilateral", 1e-3, s) == pytest.approx(
        a.max() - a.min(), rel=1e-10
    )


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"fs": 0}, "fs"),
        ({"duration": -1}, "duration"),
        ({"metric": "rms"}, "metric"),
        ({"initial_state": "warm"}, "initial_state"),
        ({"lead": "left"}, "lead"),
        ({"skip": 50.0}, "skip"),
        ({"duration": 3600.0, "fs": 1e5}, "samples"),
    ],
)
def test_bad_settings(kwargs, match):
    with pytest.raises(ValueError, match=match):
        Settings(**kwargs)


def test_bad_output_name(params):
    with pytest.raises(ValueError, match="output 'nope'"):
        LinearSystem.from_parameters(params).output_index("nope")


def test_no_periodic_state_at_an_undamped_resonance():
    # Issue 25, F8: c1 = c2 = 0 and the sinusoidal rail at the 2.083 Hz cabin mode, v0 = 2
    # delta_l f: I - exp(A T) is singular and no periodic state exists (an error, not 8e12
    # m/s^2).  Detuned by 1 %, the periodic state exists and is the one that repeats.
    from elevib.sim.cases.run import Settings, response
    from elevib.sim.model.modal import undamped_modes

    q = load_parameters().replace(c1=0.0, c2=0.0)
    f0 = undamped_modes(q)[0][0]
    s = Settings(duration=2.0, initial_state="periodic")
    with pytest.raises(ValueError, match="no periodic state exists.*2.083 Hz, harmonic 1"):
        response(q.replace(v0=2 * q.delta_l * f0), "sinusoidal", "unilateral", 1e-3, s)
    r = response(q.replace(v0=2 * q.delta_l * f0 * 1.01), "sinusoidal", "unilateral", 1e-3, s)
    a = r["a_h"]
    period = 1 / (f0 * 1.01)
    assert np.all(np.isfinite(a)) and np.ptp(a) > 0
    # periodic from the first sample: a period later it is the same (linear interpolation of
    # the 1 kHz record between samples: 1e-3 of the range)
    k = np.flatnonzero(r.t + period <= r.t[-1])
    shift = np.interp(r.t[k] + period, r.t, a)
    np.testing.assert_allclose(shift, a[k], atol=1e-3 * np.ptp(a))


def test_cli_refuses_a_periodic_state_that_does_not_exist(tmp_path, capsys):
    from elevib.reports.cli.main import main
    from elevib.sim.model.modal import undamped_modes

    q = load_parameters().replace(c1=0.0, c2=0.0)
    v = float(2 * q.delta_l * undamped_modes(q)[0][0])
    f = tmp_path / "undamped.toml"
    f.write_text("[shoe]\nc1 = 0\nc2 = 0\n")
    argv = ["simulate", "--params", str(f), "--excitation", "sinusoidal", "--velocity", repr(v)]
    assert main([*argv, "--initial-state", "periodic"]) == 2
    out = capsys.readouterr()
    assert out.out == "" and len(out.err.strip().splitlines()) == 1
    assert "no periodic state exists" in out.err
