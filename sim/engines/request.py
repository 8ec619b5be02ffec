"""What an engine is asked for: a :class:`Batch` of cases of the linear model.

A batch names the cases only (systems, sampled inputs, time grid, start states, output) and how
they pair; which engine computes them is :func:`sim.engines.dispatch.responses`'s choice, and
every backend (:mod:`~elevib.sim.engines.exact`, :mod:`~elevib.sim.engines.recurrence`,
:mod:`~elevib.sim.engines.responses`, :mod:`~elevib.sim.engines.superposition`) takes the same
batch.  It lives apart from the dispatcher and the backends so that each of them, and the case
planner of :mod:`sim.cases`, imports it without a cycle.

A *weighted* batch (``weights``, shape ``(B, K)``) describes ``B`` cases of one system whose
inputs are linear combinations of its ``K`` inputs, the basis: case ``i`` has the input
``sum_k weights[i, k] inputs[k]`` and the start state ``weights[i] @ x0`` (``x0``: the basis
inputs' start states, ``(K, n_states)``).  The superposition backend combines the ``K`` basis
responses (exact for the linear model: its response is linear in the input and the start
state together); the others form each case's input (:func:`combine`, :meth:`Batch.case`).
:meth:`Batch.weighted` makes another weighted batch over the same basis, which keeps its basis
responses once computed (``kept``).  ``linear_map`` (optional) is a linear, time-invariant map
of responses, row by row (a frequency weighting), applied before ``reduce`` or ``extremes``: the
superposition backend applies it to the basis responses, the others to the cases'.

Example
-------
>>> from elevib.sim.model.params import load_parameters
>>> from elevib.sim.cases.run import Settings, case_inputs, case_system
>>> from elevib.sim.engines.solver import time_grid
>>> p, s = load_parameters(), Settings(duration=2.0)
>>> _, u = case_inputs(p, "stepped", "unilateral", 1e-3, s)
>>> cars = [case_system(p, s), case_system(p.replace(k2=1.2e5), s)]
>>> b = Batch.of(cars, [u], time_grid(2.0, 1000.0), cross=True)
>>> (b.n_cases, b.n_systems, b.n_inputs)
(2, 2, 1)
>>> w = Batch.of(cars[0], [u, u.scaled(-1.0)], time_grid(2.0, 1000.0), weights=[[1, 0], [2, 3]])
>>> (w.n_cases, w.n_basis), float(w.case(1)[1].plus[0, -1] / u.plus[0, -1])
((2, 2), -1.0)
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from elevib.sim.engines.batch import ModalPlan, check_grid
from elevib.sim.engines.solver import RECURRENCES, SampledInput
from elevib.sim.model.system import LinearSystem

__all__ = ["Batch", "by_chunks", "combine", "empty", "finish"]


@dataclass(frozen=True, eq=False)
class Batch:
    """Cases of the linear model, each a system, an input resolved on ``t`` and a start state.

    Attributes
    ----------
    systems : tuple of LinearSystem or ModalPlan
        One (shared by every case) or one a case; with ``cross``, the systems every input meets.
    inputs : tuple of SampledInput
        One (shared) or one a case; with ``cross``, the inputs every system meets; with
        ``weights``, the basis.  A sequence that makes its items when read (neither a list nor
        a tuple) is kept as given: the superposition backend reads a chunk at a time.
    t : ndarray, shape (N,)
        Uniform sample times.
    x0 : ndarray, shape (n_cases, n_states), optional
        Start states (zero by default), in case order.
    output : str
        The one output computed.
    cross : bool
        Every system with every input: case ``k * n_systems + j`` is system ``j`` with input
        ``k`` (input-major).
    extremes : int, optional
        Ask for each case's max and min over samples ``extremes .. N - 1`` only, ``(B, 2)``.
    method : {"lfilter", "lapack"}
        The algorithm of the modal recurrences inside the engines that run them
        (:data:`sim.engines.solver.RECURRENCES`); the block engine has none.
    weights : ndarray, shape (n_cases, K), optional
        A weighted batch (the module doc): one system, ``inputs`` the ``K`` basis inputs,
        ``x0`` their start states ``(K, n_states)``, case ``i`` the combination ``weights[i]``.
    linear_map : callable, optional
        A linear, time-invariant map of responses ``(b, N) -> (b, N)``, each row on its own,
        applied to the responses before ``reduce`` or ``extremes`` (the module doc).
    kept : dict
        What a backend keeps for the next batch over the same basis (:meth:`weighted` shares
        it): the superposition backend's basis responses.  Not part of the cases.
    """

    systems: tuple
    inputs: tuple
    t: np.ndarray
    x0: np.ndarray | None = None
    output: str = "a_h"
    cross: bool = False
    extremes: int | None = None
    method: str = "lfilter"
    weights: np.ndarray | None = None
    linear_map: Callable[[np.ndarray], np.ndarray] | None = None
    kept: dict = field(default_factory=dict, repr=False)

    @classmethod
    def of(
        cls,
        systems: LinearSystem | ModalPlan | Sequence[LinearSystem | ModalPlan],
        inputs: SampledInput | Sequence[SampledInput],
        t: np.ndarray,
        x0: np.ndarray | None = None,
        output: str = "a_h",
        cross: bool = False,
        extremes: int | None = None,
        method: str = "lfilter",
        weights: np.ndarray | None = None,
        linear_map: Callable[[np.ndarray], np.ndarray] | None = None,
    ) -> Batch:
        """A checked batch: one object or a sequence for ``systems`` and ``inputs``.

        With ``weights`` ``(B, K)``: one system, the ``K`` basis inputs, ``x0`` ``(K,
        n_states)`` (their start states; zero by default), no ``cross``.

        Raises ``ValueError`` naming the argument when the counts, the grid, ``x0``'s shape,
        ``extremes``, ``method`` or ``weights`` are out of range.
        """
        one_s = isinstance(systems, LinearSystem | ModalPlan)
        one_u = isinstance(inputs, SampledInput)
        sys_t = (systems,) if one_s else tuple(systems)
        if not one_u and not isinstance(inputs, Sequence):
            raise ValueError(
                f"inputs: a SampledInput or a sequence of them (sample_input), got "
                f"{type(inputs).__name__}"
            )
        # A sequence that makes its items when read (not a list or tuple) is kept as given.
        u_t = (inputs,) if one_u else inputs if _lazy(inputs) else tuple(inputs)
        t = np.asarray(t, dtype=float)
        check_grid(t)
        if cross and (one_s or one_u):
            raise ValueError("cross: give a sequence of systems and a sequence of inputs")
        if not cross and len(sys_t) > 1 and len(u_t) > 1 and len(sys_t) != len(u_t):
            raise ValueError(f"{len(sys_t)} systems but {len(u_t)} inputs")
        if method not in RECURRENCES:
            raise ValueError(f"method = {method!r}: must be one of {', '.join(RECURRENCES)}")
        if weights is not None:
            weights = _checked_weights(weights, sys_t, u_t, cross)
        if linear_map is not None and not callable(linear_map):
            raise ValueError(f"linear_map: a callable, got {type(linear_map).__name__}")
        batch = cls(sys_t, u_t, t, None, output, bool(cross), extremes, method, weights, linear_map)
        if extremes is not None and not 0 <= extremes < t.size:
            raise ValueError(f"extremes = {extremes}: must be in [0, {t.size - 1}]")
        if x0 is not None:
            x0 = np.asarray(x0, dtype=float)
            n = batch.n_states
            rows, what = (len(u_t), "K") if weights is not None else (batch.n_cases, "")
            if x0.shape != (rows, n):
                of = f" (the {rows} basis inputs' start states)" if what else ""
                raise ValueError(f"x0 must have shape ({rows}, {n}){of}, got {x0.shape}")
            object.__setattr__(batch, "x0", x0)
        return batch

    def weighted(
        self,
        weights: np.ndarray,
        extremes: int | None = None,
        linear_map: Callable[[np.ndarray], np.ndarray] | None = None,
    ) -> Batch:
        """The weighted batch ``weights`` ``(B, K)`` over this batch's inputs (and start states)
        as the basis, checked as :meth:`of`; it shares :attr:`kept` with this batch, so the
        basis responses are computed once for all the batches made so (``linear_map``: the
        basis responses mapped once a map)."""
        if self.cross:
            raise ValueError("weights: not with cross (the basis is one system's inputs)")
        if self.weights is None and self.x0 is not None and self.x0.shape[0] != self.n_inputs:
            raise ValueError("weights: this batch's start states are not one an input")
        w = _checked_weights(weights, self.systems, self.inputs, False)
        if extremes is not None and not 0 <= extremes < self.t.size:
            raise ValueError(f"extremes = {extremes}: must be in [0, {self.t.size - 1}]")
        if linear_map is not None and not callable(linear_map):
            raise ValueError(f"linear_map: a callable, got {type(linear_map).__name__}")
        return replace(self, weights=w, extremes=extremes, linear_map=linear_map, kept=self.kept)

    @property
    def n_systems(self) -> int:
        """Number of systems given."""
        return len(self.systems)

    @property
    def n_inputs(self) -> int:
        """Number of inputs given."""
        return len(self.inputs)

    @property
    def n_basis(self) -> int:
        """Number of basis inputs ``K`` of a weighted batch (0 without weights)."""
        return 0 if self.weights is None else self.weights.shape[1]

    @property
    def n_cases(self) -> int:
        """Number of cases ``B``."""
        if self.weights is not None:
            return self.weights.shape[0]
        if self.cross:
            return self.n_systems * self.n_inputs
        if self.n_systems == 0 or self.n_inputs == 0:
            return 0
        return max(self.n_systems, self.n_inputs)

    @property
    def n_states(self) -> int:
        """States of the systems (12 for the paper's model)."""
        s = self.systems[0]
        return (s.system if isinstance(s, ModalPlan) else s).n_states

    @property
    def n_distinct_systems(self) -> int:
        """Number of distinct system objects (by identity)."""
        return len({id(s) for s in self.systems})

    def case(self, i: int) -> tuple:
        """``(system, input, x0 or None)`` of case ``i`` (of a weighted batch: its input and
        start state formed, :func:`combine`)."""
        if self.weights is not None:
            w = self.weights[i]
            x0 = None if self.x0 is None else w @ self.x0
            return self.systems[0], combine(self.inputs, w, self.t), x0
        if self.cross:
            k, j = divmod(i, self.n_systems)
        else:
            j = 0 if self.n_systems == 1 else i
            k = 0 if self.n_inputs == 1 else i
        return self.systems[j], self.inputs[k], None if self.x0 is None else self.x0[i]

    def cases(self) -> Iterator[tuple]:
        """:meth:`case` of every case, in order."""
        return (self.case(i) for i in range(self.n_cases))

    def pairs(self) -> tuple[list, list]:
        """The batch spelled out: one system and one input a case (lists of ``n_cases``)."""
        got = [self.case(i)[:2] for i in range(self.n_cases)]
        return [s for s, _ in got], [u for _, u in got]

    def explicit(self, start: int, stop: int) -> Batch:
        """Cases ``start .. stop - 1`` of a weighted batch as a batch without weights: each
        case's input and start state formed (:meth:`case`); ``linear_map`` and ``extremes``
        kept.  The other backends run a weighted batch so, a chunk of cases at a time."""
        got = [self.case(i) for i in range(start, stop)]
        x0 = None if self.x0 is None else np.array([c[2] for c in got])
        return replace(
            self,
            inputs=tuple(c[1] for c in got),
            x0=x0,
            weights=None,
            kept={},
        )


def _lazy(inputs) -> bool:
    """Whether ``inputs`` is a sequence that makes its items when read (kept as given)."""
    return isinstance(inputs, Sequence) and not isinstance(inputs, list | tuple)


def _checked_weights(weights, systems: tuple, inputs: tuple, cross: bool) -> np.ndarray:
    """``weights`` as a float array ``(B, K)``, ``K`` the number of inputs, finite; one system,
    no ``cross`` (else ``ValueError``, naming what is wrong)."""
    w = np.asarray(weights, dtype=float)
    if cross:
        raise ValueError("weights: not with cross (the basis is one system's inputs)")
    if len(systems) != 1:
        raise ValueError(f"weights: one system (the basis is its responses), got {len(systems)}")
    if w.ndim != 2 or w.shape[1] != len(inputs) or len(inputs) == 0:
        raise ValueError(
            f"weights must have shape (cases, {len(inputs)}) (one column a basis input), "
            f"got {w.shape}"
        )
    if not np.all(np.isfinite(w)):
        raise ValueError("weights must be finite")
    return w


def combine(inputs: Sequence[SampledInput], w: np.ndarray, t: np.ndarray) -> SampledInput:
    """The input ``sum_k w[k] inputs[k]`` resolved on ``t``, formed explicitly.

    The sample arrays are the same combination; an interval that some input cuts by knots
    strictly inside it gets the common refinement of every input's sub-intervals there (an
    input with none there: the interval itself), each input's values at the new ends read off
    its own segment (linear between its knots), then combined.  Inputs of zero weight are left
    out.  What the builders knew of live channels and jumps is not kept (``None``).
    """
    w = np.asarray(w, dtype=float)
    used = [k for k in range(len(inputs)) if w[k] != 0.0]
    first = inputs[0]
    if not used:
        z = np.zeros_like(first.plus)
        return SampledInput(z, z.copy(), z.copy(), *_no_subs(first.plus.shape[0]))
    us = [inputs[k] for k in used]
    ws = w[used]

    def total(name: str) -> np.ndarray:
        out = ws[0] * getattr(us[0], name)
        for c, u in zip(ws[1:], us[1:], strict=True):
            out = out + c * getattr(u, name)
        return out

    plus, minus, slope = total("plus"), total("minus"), total("slope")
    ks = np.unique(np.concatenate([u.sub_k for u in us]))
    n_in = plus.shape[0]
    if ks.size == 0:
        return SampledInput(plus, minus, slope, *_no_subs(n_in))
    sub_k, sub_a, sub_b, starts, ends = [], [], [], [], []
    for k in ks:
        segs = []  # each input's own segments on interval k: (a, b, start, end)
        for u in us:
            m = np.flatnonzero(u.sub_k == k)
            if m.size:
                segs.append((u.sub_a[m], u.sub_b[m], u.sub_start[:, m], u.sub_end[:, m]))
            else:
                one = (t[k : k + 1], t[k + 1 : k + 2])  # the interval itself, linear
                segs.append((*one, u.plus[:, k : k + 1], u.minus[:, k + 1 : k + 2]))
        cuts = np.unique(np.concatenate([np.r_[s[0], s[1]] for s in segs]))
        a, b = cuts[:-1], cuts[1:]
        va = np.zeros((n_in, a.size))
        vb = np.zeros((n_in, a.size))
        for c, (sa, sb, s0, s1) in zip(ws, segs, strict=True):
            j = np.clip(np.searchsorted(sa, a, side="right") - 1, 0, sa.size - 1)
            span = sb[j] - sa[j]
            ta, tb = (a - sa[j]) / span, (b - sa[j]) / span
            va += c * (s0[:, j] * (1.0 - ta) + s1[:, j] * ta)
            vb += c * (s0[:, j] * (1.0 - tb) + s1[:, j] * tb)
        sub_k.append(np.full(a.size, k))
        sub_a.append(a)
        sub_b.append(b)
        starts.append(va)
        ends.append(vb)
    return SampledInput(
        plus,
        minus,
        slope,
        np.concatenate(sub_k).astype(np.int64),
        np.concatenate(sub_a),
        np.concatenate(sub_b),
        np.concatenate(starts, axis=1),
        np.concatenate(ends, axis=1),
    )


def _no_subs(n_in: int) -> tuple:
    """The sub-interval arrays of an input with no knot between samples."""
    none = np.zeros(0)
    return np.zeros(0, dtype=np.int64), none, none, np.zeros((n_in, 0)), np.zeros((n_in, 0))


def finish(y: np.ndarray, batch: Batch, reduce, mapped: bool = False) -> np.ndarray:
    """What a backend returns for the responses ``y`` (b, N) of some of ``batch``'s cases: their
    max and min over ``batch.extremes ..`` (b, 2), ``reduce(y)``, or ``y`` itself, each after
    ``batch.linear_map`` (unless ``mapped``: ``y`` is mapped already)."""
    if batch.linear_map is not None and not mapped:
        y = np.asarray(batch.linear_map(y))
    if batch.extremes is not None:
        a = y[:, batch.extremes :]
        return np.stack((a.max(axis=1), a.min(axis=1)), axis=1)
    return y if reduce is None else np.asarray(reduce(y))


def by_chunks(batch: Batch, run: Callable, reduce, chunk: int) -> np.ndarray:
    """``run`` (a backend's) of a weighted batch, ``chunk`` cases at a time, each formed
    (:meth:`Batch.explicit`); results in case order."""
    out = [
        run(batch.explicit(i, min(i + chunk, batch.n_cases)), reduce)
        for i in range(0, batch.n_cases, chunk)
    ]
    return np.concatenate(out, axis=0) if out else empty(batch, reduce)


def empty(batch: Batch, reduce) -> np.ndarray:
    """A backend's result for a batch of no cases."""
    if batch.extremes is not None:
        return np.zeros((0, 2))
    return np.zeros((0, batch.t.size)) if reduce is None else np.zeros(0)
