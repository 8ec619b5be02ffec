"""Parameter sweeps behind Figs. 10-14: stream one metric per point, never whole time series.

A sweep varies one quantity of a case (the other ones fixed) and yields ``(value, metric)``
pairs as it goes, so that memory stays at one record whatever the number of points.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass

import numpy as np

from elevib.sim.excitation import PiecewiseLinear
from elevib.sim.params import Parameters
from elevib.sim.run import (
    Settings,
    case_inputs,
    case_system,
    check_budget,
    check_case,
    metric,
    response,
)

#: Sweeps of at least this many points import ``scipy.signal`` for its faster ``lfilter``.
LFILTER_POINTS = 750


@dataclass(frozen=True)
class Variable:
    """A quantity a sweep can vary.

    Attributes
    ----------
    name : str
        Key used on the command line and in results.
    unit : str
        Unit of the values the user gives (the paper's unit).
    scale : float
        Factor from that unit to SI.
    doc : str
        What changes, and how.
    quantity : str
        The row of :data:`elevib.sim.limits.RANGES` its values are checked against.
    """

    name: str
    unit: str
    scale: float
    doc: str
    quantity: str = "positive"


VARIABLES: dict[str, Variable] = {
    "amplitude": Variable(
        "amplitude", "mm", 1e-3, "excitation amplitude H (Fig. 10)", quantity="amplitude"
    ),
    "velocity": Variable(
        "velocity",
        "m/s",
        1.0,
        "running velocity v0; the rail's spatial period is fixed, so the "
        "excitation frequency is v0 / period (Fig. 11)",
        quantity="velocity",
    ),
    "load": Variable(
        "load",
        "kg",
        1.0,
        "passenger load; m0 = cabin and frame + load + 4 m_b (Fig. 12)",
        quantity="load",
    ),
    "spacing": Variable(
        "spacing",
        "m",
        1.0,
        "shoe spacing L = l1 + l2 with the centroid fixed, see Parameters.with_spacing (Fig. 13)",
        quantity="distance",
    ),
    "k2": Variable(
        "k2", "N/mm", 1e3, "guide-shoe spring stiffness k2 (Fig. 14)", quantity="stiffness"
    ),
}


def apply_variable(params: Parameters, variable: str, value_si: float) -> Parameters:
    """``params`` with ``variable`` set to ``value_si`` (SI; not for the amplitude)."""
    if variable == "velocity":
        return params.replace(v0=value_si)
    if variable == "load":
        return params.with_load(value_si)
    if variable == "spacing":
        return params.with_spacing(value_si)
    if variable == "k2":
        return params.replace(k2=value_si)
    raise ValueError(f"variable = {variable!r}: must be one of {', '.join(VARIABLES)}")


@dataclass(frozen=True)
class SweepPoint:
    """One point of a sweep: the value in the variable's unit and the metric [m/s^2]."""

    value: float
    metric: float


def sweep(
    variable: str,
    values: Iterable[float],
    excitation: str = "stepped",
    distribution: str = "unilateral",
    amplitude: float = 1e-3,
    params: Parameters | None = None,
    settings: Settings | None = None,
    progress: Callable[[int], None] | None = None,
    engine: str = "auto",
) -> Iterator[SweepPoint]:
    """Vary one quantity and stream the cabin's peak-to-peak metric.

    Parameters
    ----------
    variable : {"amplitude", "velocity", "load", "spacing", "k2"}
        What to vary (:data:`VARIABLES`).
    values : iterable of float
        Values in the variable's unit (mm, m/s, kg, m, N/mm).
    excitation, distribution, amplitude :
        The fixed part of the case (amplitude in m; ignored for an amplitude sweep).
    params : Parameters, optional
        Default: Table 1.
    settings : Settings, optional
        Record and metric choices.
    progress : callable, optional
        Called with the number of points done after each point.
    engine : {"auto", "lapack", "lfilter"}
        Recurrence engine of the solver.  ``"auto"`` takes ``"lfilter"`` (about 0.8 ms faster
        a response) when ``scipy.signal`` is already imported or the sweep has at least
        :data:`LFILTER_POINTS` points, which pay for its 0.6 s import; else ``"lapack"``.

    Yields
    ------
    SweepPoint
    """
    if variable not in VARIABLES:
        raise ValueError(f"variable = {variable!r}: must be one of {', '.join(VARIABLES)}")
    if params is None:
        from elevib.sim.params import load_parameters

        params = load_parameters()
    settings = settings or Settings()
    check_case(excitation, distribution, amplitude)
    if engine == "auto":
        n = len(values) if hasattr(values, "__len__") else 0
        engine = "lfilter" if ("scipy.signal" in sys.modules or n >= LFILTER_POINTS) else "lapack"
    scale = VARIABLES[variable].scale
    check_budget(params, excitation, settings)
    system = case_system(params, settings) if variable == "amplitude" else None
    # Rails that the variable does not change are built once (k2 and load change only the
    # system; an amplitude scales the unit-amplitude rails exactly).
    fixed = None
    if variable in ("k2", "load"):
        fixed = case_inputs(params, excitation, distribution, amplitude, settings)
    elif variable == "amplitude":
        fixed = case_inputs(params, excitation, distribution, 1.0, settings)
    for n, v in enumerate(values, start=1):
        v = float(v)
        if not np.isfinite(v):
            raise ValueError(f"{variable} value {v!r}: must be finite")
        inputs = fixed
        if variable == "amplitude":
            p, amp, sys_ = params, v * scale, system
            rails = fixed[0]
            inputs = (
                PiecewiseLinear(rails.t, rails.left * amp, rails.right * amp),
                fixed[1].scaled(amp),
            )
        else:
            p, amp = apply_variable(params, variable, v * scale), amplitude
            sys_ = case_system(p, settings)
        r = response(
            p,
            excitation,
            distribution,
            amp,
            settings,
            outputs="a_h",
            system=sys_,
            final_state=False,
            engine=engine,
            inputs=inputs,
        )
        point = SweepPoint(v, metric(r.y[0], settings))
        if progress is not None:
            progress(n)
        yield point


def sweep_array(variable: str, values: Iterable[float], **case) -> np.ndarray:
    """The metrics of :func:`sweep` as an array (same order as ``values``)."""
    return np.array([pt.metric for pt in sweep(variable, values, **case)])
