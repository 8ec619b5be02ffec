"""One engine interface (sim.engines.dispatch): what each backend accepts and refuses, and the
conformance of every backend to the exact solver on random cases."""

from collections.abc import Sequence

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from mp_truth import rounding_bound

from elevib.sim.cases.run import (
    EXCITATIONS,
    Settings,
    case_inputs,
    case_system,
    initial_state,
)
from elevib.sim.engines.batch import modal_plan
from elevib.sim.engines.block import restrict_plan
from elevib.sim.engines.dispatch import BACKENDS, Batch, choose, responses
from elevib.sim.engines.solver import sample_input, simulate, time_grid
from elevib.sim.limits import RANGES
from elevib.sim.model.params import load_parameters

P = load_parameters()
S = Settings(duration=2.5, fs=400.0)
T = time_grid(S.duration, S.fs)
#: What float64 resolves of a response, measured against an mpmath truth of the same
#: discretisation (tests/test_conformance.py, tests/mp_truth.py): every engine is within 1e-12 of
#: the range on the Table 1 cases from rest (at most 1.3e-13), but not on every case: the modal
#: engines inherit the float64 eigen-decomposition's rounding, times the cancellation ratio (modal
#: parts / range: about 1000 at k2 = 580 N/mm, c2 = 2213 N s/m, 0.76 m/s, a sinusoidal rail from
#: the periodic start, where block - truth is 2.6e-11 and exact - truth 3.6e-11), and the
#: solver's real second-order recurrence (exact and recurrence backends) amplifies rounding by
#: about 1 / sin(h omega) of its slow modes, N times over for undamped shoes; expm is the closest
#: to the truth (2.3e-12 there).  So each random case is held to a tolerance of its own
#: (:func:`_tolerances`): twice ``rounding_bound`` (each engine within it of the truth, proved on
#: named cases in tests/test_conformance.py), and never tighter than FLOOR of the range.
FLOOR = 1e-12
#: The tests of other things than the conformance (restricted plans, cross batches, the planner)
#: hold the engines to the spread measured among them before the bound: 5e-11 of the range at
#: most over these 1000 samples, with a margin of two.
TOL = 1e-10


def _in_range(quantity: str, lo: float, hi: float):
    """floats in [lo, hi], which lies inside sim.limits' range of ``quantity``."""
    r = RANGES[quantity]
    assert r.low <= lo and hi <= r.high
    return st.floats(lo, hi)


case = st.tuples(
    _in_range("velocity", 0.5, 8.0),  # v0 [m/s]: knots fall between samples for most values
    _in_range("stiffness", 3e4, 6e5),  # k2 [N/m]
    _in_range("damping", 0.0, 4000.0),  # c2 [N s/m]
    _in_range("spacing", 2.6, 5.5),  # L [m]
    _in_range("load", 0.0, 1500.0),  # passenger load [kg]
    st.sampled_from(EXCITATIONS),
    st.sampled_from(["parallel", "symmetrical", "unilateral"]),
    _in_range("amplitude", 1e-5, 5e-3),  # H [m]
    st.sampled_from(["rest", "static", "periodic"]),
)


def _cases(cases, output):
    systems, inputs, x0 = [], [], []
    for v0, k2, c2, L, load, ex, dist, amp, state in cases:
        p = P.replace(v0=v0, k2=k2, c2=c2).with_spacing(L).with_load(load)
        s = S.replace(initial_state=state)
        sys_ = case_system(p, s)
        u, sampled = case_inputs(p, ex, dist, amp, s)
        systems.append(sys_)
        inputs.append(sampled)
        x0.append(initial_state(sys_, u, p, ex, s))
    return systems, inputs, np.array(x0)


def _exact(systems, inputs, x0, output):
    return np.stack(
        [
            simulate(s, u, T, x0=x, outputs=output, final_state=False).y[0]
            for s, u, x in zip(systems, inputs, x0, strict=True)
        ]
    )


def _worst(got, ref, scale=None):
    """Largest error of a case relative to the range (max - min) of its exact response
    (``scale``: those ranges, when ``ref`` holds something else of the responses)."""
    scale = np.ptp(ref, axis=1) if scale is None else scale
    return float(np.max(np.max(np.abs(got - ref), axis=1) / scale))


def _tolerances(systems, inputs, x0, output, ref):
    """The largest error each case may have against the exact response (absolute, in the
    output's units): ``2 rounding_bound`` (both within the bound of the truth), at least
    ``FLOOR`` of the range."""
    bound = np.array(
        [rounding_bound(s, u, T, x, output) for s, u, x in zip(systems, inputs, x0, strict=True)]
    )
    return np.maximum(FLOOR * np.ptp(ref, axis=1), 2.0 * bound)


def _within(got, ref, tol) -> bool:
    """Every case's largest error within its own tolerance ``tol`` (B,)."""
    return bool(np.all(np.max(np.abs(got - ref), axis=1) <= tol))


OUTPUTS = ["a_h", "x", "theta_ddot", "x3", "F1", "F4"]


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    cases=st.lists(case, min_size=1, max_size=4),
    output=st.sampled_from(OUTPUTS),
    start=st.integers(0, T.size - 1),
)
def test_every_backend_gives_the_exact_responses(cases, output, start):
    """Full responses and extremes of random cases (parameters within sim.limits' ranges, every
    rail model and distribution, from rest and from a steady start) by every backend, each case
    within its own tolerance (:func:`_tolerances`: twice the rounding bound, at least
    :data:`FLOOR` of the range)."""
    systems, inputs, x0 = _cases(cases, output)
    ref = _exact(systems, inputs, x0, output)
    assume(np.all(np.ptp(ref, axis=1) > 0))  # not a response of exact zeros
    tol = _tolerances(systems, inputs, x0, output, ref)
    ext_ref = np.stack((ref[:, start:].max(axis=1), ref[:, start:].min(axis=1)), axis=1)
    full = Batch.of(systems, inputs, T, x0=x0, output=output)
    ext = Batch.of(systems, inputs, T, x0=x0, output=output, extremes=start)
    lapack = Batch.of(systems, inputs, T, x0=x0, output=output, method="lapack")
    for name in BACKENDS:
        for b in (full, lapack):
            assert _within(responses(b, backend=name), ref, tol), name
        got = responses(ext, backend=name)
        assert got.shape == (len(systems), 2)
        assert _within(got, ext_ref, tol), name


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(cars=st.lists(case, min_size=1, max_size=3), rails=st.lists(case, min_size=1, max_size=3))
def test_cross_batches_pair_every_system_with_every_input(cars, rails):
    """cross=True: case k * n_systems + j is system j with input k, for every backend."""
    systems, _, _ = _cases(cars, "a_h")
    _, inputs, _ = _cases([(*c[:6], "unilateral", *c[7:]) for c in rails], "a_h")  # none cancel
    pairs = [(s, u) for u in inputs for s in systems]
    ref = np.stack([simulate(s, u, T, outputs="a_h", final_state=False).y[0] for s, u in pairs])
    assume(np.all(np.ptp(ref, axis=1) > 0))  # not a rail that has not reached the car
    b = Batch.of(systems, inputs, T, cross=True)
    assert b.n_cases == len(pairs)
    for name in BACKENDS:
        assert _worst(responses(b, backend=name), ref) <= TOL, name
    e = Batch.of(systems, inputs, T, cross=True, extremes=3)
    want = np.stack((ref[:, 3:].max(axis=1), ref[:, 3:].min(axis=1)), axis=1)
    for name in BACKENDS:
        assert _worst(responses(e, backend=name), want, np.ptp(ref, axis=1)) <= TOL, name


@pytest.mark.parametrize("ex", EXCITATIONS)
def test_the_table1_cases_from_rest_agree_to_1e12_of_the_range(ex):
    """Where float64 resolves it (tests/test_conformance.py: every engine within 1.3e-13 of the
    truth's range on these cases), every backend by both recurrence methods, full responses and
    extremes, within :data:`FLOOR` of the exact response's range."""
    s = S.replace(initial_state="rest")
    u, sampled = case_inputs(P, ex, "unilateral", 1e-3, s)
    systems, inputs = [case_system(P, s)], [sampled]
    x0 = initial_state(systems[0], u, P, ex, s)[None]
    ref = _exact(systems, inputs, x0, "a_h")
    want = np.stack((ref.max(axis=1), ref.min(axis=1)), axis=1)
    for method in ("lapack", "lfilter"):
        b = Batch.of(systems, inputs, T, x0=x0, method=method)
        e = Batch.of(systems, inputs, T, x0=x0, method=method, extremes=0)
        for name in BACKENDS:
            assert _worst(responses(b, backend=name), ref) <= FLOOR, (name, method)
            assert _worst(responses(e, backend=name), want, np.ptp(ref, axis=1)) <= FLOOR, name


def test_reduce_is_applied_to_chunks_of_responses():
    systems, inputs, x0 = _cases(
        [(2.0, 1e5, 1500.0, 4.0, 0.0, "stepped", "unilateral", 1e-3, "rest")] * 6, "a_h"
    )
    b = Batch.of(systems, inputs, T, x0=x0)
    ref = _exact(systems, inputs, x0, "a_h")
    for name in BACKENDS:
        got = responses(b, reduce=lambda y: y.max(axis=1) - y.min(axis=1), backend=name)
        assert got.shape == (6,)
        assert np.max(np.abs(got - np.ptp(ref, axis=1))) <= TOL * np.ptp(ref).max()


def test_a_nearly_defective_system_takes_the_exact_solvers_expm():
    """k2 = 100 N/mm with c2 = 2000 N s/m: eigenvector condition above the modal limit; every
    backend gives simulate(method="expm")'s numbers (the fallback)."""
    p = P.replace(k2=1e5, c2=2000.0)
    sys_ = case_system(p, S)
    from elevib.sim.engines.solver import MAX_MODAL_CONDITION

    assert not sys_.modal.condition <= MAX_MODAL_CONDITION
    u, sampled = case_inputs(p, "stepped", "unilateral", 1e-3, S)
    x0 = initial_state(sys_, u, p, "stepped", S)
    ref = simulate(sys_, sampled, T, x0=x0, outputs="a_h", method="expm").y
    good = case_system(P, S)
    _, u2 = case_inputs(P, "stepped", "unilateral", 1e-3, S)
    ref2 = simulate(good, u2, T, outputs="a_h").y
    both = np.vstack((ref, ref2))
    b = Batch.of([sys_, good], [sampled, u2], T, x0=np.vstack((x0, np.zeros(12))))
    for name in BACKENDS:
        assert _worst(responses(b, backend=name), both) <= 1e-10, name
    with pytest.raises(ValueError, match="condition"):
        modal_plan(sys_, T[1] - T[0])


def test_what_the_batch_refuses():
    sys_ = case_system(P, S)
    _, u = case_inputs(P, "stepped", "unilateral", 1e-3, S)
    with pytest.raises(ValueError, match="2 systems but 3 inputs"):
        Batch.of([sys_, sys_], [u, u, u], T)
    with pytest.raises(ValueError, match="cross"):
        Batch.of(sys_, [u], T, cross=True)
    with pytest.raises(ValueError, match="x0 must have shape"):
        Batch.of(sys_, [u, u], T, x0=np.zeros((3, 12)))
    with pytest.raises(ValueError, match="extremes"):
        Batch.of(sys_, u, T, extremes=T.size)
    with pytest.raises(ValueError, match="method"):
        Batch.of(sys_, u, T, method="euler")
    with pytest.raises(ValueError, match="uniformly"):
        Batch.of(sys_, u, np.array([0.0, 0.1, 0.3, 0.4]))
    with pytest.raises(ValueError, match="backend"):
        responses(Batch.of(sys_, u, T), backend="lsoda")
    with pytest.raises(ValueError, match="reduce or extremes"):
        responses(Batch.of(sys_, u, T, extremes=0), reduce=lambda y: y)


def test_each_backend_refuses_inputs_of_another_shape():
    sys_ = case_system(P, S)
    _, u = case_inputs(P, "stepped", "unilateral", 1e-3, S)
    t_other = time_grid(S.duration, 2 * S.fs)
    b = Batch.of(sys_, u, t_other)
    for name in BACKENDS:
        with pytest.raises(ValueError):
            responses(b, backend=name)


def test_restricted_plans_run_on_the_modal_engines_and_not_on_the_exact_one():
    """A plan restricted to the live channels (with inputs of those rows) gives the full
    responses on the recurrence and block backends; the exact backend has no system for it."""
    from elevib.sim.rails.excitation import channel_offsets, distribution_signs, make_profile
    from elevib.sim.rails.rail_samples import sample_rails_many

    sys_ = case_system(P, S)
    h = T[1] - T[0]
    signs = distribution_signs("unilateral")
    live = np.flatnonzero(signs != 0.0)
    prof = make_profile("triangular", 1e-3, P.delta_l, S.period)
    args = (np.array([channel_offsets(P, S.lead)]), np.array([P.v0]), signs, S.duration, T)
    full = sample_rails_many(prof, *args)
    part = sample_rails_many(prof, *args, live_only=True)
    ref = simulate(sys_, full[0], T, outputs="a_h").y
    plan = restrict_plan(modal_plan(sys_, h), live)
    for name in ("recurrence", "block"):
        assert _worst(responses(Batch.of(plan, part, T), backend=name), ref) <= TOL, name
    with pytest.raises(ValueError, match="restricted"):
        responses(Batch.of(plan, part, T), backend="exact")


def test_auto_chooses_by_the_batch_alone():
    sys_, other = case_system(P, S), case_system(P.replace(k2=1.2e5), S)
    _, u = case_inputs(P, "stepped", "unilateral", 1e-3, S)
    assert choose(Batch.of(sys_, [u, u], T)) == "recurrence"
    assert choose(Batch.of([sys_, sys_], [u, u], T)) == "recurrence"
    assert choose(Batch.of([sys_, other], u, T)) == "block"
    assert choose(Batch.of(sys_, u, T), reduce=np.ptp) == "block"
    assert choose(Batch.of(sys_, u, T, extremes=0)) == "block"
    assert choose(Batch.of([sys_], [u], T, cross=True)) == "block"


@pytest.mark.parametrize("c2", [0.0, 2.0, 50.0])
@pytest.mark.parametrize("ex", ["stepped", "sinusoidal"])
@pytest.mark.parametrize("state", ["rest", "periodic"])
def test_nearly_undamped_shoes(c2, ex, state):
    """Shoes of (nearly) no damping leave modes whose rounding errors do not decay: there three
    independent discretisations of the same hold, the solver's real second-order recurrence
    (exact and recurrence backends), the block engine's complex carries and the state-space
    matrices of ``method="expm"``, differ by up to 1.4e-11 of the range over these 1000
    samples (measured: 1.36e-11 exact-expm, 1.22e-11 block-expm, sinusoidal rail from the
    periodic start, c2 = 0; 1.2e-12 and less from rest).  Every backend is held to the exact
    one, and the exact one to expm, at :data:`TOL`, the reference's own spread."""
    p = P.replace(c2=c2)
    s = S.replace(initial_state=state)
    sys_ = case_system(p, s)
    u, sampled = case_inputs(p, ex, "unilateral", 1e-3, s)
    x0 = initial_state(sys_, u, p, ex, s)
    ref = simulate(sys_, sampled, T, x0=x0, outputs="a_h").y
    expm = simulate(sys_, sampled, T, x0=x0, outputs="a_h", method="expm").y
    assert _worst(ref, expm) <= TOL
    b = Batch.of(sys_, sampled, T, x0=x0[None])
    for name in BACKENDS:
        assert _worst(responses(b, backend=name), ref) <= TOL, name


@pytest.mark.parametrize("layout", ["product", "per_rail", "per_case"])
def test_the_planner_gives_each_cases_own_metric(layout):
    """sim.cases.plan: every layout of cases (every car on every rail, a rail shared by some
    cars, a rail a case) gives each case the metric of that case alone (peak_to_peak), and a
    small memory budget (a rail a chunk) changes nothing."""
    from elevib.sim.cases.plan import Rail, case_batch_metrics, plan_cases
    from elevib.sim.cases.run import peak_to_peak

    s = S.replace(initial_state="static")
    ks = [6e4, 1e5, 1.5e5]
    cars = [P.replace(k2=k) for k in ks]
    systems = [case_system(p, s) for p in cars]
    rails = [Rail(P.replace(v0=v), ex, 1e-3) for v, ex in ((2.0, "stepped"), (3.1, "triangular"))]
    if layout == "product":
        sys_of, rail_of = [0, 1, 2, 0, 1, 2], [0, 0, 0, 1, 1, 1]
    elif layout == "per_rail":
        sys_of, rail_of = [2, 0, 1, 1], [0, 0, 1, 0]
    else:
        rails = [Rail(P.replace(v0=v), "stepped", 1e-3) for v in (1.5, 2.0, 2.5)]
        sys_of, rail_of = [0, 1, 2], [0, 1, 2]
    plan = plan_cases(systems, rails, sys_of, rail_of, "unilateral", s)
    assert plan.product == (layout == "product")
    want = [
        peak_to_peak(
            cars[j].replace(v0=rails[k].params.v0), rails[k].excitation, "unilateral", 1e-3, s
        )
        for j, k in zip(sys_of, rail_of, strict=True)
    ]
    for budget in (1, 1 << 30):
        got = case_batch_metrics(plan, budget)
        np.testing.assert_allclose(got, want, rtol=1e-9, atol=0)


def test_the_planner_refuses_bad_cases_before_building_anything():
    from elevib.sim.cases.plan import Rail, plan_cases

    sys_ = case_system(P, S)
    with pytest.raises(ValueError, match="one index a case"):
        plan_cases([sys_], [Rail(P, "stepped", 1e-3)], [0, 0], [0], "unilateral", S)
    with pytest.raises(ValueError, match="amplitude"):
        plan_cases([sys_], [Rail(P, "stepped", 1.0)], [0], [0], "unilateral", S)


# ---- weighted batches: the superposition backend, and the others forming each case's input ----


def _formed(us, w):
    """``sum_k w[k] us[k]`` as a PiecewiseLinear on the union of the knots (independent of
    sim.engines.request.combine): each input's one-sided limits at its own knots, its value
    (continuous there) at the others'.  Knots of different inputs closer than 1e-9 of a
    sample step are one knot (``k h`` of one rail, the same time computed otherwise by
    another: else one input's jump would land on the other's knot before its own)."""
    from elevib.sim.rails.excitation import PiecewiseLinear

    tol = 1e-9 * (T[1] - T[0])
    knots = np.unique(np.concatenate([u.t for u in us]))
    knots = knots[np.r_[True, np.diff(knots) > tol]]
    left = np.zeros((us[0].left.shape[0], knots.size))
    right = np.zeros_like(left)
    for c, u in zip(w, us, strict=True):
        at = np.clip(np.searchsorted(u.t, knots), 1, u.t.size - 1)
        at = np.where(np.abs(u.t[at - 1] - knots) < np.abs(u.t[at] - knots), at - 1, at)
        own = np.abs(u.t[at] - knots) <= tol
        lv, rv = u(knots), u(knots)
        lv[:, own] = u.left[:, at[own]]
        rv[:, own] = u.right[:, at[own]]
        left += c * lv
        right += c * rv
    return PiecewiseLinear(knots, left, right)


basis_rail = st.tuples(
    _in_range("velocity", 0.5, 8.0),  # the rail's v0 (the car's stays): knots off the grid
    st.sampled_from(EXCITATIONS),
    st.sampled_from(["parallel", "symmetrical", "unilateral"]),
    _in_range("amplitude", 1e-5, 5e-3),
)


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    car=case,
    rails=st.lists(basis_rail, min_size=1, max_size=4),
    n=st.integers(1, 5),
    seed=st.integers(0, 2**32 - 1),
    output=st.sampled_from(OUTPUTS),
    start=st.integers(0, T.size - 1),
)
def test_weighted_batches_give_the_exact_responses_of_their_formed_inputs(
    car, rails, n, seed, output, start
):
    """A weighted batch (one car, K basis rails with their start states, B random combinations,
    some weights zero) by every backend, full responses and extremes, against the exact solver
    on each case's input formed explicitly (the knots' union), each case within its own
    tolerance by the rule of :func:`_tolerances`: twice the rounding bound of the case formed,
    or its bound plus the weighted sum of its basis rails' bounds when larger (the
    superposition's error is the combination of theirs), at least :data:`FLOOR` of the
    range."""
    v0, k2, c2, L, load, _, _, _, state = car
    p = P.replace(v0=v0, k2=k2, c2=c2).with_spacing(L).with_load(load)
    s = S.replace(initial_state=state)
    sys_ = case_system(p, s)
    us, sampled, x0 = [], [], []
    for v, ex, dist, amp in rails:
        u, su = case_inputs(p.replace(v0=v), ex, dist, amp, s)
        us.append(u)
        sampled.append(su)
        x0.append(initial_state(sys_, u, p.replace(v0=v), ex, s))
    x0 = np.array(x0)
    rng = np.random.default_rng(seed)
    w = rng.normal(size=(n, len(us))) * (rng.random((n, len(us))) < 0.8)
    formed = [sample_input(_formed(us, c), T) for c in w]
    ref = _exact([sys_] * n, formed, w @ x0, output)
    assume(np.all(np.ptp(ref, axis=1) > 0))  # not a response of exact zeros

    def bounds(inputs, starts):
        return np.array(
            [rounding_bound(sys_, u, T, x, output) for u, x in zip(inputs, starts, strict=True)]
        )

    own, parts = bounds(formed, w @ x0), bounds(sampled, x0)
    tol = np.maximum(FLOOR * np.ptp(ref, axis=1), np.maximum(2 * own, own + np.abs(w) @ parts))
    ext_ref = np.stack((ref[:, start:].max(axis=1), ref[:, start:].min(axis=1)), axis=1)
    full = Batch.of(sys_, sampled, T, x0=x0, output=output, weights=w)
    assert choose(full) == "superposition" and full.n_cases == n and full.n_basis == len(us)
    lapack = Batch.of(sys_, sampled, T, x0=x0, output=output, weights=w, method="lapack")
    for name in BACKENDS:
        for b in (full, lapack):
            assert _within(responses(b, backend=name), ref, tol), name
        got = responses(full.weighted(w, extremes=start), backend=name)
        assert got.shape == (n, 2)
        assert _within(got, ext_ref, tol), name


def test_a_weighted_batch_reduces_maps_and_keeps_its_basis():
    """``reduce`` on chunks, a linear map before it (a causal FIR: the superposition backend maps
    the basis, the others each case), and the basis responses computed once for every batch
    made by ``weighted`` from one batch (its inputs read once, K of them)."""
    from scipy.signal import lfilter

    class Counted(Sequence):
        def __init__(self, items):
            self.items, self.reads = items, 0

        def __len__(self):
            return len(self.items)

        def __getitem__(self, i):
            self.reads += 1
            return self.items[i]

    sys_ = case_system(P, S)
    rails = [("stepped", 1e-3), ("pulsed", 2e-3), ("sinusoidal", 1e-3), ("triangular", 3e-3)]
    sampled = [case_inputs(P.replace(v0=2.3), ex, "unilateral", a, S)[1] for ex, a in rails]
    w = np.random.default_rng(3).normal(size=(700, 4))  # more than one reduce chunk
    basis = _exact([sys_] * 4, sampled, np.zeros((4, 12)), "a_h")

    def fir(y):
        return lfilter([0.5, 0.3, 0.2], [1.0], y, axis=-1)

    ptp = lambda y: y.max(axis=1) - y.min(axis=1)  # noqa: E731
    lazy = Counted(sampled)
    base = Batch.of(sys_, lazy, T)
    assert base.inputs is lazy  # kept as given: read a chunk at a time
    for f in (None, fir):
        want = ptp(w @ basis if f is None else fir(w @ basis))
        b = base.weighted(w, linear_map=f)
        got = responses(b, reduce=ptp)
        assert got.shape == (700,)
        assert np.max(np.abs(got - want)) <= TOL * want.max()
        few = Batch.of(sys_, sampled, T, weights=w[:5], linear_map=f)
        for name in ("exact", "recurrence", "block"):  # the others: each case formed
            got = responses(few, ptp, backend=name)
            assert np.max(np.abs(got - want[:5])) <= TOL * want.max(), name
        ext = responses(base.weighted(w[:9], extremes=7, linear_map=f))
        y = (w[:9] @ basis) if f is None else fir(w[:9] @ basis)
        want = np.stack((y[:, 7:].max(axis=1), y[:, 7:].min(axis=1)), axis=1)
        assert np.max(np.abs(ext - want)) <= TOL * np.ptp(y)
    assert lazy.reads == 4  # the four basis inputs once, for every batch over base
    # a batch without weights is its own basis: the superposition backend gives its responses
    np.testing.assert_array_equal(
        responses(Batch.of(sys_, sampled, T), backend="superposition"),
        responses(Batch.of(sys_, sampled, T), backend="recurrence"),
    )
    # every weight zero: the case is at rest
    zero = responses(Batch.of(sys_, sampled, T, weights=np.zeros((2, 4))), backend="exact")
    assert not zero.any()


def test_a_formed_input_is_the_sampled_combination_of_the_rails():
    """sim.engines.request.combine of sampled rails whose knots fall between samples (several
    in one interval, of different rails) is the combined rail sampled (:func:`_formed`, then
    sample_input): the same sub-intervals, the same values to rounding; a rail of weight zero
    adds no knot."""
    from elevib.sim.engines.request import combine

    rails = [
        (2.37, "stepped", "unilateral", 1e-3),
        (3.1, "pulsed", "parallel", 2e-3),
        (1.3, "triangular", "symmetrical", 1e-3),
        (2.37, "sinusoidal", "unilateral", 1e-3),
    ]
    got = [case_inputs(P.replace(v0=v), ex, d, a, S) for v, ex, d, a in rails]
    us, sampled = [g[0] for g in got], [g[1] for g in got]
    assert sum(u.sub_k.size for u in sampled) >= 10  # knots between samples, several rails
    for w in ([0.7, -1.3, 0.4, 2.1], [0.7, -1.3, 0.0, 2.1]):
        a = combine(sampled, np.array(w), T)
        used = [k for k in range(4) if w[k] != 0.0]
        b = sample_input(_formed([us[k] for k in used], [w[k] for k in used]), T)
        np.testing.assert_array_equal(a.sub_k, b.sub_k)
        for name in ("plus", "minus", "slope", "sub_a", "sub_b", "sub_start", "sub_end"):
            x, y = getattr(a, name), getattr(b, name)
            assert np.max(np.abs(x - y), initial=0.0) <= 1e-12 * max(1.0, np.abs(y).max()), name


def test_what_a_weighted_batch_refuses():
    sys_, other = case_system(P, S), case_system(P.replace(k2=1.2e5), S)
    _, u = case_inputs(P, "stepped", "unilateral", 1e-3, S)
    with pytest.raises(ValueError, match=r"weights must have shape \(cases, 2\)"):
        Batch.of(sys_, [u, u], T, weights=np.ones((3, 3)))
    with pytest.raises(ValueError, match=r"weights must have shape"):
        Batch.of(sys_, [u, u], T, weights=np.ones(2))
    with pytest.raises(ValueError, match="finite"):
        Batch.of(sys_, [u, u], T, weights=[[1.0, np.nan]])
    with pytest.raises(ValueError, match="one system"):
        Batch.of([sys_, other], [u, u], T, weights=np.ones((3, 2)))
    with pytest.raises(ValueError, match="cross"):
        Batch.of([sys_], [u], T, cross=True, weights=np.ones((3, 1)))
    with pytest.raises(ValueError, match="cross"):
        Batch.of([sys_, other], [u], T, cross=True).weighted(np.ones((3, 1)))
    with pytest.raises(ValueError, match=r"x0 must have shape \(2, 12\) \(the 2 basis"):
        Batch.of(sys_, [u, u], T, x0=np.zeros((3, 12)), weights=np.ones((3, 2)))
    with pytest.raises(ValueError, match="linear_map"):
        Batch.of(sys_, u, T, weights=np.ones((3, 1)), linear_map="wd")
    with pytest.raises(ValueError, match="extremes"):
        Batch.of(sys_, u, T).weighted(np.ones((3, 1)), extremes=T.size)
    b = Batch.of(sys_, u, T, weights=np.ones((3, 1)), extremes=0)
    assert choose(b) == "superposition" and choose(b.weighted(np.ones((1, 1))), np.ptp) == (
        "superposition"
    )
    with pytest.raises(ValueError, match="reduce or extremes"):
        responses(b, reduce=np.ptp)


def test_the_exact_solver_gives_three_cabin_outputs_without_the_final_state():
    """More than two outputs that do not see every mode (the cabin's, blind to the antiphase
    roller modes), final state not asked for: the general modal path integrates only the
    visible modes and returns each output as its one-output run does (it used to form the final
    state from all modes and fail)."""
    s = S.replace(initial_state="rest")
    sys_ = case_system(P, s)
    _, u = case_inputs(P, "stepped", "unilateral", 1e-3, s)
    names = ("x", "theta", "a_h")
    got = simulate(sys_, u, T, outputs=names, final_state=False)
    assert got.final_state is None
    for name in names:
        one = simulate(sys_, u, T, outputs=name, final_state=False).y[0]
        assert np.max(np.abs(got[name] - one)) <= FLOOR * np.ptp(one), name
