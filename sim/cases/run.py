"""One simulated case of the paper: parameters + excitation + settings -> response -> metric.

Every choice the paper leaves open is a named field of :class:`Settings` with a documented default.
The defaults are what we take to be the paper's Simulink set-up; each alternative is one of the
hypotheses the report tests when our numbers disagree with the paper's.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from elevib.sim import limits
from elevib.sim.cases.settings import Settings, samples
from elevib.sim.engines.dispatch import Batch, responses
from elevib.sim.engines.periodic import periodic_initial_state
from elevib.sim.engines.solver import (
    STREAM_BLOCK,
    Response,
    sample_input,
    simulate,
    time_grid,
)
from elevib.sim.limits import MAX_SAMPLES, RANGES, LimitError
from elevib.sim.model.params import Parameters
from elevib.sim.model.system import LinearSystem
from elevib.sim.rails.envelope import ARC_SEGMENTS, STEPPED_MODELS, rail_profile
from elevib.sim.rails.excitation import (
    DEFAULT_PERIODS,
    DISTRIBUTIONS,
    EXCITATIONS,
    PiecewiseLinear,
    channel_offsets,
    distribution_signs,
    make_profile,
    rail_inputs,
)
from elevib.sim.readings import metrics as _metrics
from elevib.sim.readings import weighting as _weighting

__all__ = [
    "MAX_SAMPLES",
    "Settings",
    "SmoothRails",
    "check_budget",
    "clear_case_caches",
    "metric",
    "peak_to_peak",
    "rail_span",
    "response",
    "EXCITATIONS",
    "ResolutionWarning",
    "SAMPLES_PER_PERIOD",
    "case_inputs",
    "case_metrics",
    "case_rails",
    "case_system",
    "case_systems",
    "check_case",
    "initial_state",
    "metric_rows",
    "resolution_check",
    "samples",
    "start_states",
    "temporal_period",
]


#: Bytes one knot of the rail inputs costs while the inputs are built (times, two limits of four
#: channels, and the merge's temporaries).
KNOT_BYTES = 240
#: Bytes per sample besides the requested outputs: the time grid and the metric's temporaries.
SAMPLE_BYTES = 56
#: Bytes per sample of a record simulated in one piece (short records, sweeps with shared
#: inputs): the sampled inputs and the modal recurrence.
WHOLE_RECORD_BYTES = 1000


def rail_knots(params: Parameters, excitation: str, settings: Settings, t_end: float) -> float:
    """Estimated knots of the four rail inputs over ``[0, t_end]``, before building them.

    A smooth rail (the sinusoid) is interpolated on the sampling grid, which the four channels
    share; the others have their own switching instants, a fixed number per spatial period.
    """
    prof = make_profile(excitation, 1.0, params.delta_l, settings.period)
    if getattr(prof, "smooth", False):
        return samples(t_end, settings.fs) + 8
    lam = settings.period or DEFAULT_PERIODS[excitation] * params.delta_l
    per_period = len(prof.phases)  # (the knots of one period [0, lam): one a phase)
    if settings.rise != "step" and excitation in STEPPED_MODELS:
        per_period *= ARC_SEGMENTS + 1  # each jump of the envelope: an arc of straight pieces
    return 4 * (per_period * (params.v0 * t_end / lam + 3) + 2)


def check_budget(
    params: Parameters, excitation: str, settings: Settings, n_outputs: int = 1
) -> dict[str, float]:
    """Refuse, before any work, a case whose samples, knots or memory exceed the budgets.

    The budgets are :data:`elevib.sim.limits.MAX_SAMPLES`, :data:`~elevib.sim.limits.MAX_KNOTS`
    and :data:`~elevib.sim.limits.MEMORY_BUDGET`; the initial state's period counts (a periodic
    start at a tiny velocity needs a very long period).  Returns the estimates
    (``samples``, ``knots``, ``bytes``).

    Raises
    ------
    LimitError
        Naming what the request would need and the budget.
    """
    t_input = settings.duration
    n = samples(settings.duration, settings.fs)
    if settings.initial_state == "periodic":
        period = temporal_period(params, excitation, settings)
        n_period = samples(period, settings.fs)
        if n_period > MAX_SAMPLES:
            raise LimitError(
                f"initial_state = 'periodic': one rail period is {period:.4g} s (v0 = "
                f"{params.v0:g} m/s), {n_period:.3g} samples at {settings.fs:g} Hz: at most "
                f"{MAX_SAMPLES:.0e} (raise the velocity or use another initial state)"
            )
        t_input = max(t_input, period)
    knots = rail_knots(params, excitation, settings, t_input)
    if _streams_smooth(excitation, settings):
        # The smooth rail of a streamed record is made block by block (SmoothRails); only the
        # periodic start's period is built whole.
        t_whole = (
            temporal_period(params, excitation, settings) if t_input > settings.duration else 0
        )
        knots = samples(t_whole, settings.fs) + 8 if t_whole else 8
    if knots > limits.MAX_KNOTS:
        raise LimitError(
            f"the {excitation} rail over {t_input:g} s at v0 = {params.v0:g} m/s with "
            f"delta_l = {params.delta_l:g} m has {knots:.3g} knots: at most "
            f"{limits.MAX_KNOTS:.0e} (shorten the record, or raise delta_l)"
        )
    per_sample = 8 * n_outputs + SAMPLE_BYTES
    if max(n, samples(t_input, settings.fs)) <= STREAM_BLOCK:
        per_sample += WHOLE_RECORD_BYTES
    need = n * per_sample + knots * KNOT_BYTES
    limits.check_memory(
        need,
        f"{settings.duration:g} s at {settings.fs:g} Hz ({n:.3g} samples, {n_outputs} "
        f"output(s), {knots:.3g} rail knots)",
        "shorten the record or lower fs",
    )
    return {"samples": n, "knots": knots, "bytes": need}


def _streams_smooth(excitation: str, settings: Settings) -> bool:
    """Whether a case's rail is smooth and its record long: its inputs are made block by block."""
    if samples(settings.duration, settings.fs) <= STREAM_BLOCK:
        return False
    return getattr(make_profile(excitation, 1.0, 1.0, settings.period), "smooth", False)


@dataclass(frozen=True)
class SmoothRails:
    """The four inputs of a smooth (sinusoidal) rail on the sampling grid, made window by window.

    The same function as :func:`~elevib.sim.rails.excitation.rail_inputs` gives (the interpolant of
    the profile on the grid ``k / fs``), built only for the window a block of the streamed solver
    asks for (:meth:`window`), so a long record never holds the knots of the whole record.
    """

    profile: object
    signs: np.ndarray
    offsets: np.ndarray
    v0: float
    fs: float

    @classmethod
    def of(cls, params, excitation, distribution, amplitude, settings) -> SmoothRails:
        """The rails of a case."""
        prof = make_profile(excitation, amplitude, params.delta_l, settings.period)
        signs = distribution_signs(distribution)
        return cls(prof, signs, channel_offsets(params, settings.lead), params.v0, settings.fs)

    def window(self, t0: float, t1: float) -> PiecewiseLinear:
        """The inputs on the grid knots from (just before) ``t0`` to (just after) ``t1``."""
        k0 = max(int(np.floor(t0 * self.fs)) - 2, 0)
        k1 = int(np.ceil(t1 * self.fs)) + 2
        t = np.arange(k0, k1 + 1) / self.fs
        values = np.vstack(
            [self.signs[c] * self.profile.value(self.offsets[c] + self.v0 * t) for c in range(4)]
        )
        values[self.signs == 0.0] = 0.0
        return PiecewiseLinear(t, values, values.copy())


def check_case(excitation: str, distribution: str, amplitude: float) -> None:
    """Raise ValueError naming the argument when a case is not one the model knows."""
    if excitation not in EXCITATIONS:
        raise ValueError(f"excitation = {excitation!r}: must be one of {', '.join(EXCITATIONS)}")
    if distribution not in DISTRIBUTIONS:
        raise ValueError(
            f"distribution = {distribution!r}: must be one of {', '.join(DISTRIBUTIONS)}"
        )
    RANGES["amplitude"].check(amplitude, "amplitude")


def temporal_period(params: Parameters, excitation: str, settings: Settings) -> float:
    """Period in time [s] of the rail input: spatial period / v0."""
    lam = settings.period or DEFAULT_PERIODS[excitation] * params.delta_l
    return lam / params.v0


class ResolutionWarning(UserWarning):
    """The sampling rate is too low to show the peaks of a mode that the output contains."""


#: Samples per period of a mode below which its peaks are under-resolved (peak error up to
#: ``(pi / n)^2 / 2``, 5 % at 10 samples per period).
SAMPLES_PER_PERIOD = 10


def rail_resolution_check(params: Parameters, excitation: str, settings: Settings) -> str:
    """A message when the rail itself repeats faster than ``fs`` resolves (``""`` when fine).

    The cabin's acceleration follows the rail's own rate ``v0 / lambda`` through the shoes'
    damping (the output's feed-through), so ``fs`` needs :data:`SAMPLES_PER_PERIOD` samples of
    the rail's period as it does of a mode's (finding F27: 1 mm sections at 2.5 m/s).
    """
    f_rail = 1.0 / temporal_period(params, excitation, settings)
    need = SAMPLES_PER_PERIOD * f_rail
    if settings.fs >= need:
        return ""
    return (
        f"fs = {settings.fs:g} Hz under-resolves the {excitation} rail, which repeats at "
        f"{f_rail:.4g} Hz (v0 = {params.v0:g} m/s): use fs >= {need:.0f} Hz "
        f"({SAMPLES_PER_PERIOD} samples per period); peaks between samples are missed."
    )


def resolution_check(system: LinearSystem, fs: float, output: str = "a_h") -> list[str]:
    """Modes visible in ``output`` whose damped frequency needs more than ``fs`` to resolve.

    A mode is *visible* when its share of the output's step response (``|C v| |w B| / |lam|^2``)
    is at least 1e-3 of the largest.  Returns one message per such mode (empty when fine).
    """
    mf = system.modal
    rows = system.output_index(output)
    Cm = np.abs(system.C[rows] @ mf.V)[0]
    Gm = np.max(np.abs(mf.W @ system.B), axis=1)
    share = Cm * Gm / np.abs(mf.lam) ** 2
    out = []
    for m in np.flatnonzero(share >= 1e-3 * share.max()):
        f = abs(mf.lam[m].imag) / (2 * np.pi)
        need = SAMPLES_PER_PERIOD * f
        if fs < need:
            zeta = -mf.lam[m].real / abs(mf.lam[m])
            kind = (
                "cabin" if np.max(np.abs(mf.V[:2, m])) >= np.max(np.abs(mf.V[2:6, m])) else "roller"
            )
            out.append(
                f"fs = {fs:g} Hz under-resolves the {kind} mode at {f:.2f} Hz "
                f"(zeta = {zeta:.3f}) seen in {output}: use fs >= {need:.0f} Hz "
                f"({SAMPLES_PER_PERIOD} samples per period). The solver is still exact "
                "at the samples; peaks between samples are missed."
            )
    return out


def case_system(params: Parameters, settings: Settings) -> LinearSystem:
    """The linear system for ``params`` with the acceleration output at ``settings.height``.

    The height must lie on the cabin between its guide shoes, ``[-l2, +l1]``.
    """
    if not (-params.l2 - 1e-12 <= settings.height <= params.l1 + 1e-12):
        raise ValueError(
            f"height = {settings.height:g} m: must be in [{-params.l2:g}, {params.l1:g}] m, on "
            "the cabin between the bottom (-l2) and top (+l1) guide shoes"
        )
    return LinearSystem.from_parameters(params, height=settings.height)


def case_systems(params: list[Parameters], settings: Settings) -> list[LinearSystem]:
    """:func:`case_system` of many parameter sets, their matrices in one vectorised call."""
    for p in params:
        if not (-p.l2 - 1e-12 <= settings.height <= p.l1 + 1e-12):
            case_system(p, settings)  # raises, naming the range
    args = np.array([p.kernel_args() for p in params])
    return LinearSystem.many_from_kernel_args(args, settings.height)


def initial_state(
    system: LinearSystem, u, params: Parameters, excitation: str, settings: Settings
) -> np.ndarray:
    """The state at ``t = 0`` chosen by ``settings.initial_state``."""
    if settings.initial_state != "periodic":
        return start_state(system, np.asarray(u.right)[:, 0], settings)
    return periodic_initial_state(
        system, u, temporal_period(params, excitation, settings), settings.fs
    )


def start_state(system: LinearSystem, u0: np.ndarray, settings: Settings) -> np.ndarray:
    """The state at ``t = 0`` for a ``"rest"`` or ``"static"`` start, from the rails there."""
    if settings.initial_state == "rest":
        # P = 0 and P' = 0 just after t = 0 (the rails may already be displaced).
        n = system.n_states // 2
        return system.state(np.zeros(n), np.zeros(n), u0)
    if settings.initial_state == "static":
        # Static equilibrium: A X + B u0 = 0.
        return np.linalg.solve(system.A, -system.B @ u0)
    raise ValueError(f"initial_state = {settings.initial_state!r}: needs the whole rail input")


def start_states(systems: list[LinearSystem], u0: np.ndarray, settings: Settings) -> np.ndarray:
    """:func:`start_state` of each system with its rails at ``t = 0`` (``u0``: one row a system
    or one row for all), ``(len(systems), n_states)``: the products of all systems stacked."""
    u0 = np.broadcast_to(np.asarray(u0, dtype=float), (len(systems), systems[0].B.shape[1]))
    if settings.initial_state == "rest":  # [P, P' - G u0] with P = P' = 0, G the top of B
        n = systems[0].n_states // 2
        G = np.stack([s.B[:n] for s in systems])
        return np.concatenate((np.zeros((len(systems), n)), -(G @ u0[..., None])[..., 0]), axis=1)
    if settings.initial_state == "static":  # A X + B u0 = 0
        A = np.stack([s.A for s in systems])
        Bu = np.stack([s.B for s in systems]) @ u0[..., None]
        return np.linalg.solve(A, -Bu)[..., 0]
    raise ValueError(f"initial_state = {settings.initial_state!r}: needs the whole rail input")


def response(
    params: Parameters,
    excitation: str = "stepped",
    distribution: str = "unilateral",
    amplitude: float = 1e-3,
    settings: Settings | None = None,
    outputs: str | tuple[str, ...] | None = "a_h",
    system: LinearSystem | None = None,
    final_state: bool = True,
    method: str = "lapack",
    inputs=None,
) -> Response:
    """Simulate one case.

    Parameters
    ----------
    params : Parameters
        The elevator.
    excitation : {"sinusoidal", "triangular", "stepped", "pulsed"}
        Rail model of Eqs. (5)-(8).
    distribution : {"parallel", "symmetrical", "unilateral"}
        Left/right distribution of Eqs. (17)-(19).
    amplitude : float
        ``H`` [m].
    settings : Settings, optional
        Record, initial state, output height ...; defaults of :class:`Settings`.
    outputs : str or tuple of str or None
        Output names (:data:`sim.model.kernels.OUTPUT_NAMES`); ``None`` for all.
    system : LinearSystem, optional
        A prebuilt system for ``params`` and ``settings.height`` (saves its construction).
    final_state : bool
        Whether to return the state at the last sample (one more pass over the record: for one
        output a quarter to two fifths of the solver's time, ``make bench``; ``False`` when it
        is not needed).
    method : {"lapack", "lfilter", "expm"}
        The solver's method (:data:`sim.engines.solver.METHODS`).
    inputs : tuple (PiecewiseLinear, SampledInput), optional
        The rail inputs of this case already built (by :func:`case_inputs`); sweeps whose
        variable does not change the rails reuse them.

    Returns
    -------
    Response

    Notes
    -----
    What the call builds when it is not given is kept for the next calls: the last
    :data:`SYSTEM_CACHE` systems (with their modal forms and resolution messages, keyed by the
    kernel arguments, the height and ``fs``) and the last :data:`INPUT_CACHE` sampled rails with
    their time grid (keyed by the parameters, the case and the settings), all read-only; a loop
    over cases of one car, or over cars on one rail, builds each once.  The numbers are those of
    a call that builds everything (``tests/test_public_call.py``); :func:`clear_case_caches`
    empties them.

    Examples
    --------
    >>> from elevib.sim.model.params import load_parameters
    >>> p, s = load_parameters(), Settings(duration=2.0)
    >>> a, b = response(p, settings=s), response(p, settings=s)  # the second finds it all kept
    >>> bool((a.y == b.y).all()), a.names, a.final_state.shape
    (True, ('a_h',), (12,))
    """
    settings = settings or Settings()
    check_case(excitation, distribution, amplitude)
    if system is None:
        if not _height_fits(params, settings):
            case_system(params, settings)  # raises, naming the range
        system, messages = _system_of(tuple(params.kernel_args()), settings.height, settings.fs)
    else:
        messages = resolution_check(system, settings.fs)
    n_out = len(system.output_index(outputs))
    if inputs is None:
        check_budget(params, excitation, settings, n_out)
    for msg in messages:
        warnings.warn(msg, ResolutionWarning, stacklevel=2)
    if inputs is None and (msg := rail_resolution_check(params, excitation, settings)):
        warnings.warn(msg, ResolutionWarning, stacklevel=2)
    long_record = samples(settings.duration, settings.fs) > STREAM_BLOCK
    t = None  # the record's time grid, made once
    if inputs is None and _streams_smooth(excitation, settings):
        # A long record of a smooth rail: the solver makes its inputs block by block; the
        # initial state needs them only at t = 0 (or over one period).
        sampled = SmoothRails.of(params, excitation, distribution, amplitude, settings)
        start = 2.0 / settings.fs
        if settings.initial_state == "periodic":
            start = max(start, temporal_period(params, excitation, settings))
        u = sampled.window(0.0, start)
    elif inputs is None and long_record:
        # A long record is streamed by the solver from the knots (nothing sampled is kept).
        u = case_rails(params, excitation, distribution, amplitude, settings)
        sampled = u
    elif inputs is None:
        kept = _inputs_of if _hashable(params, settings) else _case_inputs
        u, sampled, t = kept(params, excitation, distribution, amplitude, settings)
    else:
        u, sampled = inputs
    if t is None:
        t = time_grid(settings.duration, settings.fs)
    x0 = initial_state(system, u, params, excitation, settings)
    r = simulate(system, sampled, t, x0=x0, outputs=outputs, final_state=final_state, method=method)
    if not np.all(np.isfinite(r.y)):
        raise ValueError(
            "the response is not finite: the parameters make the model numerically singular "
            "(check the ratios of the masses, stiffnesses and damping)"
        )
    return r


#: How many systems (with their modal forms and resolution messages) and how many sampled rail
#: inputs :func:`response` keeps.  A system is a few kB; one sampled input of a record that is not
#: streamed (at most :data:`~elevib.sim.engines.solver.STREAM_BLOCK` samples) with its time grid
#: at most 3.5 MB, so the inputs' cache holds at most about 14 MB.
SYSTEM_CACHE, INPUT_CACHE = 32, 4


def _height_fits(params: Parameters, settings: Settings) -> bool:
    return -params.l2 - 1e-12 <= settings.height <= params.l1 + 1e-12


@lru_cache(maxsize=SYSTEM_CACHE)
def _system_of(args: tuple[float, ...], height: float, fs: float) -> tuple[LinearSystem, tuple]:
    """The system of kernel arguments ``args`` at ``height``, its modal form computed, and the
    messages of :func:`resolution_check` at ``fs``.

    Safe to keep: a :class:`LinearSystem` is a pure function of exactly these numbers
    (:meth:`LinearSystem.from_kernel_args`), its matrices are made read-only here, and
    :func:`response` hands it only to the solver, which reads it.
    """
    system = LinearSystem.from_kernel_args(args, height)
    for a in (system.A, system.B, system.C, system.D, system.E):
        a.flags.writeable = False
    return system, tuple(resolution_check(system, fs))


@lru_cache(maxsize=INPUT_CACHE)
def _inputs_of(
    params: Parameters, excitation: str, distribution: str, amplitude: float, settings: Settings
) -> tuple:
    """:func:`case_rails` of a case, its samples on the record's grid and the grid, kept.

    Safe to keep: all three are pure functions of the frozen (hashable) arguments, the knots are
    stored read-only (:class:`~elevib.sim.rails.excitation.PiecewiseLinear`) and so are the
    sampled arrays and the grid here; :func:`response` hands them only to the initial state and
    the solver, which read them.
    """
    u, sampled, t = _case_inputs(params, excitation, distribution, amplitude, settings)
    for name in ("plus", "minus", "slope", "sub_k", "sub_a", "sub_b", "sub_start", "sub_end"):
        getattr(sampled, name).flags.writeable = False
    t.flags.writeable = False
    return u, sampled, t


def _hashable(*keys) -> bool:
    """Whether ``keys`` can key a cache (a parameter set with an unhashable field cannot)."""
    try:
        hash(keys)
    except TypeError:
        return False
    return True


def clear_case_caches() -> None:
    """Empty the caches of :func:`response` (the systems and the sampled rails it keeps).

    The numbers never depend on them; ``make bench`` clears them to time a call that finds
    nothing kept.
    """
    _system_of.cache_clear()
    _inputs_of.cache_clear()


def case_inputs(
    params: Parameters, excitation: str, distribution: str, amplitude: float, settings: Settings
) -> tuple:
    """The rail inputs of a case and their resolution on the record's time grid."""
    return _case_inputs(params, excitation, distribution, amplitude, settings)[:2]


def _case_inputs(params, excitation, distribution, amplitude, settings) -> tuple:
    """:func:`case_inputs` and the record's time grid."""
    u = case_rails(params, excitation, distribution, amplitude, settings)
    t = time_grid(settings.duration, settings.fs)
    return u, sample_input(u, t), t


def rail_span(params: Parameters, excitation: str, settings: Settings) -> float:
    """The time the rails of a case must cover [s]: the record, or one whole rail period when
    that is longer and the start is periodic (:func:`initial_state` integrates over it)."""
    if settings.initial_state != "periodic":
        return settings.duration
    return max(settings.duration, temporal_period(params, excitation, settings))


def case_rails(
    params: Parameters,
    excitation: str,
    distribution: str,
    amplitude: float,
    settings: Settings,
    profile=None,
):
    """The rail inputs of a case (a :class:`~elevib.sim.rails.excitation.PiecewiseLinear`),
    over :func:`rail_span`.

    With ``settings.rise == "envelope"`` each step and pulse of the rail is the roller's envelope
    (:func:`sim.rails.envelope.rail_profile`); the printed rails of Eqs. (5)-(8) otherwise.  A
    given ``profile`` (a rail's shape along the hoistway, already at its amplitude) stands in
    for the rail model's.
    """
    t_input = rail_span(params, excitation, settings)
    if profile is None and settings.rise != "step" and excitation in STEPPED_MODELS:
        profile = rail_profile(excitation, amplitude, params, settings.period, settings.rise)
    if profile is not None:
        return rail_inputs(
            "user",
            distribution,
            None,
            params,
            t_input,
            settings.fs,
            lead=settings.lead,
            profile=profile,
        )
    return rail_inputs(
        excitation,
        distribution,
        amplitude,
        params,
        t_input,
        settings.fs,
        period=settings.period,
        lead=settings.lead,
    )


def metric(signal: np.ndarray, settings: Settings) -> float:
    """The metric chosen by ``settings`` of one acceleration record [m/s^2].

    A record that is exactly zero (no excitation: ``H = 0``, from rest) has every metric 0.  The
    ISO metrics of a record with fewer than three zero crossings are undefined: a
    :class:`ValueError` says so and names the remedy.
    """
    a = np.asarray(signal, dtype=float)
    if a.size and not np.any(a):
        return 0.0  # exact: a record of zeros has no peaks, so no peak-to-peak value
    if settings.weighting == "wd":
        # Weight the whole record first, so the filter's own start-up is not inside the window.
        a = _weighting.apply(a, settings.fs, _weighting.WD)
    if settings.skip > 0:
        a = a[int(round(settings.skip * settings.fs)) :]
    if settings.metric == "literal":
        return _metrics.peak_to_peak_literal(a)
    try:
        if settings.metric == "iso_max":
            return _metrics.max_peak_to_peak(a)
        return _metrics.a95(a)
    except ValueError:
        crossings = int(np.count_nonzero(np.diff(np.sign(a[a != 0])) != 0))
        if crossings >= 2:
            raise
        raise ValueError(
            f"metric {settings.metric}: the record ({settings.duration:g} s) has {crossings} zero "
            "crossing(s), too few for an ISO 18738 peak-to-peak value: use a longer duration "
            "or the literal metric"
        ) from None


def case_metrics(systems, inputs, t: np.ndarray, x0, settings: Settings, cross: bool = False):
    """:func:`metric` of each case of the :class:`~sim.engines.request.Batch` of ``systems``,
    ``inputs``, start states ``x0`` and ``cross``, by :func:`sim.engines.dispatch.responses`:
    the literal one (max - min) from the cases' extremes, taken where the engine forms the
    responses (no ``(B, N)`` array is made), the others from chunks of responses.

    Examples
    --------
    >>> from elevib.sim.model.params import load_parameters
    >>> from elevib.sim.engines.solver import simulate, time_grid
    >>> p, s = load_parameters(), Settings(duration=2.0)
    >>> t = time_grid(2.0, 1000.0)
    >>> systems = [case_system(p.replace(k2=k), s) for k in (6e4, 1.5e5)]
    >>> _, u = case_inputs(p, "stepped", "unilateral", 1e-3, s)
    >>> m = case_metrics(systems, u, t, None, s)
    >>> y = simulate(systems[1], u, t, outputs="a_h").y[0]
    >>> bool(abs(m[1] - metric(y, s)) <= 1e-9 * m[1])
    True
    """
    start = int(round(settings.skip * settings.fs))
    if settings.metric == "literal" and settings.weighting == "none" and start < t.size:
        ext = responses(Batch.of(systems, inputs, t, x0=x0, cross=cross, extremes=start))
        ptp = ext[:, 0] - ext[:, 1]  # peak_to_peak_literal of each case
        if np.all(np.isfinite(ptp)):  # else a case holds a nan or an inf: metric() says so
            return ptp
    batch = Batch.of(systems, inputs, t, x0=x0, cross=cross)
    return responses(batch, reduce=lambda y: metric_rows(y, settings))


def metric_rows(y: np.ndarray, settings: Settings) -> np.ndarray:
    """:func:`metric` of every row of ``y``; the literal one (max - min) for all rows at once."""
    if settings.metric == "literal" and settings.weighting == "none":
        a = y[:, int(round(settings.skip * settings.fs)) :]
        ptp = np.max(a, axis=1) - np.min(a, axis=1)  # peak_to_peak_literal of each row
        if np.all(np.isfinite(ptp)):  # else a row holds a nan or an inf: metric() says so
            return ptp
    return np.array([metric(r, settings) for r in y])


def peak_to_peak(
    params: Parameters,
    excitation: str = "stepped",
    distribution: str = "unilateral",
    amplitude: float = 1e-3,
    settings: Settings | None = None,
    system: LinearSystem | None = None,
    method: str = "lapack",
) -> float:
    """The cabin's peak-to-peak acceleration metric for one case [m/s^2].

    Examples
    --------
    The model is linear in the rail amplitude ``H`` (so is the literal metric):

    >>> from elevib.sim.model.params import load_parameters
    >>> p, s = load_parameters(), Settings(duration=2.0)
    >>> round(peak_to_peak(p, amplitude=2e-3, settings=s) / peak_to_peak(p, settings=s), 9)
    2.0
    """
    settings = settings or Settings()
    r = response(
        params,
        excitation,
        distribution,
        amplitude,
        settings,
        outputs="a_h",
        system=system,
        final_state=False,
        method=method,
    )
    return metric(r.y[0], settings)
