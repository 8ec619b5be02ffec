"""ISO 18738-1 ride-quality analysis of one recording (measured or simulated).

The chain, step by step (each choice named; the clause text of ISO 18738-1 is not in this
repository, so no clause numbers are cited: where the standard's wording as we know it leaves
room the choice is ours and is stated here and in the ``definitions`` of :func:`analyse`'s
result):

1. **Rides** (:func:`rides`): z low-passed at 1 Hz (zero phase) less its median shows the
   ride's acceleration pulses (a lift standing or running at constant speed has none).  A
   *pulse* is a run above :data:`PULSE_FRACTION` of the largest, widened to where it falls
   below :data:`EDGE_FRACTION` and by :data:`GUARD_S`; pulses are summed into velocity changes
   and a *ride* is a sequence of pulses of both signs whose sum returns below
   :data:`RIDE_END_FRACTION` of its largest (the car stops) with no pulse for
   :data:`STOP_GAP_S` after it (a levelling pulse belongs to the ride).  What lies between
   rides, and before the first and after the last, is *standstill*.  A file holding several rides is
   analysed one ride at a time (``ride=k``); a record that starts or ends during a ride, or
   with less than :data:`MIN_STILL_S` of standstill around a ride, is refused.
2. **Offset and drift** of z from the standstills at both ends of the ride: the mean of (at
   most :data:`STILL_WINDOW_S` of) each, nearest the motion, and a straight line between their
   centres (a linear drift is removed exactly).  The car stands at both ends, so the velocity
   must return to 0: what is left at the end of the window is the error of the line's level
   (the standstills' means are noisy: over a long ride a 0.01 mg error is 0.2 m/s), removed
   as a constant over the window (``offset_correction``) when the standstills' noise explains
   it (:data:`OFFSET_NOISE_FACTOR`) or it is at most :data:`END_VELOCITY_FRACTION` of ``v_max``;
   any larger change of the offset is one the line cannot follow: refused.
3. **Motion parameters** from z low-passed at 10 Hz (:func:`lowpass_10hz`: 2nd-order
   Butterworth run forwards and backwards, so zero phase, -6 dB at 10 Hz), as ISO 18738-1
   conditions the acceleration, deceleration and jerk: velocity integrated (trapezoidal) from
   the start of the ride's motion window (0 before it), distance likewise;
   ``v_max = max |v|``; motion **start/stop** where ``|v|`` first/last reaches
   :data:`START_FRACTION` of ``v_max``; the **constant-speed region** the longest run of samples
   with ``|v| >= 0.9 v_max`` and the acceleration low-passed at 1 Hz within 5 % of its largest
   magnitude (after the jerk-out of the acceleration, before the jerk-in of the deceleration);
   **travel** = distance moved between start and stop; **max acceleration** the largest
   acceleration in the direction of travel before the constant-speed region, **max
   deceleration** the largest against it after the region; **max jerk** the largest ``|da/dt|``
   of the 10 Hz acceleration between start and stop.
4. **Plausibility** before anything is reported (:class:`RideError` otherwise): the velocity at
   the end of the motion window explained as above, ``v_max`` and travel within
   :data:`~elevib.sim.limits.RANGES` ``ride_velocity`` and ``ride_travel``.
5. **Weighting** (:mod:`sim.readings.weighting`): Wd on x and y, Wk on z, with the band limiting,
   run causally, x and y over the ride's part of the record after the offset is removed, z over the
   constant-speed region only (its mean removed), so that the ride's own acceleration pulses do
   not ring through the 0.4 Hz band-limiting high-pass into the region.
6. **Peak-to-peak values** (:mod:`sim.readings.metrics`, ISO 18738-1): peaks between zero crossings,
   peak-to-peak of adjacent peaks (of opposite sign), their maximum and their A95.
   Evaluation region: **x and y between motion start and stop**; **z over the constant-speed
   region** (in acceleration and deceleration the vertical signal is the motion itself); z is
   **not evaluated** when that region is shorter than :data:`MIN_CONSTANT_SPEED_S` (a short
   trip that never runs at constant speed).  A95 rule: the ``ceil(0.95 N)``-th smallest of the
   ``N`` peak-to-peak values (no interpolation; :func:`sim.readings.metrics.a95_from_peak_to_peak`).
   A region with fewer than two zero-crossing peaks (a quiet or constant axis) has its range
   ``max - min`` as the value, an upper bound of any peak-to-peak value in it (0 for a quiet
   axis): it passes when within the limit, else it is not evaluated.
7. **Limits** of GB/T 10058-2009: horizontal (x, y) max 0.20 m/s^2 and A95 0.15 m/s^2, vertical
   (z) max 0.30 m/s^2 and A95 0.20 m/s^2; a value passes when it does not exceed its limit;
   the ride passes when every evaluated value does.
8. **Sound**, when a noise column [dBA] is present: its maximum and its energy average
   ``L_Aeq = 10 lg(mean(10^(L/10)))`` over the constant-speed region (not evaluated without one).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from elevib.sim.limits import MEMORY_BUDGET, RANGES
from elevib.sim.readings import metrics as mt
from elevib.sim.readings import weighting as wt
from elevib.sim.readings.recording import Recording

__all__ = [
    "CONSTANT_SPEED_FRACTION",
    "END_VELOCITY_FRACTION",
    "MIN_CONSTANT_SPEED_S",
    "START_FRACTION",
    "AxisResult",
    "Motion",
    "RideError",
    "SeveralRides",
    "analyse",
    "evaluate_axis",
    "lowpass_10hz",
    "memory_estimate",
    "motion",
    "rides",
    "spectrum",
]

#: Fraction of v_max at which the motion starts and stops.
START_FRACTION = 0.01
#: Constant speed: |v| >= this fraction of v_max ...
CONSTANT_SPEED_FRACTION = 0.9
#: ... and the slow (1 Hz low-passed) acceleration within this fraction of its largest value.
CONSTANT_SPEED_ACC_FRACTION = 0.05
#: Shortest constant-speed region [s] over which z is evaluated: the Wk band limiting's 0.4 Hz
#: high-pass has a time constant of 0.4 s, so a shorter region holds mostly its start-up.
MIN_CONSTANT_SPEED_S = 1.0
#: Smallest slow (1 Hz) z acceleration [m/s^2] of a ride (lifts accelerate at 0.3-1.5 m/s^2).
MIN_RIDE_ACCELERATION = 0.05
#: A pulse of the slow acceleration: above this fraction of its largest magnitude ...
PULSE_FRACTION = 0.1
#: ... widened to where it falls below this fraction ...
EDGE_FRACTION = 0.03
#: ... and by this guard [s] on each side (the jerk phases and the 1 Hz filter's spread).
GUARD_S = 0.5
#: Pulses whose velocity change is below this fraction of the largest are bumps, not motion.
BUMP_FRACTION = 0.05
#: A ride ends when the summed velocity change of its pulses is below this fraction of its
#: largest (the car has stopped).
RIDE_END_FRACTION = 0.3
#: ... and the next pulse starts this long [s] after (a levelling pulse right after the stop
#: belongs to the ride).
STOP_GAP_S = 1.0
#: Shortest standstill [s] before and after a ride (the offsets are measured there).
MIN_STILL_S = 0.5
#: Longest part [s] of each standstill, nearest the motion, its offset is the mean of.
STILL_WINDOW_S = 10.0
#: Largest |velocity| at the end of the motion window, as a fraction of v_max, removed as a
#: constant offset over the window: more means the offset did not follow a straight line
#: between the standstills.  Why 4 %: a smooth wander of the offset (a sensor warming and
#: cooling) that leaves v_end behind leaves about 0.1 v_end in v once the constant is removed,
#: so v_max stays well within 1 %.  What z alone cannot show: an offset change that leaves no
#: velocity at the end (a step half-way through the ride, undone by the line): it is not seen.
END_VELOCITY_FRACTION = 0.04
#: ... unless the standstills' noise explains it: the constant that returns the velocity to 0
#: is within this many standard errors of the standstills' mean offset.
OFFSET_NOISE_FACTOR = 5.0
#: Memory [bytes per sample] the analysis holds at its peak (measured with tracemalloc over
#: 128-1000 Hz, tests/test_ride_analyser.py checks the estimate bounds it): finding the rides
#: over the whole record ...
RIDES_BYTES = 48
#: ... then per sample of the ride's part, plus 16 bytes per sample and oversampling factor of
#: the weighting (:func:`sim.readings.weighting.oversampling`: 16 at 256 Hz).
PART_BYTES, OVERSAMPLED_BYTES = 80, 16
#: GB/T 10058-2009 limits [m/s^2]: per direction, on the max and on the A95 peak-to-peak.
AXES = {"x": ("Wd", "horizontal", "motion"), "y": ("Wd", "horizontal", "motion")}
AXES["z"] = ("Wk", "vertical", "constant_speed")

FloatArray = NDArray[np.float64]


class RideError(ValueError):
    """A readable recording that is not one analysable ride (one line, exit status 2)."""


class SeveralRides(RideError):
    """The recording holds several rides: choose one (``windows``: their motion, file samples)."""

    def __init__(self, message: str, windows: list[tuple[int, int]]) -> None:
        super().__init__(message)
        self.windows = windows


def lowpass_10hz(a: FloatArray, fs: float, fc: float = 10.0) -> FloatArray:
    """The 10 Hz low-pass of the motion parameters: 2nd-order Butterworth, zero phase."""
    from scipy import signal

    if fs <= 2.5 * fc:
        raise ValueError(f"sample rate = {fs:g} Hz: must be > {2.5 * fc:g} Hz for the low-pass")
    sos = signal.butter(2, fc, fs=fs, output="sos")
    return np.asarray(signal.sosfiltfilt(sos, a), dtype=np.float64)


def _runs(mask: NDArray[np.bool_]) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """First and one-past-last index of every run of True."""
    d = np.diff(np.concatenate(([0], mask.astype(np.int8), [0])))
    return np.flatnonzero(d == 1), np.flatnonzero(d == -1)


def _longest_run(mask: NDArray[np.bool_]) -> tuple[int, int] | None:
    """First and last index of the longest run of True (the first of equal runs), or None."""
    starts, ends = _runs(mask)
    if starts.size == 0:
        return None
    k = int(np.argmax(ends - starts))
    return int(starts[k]), int(ends[k] - 1)


def _integrate(y: FloatArray, fs: float) -> FloatArray:
    """Cumulative trapezoidal integral from 0."""
    out = np.zeros_like(y)
    out[1:] = np.cumsum(0.5 * (y[1:] + y[:-1])) / fs
    return out


def memory_estimate(n_file: int, n_part: int, fs: float) -> int:
    """Bytes the analysis of a ride of ``n_part`` samples in a record of ``n_file`` needs."""
    oversampled = OVERSAMPLED_BYTES * wt.oversampling(fs)
    return int(1.25 * max(RIDES_BYTES * n_file, (PART_BYTES + oversampled) * n_part))


def _check_memory(n_file: int, n_part: int, fs: float, what: str) -> None:
    need = memory_estimate(n_file, n_part, fs)
    if need > MEMORY_BUDGET:
        raise RideError(
            f"{what} of {max(n_part, n_file)} samples at {fs:g} Hz needs about "
            f"{need / 2**20:.0f} MiB "
            f"(the weighting runs {wt.oversampling(fs)} times oversampled): at most "
            f"{MEMORY_BUDGET / 2**20:.0f} MiB; cut the recording shorter"
        )


def rides(az: FloatArray, fs: float) -> list[tuple[int, int]]:
    """The motion window ``(first, last)`` sample of each ride in a z record (step 1 above).

    Raises
    ------
    RideError
        No ride (no acceleration pulse), or a record that starts or ends during a ride.
    """
    n = az.size
    d = lowpass_10hz(az - float(np.median(az)), fs, 1.0)
    peak = float(np.max(np.abs(d)))
    if not peak >= MIN_RIDE_ACCELERATION:
        raise RideError(
            f"no motion: the z acceleration (1 Hz low-passed) stays within {peak:.3g} m/s^2 of its "
            f"median, a ride accelerates at {MIN_RIDE_ACCELERATION:g} m/s^2 or more (the car did "
            "not move, or the file holds m/s2 labelled mg?)"
        )
    starts, ends = _runs(np.abs(d) > PULSE_FRACTION * peak)
    areas = np.array([float(np.sum(d[i:j])) / fs for i, j in zip(starts, ends, strict=True)])
    keep = np.abs(areas) >= BUMP_FRACTION * float(np.max(np.abs(areas)))
    starts, ends, areas = starts[keep], ends[keep], areas[keep]
    edge = EDGE_FRACTION * peak
    guard = int(round(GUARD_S * fs))
    windows: list[tuple[int, int]] = []
    first, total, largest, signs = 0, 0.0, 0.0, set()
    for k in range(areas.size):
        if not signs:
            first, total, largest = k, 0.0, 0.0
        total += areas[k]
        largest = max(largest, abs(total))
        signs.add(areas[k] > 0)
        last = k == areas.size - 1
        apart = last or (starts[k + 1] - ends[k]) / fs >= STOP_GAP_S
        if len(signs) == 2 and abs(total) <= RIDE_END_FRACTION * largest and apart:
            lo, hi = int(starts[first]), int(ends[k] - 1)
            while lo > 0 and abs(d[lo - 1]) > edge:
                lo -= 1
            while hi < n - 1 and abs(d[hi + 1]) > edge:
                hi += 1
            windows.append((max(lo - guard, 0), min(hi + guard, n - 1)))
            signs = set()
    if signs:
        t0 = starts[first] / fs
        raise RideError(
            f"the recording starts or ends during a ride: the acceleration from {t0:.2f} s on "
            f"adds up to {total:+.3f} m/s, not to a stop (record from before the doors close "
            "to after they open)"
        )
    if not windows:
        raise RideError("no motion: no acceleration followed by a deceleration")
    return windows


@dataclass(frozen=True)
class Motion:
    """The motion of one ride (indices into the ride's part of the record, which starts at
    sample ``i0`` of the file; SI units)."""

    az: FloatArray  # z without offset [m/s^2]
    a_lp: FloatArray  # z low-passed at 10 Hz [m/s^2]
    v: FloatArray  # velocity [m/s], positive = direction of travel
    s: FloatArray  # distance [m], positive = direction of travel
    direction: str  # "up" (+z) or "down"
    start: int
    stop: int
    cv_start: int
    cv_stop: int
    v_max: float
    travel: float
    a_max: float
    d_max: float
    jerk_max: float
    offset_start: float
    offset_end: float
    i0: int = 0  # first sample of the ride's part in the file
    window: tuple[int, int] = (0, 0)  # motion window (first, last) [samples of the part]
    v_end: float = 0.0  # velocity at the end of the motion window, before the correction [m/s]
    offset_correction: float = 0.0  # constant removed over the window [m/s^2]
    constant_speed: bool = True  # a constant-speed region of MIN_CONSTANT_SPEED_S or more
    ride: int = 1  # which ride of the file (1-based)
    n_rides: int = 1


def _still_mean(
    az: FloatArray, lo: int, hi: int, fs: float, near_end: bool
) -> tuple[float, float, float]:
    """Mean, centre (sample) and variance of the mean of at most STILL_WINDOW_S of
    ``az[lo:hi]``, nearest ``hi`` when ``near_end`` else nearest ``lo``."""
    w = min(hi - lo, int(round(STILL_WINDOW_S * fs)))
    a, b = (hi - w, hi) if near_end else (lo, lo + w)
    seg = az[a:b]
    return float(np.mean(seg)), 0.5 * (a + b - 1), float(np.var(seg)) / seg.size


def motion(az: FloatArray, fs: float, ride: int | None = None) -> Motion:
    """Rides, offsets, integration, start/stop, constant-speed region and the plausibility
    checks (steps 1-4 of the module docstring) of ride ``ride`` (1-based; ``None``: the only
    one).

    Raises
    ------
    SeveralRides
        ``ride`` is None and the record holds more than one ride.
    RideError
        Not an analysable ride (the message says why).
    """
    n = az.size
    if n / fs < 2 * MIN_STILL_S + 1.0:
        raise RideError(
            f"recording of {n / fs:g} s: too short (a ride and {MIN_STILL_S:g} s of standstill "
            "before and after it)"
        )
    _check_memory(n, 0, fs, "a recording")
    windows = rides(az, fs)
    if ride is None and len(windows) > 1:
        spans = [f"{a / fs:.1f}-{b / fs:.1f} s" for a, b in windows]
        if len(spans) > 4:
            spans = [*spans[:3], "...", spans[-1]]
        spans = ", ".join(spans)
        raise SeveralRides(f"holds {len(windows)} rides ({spans})", windows)
    k = 1 if ride is None else ride
    if not 1 <= k <= len(windows):
        raise RideError(f"ride {k}: the recording holds {len(windows)} ride(s)")
    lo, hi = windows[k - 1]
    b0 = windows[k - 2][1] + 1 if k >= 2 else 0
    a1 = windows[k][0] if k < len(windows) else n
    for what, length in (("before", lo - b0), ("after", a1 - hi - 1)):
        if length < MIN_STILL_S * fs:
            raise RideError(
                f"ride {k}: {max(length, 0) / fs:.2f} s of standstill {what} it (beyond "
                f"{GUARD_S:g} s from its acceleration): needs {MIN_STILL_S:g} s (record from "
                "before the doors close to after they open)"
            )
    _check_memory(0, a1 - b0, fs, f"ride {k}")
    part = az[b0:a1]
    w0, w1 = lo - b0, hi - b0
    o0, c0, var0 = _still_mean(part, 0, w0, fs, near_end=True)
    o1, c1, var1 = _still_mean(part, w1 + 1, part.size, fs, near_end=False)
    idx = np.arange(part.size)
    offset = o0 + (o1 - o0) * np.clip((idx - c0) / (c1 - c0), 0.0, 1.0)
    a = part - offset
    a_lp = lowpass_10hz(a, fs)
    v = np.zeros_like(a_lp)
    v[w0:] = _integrate(a_lp[w0:], fs)
    # The car stands at both ends, so the velocity returns to 0: what is left at the end of the
    # window is the error of the line's level, removed as a constant over the window when the
    # standstills' noise explains it (their means are uncertain by sqrt(var0 + var1) / 2) or
    # it is small; anything else is an offset change the line cannot follow: refused.
    v_line_end = float(v[w1])
    duration = (w1 - w0) / fs
    correction = v_line_end / duration
    ramp = np.clip((idx - w0) / fs, 0.0, duration)
    v -= correction * ramp
    kmax = w0 + int(np.argmax(np.abs(v[w0 : w1 + 1])))
    sign = 1.0 if v[kmax] >= 0 else -1.0
    v, a_dir = sign * v, sign * a_lp
    v_max = float(v[kmax])
    if not v_max > 0:
        raise RideError("no motion: the velocity stays 0")
    explained = abs(correction) <= OFFSET_NOISE_FACTOR * 0.5 * math.sqrt(var0 + var1)
    if not explained and abs(v_line_end) > END_VELOCITY_FRACTION * v_max:
        raise RideError(
            f"the velocity does not return to 0: {sign * v_line_end:+.3f} m/s at the end of the "
            f"motion ({abs(v_line_end) / v_max:.1%} of v_max {v_max:.3f} m/s, at most "
            f"{END_VELOCITY_FRACTION:.0%}): the z offset does not follow a straight line "
            "between the standstills (sensor drift or tilt during the ride?)"
        )
    moving = w0 + np.flatnonzero(v[w0 : w1 + 1] >= START_FRACTION * v_max)
    start, stop = int(moving[0]), int(moving[-1])
    a_slow = lowpass_10hz(a, fs, 1.0) * sign
    calm = np.abs(a_slow) <= CONSTANT_SPEED_ACC_FRACTION * float(
        np.max(np.abs(a_slow[w0 : w1 + 1]))
    )
    run = _longest_run(((v >= CONSTANT_SPEED_FRACTION * v_max) & calm)[start : stop + 1])
    cv0, cv1 = (start + run[0], start + run[1]) if run else (kmax, kmax)
    s = _integrate(v, fs)
    travel = float(s[stop] - s[start])
    for key, value, unit, hint in (
        ("ride_velocity", v_max, "m/s", "v_max"),
        ("ride_travel", travel, "m", "travel"),
    ):
        r = RANGES[key]
        if not r.admits(value):
            raise RideError(
                f"{hint} {value:.4g} {unit}: not a lift ride ({hint} must be {r.text()}: "
                f"{r.doc}; are the units of the file right?)"
            )
    jerk = np.gradient(a_lp) * fs
    return Motion(
        az=a,
        a_lp=a_lp,
        v=v,
        s=s - s[start],
        direction="up" if sign > 0 else "down",
        start=start,
        stop=stop,
        cv_start=cv0,
        cv_stop=cv1,
        v_max=v_max,
        travel=travel,
        a_max=float(np.max(a_dir[start : cv0 + 1])),
        d_max=float(np.max(-a_dir[cv1 : stop + 1])),
        jerk_max=float(np.max(np.abs(jerk[start : stop + 1]))),
        offset_start=o0,
        offset_end=o1,
        i0=b0,
        window=(w0, w1),
        v_end=sign * v_line_end,
        offset_correction=correction,
        constant_speed=(cv1 - cv0 + 1) / fs >= MIN_CONSTANT_SPEED_S,
        ride=k,
        n_rides=len(windows),
    )


@dataclass(frozen=True)
class AxisResult:
    """The peak-to-peak evaluation of one weighted axis over its region."""

    weighted: FloatArray  # the weighted part of the record [m/s^2]
    region: tuple[int, int]  # first and last sample evaluated
    max_pk_pk: float
    max_at: tuple[int, int]  # sample indices of the two peaks of the max peak-to-peak
    a95_pk_pk: float
    n_pk_pk: int
    bound: bool = False  # fewer than two peaks: max_pk_pk = a95_pk_pk = max - min of the region
    evaluated: bool = True  # False: z without a constant-speed region (``note`` says why)
    note: str | None = None


def evaluate_axis(weighted: FloatArray, region: tuple[int, int]) -> AxisResult:
    """ISO 18738-1 max peak-to-peak and A95 of ``weighted[region[0] : region[1] + 1]``.

    With fewer than two zero-crossing peaks in the region (a quiet or constant axis) both values
    are the region's range ``max - min``, which bounds every peak-to-peak value in it (``bound``).
    """
    i0, i1 = region
    seg = weighted[i0 : i1 + 1]
    idx = mt.zero_crossing_peak_indices(seg)
    pp = np.abs(np.diff(seg[idx]))
    if pp.size == 0:
        span = float(np.max(seg) - np.min(seg)) if seg.size else 0.0
        at = (i0 + int(np.argmin(seg)), i0 + int(np.argmax(seg))) if seg.size else (i0, i0)
        return AxisResult(weighted, region, span, at, span, 0, bound=True)
    k = int(np.argmax(pp))
    return AxisResult(
        weighted,
        region,
        float(pp[k]),
        (i0 + int(idx[k]), i0 + int(idx[k + 1])),
        mt.a95_from_peak_to_peak(pp),
        int(pp.size),
    )


DEFINITIONS = {
    "rides": "z low-passed at 1 Hz less its median: runs above "
    f"{PULSE_FRACTION:g} of the largest are acceleration pulses; pulses of both signs whose "
    f"velocity changes sum to below {RIDE_END_FRACTION:g} of their largest make a ride; the "
    "rest is standstill",
    "offset_z": "z offset: the mean of the standstill before and after the ride (at most "
    f"{STILL_WINDOW_S:g} s of each, nearest the motion), a straight line between them",
    "v_max": "largest |velocity| [m/s], velocity = integral of the 10 Hz low-passed z from the "
    "start of the ride's motion window",
    "distance": "travel [m] between motion start and stop",
    "v_end": "velocity at the end of the motion window after the straight-line offset [m/s]; "
    "the car stands there, so it is removed as a constant offset_correction [m/s^2] over the "
    f"window when within {OFFSET_NOISE_FACTOR:g} standard errors of the standstills' mean "
    f"offset or at most {END_VELOCITY_FRACTION:g} v_max; otherwise the ride is refused",
    "a_max": "largest acceleration in the direction of travel before the constant-speed "
    "region [m/s^2], 10 Hz low-passed",
    "d_max": "largest deceleration after the constant-speed region [m/s^2], 10 Hz low-passed",
    "jerk_max": "largest |d a/dt| between start and stop [m/s^3], 10 Hz low-passed",
    "motion start/stop": f"first/last sample with |v| >= {START_FRACTION:g} v_max",
    "constant-speed region": f"longest run of samples with |v| >= {CONSTANT_SPEED_FRACTION:g} "
    f"v_max and |a| (1 Hz low-passed) <= {CONSTANT_SPEED_ACC_FRACTION:g} of its largest value; "
    f"z and the sound are not evaluated when it is shorter than {MIN_CONSTANT_SPEED_S:g} s",
    "max_pk_pk": "largest sum of magnitudes of two adjacent zero-crossing peaks (opposite "
    "sign) of the weighted axis over its region [m/s^2]; half-waves cut by the region's "
    "ends are left out; with fewer than two peaks, the range max - min of the region (a bound)",
    "a95_pk_pk": "the ceil(0.95 N)-th smallest of the N peak-to-peak values [m/s^2]",
    "regions": "x, y: motion start to stop; z: constant-speed region",
    "weightings": "x, y: Wd over the ride's part of the record; z: Wk over the constant-speed "
    "region (ISO 2631-1 / ISO 8041-1, with band limiting, causal)",
    "limits": "GB/T 10058-2009: horizontal max 0.20, A95 0.15; vertical max 0.30, A95 0.20 "
    "[m/s^2]; pass when the value does not exceed the limit; a bound above its limit and an "
    "axis without its region are not evaluated",
    "sound": "max and L_Aeq = 10 lg(mean 10^(L/10)) of the noise column over the "
    "constant-speed region [dBA]",
}


def _verdict(res: AxisResult, lim: dict) -> dict[str, str]:
    out = {}
    for key, val in (("max", res.max_pk_pk), ("a95", res.a95_pk_pk)):
        if not res.evaluated or not math.isfinite(val):
            out[key] = "not evaluated"
        elif val <= lim[key]:
            out[key] = "pass"
        else:
            out[key] = "not evaluated" if res.bound else "fail"
    return out


def _laeq(levels: FloatArray) -> float:
    """Energy average ``10 lg(mean 10^(L/10))`` [dB], computed without overflow."""
    top = float(np.max(levels))
    return top + 10.0 * math.log10(float(np.mean(10.0 ** ((levels - top) / 10.0))))


def _axis_record(res: AxisResult, wname: str, direction: str, region: str, i0: int, fs: float):
    """The JSON record of one axis of :func:`analyse` (times from the start of the file)."""
    lim = mt.GBT10058_LIMITS[direction]
    verdict = _verdict(res, lim)
    note = res.note
    if res.bound:
        note = (
            "fewer than two zero-crossing peaks: the values are the range max - min of the "
            "region, a bound of any peak-to-peak value"
        )
    return {
        "weighting": wname,
        "direction": direction,
        "region": region,
        "region_s": [(i0 + res.region[0]) / fs, (i0 + res.region[1]) / fs],
        "max_pk_pk": res.max_pk_pk if res.evaluated else None,
        "max_pk_pk_at_s": [(i0 + res.max_at[0]) / fs, (i0 + res.max_at[1]) / fs],
        "a95_pk_pk": res.a95_pk_pk if res.evaluated else None,
        "n_pk_pk": res.n_pk_pk,
        "bound": res.bound,
        "evaluated": all(v != "not evaluated" for v in verdict.values()),
        "note": note,
        "limits": dict(lim),
        "verdict": verdict,
    }


def _sound(noise: FloatArray, mo: Motion, no_cv: str) -> dict:
    """The sound reading of :func:`analyse`: over the constant-speed part, or not evaluated."""
    if not mo.constant_speed:
        return {"max_dBA": None, "laeq_dBA": None, "region": "constant_speed", "note": no_cv}
    seg = noise[mo.cv_start : mo.cv_stop + 1]
    return {
        "max_dBA": float(np.max(seg)),
        "laeq_dBA": _laeq(seg),
        "region": "constant_speed",
        "note": None,
    }


def analyse(rec: Recording, ride: int | None = None) -> tuple[dict, Motion, dict[str, AxisResult]]:
    """The whole chain on one ride of a recording (``ride``: 1-based; ``None``: the only one).

    Returns
    -------
    summary : dict
        JSON-ready result (SI units; keys documented in :data:`DEFINITIONS` and in
        ``reports/cli/cmd_ride.py``, written by :mod:`reports.text.ride_page`).  Times are
        seconds from the start of the file.
    motion : Motion
    axes : dict of AxisResult
        Per axis ``"x"``, ``"y"``, ``"z"``; their arrays cover the ride's part of the record
        (from sample ``motion.i0``).

    Raises
    ------
    RideError
        Not one analysable ride (see :func:`motion`).
    """
    fs = rec.fs
    mo = motion(rec.az, fs, ride)
    part = slice(mo.i0, mo.i0 + mo.v.size)
    still = np.ones(mo.v.size, dtype=bool)
    still[mo.start : mo.stop + 1] = False
    regions = {"motion": (mo.start, mo.stop), "constant_speed": (mo.cv_start, mo.cv_stop)}
    cv_s = (mo.cv_stop - mo.cv_start + 1) / fs
    no_cv = (
        f"a short trip: no constant-speed part of {MIN_CONSTANT_SPEED_S:g} s or more, the "
        f"longest is {cv_s:.2f} s"
    )
    axes: dict[str, AxisResult] = {}
    out_axes = {}
    for name, (wname, direction, region) in AXES.items():
        w = wt.WEIGHTINGS[wname]
        if name == "z" and not mo.constant_speed:
            y = np.zeros(mo.v.size)
            res = AxisResult(y, regions[region], math.nan, (0, 0), math.nan, 0, False, False, no_cv)
        elif name == "z":
            # Weighted over the constant-speed region only (the filter starts there): the
            # acceleration and deceleration of the ride would otherwise leak through the
            # 0.4 Hz band-limiting high-pass into the region as a slow ringing.
            i0, i1 = regions[region]
            seg = mo.az[i0 : i1 + 1] - float(np.mean(mo.az[i0 : i1 + 1]))
            y = np.zeros(mo.v.size)
            y[i0 : i1 + 1] = wt.apply(seg, fs, w)
            res = evaluate_axis(y, regions[region])
        else:
            raw = (rec.ax if name == "x" else rec.ay)[part]
            y = wt.apply(raw - float(np.mean(raw[still])), fs, w)
            res = evaluate_axis(y, regions[region])
        axes[name] = res
        out_axes[name] = _axis_record(res, wname, direction, region, mo.i0, fs)
    sound = None
    if rec.noise is not None:
        sound = _sound(rec.noise[part], mo, no_cv)
    # The ride passes when every evaluated value passes; z of a short trip is not part of the
    # evaluation (no region), a bound above its limit leaves the ride without a verdict.
    verdicts = [
        v
        for name, a in out_axes.items()
        if not (name == "z" and not mo.constant_speed)
        for v in a["verdict"].values()
    ]
    verdict_word = "pass" if all(v == "pass" for v in verdicts) else "no verdict"
    if "fail" in verdicts:
        verdict_word = "fail"
    t = lambda i: (mo.i0 + i) / fs  # noqa: E731
    summary = {
        "file": rec.source,
        "format": rec.format,
        "fs": fs,
        "n_samples": rec.n,
        "duration": rec.n / fs,
        "ride": mo.ride,
        "rides": mo.n_rides,
        "direction": mo.direction,
        "v_max": mo.v_max,
        "distance": mo.travel,
        "v_end": mo.v_end,
        "offset_correction": mo.offset_correction,
        "a_max": mo.a_max,
        "d_max": mo.d_max,
        "jerk_max": mo.jerk_max,
        "motion_s": [t(mo.start), t(mo.stop)],
        "window_s": [t(mo.window[0]), t(mo.window[1])],
        "constant_speed_s": [t(mo.cv_start), t(mo.cv_stop)],
        "constant_speed": mo.constant_speed,
        "offset_z": [mo.offset_start, mo.offset_end],
        "axes": out_axes,
        "sound": sound,
        "verdict": verdict_word,
        "pass": verdict_word == "pass",
        "not_evaluated": [name for name, a in out_axes.items() if not a["evaluated"]],
        "definitions": dict(DEFINITIONS),
    }
    return summary, mo, axes


def spectrum(y: FloatArray, fs: float) -> tuple[FloatArray, FloatArray]:
    """Amplitude spectrum (Welch, Hann, 50 % overlap, about 8 s segments) [m/s^2 rms per bin]."""
    from scipy import signal

    nper = int(min(y.size, max(64, 2 ** round(math.log2(8 * fs)))))
    f, p = signal.welch(y, fs=fs, nperseg=nper, scaling="spectrum")
    return f, np.sqrt(p)
