"""``make bench``'s summary: every measurement beside its aim, as one Markdown table.

The measurements are :mod:`reports.tools.bench`'s (``build/bench.json``); this only sets them out.
"""

from __future__ import annotations

__all__ = ["print_table"]


def print_table(r: dict) -> None:
    lines = ["", "| measurement | value | aim |", "|---|---|---|"]
    if "ride" in r:
        w = r["ride"]
        lines.append(
            f"| elevib ride, 10 min @ 1 kHz ({w['file_mb']:.0f} MB EVA text) | read "
            f"{w['read_s']:.2f} s ({w['read_mb_per_s']:.0f} MB/s), analysis {w['analyse_s']:.2f} s "
            "| |"
        )
    if "derivation" in r:
        d = r["derivation"]["derivation_and_audit_cold_s"]
        lines.append(f"| derivation + audit, cold | {d:.2f} s | < 2 s |")
    if "solvers" in r:
        s = r["solvers"]
        for k in ("elevib_lapack", "elevib_lfilter", "scipy_lsim", "scipy_solve_ivp_RK45"):
            lines.append(
                f"| 20 s @ 1 kHz, {k} | {s[k]['time_s'] * 1e3:.1f} ms, error "
                f"{s[k]['max_error_rel']:.1e} | |"
            )
        lines.append(f"| speed-up vs lsim | {s['speedup_vs_lsim']:.1f}x | >= 5x |")
        lines.append(f"| speed-up vs solve_ivp RK45 | {s['speedup_vs_solve_ivp']:.0f}x | >= 100x |")
    if "public" in r:
        c = r["public"]
        for e in ("lapack", "lfilter"):
            lines.append(
                f"| elevib.sim.response, nothing kept ({e}) | "
                f"{c[f'public_cold_{e}_s'] * 1e3:.2f} ms = "
                f"{c[f'public_cold_over_engine_{e}']:.2f}x its engine asked for the same outputs "
                f"and the last state ({c[f'engine_final_{e}_s'] * 1e3:.2f} ms) | <= 1.5x |"
            )
            lines.append(
                f"| the same, final_state=False ({e}) | "
                f"{c[f'public_cold_nofinal_{e}_s'] * 1e3:.2f} ms = "
                f"{c[f'public_cold_nofinal_over_engine_{e}']:.2f}x the engine without it "
                f"({c[f'engine_{e}_s'] * 1e3:.2f} ms) | |"
            )
            lines.append(
                f"| elevib.sim.response, the same case again ({e}) | "
                f"{c[f'public_{e}_s'] * 1e3:.2f} ms = {c[f'public_over_engine_{e}']:.2f}x its "
                "engine | |"
            )
        if "control_over_public" in c:
            lines.append(
                f"| python-control forced_response, same case | "
                f"{c['control_forced_response_s'] * 1e3:.1f} ms: the public call (nothing kept) is "
                f"{c['control_over_public']:.0f}x faster "
                f"({c['control_over_public_kept']:.0f}x with its system and rails kept; "
                "x differs by "
                f"{c['control_max_difference_rel_x']:.1e}) | >= 25x |"
            )
    if "sweeps" in r:
        w = r["sweeps"]
        lines.append(
            f"| sweeps of Figs. 10-14 ({w['responses']} responses) | {w['time_s']:.2f} s wall, "
            f"{w['cpu_s']:.2f} s CPU ({w['per_response_ms']:.2f} ms each; "
            f"{w['block_flops_per_response'] / 1e6:.1f} Mflop by the block products) "
            f"| <= {w['target_s']} s |"
        )
        per = ", ".join(f"{k} {v * 1e3:.0f} ms" for k, v in w.get("per_sweep_cpu_s", {}).items())
        lines.append(f"| sweeps' CPU by variable (best of 3 runs each) | {per} | |")
    if "batch" in r:
        b = r["batch"]
        lines.append(
            f"| study engine (superposition, K = {b['basis_size']}), 20 s @ 1 kHz, one core | "
            f"{b['superposition_cases_per_s']:.0f} cases/s "
            f"({b['superposition_cases_per_cpu_s']:.0f} per CPU-s); "
            f"{b['superposition_flops_per_case'] / 1e6:.2f} Mflop a case = "
            f"{b['superposition_gflop_s']:.1f} Gflop/s, "
            f"{100 * b['superposition_fraction_of_gemm_peak']:.0f} % of the one-core GEMM rate "
            f"{b['gemm_peak_gflop_s']:.1f} Gflop/s | >= 5000 cases/s |"
        )
        lines.append(
            f"| batched recurrences ({b['recurrence_modes']} modes), distinct rails | "
            f"{b['recurrence_cases_per_s']:.0f} cases/s "
            f"({b['recurrence_flops_per_case'] / 1e6:.2f} Mflop a case); single-case solver "
            f"{b['single_case_solver_cases_per_s']:.0f} cases/s | |"
        )
        lines.append(
            f"| map engine (block engine, a stepped rail), {b['map_cases']} cases, one "
            f"core | k2 x c2: {b['map_k2_c2_cases_per_s']:.0f} cases/s "
            f"({b['map_k2_c2_cases_per_cpu_s']:.0f} per CPU-s, {b['map_gflop_s']:.1f} Gflop/s of "
            f"{b['block_flops_per_case'] / 1e6:.1f} Mflop a case by the block products, counted "
            f"as general blocks); k2 x spacing "
            f"(a rail a spacing): {b['map_k2_spacing_cases_per_s']:.0f} cases/s | |"
        )
    if "hertz" in r:
        h = r["hertz"]
        lines.append(
            f"| Hertz, one 20 s response, worst (pulsed 3.5 mm, {h['pulsed_3p5mm_liftoffs']} "
            f"lift-offs), one core | {h['pulsed_3p5mm_cpu_s']:.2f} s CPU (reference engine "
            f"{h['pulsed_3p5mm_reference_cpu_s']:.2f} s) | <= 0.5 s |"
        )
        lines.append(
            f"| Hertz, one 20 s response, stepped 2 mm | {h['stepped_2mm_cpu_s']:.2f} s CPU, "
            f"{h['stepped_2mm_s']:.2f} s wall ({h['speedup_vs_solve_ivp']:.1f}x solve_ivp "
            f"DOP853); slowest of Fig. 10: {h['slowest_single_case']} "
            f"{h['slowest_single_cpu_s']:.2f} s CPU | <= 0.5 s |"
        )
        lines.append(
            f"| Hertz, Fig. 10 curves ({h['fig10_responses']} responses + limits, make's -j, "
            f"CPU {h['fig10_curves_cpu_s']:.1f} s) | {h['fig10_curves_s']:.1f} s | <= 30 s |"
        )
        lines.append(
            f"| report data target `nonlinear`, forked as make runs it (make's -j) | "
            f"{h['nonlinear_target_cpu_s']:.2f} s CPU, {h['nonlinear_target_s']:.2f} s wall | "
            "<= 2.0 s CPU at -j1 |"
        )
    if "cli" in r:
        c = r["cli"]["elevib_simulate_s"]
        lines.append(f"| elevib simulate --json | {c:.2f} s | < 0.5 s |")
    if "report" in r:
        m = r["report"]
        for key, flag in (("clean_make_report", "-j1"), ("clean_make_j2_report", "-j2")):
            lines.append(
                f"| clean make {flag} report (CPU {m[key + '_cpu_s']:.1f} s) | "
                f"{m[key + '_s']:.1f} s | <= {m['target_' + flag[1:] + '_s']:g} s |"
            )
        lines.append(f"| rerun, nothing changed | {m['rerun_nothing_changed_s']:.2f} s | < 2 s |")
    print("\n".join(lines))
