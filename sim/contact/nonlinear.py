"""The nonlinear response of the car on its tyres, with lift-off: which engine integrates it.

The model (:class:`sim.contact.hertz.HertzSystem`, :class:`~sim.contact.hertz.Rail`, the tyre force,
the lift-off resolution) is :mod:`sim.contact.hertz`'s; two engines integrate it: the stacked one
(:mod:`sim.contact.contact_stepper`, many cases in one integration) and the piecewise one
(:mod:`sim.contact.contact_pieces`: ``lsoda`` restarted at every located switch, or ``solve_ivp``
with event location).  :func:`simulate` chooses between them, so that neither engine imports the
other's caller; :func:`case_response` runs one case of :mod:`sim.cases.run` on it.

Examples
--------
>>> from elevib.sim.model.params import load_parameters
>>> from elevib.sim.cases.run import Settings
>>> from elevib.sim.contact.nonlinear import case_response
>>> r = case_response(load_parameters(), "stepped", "unilateral", 1e-3, Settings(duration=2.0))
>>> r.liftoff_count()
[0, 0, 0, 0]
"""

from __future__ import annotations

import numpy as np

from elevib.sim.contact import contact_stepper as cs
from elevib.sim.contact.contact_pieces import simulate_pieces
from elevib.sim.contact.hertz import ATOL, RTOL, HertzResponse, HertzSystem, Rail, work_estimate
from elevib.sim.model.params import Parameters

__all__ = ["BACKENDS", "case_response", "simulate", "simulate_rails"]


BACKENDS = ("stacked", "lsoda", "solve_ivp")


def simulate(
    sys: HertzSystem,
    rail: Rail,
    t: np.ndarray,
    rtol: float | None = None,
    atol: float = ATOL,
    energy: bool = False,
    backend: str = "stacked",
    method: str = "DOP853",
) -> HertzResponse:
    """Integrate the Hertz model from rest (``P = P' = 0``) and sample it on ``t``.

    Parameters
    ----------
    sys : HertzSystem
    rail : Rail
        Must cover ``[t[0], t[-1]]``; ``t[0]`` must be its first knot.
    t : ndarray
        Increasing sample times.
    rtol, atol : float
        Tolerances of the integrator (``rtol`` default: :data:`RTOL`, or
        :data:`sim.contact.contact_stepper.RTOL` for the stacked engine).
    energy : bool
        Also integrate the work of the rails and the dissipation (two extra states).
    backend : {"stacked", "lsoda", "solve_ivp"}
        See the module doc: ``"stacked"`` (default, fastest; ``"lsoda"`` when ``c1 > 0``),
        ``"lsoda"`` (the reference: restarted at every located switch) or ``"solve_ivp"`` (event
        location at every step; the slow, independent reference of the tests).
    method : str
        ``solve_ivp`` method for ``backend="solve_ivp"``.

    Returns
    -------
    HertzResponse
    """
    return simulate_rails(sys, [rail], t, rtol, atol, energy, backend, method)[0]


def simulate_rails(
    sys: HertzSystem,
    rails: list[Rail],
    t: np.ndarray,
    rtol: float | None = None,
    atol: float = ATOL,
    energy: bool = False,
    backend: str = "stacked",
    method: str = "DOP853",
) -> list[HertzResponse]:
    """:func:`simulate` of every rail of ``rails`` (the same arguments), in their order.

    The stacked engine integrates them all at once (one integration of every case, each
    meeting ``rtol``); with tyre damping (``c1 > 0``) it cannot, and ``"stacked"`` then runs
    each rail by ``"lsoda"``.  The other engines run rail by rail.  :func:`simulate` is this
    for one rail.
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend = {backend!r}: must be one of {', '.join(BACKENDS)}")
    if backend == "stacked" and not sys.c1:
        rt = cs.RTOL if rtol is None else rtol
        return cs.simulate_many(sys, list(rails), t, rtol=rt, atol=atol, energy=energy)
    engine = "lsoda" if backend == "stacked" else backend
    rt = RTOL if rtol is None else rtol
    return [simulate_pieces(sys, r, t, rt, atol, energy, engine, method) for r in rails]


def case_response(
    params: Parameters, excitation: str, distribution: str, amplitude: float, settings
) -> HertzResponse:
    """One case of :mod:`sim.cases.run` (rail model, distribution, ``H`` [m], ``Settings``) with
    Hertz contact, from rest; ``settings.initial_state`` must be ``"rest"``."""
    from elevib.sim.cases.run import check_case
    from elevib.sim.engines.solver import time_grid

    check_case(excitation, distribution, amplitude)
    if settings.initial_state != "rest":
        raise ValueError(
            f"initial_state = {settings.initial_state!r}: the Hertz model starts from rest only"
        )
    if getattr(settings, "rise", "step") != "step":
        raise ValueError(
            f"rise = {settings.rise}: the Hertz contact takes the printed rails (rise = step); "
            "the roller's envelope is a linear-contact option"
        )
    work_estimate(params, settings)
    # The samples resolve the modes as for the linear model (sim.cases.run warns the same way).
    import warnings

    from elevib.sim.cases.run import ResolutionWarning, case_system, resolution_check

    for msg in resolution_check(case_system(params, settings), settings.fs):
        warnings.warn(msg, ResolutionWarning, stacklevel=2)
    system = HertzSystem.from_parameters(params, height=settings.height)
    rail = Rail.build(
        params,
        excitation,
        distribution,
        amplitude,
        settings.duration,
        period=settings.period,
        lead=settings.lead,
    )
    return simulate(system, rail, time_grid(settings.duration, settings.fs))
