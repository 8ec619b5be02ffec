"""Figs. 11-14 as the instrument reads them: the compute target ``instrument_sweeps``.

The same sweeps as Figs. 11-14 (stepped rail for velocity, load and shoe spacing; the four rail
models for k2; unilateral, ``H`` = the file's ``[run] amplitude``), each point read as the rest
of the report's instrument column reads a car (:func:`reports.results.readings.instrument_per_mm`):
at the floor point ``h = -l2`` of that car, in the periodic steady state, Wd-weighted after
:data:`~reports.data.sweep_ranges.WARMUP_S` s of steady running, its ISO 18738-1 maximum
peak-to-peak and A95.

A sweep point is judged by its **utilisation**: the larger of max / 0.20 m/s² and A95 / 0.15
m/s² (each reading against its own GB/T 10058 limit), so that 1 is the limit, as the
instrument's limit amplitudes of Fig. 10 are the lower of the two.  Each curve is described by
the one rule set of :func:`sim.studies.curves.describe` (trend, prominent interior extrema, the
noise floor) and its first upward crossing of 1.

The grids are those of :mod:`reports.data.sweep_ranges` (every point for velocity and load,
every second for spacing, every fourth for k2: :data:`STRIDES`: a steady-state reading costs a
record twice as long as the literal one and a Wd filter); the steps are stated in the data
(``step``).
"""

from __future__ import annotations

import numpy as np

from elevib.reports.data.sweep_ranges import (
    DISTRIBUTION,
    K2_VALUES,
    LOADS,
    SPACINGS,
    VELOCITIES,
    WARMUP_S,
)
from elevib.reports.results.readings import instrument_per_mm
from elevib.sim.cases.settings import Settings
from elevib.sim.model.params import Parameters
from elevib.sim.rails.excitation import DEFAULT_PERIODS, EXCITATIONS
from elevib.sim.readings.metrics import GBT10058_LIMITS
from elevib.sim.studies import curves
from elevib.sim.studies.sweep import VARIABLES, apply_variable

__all__ = ["CHUNK", "STRIDES", "compute_instrument_sweeps", "instrument_sweep", "utilisation"]

#: Every how many points of the literal sweep's grid the instrument reads (velocity, load,
#: spacing, k2).
STRIDES = {"velocity": 1, "load": 1, "spacing": 2, "k2": 4}


#: Sweep points read in one call of the block engine: the Wd filter oversamples each record
#: fourfold, so a call holds about CHUNK x 4 x 40 001 samples of it (measured for Table 1: the
#: target peaks at 255 MB resident in chunks of 24, at 634 MB with a sweep in one call).
CHUNK = 24


def utilisation(max_pp: np.ndarray, a95: np.ndarray) -> np.ndarray:
    """The governing share of the GB/T 10058 limits: max(max / 0.20, A95 / 0.15).

    >>> float(utilisation(np.array([0.1]), np.array([0.12]))[0])
    0.8
    """
    lim = GBT10058_LIMITS["horizontal"]
    return np.maximum(np.asarray(max_pp) / lim["max"], np.asarray(a95) / lim["a95"])


def _first_crossing(u: np.ndarray, x: np.ndarray) -> float | None:
    """The first upward crossing of 1 (linear interpolation), None when not reached."""
    try:
        return float(curves.crossing_by_interpolation(u, x, 1.0))
    except ValueError:
        return None


def instrument_sweep(
    p: Parameters, s: Settings, variable: str, values: np.ndarray, models=("stepped",)
) -> dict:
    """One sweep (``variable`` of :data:`sim.studies.sweep.VARIABLES`, ``values`` in its unit)
    read by the instrument at ``H`` = ``p.amplitude``, each rail model of ``models``:
    ``{model: {max_pk_pk, a95_pk_pk, utilisation, governed_by, crossing, above_at_start, trend,
    extrema, maximum, minimum, coverage, noise}}``."""
    scale = VARIABLES[variable].scale
    ps = [apply_variable(p, variable, float(v) * scale) for v in values]
    h_mm = p.amplitude * 1e3
    out = {}
    for m in models:  # a model and CHUNK points at a time: their weighted records held at once
        per_mm = np.concatenate(
            [
                instrument_per_mm(ps[i : i + CHUNK], s, excitations=(m,))[0]
                for i in range(0, len(ps), CHUNK)
            ]
        )  # (points, 2)
        mx, a95 = per_mm[:, 0] * h_mm, per_mm[:, 1] * h_mm
        u = utilisation(mx, a95)
        out[m] = {
            "max_pk_pk": mx,
            "a95_pk_pk": a95,
            "utilisation": u,
            "governed_by": [
                "max" if a >= b else "A95"
                for a, b in zip(
                    mx / GBT10058_LIMITS["horizontal"]["max"],
                    a95 / GBT10058_LIMITS["horizontal"]["a95"],
                    strict=True,
                )
            ],
            "crossing": _first_crossing(u, values),
            "above_at_start": bool(u[0] >= 1.0),
            **curves.describe(values, u),
        }
    return out


def compute_instrument_sweeps(p: Parameters, s: Settings) -> dict:
    """Keys: ``velocity``, ``load``, ``spacing``, ``k2``, each ``{"x", "step", "models":
    {model: {max_pk_pk, a95_pk_pk, utilisation, governed_by, crossing, above_at_start, trend,
    extrema, maximum, minimum, coverage, noise}}}``; ``velocity`` also ``frequency_hz`` (v0 over
    the stepped period used); ``limits``, ``warmup_s``, ``H_mm``, ``distribution``,
    ``height`` (the rule: each car's floor).
    """
    grids = {
        "velocity": VELOCITIES[:: STRIDES["velocity"]],
        "load": LOADS[LOADS <= p.rated_load][:: STRIDES["load"]],
        "spacing": SPACINGS[:: STRIDES["spacing"]],
        "k2": K2_VALUES[:: STRIDES["k2"]],
    }
    out: dict = {}
    for name, x in grids.items():
        models = EXCITATIONS if name == "k2" else ("stepped",)
        out[name] = {
            "x": x,
            "unit": VARIABLES[name].unit,
            "step": float(x[1] - x[0]),
            "models": instrument_sweep(p, s, name, x, models),
        }
    period = s.period or DEFAULT_PERIODS["stepped"] * p.delta_l
    out["velocity"]["frequency_hz"] = grids["velocity"] / period
    out.update(
        limits=dict(GBT10058_LIMITS["horizontal"]),
        warmup_s=WARMUP_S,
        H_mm=p.amplitude * 1e3,
        distribution=DISTRIBUTION,
        height="floor: h = -l2 of each car",
    )
    return out
