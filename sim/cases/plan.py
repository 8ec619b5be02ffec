"""The case planner: many cases -> distinct systems, rails and start states -> engine -> metric
or record.

A study of many cases (a design map, a sweep over a property of the car, the report's readings
of Section 8, the tyre stiffnesses of the contact section, the surveyed rails at many speeds)
names each case by a system and a rail.  :func:`plan_cases` finds the rails that read the same
inputs and the same start (its one dedup: the car as its rails read it, :func:`rail_car`, so
cars that differ in their stiffness or mass share their rails), checks each distinct rail
(model, amplitude and budget) and keeps the cases as indices into the systems and the rails
(:class:`CaseBatch`).  A rail is a rail model and amplitude, a given profile of a model
(:attr:`Rail.profile`: a shape the settings' ``rise`` does not make) or surveyed rails
(:meth:`Rail.surveyed`), on the study's distribution and settings or its own (a record of
another length, another start, lead or period).  The inputs are built by the rail layer
(:func:`sim.cases.run.case_inputs`, :func:`sim.rails.survey.survey_case_inputs`), each distinct
one once, and the start states by :func:`sim.cases.run.initial_state`, once for systems of the
same dynamics.  Then:

* :func:`case_batch_metrics`: the metric of every case, or a ``reduce`` of its record (one value
  or row a case), the rails built a chunk at a time within a memory budget, counted in distinct
  inputs (start states stacked by :func:`sim.cases.run.start_states` where every system meets
  every rail), each group of cases handed to :func:`sim.cases.run.case_metrics` (or with its
  ``reduce``) to the engine interface (:func:`sim.engines.dispatch.responses`), which picks the
  engine;
* :func:`case_batch_responses`: the full record of every case, the cases of one system on one
  grid in one call of the engine interface (a system's full responses: the recurrences).

How :func:`case_batch_metrics` groups the cases into engine calls:

* every system with every rail, rail-major, on at most :data:`CROSS_RAILS` rails (``product``:
  Fig. 14's four rail models against the same cars, a map over two properties of the car on
  one rail): one ``cross`` call for all of them, the start states stacked;
* a rail per case, or nearly (more than a quarter of the cases have rails of their own): one
  call with a system and a rail a case;
* otherwise: one call a rail, against the systems that share it.

Example
-------
>>> from elevib.sim.model.params import load_parameters
>>> from elevib.sim.cases.run import Settings, case_system
>>> p, s = load_parameters(), Settings(duration=2.0)
>>> cars = [case_system(p.replace(k2=k), s) for k in (6e4, 1.5e5)]
>>> rails = [Rail(p, "stepped", 1e-3), Rail(p, "pulsed", 1e-3)]
>>> plan = plan_cases(cars, rails, [0, 1, 0, 1], [0, 0, 1, 1], "unilateral", s)
>>> plan.product
True
>>> m = case_batch_metrics(plan)
>>> from elevib.sim.cases.run import peak_to_peak
>>> bool(abs(m[3] - peak_to_peak(p.replace(k2=1.5e5), "pulsed", settings=s)) <= 1e-9 * m[3])
True
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from elevib.sim.cases.run import (
    case_inputs,
    case_metrics,
    case_rails,
    check_budget,
    check_case,
    initial_state,
    rail_span,
    start_states,
)
from elevib.sim.cases.settings import Settings, samples
from elevib.sim.engines.batch import check_grid
from elevib.sim.engines.block import fill_modal_forms, modal_plans, restrict_plan
from elevib.sim.engines.dispatch import Batch, responses
from elevib.sim.engines.solver import MAX_MODAL_CONDITION, sample_input, time_grid
from elevib.sim.limits import MEMORY_BUDGET, LimitError
from elevib.sim.model.params import Parameters
from elevib.sim.model.system import LinearSystem
from elevib.sim.rails.envelope import ARC_SEGMENTS, STEPPED_MODELS, rail_profile
from elevib.sim.rails.excitation import (
    DEFAULT_PERIODS,
    PeriodicPiecewiseLinear,
    channel_offsets,
    distribution_signs,
    make_profile,
)
from elevib.sim.rails.rail_samples import read_many, sample_rails_many
from elevib.sim.rails.survey import Rails, survey_case_inputs

__all__ = [
    "CROSS_RAILS",
    "CaseBatch",
    "RAIL_BYTES",
    "RAIL_CHUNK",
    "Rail",
    "SURVEY",
    "case_batch_metrics",
    "case_batch_responses",
    "plan_cases",
    "rail_bytes",
    "rail_car",
]

#: Most rails of a ``cross`` call (the paper's four rail models).  A product over more rails (a
#: map over the speed and a property of the car) runs one call a rail: the grouping of the
#: engine's products then stays that of one rail's cases (measured: as one cross call, the
#: 31 x 31 load x velocity map moves by rounding, the tenth digit of three of its margins).
CROSS_RAILS = 4
#: Cases whose rails are built and run together (``together``; their arrays, the live rows of
#: 20001 samples each by default, 15 MB each, stay under the mmap threshold that
#: sim.allocator.tune sets: reused; 48 measured ~8 % faster than 32 on Fig. 13).
RAIL_CHUNK = 48
#: Memory [bytes] the rail inputs of one chunk of cases may hold (a quarter of the budget: the
#: engine's work and the systems need the rest).
RAIL_BYTES = MEMORY_BUDGET // 4


#: The rail model of a :class:`Rail` on surveyed rails (:meth:`Rail.surveyed`).
SURVEY = "survey"


@dataclass(frozen=True)
class Rail:
    """One rail of a study: the car it is read for (its speed and shoe positions), the rail
    model and its amplitude ``H`` [m]; the distribution and the settings are the study's unless
    the rail has its own.

    Attributes
    ----------
    params : Parameters
    excitation : str
        A rail model of Eqs. (5)-(8), or :data:`SURVEY` (``survey`` holds the rails).
    amplitude : float
        ``H`` [m] (not read for surveyed rails).
    distribution : str, optional
        This rail's left/right distribution; ``None``: the study's (:func:`plan_cases`).
    settings : Settings, optional
        This rail's record and start (its ``duration``, ``fs``, ``initial_state``, ``lead``,
        ``period``, ``rise``: a study of records of several lengths, starts or rail periods);
        ``None``: the study's.  The output height, the metric, the weighting and ``skip`` are
        the systems' and the study's, never the rail's.
    survey : Rails, optional
        Surveyed rails (:mod:`sim.rails.survey`): the inputs of
        :func:`sim.rails.survey.survey_case_inputs`.
    profile : PeriodicPiecewiseLinear, optional
        The profile the roller meets, given: a shape that neither the rail models nor the
        settings' ``rise`` make (a straight ramp over each step,
        :func:`sim.rails.envelope.finite_rise` with ``length``), made from the model
        ``excitation`` at ``amplitude`` and of its spatial period (checked); the rails are
        :func:`sim.rails.excitation.rail_inputs` of it, as :func:`sim.cases.run.case_rails`
        makes them of an envelope (the settings' ``rise`` is not applied to it).  ``None``:
        the model as the settings make it.
    """

    params: Parameters
    excitation: str
    amplitude: float
    distribution: str | None = None
    settings: Settings | None = None
    survey: Rails | None = None
    profile: PeriodicPiecewiseLinear | None = None

    @classmethod
    def surveyed(cls, params: Parameters, rails: Rails, settings: Settings | None = None) -> Rail:
        """The car ``params`` on the surveyed ``rails`` (``settings``: as :class:`Rail`)."""
        return cls(params, SURVEY, 0.0, None, settings, rails)


@dataclass(frozen=True, eq=False)
class CaseBatch:
    """Cases as indices into distinct systems and distinct rails (:func:`plan_cases`).

    Attributes
    ----------
    systems : list of LinearSystem
    rails : list of Rail
    sys_of, rail_of : ndarray of int, shape (n_cases,)
        The system and the rail of each case.
    distribution : str
    settings : Settings
    product : bool
        The cases are every system with every rail, rail-major (case ``k * n_systems + j`` is
        system ``j`` on rail ``k``), on at most :data:`CROSS_RAILS` rails: one ``cross`` call.
    together : bool
        A rail a case, all of one rail model and amplitude: their inputs are built together
        (:func:`sim.rails.rail_samples.sample_rails_many`, see :func:`plan_cases`).
    input_of, start_of : ndarray of int, shape (n_rails,)
        The planner's one dedup: rails whose inputs are the same numbers (the same car, rail,
        distribution, record and rail choices) share ``input_of``, built once; rails that also
        start alike share ``start_of``, and a system's start state on them is computed once.
    """

    systems: list
    rails: list
    sys_of: np.ndarray
    rail_of: np.ndarray
    distribution: str | None
    settings: Settings | None
    product: bool
    together: bool = False
    input_of: np.ndarray | None = None
    start_of: np.ndarray | None = None

    @property
    def n_cases(self) -> int:
        """Number of cases."""
        return int(self.sys_of.size)

    def rail_settings(self, k: int) -> Settings:
        """The settings rail ``k`` is built and started with (its own, else the study's)."""
        return self.rails[k].settings or self.settings

    def rail_distribution(self, k: int) -> str:
        """The distribution of rail ``k`` (its own, else the study's)."""
        return self.rails[k].distribution or self.distribution


def plan_cases(
    systems: Sequence[LinearSystem],
    rails: Sequence[Rail],
    sys_of: Sequence[int],
    rail_of: Sequence[int],
    distribution: str | None = None,
    settings: Settings | None = None,
    together: bool = False,
) -> CaseBatch:
    """The cases ``(systems[sys_of[c]], rails[rail_of[c]])``, checked and planned.

    ``distribution`` and ``settings`` are the study's: a rail without its own takes them (see
    :class:`Rail`).  ``rails`` may repeat a rail (a rail a case): rails whose inputs are the
    same numbers are found here, once (``input_of``, ``start_of`` of :class:`CaseBatch`), and
    built once.  Each distinct rail's model, distribution and amplitude are checked
    (:func:`sim.cases.run.check_case`) and its record against the budgets
    (:func:`sim.cases.run.check_budget`), before anything is built; surveyed rails are checked
    where they are read (:func:`sim.rails.survey.survey_case_inputs`).  ``together``: when
    every case has a rail of its own, all of one rail model and amplitude (a sweep over the
    speed or the shoe spacing), build those rails together, a chunk of :data:`RAIL_CHUNK` cases
    a call: one vectorised call of :func:`sim.rails.rail_samples.sample_rails_many` for a
    piecewise-linear rail from a ``"rest"`` or ``"static"`` start (the numbers of
    :func:`sim.cases.run.case_inputs` to rounding; only the rows of the sides that move, against
    the systems' plans restricted to them), else :func:`~sim.cases.run.case_inputs` rail by
    rail.
    """
    sys_of = np.asarray(sys_of, dtype=np.int64)
    rail_of = np.asarray(rail_of, dtype=np.int64)
    if sys_of.shape != rail_of.shape or sys_of.ndim != 1:
        raise ValueError(
            f"sys_of and rail_of: one index a case each, got shapes {sys_of.shape}, {rail_of.shape}"
        )
    n_s, n_r = len(systems), len(rails)
    for name, idx, n in (("sys_of", sys_of, n_s), ("rail_of", rail_of, n_r)):
        if idx.size and not (0 <= idx.min() and idx.max() < n):
            raise ValueError(f"{name}: indices in [0, {n - 1}], got {idx.min()} .. {idx.max()}")
    for r in rails:
        no_dist = r.survey is None and (r.distribution or distribution) is None
        if no_dist or (r.settings or settings) is None:
            raise ValueError(
                "plan_cases: a rail without its own distribution and settings needs the study's"
            )
    for r in rails:
        if r.survey is None:
            check_case(r.excitation, r.distribution or distribution, r.amplitude)
            if r.profile is not None:
                _check_profile(r, r.settings or settings)
    input_of, start_of = _dedup(rails, distribution, settings)
    for k in np.unique(input_of, return_index=True)[1]:
        r = rails[k]
        if r.survey is None:
            check_budget(r.params, r.excitation, _budget_settings(r, r.settings or settings))
    together = bool(
        together
        and n_r == sys_of.size
        and np.array_equal(rail_of, np.arange(n_r))
        and len({(r.excitation, r.amplitude, r.params.delta_l) for r in rails}) == 1
        and all(r.distribution is r.settings is r.survey is r.profile is None for r in rails)
    )
    product = bool(
        not together
        and 1 <= n_r <= CROSS_RAILS
        and sys_of.size == n_s * n_r
        and np.array_equal(sys_of, np.tile(np.arange(n_s), n_r))
        and np.array_equal(rail_of, np.repeat(np.arange(n_r), n_s))
    )
    return CaseBatch(
        list(systems),
        list(rails),
        sys_of,
        rail_of,
        distribution,
        settings,
        product,
        together,
        input_of,
        start_of,
    )


def _key(x) -> object:
    """``x`` as a key: itself where it hashes, else its identity (an array-holding survey)."""
    try:
        hash(x)
    except TypeError:
        return ("id", id(x))
    return x


def rail_car(params: Parameters, excitation: str, settings: Settings) -> tuple:
    """The car as its rails read it: the numbers of ``params`` that
    :func:`sim.cases.run.case_rails` (and the periodic start's period,
    :func:`sim.cases.run.temporal_period`) read for a rail model, ``(v0, delta_l, l1, l2,
    r0)``, ``r0`` only where the settings shape a step by the roller's envelope (``rise``).

    Cars that differ elsewhere (stiffness, damping, masses, the output height) have the same
    rails: the planner builds them once (``tests/test_readings_plan.py`` checks that no other
    field of :class:`~elevib.sim.model.params.Parameters` moves a rail's numbers)."""
    shaped = settings.rise != "step" and excitation in STEPPED_MODELS
    return (params.v0, params.delta_l, params.l1, params.l2, params.r0 if shaped else None)


def _dedup(rails, distribution, settings) -> tuple[np.ndarray, np.ndarray]:
    """The planner's one dedup of rails: ``(input_of, start_of)``, a number for each rail's
    inputs and for its inputs and start, the first rail of each numbering it.

    Two rails have the same inputs when they agree on everything
    :func:`sim.cases.run.case_rails` reads: the car as its rails read it (:func:`rail_car`;
    the whole car for surveyed rails), the rail (model and amplitude, the given profile, or
    the survey), the distribution, the record (``duration``, ``fs``), ``lead``, ``period``,
    ``rise`` and the time the rails must cover (longer for a periodic start: one whole
    period); the same start as well when they agree on ``initial_state``."""
    inputs: dict[tuple, int] = {}
    starts: dict[tuple, int] = {}
    input_of, start_of = [], []
    for r in rails:
        s = r.settings or settings
        t_input = s.duration if r.survey is not None else rail_span(r.params, r.excitation, s)
        key = (
            _key(r.params) if r.survey is not None else rail_car(r.params, r.excitation, s),
            _key(r.profile),
            r.excitation,
            r.amplitude if r.survey is None else None,
            r.distribution or distribution,
            None if r.survey is None else id(r.survey),
            s.duration,
            s.fs,
            s.lead,
            s.period,
            s.rise,
            t_input,
        )
        input_of.append(inputs.setdefault(key, len(inputs)))
        start_of.append(starts.setdefault((key, s.initial_state), len(starts)))
    return np.array(input_of, dtype=np.int64), np.array(start_of, dtype=np.int64)


def _profile_inputs(r: Rail, distribution: str, s: Settings) -> tuple:
    """``(PiecewiseLinear, SampledInput)`` of a rail of a given profile (:attr:`Rail.profile`),
    as :func:`sim.cases.run.case_rails` makes the rails of an envelope: over the record, or one
    whole period for a periodic start."""
    u = case_rails(r.params, r.excitation, distribution, None, s, profile=r.profile)
    return u, sample_input(u, time_grid(s.duration, s.fs))


def _check_profile(r: Rail, s: Settings) -> None:
    """Refuse a given profile that is not the periodic shape of its rail model's period (the
    periodic start and the budget read the model's period)."""
    model = make_profile(r.excitation, 1.0, r.params.delta_l, s.period)
    if not isinstance(model, PeriodicPiecewiseLinear) or not isinstance(
        r.profile, PeriodicPiecewiseLinear
    ):
        raise ValueError(
            f"Rail.profile: a PeriodicPiecewiseLinear shape of a piecewise-linear rail model "
            f"(stepped, pulsed, triangular), got {type(r.profile).__name__} for {r.excitation}"
        )
    lam = s.period or DEFAULT_PERIODS[r.excitation] * r.params.delta_l
    period = r.profile.period
    if not (isinstance(period, float | int) and abs(period - lam) <= 1e-12 * lam):
        raise ValueError(
            f"Rail.profile: a periodic profile of the {r.excitation} rail's period {lam:g} m "
            f"(settings.period or its default), got period {period!r}"
        )
    most = len(model.phases) * (ARC_SEGMENTS + 1 if r.excitation in STEPPED_MODELS else 1)
    if len(r.profile.phases) > most:
        raise ValueError(
            f"Rail.profile: at most {most} knots a period (the {r.excitation} model's, each "
            f"jump an envelope of {ARC_SEGMENTS} pieces), got {len(r.profile.phases)}"
        )


def _budget_settings(r: Rail, s: Settings) -> Settings:
    """The settings a rail's budget is estimated with: a given profile counts as many knots as
    the envelope's (:func:`_check_profile` refuses one with more)."""
    return s if r.profile is None else s.replace(rise="envelope")


class _Inputs:
    """The built inputs and start states of a plan's rails, each distinct one built once
    (``plan.input_of``, ``plan.start_of``) and kept until :meth:`drop`."""

    def __init__(self, plan: CaseBatch) -> None:
        self.plan = plan
        self.built: dict[int, tuple] = {}
        self.starts: dict[tuple[int, int], np.ndarray] = {}
        self.dynamics: dict[int, int] = {}  # system -> number of its (A, B)
        self.seen: dict[bytes, int] = {}

    def get(self, k: int) -> tuple:
        """``(PiecewiseLinear, SampledInput)`` of rail ``k``."""
        i = int(self.plan.input_of[k])
        if i not in self.built:
            r, s = self.plan.rails[k], self.plan.rail_settings(k)
            if r.survey is not None:
                self.built[i] = survey_case_inputs(r.survey, r.params, s)
            elif r.profile is not None:
                self.built[i] = _profile_inputs(r, self.plan.rail_distribution(k), s)
            else:
                d = self.plan.rail_distribution(k)
                self.built[i] = case_inputs(r.params, r.excitation, d, r.amplitude, s)
        return self.built[i]

    def _dynamics(self, j: int) -> int:
        """A number for system ``j``'s ``A`` and ``B``, bit for bit: the start state reads no
        more of a system (systems that differ only in their output, another height, share it)."""
        if j not in self.dynamics:
            sy = self.plan.systems[j]
            key = np.ascontiguousarray(sy.A).tobytes() + np.ascontiguousarray(sy.B).tobytes()
            self.dynamics[j] = self.seen.setdefault(key, len(self.seen))
        return self.dynamics[j]

    def start(self, j: int, k: int) -> np.ndarray:
        """The start state of system ``j`` on rail ``k`` (:func:`sim.cases.run.initial_state`
        with the rail's settings), computed once for every system of the same dynamics."""
        key = (self._dynamics(j), int(self.plan.start_of[k]))
        if key not in self.starts:
            r, s = self.plan.rails[k], self.plan.rail_settings(k)
            u = self.get(k)[0]
            self.starts[key] = initial_state(self.plan.systems[j], u, r.params, r.excitation, s)
        return self.starts[key]

    def drop(self) -> None:
        """Forget what was built (the next rails of a chunked study)."""
        self.built.clear()
        self.starts.clear()


def rail_bytes(sampled) -> int:
    """Bytes of one rail's inputs as a study holds them: the arrays among its attributes (a
    :class:`~elevib.sim.engines.solver.SampledInput`), shared arrays counted once."""
    import dataclasses

    if dataclasses.is_dataclass(sampled):
        values = [getattr(sampled, f.name) for f in dataclasses.fields(sampled)]
    else:
        values = list(getattr(sampled, "__dict__", {}).values())
    arrays = {id(v): v for v in values if isinstance(v, np.ndarray)}
    return max(1, sum(a.nbytes for a in arrays.values()))


def case_batch_metrics(plan: CaseBatch, budget: int = RAIL_BYTES, reduce=None) -> np.ndarray:
    """The metric (``plan.settings``) of every case of ``plan``, in case order, or ``reduce``'s.

    The rails' inputs are built a chunk at a time, as many distinct ones (``plan.input_of``) as
    ``budget`` bytes hold (measured on the first rail), and dropped after their cases are
    computed.  The rails are the study's record and start (no :attr:`Rail.settings` of their
    own: see :func:`case_batch_responses`).  ``reduce``: instead of the study's metric, a
    function of a chunk of records ``(b, N)`` giving one value or one row a case (the engine
    interface's ``reduce``, :func:`sim.engines.dispatch.responses`); the result is then
    ``(n_cases, ...)`` of its rows.
    """
    s = plan.settings
    if s is None or any(r.settings not in (None, s) for r in plan.rails):
        raise ValueError(
            "case_batch_metrics: every rail on the study's settings (rails with settings of "
            "their own: case_batch_responses)"
        )
    t = time_grid(s.duration, s.fs)
    if plan.n_cases == 0:
        return np.full(plan.n_cases, np.nan)

    def metrics(systems, sampled, x0, cross=False):
        if reduce is None:
            return case_metrics(systems, sampled, t, x0, s, cross=cross)
        return responses(Batch.of(systems, sampled, t, x0=x0, cross=cross), reduce=reduce)

    if plan.together:
        return _together_metrics(plan, t, metrics)

    inputs = _Inputs(plan)
    if plan.product:
        built = [inputs.get(k) for k in range(len(plan.rails))]
        x0: list = []
        for k, (u, _) in enumerate(built):
            if s.initial_state == "periodic":
                x0 += [inputs.start(j, k) for j in range(len(plan.systems))]
            else:  # initial_state's start_state, all the systems stacked
                x0 += list(start_states(plan.systems, np.asarray(u.right)[:, 0], s))
        sampled = [b[1] for b in built]
        return np.asarray(metrics(plan.systems, sampled, np.array(x0), cross=True))
    groups: dict[int, list[int]] = {}
    for c, k in enumerate(plan.rail_of.tolist()):
        groups.setdefault(k, []).append(c)
    keys = list(groups)
    step = max(1, int(budget // rail_bytes(inputs.get(keys[0])[1])))
    inputs.drop()  # the rail that sized the chunks is built again in its chunk (as before)
    per_case = len(groups) > 1 and len(groups) * 4 > plan.n_cases
    parts: list[tuple[list[int], np.ndarray]] = []
    for chunk in _chunks(keys, plan.input_of, step):
        if per_case:  # rails of (nearly) every case differ: one call, a system and a rail a case
            calls = [[(c, k) for k in chunk for c in groups[k]]]
        else:  # one call a rail, against the systems that share it
            calls = [[(c, k) for c in groups[k]] for k in chunk]
        for call in calls:
            systems = [plan.systems[plan.sys_of[c]] for c, _ in call]
            x0 = np.array([inputs.start(int(plan.sys_of[c]), k) for c, k in call])
            if per_case:
                sampled = [inputs.get(k)[1] for _, k in call]
            else:
                sampled = inputs.get(call[0][1])[1]
            parts.append(([c for c, _ in call], np.asarray(metrics(systems, sampled, x0))))
        inputs.drop()
    first = parts[0][1]
    out = np.full((plan.n_cases, *first.shape[1:]), np.nan, dtype=first.dtype)
    for cases, values in parts:
        out[cases] = values
    return out


def _chunks(keys: list[int], input_of: np.ndarray, step: int) -> list[list[int]]:
    """``keys`` (rails, in order) cut into runs that hold at most ``step`` distinct inputs
    (``input_of``): what a chunk holds is its distinct inputs, each built once."""
    out: list[list[int]] = []
    held: set[int] = set()
    for k in keys:
        i = int(input_of[k])
        if out and (i in held or len(held) < step):
            out[-1].append(k)
        else:
            out.append([k])
            held = set()
        held.add(i)
    return out


def case_batch_responses(plan: CaseBatch, output: str = "a_h") -> list[np.ndarray]:
    """The full response (``output``) of every case of ``plan``, in case order: one record a
    case, on the grid of its rail's settings.

    The cases of one system on one grid are one call of the engine interface
    (:func:`sim.engines.dispatch.responses`: a system's full responses, the solver's
    recurrences vectorised over its cases), in the order of the cases; each distinct input and
    start state is built once (:class:`CaseBatch`'s ``input_of``, ``start_of``).  The records
    and inputs are estimated against :data:`~elevib.sim.limits.MEMORY_BUDGET` before the
    engine runs.  Raises ``ValueError`` when a response is not finite.

    Examples
    --------
    >>> from elevib.sim.model.params import load_parameters
    >>> from elevib.sim.cases.run import Settings, case_system, response
    >>> p, s = load_parameters(), Settings(duration=2.0)
    >>> cars = [case_system(p, s), case_system(p, s.replace(height=-p.l2))]
    >>> rails = [Rail(p, "stepped", 1e-3), Rail(p, "stepped", 1e-3, settings=s.replace(
    ...     initial_state="static"))]
    >>> plan = plan_cases(cars, rails, [0, 1], [0, 1], "unilateral", s)
    >>> y = case_batch_responses(plan)
    >>> ref = response(p, settings=s.replace(height=-p.l2, initial_state="static")).y[0]
    >>> bool(abs(y[1] - ref).max() <= 1e-12 * abs(ref).max()), int(plan.input_of.max())
    (True, 0)
    """
    grids: dict[tuple, list[int]] = {}  # (system, duration, fs) -> its cases, in order
    for c, (j, k) in enumerate(zip(plan.sys_of.tolist(), plan.rail_of.tolist(), strict=True)):
        s = plan.rail_settings(k)
        grids.setdefault((j, s.duration, s.fs), []).append(c)
    out: list = [None] * plan.n_cases
    if not grids:
        return out
    inputs = _Inputs(plan)
    records = sum(len(cs) * samples(d, fs) for (_, d, fs), cs in grids.items()) * 8
    held = rail_bytes(inputs.get(int(plan.rail_of[0]))[1]) * (int(plan.input_of.max()) + 1)
    if records + held > MEMORY_BUDGET:
        raise LimitError(
            f"{plan.n_cases} full responses: about {(records + held) / 2**20:.0f} MiB of records "
            f"and rails, over the budget of {MEMORY_BUDGET / 2**20:.0f} MiB (fewer cases or a "
            "shorter record)"
        )
    for (j, duration, fs), cases in grids.items():
        ks = plan.rail_of[cases].tolist()
        batch = Batch.of(
            plan.systems[j],
            [inputs.get(k)[1] for k in ks],
            time_grid(duration, fs),
            x0=np.array([inputs.start(j, k) for k in ks]),
            output=output,
        )
        y = responses(batch)
        if not np.all(np.isfinite(y)):
            raise ValueError(
                "the response is not finite: the parameters make the model numerically "
                "singular (check the ratios of the masses, stiffnesses and damping)"
            )
        for c, row in zip(cases, y, strict=True):
            out[c] = row
    return out


def _together_metrics(plan: CaseBatch, t: np.ndarray, metrics) -> np.ndarray:
    """:func:`case_batch_metrics` of a ``together`` plan (see :func:`plan_cases`): the cases in
    chunks of :data:`RAIL_CHUNK`, in order, each chunk's by ``metrics(systems, inputs, x0)``;
    one system shared by every case is given to the engine as one (its plan made once)."""
    s = plan.settings
    shared = plan.systems[0] if len(plan.systems) == 1 else None
    systems = [plan.systems[j] for j in plan.sys_of]
    live = _live_plans(shared or systems, plan.distribution, t)
    out = []
    for i in range(0, plan.n_cases, RAIL_CHUNK):
        rails, sys_part = plan.rails[i : i + RAIL_CHUNK], systems[i : i + RAIL_CHUNK]
        inputs, x0, restricted = _rail_inputs(
            rails, sys_part, plan.distribution, s, live is not None
        )
        if not restricted:
            engine_part = shared or sys_part
        else:
            engine_part = live[0] if shared else live[i : i + RAIL_CHUNK]
        out.append(np.asarray(metrics(engine_part, inputs, x0)))
    return np.concatenate(out)


def _live_plans(systems, distribution: str, t: np.ndarray):
    """The block engine's plans of ``systems`` (one or a list) for the channels of non-zero
    sign only (:func:`sim.engines.block.restrict_plan`), or None when every channel is live or a
    system is nearly defective (the engine runs those case by case: it takes the systems)."""
    live = np.flatnonzero(distribution_signs(distribution) != 0.0)
    many = systems if isinstance(systems, list) else [systems]
    if live.size == 4 or any(
        not s_.modal.condition <= MAX_MODAL_CONDITION for s_ in fill_modal_forms(many)
    ):
        return None
    h = check_grid(t)  # the step the engine checks the plans against
    made = {}
    for s_, p in zip(many, modal_plans(many, h), strict=True):
        if id(s_) not in made:
            made[id(s_)] = restrict_plan(p, live)
    return [made[id(s_)] for s_ in many]


def _rail_inputs(rails, systems, distribution, settings, live_only=False):
    """The sampled rails and start states of cases whose rails differ (speed, spacing): one
    vectorised :func:`sample_rails_many` call for a piecewise-linear rail from a ``"rest"`` or
    ``"static"`` start (with ``live_only`` the rows of non-zero sign only), else
    :func:`case_inputs` rail by rail.  Returns the inputs, the start states and whether the
    inputs hold the live rows only."""
    ex, amplitude = rails[0].excitation, rails[0].amplitude
    ps = [r.params for r in rails]
    prof = rail_profile(ex, amplitude, ps[0], settings.period, settings.rise)
    if getattr(prof, "smooth", False) or settings.initial_state == "periodic":
        pairs = [case_inputs(p, ex, distribution, amplitude, settings) for p in ps]
        x0 = [
            initial_state(s_, u, p, ex, settings)
            for (u, _), p, s_ in zip(pairs, ps, systems, strict=True)
        ]
        return [s_ for _, s_ in pairs], np.array(x0), False
    inputs = sample_rails_many(
        prof,
        np.array([channel_offsets(p, settings.lead) for p in ps]),
        np.array([p.v0 for p in ps]),
        distribution_signs(distribution),
        settings.duration,
        time_grid(settings.duration, settings.fs),
        live_only=live_only,
    )
    rows = np.flatnonzero(distribution_signs(distribution) != 0.0) if live_only else slice(None)
    u0 = np.zeros((len(inputs), 4))
    u0[:, rows] = read_many(inputs, np.arange(inputs[0].shape[0]), [[0]] * len(inputs)).T
    return inputs, start_states(list(systems), u0, settings), live_only
