"""How much each limit amplitude of Fig. 10 moves with each input, and the finite-rise step.

:func:`compute_sensitivity` (the data target ``sensitivity``): the elasticity
``d ln H_limit / d ln x`` of the four limit amplitudes, literal and instrument
(:mod:`reports.results.readings`), to the roller stiffness ``k1``, the shoe spring ``k2``, its
damping ``c2``, the mass ``m0`` (the cabin mass ``m_a`` changed, ``m_b`` kept), the inertia ``J``,
the shoe spacing ``L`` (centroid fixed) by central differences at +-:data:`EPS`; for the measuring
height, whose literal value is 0 (the centroid), the change of ``ln H_limit`` per shift of the
measuring point by ``l2`` (upwards; one-sided for the instrument, whose floor point ``-l2`` is the
lowest point of the model's cabin); for a step's rise time, whose printed value is 0 (Eqs. 7-8),
the change of ``ln H_limit`` when each step rises over a straight ramp of the duration a 1 mm step
takes under the roller (:func:`sim.rails.envelope.envelope_length` / v0).

:func:`finite_rise_limits`: the limit amplitudes with the roller's envelope over each step and
pulse (:func:`sim.rails.envelope.finite_rise`), a hypothesis row of Section 8.  The envelope makes
the rail nonlinear in ``H``, so each limit amplitude is the fixed point ``H = limit / m(H)`` of the
metric per mm ``m(H)`` at that amplitude, iterated until it moves less than :data:`RISE_TOL`.
"""

from __future__ import annotations

import math

from elevib.reports.data.sweep_ranges import H_REF
from elevib.reports.results import readings as rd
from elevib.sim.cases.plan import Rail
from elevib.sim.cases.settings import Settings
from elevib.sim.model.params import Parameters
from elevib.sim.rails.envelope import envelope_length, finite_rise
from elevib.sim.rails.excitation import EXCITATIONS, make_profile

#: The rail models with steps, which a finite rise changes.
SHAPED = ("stepped", "pulsed")
#: Relative step of the central differences.
EPS = 0.05
#: Relative change of H between two iterations at which the finite-rise fixed point stops.
RISE_TOL = 1e-4
#: The inputs, in the order of the tornado figure's legend: (id, label, kind).
INPUTS = (
    ("k1", "roller stiffness k1", "elasticity"),
    ("k2", "shoe spring k2", "elasticity"),
    ("c2", "shoe damping c2", "elasticity"),
    ("m0", "mass m0", "elasticity"),
    ("J", "inertia J", "elasticity"),
    ("spacing", "shoe spacing L", "elasticity"),
    ("height", "measuring height", "per l2"),
    ("rise", "step rise time", "change"),
)


def _ramp_rails(s: Settings, length: float, amplitude: float = H_REF):
    """The planner's rails for :mod:`reports.results.readings`: each step and pulse of the
    stepped and pulsed profiles at ``amplitude`` [m] a straight ramp over ``length`` [m]
    (:func:`sim.rails.envelope.finite_rise`, a profile of the planner's :class:`Rail`), the
    other models as printed."""

    def rails(p: Parameters, ex: str) -> Rail:
        if ex not in SHAPED:
            return Rail(p, ex, amplitude)
        prof = finite_rise(make_profile(ex, amplitude, p.delta_l, s.period), length=length)
        return Rail(p, ex, amplitude, profile=prof)

    return rails


def rise_time_s(p: Parameters, H: float = H_REF) -> float:
    """The time [s] the roller's centre takes to climb a step of ``H`` [m] at ``v0``."""
    return envelope_length(p.r0, H) / p.v0


def _variants(p: Parameters) -> list[tuple[str, Parameters, Parameters]]:
    up, dn = 1 + EPS, 1 - EPS
    dm = EPS * p.m0
    return [
        ("k1", p.replace(k1=p.k1 * up), p.replace(k1=p.k1 * dn)),
        ("k2", p.replace(k2=p.k2 * up), p.replace(k2=p.k2 * dn)),
        ("c2", p.replace(c2=p.c2 * up), p.replace(c2=p.c2 * dn)),
        ("m0", p.replace(m_a=p.m_a + dm), p.replace(m_a=p.m_a - dm)),
        ("J", p.replace(J=p.J * up), p.replace(J=p.J * dn)),
        ("spacing", p.with_spacing(p.L * up), p.with_spacing(p.L * dn)),
    ]


def compute_sensitivity(p: Parameters, s: Settings) -> dict:
    """The sensitivity of the limit amplitudes (see the module's docstring).

    Keys: ``inputs`` [{id, label, kind, literal {model}, instrument {model}}] with ``kind``
    ``"elasticity"`` (d ln H / d ln x), ``"per l2"`` (d ln H / d(h / l2)) or ``"change"``
    (ln H(rise) - ln H(0)); ``base`` {literal, instrument: {model: mm}}; ``eps``,
    ``rise_time_ms``, ``rise_length_mm``, ``finite_rise`` (:func:`finite_rise_limits`).
    """
    var = _variants(p)
    ps = [p] + [q for _, a, b in var for q in (a, b)] + [p, p]
    dh = EPS * p.l2
    lit_h = [0.0] * (len(ps) - 2) + [-dh, dh]
    ins_h = [-q.l2 for q in ps[:-2]] + [-p.l2, -p.l2 + dh]
    lims = rd.limit_amplitudes(ps, s, lit_h, ins_h)
    c = envelope_length(p.r0, H_REF)
    ramped = rd.limit_amplitudes([p], s, rails=_ramp_rails(s, c))
    d_ln = math.log(1 + EPS) - math.log(1 - EPS)
    rows = []
    for reading in ("literal", "instrument"):
        L = [{m: math.log(v[m]) for m in EXCITATIONS} for v in lims[reading]]
        base = L[0]
        out = {}
        for i, (name, _, _) in enumerate(var):
            a, b = L[1 + 2 * i], L[2 + 2 * i]
            out[name] = {m: (a[m] - b[m]) / d_ln for m in EXCITATIONS}
        lo, hi = L[-2], L[-1]
        if reading == "literal":
            out["height"] = {m: (hi[m] - lo[m]) / (2 * EPS) for m in EXCITATIONS}
        else:  # lo is the floor point itself, hi the point dh above it
            out["height"] = {m: (hi[m] - lo[m]) / EPS for m in EXCITATIONS}
        # a rail without steps (sinusoidal, triangular) is not shaped: its rail is the printed
        # one, so the rise time cannot change it (the batch's rounding would show 1e-16)
        out["rise"] = {
            m: math.log(ramped[reading][0][m]) - base[m] if m in SHAPED else 0.0
            for m in EXCITATIONS
        }
        rows.append(out)
    return {
        "inputs": [
            {"id": i, "label": label, "kind": kind, "literal": rows[0][i], "instrument": rows[1][i]}
            for i, label, kind in INPUTS
        ],
        "base": {"literal": lims["literal"][0], "instrument": lims["instrument"][0]},
        "eps": EPS,
        "rise_time_ms": rise_time_s(p) * 1e3,
        "rise_length_mm": c * 1e3,
        "models": list(EXCITATIONS),
        "finite_rise": finite_rise_limits(p, s),
    }


def finite_rise_limits(p: Parameters, s: Settings, max_iter: int = 12) -> dict:
    """Fig. 10's limit amplitudes with the roller's envelope over the steps and pulses.

    Keys: ``literal``, ``instrument`` {model: mm} (the sinusoidal and triangular rails have no
    step: their printed values), ``iterations`` {literal, instrument}, ``rise_time_ms`` {reading:
    {model: the rise time of a step of the limit amplitude}}, ``radius_mm``.
    """
    base = rd.limit_amplitudes([p], s)
    env = s.replace(rise="envelope")
    out: dict = {"iterations": {}, "rise_time_ms": {}, "radius_mm": p.r0 * 1e3}
    for reading in ("literal", "instrument"):
        H = dict(base[reading][0])
        for it in range(1, max_iter + 1):  # noqa: B007 (the count is reported)
            got = {}
            for m in ("stepped", "pulsed"):
                h = H[m] * 1e-3  # the roller's envelope over each step (rise = envelope)
                lim = rd.limit_amplitudes([p], env, readings=(reading,), amplitude=h)
                got[m] = lim[reading][0][m]
            moved = max(abs(got[m] / H[m] - 1) for m in got)
            H.update(got)
            if moved < RISE_TOL:
                break
        else:
            raise RuntimeError(f"finite rise ({reading}): no fixed point in {max_iter} iterations")
        out[reading] = H
        out["iterations"][reading] = it
        out["rise_time_ms"][reading] = {
            m: rise_time_s(p, H[m] * 1e-3) * 1e3 for m in ("stepped", "pulsed")
        }
    return out


__all__ = ["EPS", "INPUTS", "compute_sensitivity", "finite_rise_limits", "rise_time_s"]
