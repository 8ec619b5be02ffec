"""Memory and work budgets (issue 25: F1, F11, F12, F14, F17): one estimate before any
allocation, refused in one line or worked in bounded chunks, with the same numbers.

Memory bounds are asserted on real processes: a subprocess under ``RLIMIT_AS`` (the command
must finish inside it), or a subprocess's peak allocation (``tracemalloc``) against the
estimate.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from elevib.sim import limits
from elevib.sim.cases.run import Settings
from elevib.sim.limits import LimitError
from elevib.sim.model.params import load_parameters

ROOT = Path(__file__).resolve().parents[1]
#: Address space a command may use in the tests: the 1 GiB budget plus the interpreter, numpy,
#: scipy and matplotlib (VmPeak about 0.4 GB) and slack.
AS_LIMIT = 2_600_000_000


def run_limited(args: list[str], limit: int = AS_LIMIT, timeout: float = 240, cwd=ROOT):
    """``elevib ARGS`` in a subprocess whose address space is limited to ``limit`` bytes."""
    code = textwrap.dedent(
        f"""
        import resource, sys
        resource.setrlimit(resource.RLIMIT_AS, ({limit}, {limit}))
        from elevib.reports.cli.main import main
        sys.argv = ["elevib", *{args!r}]
        sys.exit(main())
        """
    )
    return subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=timeout, cwd=cwd
    )


def peak_alloc(code: str, timeout: float = 240) -> int:
    """Peak bytes allocated (numpy arrays included: numpy reports to ``tracemalloc``) while
    ``code`` runs in a fresh subprocess, after the imports."""
    wrapper = (
        textwrap.dedent(
            """
        import tracemalloc
        import numpy, scipy.signal, scipy.integrate
        import elevib.sim.studies.study, elevib.sim.studies.maps
        tracemalloc.start()
        """
        )
        + textwrap.dedent(code)
        + textwrap.dedent(
            """
        print(tracemalloc.get_traced_memory()[1])
        """
        )
    )
    out = subprocess.run(
        [sys.executable, "-c", wrapper], capture_output=True, text=True, timeout=timeout, check=True
    )
    return int(out.stdout.strip().splitlines()[-1])


# ---- the one check ---------------------------------------------------------------------------


@given(need=st.floats(0, 1e13), budget=st.integers(1, 1 << 40))
def test_check_memory_refuses_exactly_above_the_budget(need, budget):
    if need <= budget:
        assert limits.check_memory(need, "x", budget=budget) == need
    else:
        with pytest.raises(LimitError) as e:
            limits.check_memory(need, "a thing", "do less", budget=budget)
        msg = str(e.value)
        assert "\n" not in msg and msg.startswith("a thing needs about ")
        assert f"at most {budget / 2**20:.0f} MiB (do less)" in msg


def test_check_budget_of_a_case_goes_through_the_one_check(monkeypatch):
    from elevib.sim.cases import run

    seen = []
    real = limits.check_memory
    monkeypatch.setattr(limits, "check_memory", lambda *a, **k: seen.append(a) or real(*a, **k))
    est = run.check_budget(load_parameters(), "stepped", Settings())
    assert seen and seen[0][0] == est["bytes"]


# ---- the tolerance study (F1, F14) -----------------------------------------------------------


@pytest.mark.parametrize(
    "args",
    [
        ["--fs", "2e5"],  # F1: 4e6 samples, 24 GB before
        ["--duration", "600"],  # F1: 2404 basis responses x 6e5 samples
        ["--fs", "4e4", "--duration", "100"],  # a hidden variant
    ],
)
def test_a_study_beyond_the_budget_is_refused_before_any_allocation(tmp_path, args):
    out = tmp_path / "st"
    r = run_limited(
        ["study", "tolerance", "--cases", "10", "--workers", "1", "--out", str(out), *args],
        timeout=120,
    )
    assert r.returncode == 2, r.stderr
    line = r.stderr.strip()
    assert "\n" not in line and "needs about" in line and "at most 1024 MiB" in line, line
    assert not (out / "batches").exists() or not any((out / "batches").iterdir())


def _study(fs=1000.0, duration=20.0, cases=300, batch=300, weighting="none", **spec):
    from elevib.sim.studies.study import RailSpec, Study, Tolerance

    s = Settings(fs=fs, duration=duration, weighting=weighting)
    rs = RailSpec(**{k: Tolerance(v) for k, v in spec.items()})
    return Study(load_parameters(), s, rs, cases, 0, batch)


@pytest.mark.parametrize("fs,duration", [(5000.0, 20.0), (1000.0, 60.0)])
def test_the_study_estimate_bounds_the_memory_a_batch_takes(fs, duration):
    from elevib.sim.studies.study import study_memory

    est = study_memory(_study(fs, duration))["bytes"]
    used = peak_alloc(
        f"""
        from elevib.sim.model.params import load_parameters
        from elevib.sim.cases.run import Settings
        from elevib.sim.studies.study import RailSpec, Study, run_batch
        s = Settings(fs={fs}, duration={duration})
        run_batch(Study(load_parameters(), s, RailSpec(), 300, 0, 300), 0)
        """
    )
    # an upper bound, and not a wild one (it decides what is refused)
    assert used <= est <= 3 * used + 50e6, (used, est)


def test_the_basis_built_in_chunks_is_the_basis_of_all_inputs_at_once():
    from elevib.sim.cases.run import case_system, initial_state
    from elevib.sim.engines.batch import Basis
    from elevib.sim.engines.solver import sample_input, time_grid
    from elevib.sim.rails.survey import survey_inputs
    from elevib.sim.studies.study import _unit_rails, study_basis

    study = _study(duration=4.0, cases=3, batch=3)
    p, s = study.params, study.settings
    t = time_grid(s.duration, s.fs)
    system = case_system(p, s)
    inputs, x0 = [], []
    for rails in _unit_rails(study, study.joints()):
        u = survey_inputs(rails, p, s.duration, s.fs)
        inputs.append(sample_input(u, t))
        x0.append(initial_state(system, u, p, "stepped", s))
    ref = Basis.build(system, inputs, t, x0=np.array(x0)).y
    assert np.array_equal(study_basis(study).y, ref)


@settings(max_examples=30, deadline=None)
@given(
    chunk=st.integers(1, 900),
    dist=st.sampled_from(["uniform", "normal"]),
    kink=st.sampled_from([0.0, 1e-3]),
    batch=st.integers(1, 700),
    b=st.integers(0, 2),
)
def test_coefficients_drawn_in_chunks_are_the_batch_drawn_at_once(chunk, dist, kink, batch, b):
    from elevib.sim.studies.study import (
        RailSpec,
        Study,
        Tolerance,
        coefficient_chunks,
        random_coefficients,
    )

    spec = RailSpec(step=Tolerance(5e-4, dist), kink=Tolerance(kink, dist))
    study = Study(load_parameters(), Settings(duration=4.0), spec, 2000, 7, batch)
    got = np.concatenate(list(coefficient_chunks(study, b, chunk)))
    assert np.array_equal(got, random_coefficients(study, b))


def test_a_batch_larger_than_a_chunk_gives_the_same_metrics(monkeypatch):
    from elevib.sim.engines import superposition as sp
    from elevib.sim.studies import study as sm

    study = _study(duration=4.0, cases=600, batch=600, kink=1e-3)
    ref = sm.run_batch(study, 0)
    # coefficient chunks that are whole reduce chunks: the same products, the same bits
    monkeypatch.setattr(sm, "COEFF_CHUNK", 2 * sp.REDUCE_CHUNK)
    assert np.array_equal(sm.run_batch(study, 0), ref)
    # any other partition: the same numbers to round-off (BLAS blocks rows by their count)
    monkeypatch.setattr(sm, "COEFF_CHUNK", 64)
    monkeypatch.setattr(sp, "REDUCE_BYTES", 8 * 4001 * 5)  # 5 rows at a time
    np.testing.assert_allclose(sm.run_batch(study, 0), ref, rtol=1e-12, atol=0)


def test_workers_are_capped_by_batches_cores_and_memory(monkeypatch):
    import os

    from elevib.sim.studies import study as sm
    from elevib.sim.studies.runs import workers as _processes

    study = _study(cases=10, batch=2000)
    said = []
    n = _processes(study, "dask", 1000, study.n_batches, said.append)
    assert n == 1 and said and "instead of 1000" in said[0]
    many = _study(cases=100_000, batch=1000)
    assert _processes(many, "local", 1000, 100, None) <= (os.cpu_count() or 1)
    per = sm.study_memory(many)["bytes"]
    monkeypatch.setattr(limits, "MEMORY_BUDGET", int(2.5 * per))
    assert _processes(many, "local", 64, 100, None) == min(2, os.cpu_count() or 1)
    assert _processes(many, "tcp://somewhere:1", None, 100, None) is None


# ---- allowable chart (F11) -------------------------------------------------------------------


def test_allowable_beyond_the_work_or_speed_budget_is_refused_up_front(tmp_path):
    r = run_limited(
        ["study", "allowable", "--speeds", "2", "--cases", "10000000", "--out", str(tmp_path)],
        timeout=60,
    )
    assert r.returncode == 2 and "flops" in r.stderr and "at most" in r.stderr, r.stderr
    speeds = ",".join(f"{1 + i / 1000:g}" for i in range(5000))
    r = run_limited(["study", "allowable", "--speeds", speeds, "--cases", "10"], timeout=60)
    assert r.returncode == 2 and "5000 speeds: at most" in r.stderr, r.stderr[:300]


# ---- design maps (F11) -----------------------------------------------------------------------


def test_a_map_in_chunks_equals_the_map_at_once(monkeypatch):
    from elevib.sim.cases import plan
    from elevib.sim.studies import maps

    s = Settings(duration=4.0)
    args = ("velocity", np.linspace(1, 5, 6), "spacing", np.linspace(3.2, 5, 5))
    ref = maps.design_map(*args, settings=s).z
    built = []
    real = plan.case_inputs
    monkeypatch.setattr(plan, "case_inputs", lambda *a, **k: built.append(a) or real(*a, **k))
    monkeypatch.setattr(maps, "MAP_RAIL_BYTES", 3)  # one rail a chunk
    got = maps.design_map(*args, settings=s).z
    # the same numbers to round-off (the engine's products are blocked by the case count)
    np.testing.assert_allclose(got, ref, rtol=1e-12, atol=0)
    assert len(built) == 6 * 5 + 1  # each rail built once, and the first once more to size it
    ks = maps.design_map("k2", [60, 90, 150], "c2", [500, 1000], settings=s).z
    monkeypatch.setattr(maps, "MAP_RAIL_BYTES", limits.MEMORY_BUDGET // 4)
    assert np.array_equal(maps.design_map("k2", [60, 90, 150], "c2", [500, 1000], settings=s).z, ks)


def test_a_large_velocity_by_spacing_map_runs_inside_the_budget(tmp_path):
    # 40 x 40 points, each its own rail: about 3.3 GB before (the rails of every point held)
    r = run_limited(
        ["-q", "study", "map", "--x", "velocity", "--y", "spacing", "--x-points", "40",
         "--y-points", "40", "--out", str(tmp_path / "m")],
        timeout=300,
    )  # fmt: skip
    assert r.returncode == 0, r.stderr
    z = json.loads((tmp_path / "m" / "map.json").read_text())["metric_m_s2"]
    assert np.all(np.isfinite(np.array(z, dtype=float))) and np.array(z).size == 1600


# ---- PSD rails (F17) -------------------------------------------------------------------------


def _psd_file(tmp_path, lo, hi):
    f = tmp_path / "psd.csv"
    f.write_text(f"wavenumber_cycles_per_m,psd_mm2_per_cycle_per_m\n{lo},1\n{hi},1\n")
    return f


def test_a_psd_grid_beyond_the_budget_is_refused_naming_the_grid(tmp_path):
    r = run_limited(
        ["study", "tolerance", "--cases", "20", "--workers", "1", "--out", str(tmp_path / "s"),
         "--psd", str(_psd_file(tmp_path, 1e-9, 1e9))],
        timeout=60,
    )  # fmt: skip
    assert r.returncode == 2 and "PSD rails of 4e+11 points" in r.stderr, r.stderr
    assert "longest wavelength 1e+09 m" in r.stderr


def test_a_psd_rail_of_a_rails_table_is_checked_before_it_is_made(tmp_path):
    from elevib.sim.rails.psd import psd_profile, read_psd

    table = read_psd(_psd_file(tmp_path, 1e-9, 1e9), "psd")
    with pytest.raises(LimitError, match="grid points .* needs about"):
        psd_profile(table, 100.0, 1)
    small = read_psd(_psd_file(tmp_path, 0.01, 10), "psd")
    assert np.all(np.isfinite(psd_profile(small, 10.0, 1).values))


def test_psd_chunks_do_not_change_the_numbers(tmp_path, monkeypatch):
    from elevib.sim.rails.psd import read_psd
    from elevib.sim.studies import study as sm

    table = read_psd(_psd_file(tmp_path, 0.05, 5), "psd")
    st_ = sm.Study(load_parameters(), Settings(duration=2.0), sm.RailSpec(psd=table), 9, 1, 9)
    ref = sm.run_batch(st_, 0)
    monkeypatch.setattr(sm, "psd_chunk", lambda study: 2)
    assert np.array_equal(sm.run_batch(st_, 0), ref)


def test_a_slow_psd_study_prints_its_time_estimate_first(tmp_path, monkeypatch):
    from elevib.reports.pipeline import study_runs as cmd_study
    from elevib.sim.rails.psd import read_psd
    from elevib.sim.studies import study as sm

    table = read_psd(_psd_file(tmp_path, 0.05, 5), "psd")
    st_ = sm.Study(load_parameters(), Settings(duration=2.0), sm.RailSpec(psd=table), 4, 1, 2)
    monkeypatch.setattr(sm, "psd_pilot", lambda study: 100.0)  # a pretend slow machine
    said = []
    summary = cmd_study.run_study(st_, tmp_path / "s", "local", 1, say=said.append)
    assert said and "about 7 min for 4 cases" in said[0], said
    assert summary["engine"]["psd_grid_points"] == sm.psd_grid(st_)["grid_points"]


# ---- Hertz contact (F12) ---------------------------------------------------------------------


def _lsoda_steps(monkeypatch) -> list[int]:
    import scipy.integrate

    steps = [0]
    real = scipy.integrate.odeint

    def counting(*a, **k):
        y, info = real(*a, **k)
        steps[0] += int(info["nst"][-1]) if len(info["nst"]) else 0
        return y, info

    monkeypatch.setattr(scipy.integrate, "odeint", counting)
    return steps


@pytest.mark.parametrize("k2", [None, 2e7])
def test_the_hertz_work_estimate_bounds_the_integrator_steps(monkeypatch, k2):
    from elevib.sim.contact.hertz import work_estimate
    from elevib.sim.contact.nonlinear import case_response

    p = load_parameters()
    p = p if k2 is None else p.replace(k2=k2)
    s = Settings(duration=5.0)
    steps = _lsoda_steps(monkeypatch)
    case_response(p, "stepped", "unilateral", 1e-3, s)
    est = work_estimate(p, s)["steps"]
    assert 0.5 * steps[0] <= est <= 3 * steps[0], (steps[0], est)


@pytest.mark.parametrize(
    "shoe", ["k2 = 1e9", "c1 = 1e7", "k1 = 1e9\nk2 = 1e9", "c1 = 1e9", "k2 = 3e7"]
)
def test_stiff_shoes_are_refused_before_the_hertz_integration(tmp_path, shoe):
    f = tmp_path / "stiff.toml"
    f.write_text(f"[shoe]\n{shoe}\n")
    r = run_limited(["simulate", "--contact", "hertz", "--params", str(f)], timeout=60)
    assert r.returncode == 2 and "integrator steps" in r.stderr and "at most" in r.stderr
    from elevib.reports.data.compute import check_report_parameters
    from elevib.sim.model.params import load_parameters as lp

    with pytest.raises(LimitError, match="integrator steps"):
        check_report_parameters(lp(f))


def test_table1_is_inside_the_report_hertz_budget():
    from elevib.reports.data.compute import check_report_parameters

    check_report_parameters(load_parameters())


@pytest.mark.parametrize(
    "args", [["--amplitude-mm", "70"], ["--amplitude-mm", "100"],
             ["--amplitude-mm", "100", "--excitation", "pulsed"]]
)  # fmt: skip
def test_hertz_inside_the_amplitude_range_has_no_internal_error(args):
    r = run_limited(["simulate", "--contact", "hertz", "--json", *args], timeout=180)
    assert r.returncode == 0, r.stderr
    res = json.loads(r.stdout)
    assert np.isfinite(res["metric"]["value_m_s2"]) and res["metric"]["value_m_s2"] > 0
    assert "internal error" not in r.stderr
