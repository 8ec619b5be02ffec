"""The unilateral-contact view of the model: the tyre taken out of the linear equations.

The linear model of :mod:`derivation.equations` ties each roller to its rail by a linear spring
``k1`` and damper ``c1``.  For the Hertz contact with lift-off (Sec. 2.4, Eqs. (12)-(14)) the tyre
force is a nonlinear, one-sided function of the tyre compression, so it is taken out of the
equations and put back as an applied force.  What remains is linear and comes from the same
symbolic model:

    M P'' + Rs P' + Ks P = Bn (s * N) + Bs (s * P0)

* ``M, Rs, Ks``: the matrices of Eq. (2) with ``k1 = c1 = 0`` (shoe springs and dampers only);
* ``Bn``: column ``i`` is the generalized force of a unit force along ``N.x`` on roller ``i``
  (the Jacobian of the roller's position ``x_i`` with respect to ``P``);
* ``Bs``: column ``i`` is the generalized force of a unit *tension* of the shoe spring ``i``
  (minus the Jacobian of its elongation), through which the shoe spring carries the preload.

Sign convention (the rail displacement ``u_i`` is positive along ``+x`` on both rails): a roller
of the left rail (rollers 1, 2; ``s_i = +1``) has its rail on its ``-x`` side, a roller of the
right rail (3, 4; ``s_i = -1``) on its ``+x`` side.  The tyre compression is therefore
``delta_i = delta0 + s_i (u_i - x_i)`` and the rail pushes roller ``i`` with ``s_i N_i`` along
``+x``; the shoe spring pushes it back towards its rail with ``-s_i P0``.  Linearized
(``N_i = P0 + k1 (delta_i - delta0)``) this is exactly the ``k1 (u_i - x_i)`` of Eq. (1).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import sympy as sp

from elevib.derivation.equations import linear_matrices
from elevib.derivation.model import (
    PARAMETERS,
    SHOES,
    build_model,
    c1,
    elongation,
    equilibrium,
    k1,
    q,
    to_symbols,
)

#: Side of each rail -> sign ``s`` of the rail-on-roller force along ``+x`` (see module doc).
SIDE_SIGN = {"left": 1, "right": -1}

#: Parameters of the contact kernels: those of Eq. (2) without the tyre's ``k1`` and ``c1``.
CONTACT_PARAMETERS: tuple[sp.Symbol, ...] = tuple(p for p in PARAMETERS if p not in (k1, c1))


def contact_signs() -> tuple[int, ...]:
    """``s_i`` of rollers 1..4: +1 on the left rail, -1 on the right rail (from ``SHOES``)."""
    return tuple(SIDE_SIGN[SHOES[i][1]] for i in sorted(SHOES))


@dataclass(frozen=True)
class ContactModel:
    """``M P'' + Rs P' + Ks P = Bn f + Bs T`` (see the module docstring)."""

    M: sp.Matrix
    Rs: sp.Matrix
    Ks: sp.Matrix
    Bn: sp.Matrix
    Bs: sp.Matrix


@cache
def contact_model() -> ContactModel:
    """Shoe-only matrices and the contact and preload Jacobians, from the symbolic model."""
    lm = linear_matrices()
    no_tyre = {k1: 0, c1: 0}
    model = build_model()
    N = model.frame
    rollers = [model.body(f"roller {i}") for i in sorted(SHOES)]
    pos = sp.Matrix([to_symbols(b.position.pos_from(model.origin).dot(N.x)) for b in rollers])
    shoes = [e for e in model.elements if e.name.startswith("k2 shoe")]
    ext = sp.Matrix([to_symbols(elongation(model, e)) for e in shoes])
    at0 = equilibrium()
    Bn = pos.jacobian(q).T.subs(at0)
    Bs = -ext.jacobian(q).T.subs(at0)
    return ContactModel(
        M=lm.M,
        Rs=lm.R.xreplace(no_tyre),
        Ks=lm.K.xreplace(no_tyre),
        Bn=Bn.applyfunc(sp.factor_terms),
        Bs=Bs.applyfunc(sp.factor_terms),
    )


@cache
def contact_state_space() -> dict[str, sp.Matrix]:
    """First-order form with ``X = [P, P']``: ``X' = As X + Bn f + Bp T``."""
    cm = contact_model()
    n = cm.M.shape[0]
    Minv = sp.diag(*[1 / cm.M[i, i] for i in range(n)])
    As = sp.BlockMatrix([[sp.zeros(n), sp.eye(n)], [-Minv * cm.Ks, -Minv * cm.Rs]]).as_explicit()
    Bn = sp.Matrix.vstack(sp.zeros(n, 4), Minv * cm.Bn)
    Bp = sp.Matrix.vstack(sp.zeros(n, 4), Minv * cm.Bs)
    f = sp.factor_terms
    return {"As": As.applyfunc(f), "Bn": Bn.applyfunc(f), "Bp": Bp.applyfunc(f)}
