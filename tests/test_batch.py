"""The batched engine gives the single-case solver's numbers (1e-9), case by case."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from elevib.sim.cases.run import EXCITATIONS, Settings, case_inputs, case_system, initial_state
from elevib.sim.engines.batch import Basis, modal_plan, simulate_batch
from elevib.sim.engines.dispatch import Batch, responses
from elevib.sim.engines.solver import sample_input, simulate, time_grid
from elevib.sim.model.params import load_parameters

S = Settings(duration=3.0, fs=400.0)
T = time_grid(S.duration, S.fs)
P = load_parameters()


def _case(p, excitation, distribution, amp, state, settings=S):
    s = settings.replace(initial_state=state)
    sys_ = case_system(p, s)
    u, sampled = case_inputs(p, excitation, distribution, amp, s)
    return sys_, sampled, initial_state(sys_, u, p, excitation, s)


def _single(sys_, sampled, x0, output="a_h"):
    return simulate(sys_, sampled, T, x0=x0, outputs=output, final_state=False).y[0]


case = st.tuples(
    st.floats(1.5, 6.0),  # v0: knots fall between samples for most values
    st.floats(60.0, 200.0),  # k2 [N/mm]
    st.floats(500.0, 3000.0),  # c2
    st.floats(2.8, 5.0),  # L
    st.sampled_from(EXCITATIONS),
    st.sampled_from(["parallel", "symmetrical", "unilateral"]),
    st.floats(0.1, 3.0),  # H [mm]
    st.sampled_from(["rest", "static"]),
)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(cases=st.lists(case, min_size=1, max_size=5), method=st.sampled_from(["lfilter", "lapack"]))
def test_batch_equals_single_cases(cases, method):
    systems, inputs, x0, refs = [], [], [], []
    for v0, k2, c2, L, ex, dist, amp, state in cases:
        p = P.replace(v0=v0, k2=k2 * 1e3, c2=c2).with_spacing(L)
        sys_, sampled, x = _case(p, ex, dist, amp * 1e-3, state)
        systems.append(sys_)
        inputs.append(sampled)
        x0.append(x)
        refs.append(_single(sys_, sampled, x))
    batch = Batch.of(systems, inputs, T, x0=np.array(x0), method=method)
    got = responses(batch, backend="recurrence")
    for g, r in zip(got, refs, strict=True):
        assert np.max(np.abs(g - r)) <= 1e-9 * np.max(np.abs(r))


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    v0s=st.lists(st.floats(1.5, 6.0), min_size=2, max_size=9),
    output=st.sampled_from(["a_h", "x", "theta", "F1"]),
)
def test_one_system_many_inputs_in_chunks(v0s, output):
    sys_ = case_system(P, S)
    cases = [_case(P.replace(v0=v), "stepped", "parallel", 1e-3, "rest") for v in v0s]
    inputs = [c[1] for c in cases]
    x0 = np.array([c[2] for c in cases])
    got = simulate_batch(sys_, inputs, T, x0=x0, output=output, chunk=3)
    for g, (_, sampled, x) in zip(got, cases, strict=True):
        r = _single(sys_, sampled, x, output)
        assert np.max(np.abs(g - r)) <= 1e-9 * np.max(np.abs(r))


def test_reduce_gives_the_metric_of_each_case():
    sys_ = case_system(P, S)
    cases = [_case(P, ex, "unilateral", 1e-3, "rest") for ex in EXCITATIONS]
    ptp = simulate_batch(
        sys_,
        [c[1] for c in cases],
        T,
        x0=np.array([c[2] for c in cases]),
        reduce=lambda y: y.max(axis=1) - y.min(axis=1),
        chunk=2,
    )
    for g, (_, sampled, x) in zip(ptp, cases, strict=True):
        assert g == pytest.approx(np.ptp(_single(sys_, sampled, x)), rel=1e-9)


@settings(max_examples=10, deadline=None)
@given(coeffs=st.lists(st.floats(-3.0, 3.0), min_size=3, max_size=3))
def test_basis_superposition_equals_the_direct_response(coeffs):
    # Three rails (stepped, pulsed, triangular) combined: the combined input simulated directly
    # must equal the combination of the three basis responses ("rest" is linear in u).
    from elevib.sim.rails.excitation import PiecewiseLinear

    sys_ = case_system(P, S)
    rails = [case_inputs(P, ex, "unilateral", 1e-3, S)[0] for ex in ("stepped", "pulsed")]
    rails.append(case_inputs(P.replace(v0=3.1), "triangular", "parallel", 1e-3, S)[0])
    sampled = [sample_input(u, T) for u in rails]
    x0 = np.array([initial_state(sys_, u, P, "stepped", S) for u in rails])
    basis = Basis.build(sys_, sampled, T, x0=x0)
    knots = np.unique(np.concatenate([u.t for u in rails]))
    combo = PiecewiseLinear(
        knots,
        sum(c * u(knots - 1e-12) for c, u in zip(coeffs, rails, strict=True)),
        sum(c * u(knots) for c, u in zip(coeffs, rails, strict=True)),
    )
    direct = simulate(
        sys_,
        combo,
        T,
        x0=initial_state(sys_, combo, P, "stepped", S),
        outputs="a_h",
        final_state=False,
    ).y[0]
    got = basis.responses(np.array([coeffs]))[0]
    scale = np.max(np.abs(direct)) + 1e-300
    assert np.max(np.abs(got - direct)) <= 1e-9 * scale
    assert basis.peak_to_peak(np.array([coeffs]))[0] == pytest.approx(np.ptp(direct), rel=1e-9)


def test_plan_drops_invisible_modes_and_checks_the_step():
    sys_ = case_system(P, S)
    plan = modal_plan(sys_, 1.0 / S.fs, "x")
    assert plan.n_modes < sys_.modal.lam.size  # the antiphase roller modes do not move x
    with pytest.raises(ValueError, match="step"):
        simulate_batch(plan, [], time_grid(1.0, 100.0))
    with pytest.raises(ValueError, match="x0 must have shape"):
        simulate_batch(plan, [case_inputs(P, "stepped", "parallel", 1e-3, S)[1]], T, x0=[0.0])


@pytest.mark.parametrize("layout", ["one system object repeated", "one input, several objects"])
def test_block_engine_one_input_same_system_repeated(layout):
    # Cases that share both the input and the very same system object (shared input and shared
    # system at once) against the single-case solver.
    from elevib.sim.engines.responses import block_responses

    p, s = load_parameters(), Settings(duration=1.0, fs=500.0)
    t = time_grid(1.0, 500.0)
    _, u = case_inputs(p, "stepped", "unilateral", 1e-3, s)
    sys_ = case_system(p, s)
    other = case_system(p.replace(k2=1.2e5), s)
    systems = [sys_, sys_, sys_] if layout.startswith("one system") else [sys_, other, sys_]
    y = block_responses(systems, u, t)
    for row, sy in zip(y, systems, strict=True):
        ref = simulate(sy, u, t, outputs="a_h").y[0]
        assert np.max(np.abs(row - ref)) <= 1e-9 * np.max(np.abs(ref))


@pytest.mark.parametrize("method", ["lfilter", "lapack"])
def test_a_nearly_defective_system_runs_case_by_case(method):
    # k2 = 100 N/mm with c2 = 2000 N s/m: eigenvector condition ~1e11, too close to defective
    # for the modal method; the batch gives the single-case solver's ("expm") responses.
    from elevib.sim.engines.solver import MAX_MODAL_CONDITION

    p = P.replace(k2=1e5, c2=2000.0, v0=2.0)
    sys_, sampled, x0 = _case(p, "sinusoidal", "parallel", 1e-3, "rest")
    assert sys_.modal.condition > MAX_MODAL_CONDITION
    want = _single(sys_, sampled, x0)
    batch = Batch.of([sys_, sys_], [sampled, sampled.scaled(2.0)], T, method=method)
    y = responses(batch, backend="recurrence")
    np.testing.assert_allclose(y[0], want, rtol=0, atol=1e-12 * abs(want).max())
    np.testing.assert_allclose(y[1], 2 * want, rtol=0, atol=2e-12 * abs(want).max())
