"""The simulated rides read as a ride-quality instrument reads them (issue 12).

:func:`compute_instrument` is the compute target ``instrument`` (``data/instrument.json``);
:func:`section` turns that data file into the ``instrument`` entry of ``results.json`` that
``templates/_instrument.j2`` words.

The instrument reading of each rail model (unilateral rail error, as Fig. 10):

* **where**: at the floor measuring point, taken at the bottom-shoe level ``h = -l2`` below the
  centroid (-1.5 m for Table 1).  The model's cabin is a rigid body between its shoes
  (``sim.cases.run.case_system`` allows ``-l2 <= h <= l1``) and a car's floor sits at the bottom of
  the car frame, next to the bottom shoes; ISO 18738-1 puts the transducer on the floor.
* **when**: in steady running: the exact periodic steady state of the model
  (``initial_state = "periodic"``), so no start-up transient; the Wd filter is run over
  :data:`WARMUP_S` seconds of that steady state first, so that its own start-up is gone too.
* **what**: the Wd-weighted horizontal acceleration (:mod:`sim.readings.weighting`), its ISO 18738-1
  maximum peak-to-peak and A95 (:mod:`sim.readings.metrics`) over the record, per mm of H (the model
  is linear in H), and the amplitudes at which each reaches its GB/T 10058 limit (0.20 m/s^2 on the
  maximum, 0.15 m/s^2 on the A95).

Beside it, the paper-literal reading (centroid, from rest, max - min of the unweighted record)
and the times at which its maximum and minimum occur.
"""

from __future__ import annotations

import numpy as np

from elevib.reports.data.sweep_ranges import DISTRIBUTION, H_REF, WARMUP_S
from elevib.sim.cases.settings import Settings
from elevib.sim.model.params import Parameters
from elevib.sim.rails.excitation import EXCITATIONS
from elevib.sim.readings import metrics as mt
from elevib.sim.readings import weighting as wt
from elevib.sim.readings.metrics import GBT10058_LIMITS, LIMIT
from elevib.sim.readings.ride import lowpass_10hz

#: Extremes of the literal record earlier than this [s] are the start-up kick.
KICK_S = 0.5


def _floor_reading(p: Parameters, s: Settings, ex: str) -> dict[str, float]:
    from elevib.sim.cases.run import response  # the solver (SciPy): the data step only, not results

    sh = s.replace(height=-p.l2, initial_state="periodic", duration=s.duration + WARMUP_S)
    a = response(p, ex, DISTRIBUTION, H_REF, sh, final_state=False)["a_h"]
    n0 = int(round(WARMUP_S * s.fs))
    w = wt.apply(a, s.fs, wt.WD)[n0:]
    pp_w = mt.adjacent_peak_to_peak(w)
    return {
        "max_pk_pk": float(np.max(pp_w)),
        "a95_pk_pk": mt.a95_from_peak_to_peak(pp_w),
        "unweighted_max_pk_pk": mt.max_peak_to_peak(a[n0:]),
    }


def compute_instrument(p: Parameters, s: Settings) -> dict:
    """Instrument and literal readings of the four rail models at H = 1 mm.

    Keys: ``models``; ``per_mm`` {model: {max_pk_pk, a95_pk_pk, unweighted_max_pk_pk,
    literal, literal_lowpass_10hz (max - min of the literal record low-passed at 10 Hz, zero
    phase)}} [m/s^2 per mm]; ``limit_mm`` {model: {max, a95, governing, literal}} [mm];
    ``extreme_times_s`` {model: {max, min}} of the literal record; ``limits`` {max, a95}
    (horizontal GB/T 10058) and ``literal_limit``; ``height_m``, ``initial_state``,
    ``warmup_s``, ``duration_s``, ``fs``, ``weighting``, ``distribution``, ``v0``.
    """
    from elevib.sim.cases.run import response

    lim = GBT10058_LIMITS["horizontal"]
    per_mm, limit_mm, times = {}, {}, {}
    for ex in EXCITATIONS:
        lit = response(p, ex, DISTRIBUTION, H_REF, s, final_state=False)["a_h"]
        r = _floor_reading(p, s, ex)
        r["literal"] = mt.peak_to_peak_literal(lit)
        r["literal_lowpass_10hz"] = mt.peak_to_peak_literal(lowpass_10hz(lit, s.fs))
        per_mm[ex] = r
        lm = {"max": lim["max"] / r["max_pk_pk"], "a95": lim["a95"] / r["a95_pk_pk"]}
        lm["governing"] = min(lm["max"], lm["a95"])
        lm["literal"] = LIMIT / r["literal"]
        limit_mm[ex] = lm
        times[ex] = {"max": int(np.argmax(lit)) / s.fs, "min": int(np.argmin(lit)) / s.fs}
    return {
        "models": list(EXCITATIONS),
        "per_mm": per_mm,
        "limit_mm": limit_mm,
        "extreme_times_s": times,
        "limits": dict(lim),
        "literal_limit": LIMIT,
        "height_m": -p.l2,
        "initial_state": "periodic",
        "warmup_s": WARMUP_S,
        "duration_s": s.duration,
        "fs": s.fs,
        "weighting": "Wd",
        "distribution": DISTRIBUTION,
        "v0": p.v0,
    }


def section(data: dict) -> dict:
    """The ``instrument`` entry of ``results.json``: the data file, plus what the words need
    (ratios, which extremes are the start-up kick, which limit governs)."""
    out = dict(data)
    out["ratio_to_literal"] = {
        m: data["limit_mm"][m]["governing"] / data["limit_mm"][m]["literal"] for m in data["models"]
    }
    out["governed_by"] = {
        m: "A95" if data["limit_mm"][m]["a95"] <= data["limit_mm"][m]["max"] else "max"
        for m in data["models"]
    }
    out["a95_is_max"] = [
        m
        for m in data["models"]
        if abs(data["per_mm"][m]["a95_pk_pk"] / data["per_mm"][m]["max_pk_pk"] - 1) < 1e-6
    ]
    out["extreme_kind"] = {
        m: {k: "start-up" if t < KICK_S else "later" for k, t in data["extreme_times_s"][m].items()}
        for m in data["models"]
    }
    out["kick_models"] = [
        m for m in data["models"] if "start-up" in out["extreme_kind"][m].values()
    ]
    out["spike_models"] = [m for m in data["models"] if "later" in out["extreme_kind"][m].values()]
    out["kick_s"] = KICK_S
    return out
