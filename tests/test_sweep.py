"""Sweeps stream the same numbers as one case at a time, whatever they reuse between points."""

import numpy as np
import pytest

from elevib.sim.cases.run import Settings, peak_to_peak
from elevib.sim.model.params import load_parameters
from elevib.sim.studies.sweep import VARIABLES, sweep, sweep_array

S = Settings(duration=6.0, fs=500.0)


@pytest.fixture(scope="module")
def p():
    return load_parameters()


@pytest.mark.parametrize(
    ("variable", "values", "apply"),
    [
        ("amplitude", [0.5, 2.0], lambda p, v: (p, v * 1e-3)),
        ("k2", [60.0, 120.0], lambda p, v: (p.replace(k2=v * 1e3), 1e-3)),
        ("load", [0.0, 1500.0], lambda p, v: (p.with_load(v), 1e-3)),
        ("velocity", [3.0, 4.5], lambda p, v: (p.replace(v0=v), 1e-3)),
        ("spacing", [3.3, 4.7], lambda p, v: (p.with_spacing(v), 1e-3)),
    ],
)
@pytest.mark.parametrize("excitation", ["sinusoidal", "triangular", "stepped", "pulsed"])
@pytest.mark.parametrize("initial_state", ["rest", "periodic"])
def test_sweep_equals_single_cases(p, variable, values, apply, excitation, initial_state):
    s = S.replace(initial_state=initial_state)
    got = sweep_array(variable, values, excitation=excitation, params=p, settings=s)
    for v, g in zip(values, got, strict=True):
        pv, amp = apply(p, v)
        assert g == pytest.approx(peak_to_peak(pv, excitation, "unilateral", amp, s), rel=1e-9)


def test_sweep_streams_and_reports_progress(p):
    seen = []
    it = sweep("k2", [60, 90, 120], params=p, settings=S, progress=seen.append)
    first = next(it)
    assert first.value == pytest.approx(60.0, rel=1e-12) and seen == [1]
    rest = list(it)
    assert [pt.value for pt in rest] == [90, 120] and seen == [1, 2, 3]


def test_unknown_variable(p):
    with pytest.raises(ValueError, match="variable = 'mass'"):
        list(sweep("mass", [1.0], params=p))


def test_variables_documented():
    assert set(VARIABLES) == {"amplitude", "velocity", "load", "spacing", "k2"}
    assert all(v.doc and v.unit for v in VARIABLES.values())


def test_metric_is_linear_in_amplitude_sweep(p):
    v = sweep_array("amplitude", [1.0, 2.0, 3.5], excitation="stepped", params=p, settings=S)
    np.testing.assert_allclose(v / np.array([1.0, 2.0, 3.5]), v[0], rtol=1e-10)


def test_repeated_sweep_reuses_systems_and_still_warns(p):
    # Fig. 14 sweeps k2 once per rail model: the second sweep takes the first one's systems
    # (sim.studies.sweep._LAST_SYSTEMS) and must give its own numbers and the same warnings.
    from elevib.sim.cases.run import ResolutionWarning

    s = Settings(duration=2.0, fs=100.0)  # under-resolves the roller modes: warns
    k2 = [70.0, 110.0]
    with pytest.warns(ResolutionWarning):
        a = sweep_array("k2", k2, excitation="stepped", params=p, settings=s)
    with pytest.warns(ResolutionWarning):
        b = sweep_array("k2", k2, excitation="triangular", params=p, settings=s)
    for v, x, y in zip(k2, a, b, strict=True):
        q = p.replace(k2=v * 1e3)
        with pytest.warns(ResolutionWarning):
            assert x == pytest.approx(peak_to_peak(q, "stepped", "unilateral", 1e-3, s), rel=1e-9)
            assert y == pytest.approx(
                peak_to_peak(q, "triangular", "unilateral", 1e-3, s), rel=1e-9
            )


@pytest.mark.parametrize(
    ("variable", "values"),
    [
        ("velocity", [0.5, 3.3, 6.0]),
        ("k2", [6e4, 1.5e5]),
        ("load", [0.0, 2000.0]),
        ("spacing", [0.5, 5.0, 9.0]),
    ],
)
def test_variants_equal_validated_parameters(p, variable, values):
    from elevib.sim.studies.sweep import _variants, apply_variable

    got = _variants(p, variable, values)
    assert got == [apply_variable(p, variable, v) for v in values]  # dataclass equality


@pytest.mark.parametrize(("variable", "value"), [("k2", -1.0), ("velocity", 0.0), ("load", 3e3)])
def test_variants_refuse_what_parameters_refuse(p, variable, value):
    from elevib.sim.model.params import ParameterError
    from elevib.sim.studies.sweep import _variants, apply_variable

    with pytest.raises(ParameterError) as ref:
        apply_variable(p, variable, value)
    with pytest.raises(ParameterError, match=str(ref.value).split(":")[0]):
        _variants(p, variable, [1.0 if variable == "load" else 1e5, value])


@pytest.mark.parametrize(
    ("variable", "values"),
    [("k2", [60.0, 95.0, 150.0]), ("load", [0.0, 900.0]), ("velocity", [3.0, 4.5])],
)
@pytest.mark.parametrize("initial_state", ["static", "periodic"])
def test_sweep_arrays_equal_one_sweep_a_model(p, variable, values, initial_state):
    """Several rail models over the same values (k2 and load: one cross call of the block
    engine) give each model's sweep_array (to 1e-12)."""
    from elevib.sim.cases.run import EXCITATIONS
    from elevib.sim.studies.sweep import sweep_arrays

    s = S.replace(initial_state=initial_state)
    got = sweep_arrays(variable, values, EXCITATIONS, params=p, settings=s)
    assert got.shape == (len(EXCITATIONS), len(values))
    for ex, row in zip(EXCITATIONS, got, strict=True):
        want = sweep_array(variable, values, excitation=ex, params=p, settings=s)
        np.testing.assert_allclose(row, want, rtol=1e-12, atol=0.0)
    with pytest.raises(ValueError, match="excitation = 'wavy'"):
        sweep_arrays(variable, values, ["stepped", "wavy"], params=p, settings=s)


def test_amplitude_sweep_equals_its_scaled_responses_exactly(p):
    """The literal metric of an amplitude sweep comes from the unit response's max and min: for
    a scaled record, rounding is monotone, so the max and min of ``c y`` are ``c`` times those of
    ``y``, bit for bit (checked on the recurrence engine's record); the sweep takes them from the
    block engine, equal to the recurrence to rounding."""
    from elevib.sim.cases.run import case_inputs, case_system, initial_state, metric_rows
    from elevib.sim.engines.batch import Basis
    from elevib.sim.engines.solver import time_grid

    values = [0.3, 1.0, 2.7, 3.5]
    for ex in ("sinusoidal", "stepped"):
        got = sweep_array("amplitude", values, excitation=ex, params=p, settings=S)
        system = case_system(p, S)
        u, sampled = case_inputs(p, ex, "unilateral", 1.0, S)
        x0 = initial_state(system, u, p, ex, S)
        t = time_grid(S.duration, S.fs)
        basis = Basis.build(system, [sampled], t, x0=x0[None, :], method="lapack")
        c = np.array(values) * 1e-3
        want = basis.reduce(c[:, None], lambda y: metric_rows(y, S))
        y = basis.y[0]
        np.testing.assert_array_equal(want, c * y.max() - c * y.min())  # exact, see above
        np.testing.assert_allclose(got, want, rtol=1e-11, atol=0)


@pytest.mark.parametrize("initial_state", ["rest", "static"])
def test_start_states_equal_start_state_each(p, initial_state):
    """The stacked start states are start_state of each system, bit for bit."""
    from elevib.sim.cases.run import case_systems, start_state, start_states

    s = S.replace(initial_state=initial_state)
    systems = case_systems([p.replace(k2=k) for k in (6e4, 9e4, 1.4e5)], s)
    u0 = np.array([[1e-3, -2e-3, 0.0, 0.0], [0.0, 5e-4, 1e-3, 0.0], [1e-3, 1e-3, 1e-3, 1e-3]])
    want = np.array([start_state(sy, u, s) for sy, u in zip(systems, u0, strict=True)])
    np.testing.assert_array_equal(start_states(systems, u0, s), want)
    with pytest.raises(ValueError, match="needs the whole rail input"):
        start_states(systems, u0, s.replace(initial_state="periodic"))
