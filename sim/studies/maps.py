"""Design maps: the cabin's metric over two parameters at once, on the block engine.

A map varies two of the sweep variables (:data:`sim.studies.sweep.VARIABLES`) or the shoe damping
``c2`` on a grid, the rest of the case fixed, and computes the metric of every grid point with
:func:`sim.cases.run.case_metrics` on the block engine (points that share a rail input are run
together against their systems; the literal metric from its extremes, no records made).
What it says is read by the rules of :mod:`sim.studies.curves`, extended to two dimensions:

- the *region under the limit*: the grid points whose metric is at most the GB/T 10058 limit;
- *optima* (:func:`optima_2d`): grid points that are lower (or higher) than their up to eight
  neighbours, and the global one.  An optimum is flagged **knife-edge** when every neighbour
  within one grid step is worse by more than :data:`sim.studies.curves.NOISE` of the map's range
  (the 1-D ``single_sample`` rule of :func:`sim.studies.curves.optimum`): it rests on one grid
  point, and a slightly different build would miss it.  ``at_edge`` says it lies on the border of
  the grid (the true optimum may lie outside).

Example
-------
>>> import numpy as np
>>> z = np.array([[3.0, 3.0, 3.0], [3.0, 0.0, 3.0], [3.0, 3.0, 3.0]])
>>> o = optima_2d([1.0, 2.0, 3.0], [1.0, 2.0, 3.0], z)["best"]
>>> (o["x"], o["y"], o["knife_edge"], o["at_edge"])
(2.0, 2.0, True, False)
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from elevib.sim.cases.plan import RAIL_BYTES, Rail, case_batch_metrics, plan_cases
from elevib.sim.cases.run import (
    ResolutionWarning,
    Settings,
    case_system,
    check_case,
    resolution_check,
)
from elevib.sim.model import kernels as _kernels
from elevib.sim.model.params import Parameters
from elevib.sim.model.system import LinearSystem
from elevib.sim.readings.metrics import LIMIT
from elevib.sim.studies.curves import NOISE
from elevib.sim.studies.sweep import VARIABLES, Variable, apply_variable

#: What a map can vary: the sweep variables and the shoe damping.
MAP_VARIABLES: dict[str, Variable] = {
    **VARIABLES,
    "c2": Variable("c2", "N*s/m", 1.0, "guide-shoe damping c2", quantity="damping"),
}

#: Default range ``(from, to)`` of each variable in its unit: the report's sweeps (Figs. 10-14),
#: the velocity from 1 m/s (so that Table 1's 2.5 m/s lies inside) and, for c2, a quarter to four
#: times Table 1's 1000 N*s/m.
DEFAULT_RANGES: dict[str, tuple[float, float]] = {
    "amplitude": (1.0, 3.5),
    "velocity": (1.0, 5.0),
    "load": (0.0, 2000.0),
    "spacing": (3.2, 5.0),
    "k2": (60.0, 150.0),
    "c2": (250.0, 4000.0),
}
#: Default grid points along each axis.
DEFAULT_POINTS = 31
#: At most this many grid points in one map.
MAX_POINTS = 250_000

#: Memory [bytes] the rail inputs of one chunk of a map may hold (a quarter of the budget:
#: the engine's work and the systems need the rest; :data:`sim.cases.plan.RAIL_BYTES`).
MAP_RAIL_BYTES = RAIL_BYTES


#: Variables that change the rail inputs (the others change only the system).
_INPUT_VARIABLES = ("velocity", "spacing", "amplitude")
#: The kernel arguments (:data:`sim.model.kernels.PARAMETER_NAMES` positions) each variable changes.
_KERNEL_FIELDS: dict[str, tuple[int, ...]] = {
    name: tuple(_kernels.PARAMETER_NAMES.index(f) for f in fields)
    for name, fields in {
        "amplitude": (),
        "velocity": (),
        "load": ("m0",),
        "spacing": ("l1", "l2"),
        "k2": ("k2",),
        "c2": ("c2",),
    }.items()
}
#: The Parameters fields each variable changes.
_FIELDS = {"velocity": ("v0",), "spacing": ("l1", "l2"), "amplitude": ()}


def _combine(q: Parameters, other: Parameters, variable: str) -> Parameters:
    """``q`` with the fields that ``variable`` changed in ``other``."""
    fields = _FIELDS[variable]
    return q.replace(**{f: getattr(other, f) for f in fields}) if fields else q


def set_variable(params: Parameters, variable: str, value_si: float) -> Parameters:
    """``params`` with a map variable set (SI); the amplitude is not a parameter: unchanged."""
    if variable == "c2":
        return params.replace(c2=value_si)
    if variable == "amplitude":
        return params
    return apply_variable(params, variable, value_si)


def value_of(params: Parameters, variable: str, amplitude: float) -> float:
    """The value of ``variable`` in ``params`` (in the variable's unit): where the car is."""
    v = {
        "amplitude": amplitude,
        "velocity": params.v0,
        "load": params.load,
        "spacing": params.L,
        "k2": params.k2,
        "c2": params.c2,
    }[variable]
    return v / MAP_VARIABLES[variable].scale


@dataclass(frozen=True)
class DesignMap:
    """A computed map.

    Attributes
    ----------
    x, y : str
        Variable names of the axes.
    xs, ys : ndarray
        Grid values in the variables' units.
    z : ndarray, shape (len(ys), len(xs))
        The metric [m/s^2] at each grid point (row = y, column = x).
    """

    x: str
    y: str
    xs: np.ndarray
    ys: np.ndarray
    z: np.ndarray


def _check(variable: str, values: np.ndarray) -> None:
    if variable not in MAP_VARIABLES:
        raise ValueError(f"map variable {variable!r}: must be one of {', '.join(MAP_VARIABLES)}")
    from elevib.sim.limits import RANGES

    var = MAP_VARIABLES[variable]
    if values.ndim != 1 or values.size < 2:
        raise ValueError(f"map {variable}: need at least 2 grid values")
    for v in (values.min(), values.max()):
        if not np.isfinite(v):
            raise ValueError(f"map {variable} value {v!r}: must be finite")
        RANGES[var.quantity].check(float(v), f"map {variable}", var.scale, var.unit)


def _grid_systems(keys: np.ndarray, height: float, floor: bool) -> list:
    """The systems of the distinct kernel arguments ``keys``, their output at ``height``, or
    with ``floor`` each at its own floor ``-l2`` (the systems of one ``l2`` together)."""
    if not floor:
        return LinearSystem.many_from_kernel_args(keys, height)
    l2 = keys[:, _kernels.PARAMETER_NAMES.index("l2")]
    systems: list = [None] * len(keys)
    for v in np.unique(l2):
        idx = np.flatnonzero(l2 == v)
        for i, sy in zip(idx, LinearSystem.many_from_kernel_args(keys[idx], -v), strict=True):
            systems[i] = sy
    return systems


def _grid_args(base: np.ndarray, x: str, px: list, y: str, py: list) -> np.ndarray:
    """The kernel arguments of every grid point ``(len(py), len(px), n)``: each point combines
    those of its row (``y``) and its column (``x``), which change disjoint fields."""
    ax = np.array([q.kernel_args() for q in px])
    ay = np.array([q.kernel_args() for q in py])
    args = np.broadcast_to(base, (len(py), len(px), base.size)).copy()
    for var, vals, where in ((x, ax, (None, slice(None))), (y, ay, (slice(None), None))):
        for k in _KERNEL_FIELDS[var]:
            args[..., k] = vals[:, k][where]
    return args


def _warn_resolution(systems, fs: float) -> None:
    """Each distinct resolution warning of the grid's systems once."""
    seen: set[str] = set()
    for sys_ in systems:
        for msg in resolution_check(sys_, fs):
            if msg not in seen:
                seen.add(msg)
                warnings.warn(msg, ResolutionWarning, stacklevel=3)


def design_map(
    x: str,
    xs,
    y: str,
    ys,
    excitation: str = "stepped",
    distribution: str = "unilateral",
    amplitude: float = 1e-3,
    params: Parameters | None = None,
    settings: Settings | None = None,
    floor: bool = False,
) -> DesignMap:
    """The metric over the grid ``xs`` x ``ys`` of two variables (values in their units).

    Parameters
    ----------
    x, y : str
        Two different names of :data:`MAP_VARIABLES`.
    xs, ys : array_like
        Grid values (the paper's units: mm, m/s, kg, m, N/mm, N*s/m).
    excitation, distribution, amplitude :
        The rail of every point (amplitude in m, unless it is one of the axes).
    params : Parameters, optional
        The car (default Table 1).
    settings : Settings, optional
        Record and metric choices.
    floor : bool
        Read every point at its own floor, ``h = -l2`` of that point (``settings.height`` is
        then not used): a map over the shoe spacing moves the bottom shoes, and with them the
        floor point.
    """
    from elevib.sim.engines.block import fill_modal_forms

    xs = np.asarray(xs, dtype=float)
    ys = np.asarray(ys, dtype=float)
    if x == y:
        raise ValueError(f"map: the two variables must differ (both {x!r})")
    _check(x, xs)
    _check(y, ys)
    if xs.size * ys.size > MAX_POINTS:
        raise ValueError(f"map: {xs.size * ys.size} grid points: at most {MAX_POINTS}")
    if params is None:
        from elevib.sim.model.params import load_parameters

        params = load_parameters()
    settings = settings or Settings()
    check_case(excitation, distribution, amplitude)
    sx, sy = MAP_VARIABLES[x].scale, MAP_VARIABLES[y].scale
    # Each axis value is validated once, as a Parameters; the two variables change disjoint
    # fields (and Parameters' cross-field checks involve one variable's fields only), so a grid
    # point combines the kernel arguments of its row and its column.
    px = [set_variable(params, x, v * sx) for v in xs]
    py = [set_variable(params, y, v * sy) for v in ys]
    base = np.array(params.kernel_args())
    args = _grid_args(base, x, px, y, py)
    if not floor:
        for q in (px[0], px[-1], py[0], py[-1]):
            case_system(q, settings)  # the output height must lie between the shoes: checked
    keys, inverse = np.unique(args.reshape(-1, base.size), axis=0, return_inverse=True)
    systems = _grid_systems(keys, settings.height, floor)
    inverse = inverse.reshape(ys.size, xs.size)
    # Rails: one per distinct (velocity, spacing, amplitude) of the grid, numbered in the order
    # the grid meets them; each is checked against the budgets by plan_cases, and its inputs
    # are built chunk by chunk by case_batch_metrics, so a map holds at most MAP_RAIL_BYTES of
    # them, whatever its size.
    moves = set(_INPUT_VARIABLES) & {x, y}
    rail_index: dict[tuple, int] = {}
    rails: list[Rail] = []
    rail_of, sys_of = [], []
    for i in range(ys.size):
        for j in range(xs.size):
            q = py[i] if y in moves else params
            if x in moves:
                q = px[j] if q is params else _combine(q, px[j], x)
            h = amplitude
            if "amplitude" in (x, y):
                h = (xs[j] * sx) if x == "amplitude" else (ys[i] * sy)
            u_key = (q.v0, q.l1, q.l2, h)
            if u_key not in rail_index:
                rail_index[u_key] = len(rails)
                rails.append(Rail(q, excitation, h))
            rail_of.append(rail_index[u_key])
            sys_of.append(int(inverse[i, j]))
    plan = plan_cases(systems, rails, sys_of, rail_of, distribution, settings)
    fill_modal_forms(systems)  # every eigen-decomposition in one stacked call
    _warn_resolution(systems, settings.fs)
    z = case_batch_metrics(plan, MAP_RAIL_BYTES).reshape(ys.size, xs.size)
    return DesignMap(x, y, xs, ys, z)


def optima_2d(xs, ys, z, kind: str = "min", noise: float = NOISE) -> dict:
    """Local and global optima of a map and whether each can be trusted.

    Parameters
    ----------
    xs, ys : array_like
        Grid values of the columns and rows of ``z``.
    z : array_like, shape (len(ys), len(xs))
        The map.
    kind : {"min", "max"}
        Best is the lowest (``"min"``, a ride metric) or the highest value.
    noise : float
        The noise floor as a fraction of the map's range ``max(z) - min(z)``.

    Returns
    -------
    dict
        ``best``: the global optimum; ``local``: every grid point at least as good as all its
        neighbours and strictly better than one (plateaus of equal values are not optima);
        ``noise_floor``: the absolute band.  Each optimum has ``x``, ``y``, ``value``,
        ``at_edge``, ``knife_edge`` (every neighbour within one grid step is worse by more than
        the band) and ``margin`` (the smallest amount by which a neighbour is worse, in units of
        the band).
    """
    if kind not in ("min", "max"):
        raise ValueError(f"kind = {kind!r}: must be 'min' or 'max'")
    xs = np.asarray(xs, dtype=float)
    ys = np.asarray(ys, dtype=float)
    z = np.asarray(z, dtype=float)
    if z.shape != (ys.size, xs.size):
        raise ValueError(f"z has shape {z.shape}; expected ({ys.size}, {xs.size})")
    good = -z if kind == "max" else z  # lower is better from here on
    band = noise * float(np.nanmax(z) - np.nanmin(z))
    pad = np.pad(good, 1, constant_values=np.inf)
    ny, nx = z.shape
    shifts = [(di, dj) for di in (-1, 0, 1) for dj in (-1, 0, 1) if (di, dj) != (0, 0)]
    neigh = np.stack([pad[1 + di : 1 + di + ny, 1 + dj : 1 + dj + nx] for di, dj in shifts])
    nearest = np.min(neigh, axis=0)  # best neighbour (inf: none)

    def describe(i: int, j: int) -> dict:
        worse_by = float(nearest[i, j] - good[i, j])
        return {
            "x": float(xs[j]),
            "y": float(ys[i]),
            "value": float(z[i, j]),
            "at_edge": i in (0, ny - 1) or j in (0, nx - 1),
            "knife_edge": bool(band > 0 and worse_by > band),
            "margin": worse_by / band if band > 0 else 0.0,
        }

    real = np.isfinite(neigh)  # the padding is no neighbour (nor is a missing value)
    is_local = (good <= nearest) & np.any(real & (neigh > good[None]), axis=0)
    local = [describe(int(i), int(j)) for i, j in zip(*np.nonzero(is_local), strict=True)]
    bi, bj = np.unravel_index(int(np.nanargmin(good)), good.shape)
    return {"best": describe(int(bi), int(bj)), "local": local, "noise_floor": band}


def summarize(m: DesignMap, limit: float = LIMIT) -> dict:
    """What a map says: the region under ``limit``, its optima (both kinds), its range."""
    under = m.z <= limit
    return {
        "limit_m_s2": limit,
        "under_limit_fraction": float(np.mean(under)),
        "under_limit_points": int(np.count_nonzero(under)),
        "points": int(m.z.size),
        "min_m_s2": float(np.min(m.z)),
        "max_m_s2": float(np.max(m.z)),
        "minimum": optima_2d(m.xs, m.ys, m.z, "min"),
        "maximum": optima_2d(m.xs, m.ys, m.z, "max"),
    }


__all__ = [
    "DEFAULT_POINTS",
    "DEFAULT_RANGES",
    "MAP_VARIABLES",
    "DesignMap",
    "design_map",
    "optima_2d",
    "set_variable",
    "summarize",
    "value_of",
]
