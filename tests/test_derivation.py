"""The two derivations agree symbolically; the matrices have the structure mechanics demands."""

import numpy as np
import pytest
import sympy as sp

from elevib.derivation.equations import (
    dalembert_equations,
    energies,
    lagrange_equals_dalembert,
    lagrange_equations,
    linear_equations,
    linear_matrices,
)
from elevib.derivation.model import (
    PARAMETERS,
    build_model,
    elongation,
    q,
    qd,
    qdd,
    to_symbols,
    u,
    ud,
)
from elevib.derivation.state_space import state_space

NAMES = ("M", "R", "K", "Ku", "Cu")


def test_nonlinear_equations_agree_symbolically():
    """Lagrange (energies) and D'Alembert (forces, r x F) give identical nonlinear equations."""
    agreement = lagrange_equals_dalembert()
    assert agreement.nonlinear == (True,) * len(q)
    assert agreement.all


@pytest.mark.parametrize("name", NAMES)
def test_linear_matrices_agree_symbolically(name):
    """simplify(A - B) == 0 entry by entry for M, R, K, Ku, Cu."""
    assert lagrange_equals_dalembert().matrices[name] is True


def test_agreement_notices_a_difference():
    """The comparison can fail: a derivation with one spring stiffened does not agree."""
    from elevib.derivation.model import k1

    la = lagrange_equations()[2]
    assert sp.simplify(la.subs(k1, 2 * k1) - dalembert_equations()[2]) != 0


def test_shapes():
    lm = linear_matrices()
    assert lm.M.shape == lm.R.shape == lm.K.shape == (6, 6)
    assert lm.Ku.shape == lm.Cu.shape == (6, 4)


@pytest.mark.parametrize("name", ["M", "R", "K"])
def test_symmetric(name):
    m = linear_matrices().as_dict()[name]
    assert sp.simplify(m - m.T) == sp.zeros(6, 6)


def _element_jacobian(kind):
    model = build_model()
    e = sp.Matrix([to_symbols(elongation(model, el)) for el in model.elements if el.kind == kind])
    coeff = [el.coefficient for el in model.elements if el.kind == kind]
    return e.jacobian(q).subs({s: 0 for s in q}), sp.diag(*coeff)


def test_stiffness_is_a_gram_matrix_of_full_rank():
    """K = J^T diag(k) J with J the elongation Jacobian; rank J = 6 makes K positive definite."""
    Jm, kd = _element_jacobian("spring")
    assert sp.simplify(Jm.T * kd * Jm - linear_matrices().K) == sp.zeros(6, 6)
    assert Jm.rank(simplify=True) == 6


def test_damping_is_a_gram_matrix():
    Jm, cd = _element_jacobian("damper")
    assert sp.simplify(Jm.T * cd * Jm - linear_matrices().R) == sp.zeros(6, 6)


def test_mass_positive_definite():
    M = linear_matrices().M
    assert M.is_diagonal()
    assert all(M[i, i].is_positive for i in range(6))


def test_positive_definite_numerically_for_random_positive_parameters():
    rng = np.random.default_rng(0)
    f = sp.lambdify(PARAMETERS, [linear_matrices().K, linear_matrices().M])
    for _ in range(50):
        K, M = (np.array(m, dtype=float) for m in f(*rng.uniform(0.1, 10.0, size=9)))
        assert np.all(np.linalg.eigvalsh(K) > 0)
        assert np.all(np.linalg.eigvalsh(M) > 0)


def test_energy_forms():
    """T, V, D are the quadratic forms of M, K, R at small angles."""
    en = energies()
    lm = linear_matrices()
    subs = {s: 0 for s in (*u, *ud)}
    V = sp.expand(sp.series(to_symbols(en.V), q[1], 0, 3).removeO()).subs(subs)
    Vq = sp.expand((q.T * lm.K * q)[0] / 2)
    assert sp.expand(V - Vq) == 0
    T = sp.expand(to_symbols(en.T))
    assert sp.expand(T - (qd.T * lm.M * qd)[0] / 2) == 0


def test_linear_equations_reproduce_hand_written_roller_equation():
    """Roller 1 by hand: m1 x1'' + k1 (x1 - u1) + c1 (x1' - u1') + k2 (x1 - (x - l1 th))
    + c2 (x1' - (x' - l1 th')) = 0."""
    m1, k1, k2, c1, c2, l1 = (
        sp.Symbol(n, positive=True) for n in ("m1", "k1", "k2", "c1", "c2", "l1")
    )
    x, th, x1 = q[0], q[1], q[2]
    xd, thd, x1d = qd[0], qd[1], qd[2]
    hand = (
        m1 * qdd[2]
        + k1 * (x1 - u[0])
        + c1 * (x1d - ud[0])
        + k2 * (x1 - (x - l1 * th))
        + c2 * (x1d - (xd - l1 * thd))
    )
    assert sp.expand(linear_equations()[2] - hand) == 0


def test_state_space_consistent_with_second_order_form():
    """With c1 > 0 the transformed state space reproduces M P'' + R P' + K P = Ku u + Cu u'."""
    ss = state_space()
    lm = linear_matrices()
    rng = np.random.default_rng(1)
    vals = dict(zip(PARAMETERS, rng.uniform(0.5, 3.0, size=9), strict=True))
    num = {
        k: np.array(v.subs(vals), dtype=float)
        for k, v in {"A": ss.A, "B": ss.B, "G": ss.G, **lm.as_dict()}.items()
    }
    Pq, z, uu = rng.normal(size=6), rng.normal(size=6), rng.normal(size=4)
    Xd = num["A"] @ np.r_[Pq, z] + num["B"] @ uu
    Pd = Xd[:6]
    assert np.allclose(Pd, z + num["G"] @ uu)
    # z' = P'' - G u' for any u'; check the equation of motion with an arbitrary u'.
    udot = rng.normal(size=4)
    Pdd = Xd[6:] + num["G"] @ udot
    res = num["M"] @ Pdd + num["R"] @ Pd + num["K"] @ Pq - num["Ku"] @ uu - num["Cu"] @ udot
    assert np.allclose(res, 0, atol=1e-9)
