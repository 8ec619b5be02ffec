"""Finite-rise steps: what the roller's centre follows over a step or a pulse of the rail.

Eqs. (7) and (8) give the rail steps that rise in zero distance.  A roller of radius ``r0`` cannot
follow that: its centre follows the *envelope* of the rail surface.  Meeting a step of height
``H`` that rises towards it, the roller touches the edge when its centre is
``c = sqrt(2 r0 H - H^2)`` before it, and its centre rises along a circular arc,

    u(s) = H - r0 + sqrt(r0^2 - (s_edge - s)^2),   s_edge - c <= s <= s_edge,

reaching ``H`` when it is over the edge; leaving a step that falls away it rolls over the edge
along the mirrored arc, over ``c`` after it.  At ``v0`` the rise takes ``c / v0``: an 80 mm roller
climbs a 1 mm step over 12.6 mm of travel, about 5 ms at 2.5 m/s, comparable to the 12 ms period
of the 83 Hz roller modes.  (Positive rail values are taken as towards the roller; the arcs are
placed accordingly.)

:func:`finite_rise` replaces each jump of a flat-stepped periodic profile (the stepped and pulsed
models) by that arc, or by a straight ramp of a given length (a step's *rise time* times
``v0``), as piecewise-linear segments; the result is again a
:class:`sim.rails.excitation.PeriodicPiecewiseLinear`, so the solvers treat it exactly like the
printed models.  The arc depends on ``H`` (``c ~ sqrt(H)``): a rail with the envelope is not linear
in ``H``.
"""

from __future__ import annotations

import math

import numpy as np

from elevib.sim.limits import check_choice
from elevib.sim.rails.excitation import PeriodicPiecewiseLinear, make_profile

__all__ = [
    "ARC_SEGMENTS",
    "STEPPED_MODELS",
    "envelope_length",
    "finite_rise",
    "rail_profile",
]

#: The rail models with steps: the only ones the envelope changes.
STEPPED_MODELS = ("stepped", "pulsed")

#: Straight segments approximating one arc (the chord error is below 0.2 % of H with 16).
ARC_SEGMENTS = 16


def envelope_length(radius: float, height: float) -> float:
    """Travel ``c = sqrt(2 r0 H - H^2)`` [m] over which a roller of radius ``r0`` climbs a step
    of height ``H`` (both [m], ``0 <= H <= r0``).

    >>> round(envelope_length(0.08, 0.001) * 1e3, 2)
    12.61
    """
    if not (math.isfinite(radius) and radius > 0):
        raise ValueError(f"radius = {radius!r} m: must be a finite number > 0")
    if not (math.isfinite(height) and 0 <= height <= radius):
        raise ValueError(f"height = {height!r} m: must be in [0, radius = {radius:g}] m")
    return math.sqrt(2 * radius * height - height**2)


def finite_rise(
    profile: PeriodicPiecewiseLinear,
    radius: float | None = None,
    length: float | None = None,
    segments: int = ARC_SEGMENTS,
) -> PeriodicPiecewiseLinear:
    """``profile`` with each jump replaced by the roller's arc (``radius`` [m]) or by a straight
    ramp over ``length`` [m] (give one of the two).

    The profile must be flat next to each jump (the stepped and pulsed models are), and each
    transition must fit in the flat part before (a rise) or after (a fall) its jump.
    """
    if (radius is None) == (length is None):
        raise ValueError("finite_rise: give radius (the roller's arc) or length (a ramp)")
    P = profile.period
    ph = list(profile.phases)
    left, right = list(profile.left), list(profile.right)
    n = len(ph)
    # each jump's transition length [m]: a rise lies in the flat part before it, a fall after
    trans = {}
    for k in range(n):
        jump = right[k] - left[k]
        if jump != 0:
            c = envelope_length(radius, abs(jump)) if radius is not None else float(length)
            if not (math.isfinite(c) and c >= 0):
                raise ValueError(
                    f"finite_rise: length = {length!r} m: must be a finite number >= 0"
                )
            trans[k] = (c, jump > 0)
    for j in range(n):  # the flat part from knot j to knot j + 1 holds its transitions
        nxt = (j + 1) % n
        seg = ((ph[nxt] if nxt else 1.0) - ph[j]) * P
        used = 0.0
        if j in trans and not trans[j][1]:
            used += trans[j][0]
        if nxt in trans and trans[nxt][1]:
            used += trans[nxt][0]
        if used and right[j] != left[nxt]:
            raise ValueError(f"{profile.name}: the profile is not flat next to its jump")
        if used >= seg:
            raise ValueError(
                f"{profile.name}: transitions over {used * 1e3:.3g} mm do not fit in the "
                f"{seg * 1e3:.3g} mm flat part next to their jumps"
            )
    knots: list[tuple[float, float]] = []  # (phase, value), continuous profile
    for k in range(n):
        if k not in trans:
            knots.append((ph[k], right[k]))
            continue
        c, rise = trans[k]
        h = abs(right[k] - left[k])
        d = np.linspace(0.0, c, segments + 1) if c > 0 else np.array([0.0])
        if radius is not None:
            up = h - radius + np.sqrt(np.maximum(radius**2 - (c - d) ** 2, 0.0))  # 0 -> h
            up[0], up[-1] = 0.0, h
        else:
            up = h * d / c if c > 0 else np.array([h])
        lo, hi = (left[k], right[k]) if rise else (right[k], left[k])
        if rise:  # from lo at ph - c to hi at ph
            knots += [(ph[k] - (c - x) / P, lo + u) for x, u in zip(d, up, strict=True)]
        else:  # from hi at ph to lo at ph + c (the mirrored arc)
            knots += [(ph[k] + x / P, lo + u) for x, u in zip(d, up[::-1], strict=True)]
    knots = [((q % 1.0) if q < 0 or q >= 1.0 else q, v) for q, v in knots]
    knots.sort()
    phases = np.array([q for q, _ in knots])
    values = np.array([v for _, v in knots])
    keep = np.concatenate(([True], np.diff(phases) > 1e-15))
    phases, values = phases[keep], values[keep]
    if phases[0] != 0.0:  # the period starts at phase 0: add the profile's value there
        i = int(np.searchsorted(phases, 0.0))
        v0 = float(np.interp(0.0, np.r_[phases[-1] - 1.0, phases], np.r_[values[-1], values]))
        phases, values = np.insert(phases, i, 0.0), np.insert(values, i, v0)
    return PeriodicPiecewiseLinear(
        P, tuple(phases), tuple(values), tuple(values), f"{profile.name} (finite rise)"
    )


def rail_profile(
    excitation: str,
    amplitude: float,
    params,
    period: float | None = None,
    rise: str = "step",
):
    """The rail profile of a case as the roller's centre meets it: the printed model of
    Eqs. (5)-(8) (:func:`sim.rails.excitation.make_profile`) for ``rise="step"``; for
    ``rise="envelope"`` each step and pulse shaped by the roller's arc (radius ``params.r0``,
    :func:`finite_rise`).  The sinusoidal and triangular rails have no step: the printed ones
    either way.

    The one place where a rail model and a ``rise`` become a profile: :func:`sim.cases.run.
    case_rails` and the vectorised rails of the sweeps (:func:`sim.rails.rail_samples.
    sample_rails_many`) take their profile from here.

    Raises
    ------
    ValueError
        One line naming ``rise`` when it is not a choice, or ``H`` when the envelope cannot be
        formed (a step higher than the roller's radius, or transitions that do not fit between
        the steps).

    Examples
    --------
    >>> from elevib.sim.model.params import load_parameters
    >>> p = load_parameters()
    >>> rail_profile("stepped", 1e-3, p, rise="envelope").name
    'stepped (finite rise)'
    >>> type(rail_profile("sinusoidal", 1e-3, p, rise="envelope")).__name__  # no step: as printed
    'SinusoidalProfile'
    """
    check_choice(rise, "rise", "rise")
    prof = make_profile(excitation, amplitude, params.delta_l, period)
    if rise == "step" or excitation not in STEPPED_MODELS or amplitude == 0:
        return prof
    if not amplitude <= params.r0:
        raise ValueError(
            f"amplitude H = {amplitude * 1e3:g} mm: with rise = envelope it must be at most the "
            f"roller's radius r0 = {params.r0 * 1e3:g} mm (the roller climbs the step)"
        )
    try:
        return finite_rise(prof, radius=params.r0)
    except ValueError as exc:
        raise ValueError(f"amplitude H = {amplitude * 1e3:g} mm, rise = envelope: {exc}") from None
