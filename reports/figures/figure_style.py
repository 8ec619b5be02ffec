"""The figures' style, colours and deterministic writers, shared by every ``figures_*`` module.

:data:`STYLE` (matplotlib's bundled DejaVu Sans, text as paths in SVG, fixed SVG hash salt), fixed
size and dpi, and no creator, date or software metadata: the same data give the same bytes
(:func:`figure_bytes`, :func:`write_figure`, atomic).  A new figure module imports what it needs
from here (never from :mod:`elevib.reports.figures.registry`, which imports the figure modules).
"""

from __future__ import annotations

import contextlib
import functools
import io
import re
import struct
import weakref
import zlib
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np
from matplotlib.axis import Axis
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.text import Text
from matplotlib.ticker import FixedFormatter, Formatter, LogFormatterMathtext, ScalarFormatter

from elevib.reports.io import write_bytes
from elevib.reports.text.unicode_math import GREEK

# From the modules that define them, not sim.cases.run (importing it imports SciPy, ~0.2 s).
from elevib.sim.rails.excitation import EXCITATIONS
from elevib.sim.readings.metrics import LIMIT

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
#: zlib level of the PNGs (:func:`png_bytes`): the report's 16 PNGs take 0.10 s to encode at
#: level 3 (0.19 s at zlib's default 6, for 10 % less space).
PNG_ZLIB_LEVEL = 3

#: rc under which ``set_layout_engine(None)`` means no engine at all (not the rc's default).
_NO_LAYOUT = {"figure.autolayout": False, "figure.constrained_layout.use": False}

#: Space above the largest value of a curve, as a fraction of it.
HEADROOM = 1.08


# --- simple math written in Unicode -----------------------------------------------------------
#
# mathtext ("$k_2$") costs a pyparsing grammar (0.13 s to build, once per process) and 2-4 ms
# per string and output format; the same symbols in Unicode (k₂, v₀, 10⁻¹) are drawn from the
# same font, DejaVu Sans, which has every sub- and superscript below, with no parser.

#: Subscript and superscript forms (all in DejaVu Sans and DejaVu Sans Oblique).
_SUB = dict(
    zip("0123456789+-=()aehijklmnoprstuvx", "₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓ", strict=True)
)
_SUP = dict(zip("0123456789+-=()in", "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾ⁱⁿ", strict=True))
_SUB["−"], _SUP["−"] = _SUB["-"], _SUP["-"]  # a minus sign, once written
#: The mathtext commands written as one character (``\,`` is mathtext's thin space).
_COMMANDS = {
    **{"\\" + name: letter for name, letter in GREEK.items()},
    r"\times": "×",
    r"\cdot": "·",
    r"\pm": "±",
    r"\,": "\u2009",
}
_MATH_TOKEN = re.compile(r"\\[A-Za-z]+|\\.|.", re.S)


def _group(tokens: list[str], i: int) -> tuple[list[str], int]:
    """The argument starting at ``tokens[i]`` (one token, or a ``{...}`` group) and the index
    after it; raises ValueError when there is none."""
    if i >= len(tokens) or tokens[i] in ("}", "_", "^"):
        raise ValueError("missing argument")
    if tokens[i] != "{":
        return [tokens[i]], i + 1
    depth, j = 1, i + 1
    while j < len(tokens):
        depth += {"{": 1, "}": -1}.get(tokens[j], 0)
        if depth == 0:
            return tokens[i + 1 : j], j + 1
        j += 1
    raise ValueError("unbalanced braces")


def _math(tokens: list[str]) -> str:
    """One math segment's tokens in Unicode; ValueError for what has no plain form."""
    out, i = [], 0
    while i < len(tokens):
        tok = tokens[i]
        if tok in ("_", "^"):
            arg, i = _group(tokens, i + 1)
            table = _SUB if tok == "_" else _SUP
            out.append("".join(table[c] for c in _math(arg)))  # KeyError: no such form
        elif tok == r"\mathdefault":
            arg, i = _group(tokens, i + 1)
            out.append(_math(arg))
        elif tok == "{":
            arg, i = _group(tokens, i)
            out.append(_math(arg))
        elif tok in _COMMANDS:
            out.append(_COMMANDS[tok])
            i += 1
        elif tok.startswith("\\") or tok == "}":
            raise ValueError(f"no plain form for {tok!r}")
        elif tok == "l":
            raise ValueError("an upright l reads as I or 1: the slanted mathtext l stays")
        else:
            out.append("−" if tok == "-" else tok)  # mathtext draws a minus sign
            i += 1
    return "".join(out)


def unicode_math(text: str) -> str | None:
    r"""``text`` with its simple mathtext written in Unicode, or None when some of it has no
    plain form (fractions, accents, sums: matplotlib's mathtext draws those).

    Handled: letters, digits and punctuation (``-`` becomes the minus sign −), sub- and
    superscripts of the characters Unicode has them for (``_1``, ``_{n}``, ``^{-1}``), a few
    Greek letters and ``\times``, ``\cdot``, ``\pm``, ``\,`` and ``\mathdefault{...}``; not the
    letter l (upright, it reads as I or 1: ``$l_1$`` stays mathtext).  Text without math (no
    pair of ``$``) comes back as it is.  Spaces inside the math are kept (mathtext
    drops them and spaces the operators itself) and letters stay upright (mathtext slants them:
    :func:`_plain_math` slants a text that is all one symbol).

    Examples
    --------
    >>> unicode_math("guide-shoe spring stiffness $k_2$ [N/mm]")
    'guide-shoe spring stiffness k₂ [N/mm]'
    >>> unicode_math(r"$\mathdefault{10^{-1}}$"), unicode_math(r"$-k_2$, $\theta$")
    ('10⁻¹', '−k₂, θ')
    >>> unicode_math("L = $l_1$ + $l_2$") is None
    True
    >>> unicode_math("m/s²"), unicode_math(r"$\frac{d}{dt}$") is None
    ('m/s²', True)
    """
    if "\\$" in text:
        return None
    parts = text.split("$")
    if len(parts) < 3 or len(parts) % 2 == 0:  # matplotlib's rule: an even number of $
        return text
    try:
        for k in range(1, len(parts), 2):
            parts[k] = _math(_MATH_TOKEN.findall(parts[k]))
    except (KeyError, ValueError):
        return None
    return "".join(parts)


class _UnicodeTicks(Formatter):
    """A tick formatter whose labels pass through :func:`unicode_math` (log axes label
    ``$\\mathdefault{10^{-1}}$``; this one ``10⁻¹``)."""

    def __init__(self, inner: Formatter):
        self.inner = inner

    def set_axis(self, axis) -> None:
        self.axis = axis
        self.inner.set_axis(axis)

    @staticmethod
    def _plain(label: str) -> str:
        return unicode_math(label) or label

    def __call__(self, x, pos=None) -> str:
        return self._plain(self.inner(x, pos))

    def format_ticks(self, values) -> list[str]:
        return [self._plain(s) for s in self.inner.format_ticks(values)]

    def get_offset(self) -> str:
        return self._plain(self.inner.get_offset())

    def set_locs(self, locs) -> None:
        self.inner.set_locs(locs)


def _writes_math(fmt: Formatter) -> bool:
    """Whether tick labels of ``fmt`` may be mathtext."""
    if isinstance(fmt, FixedFormatter):
        return any("$" in str(label) for label in fmt.seq)
    return isinstance(fmt, LogFormatterMathtext) or (
        isinstance(fmt, ScalarFormatter) and fmt.get_useMathText()
    )


#: Figures whose math stays mathtext (:func:`keep_mathtext`).
_MATHTEXT_FIGURES: weakref.WeakSet[Figure] = weakref.WeakSet()


def keep_mathtext(fig: Figure) -> Figure:
    """Mark ``fig`` to keep its math as mathtext (:func:`_plain_math` leaves it alone): a drawing
    whose labels are symbols, where mathtext's slanted letters and larger sub- and superscripts
    read better than Unicode's."""
    _MATHTEXT_FIGURES.add(fig)
    return fig


def _plain_math(fig: Figure) -> None:
    """Write the simple mathtext of every text of ``fig`` (titles, labels, legends, notes, tick
    labels of log axes) in Unicode (:func:`unicode_math`); what has no plain form stays mathtext.

    A text that is one symbol and nothing else (``$k_1$``, ``$u_1(t)$``) is slanted, as mathtext
    draws it; within a sentence the symbols stand upright, like the figures' other Unicode (m/s²,
    Δx, ζ).  A figure marked with :func:`keep_mathtext` is left as it is.
    """
    if fig in _MATHTEXT_FIGURES:
        return
    stack: list = [fig]
    while stack:
        artist = stack.pop()
        if isinstance(artist, Axis):
            # Not its ticks (asking for them makes them): their labels come from the formatters.
            stack += [artist.label, artist.offsetText]
            for which in ("major", "minor"):
                fmt = getattr(artist, f"get_{which}_formatter")()
                if _writes_math(fmt):
                    getattr(artist, f"set_{which}_formatter")(_UnicodeTicks(fmt))
            continue
        stack += artist.get_children()
        s = artist.get_text() if isinstance(artist, Text) else ""
        plain = unicode_math(s) if "$" in s else None
        if plain is None:
            continue
        artist.set_text(plain)
        one = len(s) > 2 and s[0] == s[-1] == "$" and s.count("$") == 2
        if one and "mathdefault" not in s and any(c.isalpha() for c in plain):
            artist.set_fontstyle("italic")


# --- ticks computed once per layout state -----------------------------------------------------

#: matplotlib's own tick update (what :func:`_ticks_once` calls when the state changed).
_UPDATE_TICKS = Axis._update_ticks


@contextlib.contextmanager
def _ticks_once() -> Iterator[None]:
    """Within the block, an axis computes its ticks once for each state of it.

    matplotlib recomputes an axis's ticks (locator, formatter, one label text each) every time
    it asks where they are: four spines, the axis, the title and the label alignment each ask
    again while a figure is laid out, and again while it is drawn, 5-12 times per layout pass
    or save.  Inside this block the ticks are computed again only when something they depend
    on changed: the axes' box on the canvas (the layout moved it, or the dpi changed for the
    SVG), the view limits, or the locators and formatters (set by identity).  Everything else
    is read, not changed, while laying out and drawing: the ticks are those of the long way
    (the same bytes, tested).
    """
    if Axis._update_ticks is not _UPDATE_TICKS:  # already inside
        yield
        return
    memo: dict[int, tuple] = {}

    def update_ticks(axis: Axis) -> list:
        key = (axis.axes.bbox.bounds, tuple(axis.get_view_interval()))
        objs = (axis.major.locator, axis.major.formatter, axis.minor.locator, axis.minor.formatter)
        hit = memo.get(id(axis))
        if (
            hit is not None
            and hit[0] is axis
            and hit[1] == key
            and all(a is b for a, b in zip(hit[2], objs, strict=True))
        ):
            return hit[3]
        ticks = _UPDATE_TICKS(axis)
        memo[id(axis)] = (axis, key, objs, ticks)
        return ticks

    Axis._update_ticks = update_ticks
    try:
        yield
    finally:
        Axis._update_ticks = _UPDATE_TICKS


#: matplotlib's own text layout (what :func:`_layouts_once` calls for a text not seen yet).
_GET_LAYOUT = Text._get_layout


@contextlib.contextmanager
def _layouts_once() -> Iterator[None]:
    """Within the block, a text is laid out (lines, sizes, alignment) once per renderer.

    matplotlib lays a text out again every time it is asked for its extent (tick labels 3-6
    times per layout pass or save: the axis, the title, the label alignment, the drawing).  The
    layout depends on the renderer, the dpi, the string and the text's font, rotation,
    alignments, line spacing, TeX and math settings, not on its position; inside this block it
    is computed once for each of those combinations (texts sharing them share it, as matplotlib
    already shares the font metrics under them) and read back.  A wrapped text, whose line
    breaks depend on its position, is laid out every time.
    """
    if Text._get_layout is not _GET_LAYOUT:  # already inside
        yield
        return
    memo: dict[tuple, Any] = {}

    def get_layout(text: Text, renderer) -> Any:
        if text.get_wrap():
            return _GET_LAYOUT(text, renderer)
        key = (
            renderer,
            text.get_figure(root=True).dpi,
            text.get_text(),
            hash(text.get_fontproperties()),  # FontProperties compare by hash (matplotlib's own)
            text.get_rotation(),
            text.get_rotation_mode(),
            text.get_horizontalalignment(),
            text.get_verticalalignment(),
            text._get_multialignment(),
            text._linespacing,
            text.get_usetex(),
            text.get_parse_math(),
        )
        layout = memo.get(key)
        if layout is None:
            layout = memo[key] = _GET_LAYOUT(text, renderer)
        return layout

    Text._get_layout = get_layout
    try:
        yield
    finally:
        Text._get_layout = _GET_LAYOUT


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

    First the figure's simple math is written in Unicode (:func:`_plain_math`, every figure,
    with or without an engine); the passes compute each axis's ticks once per state
    (:func:`_ticks_once`).
    """
    _plain_math(fig)
    engine = fig.get_layout_engine()
    if engine is None:
        return fig
    if passes is None:
        labelled = (c.get_xlabel() or c.get_ylabel() for ax in fig.axes for c in ax.child_axes)
        passes = 2 if any(labelled) else 1
    with _ticks_once(), _layouts_once():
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


def _png_chunk(kind: bytes, data: bytes) -> bytes:
    """One PNG chunk: length, type, data, CRC-32 of type and data (PNG spec, Sec. 5.3)."""
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png_bytes(rgba: np.ndarray, dpi: float, level: int = PNG_ZLIB_LEVEL) -> bytes:
    """A PNG of the 8-bit RGBA pixels ``rgba`` (rows top to bottom), written out here.

    An opaque image (every alpha 255, as every figure on its white face) is stored as RGB,
    colour type 2, else as RGBA, type 6; every row has filter type 0 (none); one IDAT chunk of
    zlib at ``level``; the pixel density in a pHYs chunk; no text chunks (no software, no
    date).  Pillow, through ``savefig``, spends 0.24 s of the report's 0.28 s choosing a filter
    per row (PNG spec, Sec. 9.6: it tries all five): a plot is flat colour and thin lines,
    where no filter compresses as well (1.55 MB for the 16 figures, instead of 1.77 MB) in
    0.10 s.

    Examples
    --------
    >>> import io; from PIL import Image
    >>> px = np.zeros((2, 3, 4), np.uint8); px[..., 3] = 255; px[0, 1] = (255, 0, 0, 255)
    >>> im = Image.open(io.BytesIO(png_bytes(px, 150)))
    >>> im.mode, im.size, im.getpixel((1, 0)), round(im.info["dpi"][0])
    ('RGB', (3, 2), (255, 0, 0), 150)
    """
    rgba = np.asarray(rgba, dtype=np.uint8)
    h, w, _ = rgba.shape
    opaque = bool(np.all(rgba[..., 3] == 255))
    pixels = rgba[..., :3] if opaque else rgba
    rows = np.zeros((h, 1 + pixels.shape[2] * w), np.uint8)  # first byte of a row: filter 0
    rows[:, 1:] = pixels.reshape(h, -1)
    ppm = int(dpi / 0.0254 + 0.5)  # pixels per metre, as Pillow rounds them
    return b"".join(
        [
            b"\x89PNG\r\n\x1a\n",
            _png_chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2 if opaque else 6, 0, 0, 0)),
            _png_chunk(b"pHYs", struct.pack(">IIB", ppm, ppm, 1)),
            _png_chunk(b"IDAT", zlib.compress(rows.tobytes(), level)),
            _png_chunk(b"IEND", b""),
        ]
    )


def figure_bytes(fig: Figure, fmt: str) -> bytes:
    """The bytes of ``fig`` saved as ``fmt`` ("png" or "svg"), deterministically.

    The PNG: matplotlib's Agg pixels (``savefig`` in the raw format: the same drawing as its
    PNG) written by :func:`png_bytes`.
    """
    if fmt not in ("png", "svg"):
        raise ValueError(f"format {fmt!r}: must be png or svg")
    with matplotlib.rc_context(STYLE), _ticks_once(), _layouts_once():
        if fmt == "png":
            buf = io.BytesIO()
            fig.savefig(buf, format="raw", dpi=DPI)
            w, h = (int(v) for v in fig.get_size_inches() * DPI)  # as RendererAgg truncates
            raw = np.frombuffer(buf.getvalue(), np.uint8)
            if raw.size != w * h * 4:
                raise RuntimeError(f"raw figure of {raw.size} bytes is not {w} x {h} RGBA")
            return png_bytes(raw.reshape(h, w, 4), DPI)
        # Into a text buffer, encoded once: into a binary one, matplotlib wraps a codecs writer
        # that encodes each of its ~4,000 writes per figure on its own.
        text = io.StringIO()
        fig.savefig(text, format=fmt, dpi=DPI, metadata=SVG_METADATA)
    # The DOCTYPE names an external DTD (never needed to render): drop it, so the file refers
    # to nothing outside itself but its XML namespaces.
    return _DOCTYPE.sub(b"", text.getvalue().encode("utf-8"), count=1)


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
