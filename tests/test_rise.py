"""A finite-rise step as a rail option everywhere: ``Settings.rise``, the ``[run] rise`` key and
``--rise`` reach the rails of a single case, of the sweeps (their vectorised rails) and of the
design maps; where the envelope does not apply (surveyed rails, the Hertz contact, the random
rails of a study, the report) it is refused in one line with exit status 2."""

from __future__ import annotations

import json
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from elevib.reports.cli.main import main as elevib
from elevib.sim.cases.run import Settings, case_inputs, check_budget
from elevib.sim.engines.solver import sample_input, time_grid
from elevib.sim.limits import LimitError
from elevib.sim.model.params import ParameterError, load_parameters, load_run_settings
from elevib.sim.rails.envelope import STEPPED_MODELS, finite_rise
from elevib.sim.rails.excitation import DEFAULT_PERIODS, make_profile, rail_inputs
from elevib.sim.studies.maps import design_map
from elevib.sim.studies.sweep import sweep


def envelope_inputs(params, excitation: str, distribution: str, amplitude: float, settings):
    """The rail inputs ``(u, sampled)`` of one case (as :func:`sim.cases.run.case_inputs`) with each
    step and pulse shaped by the roller's envelope (radius ``params.r0``); the sinusoidal and
    triangular rails have no step and are the printed ones.

    Built here from the profile (:func:`finite_rise`) and
    :func:`~elevib.sim.rails.excitation.rail_inputs` directly, whatever ``settings.rise`` says:
    the test's own reference for the rails of ``Settings(rise="envelope")`` (which the rail
    layer builds through :func:`sim.rails.envelope.rail_profile`).
    """
    t_input = settings.duration
    if settings.initial_state == "periodic":
        lam = settings.period or DEFAULT_PERIODS[excitation] * params.delta_l
        t_input = max(t_input, lam / params.v0)
    if excitation in STEPPED_MODELS:
        prof = finite_rise(
            make_profile(excitation, amplitude, params.delta_l, settings.period), radius=params.r0
        )
        u = rail_inputs(
            "user",
            distribution,
            None,
            params,
            t_input,
            settings.fs,
            profile=prof,
            lead=settings.lead,
        )
    else:
        u = rail_inputs(
            excitation,
            distribution,
            amplitude,
            params,
            t_input,
            settings.fs,
            period=settings.period,
            lead=settings.lead,
        )
    return u, sample_input(u, time_grid(settings.duration, settings.fs))


P = load_parameters()
SHORT = Settings(duration=3.0)


@given(
    excitation=st.sampled_from(["stepped", "pulsed", "sinusoidal", "triangular"]),
    distribution=st.sampled_from(["parallel", "symmetrical", "unilateral"]),
    h_mm=st.floats(0.05, 20.0),
    state=st.sampled_from(["rest", "static", "periodic"]),
    lead=st.sampled_from(["top", "bottom"]),
)
@settings(max_examples=25, deadline=None)
def test_envelope_rails_of_a_case_are_envelope_inputs(excitation, distribution, h_mm, state, lead):
    """``case_inputs`` with ``rise="envelope"`` against the reference built directly from the
    envelope (``finite_rise`` + ``rail_inputs``): the same knots and samples at 1e-12."""
    s = SHORT.replace(rise="envelope", initial_state=state, lead=lead)
    u, a = case_inputs(P, excitation, distribution, h_mm * 1e-3, s)
    v, b = envelope_inputs(P, excitation, distribution, h_mm * 1e-3, s)
    np.testing.assert_allclose(np.asarray(u.t), np.asarray(v.t), rtol=0, atol=1e-12)
    for side in ("left", "right"):
        np.testing.assert_allclose(getattr(u, side), getattr(v, side), rtol=0, atol=1e-12 * h_mm)
    np.testing.assert_allclose(a.plus, b.plus, rtol=0, atol=1e-12 * h_mm)
    np.testing.assert_allclose(a.slope, b.slope, rtol=0, atol=1e-9 * h_mm)


def test_the_envelope_changes_only_the_rails_with_steps():
    for ex in ("sinusoidal", "triangular"):
        _, a = case_inputs(P, ex, "unilateral", 1e-3, SHORT)
        _, b = case_inputs(P, ex, "unilateral", 1e-3, SHORT.replace(rise="envelope"))
        assert np.array_equal(a.plus, b.plus)
    for ex in ("stepped", "pulsed"):
        u, _ = case_inputs(P, ex, "unilateral", 1e-3, SHORT)
        w, _ = case_inputs(P, ex, "unilateral", 1e-3, SHORT.replace(rise="envelope"))
        assert np.max(np.abs(np.diff(w.right, axis=1) - np.diff(w.left, axis=1))) < 1e-15
        assert np.max(np.abs(np.asarray(u.right) - np.asarray(u.left))) == pytest.approx(1e-3)


def test_the_knot_budget_counts_the_envelopes_arcs():
    for ex in ("stepped", "pulsed"):
        s = SHORT.replace(rise="envelope")
        u, _ = case_inputs(P, ex, "unilateral", 1e-3, s)
        assert check_budget(P, ex, s)["knots"] >= np.asarray(u.t).size


def _simulate(capsys, *argv) -> float:
    assert elevib(["simulate", *argv, "--duration", "3", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    return out["metric"]["value_m_s2"], out["case"]["rise"]


@pytest.mark.parametrize(
    ("variable", "values", "option", "scale"),
    [
        ("velocity", [2.0, 4.0], "--velocity", 1.0),
        ("amplitude", [0.5, 2.0], "--amplitude-mm", 1.0),
    ],
)
def test_a_sweep_with_the_envelope_is_simulate_rise_envelope(
    capsys, variable, values, option, scale
):
    """Velocity (the vectorised rails of sample_rails_many) and amplitude (each H its own
    envelope, not one unit rail scaled) against ``elevib simulate --rise envelope`` point by
    point; the printed step gives other numbers (by more than 3 %, far above rounding)."""
    for ex in ("stepped", "pulsed"):
        env = list(
            sweep(variable, values, ex, "unilateral", 1e-3, P, SHORT.replace(rise="envelope"))
        )
        step = list(sweep(variable, values, ex, "unilateral", 1e-3, P, SHORT))
        for pe, ps in zip(env, step, strict=True):
            ref, rise = _simulate(
                capsys, "--excitation", ex, option, repr(pe.value * scale), "--rise", "envelope"
            )
            assert rise == "envelope"
            assert pe.metric == pytest.approx(ref, rel=1e-9)
            assert abs(ps.metric - pe.metric) > 0.01 * ps.metric


def test_a_sweep_reads_the_rise_of_the_parameter_file(capsys, tmp_path):
    f = tmp_path / "car.toml"
    f.write_text('[run]\nrise = "envelope"\n')
    assert load_run_settings(f) == {"rise": "envelope"}
    argv = ["sweep", "velocity", "--from", "2", "--to", "3", "--step", "1", "--duration", "3"]
    assert elevib([*argv, "--json", "--params", str(f)]) == 0
    from_file = json.loads(capsys.readouterr().out)
    assert elevib([*argv, "--json", "--rise", "envelope"]) == 0
    from_option = json.loads(capsys.readouterr().out)
    assert elevib([*argv, "--json"]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert from_file == from_option and from_file["rise"] == "envelope"
    assert printed["rise"] == "step"
    for a, b in zip(from_file["points"], printed["points"], strict=True):
        assert abs(a["metric_m_s2"] - b["metric_m_s2"]) > 0.01 * b["metric_m_s2"]
    # the option wins over the file
    assert elevib([*argv, "--json", "--params", str(f), "--rise", "step"]) == 0
    assert json.loads(capsys.readouterr().out) == printed


def test_a_map_with_the_envelope_is_simulate_rise_envelope(capsys):
    xs, ys = np.array([2.0, 4.0]), np.array([1.0, 2.5])
    s = SHORT.replace(rise="envelope")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        env = design_map("velocity", xs, "amplitude", ys, "pulsed", "unilateral", 1e-3, P, s)
        step = design_map("velocity", xs, "amplitude", ys, "pulsed", "unilateral", 1e-3, P, SHORT)
    for i, h in enumerate(ys):
        for j, v in enumerate(xs):
            ref, _ = _simulate(
                capsys,
                "--excitation",
                "pulsed",
                "--velocity",
                repr(float(v)),
                "--amplitude-mm",
                repr(float(h)),
                "--rise",
                "envelope",
            )
            assert env.z[i, j] == pytest.approx(ref, rel=1e-9)
            assert abs(step.z[i, j] - env.z[i, j]) > 0.01 * step.z[i, j]


def test_a_bad_rise_is_one_line_and_exit_2(capsys, tmp_path):
    with pytest.raises(LimitError, match=r"^setting rise = 'ramp': must be one of step, envelope$"):
        Settings(rise="ramp")
    bad = tmp_path / "bad.toml"
    bad.write_text('[run]\nrise = "ramp"\n')
    with pytest.raises(ParameterError, match=r"bad.toml:2: run.rise = 'ramp': must be one of"):
        load_run_settings(bad)
    env = tmp_path / "env.toml"
    env.write_text('[run]\nrise = "envelope"\n')
    cases = [
        ["simulate", "--params", str(bad)],
        ["sweep", "k2", "--from", "60", "--to", "70", "--step", "10", "--params", str(bad)],
        ["simulate", "--rise", "ramp"],
        ["simulate", "--params", str(env), "--contact", "hertz"],
        ["simulate", "--amplitude-mm", "90", "--rise", "envelope"],
        ["study", "tolerance", "--cases", "10", "--rise", "envelope", "--out", str(tmp_path / "t")],
        ["report", "--out", str(tmp_path / "r"), "--params", str(env)],
    ]
    for argv in cases:
        try:
            code = elevib(argv)
        except SystemExit as exc:  # argparse's own refusal of a choice
            code = exc.code
        assert code == 2, argv
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "rise" in err, (argv, err)
    assert not (tmp_path / "t").exists() and not (tmp_path / "r").exists()


def test_surveyed_rails_refuse_the_envelope(tmp_path):
    from elevib.sim.rails.rail_files import RailError
    from elevib.sim.rails.survey import rails_for
    from elevib.sim.rails.survey import survey_case_inputs as survey_inputs

    left = tmp_path / "left.csv"
    left.write_text("position_m,deviation_mm\n0,0\n100,0.5\n")
    rails = rails_for(left, left, None, None)
    survey_inputs(rails, P, SHORT)  # the printed step: fine
    with pytest.raises(RailError, match=r"^rise = envelope: .*surveyed rails"):
        survey_inputs(rails, P, SHORT.replace(rise="envelope"))
