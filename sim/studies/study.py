"""Random rails from an installation tolerance, and the tolerance Monte Carlo study.

Random rails
------------
A rail is made of straight sections of length ``dl`` (the bracket spacing).  At each joint
``s_j = s0 + offset + j dl`` the next section starts displaced by a **joint step** ``d_j`` [m]
and turned by a **joint kink** ``k_j`` [m/m] relative to the previous one; the rail is straight
and on its reference line before the first joint.  So, with ``H`` the unit step and ``(.)_+``
the positive part,

``u(s) = sum_j d_j H(s - s_j) + k_j (s - s_j)_+``.

Each quantity is drawn independently per joint and per rail from its :class:`Tolerance`:
``"uniform"`` on ``[-limit, +limit]``, or ``"normal"`` with ``sigma = limit / 3`` clipped to
``[-limit, +limit]`` (the limit read as a 3-sigma tolerance).  Numbers come from NumPy's
``Generator(PCG64(SeedSequence(seed, spawn_key=(batch,))))``: the same seed and batch size give
the same rails on every machine and in every process, whichever batch runs where.

Optionally (``RailSpec.psd``) each rail also carries a random lateral deviation with a PSD
given as a table (:mod:`sim.rails.psd`), independent per case and per rail, its phases from the
stream ``SeedSequence(seed, spawn_key=(batch, 1))`` (so the joints of a seed do not change when
a PSD is added).  It is a smooth rail, taken on the sampling grid as the sinusoidal rail is
(:func:`sim.rails.psd.grid_values` at the bottom shoes' positions ``v0 t`` and the top shoes'
``L + v0 t``, exact for any ``L``).

The engine
----------
The rail is linear in ``(d, k)``, so every case is a linear combination of ``K = 2 rails x
n_joints x 2`` basis inputs (a unit step or a unit kink at one joint of one rail) and, the model
and the initial state (``"rest"`` or ``"static"``) being linear, its response is the same
combination of the ``K`` basis responses.  The cases of a batch are so a weighted batch of the
engine interface (:func:`sim.engines.dispatch.responses` of :meth:`Batch.weighted` over
:func:`study_batch`, the superposition backend :mod:`sim.engines.superposition`: the basis
responses computed once per study and process with the exact solver's discretisation, and kept).
A case then costs one row of a matrix product, ``2 N K`` flops, plus ``2 N`` comparisons for the
peak-to-peak.  A PSD part is not a combination of a few shared inputs: each case's is simulated
through the engine interface (one system's full responses, the batched recurrences) and added
to its joints' combination (the model is linear).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from elevib.sim import limits
from elevib.sim.cases.run import Settings, case_system, initial_state, metric
from elevib.sim.engines.batch import CHUNK, Basis, modal_plan
from elevib.sim.engines.dispatch import Batch, responses
from elevib.sim.engines.solver import SampledInput, sample_input, time_grid
from elevib.sim.engines.superposition import MAP_ROWS, basis_responses, reduce_chunk
from elevib.sim.model.params import Parameters
from elevib.sim.rails.excitation import PiecewiseLinear, SampledProfile
from elevib.sim.rails.psd import PsdTable, grid_size, grid_values, phases, rng_for
from elevib.sim.rails.survey import Rails, survey_inputs
from elevib.sim.readings import weighting as _weighting
from elevib.sim.readings.metrics import gbt10058_limit

__all__ = [
    "limits_for",
    "allowable_step",
    "check_study",
    "psd_grid",
    "psd_pilot",
    "study_memory",
    "quantile_interval",
    "RailSpec",
    "Study",
    "Tolerance",
    "random_coefficients",
    "study_basis",
    "study_batch",
    "run_batch",
    "task",
    "wilson_interval",
    "max_processes",
]


def limits_for(metric_name: str) -> dict[str, float]:
    """The GB/T 10058-2009 limit a study's metric is held against, by name [m/s^2].

    The A95 is held against the A95 limit, every other metric against the maximum
    (:func:`sim.readings.metrics.gbt10058_limit`).

    >>> limits_for("literal"), limits_for("a95")
    ({'GB/T 10058-2009 horizontal': 0.2}, {'GB/T 10058-2009 horizontal A95': 0.15})
    """
    if metric_name == "a95":
        return {"GB/T 10058-2009 horizontal A95": gbt10058_limit("a95")}
    return {"GB/T 10058-2009 horizontal": gbt10058_limit(metric_name)}  # checks the name


DISTRIBUTIONS = ("uniform", "normal")


@dataclass(frozen=True)
class Tolerance:
    """A tolerance on one joint quantity.

    Attributes
    ----------
    limit : float
        Tolerance (half-width) in SI units (m for a step, m/m for a kink); 0 switches it off.
    distribution : {"uniform", "normal"}
        ``"uniform"`` on ``[-limit, limit]``; ``"normal"``: ``sigma = limit / 3`` clipped there.
    """

    limit: float
    distribution: str = "uniform"

    def __post_init__(self) -> None:
        if not (math.isfinite(self.limit) and self.limit >= 0):
            raise ValueError(f"tolerance limit = {self.limit!r}: must be a finite number >= 0")
        if self.distribution not in DISTRIBUTIONS:
            raise ValueError(
                f"distribution = {self.distribution!r}: must be one of {', '.join(DISTRIBUTIONS)}"
            )

    def draw(self, rng: np.random.Generator, shape: tuple[int, ...]) -> np.ndarray:
        """Samples of the quantity (SI)."""
        if self.distribution == "uniform":
            return rng.uniform(-self.limit, self.limit, shape)
        return np.clip(rng.normal(0.0, self.limit / 3.0, shape), -self.limit, self.limit)


@dataclass(frozen=True)
class RailSpec:
    """How random rails are made.

    Attributes
    ----------
    step : Tolerance
        Joint step [m].  Default ``+-0.5 mm`` uniform: an assumption of this project (half the
        paper's reference amplitude ``H``), not a standard's value.
    kink : Tolerance
        Joint kink [m/m].  Default 0 (off).
    section : float or None
        Section length [m]; ``None``: the bracket spacing ``delta_l`` of the parameters.
    offset : float or None
        Distance [m] from the start position of the bottom shoes to the first joint; ``None``:
        half a section (no joint at a shoe at ``t = 0``).
    psd : PsdTable or None
        A lateral-deviation PSD (:mod:`sim.rails.psd`) of a random deviation added to every rail;
        ``None`` (default): none.
    """

    step: Tolerance = field(default_factory=lambda: Tolerance(0.5e-3))
    kink: Tolerance = field(default_factory=lambda: Tolerance(0.0))
    section: float | None = None
    offset: float | None = None
    psd: PsdTable | None = None


@dataclass(frozen=True)
class Study:
    """Everything that fixes a tolerance study's numbers (hashable: workers cache its basis).

    Attributes
    ----------
    params : Parameters
    settings : Settings
        ``initial_state`` must be ``"rest"`` or ``"static"`` (linear in the rail).
    spec : RailSpec
    cases : int
    seed : int
    batch : int
        Cases per batch: the unit of work, of seeding and of the files written.
    """

    params: Parameters
    settings: Settings
    spec: RailSpec
    cases: int
    seed: int
    batch: int = 2000

    def __post_init__(self) -> None:
        if self.settings.initial_state not in ("rest", "static"):
            raise ValueError(
                f"initial_state = {self.settings.initial_state!r}: a study needs 'rest' or "
                "'static' (linear in the rail)"
            )
        if self.settings.rise != "step":
            raise ValueError(
                f"rise = {self.settings.rise}: a study's random rails have joint steps of their "
                "own, taken as steps (rise = step); the envelope shapes the paper's rail models"
            )
        if not (isinstance(self.cases, int) and self.cases >= 1):
            raise ValueError(f"cases = {self.cases!r}: must be an integer >= 1")
        if not (isinstance(self.batch, int) and self.batch >= 1):
            raise ValueError(f"batch = {self.batch!r}: must be an integer >= 1")
        if not (isinstance(self.seed, int) and self.seed >= 0):
            raise ValueError(f"seed = {self.seed!r}: must be an integer >= 0")

    @property
    def n_batches(self) -> int:
        """Number of batches."""
        return -(-self.cases // self.batch)

    def batch_size(self, b: int) -> int:
        """Cases in batch ``b``."""
        return min(self.batch, self.cases - b * self.batch)

    def joints(self) -> np.ndarray:
        """Joint positions [m] the shoes pass in the record (bottom shoes start at 0)."""
        p = self.params
        dl = self.spec.section or p.delta_l
        off = dl / 2 if self.spec.offset is None else self.spec.offset
        end = p.v0 * self.settings.duration + p.L
        n = int(math.floor((end - off) / dl)) + 1 if end > off else 0
        s = off + dl * np.arange(n)
        return s[(s > 0) & (s < end)]


def _unit_rails(study: Study, joints: np.ndarray) -> list[Rails]:
    """The ``K`` basis rails: for each rail, each joint: unit step, then unit kink."""
    end = study.params.v0 * study.settings.duration + study.params.L + 1.0
    flat = SampledProfile(np.array([0.0, end]), np.zeros(2))
    out = []
    for side in (0, 1):
        for s in joints:
            # unit basis profiles (1 m step, unit slope), scaled by each case's draw
            step = SampledProfile(
                np.array([0.0, s, s, end]), np.array([0.0, 0.0, 1.0, 1.0]), check_range=False
            )
            kink = SampledProfile(
                np.array([0.0, s, end]), np.array([0.0, 0.0, end - s]), check_range=False
            )
            for prof in (step, kink):
                pair = (prof, flat) if side == 0 else (flat, prof)
                out.append(Rails(*pair, "up", 0.0))
    return out


class _BasisInputs(Sequence):
    """The ``K`` basis inputs of a study, each sampled on ``t`` when read (the superposition
    backend reads :data:`sim.engines.batch.CHUNK` at a time: never the ``K`` sampled inputs at
    once); their piecewise-linear rails (a few knots each) are made once."""

    def __init__(self, rails: list, t: np.ndarray) -> None:
        self._rails, self._t = rails, t

    def __len__(self) -> int:
        return len(self._rails)

    def __getitem__(self, i):
        if isinstance(i, slice):
            return [sample_input(u, self._t) for u in self._rails[i]]
        return sample_input(self._rails[i], self._t)


@lru_cache(maxsize=8)
def study_batch(study: Study) -> Batch:
    """The study's basis as a batch of the engine interface (cached per process: each worker
    builds it once): one system, the ``K`` unit rails (:func:`_unit_rails`, sampled when read)
    and their start states.  Each batch of cases is a weighted batch over it
    (:meth:`~sim.engines.request.Batch.weighted`, rows of :func:`random_coefficients`), which
    shares the basis responses it keeps once computed."""
    p, s = study.params, study.settings
    t = time_grid(s.duration, s.fs)
    system = case_system(p, s)
    rails = [survey_inputs(r, p, s.duration, s.fs) for r in _unit_rails(study, study.joints())]
    x0 = np.array([initial_state(system, u, p, "stepped", s) for u in rails])
    return Batch.of(system, _BasisInputs(rails, t), t, x0=x0.reshape(len(rails), -1))


def study_basis(study: Study) -> Basis:
    """The basis responses of a study ``(K, N)``, those the superposition backend keeps with
    :func:`study_batch` (:func:`sim.engines.superposition.basis_responses`).

    The basis inputs are made :data:`sim.engines.batch.CHUNK` at a time (the chunk the engine
    interface's recurrences, :func:`sim.engines.batch.simulate_batch`, work in, so the numbers
    are the same as from one call with all of them): only the ``K x N`` responses are held,
    never the ``K`` sampled inputs.
    """
    return Basis(basis_responses(study_batch(study)))


#: Bytes per sample of the basis build's working set besides the responses: ``CHUNK`` sampled
#: inputs (4 channels x 3 arrays) and the recurrence's stacks of :func:`sim.engines.batch._chunk`
#: (``2 n_in + 4 n_modes + n_modes + 3`` rows per case, ``n_modes <= 6`` visible mode pairs of
#: the model), measured within 20 % (tests/test_budgets.py).
BUILD_BYTES_PER_SAMPLE = CHUNK * (4 * 3 + 2 * 4 + 5 * 6 + 3) * 8
# Most combinations whose responses are held at once: the superposition backend's chunk,
# :func:`sim.engines.superposition.reduce_chunk` (at most ``REDUCE_CHUNK``, fewer for long
# records, so that a chunk holds at most ``REDUCE_BYTES``; imported above for the estimate).


#: Rows of coefficients drawn at a time (:func:`coefficient_chunks`); a multiple of
#: :data:`sim.engines.superposition.REDUCE_CHUNK`, so that a batch's products are the same row
#: blocks as in one piece.
COEFF_CHUNK = 1 << 14
#: Basis responses weighted at a time (the superposition backend's ``linear_map`` rows).
WEIGHT_ROWS = MAP_ROWS


def _psd_case_bytes(study: Study) -> float:
    """Bytes one case's PSD rails need while made and simulated (phases, spectra, inputs)."""
    p, s = study.params, study.settings
    n = int(round(s.duration * s.fs)) + 1
    n_grid = grid_size(p.v0 / s.fs, n, study.spec.psd, reach=p.L)
    # phases (8) + spectrum and its shifted copy (2 x 16) + the irfft's output (8), two rails;
    # four channels of values, the held input (3 arrays) and the response.
    return 2 * n_grid * (8 + 32 + 8) + n * 8 * (4 + 4 * 3 + 2)


def study_memory(study: Study, cases_held: int | None = None) -> dict[str, float]:
    """The memory one process needs for a study, estimated before anything is allocated.

    Parameters
    ----------
    study : Study
    cases_held : int, optional
        Metrics held at once besides one batch's (the summary's: all ``study.cases``).

    Returns
    -------
    dict
        ``basis_size`` (K), ``samples`` (N) and ``bytes``: the basis (``K x N``, twice when
        weighted), its build, one chunk of combined responses, one chunk of coefficients, the
        PSD chunk and the metrics (three copies: values, sort and percentile).
    """
    s = study.settings
    N = int(round(s.duration * s.fs)) + 1
    K = 4 * study.joints().size
    weighted = s.weighting != "none"
    L = _weighting.oversampling(s.fs) if weighted else 0
    need = K * N * 8 * (2 if weighted else 1)
    need += N * max(BUILD_BYTES_PER_SAMPLE, WEIGHT_ROWS * 8 * (1 + 3 * L))
    batch = min(study.batch, study.cases)
    need += min(reduce_chunk(N), batch) * N * 8 * 2
    need += min(COEFF_CHUNK, batch) * K * 8 * 3
    if study.spec.psd is not None:
        need += min(psd_chunk(study), batch) * _psd_case_bytes(study)
    held = batch if cases_held is None else cases_held + batch
    need += 3 * 8 * held
    return {"basis_size": K, "samples": N, "bytes": float(need)}


def check_study(study: Study, processes: int = 1, cases_held: int | None = None) -> dict:
    """Refuse a study whose estimated memory over ``processes`` workers exceeds the budget.

    Each process holds its own basis, so ``processes`` multiplies the estimate
    (:func:`study_memory`); a single process must fit on its own.  Returns the estimate.

    Raises
    ------
    sim.limits.LimitError
        One line naming the estimate, the budget and what to change.
    """
    est = study_memory(study, cases_held)
    psd = ""
    advice = "shorten --duration, lower --fs or use a smaller --batch"
    if study.spec.psd is not None:
        g = psd_grid(study)
        psd = (
            f", PSD rails of {g['grid_points']:.3g} points for the table's longest wavelength "
            f"{g['longest_wavelength_m']:.3g} m"
        )
        advice += ", or start the PSD table at a shorter wavelength"
    what = (
        f"a study of {est['basis_size']} basis responses x {est['samples']:.3g} samples"
        f" (batch {min(study.batch, study.cases)}{psd})"
    )
    limits.check_memory(est["bytes"], what, advice)
    if processes > 1:
        limits.check_memory(
            est["bytes"] * processes, f"{what} in {processes} processes", "use fewer --workers"
        )
    return est


def max_processes(study: Study, wanted: int) -> int:
    """At most ``wanted`` processes, as many as the memory budget holds (at least one)."""
    per = study_memory(study)["bytes"]
    return max(1, min(wanted, int(limits.MEMORY_BUDGET // per)))


def random_coefficients(study: Study, b: int) -> np.ndarray:
    """The rail coefficients of batch ``b``, shape ``(cases in b, K)``, in basis order."""
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(study.seed, spawn_key=(b,))))
    n, nj = study.batch_size(b), study.joints().size
    steps = study.spec.step.draw(rng, (n, 2, nj))
    kinks = study.spec.kink.draw(rng, (n, 2, nj))
    return np.stack((steps, kinks), axis=-1).reshape(n, 4 * nj)


def coefficient_chunks(study: Study, b: int, chunk: int = COEFF_CHUNK):
    """The rows of :func:`random_coefficients` ``(study, b)``, ``chunk`` rows at a time.

    The same numbers: NumPy's generators make their variates one after another, so drawing
    the steps of ``(n, 2, nj)`` in row blocks gives the same values as one draw.  The kinks
    come after all steps in the stream; a second generator of the same seed is moved there by
    drawing (and dropping) the steps block by block, and with a zero kink tolerance the kinks
    are zeros wherever they come from (``uniform(-0, 0)``, ``clip(normal(0, 0))``).  Memory: a
    block of rows, whatever the batch size.
    """

    def rng():
        return np.random.Generator(
            np.random.PCG64(np.random.SeedSequence(study.seed, spawn_key=(b,)))
        )

    n, nj = study.batch_size(b), study.joints().size
    step, kink = study.spec.step, study.spec.kink
    steps_rng, kinks_rng = rng(), None
    if kink.limit > 0:
        kinks_rng = rng()
        for i in range(0, n, chunk):
            step.draw(kinks_rng, (min(chunk, n - i), 2, nj))
    for i in range(0, n, chunk):
        m = min(chunk, n - i)
        steps = step.draw(steps_rng, (m, 2, nj))
        kinks = np.zeros_like(steps) if kinks_rng is None else kink.draw(kinks_rng, (m, 2, nj))
        yield np.stack((steps, kinks), axis=-1).reshape(m, 4 * nj)


#: Most cases whose PSD responses are made together (bounds the phases and inputs held at
#: once; fewer when one case's rails are long, :func:`psd_chunk`).
PSD_CHUNK = 32


def psd_grid(study: Study) -> dict:
    """The size of one case's PSD rails: ``grid_points`` per rail (one period of the random
    rail, at least its longest wavelength: :func:`sim.rails.psd.grid_size`) and
    ``longest_wavelength_m``; ``None`` without a PSD."""
    if study.spec.psd is None:
        return None
    return {
        "grid_points": _psd_setup(study)[2],
        "longest_wavelength_m": 1.0 / float(study.spec.psd.n[0]),
    }


def psd_pilot(study: Study) -> float:
    """Seconds one case's PSD rails take here (made and simulated once, with phases of their
    own: no number of the study changes); the caller extrapolates to the study."""
    import time

    _psd_setup(study)
    rng = np.random.Generator(np.random.PCG64(0))
    phi = phases(rng, (1, 2), _psd_setup(study)[2])
    t0 = time.perf_counter()
    psd_responses(study, phi)
    return time.perf_counter() - t0


def psd_chunk(study: Study) -> int:
    """Cases whose PSD rails are made together: :data:`PSD_CHUNK`, fewer when a quarter of the
    memory budget would not hold them (the phases are the same numbers for any chunk)."""
    per = _psd_case_bytes(study)
    return int(max(1, min(PSD_CHUNK, (limits.MEMORY_BUDGET // 4) // per)))


@lru_cache(maxsize=8)
def _psd_setup(study: Study) -> tuple:
    """Time grid, grid step ``v0 / fs``, period points and system of a study's PSD rails."""
    p, s = study.params, study.settings
    t = time_grid(s.duration, s.fs)
    ds = p.v0 / s.fs
    n_grid = grid_size(ds, t.size, study.spec.psd, reach=p.L)
    system = case_system(p, s)
    return t, ds, n_grid, system, modal_plan(system, 1.0 / s.fs)


def grid_input(values: np.ndarray, h: float) -> SampledInput:
    """:func:`sim.engines.solver.sample_input` of an input whose knots are its samples (no knot
    between samples), made directly: the values, and each segment's slope (the last sample keeps the
    last segment's, as ``sample_input`` does)."""
    slope = np.empty_like(values)
    slope[:, :-1] = np.diff(values, axis=1) / h
    slope[:, -1] = slope[:, -2]
    n_in = values.shape[0]
    none = np.zeros(0)
    return SampledInput(
        values,
        values,
        slope,
        np.zeros(0, dtype=int),
        none,
        none,
        np.zeros((n_in, 0)),
        np.zeros((n_in, 0)),
    )


def psd_responses(study: Study, phi: np.ndarray) -> np.ndarray:
    """The responses ``(cases, N)`` to the PSD rails of phases ``phi`` ``(cases, 2, n/2 + 1)``.

    Channels: the left rail (stream row 0) at the top shoe 1 (``L + v0 t``) and the bottom shoe
    2 (``v0 t``), the right rail at shoes 3 and 4: the travel of :func:`study_basis` (up).
    """
    p, s = study.params, study.settings
    t, ds, _, system, plan = _psd_setup(study)
    values = grid_values(study.spec.psd, phi, ds, t.size, offsets=(p.L, 0.0))
    values = values.reshape(phi.shape[0], 4, t.size)
    inputs, x0 = [], []
    for u4 in values:
        u = PiecewiseLinear(t, u4, u4)
        inputs.append(grid_input(u4, 1.0 / s.fs))
        x0.append(initial_state(system, u, p, "stepped", s))
    return responses(Batch.of(plan, inputs, t, x0=np.array(x0)))


@lru_cache(maxsize=8)
def weighting_map(study: Study) -> Callable[[np.ndarray], np.ndarray] | None:
    """The study's weighting as a linear map of responses (one object a study, so that the
    superposition backend keeps the weighted basis once made), ``None`` for no weighting.

    The weighting (:func:`sim.readings.weighting.apply`: interpolation, a causal filter from rest,
    decimation) is linear and time-invariant on the whole record, so the weighted response of a
    combination ``c @ y`` is ``c @ weighted(y)`` to round-off: one filter run per basis input
    instead of one per case (each row as alone).
    """
    s = study.settings
    if s.weighting == "none":
        return None
    w = {"wd": _weighting.WD}[s.weighting]  # the weightings sim.cases.run.metric applies
    fs = s.fs

    def weighted(y: np.ndarray) -> np.ndarray:
        return _weighting.apply(y, fs, w)

    return weighted


def _reducer(study: Study, weighted: bool = False):
    """The metric of each row of a block of responses; ``weighted``: they are weighted already."""
    s = study.settings
    if weighted:
        s = s.replace(weighting="none")
    if s.metric == "literal" and s.weighting == "none":
        skip = int(round(s.skip * s.fs))
        return lambda y: y[:, skip:].max(axis=1) - y[:, skip:].min(axis=1)
    return lambda y: np.array([metric(r, s) for r in y])


def run_batch(study: Study, b: int) -> np.ndarray:
    """The metric [m/s^2] of every case of batch ``b`` (a pure function of its arguments)."""
    base = study_batch(study)
    out = []
    if study.spec.psd is not None:
        # Phases drawn chunk after chunk are the same numbers as one draw of the whole batch.
        rng = rng_for(study.seed, (b, 1))
        n_grid, reduce, step = _psd_setup(study)[2], _reducer(study), psd_chunk(study)
        for c in coefficient_chunks(study, b):
            for i in range(0, c.shape[0], step):
                cc = c[i : i + step]
                phi = phases(rng, (cc.shape[0], 2), n_grid)
                out.append(reduce(responses(base.weighted(cc)) + psd_responses(study, phi)))
        return np.concatenate(out)
    reduce, weighting = _reducer(study, weighted=True), weighting_map(study)
    for c in coefficient_chunks(study, b):
        out.append(responses(base.weighted(c, linear_map=weighting), reduce))
    return np.concatenate(out)


def task(study: Study, b: int) -> tuple[int, np.ndarray]:
    """``(b, run_batch(study, b))``: the unit of work sent to a process or a Dask worker."""
    return b, run_batch(study, b)


def wilson_interval(k: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion ``k / n`` (95 % for the default ``z``)."""
    if n <= 0:
        return (0.0, 1.0)
    p = k / n
    den = 1 + z * z / n
    center = (p + z * z / (2 * n)) / den
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    # At k = 0 (k = n) the lower (upper) end is 0 (1) exactly: center = half in exact arithmetic.
    lo = 0.0 if k == 0 else max(0.0, center - half)
    hi = 1.0 if k == n else min(1.0, center + half)
    return (lo, hi)


def quantile_interval(x: np.ndarray, q: float, level: float = 0.95) -> tuple[float, float, float]:
    """Empirical ``q``-quantile of ``x`` and its distribution-free confidence interval.

    The quantile is the order statistic ``x_(ceil(q n))``; the interval ``[x_(r), x_(s)]`` has
    ranks from the binomial distribution of the number of samples below the true quantile
    (``r = F^-1((1 - level)/2)``, ``s = F^-1((1 + level)/2) + 1``, clipped to ``[1, n]``).
    """
    from scipy.stats import binom

    xs = np.sort(np.asarray(x, dtype=float))
    n = xs.size
    k = min(max(math.ceil(q * n), 1), n)
    r = int(min(max(binom.ppf((1 - level) / 2, n, q), 1), n))
    s = int(min(max(binom.ppf((1 + level) / 2, n, q) + 1, 1), n))
    return float(xs[k - 1]), float(xs[r - 1]), float(xs[s - 1])


#: Most speeds of one allowable chart (each speed builds its own basis of responses, about
#: 1.5 s for Table 1; an installer's chart has ten or so).
MAX_SPEEDS = 50


def allowable_step(
    params: Parameters,
    settings: Settings,
    speeds: np.ndarray,
    cases: int,
    seed: int,
    risk: float = 0.05,
    distribution: str = "uniform",
    tolerances_mm: np.ndarray | None = None,
    limit: float | None = None,
) -> dict:
    """The largest joint-step tolerance [mm] at each speed for ``P(exceed limit) <= risk``.

    With steps only (no kinks), a rail drawn with tolerance ``T`` is ``T / 1 mm`` times the same
    draw at 1 mm, and the model is linear, so each case's metric is ``T`` times its metric at
    1 mm (the metrics of :data:`sim.cases.settings.METRICS` are positively homogeneous).  One run at
    1 mm per speed therefore gives the whole curve ``P(exceed | T) = P(m_1mm > limit / T)`` and the
    allowable tolerance ``limit / q_(1-risk)(m_1mm)`` with the interval of that quantile
    (:func:`quantile_interval`).  ``limit`` defaults to the GB/T 10058 limit of the settings'
    metric (:func:`limits_for`: 0.15 m/s^2 for the A95, else 0.20 m/s^2).

    Returns
    -------
    dict
        ``speed_m_s``, ``allowable_step_mm``, ``ci95_mm`` ([lo, hi] per speed),
        ``tolerances_mm`` and ``exceed_probability`` (per speed, per tolerance), ``risk``.
    """
    if limit is None:
        (limit,) = limits_for(settings.metric).values()
    if not 0 < risk < 1:
        raise ValueError(f"risk = {risk!r}: must be in (0, 1)")
    tol = np.round(np.arange(0.05, 2.0001, 0.05), 10) if tolerances_mm is None else tolerances_mm
    spec = RailSpec(step=Tolerance(1e-3, distribution), kink=Tolerance(0.0))
    if len(speeds) > MAX_SPEEDS:
        raise limits.LimitError(
            f"--speeds: {len(speeds)} speeds: at most {MAX_SPEEDS} (each builds its own basis)"
        )
    flops = 0.0
    for v in speeds:  # every speed's study fits the budgets, before any work
        est = check_study(
            Study(params.replace(v0=float(v)), settings, spec, cases, seed, batch=cases)
        )
        flops += 2.0 * est["samples"] * est["basis_size"] * cases
    if flops > limits.MAX_FLOPS:
        raise limits.LimitError(
            f"an allowable chart of {len(speeds)} speed(s) x {cases} cases needs about "
            f"{flops:.2g} flops (2 N K a case): at most {limits.MAX_FLOPS:.0e} (fewer --cases "
            "or speeds; elevib study tolerance runs big studies in batches, resumable)"
        )
    allow, ci, curves, passed = [], [], [], []
    for v in speeds:
        # joints the bottom shoes pass in the record (none: the chart shows only the start from
        # rest on the sections already displaced under the shoes, not a speed effect)
        dl, vt = params.delta_l, float(v) * settings.duration
        passed.append(int(math.floor((vt - dl / 2) / dl)) + 1 if vt > dl / 2 else 0)
        study = Study(params.replace(v0=float(v)), settings, spec, cases, seed, batch=cases)
        m1 = run_batch(study, 0)
        q, lo, hi = quantile_interval(m1, 1.0 - risk)
        allow.append(limit / q)
        ci.append([limit / hi, limit / lo])
        curves.append([float(np.mean(m1 * t > limit)) for t in tol])
    return {
        "speed_m_s": np.asarray(speeds, dtype=float),
        "allowable_step_mm": np.array(allow),
        "ci95_mm": ci,
        "ci_method": "order-statistic (binomial) interval of the quantile, 95 %",
        "tolerances_mm": tol,
        "exceed_probability": curves,
        "risk": risk,
        "metric": settings.metric,
        "weighting": settings.weighting,
        "limit_m_s2": limit,
        "cases_per_speed": cases,
        "joints_passed": passed,
        "seed": seed,
        "distribution": distribution,
    }
