"""The figures' style, colours and deterministic writers, shared by every ``figures_*`` module.

:data:`STYLE` (matplotlib's bundled DejaVu Sans, text as paths in SVG, fixed SVG hash salt), fixed
size and dpi, and no creator, date or software metadata: the same data give the same bytes
(:func:`figure_bytes`, :func:`write_figure`, atomic).  A new figure module imports what it needs
from here (never from :mod:`elevib.reports.figures`, which imports the figure modules).
"""

from __future__ import annotations

import functools
import io
import re
from collections.abc import Callable
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from elevib.reports.io import write_bytes

# From the modules that define them, not sim.run (importing it imports SciPy, ~0.2 s).
from elevib.sim.excitation import EXCITATIONS
from elevib.sim.metrics import LIMIT

matplotlib.use("Agg")

#: Style of every figure (applied with :func:`matplotlib.rc_context` while drawing and saving).
STYLE: dict[str, Any] = {
    "font.family": "sans-serif",
    "font.sans-serif": ["DejaVu Sans"],  # ships with matplotlib (mpl-data/fonts/ttf)
    "mathtext.fontset": "dejavusans",
    "font.size": 9.5,
    "axes.titlesize": 10,
    "axes.labelsize": 10,
    "xtick.labelsize": 9,
    "ytick.labelsize": 9,
    "legend.fontsize": 9,
    "legend.framealpha": 0.92,
    "axes.grid": True,
    "grid.alpha": 0.35,
    "grid.linewidth": 0.6,
    "lines.linewidth": 1.5,
    "axes.axisbelow": True,
    "figure.dpi": 150,
    "savefig.dpi": 150,
    "svg.fonttype": "path",
    "svg.hashsalt": "elevib",
    "path.simplify": True,
}
DPI = 150
#: Default size of a single-panel figure [in].
SIZE = (6.5, 4.0)
#: One colour per rail model, used in every figure (Okabe-Ito palette, colour-blind safe).
MODEL_COLORS: dict[str, str] = {
    "sinusoidal": "#0072B2",
    "triangular": "#E69F00",
    "stepped": "#D55E00",
    "pulsed": "#009E73",
}
#: One colour per left/right distribution of Eqs. (17)-(19).
DISTRIBUTION_COLORS: dict[str, str] = {
    "parallel": "#CC79A7",
    "symmetrical": "#000000",
    "unilateral": "#56B4E9",
}
LIMIT_LABEL = f"GB/T 10058 limit {LIMIT:.2f} m/s²"
LIMIT_STYLE: dict[str, Any] = {"color": "0.15", "ls": (0, (6, 3)), "lw": 1.2, "zorder": 1.5}
PP_LABEL = "max. peak-to-peak acceleration [m/s²]"
#: Bins of the min/max envelope drawn for a long time series (two points per bin).
ENVELOPE_BINS = 1500
_DOCTYPE = re.compile(rb"<!DOCTYPE[^>]*>\s*")
SVG_METADATA = {"Date": None, "Creator": None, "Format": None, "Type": None}
PNG_METADATA = {"Software": None}
#: zlib level 3, not Pillow's 6: the report's PNGs take 30 % less time to encode (0.29 s
#: instead of 0.42 s for all of them) and 3.7 % more space (1.78 MB instead of 1.72 MB).
PNG_OPTIONS = {"compress_level": 3}

#: rc under which ``set_layout_engine(None)`` means no engine at all (not the rc's default).
_NO_LAYOUT = {"figure.autolayout": False, "figure.constrained_layout.use": False}

#: Space above the largest value of a curve, as a fraction of it.
HEADROOM = 1.08


def _styled(func: Callable[[Path], Figure]) -> Callable[[Path], Figure]:
    """Run a ``plot_*`` function inside :data:`STYLE` and freeze its layout
    (:func:`_freeze_layout`)."""

    @functools.wraps(func)
    def wrapper(data_dir: Path) -> Figure:
        with matplotlib.rc_context(STYLE):
            return _freeze_layout(func(Path(data_dir)))

    return wrapper


def _freeze_layout(fig: Figure, passes: int | None = None) -> Figure:
    """Run the constrained layout a fixed number of times, then switch the layout engine off.

    Constrained layout starts from the current positions, so its result depends on how often
    the figure was drawn before (a figure with secondary axes moves by points between the first
    and the second draw).  Freezing it once, right after building, makes every later save
    (PNG or SVG, first or tenth) use the same positions: the bytes depend on the data only.

    ``passes`` defaults to two for a figure with a labelled secondary axis (Figs. 11-13: the
    label is placed from the parent's position before the pass, so the second pass moves Fig.
    11 by 7 px) and one otherwise (a second pass moves nothing by more than 0.06 px there, the
    FRF's unlabelled notch ticks included; a pass costs 25-150 ms).  Each pass runs the layout
    engine alone (what ``fig.draw_without_rendering()`` runs before drawing every artist with
    a null renderer).  A figure without a layout engine has nothing to freeze.
    """
    engine = fig.get_layout_engine()
    if engine is None:
        return fig
    if passes is None:
        labelled = (c.get_xlabel() or c.get_ylabel() for ax in fig.axes for c in ax.child_axes)
        passes = 2 if any(labelled) else 1
    for _ in range(passes):
        engine.execute(fig)
    # None, not "none": "none" leaves a placeholder engine, and savefig draws the whole figure
    # once more (all of it but the pixels) before every save whenever a figure has an engine.
    with matplotlib.rc_context(_NO_LAYOUT):
        fig.set_layout_engine(None)
    return fig


def _figure(size: tuple[float, float] = SIZE) -> Figure:
    """A new figure with constrained layout (not registered with pyplot), on an Agg canvas.

    With its own Agg canvas the figure keeps one renderer (a bare :class:`Figure` makes a new
    one for every layout pass and every save), and with it matplotlib's cache of text extents:
    the layout and the PNG measure each text once.
    """
    fig = Figure(figsize=size, dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _limit_line(ax) -> None:
    ax.axhline(LIMIT, label=LIMIT_LABEL, **LIMIT_STYLE)


def _linear_map(x: np.ndarray, y: np.ndarray) -> tuple[Callable, Callable]:
    """Forward and inverse functions of the straight line through the points ``(x, y)``.

    Used for secondary axes (velocity -> frequency, load -> m0, spacing -> phase); raises if the
    data are not on a line.
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    a, b = np.polyfit(x, y, 1)
    if not np.allclose(a * x + b, y, rtol=1e-6, atol=1e-9 * np.max(np.abs(y))):
        raise ValueError("secondary axis: the two quantities are not linearly related")
    return (lambda v: a * np.asarray(v) + b), (lambda w: (np.asarray(w) - b) / a)


def envelope(
    t: np.ndarray, y: np.ndarray, bins: int = ENVELOPE_BINS
) -> tuple[np.ndarray, np.ndarray]:
    """Min/max envelope of a long series: per bin, the samples holding its minimum and maximum.

    Every local extreme that is a bin's extreme is kept exactly, so the global peaks (and the
    max - min of any window of whole bins) are those of the full series; the drawn line is the
    same at screen resolution.  Series shorter than ``2 * bins`` are returned as they are.

    Parameters
    ----------
    t, y : numpy.ndarray
        Times and values, same length.
    bins : int
        Number of bins.

    Returns
    -------
    t, y : numpy.ndarray
        The kept samples, in time order (first and last sample always kept).
    """
    t, y = np.asarray(t), np.asarray(y)
    n = y.size
    if n <= 2 * bins:
        return t, y
    k = int(np.ceil(n / bins))
    m = n // k
    blocks = y[: m * k].reshape(m, k)
    start = np.arange(m) * k
    keep = [
        np.array([0, n - 1]),
        start + np.argmin(blocks, axis=1),
        start + np.argmax(blocks, axis=1),
    ]
    if m * k < n:
        rest = y[m * k :]
        keep.append(m * k + np.array([np.argmin(rest), np.argmax(rest)]))
    idx = np.unique(np.concatenate(keep))
    return t[idx], y[idx]


def _models(pp: dict) -> list[str]:
    """Rail models present in ``pp``, in the paper's order."""
    return [ex for ex in EXCITATIONS if ex in pp]


def _note(ax, text: str, loc: str = "lower right", **kw) -> None:
    """A small boxed note inside the axes."""
    pos = {
        "lower right": (0.98, 0.03, "right", "bottom"),
        "upper left": (0.02, 0.97, "left", "top"),
        "upper right": (0.98, 0.97, "right", "top"),
        "lower left": (0.02, 0.03, "left", "bottom"),
    }[loc]
    x, y, ha, va = pos
    ax.text(
        x,
        y,
        text,
        transform=ax.transAxes,
        ha=ha,
        va=va,
        fontsize=kw.pop("fontsize", 9),
        bbox={"boxstyle": "round,pad=0.3", "fc": "white", "ec": "0.7", "alpha": 0.95},
        **kw,
    )


def figure_bytes(fig: Figure, fmt: str) -> bytes:
    """The bytes of ``fig`` saved as ``fmt`` ("png" or "svg"), deterministically."""
    if fmt not in ("png", "svg"):
        raise ValueError(f"format {fmt!r}: must be png or svg")
    buf = io.BytesIO()
    with matplotlib.rc_context(STYLE):
        if fmt == "png":
            fig.savefig(buf, format=fmt, dpi=DPI, metadata=PNG_METADATA, pil_kwargs=PNG_OPTIONS)
        else:
            fig.savefig(buf, format=fmt, dpi=DPI, metadata=SVG_METADATA)
    data = buf.getvalue()
    if fmt == "svg":
        # The DOCTYPE names an external DTD (never needed to render): drop it, so the file
        # refers to nothing outside itself but its XML namespaces.
        data = _DOCTYPE.sub(b"", data, count=1)
    return data


def write_figure(fig: Figure, out_stem: Path) -> list[Path]:
    """Write ``<out_stem>.png`` and ``<out_stem>.svg`` atomically and deterministically.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    out_stem : Path
        Output path without suffix; parent folders are created.

    Returns
    -------
    list of Path
        The two files written.
    """
    out_stem = Path(out_stem)
    return [
        write_bytes(out_stem.with_name(f"{out_stem.name}.{fmt}"), figure_bytes(fig, fmt))
        for fmt in ("png", "svg")
    ]
