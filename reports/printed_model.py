"""The hypothesis "the paper simulated its printed equations": models built from Eq. (1) as printed.

The audit (:func:`derivation.audit_eq1.implied_matrices`) reads the matrices ``M, R, K, Ku, Cu`` off
the printed lines of Eq. (1).  Each variant below takes some of those printed rows in place of the
derived ones, is turned into numbers with ``sympy.lambdify`` (nothing typed by hand), and is run
through the same exact solver and metric as every other case.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from elevib.derivation.audit_eq1 import audit_eq1, implied_matrices
from elevib.derivation.equations import linear_matrices
from elevib.derivation.model import PARAMETERS
from elevib.sim.params import Parameters
from elevib.sim.run import EXCITATIONS, LIMIT, Settings, case_inputs, metric
from elevib.sim.solver import simulate, time_grid
from elevib.sim.system import LinearSystem

#: Variants: which rows (by coordinate index, 0 = x, 1 = theta, 2.. = rollers) come from the
#: printed Eq. (1), and a description.
VARIANTS = {
    "literal": ("every row as printed (lines 1-4, 6, 7+8)", (0, 1, 2, 3, 4, 5)),
    "printed_rollers": ("roller rows as printed: m0 for the roller mass (lines 1-4)", (2, 3, 4, 5)),
    "printed_theta": ("the theta row as printed (lines 7 + 8 read together)", (1,)),
    "printed_but_x_inertia": (
        "every row as printed except the x row's inertia term (line 6 prints m0 x4'' for m0 x'')",
        (1, 2, 3, 4, 5),
    ),
}


def variant_matrices(rows: tuple[int, ...]) -> dict[str, sp.Matrix]:
    """Derived matrices with the given rows replaced by the printed ones."""
    printed = implied_matrices(audit_eq1())
    derived = linear_matrices().as_dict()
    out = {}
    for name, d in derived.items():
        m = d.copy()
        for i in rows:
            m[i, :] = printed[name][i, :]
        out[name] = m
    return out


def _system(mats: dict[str, np.ndarray]) -> LinearSystem | str:
    """State space with ``a_h = x''`` as the only output, or the reason it cannot be built."""
    M, R, K, Ku, Cu = (mats[k] for k in ("M", "R", "K", "Ku", "Cu"))
    if np.linalg.matrix_rank(M) < M.shape[0]:
        return "singular mass matrix: the printed x row gives the cabin no inertia in x"
    if np.any(Cu != 0):
        return "roller damping c1 > 0 is not handled for printed variants"
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ R]])
    B = np.vstack([np.zeros((n, Ku.shape[1])), Minv @ Ku])
    C = A[n : n + 1]  # x'' = (row 0 of the second block) . X + (row 0 of M^-1 Ku) u
    D = B[n : n + 1]
    return LinearSystem(A, B, C, D, np.zeros_like(D), output_names=("a_h",))


def compute_printed(p: Parameters, s: Settings) -> dict:
    """Limit amplitudes of the four rail models for each printed-equation variant.

    Keys: ``variants`` [{id, label, rows, status ("ok" or why not), stable, max_real_eig,
    thresholds_mm {model: LIMIT / metric per mm} or null}].  The acceleration is taken at the
    centroid (x''), the distribution is unilateral, every other setting is the default.
    """
    values = p.kernel_args()
    t = time_grid(s.duration, s.fs)
    rows_out = []
    for vid, (label, rows) in VARIANTS.items():
        mats = {
            k: np.array(sp.lambdify(PARAMETERS, m, "numpy")(*values), dtype=float)
            for k, m in variant_matrices(rows).items()
        }
        sys_ = _system(mats)
        rec = {"id": vid, "label": label, "rows": list(rows), "thresholds_mm": None}
        if isinstance(sys_, str):
            rec |= {"status": sys_, "stable": None, "max_real_eig": None}
            rows_out.append(rec)
            continue
        lam = np.linalg.eigvals(sys_.A)
        stable = bool(np.all(lam.real < 0))
        rec |= {
            "status": "ok"
            if stable
            else f"unstable: an eigenvalue has real part {np.max(lam.real):+.3f} 1/s, the "
            "response grows without bound and no limit amplitude exists",
            "stable": stable,
            "max_real_eig": float(np.max(lam.real)),
        }
        if not stable:
            rows_out.append(rec)
            continue
        th = {}
        for ex in EXCITATIONS:
            _, sampled = case_inputs(p, ex, "unilateral", 1e-3, s)
            y = simulate(sys_, sampled, t, outputs="a_h", final_state=False).y[0]
            th[ex] = LIMIT / metric(y, s)
        rec["thresholds_mm"] = th
        rows_out.append(rec)
    return {"variants": rows_out}
