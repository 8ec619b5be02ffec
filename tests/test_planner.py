"""The case planner's record path (sim.cases.plan.case_batch_responses): rails with their own
distribution, record and start, surveyed rails, several output heights and durations in one
plan, each record against the single-case solver (sim.cases.run.response), and bit for bit
against the engine call that the report's targets wrote by hand before (one call a system and
grid, the cases in order); its one dedup of inputs and start states; its refusals."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from elevib.sim.cases import plan as plan_mod
from elevib.sim.cases.plan import Rail, case_batch_metrics, case_batch_responses, plan_cases
from elevib.sim.cases.run import (
    EXCITATIONS,
    Settings,
    case_inputs,
    case_system,
    initial_state,
    response,
)
from elevib.sim.engines.dispatch import Batch, responses
from elevib.sim.engines.solver import time_grid
from elevib.sim.limits import LimitError
from elevib.sim.model.params import load_parameters

ROOT = Path(__file__).resolve().parents[1]
P = load_parameters()
S = Settings(duration=2.0, fs=500.0)
#: Relative to the largest |a| of the single case: the batched recurrences (lfilter) against
#: the single-case solver (lapack) differ by rounding only (tests/test_engines.py: ~1e-11).
REL = 1e-9
#: [m/s^2]: a record that cancels to rounding (the symmetrical distribution at the centroid,
#: ~5e-15 m/s^2 of noise) is held to this instead.
ATOL = 1e-15

#: A pool of (excitation, distribution, settings changes) rails.
RAILS = (
    ("stepped", "unilateral", {}),
    ("stepped", "unilateral", {"initial_state": "static"}),
    ("pulsed", "parallel", {}),
    ("sinusoidal", "unilateral", {"initial_state": "periodic"}),
    ("triangular", "unilateral", {"lead": "bottom"}),
    ("stepped", "unilateral", {"period": 2 * P.delta_l}),
    ("stepped", "symmetrical", {"duration": 1.5}),
    ("stepped", "unilateral", {"initial_state": "periodic"}),  # rail period 4 s > the record
)
HEIGHTS = (0.0, -P.l2, P.l1)


def _want(ex: str, dist: str, sh: Settings, height: float) -> np.ndarray:
    return response(P, ex, dist, 1e-3, sh.replace(height=height), final_state=False).y[0]


def _close(got: np.ndarray, want: np.ndarray) -> None:
    assert got.shape == want.shape
    assert np.max(np.abs(got - want)) <= REL * np.max(np.abs(want)) + ATOL


def _plan(cases: list[tuple[int, int]]):
    """The plan of ``cases`` [(height index, rail index of RAILS)]: a system a height, a rail
    a case (repeats included: the planner finds them)."""
    systems = [case_system(P, S.replace(height=h)) for h in HEIGHTS]
    rails = [Rail(P, RAILS[k][0], 1e-3, RAILS[k][1], S.replace(**RAILS[k][2])) for _, k in cases]
    return plan_cases(systems, rails, [j for j, _ in cases], range(len(cases)))


def test_every_record_is_its_single_case_response():
    """Heights, starts (rest, static, periodic), distributions, lead, period and two durations
    in one plan: each record is sim.cases.run.response of that case alone."""
    cases = [(j, k) for k in range(len(RAILS)) for j in (0, 1)] + [(2, 3), (2, 0)]
    ys = case_batch_responses(_plan(cases))
    assert len(ys) == len(cases)
    for (j, k), y in zip(cases, ys, strict=True):
        ex, dist, ch = RAILS[k]
        _close(y, _want(ex, dist, S.replace(**ch), HEIGHTS[j]))
        assert y.size == time_grid(ch.get("duration", S.duration), S.fs).size


def test_the_records_are_the_hand_written_engine_calls_bit_for_bit():
    """What compute_hypotheses and compute_contact did by hand before the planner: each
    (model) rail built once, each start by initial_state, the cases of one system in one
    responses() call in case order.  The planner's records are those, bit for bit."""
    k1s = [P.k1, 0.5 * P.k1]
    runs = [(P.k1, 1e-3), (0.5 * P.k1, 1e-3), (P.k1, 0.2e-3)]
    cases = [(i, ex) for i in range(len(runs)) for ex in EXCITATIONS]
    systems = [case_system(P.replace(k1=k), S) for k in k1s]
    plan = plan_cases(
        systems,
        [Rail(P, ex, runs[i][1]) for i, ex in cases],
        [k1s.index(runs[i][0]) for i, _ in cases],
        range(len(cases)),
        "unilateral",
        S,
    )
    got = case_batch_responses(plan)
    t = time_grid(S.duration, S.fs)
    built = {(ex, h): case_inputs(P, ex, "unilateral", h, S) for _, h in runs for ex in EXCITATIONS}
    for j, k1 in enumerate(k1s):
        idx = [c for c, (i, _) in enumerate(cases) if runs[i][0] == k1]
        keys = [(cases[c][1], runs[cases[c][0]][1]) for c in idx]
        x0 = [initial_state(systems[j], built[key][0], P, key[0], S) for key in keys]
        y = responses(Batch.of(systems[j], [built[key][1] for key in keys], t, x0=np.array(x0)))
        for c, row in zip(idx, y, strict=True):
            assert np.array_equal(got[c], row), cases[c]
    # and each is the single-case solver's
    for c in (0, 5, 11):
        i, ex = cases[c]
        q = P.replace(k1=runs[i][0])
        _close(got[c], response(q, ex, "unilateral", runs[i][1], S, final_state=False).y[0])


def test_one_dedup_of_inputs_and_start_states(monkeypatch):
    """Rails that read the same inputs are built once: rest and static on one rail share them; a
    periodic start whose rail period is longer than the record needs a longer rail; a start is
    computed once for systems that differ in their output height only."""
    cases = [(0, 0), (1, 0), (2, 0), (0, 1), (1, 1), (0, 3), (1, 3), (0, 2), (2, 7)]
    plan = _plan(cases)
    # rails 0 and 1 (rest, static of one stepped rail) one input; 3 (periodic sinusoid), 2
    # (pulsed, parallel) and 7 (stepped, periodic: its rails cover one 4 s period) their own
    assert plan.input_of.tolist() == [0, 0, 0, 0, 0, 1, 1, 2, 3]
    assert plan.start_of.tolist() == [0, 0, 0, 1, 1, 2, 2, 3, 4]
    built, started = [], []
    real_inputs, real_start = plan_mod.case_inputs, plan_mod.initial_state

    def count_inputs(*a, **k):
        built.append(a[1])
        return real_inputs(*a, **k)

    def count_start(*a, **k):
        started.append(a[3])
        return real_start(*a, **k)

    monkeypatch.setattr(plan_mod, "case_inputs", count_inputs)
    monkeypatch.setattr(plan_mod, "initial_state", count_start)
    ys = case_batch_responses(plan)
    assert sorted(built) == ["pulsed", "sinusoidal", "stepped", "stepped"]
    assert len(started) == 5  # one a distinct start, whatever the height
    for (j, k), y in zip(cases, ys, strict=True):
        ex, dist, ch = RAILS[k]
        _close(y, _want(ex, dist, S.replace(**ch), HEIGHTS[j]))


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    st.lists(
        st.tuples(st.integers(0, len(HEIGHTS) - 1), st.integers(0, len(RAILS) - 1)),
        min_size=1,
        max_size=6,
    )
)
def test_any_layout_gives_each_case_its_own_record(cases):
    """Whatever the cases and their order (repeats, heights, durations mixed), each record is
    that case's single-case response: the grouping is the planner's, never the numbers."""
    ys = case_batch_responses(_plan(cases))
    for (j, k), y in zip(cases, ys, strict=True):
        ex, dist, ch = RAILS[k]
        _close(y, _want(ex, dist, S.replace(**ch), HEIGHTS[j]))


def test_surveyed_rails_are_the_single_case_response():
    """Rail.surveyed: the example's surveyed rails at two speeds, from rest at the centroid and
    from static equilibrium at the floor, one input a speed for both readings."""
    from elevib.sim.rails.survey import load_rails_table, survey_case_inputs

    example = ROOT / "examples" / "surveyed_elevator.toml"
    p, rails = load_parameters(example), load_rails_table(example)
    s = Settings(duration=1.0, fs=500.0)
    floor = s.replace(height=-p.l2, initial_state="static")
    systems = [case_system(p, s), case_system(p, floor)]
    cars = [p.replace(v0=v) for v in (0.8 * p.v0, p.v0)]
    runs = [Rail.surveyed(q, rails, sh) for sh in (s, floor) for q in cars]
    plan = plan_cases(systems, runs, [0, 0, 1, 1], range(4))
    assert plan.input_of.tolist() == [0, 1, 0, 1]
    ys = case_batch_responses(plan)
    for c, (q, sh) in enumerate((q, sh) for sh in (s, floor) for q in cars):
        want = response(q, settings=sh, inputs=survey_case_inputs(rails, q, sh)).y[0]
        _close(ys[c], want)


def test_the_metrics_path_is_unchanged_by_the_dedup():
    """case_batch_metrics with a rail given twice (one input built for both) gives each case
    its own metric; rails with settings of their own are refused there."""
    from elevib.sim.cases.run import peak_to_peak

    systems = [case_system(P.replace(k2=k), S) for k in (6e4, 1.5e5)]
    rails = [Rail(P, "stepped", 1e-3), Rail(P, "stepped", 1e-3), Rail(P, "pulsed", 1e-3)]
    plan = plan_cases(systems, rails, [0, 1, 0, 1], [0, 1, 2, 2], "unilateral", S)
    assert plan.input_of.tolist() == [0, 0, 1]
    got = case_batch_metrics(plan)
    want = [
        peak_to_peak(P.replace(k2=k), ex, "unilateral", 1e-3, S)
        for k, ex in ((6e4, "stepped"), (1.5e5, "stepped"), (6e4, "pulsed"), (1.5e5, "pulsed"))
    ]
    np.testing.assert_allclose(got, want, rtol=1e-9, atol=0)
    own = plan_cases(
        systems,
        [Rail(P, "stepped", 1e-3, settings=S.replace(duration=1.0))],
        [0],
        [0],
        "unilateral",
        S,
    )
    with pytest.raises(ValueError, match="case_batch_responses"):
        case_batch_metrics(own)


def test_the_planner_refuses_before_building(monkeypatch):
    sys_ = case_system(P, S)
    with pytest.raises(ValueError, match="rail_of: indices"):
        plan_cases([sys_], [Rail(P, "stepped", 1e-3)], [0], [1], "unilateral", S)
    with pytest.raises(ValueError, match="needs the study's"):
        plan_cases([sys_], [Rail(P, "stepped", 1e-3)], [0], [0])
    with pytest.raises(ValueError, match="distribution"):
        plan_cases([sys_], [Rail(P, "stepped", 1e-3, "diagonal", S)], [0], [0])
    monkeypatch.setattr(plan_mod, "MEMORY_BUDGET", 10_000)
    plan = plan_cases([sys_], [Rail(P, "stepped", 1e-3)] * 3, [0] * 3, range(3), "unilateral", S)
    with pytest.raises(LimitError, match="3 full responses: .* over the budget"):
        case_batch_responses(plan)
