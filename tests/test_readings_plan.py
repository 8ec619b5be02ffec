"""The report's two readings per mm (reports.results.readings) on the case planner
(sim.cases.plan): bit for bit against the loops they replace (kept here as the reference: the
cars x rail models written by hand, the rails cached by the car's speed and shoe positions, one
engine call), within 1e-9 of the single-case solver, the planner's dedup of rails read from
the car (no other field of Parameters moves a rail), its chunks counted by distinct inputs, its
``reduce`` and the given-profile rails (a straight ramp over each step)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from elevib.reports.data.sweep_ranges import DISTRIBUTION, H_REF, WARMUP_S
from elevib.reports.results import readings as rd
from elevib.sim.cases import plan as plan_mod
from elevib.sim.cases.plan import Rail, case_batch_metrics, plan_cases, rail_car
from elevib.sim.cases.run import (
    case_inputs,
    case_metrics,
    case_system,
    initial_state,
    response,
    start_states,
    temporal_period,
)
from elevib.sim.cases.settings import Settings
from elevib.sim.engines.dispatch import Batch, responses
from elevib.sim.engines.solver import sample_input, time_grid
from elevib.sim.model.params import Parameters, load_parameters
from elevib.sim.rails.envelope import envelope_length, finite_rise
from elevib.sim.rails.excitation import EXCITATIONS, make_profile, rail_inputs
from elevib.sim.readings import metrics as mt
from elevib.sim.readings import weighting as wt

P = load_parameters()
#: A short record (the readings' arithmetic does not depend on its length).
S = Settings(duration=3.0, fs=500.0)
#: Cars that share rails (stiffness, damping, mass), one with rails of its own (the spacing),
#: two at one car's parameters (another height): the grouping of the report's sensitivity.
CARS = [
    P,
    P.replace(k1=P.k1 * 1.3),
    P.with_spacing(P.L * 1.05),
    P.replace(c2=P.c2 * 0.7, J=P.J * 1.1),
    P,
]
#: Relative to the largest value: the batched block engine against the single-case solver.
REL = 1e-9


# ---- the reference: the loops readings.py wrote by hand before the planner ------------------


def _old_default_rails():
    made: dict = {}

    def rails(p: Parameters, ex: str, sh: Settings):
        key = (ex, p.v0, p.delta_l, p.l1, p.l2, sh)
        if key not in made:
            made[key] = case_inputs(p, ex, DISTRIBUTION, H_REF, sh)
        return made[key]

    return rails


def _old_shaped_rails(shape, amplitude: float = H_REF):
    made: dict = {}

    def rails(p: Parameters, ex: str, sh: Settings):
        if ex not in ("stepped", "pulsed"):
            return case_inputs(p, ex, DISTRIBUTION, amplitude, sh)
        key = (ex, p.v0, p.delta_l, p.l1, p.l2, p.r0, sh)
        if key not in made:
            prof = shape(make_profile(ex, amplitude, p.delta_l, sh.period), p)
            t_input = sh.duration
            if sh.initial_state == "periodic":
                t_input = max(t_input, temporal_period(p, ex, sh))
            u = rail_inputs(
                "user", DISTRIBUTION, None, p, t_input, sh.fs, profile=prof, lead=sh.lead
            )
            made[key] = u, sample_input(u, time_grid(sh.duration, sh.fs))
        return made[key]

    return rails


def _old_literal(ps, s, heights=None, rails=None, amplitude=H_REF):
    heights = [s.height] * len(ps) if heights is None else list(heights)
    rails = rails or _old_default_rails()
    systems = rd._systems(ps, heights, s)
    t = time_grid(s.duration, s.fs)
    sys_all, inputs, x0 = [], [], []
    for ex in EXCITATIONS:
        for p, sy in zip(ps, systems, strict=True):
            u, sampled = rails(p, ex, s)
            sys_all.append(sy)
            inputs.append(sampled)
            x0.append(start_states([sy], np.asarray(u.right)[:, 0], s)[0])
    m = case_metrics(sys_all, inputs, t, np.array(x0), s)
    return np.asarray(m).reshape(len(EXCITATIONS), len(ps)) / (amplitude * 1e3)


def _old_instrument(ps, s, heights=None, rails=None, amplitude=H_REF, excitations=EXCITATIONS):
    heights = [-p.l2 for p in ps] if heights is None else list(heights)
    sh = s.replace(initial_state="periodic", duration=s.duration + WARMUP_S)
    rails = rails or _old_default_rails()
    systems = rd._systems(ps, heights, sh)
    t = time_grid(sh.duration, sh.fs)
    sys_all, inputs, x0 = [], [], []
    for ex in excitations:
        for p, sy in zip(ps, systems, strict=True):
            u, sampled = rails(p, ex, sh)
            sys_all.append(sy)
            inputs.append(sampled)
            x0.append(initial_state(sy, u, p, ex, sh))
    n0 = int(round(WARMUP_S * s.fs))
    batch = Batch.of(sys_all, inputs, t, x0=np.array(x0))
    m = responses(batch, reduce=rd._instrument_reduce(n0, s.fs))
    return np.asarray(m).reshape(len(excitations), len(ps), 2) / (amplitude * 1e3)


# ---- bit for bit against the reference -------------------------------------------------------


@pytest.mark.parametrize("n", [1, 2, 5])
def test_literal_bit_for_bit(n: int) -> None:
    ps = CARS[:n]
    heights = [0.0, 0.3 * P.l1, 0.0, -0.2 * P.l2, 0.4 * P.l1][:n]
    got = rd.literal_per_mm(ps, S, heights)
    want = _old_literal(ps, S, heights)
    assert got.shape == (len(EXCITATIONS), n)
    assert np.array_equal(got, want)


@pytest.mark.parametrize("n", [1, 2, 5])
def test_instrument_bit_for_bit(n: int) -> None:
    ps = CARS[:n]
    heights = [-q.l2 for q in ps[:-1]] + [-P.l2 + 0.05 * P.l2] if n > 1 else None
    got = rd.instrument_per_mm(ps, S, heights)
    want = _old_instrument(ps, S, heights)
    assert got.shape == (len(EXCITATIONS), n, 2)
    assert np.array_equal(got, want)


def test_instrument_one_model_bit_for_bit() -> None:
    ps = [P.replace(v0=v) for v in (1.5, 2.0, 2.5)]  # a sweep: a rail of its own each
    got = rd.instrument_per_mm(ps, S, excitations=("stepped",))
    assert np.array_equal(got, _old_instrument(ps, S, excitations=("stepped",)))


def test_envelope_settings_are_the_shaped_rails_bit_for_bit() -> None:
    """The roller's envelope (what compute_sensitivity's finite-rise fixed point passed as a
    rails function) is the planner's rail of the settings' ``rise = "envelope"``."""
    h = 2.5e-3
    env = _old_shaped_rails(lambda prof, q: finite_rise(prof, radius=q.r0), h)
    se = S.replace(rise="envelope")
    for old, new in ((_old_literal, rd.literal_per_mm), (_old_instrument, rd.instrument_per_mm)):
        assert np.array_equal(new([P], se, amplitude=h), old([P], S, rails=env, amplitude=h))


def test_ramp_profile_rails_bit_for_bit() -> None:
    """A straight ramp over each step: a rail of a given profile (:attr:`Rail.profile`)."""
    c = envelope_length(P.r0, H_REF)
    old = _old_shaped_rails(lambda prof, q: finite_rise(prof, length=c))

    def new(p: Parameters, ex: str) -> Rail:
        if ex not in ("stepped", "pulsed"):
            return Rail(p, ex, H_REF)
        return Rail(p, ex, H_REF, profile=finite_rise(make_profile(ex, H_REF, p.delta_l), length=c))

    got = rd.limit_amplitudes([P], S, rails=new)
    lit, ins = rd.literal_per_mm([P], S, rails=new), rd.instrument_per_mm([P], S, rails=new)
    assert np.array_equal(lit, _old_literal([P], S, rails=old))
    assert np.array_equal(ins, _old_instrument([P], S, rails=old))
    # the ramp moves the stepped rails' limits, not the others'
    base = rd.limit_amplitudes([P], S)
    for reading in ("literal", "instrument"):
        for m in ("sinusoidal", "triangular"):
            assert got[reading][0][m] == base[reading][0][m]
        assert got["literal"][0]["stepped"] != base["literal"][0]["stepped"]


# ---- against the single-case solver ----------------------------------------------------------


def test_literal_against_single_case_solver() -> None:
    ps, heights = CARS[:3], [0.0, 0.3 * P.l1, -0.2 * P.l2]
    got = rd.literal_per_mm(ps, S, heights)
    for k, ex in enumerate(EXCITATIONS):
        for j, (p, h) in enumerate(zip(ps, heights, strict=True)):
            y = response(p, ex, DISTRIBUTION, H_REF, S.replace(height=h), final_state=False).y[0]
            want = (y.max() - y.min()) / (H_REF * 1e3)
            assert abs(got[k, j] - want) <= REL * want


def test_instrument_against_single_case_solver() -> None:
    ps = CARS[:3]
    got = rd.instrument_per_mm(ps, S)
    sh = S.replace(initial_state="periodic", duration=S.duration + WARMUP_S)
    n0 = int(round(WARMUP_S * S.fs))
    for k, ex in enumerate(EXCITATIONS):
        for j, p in enumerate(ps):
            y = response(p, ex, DISTRIBUTION, H_REF, sh.replace(height=-p.l2), final_state=False)
            w = wt.apply(y.y[0], S.fs, wt.WD)[n0:]
            pp = mt.adjacent_peak_to_peak(w)
            want = np.array([np.max(pp), mt.a95_from_peak_to_peak(pp)]) / (H_REF * 1e3)
            assert np.all(np.abs(got[k, j] - want) <= REL * want)


# ---- the planner's dedup reads the car as its rails do ---------------------------------------

#: The fields of Parameters that rail_car does not read, with a factor that keeps them valid.
NOT_READ = {
    f.name: 1.1
    for f in dataclasses.fields(Parameters)
    if f.name not in ("v0", "delta_l", "l1", "l2", "r0")
}


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    field=st.sampled_from(sorted(NOT_READ)),
    ex=st.sampled_from(EXCITATIONS),
    sh=st.sampled_from(
        [
            S,
            S.replace(initial_state="periodic"),
            S.replace(rise="envelope"),
            S.replace(lead="bottom"),
        ]
    ),
)
def test_other_fields_do_not_move_the_rails(field: str, ex: str, sh: Settings) -> None:
    """A field rail_car leaves out does not change a rail's numbers: the planner may share it."""
    try:
        q = P.replace(**{field: getattr(P, field) * NOT_READ[field]})
    except ValueError:  # a field whose change breaks a cross-field check
        q = P.replace(**{field: getattr(P, field) / NOT_READ[field]})
    assert rail_car(q, ex, sh) == rail_car(P, ex, sh)
    (u1, s1), (u2, s2) = (case_inputs(x, ex, DISTRIBUTION, H_REF, sh) for x in (P, q))
    assert np.array_equal(u1.t, u2.t) and np.array_equal(u1.right, u2.right)
    for f in dataclasses.fields(s1):
        a, b = getattr(s1, f.name), getattr(s2, f.name)
        assert np.array_equal(a, b) if isinstance(a, np.ndarray) else a == b


def test_r0_is_read_by_the_envelope_only() -> None:
    q = P.replace(r0=P.r0 * 1.2)
    assert rail_car(q, "stepped", S) == rail_car(P, "stepped", S)
    se = S.replace(rise="envelope")
    assert rail_car(q, "stepped", se) != rail_car(P, "stepped", se)
    assert rail_car(q, "sinusoidal", se) == rail_car(P, "sinusoidal", se)
    a = case_inputs(P, "stepped", DISTRIBUTION, H_REF, se)[0]
    b = case_inputs(q, "stepped", DISTRIBUTION, H_REF, se)[0]
    assert not (a.t.shape == b.t.shape and np.array_equal(a.t, b.t))


def test_cars_that_differ_off_the_rails_share_one_input() -> None:
    ps = [P, P.replace(k2=P.k2 * 2), P.with_spacing(P.L * 1.1), P.replace(J=P.J * 0.9)]
    systems = [case_system(p, S) for p in ps]
    rails = [Rail(p, "stepped", H_REF) for p in ps]
    plan = plan_cases(systems, rails, range(4), range(4), DISTRIBUTION, S)
    assert plan.input_of.tolist() == [0, 0, 1, 0]
    m = case_batch_metrics(plan)
    for p, got in zip(ps, m, strict=True):
        y = response(p, "stepped", DISTRIBUTION, H_REF, S, final_state=False).y[0]
        assert abs(got - (y.max() - y.min())) <= REL * got


def test_chunks_count_distinct_inputs(monkeypatch) -> None:
    """A chunk holds ``step`` distinct inputs, however many rails share them: the 25 cars x 4
    models of the tyre scan run in one call (100 rails, 4 inputs)."""
    assert plan_mod._chunks([0, 1, 2, 3], np.array([0, 1, 2, 3]), 3) == [[0, 1, 2], [3]]
    assert plan_mod._chunks([0, 1, 2, 3, 4], np.array([0, 0, 1, 0, 2]), 2) == [[0, 1, 2, 3], [4]]
    assert plan_mod._chunks([0, 1, 2], np.array([0, 1, 0]), 1) == [[0], [1], [2]]
    calls = []
    real = plan_mod.case_metrics

    def counting(systems, *args, **kw):
        calls.append(len(systems))
        return real(systems, *args, **kw)

    monkeypatch.setattr(plan_mod, "case_metrics", counting)
    ps = [P.replace(k1=P.k1 * f) for f in np.linspace(0.5, 2.0, 25)]
    rd.literal_per_mm(ps, S.replace(duration=1.0))
    assert calls == [100]
    calls.clear()
    ps = [P.replace(v0=v) for v in (1.5, 2.0, 2.5)]
    sys_ = [case_system(p, S) for p in ps]
    plan = plan_cases(
        sys_, [Rail(p, "stepped", H_REF) for p in ps], range(3), range(3), "unilateral", S
    )
    one = plan_mod.rail_bytes(case_inputs(ps[0], "stepped", "unilateral", H_REF, S)[1])
    m = case_batch_metrics(plan, budget=2 * one)  # two distinct rails a chunk
    assert calls == [2, 1]
    assert np.array_equal(m, case_batch_metrics(plan))


# ---- the planner's reduce --------------------------------------------------------------------


def test_reduce_rows_in_case_order() -> None:
    ps = [P, P.replace(k2=P.k2 * 1.5)]
    systems = [case_system(p, S) for p in ps]
    rails = [Rail(P, ex, H_REF) for ex in ("stepped", "pulsed", "triangular")]
    cases = ([1, 0, 1, 0], [0, 0, 2, 1])  # not a product: one call a rail

    def reduce(y):
        return np.stack((y.max(axis=1), y.min(axis=1), y[:, -1]), axis=1)

    plan = plan_cases(systems, rails, *cases, DISTRIBUTION, S)
    assert not plan.product
    got = case_batch_metrics(plan, reduce=reduce)
    assert got.shape == (4, 3)
    lit = case_batch_metrics(plan)
    assert np.allclose(got[:, 0] - got[:, 1], lit, rtol=1e-12, atol=0)
    for c, (j, k) in enumerate(zip(*cases, strict=True)):
        y = response(ps[j], rails[k].excitation, DISTRIBUTION, H_REF, S, final_state=False).y[0]
        want = np.array([y.max(), y.min(), y[-1]])
        assert np.all(np.abs(got[c] - want) <= REL * np.abs(y).max())


def test_profile_rail_refusals() -> None:
    sy = [case_system(P, S)]
    bad_period = finite_rise(make_profile("stepped", H_REF, 2 * P.delta_l), length=1e-3)
    with pytest.raises(ValueError, match="period"):
        plan_cases(sy, [Rail(P, "stepped", H_REF, profile=bad_period)], [0], [0], DISTRIBUTION, S)
    fine = finite_rise(make_profile("stepped", H_REF, P.delta_l), length=1e-3)
    plan = plan_cases(sy, [Rail(P, "stepped", H_REF, profile=fine)], [0], [0], DISTRIBUTION, S)
    assert plan.input_of.tolist() == [0]
    with pytest.raises(ValueError, match="PeriodicPiecewiseLinear"):
        plan_cases(sy, [Rail(P, "sinusoidal", H_REF, profile=fine)], [0], [0], DISTRIBUTION, S)
