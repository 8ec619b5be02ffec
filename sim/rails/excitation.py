"""Guide-rail excitation: rail profiles along the rail and the four shoe inputs u1..u4 (Sec. 2.3).

A rail error is a function of the **position** ``s`` along the rail (m), not of time.  A shoe
whose contact point is at ``s = v0 t + offset`` sees ``u_i(t) = profile(v0 t + offset_i)``.

Profiles (Eqs. 5-8, Fig. 4), with the printed defaults for the spatial period ``P``:

============  =====================  ===============================================
model         default period ``P``   one period, phase ``phi = s/P mod 1``
============  =====================  ===============================================
sinusoidal    ``2 dl`` (Eq. 5)       ``H sin(2 pi phi)``
triangular    ``4 dl`` (Eq. 6)       ``2 H phi`` rising to ``H`` at ``phi = 1/2``, back to 0
stepped       ``4 dl`` (Eq. 7)       ``0`` for ``phi < 1/2``, ``H`` for ``phi >= 1/2``
pulsed        ``2 dl`` (Eq. 8)       ``H`` for ``phi < 0.02``, ``0`` after
============  =====================  ===============================================

(``dl`` = bracket spacing Delta l.)  Each period is a parameter, so that other readings of the
text can be tried: Sec. 3.3 (stepped excitation "1.3-2.0 Hz" at 3.25-5 m/s) implies ``P = dl``
for the stepped model, Sec. 3.4 (phase difference "1.3 pi - 2.0 pi" for ``L`` = 3.2-5 m) implies
``P = 2 dl``.

Timing (Eq. 4): the elevator runs upward, so the top shoes (1, 3) reach every rail feature
``t0 = (l1 + l2)/v0`` before the bottom shoes (2, 4): ``u1(t) = u2(t + t0)``, i.e. the top shoes
sit at ``s = v0 t + L`` and the bottom ones at ``s = v0 t`` (``lead="top"``).  ``lead="bottom"``
swaps them (the lagging-top hypothesis).

Distributions (Eqs. 17-19): ``parallel`` u3 = u1, u4 = u2; ``symmetrical`` u3 = -u1, u4 = -u2;
``unilateral`` u3 = u4 = 0.

Every input is delivered as a :class:`PiecewiseLinear` signal.  Triangular, stepped, pulsed and
sampled (user) profiles are piecewise linear in ``s`` and are represented **exactly**, with
their kinks and jumps at the exact switching positions.  The sinusoid is smooth: it is replaced by
its piecewise-linear interpolant on the sampling grid ``k/fs`` (exact for that interpolant; the
interpolation error is at most ``h^2 w^2 H / 8`` with ``h = 1/fs``, ``w = 2 pi v0 / P``, see
:func:`interpolation_error_bound`).
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np

from elevib.sim import names
from elevib.sim.limits import RANGES
from elevib.sim.model.params import Parameters

__all__ = [
    "DEFAULT_PERIODS",
    "EXCITATIONS",
    "DISTRIBUTIONS",
    "LEADS",
    "MODELS",
    "PiecewiseLinear",
    "PeriodicPiecewiseLinear",
    "Profile",
    "SampledProfile",
    "SinusoidalProfile",
    "channel_offsets",
    "default_period",
    "distribution_signs",
    "interpolation_error_bound",
    "make_profile",
    "pulsed",
    "rail_inputs",
    "stepped",
    "triangular",
]

#: Default spatial periods as multiples of the bracket spacing Delta l (Eqs. 5-8).
DEFAULT_PERIODS: dict[str, float] = {
    "sinusoidal": 2.0,  # T_a = 2 dl / v0
    "triangular": 4.0,  # T_b = 4 dl / v0
    "stepped": 4.0,  # T_c = 4 dl / v0
    "pulsed": 2.0,  # T_d = 2 dl / v0
}
#: The paper's four rail models, in its order (Eqs. 5-8): the one list,
#: :data:`sim.names.EXCITATIONS` (:data:`DEFAULT_PERIODS` has a period for each).
EXCITATIONS: tuple[str, ...] = names.EXCITATIONS
#: Built-in profile names, plus "user" for a sampled profile.
MODELS: tuple[str, ...] = (*DEFAULT_PERIODS, "user")
#: Signs of (u3, u4) relative to (u1, u2), Eqs. (17)-(19), for each of
#: :data:`sim.names.DISTRIBUTIONS`.
DISTRIBUTIONS: dict[str, float] = dict(zip(names.DISTRIBUTIONS, (1.0, -1.0, 0.0), strict=True))
#: Which shoes lead: "top" (Eq. 4, u1(t) = u2(t + t0)) or "bottom" (:data:`sim.names.LEADS`).
LEADS: tuple[str, ...] = names.LEADS

#: Pulse width of Eq. (8), as a fraction of the period.
PULSE_WIDTH = 0.02

#: Knot times closer than this [s] are merged into one knot.
_MERGE_TOL = 1e-9


def _is_real(value) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def _choices(values) -> str:
    return ", ".join(repr(v) for v in values)


# -- the signal the solver consumes -----------------------------------------------------------


@dataclass(frozen=True)
class PiecewiseLinear:
    """A vector signal that is linear between knots and may jump at them.

    Parameters
    ----------
    t : array_like, shape (K,)
        Knot times, strictly increasing, ``K >= 2``.
    left, right : array_like, shape (n_in, K)
        One-sided limits at each knot: ``left[:, j] = u(t_j^-)``, ``right[:, j] = u(t_j^+)``.
        They differ where the signal jumps.  On ``[t_j, t_{j+1})`` the signal runs linearly from
        ``right[:, j]`` to ``left[:, j+1]``.

    Notes
    -----
    The signal is right-continuous: ``u(t_j) = right[:, j]``, and :meth:`rate` is the right
    derivative.  ``left[:, 0]`` is the limit just before the first knot (e.g. the rail just
    before the start position), ``right[:, -1]`` the value at the last one.  Outside
    ``[t[0], t[-1]]`` the signal is held at those values and its rate is zero.  The arrays are
    stored read-only.
    """

    t: np.ndarray
    left: np.ndarray
    right: np.ndarray
    _slopes: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        t = np.array(self.t, dtype=float)
        left = np.array(self.left, dtype=float)
        right = np.array(self.right, dtype=float)
        if left.ndim == 1:
            left = left[None, :]
        if right.ndim == 1:
            right = right[None, :]
        if t.ndim != 1 or t.size < 2:
            raise ValueError(f"PiecewiseLinear: t must be 1-D with >= 2 knots, got shape {t.shape}")
        if not np.all(np.isfinite(t)) or np.any((dt := np.diff(t)) <= 0):
            raise ValueError("PiecewiseLinear: t must be finite and strictly increasing")
        for name, a in (("left", left), ("right", right)):
            if a.ndim != 2 or a.shape[1] != t.size:
                raise ValueError(
                    f"PiecewiseLinear: {name} must have shape (n_in, {t.size}), got {a.shape}"
                )
            if not np.all(np.isfinite(a)):
                raise ValueError(f"PiecewiseLinear: {name} must be finite")
        if left.shape != right.shape:
            raise ValueError(
                f"PiecewiseLinear: left {left.shape} and right {right.shape} differ in shape"
            )
        slopes = (left[:, 1:] - right[:, :-1]) / dt
        for name, a in (("t", t), ("left", left), ("right", right), ("_slopes", slopes)):
            a.flags.writeable = False
            object.__setattr__(self, name, a)

    @property
    def n_inputs(self) -> int:
        """Number of channels ``n_in``."""
        return self.left.shape[0]

    @property
    def slopes(self) -> np.ndarray:
        """Slope of each segment, shape ``(n_in, K-1)``."""
        return self._slopes

    @property
    def jumps(self) -> np.ndarray:
        """``right - left`` at each knot, shape ``(n_in, K)``."""
        return self.right - self.left

    def _segment(self, t: np.ndarray) -> np.ndarray:
        return np.clip(np.searchsorted(self.t, t, side="right") - 1, 0, self.t.size - 2)

    def __call__(self, t: float | np.ndarray) -> np.ndarray:
        """Values at ``t``: shape ``(n_in,)`` for a scalar, ``(n_in, N)`` for ``N`` times."""
        tt = np.asarray(t, dtype=float)
        flat = np.atleast_1d(tt).ravel()
        j = self._segment(flat)
        out = self.right[:, j] + self._slopes[:, j] * (flat - self.t[j])
        out = np.where(flat >= self.t[-1], self.right[:, -1:], out)
        out = np.where(flat < self.t[0], self.left[:, :1], out)
        return out[:, 0] if tt.ndim == 0 else out.reshape((self.n_inputs, *tt.shape))

    def rate(self, t: float | np.ndarray) -> np.ndarray:
        """Right derivative at ``t`` (zero outside ``[t[0], t[-1])``), shaped as ``__call__``."""
        tt = np.asarray(t, dtype=float)
        flat = np.atleast_1d(tt).ravel()
        out = self._slopes[:, self._segment(flat)]
        out = np.where((flat < self.t[0]) | (flat >= self.t[-1]), 0.0, out)
        return out[:, 0] if tt.ndim == 0 else out.reshape((self.n_inputs, *tt.shape))


# -- profiles along the rail ------------------------------------------------------------------


@runtime_checkable
class Profile(Protocol):
    """A rail error ``u(s)`` [m] along the rail position ``s`` [m].

    ``smooth`` profiles have no knots and are sampled on the time grid; the others are piecewise
    linear between the positions returned by :meth:`knot_limits`.
    """

    smooth: bool

    def value(self, s: float | np.ndarray) -> np.ndarray:
        """Right-continuous value at ``s``."""
        ...

    def knot_limits(self, s0: float, s1: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Knot positions in ``[s0, s1]`` and the one-sided limits there."""
        ...


@dataclass(frozen=True)
class SinusoidalProfile:
    """``H sin(2 pi s / P)`` (Eq. 5 with ``omega = 2 pi v0 / P``; printed ``P = 2 dl``).

    Parameters
    ----------
    amplitude : float
        ``H`` [m].
    period : float
        Wavelength ``P`` [m].
    """

    amplitude: float
    period: float
    smooth: bool = field(default=True, init=False)

    def value(self, s: float | np.ndarray) -> np.ndarray:
        """``H sin(2 pi s / P)``."""
        return self.amplitude * np.sin(2.0 * np.pi * np.asarray(s, dtype=float) / self.period)

    def knots(self, s0: float, s1: float) -> np.ndarray:
        """A smooth profile has no kinks: an empty array."""
        return np.empty(0)

    def knot_limits(self, s0: float, s1: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """No knots."""
        return np.empty(0), np.empty(0), np.empty(0)


@dataclass(frozen=True)
class PeriodicPiecewiseLinear:
    """A periodic piecewise-linear profile defined on one period.

    Parameters
    ----------
    period : float
        Spatial period ``P`` [m].
    phases : tuple of float
        Knot phases in ``[0, 1)``, strictly increasing, starting with 0.
    left, right : tuple of float
        Values [m] just before / at each knot phase; between knots ``k`` and ``k+1`` the profile
        runs linearly from ``right[k]`` to ``left[k+1]`` (``left[0]`` closes the period).
    name : str
        For messages and reports.
    """

    period: float
    phases: tuple[float, ...]
    left: tuple[float, ...]
    right: tuple[float, ...]
    name: str = "piecewise linear"
    smooth: bool = field(default=False, init=False)

    def __post_init__(self) -> None:
        ph = np.asarray(self.phases, dtype=float)
        if not (self.period > 0 and math.isfinite(self.period)):
            raise ValueError(f"{self.name}: period = {self.period} m: must be > 0")
        if (
            ph.ndim != 1
            or ph.size == 0
            or ph[0] != 0.0
            or ph[-1] >= 1.0
            or np.any(np.diff(ph) <= 0)
        ):
            raise ValueError(f"{self.name}: phases must increase from 0 and stay below 1")
        if len(self.left) != ph.size or len(self.right) != ph.size:
            raise ValueError(f"{self.name}: left and right need one value per phase")

    def _shape(self, phase: np.ndarray) -> np.ndarray:
        ph = np.array([*self.phases, 1.0])
        start = np.asarray(self.right)
        end = np.array([*self.left[1:], self.left[0]])  # left rolled by one
        k = np.clip(np.searchsorted(ph, phase, side="right") - 1, 0, len(self.phases) - 1)
        frac = (phase - ph[k]) / (ph[k + 1] - ph[k])
        return start[k] + (end[k] - start[k]) * frac

    def value(self, s: float | np.ndarray) -> np.ndarray:
        """Right-continuous value at ``s``."""
        x = np.asarray(s, dtype=float) / self.period
        return self._shape(x - np.floor(x))

    def knots(self, s0: float, s1: float) -> np.ndarray:
        """Exact positions ``(n + phase_k) P`` of the kinks and jumps in ``[s0, s1]``."""
        return self.knot_limits(s0, s1)[0]

    def knot_limits(self, s0: float, s1: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Knot positions in ``[s0, s1]`` with the exact one-sided limits there."""
        n = np.arange(math.floor(s0 / self.period) - 1, math.ceil(s1 / self.period) + 1)
        ph = np.asarray(self.phases)
        pos = ((n[:, None] + ph[None, :]) * self.period).ravel()
        keep = np.flatnonzero((pos >= s0) & (pos <= s1))
        k = keep % ph.size  # the phase of each kept knot
        return pos[keep], np.asarray(self.left, float)[k], np.asarray(self.right, float)[k]


def triangular(amplitude: float, period: float) -> PeriodicPiecewiseLinear:
    """Triangular profile of Eq. (6): 0 -> ``H`` over the first half period, back to 0.

    Eq. (6) as printed reads ``2H t/T - 2An`` on ``[nT_b, nT + T_b/2]`` and ``-2H t/T + 2H(n+1)``
    on ``(nT_b + 2, (n+1)T_b)``.  The evident intent, used here: ``T -> T_b``, ``A -> H``,
    ``nT_b + 2 -> nT_b + T_b/2`` and ``u2 -> u2b`` -- a continuous triangle wave between 0 and
    ``H`` (it is continuous at ``nT_b + T_b/2``, both branches giving ``H``).
    """
    h = float(amplitude)
    return PeriodicPiecewiseLinear(period, (0.0, 0.5), (0.0, h), (0.0, h), "triangular")


def stepped(amplitude: float, period: float) -> PeriodicPiecewiseLinear:
    """Stepped profile of Eq. (7): 0 on the first half period, ``H`` on the second.

    Eq. (7) prints ``nT + T_c/2`` (read ``nT_c + T_c/2``) and ``u1c = u2(t + t0)`` (read
    ``u2c``).  Point values at the switching instants do not matter; here the profile is
    right-continuous, so it jumps up at ``(n + 1/2) P`` and down at ``n P``.
    """
    h = float(amplitude)
    return PeriodicPiecewiseLinear(period, (0.0, 0.5), (h, 0.0), (0.0, h), "stepped")


def pulsed(amplitude: float, period: float, width: float = PULSE_WIDTH) -> PeriodicPiecewiseLinear:
    """Pulsed profile of Eq. (8): ``H`` on the first ``width`` (2 %) of each period, 0 after.

    (Eq. 8 prints ``u1d = u2(t + t0)``; read ``u2d``.)
    """
    if not 0.0 < width < 1.0:
        raise ValueError(f"pulsed: width = {width}: must be in (0, 1) (fraction of the period)")
    h = float(amplitude)
    return PeriodicPiecewiseLinear(period, (0.0, width), (0.0, h), (h, 0.0), "pulsed")


@dataclass(frozen=True)
class SampledProfile:
    """A measured (or random) rail given by samples, linear between them.

    Parameters
    ----------
    positions : array_like, shape (N,)
        Rail positions [m], non-decreasing; a position repeated twice marks a jump (the first
        value is the left limit, the second the right limit).
    values : array_like, shape (N,)
        Rail error [m] at each position.
    check_range : bool
        Refuse values outside the amplitude range of :data:`elevib.sim.limits.RANGES` (a
        measured rail given in mm instead of m).  Off only for the unit basis profiles that a
        study scales afterwards (:mod:`elevib.sim.studies.study`).
    """

    positions: np.ndarray
    values: np.ndarray
    check_range: bool = field(default=True, repr=False)
    smooth: bool = field(default=False, init=False)

    def __post_init__(self) -> None:
        s = np.array(self.positions, dtype=float)
        u = np.array(self.values, dtype=float)
        if s.ndim != 1 or u.shape != s.shape or s.size < 2:
            raise ValueError(
                f"user profile: positions and values must be 1-D of equal length >= 2, got "
                f"{s.shape} and {u.shape}"
            )
        if not (np.all(np.isfinite(s)) and np.all(np.isfinite(u))):
            raise ValueError("user profile: positions and values must be finite")
        # One range for every rail error (the amplitude's row of the limits table): a profile
        # given in mm instead of m is caught here instead of giving hundreds of m/s^2.
        worst = float(np.max(np.abs(u)))
        if self.check_range and not RANGES["amplitude"].admits(worst):
            raise ValueError(
                f"user profile: values up to {worst:g} m: a rail error must lie within "
                f"+-{RANGES['amplitude'].high:g} m (values in mm instead of m?)"
            )
        d = np.diff(s)
        if np.any(d < 0) or np.any((d[1:] == 0) & (d[:-1] == 0)) or d[0] == 0 or d[-1] == 0:
            raise ValueError(
                "user profile: positions must be non-decreasing, a position may repeat once "
                "(a jump) and not at either end"
            )
        s.flags.writeable = False
        u.flags.writeable = False
        object.__setattr__(self, "positions", s)
        object.__setattr__(self, "values", u)

    def _covers(self, s0: float, s1: float) -> None:
        if s0 < self.positions[0] or s1 > self.positions[-1]:
            raise ValueError(
                f"user profile: covers s in [{self.positions[0]:g}, {self.positions[-1]:g}] m, "
                f"the run needs [{s0:g}, {s1:g}] m"
            )

    def value(self, s: float | np.ndarray) -> np.ndarray:
        """Right-continuous linear interpolation (a repeated position takes its second value)."""
        ss = np.asarray(s, dtype=float)
        p, v = self.positions, self.values
        j = np.clip(np.searchsorted(p, ss, side="right") - 1, 0, p.size - 2)
        j = np.where(p[j + 1] == p[j], j + 1, j)  # never start a segment of zero length
        j = np.clip(j, 0, p.size - 2)
        frac = (ss - p[j]) / (p[j + 1] - p[j])
        return v[j] + (v[j + 1] - v[j]) * frac

    def knots(self, s0: float, s1: float) -> np.ndarray:
        """The sample positions in ``[s0, s1]`` (each once)."""
        return self.knot_limits(s0, s1)[0]

    def knot_limits(self, s0: float, s1: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Sample positions in ``[s0, s1]`` with left/right values (equal except at jumps)."""
        self._covers(s0, s1)
        p, v = self.positions, self.values
        pos, first = np.unique(p, return_index=True)
        last = p.size - 1 - np.unique(p[::-1], return_index=True)[1]
        keep = (pos >= s0) & (pos <= s1)
        return pos[keep], v[first][keep], v[last][keep]


# -- building the four inputs ------------------------------------------------------------------


def default_period(model: str, delta_l: float) -> float:
    """Printed spatial period of a built-in model [m] (Eqs. 5-8): 2, 4, 4 or 2 times ``delta_l``."""
    if model not in DEFAULT_PERIODS:
        raise ValueError(f"model = {model!r}: must be one of {_choices(DEFAULT_PERIODS)}")
    return DEFAULT_PERIODS[model] * delta_l


def make_profile(model: str, amplitude: float, delta_l: float, period: float | None = None):
    """A built-in profile with amplitude ``H`` [m] and spatial period ``period`` [m].

    ``period=None`` takes the printed one, :func:`default_period`.
    """
    if model not in DEFAULT_PERIODS:
        raise ValueError(f"model = {model!r}: must be one of {_choices(DEFAULT_PERIODS)}")
    if not (_is_real(amplitude) and math.isfinite(amplitude) and amplitude >= 0):
        raise ValueError(f"amplitude = {amplitude!r} m: must be a finite number >= 0")
    p = default_period(model, delta_l) if period is None else period
    if not (_is_real(p) and math.isfinite(p) and p > 0):
        raise ValueError(f"period = {p!r} m: must be a finite number > 0 (spatial period)")
    builders = {
        "sinusoidal": SinusoidalProfile,
        "triangular": triangular,
        "stepped": stepped,
        "pulsed": pulsed,
    }
    return builders[model](float(amplitude), float(p))


def channel_offsets(params: Parameters, lead: str = "top") -> np.ndarray:
    """Rail position offsets of shoes 1..4 at ``t = 0`` [m]: ``s_i = v0 t + offset_i``.

    ``lead="top"``: ``(L, 0, L, 0)`` -- the top shoes are ``L = l1 + l2`` ahead, so
    ``u1(t) = u2(t + t0)`` (Eq. 4).  ``lead="bottom"``: ``(0, L, 0, L)``.
    """
    if lead == "top":
        return np.array([params.L, 0.0, params.L, 0.0])
    if lead == "bottom":
        return np.array([0.0, params.L, 0.0, params.L])
    raise ValueError(f"lead = {lead!r}: must be one of {_choices(LEADS)}")


def distribution_signs(distribution: str) -> np.ndarray:
    """Multipliers of the rail profile for shoes 1..4 (Eqs. 17-19): ``(1, 1, s, s)``."""
    if distribution not in DISTRIBUTIONS:
        raise ValueError(
            f"distribution = {distribution!r}: must be one of {_choices(DISTRIBUTIONS)}"
        )
    s = DISTRIBUTIONS[distribution]
    return np.array([1.0, 1.0, s, s])


def interpolation_error_bound(amplitude: float, period: float, v0: float, fs: float) -> float:
    """Largest error of the piecewise-linear interpolant of a sinusoid on a grid of ``1/fs``.

    ``h^2 max|u''| / 8 = h^2 w^2 H / 8`` with ``h = 1/fs`` and ``w = 2 pi v0 / period``.
    """
    w = 2.0 * np.pi * v0 / period
    return (1.0 / fs) ** 2 * w**2 * amplitude / 8.0


def _positive(name: str, value, unit: str) -> float:
    if not (_is_real(value) and math.isfinite(value) and value > 0):
        raise ValueError(f"{name} = {value!r} {unit}: must be a finite number > 0")
    return float(value)


def _resolve_profile(model, amplitude, params, period, profile):
    if model not in MODELS:
        raise ValueError(f"model = {model!r}: must be one of {_choices(MODELS)}")
    if model == "user":
        if profile is None:
            raise ValueError("model = 'user' needs profile=(positions, values) or a Profile")
        if amplitude is not None or period is not None:
            raise ValueError(
                "model = 'user': amplitude and period must be None (give the samples in metres)"
            )
        if isinstance(profile, Profile):
            return profile
        if isinstance(profile, Sequence | np.ndarray) and len(profile) == 2:
            return SampledProfile(*profile)
        raise ValueError("profile: must be (positions, values) arrays or a Profile")
    if profile is not None:
        raise ValueError(f"profile is only used with model = 'user', not {model!r}")
    h = params.amplitude if amplitude is None else amplitude
    return make_profile(model, h, params.delta_l, period)


def _merge_times(times: np.ndarray, priority: np.ndarray, tol: float):
    """Sort, merge times closer than ``tol``; keep the highest-priority (lowest number) one.

    Returns the merged times and, for every input time, the index of its merged time.
    """
    order = np.argsort(times, kind="stable")
    t_sorted = times[order]
    cluster = np.cumsum(np.concatenate(([True], np.diff(t_sorted) > tol))) - 1
    # within each cluster: lowest priority number first, then earliest time
    best = np.lexsort((t_sorted, priority[order], cluster))
    c = cluster[best]  # sorted: each cluster's first entry where it changes
    first = np.flatnonzero(np.concatenate(([True], c[1:] != c[:-1])))
    rep = t_sorted[best[first]]
    index = np.empty(times.size, dtype=int)
    index[order] = cluster
    return rep, index


def rail_inputs(
    model: str,
    distribution: str,
    amplitude: float | None,
    params: Parameters,
    t_end: float,
    fs: float,
    period: float | None = None,
    lead: str = "top",
    profile: Profile | tuple[np.ndarray, np.ndarray] | None = None,
) -> PiecewiseLinear:
    """The four rail inputs ``u1..u4`` over ``[0, t_end]`` as one :class:`PiecewiseLinear`.

    Parameters
    ----------
    model : {"sinusoidal", "triangular", "stepped", "pulsed", "user"}
        Rail profile (Eqs. 5-8), or "user" for ``profile``.
    distribution : {"parallel", "symmetrical", "unilateral"}
        Left/right distribution (Eqs. 17-19).
    amplitude : float or None
        ``H`` [m]; ``None`` takes ``params.amplitude``.  Must be ``None`` for "user".
    params : Parameters
        Supplies ``v0``, ``l1 + l2`` and ``delta_l``.
    t_end : float
        End time [s].
    fs : float
        Sampling rate [Hz] of the grid on which a smooth (sinusoidal) profile is interpolated.
    period : float, optional
        Spatial period [m] of a built-in model; default the printed one (:data:`DEFAULT_PERIODS`).
    lead : {"top", "bottom"}
        Which shoes meet the rail features first (Eq. 4: the top ones).
    profile : Profile or (positions, values), optional
        The user profile for ``model="user"``, positions [m] and values [m].

    Returns
    -------
    PiecewiseLinear
        Knots: 0, ``t_end``, every kink/jump of every channel (exact), plus the grid ``k/fs`` when
        the profile is smooth.  Channels are (u1, u2, u3, u4) = (top-left, bottom-left,
        top-right, bottom-right).
    """
    t_end = _positive("t_end", t_end, "s")
    fs = _positive("fs", fs, "Hz")
    prof = _resolve_profile(model, amplitude, params, period, profile)
    signs = distribution_signs(distribution)
    offsets = channel_offsets(params, lead)
    v0 = params.v0

    # Candidate knot times with priorities: 0 = end points, 1 = exact knots, 2 = grid.
    times = [np.array([0.0, t_end])]
    prio = [np.zeros(2, dtype=int)]
    owned: list[tuple[int, np.ndarray, np.ndarray, np.ndarray, int]] = []
    start = 2
    for c in range(4):
        if signs[c] == 0.0:
            continue
        pos, lft, rgt = prof.knot_limits(offsets[c], offsets[c] + v0 * t_end)
        tk = np.clip((pos - offsets[c]) / v0, 0.0, t_end)
        times.append(tk)
        prio.append(np.ones(tk.size, dtype=int))
        owned.append((c, lft, rgt, np.arange(start, start + tk.size), tk.size))
        start += tk.size
    if prof.smooth:
        grid = np.arange(math.floor(t_end * fs) + 1) / fs
        grid = grid[grid < t_end]
        times.append(grid)
        prio.append(np.full(grid.size, 2, dtype=int))
    knots, index = _merge_times(np.concatenate(times), np.concatenate(prio), _MERGE_TOL)

    # Default: the channel is continuous at the knot, evaluate its profile there: in one call,
    # once for each offset (the two shoes at one height share theirs).
    offs = sorted(set(offsets.tolist()))  # (0 and L: no signed zero to tell apart)
    s = np.array(offs)[:, None] + v0 * knots[None, :]
    which = [offs.index(o) for o in offsets.tolist()]
    left = signs[:, None] * prof.value(s.ravel()).reshape(s.shape)[which]
    right = left.copy()
    # Exact limits at each channel's own knots (first knot of a merged cluster gives the left
    # limit, the last one the right limit).
    for c, lft, rgt, ids, n in owned:
        if n == 0:
            continue
        j = index[ids]  # non-decreasing: the knots of one channel are sorted
        first = np.concatenate(([True], np.diff(j) > 0))
        last = np.concatenate((np.diff(j) > 0, [True]))
        left[c, j[first]] = signs[c] * lft[first]
        right[c, j[last]] = signs[c] * rgt[last]
    zero = signs == 0.0
    left[zero] = 0.0
    right[zero] = 0.0
    return PiecewiseLinear(knots, left, right)
