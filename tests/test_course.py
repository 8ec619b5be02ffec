"""The course: the ladder of models, every exercise's answer, the lesson sources, the HTML writer.

The notebooks are executed only by ``make course``; here every number their solutions state is
checked through the functions they call (:data:`reports.lessons.SOLUTIONS`), each against an
independent computation (closed forms, the other derivation, the 6-DOF model).
"""

from __future__ import annotations

import re

import numpy as np
import pytest
import sympy as sp

from elevib.derivation import model as md
from elevib.derivation.equations import linear_matrices
from elevib.reports import lessons as L
from elevib.reports.course import lesson_sources, notebook_body

P = L.table1()
KS = P.k1 * P.k2 / (P.k1 + P.k2)


def _two_by_two(m0, J, ks, l1, l2):
    """Closed-form frequencies [Hz] of M = diag(m0, J), K = [[4ks, 2ks(l2-l1)], [., 2ks(l1²+l2²)]]
    (roots of m0 J w^4 - (a J + d m0) w^2 + (a d - b^2) = 0)."""
    a, b, d = 4 * ks, 2 * ks * (l2 - l1), 2 * ks * (l1**2 + l2**2)
    B, C = a * J + d * m0, a * d - b * b
    disc = np.sqrt(B * B - 4 * m0 * J * C)
    w2 = np.array([(B - disc), (B + disc)]) / (2 * m0 * J)
    return np.sqrt(w2) / (2 * np.pi)


def _two_by_two_p(p):
    return _two_by_two(p.m0, p.J, p.k1 * p.k2 / (p.k1 + p.k2), p.l1, p.l2)


# --- the ladder: one builder, two derivations ---------------------------------------------------


@pytest.mark.parametrize("desc", [md.one_dof_description(), md.two_dof_description(True)])
def test_ladder_lagrange_equals_dalembert(desc):
    model = md.build(desc)
    a = linear_matrices("lagrange", model).as_dict()
    b = linear_matrices("dalembert", model).as_dict()
    for k in a:
        assert sp.simplify(a[k] - b[k]) == sp.zeros(*a[k].shape), k


def test_one_dof_matrices():
    _, lm = L.one_dof()
    assert (lm.M, lm.R, lm.K, lm.Ku, lm.Cu) == tuple(
        sp.Matrix([[v]]) for v in (md.m, md.c, md.k, md.k, md.c)
    )


def test_two_dof_stiffness_is_the_textbook_one():
    _, lm = L.two_dof()
    ks, l1, l2 = md.ks, md.l1, md.l2
    K = sp.Matrix([[4 * ks, 2 * ks * (l2 - l1)], [2 * ks * (l2 - l1), 2 * ks * (l1**2 + l2**2)]])
    assert sp.simplify(lm.K - K) == sp.zeros(2, 2)
    assert lm.M == sp.diag(md.m0, md.J)


def test_transmissibility_is_the_textbook_formula():
    r = np.linspace(0.01, 3, 50)
    z = 0.07
    T = np.sqrt(1 + (2 * z * r) ** 2) / np.sqrt((1 - r**2) ** 2 + (2 * z * r) ** 2)
    np.testing.assert_allclose(L.transmissibility(r, z), T, rtol=1e-12)


def test_two_dof_matches_six_dof_to_four_digits():
    f2 = L.two_dof_modes(P)["f_hz"]
    np.testing.assert_allclose(f2, _two_by_two_p(P), rtol=1e-12)
    six = L.six_dof_cabin_modes(P)
    f6 = [six["cabin translation"]["f_undamped"], six["cabin rotation"]["f_undamped"]]
    np.testing.assert_allclose(f2, f6, rtol=5e-4)


# --- every exercise, against an independent computation ---------------------------------------


def _fn():
    return np.sqrt(4 * KS / P.m0) / (2 * np.pi)


def test_ex01():
    assert L.ex01_1(P)["v_resonance"] == pytest.approx(_fn() * 10.0, rel=1e-12)
    a = L.ex01_2(P)
    r, z = 0.5 / _fn(), L.six_dof_cabin_modes(P)["cabin translation"]["zeta"]
    T = np.sqrt(1 + (2 * z * r) ** 2) / np.sqrt((1 - r**2) ** 2 + (2 * z * r) ** 2)
    assert a["T"] == pytest.approx(T, rel=1e-12)
    assert a["a_amp_m_s2"] == pytest.approx((2 * np.pi * 0.5) ** 2 * T * 1e-3, rel=1e-12)
    a = L.ex01_3(P)
    assert a["T_zeta_0.03"] == pytest.approx(1.0, abs=1e-12)
    assert a["T_zeta_0.3"] == pytest.approx(1.0, abs=1e-12)
    assert a["v_isolation"] == pytest.approx(np.sqrt(2) * _fn() * 5.0, rel=1e-12)


def test_ex02():
    a = L.ex02_1(P)
    np.testing.assert_allclose([a["f1"], a["f2"]], _two_by_two_p(P), rtol=1e-12)
    assert a["sway_uncoupled"] == pytest.approx(_fn(), rel=1e-12)
    rock = np.sqrt(2 * KS * (P.l1**2 + P.l2**2) / P.J) / (2 * np.pi)
    assert a["rock_uncoupled"] == pytest.approx(rock, rel=1e-12)
    assert a["f1"] < a["sway_uncoupled"] and a["f2"] > a["rock_uncoupled"]  # coupling separates
    a = L.ex02_2(P)
    assert a["node_sway_2dof"] == pytest.approx(a["node_sway_6dof"], rel=1e-4)
    assert a["node_rock_2dof"] == pytest.approx(a["node_rock_6dof"], rel=1e-4)
    # closed form: (K - w^2 M) phi = 0, first row: (a - w^2 m0) x + b theta = 0 -> z = x/theta
    w2 = (2 * np.pi * _two_by_two_p(P)) ** 2
    z = -2 * KS * (P.l2 - P.l1) / (4 * KS - w2 * P.m0)
    np.testing.assert_allclose([a["node_sway_2dof"], a["node_rock_2dof"]], z, rtol=1e-9)
    a = L.ex02_3(P)
    assert a["f1"] == pytest.approx(a["sway_uncoupled"], rel=1e-12)
    assert a["f2"] == pytest.approx(a["rock_uncoupled"], rel=1e-12)
    a = L.ex02_4(P)
    assert a["f_roller"] == pytest.approx(np.sqrt((P.k1 + P.k2) / P.m1) / (2 * np.pi))
    assert a["ratio"] == pytest.approx(a["f_roller"] / _two_by_two_p(P)[0], rel=1e-12)


def test_ex03():
    a = L.ex03_1(P)
    assert a["K_xx"] == pytest.approx(4 * P.k2)
    assert a["K_xtheta"] == pytest.approx(2 * P.k2 * (P.l2 - P.l1))
    assert a["K_thetatheta"] == pytest.approx(2 * P.k2 * (P.l1**2 + P.l2**2))
    a = L.ex03_2(P)
    # 2-DOF statics by Cramer's rule: K [x, th] = ks [1, -l1] * 1 mm
    Kd = np.array([[4 * KS, 2 * KS * (P.l2 - P.l1)], [2 * KS * (P.l2 - P.l1), 0]])
    Kd[1, 1] = 2 * KS * (P.l1**2 + P.l2**2)
    rhs = KS * np.array([1.0, -P.l1]) * 1e-3
    det = Kd[0, 0] * Kd[1, 1] - Kd[0, 1] ** 2
    x = (rhs[0] * Kd[1, 1] - Kd[0, 1] * rhs[1]) / det
    th = (Kd[0, 0] * rhs[1] - Kd[1, 0] * rhs[0]) / det
    for k, v in (("x_6dof", x), ("x_2dof", x), ("theta_6dof", th), ("theta_2dof", th)):
        assert a[k] == pytest.approx(v, rel=1e-9), k
    a = L.ex03_3(P)
    assert a["residual"] > 0.1
    # c1/k1 = c2/k2 makes R = (c2/k2) K exactly: the fit must find it
    q = P.replace(c1=P.c2 * P.k1 / P.k2)
    b = L.ex03_3(q)
    assert b["residual"] < 1e-9 and b["beta"] == pytest.approx(P.c2 / P.k2, rel=1e-9)


def test_ex04():
    a = L.ex04_1(P)
    assert a["spacing"] == pytest.approx(P.v0 / P.L)
    assert a["first"] == pytest.approx(P.v0 / (2 * P.L))
    assert a["count"] == np.floor(5.0 * P.L / P.v0 - 0.5) + 1
    # the first notch is a minimum of the computed FRF (independent of the formula)
    f = np.linspace(0.2, 0.5, 3001)
    H = np.abs(L.frf(P, f, "unilateral"))
    assert f[np.argmin(H)] == pytest.approx(a["first"], rel=0.03)
    f_sway = L.six_dof_cabin_modes(P)["cabin translation"]["f_natural"]
    assert L.ex04_2(P)["v"] == pytest.approx(2 * P.L * f_sway, rel=1e-12)
    a = L.ex04_3(P)
    assert a["ratio_min"] == pytest.approx(2.0, rel=1e-9)
    assert a["ratio_max"] == pytest.approx(2.0, rel=1e-9)


def test_ex05():
    a = L.ex05_1(P)
    for n in (1, 3, 5):
        assert a[f"C{n}_mm"] == pytest.approx(2 / (n * np.pi), rel=1e-12)
    a = L.ex05_2(P)
    six = L.six_dof_cabin_modes(P)
    assert a["v_n5_translation"] == pytest.approx(six["cabin translation"]["f_natural"] * 2.0)
    assert a["v_n5_rotation"] == pytest.approx(six["cabin rotation"]["f_natural"] * 2.0)
    assert L.ex05_3(P)["ratio_n5"] == pytest.approx(5 * np.pi / 2, rel=1e-12)


def test_ex06():
    a = L.ex06_1(P)
    assert a["P_from_low_end"] == pytest.approx(P.delta_l)
    assert a["P_from_high_end"] == pytest.approx(P.delta_l)
    assert a["P_eq7"] == pytest.approx(4 * P.delta_l)
    a = L.ex06_2(P)
    assert a["P_from_low_end"] == pytest.approx(2 * 3.2 / 1.3)
    assert a["P_from_high_end"] == pytest.approx(2 * 5.0 / 2.0)
    a = L.ex06_3(P)
    assert (a["m0_min"], a["m0_max"]) == pytest.approx((1340.0, 3340.0))


def test_ex07():
    a = L.ex07_1(P)
    q = P.replace(k2=a["k2_N_per_mm"] * 1e3)
    assert _two_by_two_p(q)[0] == pytest.approx(1.8, rel=1e-9)
    assert a["f_six_dof_hz"] == pytest.approx(1.8, rel=1e-3)
    a = L.ex07_2(P)
    for L_ in (3.2, 5.0):
        f = _two_by_two_p(P.with_spacing(L_))
        assert a[f"f1_L{L_:.1f}"] == pytest.approx(f[0], rel=1e-3)
        assert a[f"f2_L{L_:.1f}"] == pytest.approx(f[1], rel=1e-3)
    a = L.ex07_3(P)
    assert a["f_sway_empty"] == pytest.approx(_two_by_two_p(P.with_load(0.0))[0], rel=1e-3)
    assert a["f_sway_full"] == pytest.approx(_two_by_two_p(P.with_load(2000.0))[0], rel=1e-3)


# --- the sources: objectives, worked example, exercises, solutions that call the answers ---------


def test_every_lesson_has_objectives_example_exercises_and_solutions():
    src = dict(lesson_sources())
    lessons = sorted(s for s in src if not s.endswith("-solutions"))
    assert [s[:2] for s in lessons] == sorted(L.SOLUTIONS)
    for stem in lessons:
        text, sol = src[stem], src.get(f"{stem}-solutions")
        assert "## Learning objectives" in text and "## Worked example" in text, stem
        numbers = [int(n) for n in re.findall(r"\*\*Exercise (\d+)\.\*\*", text)]
        assert len(numbers) >= 3 and numbers == list(range(1, len(numbers) + 1)), stem
        assert sol is not None, f"{stem}: no solutions notebook"
        assert sorted(L.SOLUTIONS[stem[:2]]) == numbers, stem
        for n in numbers:
            assert f"## Exercise {n}" in sol, (stem, n)
            assert f"L.ex{stem[:2]}_{n}(" in sol, (stem, n)


def test_course_numbers_keys_are_documented():
    doc = L.course_numbers.__doc__
    keys = set(re.findall(r"^    ``(\w+)``", doc, flags=re.M))
    d = L.course_numbers(P)
    assert set(d) == keys
    assert len(d["two_dof_hz"]) == 2 and set(d["six_dof_cabin_hz"]) == {
        "cabin translation",
        "cabin rotation",
    }


# --- the HTML writer --------------------------------------------------------------------------


def test_notebook_body_writes_markdown_code_and_outputs():
    nbformat = pytest.importorskip("nbformat")
    nb = nbformat.v4.new_notebook()
    code = nbformat.v4.new_code_cell("print('<a & b>')")
    code.outputs = [
        nbformat.v4.new_output("stream", name="stdout", text="<a & b>\n"),
        nbformat.v4.new_output(
            "display_data", data={"image/png": "iVBORw0KGgo=", "text/plain": "x"}
        ),
    ]
    hidden = nbformat.v4.new_code_cell("secret = 1", metadata={"tags": ["hide-input"]})
    nb.cells = [
        nbformat.v4.new_markdown_cell("# Title\n\n| a | b |\n|---|---|\n| 1 | 2 |"),
        code,
        hidden,
    ]
    pytest.importorskip("markdown_it")
    body = notebook_body(nb)
    assert "<h1>Title</h1>" in body and "<table>" in body
    assert "&lt;a &amp; b&gt;" in body and "<a & b>" not in body
    assert 'src="data:image/png;base64,iVBORw0KGgo="' in body
    assert "secret" not in body


def test_drawing_labels_come_from_the_derived_elongations():
    from elevib.reports.drawings import _force_labels, _model_elements

    lab = _force_labels()
    x, th, x1 = md.q[0], md.q[1], md.q[2]
    assert lab[("k2", 1)] == sp.latex(md.l1 * th - x + x1)  # shoe 1 at x - l1 theta (by hand)
    assert lab[("k2", 2)] == sp.latex(-md.l2 * th - x + md.q[3])  # shoe 2 at x + l2 theta
    assert lab[("k1", 1)] == sp.latex(x1 - md.u[0])
    kinds = {(k, c, b) for k, c, b, _ in _model_elements()}
    assert kinds == {
        ("spring", "k1", "rail-roller"),
        ("damper", "c1", "rail-roller"),
        ("spring", "k2", "roller-cabin"),
        ("damper", "c2", "roller-cabin"),
    }


def test_course_cli_rejects_an_unknown_lesson(tmp_path, capsys):
    from elevib.reports import course

    assert course.main(["--out", str(tmp_path / "c"), "--only", "99-nope"]) == 2
    assert "99-nope: not a lesson" in capsys.readouterr().err
    assert not (tmp_path / "c").exists()
