"""The hypothesis "the paper simulated its printed equations": models built from Eq. (1) as printed.

The audit (:func:`derivation.audit.audit_eq1.implied_matrices`) reads the matrices
``M, R, K, Ku, Cu`` off the printed lines of Eq. (1).  Each variant
(:data:`derivation.audit.audit_eq1.PRINTED_VARIANTS`) takes some of those printed rows in place of
the derived ones; :mod:`derivation.codegen` turns it into a numeric kernel
(``sim.model.kernels.PRINTED``: nothing typed by hand, and no SymPy at run time), and it is run here
through the same exact solver and metric as every other case.
"""

from __future__ import annotations

import numpy as np

from elevib.sim.cases.run import EXCITATIONS, Settings, case_inputs, metric
from elevib.sim.engines.solver import simulate, time_grid
from elevib.sim.model import kernels as _kernels
from elevib.sim.model.params import Parameters
from elevib.sim.model.system import LinearSystem
from elevib.sim.readings.metrics import LIMIT

#: Variants: id -> (description, rows as printed), as generated from the derivation.
VARIANTS = _kernels.PRINTED_VARIANTS


def variant_values(vid: str, p: Parameters) -> dict[str, np.ndarray]:
    """The matrices ``M, R, K, Ku, Cu`` of variant ``vid`` at the parameters ``p`` [SI]."""
    mats = _kernels.PRINTED[vid](*p.kernel_args())
    return dict(zip(("M", "R", "K", "Ku", "Cu"), mats, strict=True))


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
    t = time_grid(s.duration, s.fs)
    rows_out = []
    for vid, (label, rows) in VARIANTS.items():
        sys_ = _system(variant_values(vid, p))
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
