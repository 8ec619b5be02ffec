"""Deterministic, atomic output: every file is written to a temporary name and renamed into place.

Same inputs give the same bytes: JSON keys are sorted, floats are rounded to 10 significant digits
(far below any tolerance the report states, and free of last-bit noise), nothing records a time.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import stat
import sys
import tempfile
import warnings
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any, BinaryIO

if TYPE_CHECKING:
    import numpy as np

SIGNIFICANT = 10
_UMASK = os.umask(0)
os.umask(_UMASK)


def clean(obj: Any) -> Any:
    """Turn numpy scalars/arrays into plain Python, round floats, map NaN/inf to None.

    numpy is not imported here (the render step writes text only): when no module has imported
    it, no numpy object can exist, and plain Python types are all there is to convert.
    """
    return _clean(obj, sys.modules.get("numpy"))


def _clean(obj: Any, np: Any) -> Any:
    """:func:`clean` with ``np`` the numpy module, or None when numpy is not imported."""
    if isinstance(obj, dict):
        return {str(k): _clean(v, np) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_clean(v, np) for v in obj]
    if np is None:
        bool_, integer, floating = bool, int, float
    else:
        if isinstance(obj, np.ndarray):
            return [_clean(v, np) for v in obj.tolist()]
        bool_, integer, floating = np.bool_ | bool, np.integer | int, np.floating | float
    if isinstance(obj, bool_):
        return bool(obj)
    if isinstance(obj, integer):
        return int(obj)
    if isinstance(obj, floating):
        x = float(obj)
        if not math.isfinite(x):
            return None
        return float(f"{x:.{SIGNIFICANT}g}")
    return obj


def _refuse_special(path: Path) -> None:
    """Refuse to replace anything but a regular file or a missing path (symlink, FIFO, device)."""
    try:
        st = os.lstat(path)
    except FileNotFoundError:
        return
    if not stat.S_ISREG(st.st_mode):
        kind = "a folder" if stat.S_ISDIR(st.st_mode) else "not a regular file"
        if stat.S_ISLNK(st.st_mode):
            kind = "a symbolic link"
        raise ValueError(f"{path}: exists and is {kind}; refusing to replace it")


@contextlib.contextmanager
def _atomic(path: str | Path) -> Iterator[BinaryIO]:
    """A binary file handle whose contents replace ``path`` only when the block succeeds."""
    path = Path(path)
    _refuse_special(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except OSError as exc:  # name the output, not the temporary file
        raise OSError(exc.errno, f"cannot write here: {exc.strerror}", str(path)) from None
    try:
        with os.fdopen(fd, "wb") as fh:
            yield fh
        os.chmod(tmp, 0o666 & ~_UMASK)  # mkstemp makes 0600; give the usual permissions
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_bytes(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (temporary file in the same folder, then rename).

    An existing ``path`` that is not a regular file (a symbolic link, FIFO, device, folder) is
    refused with a :class:`ValueError`, never replaced.
    """
    with _atomic(path) as fh:
        fh.write(data)
    return Path(path)


def write_text(path: str | Path, text: str) -> Path:
    """Write UTF-8 text atomically."""
    return write_bytes(path, text.encode("utf-8"))


def write_json(path: str | Path, obj: Any) -> Path:
    """Write ``obj`` as sorted, indented JSON atomically."""
    text = json.dumps(clean(obj), sort_keys=True, indent=1, ensure_ascii=False, allow_nan=False)
    return write_text(path, text + "\n")


def read_json(path: str | Path) -> Any:
    """Read a JSON file."""
    return json.loads(Path(path).read_text(encoding="utf-8"))


def write_csv(path: str | Path, columns: dict[str, Iterable[float]]) -> Path:
    """Write equal-length numeric columns as CSV (header line, ``%.10g`` values) atomically."""
    import numpy as np

    names = list(columns)
    cols = [
        np.asarray(
            list(columns[n]) if not isinstance(columns[n], np.ndarray) else columns[n], dtype=float
        )
        for n in names
    ]
    n = {c.size for c in cols}
    if len(n) != 1:
        raise ValueError(f"columns of {path} have different lengths {sorted(n)}")
    with _atomic(path) as fh:
        fh.write((",".join(names) + "\n").encode("utf-8"))
        if cols and cols[0].size:
            # Rows in blocks: memory stays at one block whatever the record's length.
            row = ",".join(["%.10g"] * len(cols)) + "\n"
            for i in range(0, cols[0].size, CSV_BLOCK):
                block = np.column_stack([c[i : i + CSV_BLOCK] for c in cols]).tolist()
                fh.write("".join([row % tuple(r) for r in block]).encode("utf-8"))
    return Path(path)


#: Rows of a CSV file formatted at a time.
CSV_BLOCK = 1 << 15


def read_csv(path: str | Path) -> dict[str, np.ndarray]:
    """Read a CSV written by :func:`write_csv`.

    numpy's C parser reads the numbers (the same doubles as ``float()``, ~3x faster: a 20 s
    record at 1 kHz of 25 columns in ~35 ms).
    """
    import numpy as np

    with open(path, encoding="utf-8") as fh:
        names = fh.readline().rstrip("\n").split(",")
        with warnings.catch_warnings():  # a header and no rows: "input contained no data"
            warnings.simplefilter("ignore", UserWarning)
            data = np.loadtxt(fh, delimiter=",", dtype=float, ndmin=2)
    data = data.reshape(-1, len(names))
    return {n: data[:, i] for i, n in enumerate(names)}
