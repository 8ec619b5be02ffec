"""Read a measured lift-ride recording: the PMT EVA text export or a CSV file.

Two formats, told apart by their content (never by the file name):

**PMT EVA text export** (EVA-625 and its software)::

    EVA            <- line 1: a one-word format tag (letters, digits, "-", "_", ".")
    256            <- line 2: the sample rate [Hz]
    0.12 -0.3 1.5 52.1     <- one sample a line: x y z [mg] and noise [dBA], space-separated
    ...

``x, y, z`` are in mg (1 mg = 9.80665e-3 m/s^2), gravity already removed; the noise column may
be absent on every line (three numbers a line).

**CSV** with a header naming the columns and their units, e.g.::

    t [s],ax [m/s2],ay [m/s2],az [m/s2],noise [dBA]

Columns ``t`` (s), ``ax``, ``ay``, ``az`` (``m/s2``, ``m/s^2``, ``m/s²`` or ``mg``) are required,
``noise`` (dBA) is optional; ``t`` must be uniformly spaced (the sample rate is ``1 / dt``).

A wrong or truncated file raises :class:`RecordingError`: one line naming the file, the line and
the problem.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

__all__ = ["MG", "Recording", "RecordingError", "parse", "read"]

#: One milli-g [m/s^2] (standard gravity 9.80665 m/s^2, ISO 80000-3).
MG = 9.80665e-3
#: Fewest samples a recording may have.
MIN_SAMPLES = 16
_TAG = re.compile(r"^[A-Za-z][A-Za-z0-9_.\-]*$")
_ACC_UNITS = {"m/s2": 1.0, "m/s^2": 1.0, "m/s²": 1.0, "mg": MG}
_HEADER = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*(?:\[\s*([^\]]*?)\s*\])?\s*$")


class RecordingError(ValueError):
    """A recording that cannot be read: the message names file, line and problem."""


@dataclass(frozen=True)
class Recording:
    """A uniformly sampled three-axis acceleration recording (SI units).

    Attributes
    ----------
    fs : float
        Sample rate [Hz].
    ax, ay, az : ndarray
        Acceleration along x, y (horizontal) and z (vertical, along the travel) [m/s^2].
    noise : ndarray or None
        A-weighted sound level [dBA] per sample, if recorded.
    format : str
        ``"eva"`` or ``"csv"``.
    source : str
        The file it was read from.
    """

    fs: float
    ax: NDArray[np.float64]
    ay: NDArray[np.float64]
    az: NDArray[np.float64]
    noise: NDArray[np.float64] | None
    format: str
    source: str

    @property
    def n(self) -> int:
        """Number of samples."""
        return int(self.az.size)

    @property
    def t(self) -> NDArray[np.float64]:
        """Sample times [s] from 0."""
        return np.arange(self.n) / self.fs


def _bad(src: str, line: int | None, problem: str) -> RecordingError:
    where = f"{src}: line {line}" if line is not None else src
    return RecordingError(f"{where}: {problem}")


def _number(text: str, src: str, line: int, what: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise _bad(src, line, f"{what} {text!r} is not a number") from None
    if not math.isfinite(v):
        raise _bad(src, line, f"{what} {text!r} is not a finite number")
    return v


def _parse_eva(lines: list[str], src: str) -> Recording:
    if len(lines) < 2 or not lines[1].strip():
        raise _bad(src, 2, "truncated: no sample rate (line 2 of an EVA export is the rate in Hz)")
    fs = _number(lines[1].strip(), src, 2, "sample rate")
    if not (1.0 <= fs <= 100_000.0):
        raise _bad(src, 2, f"sample rate {fs:g} Hz: must be in [1, 100000] Hz")
    rows: list[list[float]] = []
    ncol = None
    for i, raw in enumerate(lines[2:], start=3):
        parts = raw.split()
        if not parts:
            if any(r.strip() for r in lines[i:]):
                raise _bad(src, i, "empty line between samples")
            break
        if ncol is None:
            if len(parts) not in (3, 4):
                raise _bad(src, i, f"{len(parts)} values: need 4 (x y z [mg] noise [dBA]) or 3")
            ncol = len(parts)
        elif len(parts) != ncol:
            raise _bad(src, i, f"{len(parts)} values, expected {ncol} as on line 3 (truncated?)")
        rows.append([_number(p, src, i, "value") for p in parts])
    if len(rows) < MIN_SAMPLES:
        raise _bad(src, len(lines), f"truncated: {len(rows)} samples, need >= {MIN_SAMPLES}")
    d = np.asarray(rows, dtype=np.float64)
    return Recording(
        fs=fs,
        ax=d[:, 0] * MG,
        ay=d[:, 1] * MG,
        az=d[:, 2] * MG,
        noise=d[:, 3].copy() if ncol == 4 else None,
        format="eva",
        source=src,
    )


def _parse_csv(lines: list[str], src: str) -> Recording:
    cols: dict[str, tuple[int, str]] = {}
    for j, cell in enumerate(lines[0].split(",")):
        m = _HEADER.match(cell)
        if not m:
            raise _bad(src, 1, f"header cell {cell.strip()!r}: expected a name and [unit]")
        name, unit = m.group(1).lower(), (m.group(2) or "").strip()
        if name in cols:
            raise _bad(src, 1, f"column {name!r} appears twice")
        cols[name] = (j, unit)
    missing = [c for c in ("t", "ax", "ay", "az") if c not in cols]
    if missing:
        raise _bad(src, 1, f"header lacks column(s) {', '.join(missing)} (need t, ax, ay, az)")
    if cols["t"][1] not in ("s", ""):
        raise _bad(src, 1, f"column t: unit [{cols['t'][1]}], must be [s]")
    scale = {}
    for c in ("ax", "ay", "az"):
        unit = cols[c][1]
        if unit not in _ACC_UNITS:
            raise _bad(src, 1, f"column {c}: unit [{unit}], must be one of {', '.join(_ACC_UNITS)}")
        scale[c] = _ACC_UNITS[unit]
    if "noise" in cols and cols["noise"][1].lower() not in ("dba", "db(a)", ""):
        raise _bad(src, 1, f"column noise: unit [{cols['noise'][1]}], must be [dBA]")
    width = len(lines[0].split(","))
    rows = []
    for i, raw in enumerate(lines[1:], start=2):
        if not raw.strip():
            if any(r.strip() for r in lines[i:]):
                raise _bad(src, i, "empty line between samples")
            break
        parts = raw.split(",")
        if len(parts) != width:
            raise _bad(src, i, f"{len(parts)} values, the header has {width} (truncated?)")
        rows.append([_number(p.strip(), src, i, "value") for p in parts])
    if len(rows) < MIN_SAMPLES:
        raise _bad(src, len(lines), f"truncated: {len(rows)} samples, need >= {MIN_SAMPLES}")
    d = np.asarray(rows, dtype=np.float64)
    t = d[:, cols["t"][0]]
    dt = np.diff(t)
    step = float((t[-1] - t[0]) / (t.size - 1))  # the mean step (robust to printed rounding)
    if not step > 0:
        raise _bad(src, 2, "column t does not increase")
    off = np.flatnonzero(np.abs(dt - step) > 1e-3 * step)
    if off.size:
        k = int(off[0])
        raise _bad(
            src,
            k + 3,
            f"t = {t[k + 1]:g} s: not uniformly sampled (step {dt[k]:g} s, not {step:g})",
        )
    return Recording(
        fs=1.0 / step,
        ax=d[:, cols["ax"][0]] * scale["ax"],
        ay=d[:, cols["ay"][0]] * scale["ay"],
        az=d[:, cols["az"][0]] * scale["az"],
        noise=d[:, cols["noise"][0]].copy() if "noise" in cols else None,
        format="csv",
        source=src,
    )


def parse(text: str, source: str = "<text>") -> Recording:
    """Read a recording from its text; the format is detected from the content.

    A first line holding a comma is a CSV header; a first line of one word followed by a number
    is an EVA export.  Anything else is a :class:`RecordingError`.
    """
    lines = text.splitlines()
    if not lines or not lines[0].strip():
        raise _bad(source, 1, "empty: expected an EVA format tag or a CSV header")
    first = lines[0].strip().lstrip("\ufeff")
    lines[0] = first
    if "," in first:
        return _parse_csv(lines, source)
    if _TAG.match(first):
        return _parse_eva(lines, source)
    raise _bad(
        source,
        1,
        f"{first[:40]!r} is neither an EVA format tag (one word) nor a CSV header (t, ax, ay, az)",
    )


def read(path: str | Path) -> Recording:
    """Read a recording file (UTF-8 text); see :func:`parse`."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise _bad(str(p), None, f"not a text file ({exc.reason} at byte {exc.start})") from None
    return parse(text, str(p))
