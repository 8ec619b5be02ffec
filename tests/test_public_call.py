"""The public call keeps what it built (sim.cases.run's caches): the numbers are those of the
path that builds everything again, bit for bit, and what is kept cannot be written to."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from elevib.sim.cases.run import (
    Settings,
    case_inputs,
    case_system,
    clear_case_caches,
    initial_state,
    response,
)
from elevib.sim.engines.solver import simulate, time_grid
from elevib.sim.model.params import load_parameters

P = load_parameters()


def _built_again(p, excitation, distribution, amplitude, s, outputs="a_h", method="lapack"):
    """The case as it was run before anything was kept: every piece built for this call."""
    system = case_system(p, s)
    u, sampled = case_inputs(p, excitation, distribution, amplitude, s)
    x0 = initial_state(system, u, p, excitation, s)
    t = time_grid(s.duration, s.fs)
    return simulate(system, sampled, t, x0=x0, outputs=outputs, method=method)


@settings(max_examples=12, deadline=None)
@given(
    excitation=st.sampled_from(["sinusoidal", "triangular", "stepped", "pulsed"]),
    distribution=st.sampled_from(["parallel", "symmetrical", "unilateral"]),
    amplitude=st.floats(0.0, 5e-3),
    k2=st.floats(6e4, 1.5e5),
    start=st.sampled_from(["rest", "static", "periodic"]),
    method=st.sampled_from(["lapack", "lfilter"]),
)
def test_kept_pieces_give_the_numbers_of_the_pieces_built_again(
    excitation, distribution, amplitude, k2, start, method
):
    p = P.replace(k2=k2)
    s = Settings(duration=3.0, initial_state=start, height=-1.0)
    clear_case_caches()
    first = response(p, excitation, distribution, amplitude, s, outputs=None, method=method)
    again = response(p, excitation, distribution, amplitude, s, outputs=None, method=method)
    ref = _built_again(p, excitation, distribution, amplitude, s, outputs=None, method=method)
    for r in (first, again):
        assert np.array_equal(r.y, ref.y)
        assert np.array_equal(r.final_state, ref.final_state)
        assert r.names == ref.names


def test_a_kept_system_serves_another_case_of_the_same_car():
    s = Settings(duration=2.0)
    clear_case_caches()
    a = response(P, "stepped", "unilateral", 1e-3, s)
    b = response(P, "pulsed", "parallel", 2e-3, s)  # the system is kept, the rails are new
    assert np.array_equal(b.y, _built_again(P, "pulsed", "parallel", 2e-3, s).y)
    assert not np.array_equal(a.y, b.y)


def test_what_is_kept_is_read_only():
    from elevib.sim.cases import run

    s = Settings(duration=2.0)
    clear_case_caches()
    response(P, "stepped", "unilateral", 1e-3, s)
    system, _ = run._system_of(tuple(P.kernel_args()), s.height, s.fs)
    u, sampled = run._inputs_of(P, "stepped", "unilateral", 1e-3, s)
    for a in (system.A, system.B, system.C, u.t, u.left, sampled.plus, sampled.slope):
        with pytest.raises(ValueError):
            a[..., 0] = 1.0


def test_a_height_off_the_cabin_is_refused_before_anything_is_kept():
    with pytest.raises(ValueError, match="height"):
        response(P, settings=Settings(duration=2.0, height=P.l1 + 0.5))


def test_a_parameter_set_that_cannot_key_a_cache_is_built_each_time():
    import dataclasses

    @dataclasses.dataclass(frozen=True, eq=False)
    class Unhashable:  # duck-typed parameters: every field of Table 1, no hash
        p: object

        def __getattr__(self, name):
            return getattr(self.p, name)

        __hash__ = None  # type: ignore[assignment]

    s = Settings(duration=2.0)
    got = response(Unhashable(P), "pulsed", "symmetrical", 1e-3, s)
    assert np.array_equal(got.y, _built_again(P, "pulsed", "symmetrical", 1e-3, s).y)
