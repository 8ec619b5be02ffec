"""The state-space form of the derived model, exact for inputs with jumps.

The paper's Eq. (3) uses ``X = [P, P']``, which needs ``u'`` as an input: a stepped rail then has a
Dirac impulse in ``u'`` whenever ``c1 > 0``.  We use the standard change of variable that removes
the input rate from the state equation instead::

    z = P' - G u,            G = M^-1 Cu
    X = [P, z]
    X' = A X + B u
    A  = [[0, I], [-M^-1 K, -M^-1 R]]
    B  = [[G], [M^-1 (Ku - R G)]]

``X`` is continuous across a jump of ``u`` (the jump of ``P'`` is carried by ``G u``), so a
piecewise-linear ``u`` with jumps is integrated exactly without any derivative of the input.
With ``c1 = 0`` (Table 1) ``G = 0`` and ``z = P'``.

Outputs are ``Y = C X + D u + E u'``.  Only the contact forces need ``E`` (their ``c1 u'`` term);
every acceleration output is free of ``u'`` because the rail acts on the rollers only.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from elevib.derivation.disk_cache import cached, on_disk
from elevib.derivation.equations import linear_matrices
from elevib.derivation.model import COORDINATE_NAMES, INPUT_NAMES, c1, h, k1, q, qd, u, ud

#: State names, in the order of ``X``.
STATE_NAMES = tuple(COORDINATE_NAMES) + tuple(f"z_{n}" for n in COORDINATE_NAMES)

#: Output names, in the order of ``Y``.
OUTPUT_NAMES = (
    *COORDINATE_NAMES,
    *(f"{n}_dot" for n in COORDINATE_NAMES),
    "x_ddot",
    "theta_ddot",
    "a_h",
    "F1",
    "F2",
    "F3",
    "F4",
)

OUTPUT_DOCS = {
    "x_ddot": "cabin acceleration at the centroid [m/s^2]",
    "theta_ddot": "cabin angular acceleration [rad/s^2]",
    "a_h": "horizontal cabin acceleration at height h above the centroid, x'' - h theta'' [m/s^2]",
    "F1": "rail-on-roller contact force at shoe 1, k1 (u1 - x1) + c1 (u1' - x1') [N]",
}


@dataclass(frozen=True)
class StateSpace:
    """Symbolic ``A, B, C, D, E`` and the names of states, inputs and outputs."""

    A: sp.Matrix
    B: sp.Matrix
    C: sp.Matrix
    D: sp.Matrix
    E: sp.Matrix
    G: sp.Matrix


def output_expressions() -> sp.Matrix:
    """Outputs in terms of ``P, P', P'', u, u'`` (plain symbols), in :data:`OUTPUT_NAMES` order."""
    from elevib.derivation.model import qdd

    contact = [k1 * (u[i] - q[2 + i]) + c1 * (ud[i] - qd[2 + i]) for i in range(4)]
    return sp.Matrix([*q, *qd, qdd[0], qdd[1], qdd[0] - h * qdd[1], *contact])


@cached
@on_disk
def state_space() -> StateSpace:
    """Build the symbolic state-space model from the Lagrange matrices."""
    from elevib.derivation.model import qdd

    lm = linear_matrices()
    Minv = sp.diag(*[1 / lm.M[i, i] for i in range(lm.M.shape[0])])
    assert lm.M.is_diagonal(), "the mass matrix of this model is diagonal"
    n = lm.M.shape[0]
    G = Minv * lm.Cu
    A = sp.BlockMatrix([[sp.zeros(n), sp.eye(n)], [-Minv * lm.K, -Minv * lm.R]]).as_explicit()
    B = sp.Matrix.vstack(G, Minv * (lm.Ku - lm.R * G))

    z = sp.Matrix(sp.symbols(" ".join(STATE_NAMES[n:]), real=True))
    qd_of = z + G * u
    qdd_of = Minv * (lm.Ku * u + lm.Cu * ud - lm.K * q - lm.R * qd_of)
    Y = output_expressions().subs(dict(zip(qdd, qdd_of, strict=True)))
    Y = Y.subs(dict(zip(qd, qd_of, strict=True)))
    X = sp.Matrix.vstack(q, z)
    C, D, E = (Y.jacobian(v).applyfunc(sp.factor_terms) for v in (X, u, ud))
    return StateSpace(
        A=A.applyfunc(sp.factor_terms), B=B.applyfunc(sp.factor_terms), C=C, D=D, E=E, G=G
    )


__all__ = ["INPUT_NAMES", "OUTPUT_NAMES", "STATE_NAMES", "StateSpace", "state_space"]
