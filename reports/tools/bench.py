"""``make bench``: every speed claim of the project, measured in one run on this machine.

Times are wall-clock minima over repeats; solver speeds are also given as ratios against the SciPy
baselines measured in the same run (the machines are shared, so ratios travel better than
seconds).  Results go to ``build/bench.json`` and a table on stdout.  Nothing here is asserted in
the test suite.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

# The benchmark times the repository's own Makefile targets: it runs from the repository root.
ROOT = Path.cwd()
PY = sys.executable


def _wall(cmd: list[str], repeat: int = 3, env: dict | None = None, cwd: Path = ROOT) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run(cmd, cwd=cwd, check=True, stdout=subprocess.DEVNULL, env=env)
        best = min(best, time.perf_counter() - t0)
    return best


def _best(f, repeat: int = 5, number: int = 1) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            f()
        best = min(best, (time.perf_counter() - t0) / number)
    return best


def bench_derivation() -> dict:
    """Cold time of the whole derivation (both methods, proof) and the audit, new process."""
    code = (
        "import elevib.derivation.audit as a, elevib.derivation.equations as e; "
        "e.linear_matrices('lagrange'); e.linear_matrices('dalembert'); "
        "a.equation_audit(); a.claims_audit()"
    )
    return {"derivation_and_audit_cold_s": _wall([PY, "-c", code])}


def bench_solvers() -> dict:
    """One 20 s response at 1 kHz (stepped rail, unilateral, Table 1): time and error."""
    from scipy.integrate import solve_ivp
    from scipy.signal import lsim

    from elevib.sim.engines.reference import reference_response
    from elevib.sim.engines.solver import sample_input, simulate, time_grid
    from elevib.sim.model.params import load_parameters
    from elevib.sim.model.system import LinearSystem
    from elevib.sim.rails.excitation import rail_inputs

    p = load_parameters()
    u = rail_inputs("stepped", "unilateral", 1e-3, p, 20.0, 1000.0)
    t = time_grid(20.0, 1000.0)
    sys_ = LinearSystem.from_parameters(p)
    row = sys_.output_index("x_ddot")[0]
    A, B, C = sys_.A, sys_.B, sys_.C[row]

    # Converged reference: DOP853 at rtol 1e-13 between the input's knots (exact breakpoints).
    ref = reference_response(sys_, u, t, "x_ddot", rtol=1e-13)
    scale = np.max(np.abs(ref))
    samples = sample_input(u, t).plus

    def ours(method):
        return simulate(sys_, u, t, outputs="x_ddot", final_state=False, method=method).y[0]

    def with_lsim():
        return lsim((A, B, C[None, :], np.zeros((1, 4))), samples.T, t)[1]

    def with_rk45():
        def f(tt, xx):
            return A @ xx + B @ u(np.array([tt]))[:, 0]

        return C @ solve_ivp(f, (0, 20.0), np.zeros(12), method="RK45", t_eval=t).y

    out = {}
    for name, fn, rep in (
        ("elevib_lapack", lambda: ours("lapack"), 7),
        ("elevib_lfilter", lambda: ours("lfilter"), 7),
        ("scipy_lsim", with_lsim, 3),
        ("scipy_solve_ivp_RK45", with_rk45, 1),
    ):
        y = fn()
        out[name] = {
            "time_s": _best(fn, repeat=rep),
            "max_error_rel": float(np.max(np.abs(y - ref)) / scale),
        }
    best_ours = min(out["elevib_lapack"]["time_s"], out["elevib_lfilter"]["time_s"])
    out["speedup_vs_lsim"] = out["scipy_lsim"]["time_s"] / best_ours
    out["speedup_vs_solve_ivp"] = out["scipy_solve_ivp_RK45"]["time_s"] / best_ours
    out["speedup_vs_lsim_lapack_engine"] = (
        out["scipy_lsim"]["time_s"] / out["elevib_lapack"]["time_s"]
    )
    return out


def bench_sweeps() -> dict:
    """All sweeps behind Figs. 10-14 of the report, in a fresh process on one core (BLAS pinned
    to one thread; best of three, wall and CPU time)."""
    import json

    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    code = (
        "import json; from elevib.sim import allocator as _alloc; _alloc.tune(); "
        "from elevib.reports.tools.bench import _sweeps; print(json.dumps(_sweeps()))"
    )
    out = subprocess.run(
        [PY, "-c", code], cwd=ROOT, check=True, capture_output=True, text=True, env=env
    ).stdout
    return json.loads(out.strip().splitlines()[-1])


def _sweeps() -> dict:
    """The measurement of :func:`bench_sweeps`, in this process."""
    from elevib.reports.data.sweep_ranges import (
        AMPLITUDES_MM,
        DISTRIBUTION,
        H_REF,
        K2_VALUES,
        LOADS,
        SPACINGS,
        VELOCITIES,
    )
    from elevib.sim.cases.run import EXCITATIONS
    from elevib.sim.model.params import load_parameters
    from elevib.sim.studies.sweep import sweep_array, sweep_arrays

    p = load_parameters()
    # The calls of compute_fig10 .. compute_fig14: Fig. 14's four models in one sweep_arrays.
    jobs = [("amplitude", AMPLITUDES_MM, [ex]) for ex in EXCITATIONS]
    jobs += [
        ("velocity", VELOCITIES, ["stepped"]),
        ("load", LOADS, ["stepped"]),
        ("spacing", SPACINGS, ["stepped"]),
        ("k2", K2_VALUES, list(EXCITATIONS)),
    ]
    n = sum(v.size * len(exs) for _, v, exs in jobs)
    t0 = time.perf_counter()
    import scipy.signal  # noqa: F401  (the "lfilter" engine; the report's data process has it)

    t_import = time.perf_counter() - t0
    sweep_array("k2", K2_VALUES[:3], params=p)  # warm-up of our own code

    per: dict[str, float] = {}  # CPU time of each variable's sweeps (all rail models) in a run

    def run():
        per.clear()
        for var, vals, exs in jobs:
            c0 = time.process_time()
            sweep_arrays(
                var,
                vals,
                exs,
                distribution=DISTRIBUTION,
                amplitude=H_REF,
                params=p,  # engine "auto", as the report's calls
            )
            per[var] = per.get(var, 0.0) + time.process_time() - c0

    best_wall, best_cpu, best_per = float("inf"), float("inf"), {}
    for _ in range(3):
        t0, c0 = time.perf_counter(), time.process_time()
        run()
        best_wall = min(best_wall, time.perf_counter() - t0)
        best_cpu = min(best_cpu, time.process_time() - c0)
        best_per = {k: min(v, best_per.get(k, float("inf"))) for k, v in per.items()}
    from elevib.sim.engines.block import block_flops

    return {
        "responses": n,
        "time_s": best_wall,
        "cpu_s": best_cpu,
        "per_sweep_cpu_s": best_per,
        "per_response_ms": best_wall / n * 1e3,
        "target_s": 0.3,
        "block_flops_per_response": block_flops(20001),
        "scipy_signal_import_s": t_import,
        "time_with_import_s": best_wall + t_import,
    }


_BATCH_CODE = r"""
import json, sys, time
import numpy as np
from elevib.sim import allocator as _alloc
_alloc.tune()
from elevib.sim.model.params import load_parameters
from elevib.sim.cases.run import Settings, case_inputs, case_system
from elevib.sim.engines.solver import simulate, time_grid
from elevib.sim.engines.batch import simulate_batch
from elevib.sim.studies.study import RailSpec, Study, Tolerance, run_batch, study_basis

def best(f, repeat=3):
    b, c = float("inf"), float("inf")
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        f()
        b, c = min(b, time.perf_counter() - t0), min(c, time.process_time() - c0)
    return b, c

p, s = load_parameters(), Settings()
study = Study(p, s, RailSpec(kink=Tolerance(0.1e-3)), cases=4000, seed=1, batch=4000)
t0 = time.perf_counter()
basis = study_basis(study)
basis_s = time.perf_counter() - t0
K, N = basis.size, basis.y.shape[1]
wall, cpu = best(lambda: run_batch(study, 0))
# One core's matrix-product rate on this machine, same operand shapes (the attainable peak).
a, b = np.random.default_rng(0).standard_normal((2, 512, K)), basis.y
gemm, _ = best(lambda: a[0] @ b, 5)
sys_ = case_system(p, s)
inputs = [case_inputs(p.replace(v0=v), "stepped", "unilateral", 1e-3, s)[1]
          for v in np.linspace(3.25, 5.0, 32)]
t = time_grid(s.duration, s.fs)
gen, gen_cpu = best(lambda: simulate_batch(sys_, inputs, t))
one, _ = best(lambda: [simulate(sys_, u, t, outputs="a_h", final_state=False, method="lfilter")
                       for u in inputs[:8]])
from elevib.sim.engines.batch import modal_plan
from elevib.sim.engines.block import block_flops
from elevib.sim.studies.maps import design_map
n = modal_plan(sys_, t[1] - t[0]).n_modes
xs, ys = np.linspace(60.0, 150.0, 31), np.linspace(250.0, 4000.0, 31)
design_map("k2", xs[:2], "c2", ys[:2], params=p, settings=s)
map_wall, map_cpu = best(lambda: design_map("k2", xs, "c2", ys, params=p, settings=s), 2)
ls = np.linspace(3.2, 5.0, 31)
map2_wall, map2_cpu = best(lambda: design_map("k2", xs, "spacing", ls, params=p, settings=s), 1)
print(json.dumps({
    "basis_size": K, "samples": N, "basis_build_s": basis_s,
    "superposition_cases_per_s": study.cases / wall,
    "superposition_cases_per_cpu_s": study.cases / cpu,
    "superposition_flops_per_case": 2 * N * K + 2 * N,
    "superposition_gflop_s": study.cases * (2 * N * K + 2 * N) / wall / 1e9,
    "gemm_peak_gflop_s": 2 * 512 * K * N / gemm / 1e9,
    "recurrence_modes": n,
    "recurrence_cases_per_s": len(inputs) / gen,
    "recurrence_cases_per_cpu_s": len(inputs) / gen_cpu,
    "recurrence_flops_per_case": (8 * n * 4 + 3 * n + 4 * n + n + 8) * N,
    "single_case_solver_cases_per_s": 8 / one,
    "map_cases": xs.size * ys.size,
    "map_k2_c2_cases_per_s": xs.size * ys.size / map_wall,
    "map_k2_c2_cases_per_cpu_s": xs.size * ys.size / map_cpu,
    "map_k2_spacing_cases_per_s": xs.size * ls.size / map2_wall,
    "map_k2_spacing_cases_per_cpu_s": xs.size * ls.size / map2_cpu,
    "block_flops_per_case": block_flops(N, n),
    "map_gflop_s": xs.size * ys.size * block_flops(N, n) / map_wall / 1e9,
}))
"""


def bench_batch() -> dict:
    """The batched engine on one core (BLAS pinned to one thread, in a fresh process).

    * superposition (:mod:`sim.engines.superposition`, the tolerance study): 20 s at 1 kHz, random
      rails with steps and kinks at every joint; flops a case ``2 N K + 2 N``; the attainable
      rate is the measured one-core matrix-product rate for the same shapes;
    * recurrences (:func:`sim.engines.batch.simulate_batch`): 32 stepped rails at different speeds
      (knots between samples), against the single-case solver on the same inputs;
    * the map engine (:func:`sim.studies.maps.design_map` on :func:`sim.cases.run.case_metrics`): k2
      x c2 (one rail, 961 systems) and k2 x spacing (31 rails x 31 systems), 31 x 31, 20 s at 1 kHz;
      flops a case :func:`sim.engines.block.block_flops` (every block counted as a general one:
      a stepped rail's constant blocks take fewer).
    """
    import json

    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    out = subprocess.run(
        [PY, "-c", _BATCH_CODE], cwd=ROOT, check=True, capture_output=True, text=True, env=env
    ).stdout
    r = json.loads(out.strip().splitlines()[-1])
    r["superposition_fraction_of_gemm_peak"] = r["superposition_gflop_s"] / r["gemm_peak_gflop_s"]
    r["target_cases_per_s"] = 5000
    return r


def bench_cli() -> dict:
    """``elevib simulate ... --json`` from process start to printed JSON."""
    exe = str(Path(PY).with_name("elevib"))
    cmd = [
        exe,
        "simulate",
        "--excitation",
        "stepped",
        "--amplitude-mm",
        "1",
        "--distribution",
        "unilateral",
        "--json",
    ]
    return {"elevib_simulate_s": _wall(cmd, repeat=5)}


def bench_ride() -> dict:
    """``elevib ride``: the safe reader and the analysis of 10 minutes at 1 kHz (one ride of
    1 m/s, 561 m, in the EVA text layout, about 14 MB)."""
    import tempfile

    from elevib.sim.readings import recording, ride
    from elevib.sim.readings.recording import MG

    fs, n = 1000.0, 600_000
    t = np.arange(n) / fs
    rng = np.random.default_rng(0)
    az = np.where((t >= 20) & (t < 21), 1.0, 0.0) - np.where((t >= 581) & (t < 582), 1.0, 0.0)
    cols = [
        0.1 * np.sin(2 * np.pi * 1.7 * t) + 0.003 * rng.standard_normal(n),
        0.05 * np.sin(2 * np.pi * 3.1 * t) + 0.003 * rng.standard_normal(n),
        az + 0.003 * rng.standard_normal(n),
    ]
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "ride.txt"
        with path.open("w") as fh:
            fh.write("EVA\n1000\n")
            np.savetxt(fh, np.column_stack(cols) / MG, fmt="%.4f")
        size = path.stat().st_size
        read_s = _best(lambda: recording.read(path), repeat=3)
        rec = recording.read(path)
    analyse_s = _best(lambda: ride.analyse(rec), repeat=3)
    return {
        "samples": n,
        "file_mb": size / 1e6,
        "read_s": read_s,
        "read_mb_per_s": size / 1e6 / read_s,
        "analyse_s": analyse_s,
    }


#: What ``make report`` builds for the Table 1 car (``rm -rf build`` but for these only: the
#: course, exports, studies and bench results elsewhere in build/ stay): the report folder and its
#: stamps, the audit tables, the derived model and document, the caches (derivation, Jinja).
REPORT_BUILDS = (
    "build/report",
    "build/report.params",
    "build/report.rails",
    "build/tables",
    "build/cache",
    "build/derivation.json",
    "build/model.json",
)


def _clean_report_build() -> None:
    for rel in REPORT_BUILDS:
        path = ROOT / rel
        if path.is_dir():
            shutil.rmtree(path)
        else:
            path.unlink(missing_ok=True)


def _make_report(jobs: int) -> tuple[float, float]:
    """Wall and CPU time (user + system of every process make starts) of ``make -jN report``."""
    import resource

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(
        ["make", "-s", f"-j{jobs}", "report"], cwd=ROOT, check=True, stdout=subprocess.DEVNULL
    )
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def bench_report() -> dict:
    """A clean ``make report`` (everything it builds removed first, :data:`REPORT_BUILDS`; the
    environment ``.venv`` present) at ``-j1`` and ``-j2``, and a rerun with nothing changed."""
    _clean_report_build()
    clean, clean_cpu = _make_report(1)
    rerun, _ = _make_report(2)
    _clean_report_build()
    parallel, parallel_cpu = _make_report(2)
    return {
        "clean_make_report_s": clean,
        "clean_make_report_cpu_s": clean_cpu,
        "rerun_nothing_changed_s": rerun,
        "clean_make_j2_report_s": parallel,
        "clean_make_j2_report_cpu_s": parallel_cpu,
        "target_j1_s": 15.0,
        "target_j2_s": 10.0,
    }


def _cpu_best(f, repeat: int = 3) -> float:
    """Best CPU time (``time.process_time``, this process only) of ``repeat`` calls."""
    best = float("inf")
    for _ in range(repeat):
        c0 = time.process_time()
        f()
        best = min(best, time.process_time() - c0)
    return best


def _target_cpu(name: str, repeat: int = 3) -> tuple[float, float]:
    """``(CPU, wall)`` [s], best of ``repeat``, of ``run_target(name)`` (Table 1) in a process
    forked from this one after the data step's imports, as ``make report`` runs it; CPU of that
    process and the workers it forks (``getrusage``), one BLAS thread (the Makefile's)."""
    import resource
    import tempfile

    from elevib.reports.data import compute
    from elevib.sim.cases.run import Settings
    from elevib.sim.model.params import load_parameters

    compute._preload(list(compute.TARGETS))  # what the data step imports before it forks
    params = load_parameters(None)
    best = (float("inf"), float("inf"))
    for _ in range(repeat):
        with tempfile.TemporaryDirectory() as out:
            recv, send = os.pipe()
            pid = os.fork()
            if pid == 0:  # pragma: no cover - the child
                code = 1
                try:
                    w0 = time.perf_counter()
                    compute.run_target(name, params, Settings(), Path(out))
                    wall = time.perf_counter() - w0
                    cpu = sum(
                        ru.ru_utime + ru.ru_stime
                        for ru in map(
                            resource.getrusage, (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)
                        )
                    )
                    os.write(send, f"{cpu} {wall}".encode())
                    code = 0
                finally:
                    os._exit(code)
            os.close(send)
            with os.fdopen(recv) as fh:
                text = fh.read()
            _, status = os.waitpid(pid, 0)
            if status or not text:
                raise RuntimeError(f"run_target({name!r}) failed in the forked process")
            cpu, wall = map(float, text.split())
            best = min(best, (cpu, wall))
    return best


def bench_hertz() -> dict:
    """The Hertz model with lift-off, 20 s at 1 kHz from rest, unilateral, Table 1.

    Single responses (the default, stacked engine, :mod:`sim.contact.contact_stepper`), CPU time of
    one core (``process_time``; the scipy calls are single threaded): the worst case of Fig. 10's
    range (pulsed, H = 3.5 mm, about 40 lift-offs), the stepped H = 2 mm case, and the slowest
    of all the (rail, amplitude) cases of Fig. 10; the reference engine (``"lsoda"``) and a
    ``solve_ivp`` DOP853 baseline with event location at every step (the same equations,
    rtol 1e-8) on the stepped case.  Then the nonlinear curves of Fig. 10 (4 rails x the
    amplitudes drawn, plus the small-amplitude check and the limit amplitudes) as the
    ``nonlinear`` target runs them, on make's ``-j`` processes: wall and CPU time (children
    included); and the whole ``nonlinear`` target of the report's data step
    (:func:`_target_cpu`)."""
    from elevib.reports.data.compute_contact import NL_AMPLITUDES_MM, curves
    from elevib.sim.cases.run import EXCITATIONS, Settings
    from elevib.sim.contact import hertz as hz
    from elevib.sim.contact import nonlinear
    from elevib.sim.engines.solver import time_grid
    from elevib.sim.model.params import load_parameters

    p = load_parameters(None)
    sysm = hz.HertzSystem.from_parameters(p)
    t = time_grid(20.0, 1000.0)

    def rail(ex: str, h_mm: float) -> hz.Rail:
        return hz.Rail.build(p, ex, "unilateral", h_mm * 1e-3, 20.0)

    worst, stepped = rail("pulsed", 3.5), rail("stepped", 2.0)
    out: dict = {
        "pulsed_3p5mm_cpu_s": _cpu_best(lambda: nonlinear.simulate(sysm, worst, t)),
        "pulsed_3p5mm_liftoffs": sum(nonlinear.simulate(sysm, worst, t).liftoff_count()),
        "stepped_2mm_cpu_s": _cpu_best(lambda: nonlinear.simulate(sysm, stepped, t)),
        "stepped_2mm_s": _best(lambda: nonlinear.simulate(sysm, stepped, t), repeat=3),
        "pulsed_3p5mm_reference_cpu_s": _cpu_best(
            lambda: nonlinear.simulate(sysm, worst, t, backend="lsoda"), repeat=1
        ),
    }
    base = _best(
        lambda: nonlinear.simulate(sysm, stepped, t, backend="solve_ivp", rtol=1e-8), repeat=1
    )
    out["solve_ivp_dop853_baseline_s"] = base
    out["speedup_vs_solve_ivp"] = base / out["stepped_2mm_s"]
    slowest = (0.0, "")
    for ex in EXCITATIONS:
        for a in NL_AMPLITUDES_MM:
            r = rail(ex, a)
            c = _cpu_best(lambda r=r: nonlinear.simulate(sysm, r, t), repeat=1)
            slowest = max(slowest, (c, f"{ex} {a:g} mm"))
    out["slowest_single_cpu_s"], out["slowest_single_case"] = slowest
    t0, k0 = time.perf_counter(), os.times()
    curves(p, Settings())
    out["fig10_curves_s"] = time.perf_counter() - t0
    k1 = os.times()
    out["fig10_curves_cpu_s"] = sum(
        getattr(k1, f) - getattr(k0, f) for f in ("user", "system", "children_user")
    )
    out["fig10_responses"] = len(EXCITATIONS) * (len(NL_AMPLITUDES_MM) + 1)  # + SMALL_MM
    out["nonlinear_target_cpu_s"], out["nonlinear_target_s"] = _target_cpu("nonlinear")
    return out


def _rounds(variants: dict, rounds: int = 25, number: int = 3) -> dict[str, float]:
    """Each variant's best time [s] a call: in each of ``rounds`` rounds every variant in turn
    runs ``number`` calls in a row; the minimum over the rounds of their mean.  The variants are
    timed side by side, so a change in the machine's load between them moves all of them."""
    best = dict.fromkeys(variants, float("inf"))
    for _ in range(rounds):
        for name, f in variants.items():
            t0 = time.perf_counter()
            for _ in range(number):
                f()
            best[name] = min(best[name], (time.perf_counter() - t0) / number)
    return best


def bench_public_call() -> dict:
    """``elevib.sim.response`` with nothing prebuilt against its engine and python-control.

    The same 20 s case at 1 kHz (stepped rail, unilateral, Table 1, ``a_h``) three ways, side by
    side in this process: the engine alone, the public call, and python-control's
    ``forced_response`` on the same state space and inputs (when the ``control`` extra is
    installed).  Aim: the public call within 1.5x of its engine, for both recurrences, and at
    least 25x faster than ``forced_response``.

    *The engine for the same case* is :func:`sim.engines.solver.simulate` given everything the
    case needs prebuilt (the system with its modal form, the sampled rails, the start state) and
    asked for what the public call returns: the same outputs and, as the public call's default
    (``final_state=True``), the last state (``engine_final``): ``public_cold_over_engine_*`` and
    ``public_over_engine_*`` are over ``engine_final``.  ``engine`` is the engine without the
    last state, the pair of the public call with ``final_state=False``
    (``public_cold_nofinal_over_engine_*``).

    The public call keeps the last systems and sampled rails it built
    (:func:`sim.cases.run.clear_case_caches`), so a loop over cases that share the elevator or
    the rails builds them once (``public``); ``public_cold`` and ``public_cold_nofinal`` empty
    those caches before every call: the first call of a case, which builds the system, its
    modes, the rails and their samples.  All variants are timed in interleaved rounds
    (:func:`_rounds`).
    """
    from elevib.sim import Settings, load_parameters, response
    from elevib.sim.cases.run import case_inputs, case_system, clear_case_caches, initial_state
    from elevib.sim.engines.solver import simulate, time_grid

    p, s = load_parameters(), Settings()
    case = (p, "stepped", "unilateral", 1e-3)
    sys_ = case_system(p, s)
    u, sampled = case_inputs(*case, s)
    t = time_grid(s.duration, s.fs)
    x0 = initial_state(sys_, u, p, "stepped", s)
    row = sys_.output_index("a_h")

    def cold(**kw):  # nothing kept from an earlier call: system, modes, rails built
        clear_case_caches()
        return response(*case, s, **kw)

    variants = {}
    for m in ("lapack", "lfilter"):
        variants |= {
            f"engine_{m}": lambda m=m: simulate(
                sys_, sampled, t, x0=x0, outputs="a_h", final_state=False, method=m
            ),
            f"engine_final_{m}": lambda m=m: simulate(
                sys_, sampled, t, x0=x0, outputs="a_h", method=m
            ),
            f"public_{m}": lambda m=m: response(*case, s, method=m),
            f"public_cold_{m}": lambda m=m: cold(method=m),
            f"public_cold_nofinal_{m}": lambda m=m: cold(method=m, final_state=False),
        }
    out = {f"{k}_s": v for k, v in _rounds(variants, rounds=40).items()}
    for m in ("lapack", "lfilter"):
        for key in ("public", "public_cold"):
            out[f"{key}_over_engine_{m}"] = out[f"{key}_{m}_s"] / out[f"engine_final_{m}_s"]
        out[f"public_cold_nofinal_over_engine_{m}"] = (
            out[f"public_cold_nofinal_{m}_s"] / out[f"engine_{m}_s"]
        )
    try:
        import control
    except ImportError:
        return out
    ss = control.ss(sys_.A, sys_.B, sys_.C[row], sys_.D[row])

    def with_control():
        return control.forced_response(ss, T=t, U=sampled.plus).outputs

    # The values on the cabin displacement x (no feed-through of u or u', which a control
    # StateSpace cannot hold): control interpolates the samples linearly, elevib takes each
    # rail jump at its instant, so they differ only next to the jumps.
    ix = sys_.output_index("x")
    y = control.forced_response(
        control.ss(sys_.A, sys_.B, sys_.C[ix], sys_.D[ix]), T=t, U=sampled.plus
    )
    ref = response(*case, s, outputs="x")["x"]
    y = np.atleast_2d(y.outputs)[0]
    out["control_forced_response_s"] = _best(with_control, repeat=5)
    out["control_max_difference_rel_x"] = float(np.max(np.abs(y - ref)) / np.max(np.abs(ref)))
    # against the public call with nothing kept (the call a python-control user would replace),
    # and with its system and rails kept from an earlier call
    out["control_over_public"] = out["control_forced_response_s"] / out["public_cold_lapack_s"]
    out["control_over_public_kept"] = out["control_forced_response_s"] / out["public_lapack_s"]
    return out


TARGETS = {
    "derivation": (bench_derivation, 2.0),
    "hertz": (bench_hertz, 0.5),
    "solvers": (bench_solvers, None),
    "public": (bench_public_call, None),
    "sweeps": (bench_sweeps, 0.3),
    "batch": (bench_batch, None),
    "cli": (bench_cli, 0.5),
    "ride": (bench_ride, None),
    "report": (bench_report, None),
}


def main(argv: list[str] | None = None) -> int:
    """Run the benchmarks; ``--only NAME`` runs one."""
    if not (ROOT / "Makefile").is_file():
        print("elevib bench: run it from the repository root (make bench)", file=sys.stderr)
        return 2
    from elevib.reports.io import write_json
    from elevib.reports.tools.bench_table import print_table
    from elevib.sim import allocator as _alloc

    _alloc.tune()
    ap = argparse.ArgumentParser(prog="python -m elevib.reports.tools.bench", description=__doc__)
    ap.add_argument("--only", choices=sorted(TARGETS), action="append")
    args = ap.parse_args(argv)
    results = {}
    for name in args.only or list(TARGETS):
        fn, _ = TARGETS[name]
        results[name] = fn()
        print(f"{name}: {results[name]}", flush=True)
    print_table(results)
    write_json(ROOT / "build" / "bench.json", results)
    return 0


if __name__ == "__main__":
    sys.exit(main())
