"""Section 8's readings: Fig. 10's limit amplitudes when one or two choices the paper leaves open
change (how the run starts, where on the cabin, which metric and weighting, which rail period).

Each reading is held against its own GB/T 10058 limit (:func:`sim.readings.metrics.gbt10058_limit`).
"""

from __future__ import annotations

import warnings

import numpy as np

from elevib.reports.data.sweep_ranges import DISTRIBUTION, H_REF
from elevib.sim.cases.plan import Rail, case_batch_responses, plan_cases
from elevib.sim.cases.run import (
    EXCITATIONS,
    ResolutionWarning,
    Settings,
    case_system,
    check_case,
    metric,
    resolution_check,
    samples,
)
from elevib.sim.model.params import Parameters
from elevib.sim.readings import weighting as wt
from elevib.sim.readings.metrics import gbt10058_limit

#: Each hypothesis: an id, a label, and what it changes (settings, parameters or distribution).
HYPOTHESES: tuple[dict, ...] = (
    {
        "id": "baseline",
        "label": "our defaults (rest, centroid, literal max-min, 20 s)",
        "settings": {},
    },
    {
        "id": "parallel",
        "label": "parallel instead of unilateral distribution",
        "settings": {},
        "distribution": "parallel",
    },
    {
        "id": "floor",
        "label": "acceleration on the floor (h = -l2, bottom-shoe level)",
        "settings": {"height": "-l2"},
    },
    {
        "id": "roof",
        "label": "acceleration at the top-shoe level (h = +l1)",
        "settings": {"height": "+l1"},
    },
    {
        "id": "iso_max",
        "label": "ISO 18738-1 max peak-to-peak of adjacent peaks, Wd-weighted",
        "settings": {"metric": "iso_max", "weighting": "wd"},
    },
    {
        "id": "a95",
        "label": "ISO 18738-1 A95 peak-to-peak, Wd-weighted, against the A95 limit",
        "settings": {"metric": "a95", "weighting": "wd"},
    },
    {"id": "wd", "label": "ISO 2631-1 Wd weighting, then max-min", "settings": {"weighting": "wd"}},
    {
        "id": "periodic",
        "label": "periodic steady state (no start-up transient)",
        "settings": {"initial_state": "periodic"},
    },
    {
        "id": "static",
        "label": "static equilibrium at t = 0",
        "settings": {"initial_state": "static"},
    },
    {"id": "skip_transient", "label": "first 10 s discarded", "settings": {"skip": 10.0}},
    {"id": "short_record", "label": "10 s record", "settings": {"duration": 10.0}},
    {"id": "long_record", "label": "40 s record", "settings": {"duration": 40.0}},
    {"id": "bottom_leads", "label": "bottom shoes lead (top lags)", "settings": {"lead": "bottom"}},
    {
        "id": "period_dl",
        "label": "every rail period = delta_l (Sec. 3.3's f = v0/delta_l)",
        "settings": {"period": "1*dl"},
    },
    {
        "id": "period_2dl",
        "label": "every rail period = 2 delta_l (Sec. 3.4's phase)",
        "settings": {"period": "2*dl"},
    },
)


def _resolve_settings(changes: dict, p: Parameters, base: Settings) -> Settings:
    res = {}
    for k, v in changes.items():
        if k == "height" and isinstance(v, str):
            v = -p.l2 if v == "-l2" else p.l1
        if k == "period" and isinstance(v, str):
            v = float(v.split("*")[0]) * p.delta_l
        res[k] = v
    return base.replace(**res)


class _Records:
    """The cabin records of many readings, each case simulated once.

    A reading's record depends on the rails (model, distribution, lead, period), the start and
    the rate (its *rail key*), the output height and the duration; the metric, the weighting and
    ``skip`` only read it.  So readings share records: :meth:`run` simulates every (rail key,
    height) asked for by :meth:`need` once, over the longest duration asked for (a shorter
    record is its first samples: the same start, the same rails), the cases of one output
    height and duration together (:func:`sim.cases.plan.case_batch_responses`: the solver's
    discretisation and recurrences, vectorised over the cases); :meth:`value` takes a
    reading's metric, the Wd-weighted records weighted together, each once.
    """

    def __init__(self, p: Parameters) -> None:
        self.p = p
        self.longest: dict[tuple, float] = {}  # (rail key, height) -> duration asked for
        self.y: dict[tuple, np.ndarray] = {}  # (rail key, height) -> record simulated
        self.weighted: dict[tuple, np.ndarray] = {}  # (rail key, height, samples) -> Wd

    @staticmethod
    def _keys(ex: str, dist: str, sh: Settings) -> tuple[tuple, tuple]:
        rail = (ex, dist, sh.initial_state, sh.lead, sh.period, sh.fs)
        return rail, (rail, sh.height)

    def need(self, ex: str, dist: str, sh: Settings) -> None:
        """Ask for the record of one reading (before :meth:`run`)."""
        check_case(ex, dist, H_REF)
        _, case = self._keys(ex, dist, sh)
        have = self.y[case].size if case in self.y else 0
        if samples(sh.duration, sh.fs) > have and sh.duration > self.longest.get(case, 0.0):
            self.longest[case] = sh.duration

    def run(self) -> None:
        """Simulate every record asked for and not yet simulated: one case planner
        (:func:`sim.cases.plan.plan_cases`), a system an output height and a rail a case, its
        own record and start (:class:`sim.cases.plan.Rail`); the planner builds each distinct
        rail and start state once and runs the cases of one height and duration together."""
        todo, self.longest = self.longest, {}
        heights: dict[float, int] = {}
        systems, rails, sys_of = [], [], []
        for (rail, height), duration in todo.items():
            ex, dist, state, lead, period, fs = rail
            sh = Settings(duration, fs, state, height, lead=lead, period=period)
            if height not in heights:
                heights[height] = len(systems)
                systems.append(case_system(self.p, sh))
                for msg in resolution_check(systems[-1], fs):
                    warnings.warn(msg, ResolutionWarning, stacklevel=2)
            sys_of.append(heights[height])
            rails.append(Rail(self.p, ex, H_REF, dist, sh))
        plan = plan_cases(systems, rails, sys_of, range(len(rails)))
        self.y.update(zip(todo, case_batch_responses(plan), strict=True))

    def record(self, ex: str, dist: str, sh: Settings) -> np.ndarray:
        """The cabin acceleration of a reading (simulated by :meth:`run`)."""
        _, case = self._keys(ex, dist, sh)
        return self.y[case][: samples(sh.duration, sh.fs)]

    def weigh(self, readings: list[tuple[str, str, Settings]]) -> None:
        """Wd-weight, together, the records of the readings that ask for it (each once)."""
        todo: dict[tuple, np.ndarray] = {}
        for ex, dist, sh in readings:
            if sh.weighting == "wd":
                rec = self.record(ex, dist, sh)
                key = (*self._keys(ex, dist, sh)[1], rec.size)
                if key not in self.weighted:
                    todo[key] = rec
        by_shape: dict[tuple, list[tuple]] = {}
        for key, rec in todo.items():
            by_shape.setdefault((rec.size, key[0][5]), []).append(key)
        for (_, fs), keys in by_shape.items():
            w = wt.apply(np.array([todo[k] for k in keys]), fs, wt.WD)
            self.weighted.update(zip(keys, w, strict=True))

    def value(self, ex: str, dist: str, sh: Settings) -> float:
        """:func:`sim.cases.run.metric` of a reading (its weighting from :meth:`weigh` if Wd)."""
        rec = self.record(ex, dist, sh)
        if sh.weighting != "wd" or not np.any(rec):
            return metric(rec, sh)
        key = (*self._keys(ex, dist, sh)[1], rec.size)
        return metric(self.weighted[key], sh.replace(weighting="none"))


def compute_hypotheses(p: Parameters, s: Settings) -> dict:
    """The limit amplitudes of Fig. 10 under each hypothesis of :data:`HYPOTHESES`.

    Keys: ``hypotheses`` [{id, label, changes, thresholds_mm {model: limit / metric per mm},
    limit}] with ``limit`` the GB/T 10058 limit of the reading's metric
    (:func:`sim.readings.metrics.gbt10058_limit`: the A95 limit for A95, else the maximum),
    ``pairs`` (the same for every pair of two hypotheses that change different settings, leaving
    out ``no_op``: readings that change nothing), ``models``.  (The response is linear in H,
    so the limit amplitude is LIMIT over the metric at 1 mm; tested in tests/test_solver.py.)
    """

    records = _Records(p)

    def limits(readings: list[tuple[dict, str]], strict: bool) -> list[dict[str, float] | None]:
        """The limit amplitudes of each ``(changes, distribution)``.  ``strict``: a reading that
        cannot be taken raises; else it gives ``None`` (e.g. discarding 10 s of a 10 s record).
        """
        settings: list[Settings | None] = []
        for changes, dist in readings:
            try:
                sh = _resolve_settings(changes, p, s)
            except ValueError:
                if strict:
                    raise
                sh = None
            settings.append(sh)
            for ex in EXCITATIONS if sh is not None else ():
                records.need(ex, dist, sh)
        records.run()
        taken = [(sh, d) for sh, (_, d) in zip(settings, readings, strict=True) if sh is not None]
        records.weigh([(ex, d, sh) for sh, d in taken for ex in EXCITATIONS])
        out: list[dict[str, float] | None] = []
        for sh, (_, dist) in zip(settings, readings, strict=True):
            if sh is None:
                out.append(None)
                continue
            limit = gbt10058_limit(sh.metric)
            try:
                out.append(
                    {
                        ex: limit / (records.value(ex, dist, sh) / (H_REF * 1e3))
                        for ex in EXCITATIONS
                    }
                )
            except ValueError:  # e.g. too few zero crossings for an ISO metric
                if strict:
                    raise
                out.append(None)
        return out

    def limit_of(changes: dict) -> float:
        return gbt10058_limit(_resolve_settings(changes, p, s).metric)

    dists = [hyp.get("distribution", DISTRIBUTION) for hyp in HYPOTHESES]
    single_th = limits(
        [(hyp["settings"], d) for hyp, d in zip(HYPOTHESES, dists, strict=True)], strict=True
    )
    rows = []
    for hyp, dist, th in zip(HYPOTHESES, dists, single_th, strict=True):
        rows.append(
            {
                "id": hyp["id"],
                "label": hyp["label"],
                "changes": hyp["settings"]
                | ({"distribution": dist} if "distribution" in hyp else {}),
                "thresholds_mm": th,
                "limit": limit_of(hyp["settings"]),
            }
        )
    # Every pair of two readings that change different settings, so that no combination of two
    # is left untried (all are reported; none is picked by hand).
    base = rows[0]["thresholds_mm"]
    no_op = {
        r["id"]
        for r in rows[1:]
        if all(abs(r["thresholds_mm"][m] / base[m] - 1) < 1e-9 for m in EXCITATIONS)
    }
    single = [
        h for h in HYPOTHESES if h["settings"] and "distribution" not in h and h["id"] not in no_op
    ]
    combos = [
        (a, b)
        for i, a in enumerate(single)
        for b in single[i + 1 :]
        if not set(a["settings"]) & set(b["settings"])
    ]
    pair_th = limits(
        [(a["settings"] | b["settings"], DISTRIBUTION) for a, b in combos], strict=False
    )
    pairs = []
    for (a, b), th in zip(combos, pair_th, strict=True):
        if th is None:  # e.g. discarding 10 s of a 10 s record
            continue
        changes = a["settings"] | b["settings"]
        pairs.append(
            {
                "id": f"{a['id']}+{b['id']}",
                "label": f"{a['label']}; {b['label']}",
                "changes": changes,
                "thresholds_mm": th,
                "limit": limit_of(changes),
            }
        )
    return {"hypotheses": rows, "pairs": pairs, "no_op": sorted(no_op), "models": list(EXCITATIONS)}
