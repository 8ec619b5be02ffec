"""Ride-quality metrics of a uniformly sampled acceleration record.

Three families of metric are provided, each labelled with its source:

* **Paper** (Song et al., JMST 37(2) 2023, Sec. 3.2-3.5): the "maximum
  peak-to-peak value" of the horizontal acceleration, compared with the
  0.2 m/s^2 limit of GB/T 10058-2009 (the paper's Ref. [1]).  The paper does not
  say how it is computed; :func:`peak_to_peak_literal` reads it literally as
  ``max(a) - min(a)`` over the record.
* **ISO 18738-1** (lift ride quality; adopted in China as GB/T 24474.1-2020,
  whose predecessor GB/T 24474-2009 is ISO 18738:2003 IDT with a normative
  Annex A "calculation of vibration peak-to-peak values"): peaks between
  zero crossings, peak-to-peak values of adjacent peaks, their maximum and
  their A95 value (:func:`zero_crossing_peaks`, :func:`adjacent_peak_to_peak`,
  :func:`max_peak_to_peak`, :func:`a95`).
* **ISO 2631-1 / ISO 8041-1** frequency weighting Wd for horizontal
  whole-body vibration (:func:`wd_filter`, :func:`apply_wd`), which ISO 18738
  applies to the x and y axes before the peak-to-peak evaluation.

Sources and how far they were checked
-------------------------------------
Wd parameters (ISO 2631-1:1997 Table A.2; ISO 8041-1:2017 Table 3):
``f1 = 0.4 Hz, f2 = 100 Hz, Q1 = Q2 = 1/sqrt(2), f3 = f4 = 2 Hz, Q4 = 0.63,
K = 1``, no upward step.  Cross-checked against the clean-room transcription
in the public repository ``jmrplens/phonometry``
(``src/phonometry/vibration/human/exposure.py``, ``_WEIGHTINGS["Wd"]``).
The weighting factors the tests compare against are ISO 2631-1:1997 Table 3
(nominal one-third-octave frequencies, 3 significant figures; two independent
public transcriptions found by search agree) and ISO 8041-1:2017 Annex B
Table B.3 (exact band centres ``10**(n/10)`` Hz, 4 significant figures; as
transcribed in ``jmrplens/phonometry`` ``tests/reference_data/vibration.py``).
The nominal frequency range of Wd is 0.5-80 Hz (ISO 8041-1 Table 1).

ISO 18738-1 definitions, as implemented here: *peak*, the extreme value between two
consecutive zero crossings; *peak-to-peak value*, the sum of the magnitudes of two adjacent
peaks (of opposite sign); *A95*, the peak-to-peak value that 95 % of the peak-to-peak values
within the evaluation boundaries are less than or equal to.  The clause text of ISO 18738-1 is
not in this repository; these are the definitions as the standard's title, scope and the
analysers' documentation state them, and the edge, zero and percentile conventions below are
this module's explicit choices where that reading leaves room.  Which part of the run is
evaluated (the standard's "boundaries") is the caller's choice: pass the slice of the record to
be evaluated, or use ``settle_time`` in :func:`ride_metrics` to drop the filter start-up.

The 10 Hz low-pass of ISO 18738 conditions the *motion* parameters (acceleration,
deceleration, jerk), not the vibration peak-to-peak values, which use Wd/Wk weighting; it is
not applied here.

All functions are deterministic and use numpy/scipy only.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "WD_PARAMETERS",
    "Metrics",
    "MetricDefinition",
    "WdParameters",
    "WeightingAccuracyWarning",
    "a95",
    "a95_from_peak_to_peak",
    "adjacent_peak_to_peak",
    "apply_wd",
    "crossing_amplitude",
    "crossing_by_interpolation",
    "crossing_by_linearity",
    "max_peak_to_peak",
    "peak_to_peak_literal",
    "ride_metrics",
    "wd_analog_response",
    "wd_discrete_response",
    "wd_filter",
    "wd_magnitude",
    "zero_crossing_peak_indices",
    "zero_crossing_peaks",
]

FloatArray = NDArray[np.float64]

# ---------------------------------------------------------------------------
# Input validation
# ---------------------------------------------------------------------------


def _scipy_signal():
    """``scipy.signal``, imported on first use (importing it costs about 0.6 s)."""
    from scipy import signal

    return signal


def _signal(a: ArrayLike, name: str = "a") -> FloatArray:
    """Return ``a`` as a finite, non-empty 1-D float64 array or raise ValueError."""
    try:
        arr = np.asarray(a, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name}: must be a 1-D array of real numbers ({exc})") from None
    if arr.ndim != 1:
        raise ValueError(f"{name}: must be 1-D (got ndim={arr.ndim}, shape={arr.shape})")
    if arr.size == 0:
        raise ValueError(f"{name}: must be non-empty (got 0 samples; need >= 1)")
    if not np.all(np.isfinite(arr)):
        bad = int(np.count_nonzero(~np.isfinite(arr)))
        raise ValueError(f"{name}: must be finite (got {bad} NaN/inf sample(s))")
    return arr


def _positive_scalar(value: object, name: str) -> float:
    """Return ``value`` as a finite float > 0 or raise ValueError naming ``name``."""
    if isinstance(value, bool | np.bool_):
        raise ValueError(f"{name}: must be a finite real number > 0 (got bool {value!r})")
    try:
        x = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ValueError(f"{name}: must be a finite real number > 0 (got {value!r})") from None
    if not (math.isfinite(x) and x > 0.0):
        raise ValueError(f"{name}: must be a finite real number > 0 (got {x!r})")
    return x


def _finite_scalar(value: object, name: str) -> float:
    """Return ``value`` as a finite float or raise ValueError naming ``name``."""
    try:
        x = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ValueError(f"{name}: must be a finite real number (got {value!r})") from None
    if not math.isfinite(x):
        raise ValueError(f"{name}: must be a finite real number (got {x!r})")
    return x


# ---------------------------------------------------------------------------
# Paper: literal peak-to-peak
# ---------------------------------------------------------------------------


def peak_to_peak_literal(a: ArrayLike) -> float:
    """Paper's "maximum peak-to-peak value" read literally: ``max(a) - min(a)``.

    Source: Song et al. (2023), Sec. 3.2 ("the maximum peak-to-peak values of
    acceleration"), which gives no computational definition.  This is the
    range of the whole record, so a slow drift or an offset adds to it, and
    the largest excursion and the lowest need not be adjacent.

    Parameters
    ----------
    a : array_like, shape (n,)
        Acceleration samples (any unit; the result has the same unit).

    Returns
    -------
    float
        ``max(a) - min(a)`` (>= 0; 0 for a single sample).

    Raises
    ------
    ValueError
        If ``a`` is not a finite, non-empty 1-D array.
    """
    arr = _signal(a)
    return float(np.max(arr) - np.min(arr))


# ---------------------------------------------------------------------------
# ISO 18738-1: zero-crossing peaks and peak-to-peak values
# ---------------------------------------------------------------------------


def _half_waves(arr: FloatArray, include_edges: bool) -> tuple[NDArray[np.intp], FloatArray]:
    """Indices and signed values of the peak of every half-wave of ``arr``.

    A half-wave is a maximal run of non-zero samples of one sign in the
    sequence of non-zero samples (exact zeros are skipped).  Its peak is the
    sample of largest magnitude, the first one on a tie.
    """
    nz = np.flatnonzero(arr != 0.0)
    if nz.size == 0:
        return np.empty(0, dtype=np.intp), np.empty(0, dtype=np.float64)
    sign = np.sign(arr[nz])
    starts = np.concatenate(([0], np.flatnonzero(sign[1:] != sign[:-1]) + 1))
    ends = np.concatenate((starts[1:], [nz.size]))
    if not include_edges:
        # The first run is not preceded by a crossing, the last not followed by one.
        starts, ends = starts[1:-1], ends[1:-1]
    if starts.size == 0:
        return np.empty(0, dtype=np.intp), np.empty(0, dtype=np.float64)
    # Vectorised per-run argmax (first occurrence) of |a| over the non-zero samples.
    mag = np.abs(arr[nz[starts[0] : ends[-1]]])
    rel_starts = starts - starts[0]
    run_max = np.maximum.reduceat(mag, rel_starts)
    run_id = np.repeat(np.arange(starts.size), ends - starts)
    hit = np.flatnonzero(mag == run_max[run_id])
    _, first = np.unique(run_id[hit], return_index=True)
    idx = nz[starts[0] + hit[first]]
    return idx.astype(np.intp), arr[idx].astype(np.float64, copy=True)


def zero_crossing_peak_indices(a: ArrayLike, *, include_edges: bool = False) -> NDArray[np.intp]:
    """Sample indices of the peaks returned by :func:`zero_crossing_peaks`.

    Parameters
    ----------
    a : array_like, shape (n,)
        Acceleration samples.
    include_edges : bool, default False
        See :func:`zero_crossing_peaks`.

    Returns
    -------
    ndarray of intp
        Increasing sample indices, one per peak.
    """
    idx, _ = _half_waves(_signal(a), bool(include_edges))
    return idx


def zero_crossing_peaks(a: ArrayLike, *, include_edges: bool = False) -> FloatArray:
    """Signed peak (extreme) of each half-wave between consecutive zero crossings.

    Source: ISO 18738-1 (peak = extreme value between two consecutive zero
    crossings; see the module docstring on verification).  Conventions chosen
    and fixed here:

    * **Zero crossing**: a change of sign between two *non-zero* samples.
      Samples exactly equal to 0 belong to no half-wave and never split one:
      ``+, 0, +`` is one half-wave (a touch, not a crossing) and ``+, 0, -``
      is one crossing.  An all-zero record has no peaks.
    * **Peak**: the sample of largest magnitude in the half-wave, with its
      sign; on a tie, the earliest sample.  It is a sampled peak, low by about
      ``(pi f / fs)**2 / 2`` (relative) for a sine of frequency ``f``.
    * **Edges**: the samples before the first crossing and after the last one
      are incomplete half-waves (the record cuts them); by default they are
      **excluded**, so only half-waves bounded by two crossings count.  With
      ``include_edges=True`` they are included as if the record ends were
      crossings (useful for very short records; biased low if the cut falls
      before the true extreme).

    Parameters
    ----------
    a : array_like, shape (n,)
        Acceleration samples.
    include_edges : bool, default False
        Also return the peaks of the two edge segments.

    Returns
    -------
    ndarray of float64
        Signed peaks in time order; consecutive peaks alternate in sign.
        Empty if there are fewer than two crossings (or, with
        ``include_edges``, if all samples are zero).

    Raises
    ------
    ValueError
        If ``a`` is not a finite, non-empty 1-D array.
    """
    _, values = _half_waves(_signal(a), bool(include_edges))
    return values


def adjacent_peak_to_peak(a: ArrayLike, *, include_edges: bool = False) -> FloatArray:
    """Peak-to-peak values ``|p_k - p_{k+1}|`` of adjacent zero-crossing peaks.

    Source: ISO 18738-1 (peak-to-peak value = sum of the magnitudes of two
    adjacent peaks; adjacent peaks have opposite signs, so this equals
    ``|p_k| + |p_{k+1}|``).  Every pair of adjacent peaks gives one value
    (overlapping pairs), so ``N`` peaks give ``N - 1`` values.

    Parameters
    ----------
    a : array_like, shape (n,)
        Acceleration samples.
    include_edges : bool, default False
        See :func:`zero_crossing_peaks`.

    Returns
    -------
    ndarray of float64
        Non-negative values in time order; empty if fewer than two peaks.
    """
    p = zero_crossing_peaks(a, include_edges=include_edges)
    return np.abs(np.diff(p))


def a95_from_peak_to_peak(values: ArrayLike) -> float:
    """A95 of a set of peak-to-peak values: the value 95 % of them do not exceed.

    Source: ISO 18738-1 (A95 = the peak-to-peak value which 95 % of the
    peak-to-peak values are less than or equal to).  Method, deterministic and
    without interpolation: sort the ``N`` values ascending and return the one
    of 1-based rank ``k = ceil(0.95 N)`` (computed in integers as
    ``(95 N + 99) // 100``).  This is the smallest value ``v`` with
    ``#{x <= v} >= 0.95 N``, i.e. ``numpy.percentile(values, 95,
    method="inverted_cdf")``; the result is always one of the values.

    Parameters
    ----------
    values : array_like, shape (N,)
        Peak-to-peak values (finite, >= 0), ``N >= 1``.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If ``values`` is empty, not 1-D, non-finite or has a negative entry.
    """
    v = _signal(values, "values")
    if np.any(v < 0.0):
        raise ValueError("values: peak-to-peak values must be >= 0")
    n = v.size
    k = (95 * n + 99) // 100  # ceil(0.95 n) without floating-point rounding
    return float(np.sort(v, kind="stable")[k - 1])


def _require_pp(pp: FloatArray) -> FloatArray:
    if pp.size == 0:
        raise ValueError(
            "a: no peak-to-peak value (need >= 2 complete half-waves, i.e. >= 3 zero "
            "crossings; pass a longer record or include_edges=True)"
        )
    return pp


def max_peak_to_peak(a: ArrayLike, *, include_edges: bool = False) -> float:
    """Maximum peak-to-peak value (ISO 18738-1): ``max_k |p_k - p_{k+1}|``.

    Parameters
    ----------
    a : array_like, shape (n,)
        Acceleration samples of the evaluation interval.
    include_edges : bool, default False
        See :func:`zero_crossing_peaks`.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If ``a`` is invalid or yields no peak-to-peak value.
    """
    return float(np.max(_require_pp(adjacent_peak_to_peak(a, include_edges=include_edges))))


def a95(a: ArrayLike, *, include_edges: bool = False) -> float:
    """A95 peak-to-peak value (ISO 18738-1) of a record.

    :func:`adjacent_peak_to_peak` followed by :func:`a95_from_peak_to_peak`.

    Parameters
    ----------
    a : array_like, shape (n,)
        Acceleration samples of the evaluation interval.
    include_edges : bool, default False
        See :func:`zero_crossing_peaks`.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If ``a`` is invalid or yields no peak-to-peak value.
    """
    return a95_from_peak_to_peak(_require_pp(adjacent_peak_to_peak(a, include_edges=include_edges)))


# ---------------------------------------------------------------------------
# ISO 2631-1 / ISO 8041-1 frequency weighting Wd
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class WdParameters:
    """Parameters of the ISO 2631-1 Wd weighting (Table A.2; ISO 8041-1 Table 3).

    Attributes
    ----------
    f1, q1 : float
        Band-limiting high-pass corner [Hz] and quality factor.
    f2, q2 : float
        Band-limiting low-pass corner [Hz] and quality factor.
    f3 : float
        Acceleration-velocity transition zero [Hz].
    f4, q4 : float
        Acceleration-velocity transition pole [Hz] and quality factor.
    k : float
        Gain of the transition (1 for Wd).  Wd has no upward step.
    """

    f1: float = 0.4
    q1: float = 1.0 / math.sqrt(2.0)
    f2: float = 100.0
    q2: float = 1.0 / math.sqrt(2.0)
    f3: float = 2.0
    f4: float = 2.0
    q4: float = 0.63
    k: float = 1.0


WD_PARAMETERS = WdParameters()

#: Nominal frequency range of Wd [Hz] (ISO 8041-1:2017 Table 1).
WD_NOMINAL_RANGE_HZ = (0.5, 80.0)

#: Relative |H| deviation (discrete vs analog) in the nominal range above which
#: :func:`wd_filter` warns.
WD_WARN_DEVIATION = 0.05


class WeightingAccuracyWarning(UserWarning):
    """The discrete Wd filter deviates noticeably from the analog weighting."""


def _frequencies(f: ArrayLike) -> FloatArray:
    arr = np.asarray(f, dtype=np.float64)
    if not np.all(np.isfinite(arr)) or np.any(arr < 0.0):
        raise ValueError("f: frequencies must be finite and >= 0 Hz")
    return arr


def wd_analog_response(f: ArrayLike, params: WdParameters = WD_PARAMETERS) -> NDArray:
    """Complex analog Wd response ``H(j 2 pi f)`` (ISO 2631-1 Annex A).

    ``H = Hh * Hl * Ht`` with (``w_i = 2 pi f_i``)

    * high-pass ``Hh = s^2 / (s^2 + w1 s / Q1 + w1^2)``,
    * low-pass ``Hl = w2^2 / (s^2 + w2 s / Q2 + w2^2)``,
    * a-v transition ``Ht = K (1 + s / w3) w4^2 / (s^2 + w4 s / Q4 + w4^2)``.

    Parameters
    ----------
    f : array_like
        Frequencies [Hz], finite and >= 0.
    params : WdParameters, optional
        Weighting parameters (default: Wd).

    Returns
    -------
    ndarray of complex128
        Same shape as ``f``; 0 at ``f = 0``.
    """
    fr = _frequencies(f)
    s = 2j * np.pi * fr
    w1, w2 = 2 * np.pi * params.f1, 2 * np.pi * params.f2
    w3, w4 = 2 * np.pi * params.f3, 2 * np.pi * params.f4
    hh = s**2 / (s**2 + w1 * s / params.q1 + w1**2)
    hl = w2**2 / (s**2 + w2 * s / params.q2 + w2**2)
    ht = params.k * (1 + s / w3) * w4**2 / (s**2 + w4 * s / params.q4 + w4**2)
    return np.asarray(hh * hl * ht, dtype=np.complex128)


def wd_magnitude(f: ArrayLike, params: WdParameters = WD_PARAMETERS) -> FloatArray:
    """Analog Wd weighting factor ``|H(j 2 pi f)|`` (ISO 2631-1 Annex A).

    Parameters
    ----------
    f : array_like
        Frequencies [Hz], finite and >= 0.
    params : WdParameters, optional
        Weighting parameters (default: Wd).

    Returns
    -------
    ndarray of float64
    """
    return np.abs(wd_analog_response(f, params))


def _bilinear_section(
    zeros: ArrayLike, poles: ArrayLike, gain: float, f_warp: float, fs: float
) -> FloatArray:
    """One analog 2nd-order section -> one SOS row, bilinear, prewarped at ``f_warp``."""
    w = 2 * np.pi * f_warp
    fs_eff = w / (2.0 * math.tan(w / (2.0 * fs)))  # maps analog w exactly onto digital w
    zd, pd, kd = _scipy_signal().bilinear_zpk(zeros, poles, gain, fs_eff)
    return _scipy_signal().zpk2sos(zd, pd, kd)


def _second_order_poles(w: float, q: float) -> NDArray:
    return np.roots([1.0, w / q, w * w])


def wd_filter(fs: float, params: WdParameters = WD_PARAMETERS) -> FloatArray:
    """Discrete (IIR, second-order sections) realisation of the Wd weighting.

    Design: each analog second-order section of :func:`wd_analog_response` is
    discretised separately by the bilinear transform, prewarped at its own
    characteristic frequency -- the high-pass at ``f1 = 0.4 Hz``, the low-pass
    at ``f2 = 100 Hz``, the a-v transition at ``f4 = f3 = 2 Hz`` -- so each
    corner lands exactly on its analog frequency.  Result: three SOS rows.

    Accuracy (relative ``| |H_d| / |H_a| - 1 |``, computed by
    :func:`wd_discrete_response`): at ``fs = 1000 Hz`` 3e-7 at 1 Hz, 5e-8 at
    2 Hz, 3.1e-4 at 10 Hz, 5.4e-3 at 50 Hz and 1.4 % at 80 Hz; it scales
    roughly as ``(f / fs)**2``.  The 100 Hz low-pass needs
    ``fs >> 200 Hz``.

    Parameters
    ----------
    fs : float
        Sampling frequency [Hz], must exceed ``2 * f2 = 200 Hz`` (prewarping
        the 100 Hz corner is impossible at or below Nyquist).
    params : WdParameters, optional
        Weighting parameters (default: Wd).

    Returns
    -------
    ndarray, shape (3, 6)
        Second-order sections for :func:`scipy.signal.sosfilt`.

    Raises
    ------
    ValueError
        If ``fs`` is not a finite number > ``2 * f2``.

    Warns
    -----
    WeightingAccuracyWarning
        If the discrete |H| deviates from the analog |H| by more than 5 %
        anywhere in the nominal range 0.5-80 Hz (``fs`` below about 520 Hz).
    """
    fs_v = _positive_scalar(fs, "fs")
    if fs_v <= 2.0 * params.f2:
        raise ValueError(
            f"fs: must be > 2*f2 = {2.0 * params.f2:g} Hz for the Wd band-limiting "
            f"low-pass at f2 = {params.f2:g} Hz (got fs = {fs_v:g} Hz; use fs >> 200 Hz)"
        )
    w1, w2 = 2 * np.pi * params.f1, 2 * np.pi * params.f2
    w3, w4 = 2 * np.pi * params.f3, 2 * np.pi * params.f4
    hp = _bilinear_section([0.0, 0.0], _second_order_poles(w1, params.q1), 1.0, params.f1, fs_v)
    lp = _bilinear_section([], _second_order_poles(w2, params.q2), w2**2, params.f2, fs_v)
    # K (1 + s/w3) w4^2 / (...)  ==  K w4^2 / w3 * (s + w3) / (...)
    tr = _bilinear_section(
        [-w3], _second_order_poles(w4, params.q4), params.k * w4**2 / w3, params.f4, fs_v
    )
    sos = np.vstack([hp, lp, tr]).astype(np.float64)

    grid = np.geomspace(WD_NOMINAL_RANGE_HZ[0], WD_NOMINAL_RANGE_HZ[1], 200)
    _, hd = _scipy_signal().sosfreqz(sos, worN=grid, fs=fs_v)
    dev = float(np.max(np.abs(np.abs(hd) / np.abs(wd_analog_response(grid, params)) - 1.0)))
    if dev > WD_WARN_DEVIATION:
        warnings.warn(
            f"fs = {fs_v:g} Hz: discrete Wd |H| deviates from the analog weighting by "
            f"{100 * dev:.1f} % within 0.5-80 Hz (> {100 * WD_WARN_DEVIATION:g} %); "
            "use a higher sampling frequency",
            WeightingAccuracyWarning,
            stacklevel=2,
        )
    return sos


def wd_discrete_response(f: ArrayLike, fs: float, params: WdParameters = WD_PARAMETERS) -> NDArray:
    """Complex frequency response of :func:`wd_filter` at frequencies ``f``.

    Parameters
    ----------
    f : array_like
        Frequencies [Hz], finite, >= 0 and < ``fs / 2``.
    fs : float
        Sampling frequency [Hz] (> 200 Hz).
    params : WdParameters, optional
        Weighting parameters (default: Wd).

    Returns
    -------
    ndarray of complex128
        Same shape as ``f``.
    """
    fr = _frequencies(f)
    fs_v = _positive_scalar(fs, "fs")
    if np.any(fr >= fs_v / 2.0):
        raise ValueError(f"f: frequencies must be < fs/2 = {fs_v / 2.0:g} Hz")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", WeightingAccuracyWarning)
        sos = wd_filter(fs_v, params)
    _, h = _scipy_signal().sosfreqz(sos, worN=fr.ravel(), fs=fs_v)
    return np.asarray(h, dtype=np.complex128).reshape(fr.shape)


def apply_wd(a: ArrayLike, fs: float, params: WdParameters = WD_PARAMETERS) -> FloatArray:
    """Wd-weighted acceleration, filtered causally as a measuring instrument would.

    Uses :func:`scipy.signal.sosfilt` on :func:`wd_filter` with **zero initial
    state** (the instrument is switched on at the first sample): causal, no
    look-ahead, deterministic, phase as in the standard's analog filter.  The
    start of the output contains the filter's transient (the 0.4 Hz high-pass
    settles in a few seconds for a step-like start); drop it with
    ``ride_metrics(..., settle_time=...)`` or slice the result.

    Parameters
    ----------
    a : array_like, shape (n,)
        Unweighted acceleration [m/s^2], uniformly sampled.
    fs : float
        Sampling frequency [Hz] (> 200 Hz).
    params : WdParameters, optional
        Weighting parameters (default: Wd).

    Returns
    -------
    ndarray of float64, shape (n,)

    Raises
    ------
    ValueError
        On a bad signal or ``fs`` (see :func:`wd_filter`).
    """
    arr = _signal(a)
    sos = wd_filter(fs, params)
    return np.asarray(_scipy_signal().sosfilt(sos, arr), dtype=np.float64)


# ---------------------------------------------------------------------------
# Summary
# ---------------------------------------------------------------------------


class MetricDefinition(NamedTuple):
    """Label, definition and source of one :class:`Metrics` field."""

    label: str
    definition: str
    source: str


_DEFINITIONS: dict[str, MetricDefinition] = {
    "weighted": MetricDefinition(
        "Wd weighting applied",
        "True if the record was Wd-weighted (apply_wd, causal, zero initial state) "
        "before evaluation; False for the raw record.",
        "ISO 2631-1:1997 Annex A (Wd); ISO 8041-1:2017 Table 3",
    ),
    "fs": MetricDefinition("sampling frequency [Hz]", "Sampling frequency of the record.", "-"),
    "settle_time": MetricDefinition(
        "discarded start [s]",
        "Length of the initial part dropped after weighting (filter start-up).",
        "-",
    ),
    "n_samples": MetricDefinition(
        "evaluated samples", "Number of samples evaluated (after settle_time).", "-"
    ),
    "peak_to_peak_literal": MetricDefinition(
        "literal peak-to-peak",
        "max(a) - min(a) over the evaluated record.",
        "Song et al. 2023, Sec. 3.2 (read literally)",
    ),
    "max_peak_to_peak": MetricDefinition(
        "maximum peak-to-peak",
        "max over k of |p_k - p_(k+1)|, p_k the signed extreme between consecutive zero "
        "crossings; edge half-waves excluded unless include_edges.",
        "ISO 18738-1 (GB/T 24474.1)",
    ),
    "a95": MetricDefinition(
        "A95 peak-to-peak",
        "The peak-to-peak value that 95 % of the peak-to-peak values are <= to: the "
        "ceil(0.95 N)-th smallest of the N values (no interpolation).",
        "ISO 18738-1 (GB/T 24474.1)",
    ),
    "n_peaks": MetricDefinition(
        "zero-crossing peaks", "Number of half-wave peaks found.", "ISO 18738-1"
    ),
    "n_peak_to_peak": MetricDefinition(
        "peak-to-peak values",
        "Number of adjacent-peak peak-to-peak values (n_peaks - 1, or 0).",
        "ISO 18738-1",
    ),
}


@dataclass(frozen=True)
class Metrics:
    """Ride-quality metrics of one record (see :meth:`definitions`).

    Attributes
    ----------
    weighted : bool
        Whether Wd weighting was applied (ISO 2631-1).
    fs : float
        Sampling frequency [Hz].
    settle_time : float
        Initial duration dropped after weighting [s].
    n_samples : int
        Samples evaluated.
    peak_to_peak_literal : float
        ``max(a) - min(a)`` (paper, read literally).
    max_peak_to_peak : float
        Maximum adjacent-peak peak-to-peak value (ISO 18738-1); NaN if the
        record holds no complete pair of half-waves.
    a95 : float
        A95 peak-to-peak value (ISO 18738-1); NaN as above.
    n_peaks : int
        Number of zero-crossing peaks.
    n_peak_to_peak : int
        Number of peak-to-peak values.
    """

    weighted: bool
    fs: float
    settle_time: float
    n_samples: int
    peak_to_peak_literal: float
    max_peak_to_peak: float
    a95: float
    n_peaks: int
    n_peak_to_peak: int

    @staticmethod
    def definitions() -> Mapping[str, MetricDefinition]:
        """Label, definition and source of every field, keyed by field name."""
        return dict(_DEFINITIONS)

    def as_dict(self) -> dict[str, object]:
        """The fields as a plain dict."""
        return asdict(self)


def ride_metrics(
    a: ArrayLike,
    fs: float,
    weighting: bool,
    *,
    settle_time: float = 0.0,
    include_edges: bool = False,
) -> Metrics:
    """All ride-quality metrics of a record, optionally Wd-weighted.

    Steps: validate; if ``weighting``, :func:`apply_wd` over the whole record;
    drop the first ``round(settle_time * fs)`` samples; evaluate
    :func:`peak_to_peak_literal`, :func:`max_peak_to_peak` and :func:`a95`.
    All metrics are positively homogeneous of degree 1 in ``a`` (scaling the
    record by ``c > 0`` scales them by ``c``), also with weighting, since the
    filter is linear.

    Parameters
    ----------
    a : array_like, shape (n,)
        Acceleration [m/s^2], uniformly sampled at ``fs``.
    fs : float
        Sampling frequency [Hz], > 0 (> 200 Hz when ``weighting``).
    weighting : bool
        Apply the ISO 2631-1 Wd weighting first.
    settle_time : float, default 0
        Initial duration [s] to discard after weighting, >= 0, leaving at
        least one sample.
    include_edges : bool, default False
        Passed to the ISO 18738 peak detection (see :func:`zero_crossing_peaks`).

    Returns
    -------
    Metrics
        ISO fields are NaN (and ``n_peak_to_peak == 0``) when there is no
        peak-to-peak value; this function does not raise for that.

    Raises
    ------
    ValueError
        On a bad ``a``, ``fs``, ``weighting`` or ``settle_time``.
    """
    arr = _signal(a)
    fs_v = _positive_scalar(fs, "fs")
    if not isinstance(weighting, bool | np.bool_):
        raise ValueError(f"weighting: must be a bool (got {type(weighting).__name__})")
    try:
        settle = float(settle_time)
    except (TypeError, ValueError):
        msg = f"settle_time: must be a finite number >= 0 s (got {settle_time!r})"
        raise ValueError(msg) from None
    if not (math.isfinite(settle) and settle >= 0.0):
        raise ValueError(f"settle_time: must be a finite number >= 0 s (got {settle!r})")
    n_drop = int(round(settle * fs_v))
    if n_drop >= arr.size:
        raise ValueError(
            f"settle_time: {settle:g} s drops {n_drop} of {arr.size} samples; must leave >= 1 "
            f"(settle_time < {arr.size / fs_v:g} s)"
        )
    y = apply_wd(arr, fs_v) if weighting else arr.copy()
    y = y[n_drop:]
    peaks = zero_crossing_peaks(y, include_edges=include_edges)
    pp = np.abs(np.diff(peaks))
    return Metrics(
        weighted=bool(weighting),
        fs=fs_v,
        settle_time=settle,
        n_samples=int(y.size),
        peak_to_peak_literal=peak_to_peak_literal(y),
        max_peak_to_peak=float(np.max(pp)) if pp.size else math.nan,
        a95=a95_from_peak_to_peak(pp) if pp.size else math.nan,
        n_peaks=int(peaks.size),
        n_peak_to_peak=int(pp.size),
    )


# ---------------------------------------------------------------------------
# Limit crossing of an amplitude sweep
# ---------------------------------------------------------------------------


def _sweep(values: ArrayLike, amplitudes: ArrayLike) -> tuple[FloatArray, FloatArray]:
    v = _signal(values, "values")
    amp = _signal(amplitudes, "amplitudes")
    if v.size != amp.size:
        raise ValueError(
            f"values, amplitudes: must have equal length (got {v.size} and {amp.size})"
        )
    if amp.size < 2:
        raise ValueError(f"amplitudes: need >= 2 sweep points (got {amp.size})")
    if np.any(np.diff(amp) <= 0.0):
        raise ValueError("amplitudes: must be strictly increasing")
    return v, amp


def crossing_by_interpolation(values: ArrayLike, amplitudes: ArrayLike, limit: float) -> float:
    """Amplitude where a swept metric first reaches ``limit`` (linear interpolation).

    Finds the first sweep interval ``[A_i, A_{i+1}]`` with
    ``values[i] < limit <= values[i+1]`` and interpolates linearly; if
    ``values[0] == limit`` returns ``amplitudes[0]``.  Exact when the metric is
    linear (affine) in amplitude on that interval.

    Parameters
    ----------
    values : array_like, shape (n,)
        Metric at each sweep point.
    amplitudes : array_like, shape (n,)
        Strictly increasing amplitudes, ``n >= 2``.
    limit : float
        Finite limit (e.g. 0.2 m/s^2).

    Returns
    -------
    float
        Crossing amplitude (unit of ``amplitudes``).

    Raises
    ------
    ValueError
        On bad input, or if the sweep does not bracket an upward crossing.
    """
    v, amp = _sweep(values, amplitudes)
    lim = _finite_scalar(limit, "limit")
    if v[0] == lim:
        return float(amp[0])
    hits = np.flatnonzero((v[:-1] < lim) & (v[1:] >= lim))
    if hits.size == 0:
        raise ValueError(
            f"limit: {lim:g} is not crossed upward within the sweep (values range "
            f"{v.min():g}..{v.max():g} over amplitudes {amp[0]:g}..{amp[-1]:g})"
        )
    i = int(hits[0])
    t = (lim - v[i]) / (v[i + 1] - v[i])
    return float(amp[i] + t * (amp[i + 1] - amp[i]))


def crossing_by_linearity(metric_at_unit_amplitude: float, limit: float) -> float:
    """Crossing amplitude of a metric proportional to amplitude: ``limit / m1``.

    For a linear system every metric here is ``m(A) = m1 * A`` with ``m1`` the
    metric at unit amplitude, so the crossing is exact without a sweep.

    Parameters
    ----------
    metric_at_unit_amplitude : float
        ``m1`` > 0, metric per unit amplitude (e.g. m/s^2 per mm).
    limit : float
        Limit > 0 (same unit as the metric).

    Returns
    -------
    float
        Amplitude (in the unit that ``m1`` is "per").

    Raises
    ------
    ValueError
        If either argument is not a finite number > 0.
    """
    m1 = _positive_scalar(metric_at_unit_amplitude, "metric_at_unit_amplitude")
    lim = _positive_scalar(limit, "limit")
    return lim / m1


def crossing_amplitude(
    values: ArrayLike,
    amplitudes: ArrayLike,
    limit: float,
    *,
    method: str = "interpolation",
    rtol: float = 1e-6,
) -> float:
    """Amplitude at which a metric linear in amplitude crosses ``limit``.

    Parameters
    ----------
    values, amplitudes : array_like, shape (n,)
        Sweep: metric at each (strictly increasing) amplitude.
    limit : float
        The limit.
    method : {"interpolation", "linearity"}
        ``"interpolation"``: :func:`crossing_by_interpolation`.
        ``"linearity"``: least-squares slope through the origin
        ``m1 = sum(v A) / sum(A^2)``, checked (``max |v - m1 A| <= rtol *
        max |v|``), then :func:`crossing_by_linearity`.
    rtol : float, default 1e-6
        Linearity tolerance for ``method="linearity"``.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        On bad input, a non-bracketing sweep (interpolation), or values that
        are not proportional to amplitude (linearity).
    """
    if method == "interpolation":
        return crossing_by_interpolation(values, amplitudes, limit)
    if method != "linearity":
        raise ValueError(f"method: must be 'interpolation' or 'linearity' (got {method!r})")
    v, amp = _sweep(values, amplitudes)
    tol = _positive_scalar(rtol, "rtol")
    m1 = float(np.dot(v, amp) / np.dot(amp, amp))
    resid = float(np.max(np.abs(v - m1 * amp)))
    scale = float(np.max(np.abs(v)))
    if resid > tol * scale:
        raise ValueError(
            f"values: not proportional to amplitudes (max residual {resid:.3g} > rtol*max|v| = "
            f"{tol * scale:.3g}); use method='interpolation'"
        )
    return crossing_by_linearity(m1, limit)
