"""Two independent derivations of the equations of motion, and the matrices they imply.

* :func:`lagrange_equations` uses only energies: kinetic energy ``T``, potential energy ``V`` and
  Rayleigh's dissipation function ``D``, with
  ``d/dt(dL/dq_dot) - dL/dq + dD/dq_dot = 0`` written out (``sympy.physics.mechanics`` has no
  dissipation argument, so ``dD/dq_dot`` is differentiated explicitly).
* :func:`dalembert_equations` uses only forces: each element's force on each of its two ends, the
  moment of that force about the cabin centroid (``r x F``), and the inertia forces
  ``-m a`` and ``-J alpha`` of each body.

Both are written in time functions, nonlinear in ``theta``; :func:`linear_matrices` linearizes
about the equilibrium and reads off ``M, R, K, Ku, Cu`` of
``M P'' + R P' + K P = Q(t) = Ku u + Cu u'``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import sympy as sp

from elevib.derivation.disk_cache import cached, on_disk
from elevib.derivation.model import (
    Model,
    build_model,
    elongation,
    equilibrium,
    q,
    qd,
    qdd,
    t,
    u,
    ud,
)


@dataclass(frozen=True)
class Energies:
    """The three scalar functions behind Lagrange's equations (in time functions)."""

    T: sp.Expr
    V: sp.Expr
    D: sp.Expr


@dataclass(frozen=True)
class LinearModel:
    """``M P'' + R P' + K P = Ku u + Cu u'`` with plain-symbol matrices."""

    M: sp.Matrix
    R: sp.Matrix
    K: sp.Matrix
    Ku: sp.Matrix
    Cu: sp.Matrix

    def as_dict(self) -> dict[str, sp.Matrix]:
        """The five matrices by name, in a fixed order."""
        return {"M": self.M, "R": self.R, "K": self.K, "Ku": self.Ku, "Cu": self.Cu}


def energies(model: Model | None = None) -> Energies:
    """Kinetic energy, potential energy and Rayleigh dissipation of the model.

    ``T = sum(m v.v / 2 + J w.w / 2)``, ``V = sum(k e^2 / 2)`` and ``D = sum(c (de/dt)^2 / 2)``
    over bodies and elements, with ``e`` the element's elongation.
    """
    model = model or build_model()
    N = model.frame
    T = sp.S.Zero
    for b in model.bodies:
        v = b.position.vel(N)
        T += b.mass * v.dot(v) / 2
        if b.frame is not None:
            w = b.frame.ang_vel_in(N)
            T += b.inertia * w.dot(w) / 2
    V = sum(
        (
            e.coefficient * elongation(model, e) ** 2 / 2
            for e in model.elements
            if e.kind == "spring"
        ),
        sp.S.Zero,
    )
    D = sum(
        (
            e.coefficient * elongation(model, e).diff(t) ** 2 / 2
            for e in model.elements
            if e.kind == "damper"
        ),
        sp.S.Zero,
    )
    return Energies(sp.expand(T), V, D)


def time_derivative(expr: sp.Expr, model: Model | None = None) -> sp.Expr:
    """``d/dt`` of a plain-symbol expression ``f(P, P', u, t)`` by the chain rule.

    ``df/dt = sum_j (df/dq_j q_j' + df/dq_j' q_j'') + sum_k df/du_k u_k' + df/dt``: exact, the
    same expression as differentiating the time functions (:func:`sympy.diff` in ``t``) and
    replacing them by plain symbols afterwards, at a fraction of the cost (no ``Derivative``
    objects to create and match).  ``f`` must not contain the input rates ``u'`` (their rate,
    ``u''``, has no symbol in the model): a ``ValueError`` says so.

    Examples
    --------
    >>> from elevib.derivation.model import q, qd, qdd
    >>> time_derivative(qd[0] ** 2 / 2)
    x_ddot*x_dot
    """
    q_, qd_, qdd_, u_, ud_ = _plain_symbols_of(model)
    if expr.free_symbols & set(ud_):
        raise ValueError("time_derivative: the expression contains an input rate u' (no u'')")
    pairs = [*zip(q_, qd_, strict=True), *zip(qd_, qdd_, strict=True), *zip(u_, ud_, strict=True)]
    return sp.Add(*(expr.diff(s) * rate for s, rate in pairs), expr.diff(t))


def _plain_symbols_of(model: Model | None = None) -> tuple[sp.Matrix, ...]:
    """The plain symbols ``q, qd, qdd, u, ud`` of ``model`` (default: the 6-DOF model)."""
    return (q, qd, qdd, u, ud) if model is None else model.symbols()


@cached
@on_disk
def lagrange_equations(model: Model | None = None) -> tuple[sp.Expr, ...]:
    """Lagrange's equations with Rayleigh dissipation, one per coordinate, in plain symbols.

    The energies are written in plain symbols first (:meth:`Model.to_symbols`); the partial
    derivatives are then derivatives by symbols and ``d/dt`` is the chain rule
    (:func:`time_derivative`), the same expressions as differentiating the time functions.

    Parameters
    ----------
    model : Model, optional
        Any model built by :func:`derivation.model.build` (default: the 6-DOF model).

    Returns
    -------
    tuple of sympy.Expr
        ``d/dt(dL/dq_dot_j) - dL/dq_j + dD/dq_dot_j`` for ``j`` in ``P``; each is zero on a motion.
    """
    model = model or build_model()
    en = energies(model)
    to_symbols = model.to_symbols
    L, D = to_symbols(en.T - en.V), to_symbols(en.D)
    q_, qd_ = model.symbols()[:2]
    eqs = []
    for qj, qjd in zip(q_, qd_, strict=True):
        eq = time_derivative(L.diff(qjd), model) - L.diff(qj) + D.diff(qjd)
        eqs.append(sp.expand(eq))
    return tuple(eqs)


@cached
@on_disk
def dalembert_equations(model: Model | None = None) -> tuple[sp.Expr, ...]:
    """Force and moment balances of each body (D'Alembert), in plain symbols.

    For each body: ``sum(F . N.x) - m a_G . N.x = 0`` for the translation and, for the cabin,
    ``sum((r x F) . n) - J alpha . n = 0`` about the rotation axis ``n = -N.y`` of ``theta``.
    The returned expressions are the negatives (inertia minus applied), the same sign convention
    as :func:`lagrange_equations`; one per coordinate, body by body (translation, then rotation).
    """
    model = model or build_model()
    N = model.frame
    forces: dict[str, list] = {b.name: [] for b in model.bodies}  # (point, force vector)
    for e in model.elements:
        ext = elongation(model, e)
        law = ext if e.kind == "spring" else ext.diff(t)
        f_on_a = -e.coefficient * law * N.x
        if e.body_a is not None:
            forces[e.body_a].append((e.a, f_on_a))
        if e.body_b is not None:
            forces[e.body_b].append((e.b, -f_on_a))

    eqs: dict[str, sp.Expr] = {}  # in body order: translation, then rotation
    for b in model.bodies:
        a_G = b.position.acc(N)
        fx = sum((f.dot(N.x) for _p, f in forces[b.name]), sp.S.Zero)
        eqs[b.name] = b.mass * a_G.dot(N.x) - fx
        if b.frame is not None:
            axis = -N.y
            moment = sum(
                (p.pos_from(b.position).cross(f).dot(axis) for p, f in forces[b.name]), sp.S.Zero
            )
            alpha = b.frame.ang_acc_in(N).dot(axis)
            eqs[b.name + " rotation"] = b.inertia * alpha - moment
    return tuple(sp.expand(model.to_symbols(e)) for e in eqs.values())


def linearize(eqs: tuple[sp.Expr, ...], model: Model | None = None) -> LinearModel:
    """Linearize equations about the equilibrium and read off the five matrices.

    ``M = dE/dP''``, ``R = dE/dP'``, ``K = dE/dP``, ``Ku = -dE/du``, ``Cu = -dE/du'``, all
    evaluated at the equilibrium (every coordinate, rate and input zero), in the coordinates and
    inputs of ``model`` (default: the 6-DOF model).
    """
    E = sp.Matrix(eqs)
    q_, qd_, qdd_, u_, ud_ = _plain_symbols_of(model)
    at0 = equilibrium() if model is None else model.equilibrium()

    def jac(v: sp.Matrix) -> sp.Matrix:
        # xreplace: every symbol of at0 is replaced by 0 and the entries re-evaluate (sin(0) = 0,
        # cos(0) = 1), as subs would; structural, so several times faster.
        return E.jacobian(v).xreplace(at0).applyfunc(sp.factor_terms)

    return LinearModel(M=jac(qdd_), R=jac(qd_), K=jac(q_), Ku=-jac(u_), Cu=-jac(ud_))


@cached
@on_disk
def linear_matrices(method: str = "lagrange", model: Model | None = None) -> LinearModel:
    """The matrices of Eq. (2) from one of the two derivations.

    Parameters
    ----------
    method : {"lagrange", "dalembert"}
        Which derivation to linearize.
    model : Model, optional
        Any model built by :func:`derivation.model.build` (default: the 6-DOF model).
    """
    if method == "lagrange":
        return linearize(lagrange_equations(model), model)
    if method == "dalembert":
        return linearize(dalembert_equations(model), model)
    raise ValueError(f"method must be 'lagrange' or 'dalembert', got {method!r}")


@cache
def linear_equations() -> tuple[sp.Expr, ...]:
    """The linear equations of motion ``M P'' + R P' + K P - Ku u - Cu u'`` row by row.

    These are the small-angle equations that the paper prints as Eq. (1), in the row order of P.
    """
    lm = linear_matrices()
    E = lm.M * qdd + lm.R * qd + lm.K * q - lm.Ku * u - lm.Cu * ud
    return tuple(sp.expand(e) for e in E)


@dataclass(frozen=True)
class DerivationsAgreement:
    """Whether the two derivations agree, equation by equation and matrix by matrix."""

    nonlinear: tuple[bool, ...]  # per coordinate of P: simplify(lagrange - dalembert) == 0
    matrices: dict[str, bool]  # per matrix M, R, K, Ku, Cu: same shape, simplify(A - B) == 0

    @property
    def all(self) -> bool:
        """True if every equation and every matrix agrees."""
        return all(self.nonlinear) and all(self.matrices.values())


@cached
@on_disk
def lagrange_equals_dalembert() -> DerivationsAgreement:
    """Prove that Lagrange (energies) and D'Alembert (forces, ``r x F``) give the same model.

    The nonlinear equations are compared one by one, then the linearized matrices
    (:func:`linear_matrices` of each method) entry by entry: ``simplify(A - B) == 0`` exactly,
    no numbers involved.  Used by the test suite and by the report's derivation document.

    Examples
    --------
    >>> agreement = lagrange_equals_dalembert()
    >>> agreement.matrices["K"], len(agreement.nonlinear), agreement.all
    (True, 6, True)
    """
    nonlinear = tuple(
        _is_zero(a - b) for a, b in zip(lagrange_equations(), dalembert_equations(), strict=True)
    )
    lagrange = linear_matrices("lagrange").as_dict()
    dalembert = linear_matrices("dalembert").as_dict()
    matrices = {
        name: bool(a.shape == dalembert[name].shape and all(map(_is_zero, a - dalembert[name])))
        for name, a in lagrange.items()
    }
    return DerivationsAgreement(nonlinear, matrices)


def _is_zero(expr: sp.Expr) -> bool:
    """Whether ``expr`` is identically zero: ``expand`` first (the two derivations give expanded
    polynomials in the symbols and ``sin``/``cos`` of ``theta``, so equal ones cancel term by
    term), ``simplify`` only for what ``expand`` leaves (trigonometric identities)."""
    rest = sp.expand(expr)
    return rest == 0 or sp.simplify(rest) == 0
