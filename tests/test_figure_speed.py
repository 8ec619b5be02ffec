"""The figures process stays light: what it does not import, what it does not redo, and that
the shortcuts it takes give what the long way gives."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from elevib.reports.figures import figure_style as fs
from elevib.reports.io import read_csv, write_csv


def test_limit_and_models_are_those_of_sim_run():
    """One definition each: the rail models in sim.rails.excitation (which sim.cases.run
    imports), the limit in sim.readings.metrics."""
    from elevib.sim.cases import run
    from elevib.sim.readings import metrics

    assert fs.EXCITATIONS == run.EXCITATIONS
    assert fs.LIMIT == metrics.LIMIT  # the same object, imported: exact
    assert fs.EXCITATIONS is run.EXCITATIONS and fs.LIMIT is metrics.LIMIT
    assert not hasattr(run, "LIMIT")  # no second name for it


def test_sketch_elements_from_derivation_json_are_the_derived_ones():
    from elevib.reports.figures.drawings import _model_elements, derived_elements
    from elevib.reports.text.derivation_doc import _elements

    elements, _attachments = _elements()
    doc = json.loads(json.dumps({"elements": elements}))  # as derivation.json stores them
    got = derived_elements(doc)
    assert got == _model_elements()
    assert len(got) == 16 and {c for _k, c, _b, _s in got} == {"k1", "c1", "k2", "c2"}


def test_figures_process_imports_neither_sympy_nor_scipy(tmp_path):
    # The model sketch reads the derived elements from derivation.json when it is there.
    from elevib.reports.text.derivation_doc import _elements

    (tmp_path / "derivation.json").write_text(json.dumps({"elements": _elements()[0]}))
    (tmp_path / "modes.json").write_text(json.dumps({"l1": 1.9, "l2": 1.9}))
    code = (
        "import sys; from pathlib import Path; from elevib.reports.figures import registry as f; "
        f"fig = f.FIGURES['model_sketch'](Path({str(tmp_path)!r})); "
        "print(len(fig.axes[0].patches), 'sympy' in sys.modules, 'scipy' in sys.modules)"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout.split()
    assert int(out[0]) > 10  # rails, cabin, rollers, arrows were drawn
    assert out[1:] == ["False", "False"]


def test_frozen_figure_has_no_layout_engine():
    # With an engine left in place (even matplotlib's "none" placeholder) every savefig draws
    # the whole figure once more before drawing it.
    @fs._styled
    def plot(_data_dir):
        fig = fs._figure()
        ax = fig.add_subplot()
        ax.plot([0, 1], [0, 1])
        ax.set_xlabel("x [m]")
        return fig

    fig = plot(".")
    assert fig.get_layout_engine() is None
    pos = fig.axes[0].get_position().bounds
    fs.figure_bytes(fig, "png")
    assert fig.axes[0].get_position().bounds == pos  # saving moved nothing (exact: untouched)
    # the layout did run: the axes are not at matplotlib's default subplot position
    assert not np.allclose(pos, (0.125, 0.11, 0.775, 0.77))


def test_layout_passes_two_only_with_a_labelled_secondary_axis(monkeypatch):
    passes = []
    for secondary in (None, "", "f [Hz]"):
        fig = fs._figure()
        ax = fig.add_subplot()
        if secondary is not None:
            ax.secondary_xaxis("top").set_xlabel(secondary)
        runs = []
        monkeypatch.setattr(fig.get_layout_engine(), "execute", lambda f, r=runs: r.append(f))
        fs._freeze_layout(fig)
        passes.append(len(runs))
    assert passes == [1, 1, 2]


@settings(max_examples=40, deadline=None)
@given(
    st.lists(st.floats(allow_nan=True, allow_infinity=True, width=64), min_size=0, max_size=30),
)
def test_read_csv_gives_the_doubles_float_gives(tmp_path_factory, values):
    path = tmp_path_factory.mktemp("csv") / "x.csv"
    a = np.asarray(values, dtype=float)
    write_csv(path, {"t": np.arange(a.size, dtype=float), "y": a})
    back = read_csv(path)
    rows = path.read_text(encoding="utf-8").splitlines()[1:]
    expect = np.array([float(r.split(",")[1]) for r in rows], dtype=float)  # Python's parser
    assert list(back) == ["t", "y"]
    assert back["y"].shape == (a.size,)
    assert np.array_equal(back["y"], expect, equal_nan=True)
    assert np.array_equal(back["t"], np.arange(a.size))
