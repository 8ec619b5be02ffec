"""What an engine is asked for: a :class:`Batch` of cases of the linear model.

A batch names the cases only (systems, sampled inputs, time grid, start states, output) and how
they pair; which engine computes them is :func:`sim.engines.dispatch.responses`'s choice, and
every backend (:mod:`~elevib.sim.engines.exact`, :mod:`~elevib.sim.engines.recurrence`,
:mod:`~elevib.sim.engines.responses`) takes the same batch.  It lives apart from the dispatcher
and the backends so that each of them, and the case planner of :mod:`sim.cases`, imports it
without a cycle.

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
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from elevib.sim.engines.batch import ModalPlan, check_grid
from elevib.sim.engines.solver import RECURRENCES, SampledInput
from elevib.sim.model.system import LinearSystem

__all__ = ["Batch", "empty", "finish"]


@dataclass(frozen=True, eq=False)
class Batch:
    """Cases of the linear model, each a system, an input resolved on ``t`` and a start state.

    Attributes
    ----------
    systems : tuple of LinearSystem or ModalPlan
        One (shared by every case) or one a case; with ``cross``, the systems every input meets.
    inputs : tuple of SampledInput
        One (shared) or one a case; with ``cross``, the inputs every system meets.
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
    """

    systems: tuple
    inputs: tuple
    t: np.ndarray
    x0: np.ndarray | None = None
    output: str = "a_h"
    cross: bool = False
    extremes: int | None = None
    method: str = "lfilter"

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
    ) -> Batch:
        """A checked batch: one object or a sequence for ``systems`` and ``inputs``.

        Raises ``ValueError`` naming the argument when the counts, the grid, ``x0``'s shape,
        ``extremes`` or ``method`` are out of range.
        """
        one_s = isinstance(systems, LinearSystem | ModalPlan)
        one_u = isinstance(inputs, SampledInput)
        sys_t = (systems,) if one_s else tuple(systems)
        if not one_u and not isinstance(inputs, Sequence):
            raise ValueError(
                f"inputs: a SampledInput or a sequence of them (sample_input), got "
                f"{type(inputs).__name__}"
            )
        u_t = (inputs,) if one_u else tuple(inputs)
        t = np.asarray(t, dtype=float)
        check_grid(t)
        if cross and (one_s or one_u):
            raise ValueError("cross: give a sequence of systems and a sequence of inputs")
        if not cross and len(sys_t) > 1 and len(u_t) > 1 and len(sys_t) != len(u_t):
            raise ValueError(f"{len(sys_t)} systems but {len(u_t)} inputs")
        if method not in RECURRENCES:
            raise ValueError(f"method = {method!r}: must be one of {', '.join(RECURRENCES)}")
        batch = cls(sys_t, u_t, t, None, output, bool(cross), extremes, method)
        if extremes is not None and not 0 <= extremes < t.size:
            raise ValueError(f"extremes = {extremes}: must be in [0, {t.size - 1}]")
        if x0 is not None:
            x0 = np.asarray(x0, dtype=float)
            n = batch.n_states
            if x0.shape != (batch.n_cases, n):
                raise ValueError(f"x0 must have shape ({batch.n_cases}, {n}), got {x0.shape}")
            object.__setattr__(batch, "x0", x0)
        return batch

    @property
    def n_systems(self) -> int:
        """Number of systems given."""
        return len(self.systems)

    @property
    def n_inputs(self) -> int:
        """Number of inputs given."""
        return len(self.inputs)

    @property
    def n_cases(self) -> int:
        """Number of cases ``B``."""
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
        """``(system, input, x0 or None)`` of case ``i``."""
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


def finish(y: np.ndarray, batch: Batch, reduce) -> np.ndarray:
    """What a backend returns for the responses ``y`` (b, N) of some of ``batch``'s cases: their
    max and min over ``batch.extremes ..`` (b, 2), ``reduce(y)``, or ``y`` itself."""
    if batch.extremes is not None:
        a = y[:, batch.extremes :]
        return np.stack((a.max(axis=1), a.min(axis=1)), axis=1)
    return y if reduce is None else np.asarray(reduce(y))


def empty(batch: Batch, reduce) -> np.ndarray:
    """A backend's result for a batch of no cases."""
    if batch.extremes is not None:
        return np.zeros((0, 2))
    return np.zeros((0, batch.t.size)) if reduce is None else np.zeros(0)
