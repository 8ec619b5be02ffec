"""The report's "Your rails" section: the user's rails from the ``[rails]`` table, simulated.

The compute target ``rails`` (``data/rails.json`` and ``data/rails_series.csv``).  With a
``[rails]`` table in the parameter file (:func:`elevib.sim.rails.survey.load_rails_table`: two
survey CSVs, or a lateral-deviation PSD table and a seed), the car runs on those rails at a small
sweep of speeds around its rated speed ``[run] v0`` (:data:`SPEED_FACTORS`), every speed on the same
record (as Fig. 11: the same duration at every speed), all speeds in one call of the engine
interface (:func:`elevib.sim.engines.dispatch.responses`: one system's full responses, the
batched recurrences), twice:

* **paper-literal**: at the centroid, from rest, ``max - min`` of the unweighted record (the
  paper's "maximum peak-to-peak value", against 0.20 m/s^2);
* **instrument**: at the floor (the bottom-shoe level ``h = -l2``, as
  :mod:`elevib.reports.data.instrument_results`), from the static equilibrium on the rails at
  ``t = 0`` (surveyed rails are not periodic, so the periodic steady state of the paper's rails
  is not available; the static start has no start-up kick), Wd-weighted over the whole record
  (:mod:`elevib.sim.readings.weighting`), then the ISO 18738-1 maximum peak-to-peak of adjacent
  zero-crossing peaks and their A95 (:mod:`elevib.sim.readings.metrics`), against GB/T 10058's 0.20
  m/s^2 (max) and 0.15 m/s^2 (A95).

Record: :data:`RECORD_S` seconds, or less when the rails do not reach that far at the highest
speed of the sweep (then the longest record they cover, on the sampling grid); shorter than
:data:`MIN_RECORD_S` is an error naming the rail file.  Without a ``[rails]`` table the data
file is ``{"present": false}`` and the section says how to add one.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from elevib.sim.cases.plan import Rail, case_batch_responses, plan_cases
from elevib.sim.cases.run import Settings, case_system
from elevib.sim.engines.solver import time_grid
from elevib.sim.model.params import Parameters
from elevib.sim.rails.rail_files import RailError
from elevib.sim.rails.survey import Rails, load_rails_table
from elevib.sim.readings import metrics as mt
from elevib.sim.readings import weighting as wt
from elevib.sim.readings.metrics import GBT10058_LIMITS, LIMIT

#: Speeds of the sweep, as fractions of the rated speed (0.5 to 1.25 in steps of 0.05; 1 exactly
#: in it: 20 / 20).
SPEED_FACTORS = np.arange(10, 26) / 20.0
#: The longest record [s] (the paper's 20 s).
RECORD_S = 20.0
#: The shortest record [s] a report on the rails is made from.
MIN_RECORD_S = 2.0


def record_length(rails: Rails, p: Parameters, v_max: float, fs: float, longest: float) -> float:
    """The record [s]: ``longest``, or the longest the rails cover at ``v_max`` (on the grid)."""
    lo, hi = rails.span()
    s0 = rails.start_position()
    room = (hi - s0 if rails.direction == "up" else s0 - lo) - p.L
    duration = min(longest, math.floor(room / v_max * fs * (1 + 1e-12)) / fs)
    if duration < MIN_RECORD_S:
        raise RailError(
            f"{rails.names[0]}, {rails.names[1]}: the rails cover {max(room + p.L, 0.0):g} m "
            f"from the start ({rails.direction}); the report's speed sweep up to {v_max:g} m/s "
            f"needs at least {v_max * MIN_RECORD_S + p.L:g} m ({MIN_RECORD_S:g} s with shoe "
            f"spacing {p.L:g} m)"
        )
    return duration


def _verdicts(values: dict[str, float], limits: dict[str, float]) -> dict[str, str]:
    """``"pass"`` when a value does not exceed its limit (GB/T 10058), else ``"fail"``."""
    return {k: "pass" if values[k] <= limits[k] else "fail" for k in limits}


def _first_above(speeds: np.ndarray, values: np.ndarray, limit: float) -> float | None:
    """The lowest swept speed whose value exceeds ``limit`` (None when none does)."""
    above = np.flatnonzero(values > limit)
    return float(speeds[above[0]]) if above.size else None


def simulate_speeds(
    rails: Rails, p: Parameters, speeds: np.ndarray, duration: float, fs: float
) -> dict[str, np.ndarray]:
    """Centroid-from-rest and floor-from-static responses at each speed, batched.

    One case planner (:func:`sim.cases.plan.case_batch_responses`): the surveyed rails at each
    speed (:meth:`sim.cases.plan.Rail.surveyed`), built once for both readings, against the
    centroid's system and the floor's; each system's speeds in one engine call.

    Returns ``t`` and ``centroid``, ``floor`` (unweighted, ``(speeds, N)``) [m/s^2].
    """
    literal = Settings(duration=duration, fs=fs)
    floor = literal.replace(height=-p.l2, initial_state="static")
    systems = [case_system(p, literal), case_system(p, floor)]
    cars = [p.replace(v0=float(v)) for v in speeds]
    runs = [Rail.surveyed(pv, rails, sh) for sh in (literal, floor) for pv in cars]
    n = len(cars)
    plan = plan_cases(systems, runs, np.repeat([0, 1], n), range(2 * n))
    y = np.array(case_batch_responses(plan)).reshape(2, n, -1)
    return {"t": time_grid(duration, fs), "centroid": y[0], "floor": y[1]}


def readings(centroid: np.ndarray, floor: np.ndarray, fs: float) -> dict:
    """The literal and instrument readings of one speed's responses [m/s^2]; also the weighted
    floor record."""
    weighted = wt.apply(floor, fs, wt.WD)
    pp = mt.adjacent_peak_to_peak(weighted)
    return {
        "literal": mt.peak_to_peak_literal(centroid),
        "max": float(np.max(pp)) if pp.size else math.nan,
        "a95": mt.a95_from_peak_to_peak(pp) if pp.size else math.nan,
        "weighted": weighted,
    }


def _profile(rails: Rails, side: int) -> dict:
    prof = (rails.left, rails.right)[side]
    return {"position_m": prof.positions, "deviation_mm": prof.values * 1e3}


def compute_rails(p: Parameters, s: Settings, params_file: str | Path | None, series: dict) -> dict:
    """The ``rails`` data file.

    Keys (with a ``[rails]`` table; otherwise only ``present: false``): ``present``,
    ``source`` (``"survey"`` or ``"psd"``), ``seed`` (random rails; else null), ``files``
    {left, right} (file names, no folders), ``direction``, ``start_m``, ``span_m``,
    ``profiles`` {left, right: {position_m, deviation_mm}}, ``run_m`` (the shaft stretch the
    shoes pass at the rated speed), ``v_rated``, ``duration_s``, ``fs``, ``record_s`` (the
    record asked for), ``record_shortened`` (the rails are shorter than that record needs),
    ``limits`` {literal, max, a95}, ``rated`` {literal, max, a95} and ``verdicts`` {literal,
    max, a95} ("pass"/"fail") at the rated speed, ``all_pass``, ``failing`` (the readings that
    fail there), ``speed_range`` [m/s], ``speed`` {speed_m_s, factor, literal, max, a95},
    ``first_fail_speed`` {literal, max, a95} (null when every swept speed passes),
    ``height_m`` (floor point), ``weighting``; series CSV columns ``t``, ``centroid`` (literal
    record), ``floor_wd`` (weighted floor record), at the rated speed.
    """
    rails = load_rails_table(params_file)
    if rails is None:
        return {"present": False}
    speeds = np.round(p.v0 * SPEED_FACTORS, 10)
    rated = int(np.flatnonzero(SPEED_FACTORS == 1.0)[0])  # exact: 20 / 20
    duration = record_length(rails, p, float(speeds[-1]), s.fs, min(s.duration, RECORD_S))
    y = simulate_speeds(rails, p, speeds, duration, s.fs)
    per_speed = [readings(c, f, s.fs) for c, f in zip(y["centroid"], y["floor"], strict=True)]
    limits = {"literal": LIMIT, **GBT10058_LIMITS["horizontal"]}
    at_rated = {k: per_speed[rated][k] for k in limits}
    curves = {k: np.array([r[k] for r in per_speed]) for k in limits}
    verdicts = _verdicts(at_rated, limits)
    series["t"] = y["t"]
    series["centroid"] = y["centroid"][rated]
    series["floor_wd"] = per_speed[rated]["weighted"]
    lo, hi = rails.needed(p, duration)
    return {
        "present": True,
        "source": rails.source,
        "seed": rails.seed,
        "files": {"left": Path(rails.names[0]).name, "right": Path(rails.names[1]).name},
        "direction": rails.direction,
        "start_m": rails.start_position(),
        "span_m": list(rails.span()),
        "profiles": {"left": _profile(rails, 0), "right": _profile(rails, 1)},
        "run_m": [lo, hi],
        "v_rated": p.v0,
        "duration_s": duration,
        "fs": s.fs,
        "record_s": min(s.duration, RECORD_S),
        "record_shortened": bool(duration < min(s.duration, RECORD_S)),
        "limits": limits,
        "rated": at_rated,
        "verdicts": verdicts,
        "all_pass": all(v == "pass" for v in verdicts.values()),
        "failing": [k for k, v in verdicts.items() if v == "fail"],
        "speed_range": [float(speeds[0]), float(speeds[-1])],
        "speed": {"speed_m_s": speeds, "factor": SPEED_FACTORS, **curves},
        "first_fail_speed": {k: _first_above(speeds, curves[k], limits[k]) for k in limits},
        "height_m": -p.l2,
        "weighting": "Wd",
    }


__all__ = ["MIN_RECORD_S", "RECORD_S", "SPEED_FACTORS", "compute_rails", "record_length"]
