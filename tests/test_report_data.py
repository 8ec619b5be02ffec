"""The report's data targets computed many cases at once give the numbers of one case at a time
(issue 15: the shared records of ``hypotheses``, the stacked runs of ``validity``)."""

from __future__ import annotations

import numpy as np
import pytest

from elevib.reports.compute_hypotheses import (
    HYPOTHESES,
    _Records,
    _resolve_settings,
    compute_hypotheses,
)
from elevib.sim.metrics import gbt10058_limit
from elevib.sim.params import load_parameters
from elevib.sim.run import EXCITATIONS, Settings, metric, response

P = load_parameters()


@pytest.fixture(scope="module")
def hypotheses() -> dict:
    return compute_hypotheses(P, Settings())


def _one_by_one(changes: dict, dist: str) -> dict[str, float]:
    """A reading's limit amplitudes, each model simulated alone by sim.run.response."""
    sh = _resolve_settings(changes, P, Settings())
    out = {}
    for ex in EXCITATIONS:
        y = response(P, ex, dist, 1e-3, sh, final_state=False)["a_h"]
        out[ex] = gbt10058_limit(sh.metric) / metric(y, sh)
    return out


@pytest.mark.parametrize(
    "hid", ["baseline", "parallel", "floor", "a95", "periodic", "short_record", "long_record"]
)
def test_each_reading_is_the_single_case_result(hypotheses, hid):
    hyp = next(h for h in HYPOTHESES if h["id"] == hid)
    row = next(r for r in hypotheses["hypotheses"] if r["id"] == hid)
    want = _one_by_one(hyp["settings"], hyp.get("distribution", "unilateral"))
    for ex in EXCITATIONS:
        assert row["thresholds_mm"][ex] == pytest.approx(want[ex], rel=1e-9), ex


@pytest.mark.parametrize("pid", ["floor+periodic", "wd+period_dl", "static+skip_transient"])
def test_each_pair_is_the_single_case_result(hypotheses, pid):
    pair = next(r for r in hypotheses["pairs"] if r["id"] == pid)
    want = _one_by_one(pair["changes"], "unilateral")
    for ex in EXCITATIONS:
        assert pair["thresholds_mm"][ex] == pytest.approx(want[ex], rel=1e-9), ex
    assert hypotheses["no_op"] == ["long_record", "short_record"]


def test_a_longer_record_asked_for_later_is_simulated_again():
    """A record simulated short is not sliced past its end: asking for more simulates more."""
    rec = _Records(P)
    short, long_ = Settings(duration=1.0), Settings(duration=2.0)
    rec.need("stepped", "unilateral", short)
    rec.run()
    assert rec.record("stepped", "unilateral", short).size == 1001
    rec.need("stepped", "unilateral", long_)
    rec.run()
    y = rec.record("stepped", "unilateral", long_)
    ref = response(P, "stepped", "unilateral", 1e-3, long_)["a_h"]
    assert y.size == ref.size
    assert np.max(np.abs(y - ref)) <= 1e-9 * np.max(np.abs(ref))
