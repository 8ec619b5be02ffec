"""Every way a user can get input wrong: one clear line naming the input, exit status 2, no
traceback, and nothing written to the output folder."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from elevib.reports.cli import main

GOOD = {"cabin": "", "shoe": "", "run": "", "roller": "", "rail": ""}


def run(argv: list[str], capsys) -> tuple[int, str]:
    try:
        code = main(argv)
    except SystemExit as e:  # argparse errors
        code = e.code
    err = capsys.readouterr().err
    return code, err


def toml(tmp_path: Path, text: str, name: str = "bad.toml") -> str:
    f = tmp_path / name
    f.write_text(text)
    return str(f)


PARAM_CASES = [
    # (file text, words the one-line message must contain)
    ("[cabin\nm_a = 1", ["bad.toml", "TOML"]),
    ("[cabinet]\nm_a = 1.0\n", ["bad.toml", "cabinet"]),
    ("[shoe]\nk3 = 1.0\n", ["bad.toml", "shoe.k3"]),
    ("[shoe]\nk2 = 100.0\nk2 = 120.0\n", ["bad.toml", "line 3", "given twice"]),
    ('[shoe]\nk2 = "stiff"\n', ["bad.toml", "shoe.k2"]),
    ("[shoe]\nk2 = true\n", ["bad.toml", "shoe.k2"]),
    ("[shoe]\nk2 = nan\n", ["bad.toml", "shoe.k2"]),
    ("[shoe]\nk2 = inf\n", ["bad.toml", "shoe.k2"]),
    ("[shoe]\nm1 = 0.0\n", ["bad.toml:2", "shoe.m1", "must be in "]),
    ("[shoe]\nk2 = -3.0\n", ["bad.toml:2", "shoe.k2", "must be in "]),
    ("[shoe]\nc2 = -1.0\n", ["bad.toml:2", "shoe.c2", "must be in ["]),
    ("[cabin]\nJ = 0.0\n", ["bad.toml:2", "cabin.J"]),
    ("[cabin]\nl1 = 0.0\n", ["bad.toml:2", "cabin.l1"]),
    ("[cabin]\nl2 = -1.5\n", ["bad.toml:2", "cabin.l2"]),
    ("[roller]\nr1 = 90.0\n", ["bad.toml", "roller.r1", "roller.r0"]),
    ("[roller]\nnu = 0.6\n", ["bad.toml:2", "roller.nu"]),
    ("[roller]\nstrain_limit = 1.5\n", ["bad.toml:2", "roller.strain_limit"]),
    ("[cabin]\nm_a = 900.0\n", ["bad.toml", "cabin.load_in_m_a", "cabin.m_a"]),
    ("[run]\nv0 = 0.0\n", ["bad.toml:2", "run.v0", "must be in "]),
    ("[run]\ndelta_l = -2.5\n", ["bad.toml:2", "run.delta_l"]),
]


@pytest.mark.parametrize(("text", "words"), PARAM_CASES)
def test_bad_parameter_file(tmp_path, capsys, text, words):
    out = tmp_path / "out"
    out.mkdir()
    code, err = run(
        ["simulate", "--params", toml(tmp_path, text), "--out", str(out / "s.csv")], capsys
    )
    assert code == 2
    line = err.strip()
    assert "\n" not in line and "Traceback" not in line, err
    for w in words:
        assert w in line, (w, line)
    assert list(out.iterdir()) == []


OPTION_CASES = [
    (["simulate", "--amplitude-mm", "-1"], ["--amplitude-mm", "[0, 100]"]),
    (["simulate", "--amplitude-mm", "lots"], ["--amplitude-mm", "not a number"]),
    (["simulate", "--velocity", "0"], ["--velocity", "(0, 20]"]),
    (["simulate", "--velocity", "50"], ["--velocity", "(0, 20]"]),
    (["simulate", "--duration", "0"], ["--duration", "(0, 3600]"]),
    (["simulate", "--fs", "-5"], ["--fs"]),
    (["simulate", "--duration", "3600", "--fs", "100000"], ["duration * fs", "samples"]),
    (["simulate", "--height", "5"], ["height = 5 m", "[-1.5, 2] m"]),
    (["simulate", "--excitation", "sawtooth"], ["--excitation", "sinusoidal"]),
    (["simulate", "--distribution", "diagonal"], ["--distribution", "unilateral"]),
    (["sweep", "k2", "--from", "150", "--to", "60", "--step", "10"], ["--to", "--from"]),
    (["sweep", "k2", "--from", "60", "--to", "150", "--step", "0"], ["--step"]),
    (["sweep", "load", "--from", "-100", "--to", "0", "--step", "100"], ["load"]),
    (["sweep", "k2", "--from", "60", "--to", "1e9", "--step", "1"], ["points", "100000"]),
    (["modes", "--params", "/no/such/file.toml"], ["/no/such/file.toml", "not found"]),
]


@pytest.mark.parametrize(("argv", "words"), OPTION_CASES)
def test_bad_option(tmp_path, capsys, argv, words):
    os.chdir(tmp_path)
    code, err = run(argv, capsys)
    assert code == 2
    line = err.strip()
    assert "\n" not in line and "Traceback" not in line, err
    for w in words:
        assert w in line, (w, line)
    assert list(tmp_path.iterdir()) == []


def test_unwritable_output(tmp_path, capsys):
    code, err = run(
        ["simulate", "--duration", "1", "--out", str(tmp_path / "no" / "s.csv")], capsys
    )
    assert code == 2 and "does not exist" in err and "--out" in err
    code, err = run(["simulate", "--duration", "1", "--out", str(tmp_path)], capsys)
    assert code == 2 and "is a folder" in err
    assert list(tmp_path.iterdir()) == []


def test_params_folder_instead_of_file(tmp_path, capsys):
    code, err = run(["simulate", "--params", str(tmp_path)], capsys)
    assert code == 2 and str(tmp_path) in err and "\n" not in err.strip()


def test_failed_write_leaves_previous_file_intact(tmp_path, monkeypatch):
    """Atomic writes: an error while writing keeps the old file and leaves no temporary."""
    from elevib.reports import io

    target = tmp_path / "r.json"
    io.write_json(target, {"a": 1})
    before = target.read_bytes()

    def boom(*_a, **_k):
        raise RuntimeError("disk full")

    monkeypatch.setattr(os, "replace", boom)
    with pytest.raises(RuntimeError):
        io.write_json(target, {"a": 2})
    assert target.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["r.json"]
