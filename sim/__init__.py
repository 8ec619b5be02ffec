"""elevib.sim: the model's numbers (parameters, simulation, modes, sweeps); never imports SymPy.

What lives here: the one table of input ranges and resource budgets
(:mod:`~elevib.sim.limits`), the one source of every list of names sim owns
(:mod:`~elevib.sim.names`: rail models, distributions, start states, metrics ...), the allocator
setting that keeps glibc from handing large temporaries back to the OS
(:mod:`~elevib.sim.allocator`), the parameter files that ship with elevib
(:mod:`~elevib.sim.data`), and the rooms :mod:`~elevib.sim.model` (the linear model as
numbers), :mod:`~elevib.sim.rails` (what the rails do to the shoes),
:mod:`~elevib.sim.engines` (the exact responses), :mod:`~elevib.sim.contact` (the tyre and its
lift-off), :mod:`~elevib.sim.readings` (what an instrument reads), :mod:`~elevib.sim.cases` (one
case of the paper) and :mod:`~elevib.sim.studies` (many cases, and what their curves say).

What it exports: the public API in ``__all__``, imported lazily on first use, so that
``import elevib.sim`` stays cheap and a submodule import (``elevib.sim.engines.solver``) pulls in
only what it needs: the parameters (``Parameters``, ``load_parameters``, ``ParameterError``), one
case (``Settings``, ``response``, ``metric``, ``EXCITATIONS``, ``DISTRIBUTIONS``,
``rail_inputs``, the GB/T 10058 ``LIMIT``), the system and its solver (``LinearSystem``,
``simulate``, ``Response``), the modes (``modes``, ``Mode``, ``frequency_response``) and the
ride-quality metrics (``ride_metrics``).

Examples
--------
>>> from elevib.sim import load_parameters, modes
>>> p = load_parameters()
>>> round(modes(p)[0].f_undamped, 2)
2.08
"""

from __future__ import annotations

import importlib

# name -> the module that defines it
_EXPORTS: dict[str, str] = {
    "ParameterError": "elevib.sim.model.params",
    "Parameters": "elevib.sim.model.params",
    "load_parameters": "elevib.sim.model.params",
    "LIMIT": "elevib.sim.readings.metrics",
    "EXCITATIONS": "elevib.sim.cases.run",
    "Settings": "elevib.sim.cases.run",
    "metric": "elevib.sim.cases.run",
    "response": "elevib.sim.cases.run",
    "Mode": "elevib.sim.model.modal",
    "frequency_response": "elevib.sim.model.modal",
    "modes": "elevib.sim.model.modal",
    "DISTRIBUTIONS": "elevib.sim.rails.excitation",
    "rail_inputs": "elevib.sim.rails.excitation",
    "LinearSystem": "elevib.sim.model.system",
    "Response": "elevib.sim.engines.solver",
    "simulate": "elevib.sim.engines.solver",
    "ride_metrics": "elevib.sim.readings.metrics",
}

__all__ = sorted(_EXPORTS)

# The same eight lines stand in elevib.sim, elevib.derivation and elevib.reports on purpose: a
# shared helper would have to live in one of the three, and sim must not import the derivation
# (tests/test_params.py) nor the derivation import sim or reports (the one-way flow).


def __getattr__(name: str):
    """Import a public name from its module on first use (PEP 562)."""
    if name not in _EXPORTS:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(_EXPORTS[name]), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
