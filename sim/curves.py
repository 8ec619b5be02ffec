"""What a sampled curve says: its trend beyond the noise floor, its prominent extrema, its optimum.

A sweep (Figs. 11-14) is a curve sampled at a few dozen points.  Whether it "increases" or has a
"minimum at 5 m" is a statement about the curve that must survive ripples far below anything a
reader could see, and must not rest on one sample at the edge of the range.  The rules here are
the only ones the report uses, with one noise floor: a feature smaller than :data:`NOISE` of the
curve's range ``max(y) - min(y)`` neither breaks a trend nor makes an extremum.

- :func:`trend`: a curve *increases* when it ends higher than it starts and never falls by more
  than the noise floor below an earlier value (and symmetrically for *decreases*); otherwise it
  is *non-monotonic*; a curve whose range is below :data:`FLAT_TOL` of its level is *flat*.
- :func:`trend_coverage`: the largest share of the swept range over which a given trend holds
  (a trend that holds from a peak onwards, say).
- :func:`extrema`: interior local extrema whose topographic prominence is at least the noise
  floor.
- :func:`optimum`: the largest or smallest sample, flagged when it lies at an end of the sweep or
  is a single sample (no neighbour within the noise floor of it).

Examples
--------
>>> import numpy as np
>>> y = np.array([0.49, 0.40, 0.41, 0.30, 0.17])       # a small bump on the way down
>>> trend(y)
'decreasing'
>>> trend(y, tol=0.01)
'non-monotonic'
>>> round(trend_coverage(np.arange(5.0), [0.3, 0.5, 0.4, 0.2, 0.1], "decreasing"), 2)
0.75
>>> optimum(np.arange(5.0), y, "min")["at_edge"]
True
"""

from __future__ import annotations

import numpy as np

#: The noise floor, as a fraction of the curve's range: a reversal smaller than this is not a
#: change of trend, and an extremum must stand out by at least this much to be reported.
NOISE = 0.10
TREND_TOL = NOISE
PROMINENCE = NOISE
#: A curve whose range is below this fraction of its largest magnitude is flat.
FLAT_TOL = 1e-9

TRENDS = ("increasing", "decreasing", "non-monotonic", "flat")


def _range(y: np.ndarray) -> float:
    return float(np.max(y) - np.min(y))


def trend(y, tol: float = TREND_TOL) -> str:
    """``"increasing"``, ``"decreasing"``, ``"non-monotonic"`` or ``"flat"``.

    Parameters
    ----------
    y : array_like
        The curve's values in the order of the swept variable.
    tol : float
        Largest reversal, as a fraction of the range, that still counts as noise.
    """
    y = np.asarray(y, dtype=float)
    rng = _range(y)
    if rng <= FLAT_TOL * max(float(np.max(np.abs(y))), 1e-300):
        return "flat"
    fall_after_rise = float(np.max(np.maximum.accumulate(y) - y))
    rise_after_fall = float(np.max(y - np.minimum.accumulate(y)))
    if y[-1] > y[0] and fall_after_rise <= tol * rng:
        return "increasing"
    if y[-1] < y[0] and rise_after_fall <= tol * rng:
        return "decreasing"
    return "non-monotonic"


def trend_coverage(x, y, want: str, tol: float = TREND_TOL) -> float:
    """Largest share of the swept range ``x[-1] - x[0]`` over which :func:`trend` gives ``want``.

    The noise floor is that of the whole curve (``tol`` of its full range), so a sub-sweep is
    not judged more strictly than the curve it is part of.
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    floor = tol * _range(y)
    best = 0.0
    for i in range(y.size - 1):
        for j in range(y.size - 1, i, -1):
            if x[j] - x[i] <= best:
                break
            seg = y[i : j + 1]
            sub_range = _range(seg)
            if sub_range == 0.0:
                continue
            if trend(seg, tol=floor / sub_range) == want:
                best = float(x[j] - x[i])
                break
    return best / float(x[-1] - x[0])


def prominences(y) -> tuple[np.ndarray, np.ndarray]:
    """Topographic prominence of every interior sample as a maximum and as a minimum.

    The prominence of a local maximum at ``i`` is ``y[i]`` minus the higher of the two lowest
    points between ``i`` and the nearest higher sample on either side (or the end of the curve);
    non-maxima get 0.  Minima are the maxima of ``-y``.
    """
    y = np.asarray(y, dtype=float)

    def of_maxima(v: np.ndarray) -> np.ndarray:
        out = np.zeros(v.size)
        for i in range(1, v.size - 1):
            if not (v[i] > v[i - 1] and v[i] >= v[i + 1]):
                continue
            left = v[:i][::-1]
            higher = np.flatnonzero(left > v[i])
            left_base = np.min(left[: higher[0]] if higher.size else left)
            right = v[i + 1 :]
            higher = np.flatnonzero(right > v[i])
            right_base = np.min(right[: higher[0]] if higher.size else right)
            out[i] = v[i] - max(left_base, right_base)
        return out

    return of_maxima(y), of_maxima(-y)


def extrema(x, y, prominence: float = PROMINENCE) -> dict[str, list[float]]:
    """Positions of the interior local maxima and minima that stand out by ``prominence``.

    Returns
    -------
    dict
        ``{"maxima": [...], "minima": [...], "prominence": absolute threshold}``.
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    threshold = prominence * _range(y)
    p_max, p_min = prominences(y)
    keep = threshold if threshold > 0 else np.inf
    return {
        "maxima": x[p_max >= keep].tolist(),
        "minima": x[p_min >= keep].tolist(),
        "prominence": threshold,
    }


def optimum(x, y, kind: str = "max", prominence: float = PROMINENCE) -> dict:
    """The largest (``kind="max"``) or smallest sample, and whether it can be trusted.

    Returns
    -------
    dict
        ``at`` (x of the optimum), ``value``, ``at_edge`` (first or last sample of the sweep),
        ``single_sample`` (no neighbour lies within ``prominence`` of the range of it, so the
        optimum rests on one sample), ``width`` (x-extent of the contiguous samples within that
        band around the optimum).
    """
    if kind not in ("max", "min"):
        raise ValueError(f"kind = {kind!r}: must be 'max' or 'min'")
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    i = int(np.argmax(y) if kind == "max" else np.argmin(y))
    band = prominence * _range(y)
    near = np.abs(y - y[i]) <= band
    lo = i
    while lo > 0 and near[lo - 1]:
        lo -= 1
    hi = i
    while hi < y.size - 1 and near[hi + 1]:
        hi += 1
    return {
        "at": float(x[i]),
        "value": float(y[i]),
        "at_edge": i in (0, y.size - 1),
        "single_sample": lo == hi,
        "width": float(x[hi] - x[lo]),
    }


__all__ = [
    "FLAT_TOL",
    "PROMINENCE",
    "TRENDS",
    "TREND_TOL",
    "NOISE",
    "extrema",
    "optimum",
    "trend_coverage",
    "prominences",
    "trend",
]
