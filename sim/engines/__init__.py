"""elevib.sim.engines: the exact responses of the linear model.

The one interface: :func:`~elevib.sim.engines.dispatch.responses` of a
:class:`~elevib.sim.engines.request.Batch` (systems, sampled inputs, grid, start states, output,
``cross``, ``extremes``; or ``weights``: cases that are linear combinations of one system's
basis inputs, and a ``linear_map`` such as a frequency weighting), whose ``backend``
(``"auto"``: the dispatcher's choice, ``choose``) is one of ``BACKENDS``: ``exact``
(:mod:`~elevib.sim.engines.exact`), ``recurrence`` (:mod:`~elevib.sim.engines.recurrence`),
``block`` (:mod:`~elevib.sim.engines.responses`) and ``superposition``
(:mod:`~elevib.sim.engines.superposition`), modules of one signature ``run(batch, reduce)``;
every backend takes every batch.  The words are kept apart: ``backend`` says
which engine runs the cases, ``method`` the algorithm inside it (``batch.method``, the modal
recurrences' lapack or lfilter; the solver's ``method`` also takes ``expm``).

What lives here:

- :mod:`~elevib.sim.engines.dispatch`: the dispatcher (``responses``, ``choose``, ``BACKENDS``)
  and :mod:`~elevib.sim.engines.request`, what an engine is asked for (``Batch``, with
  ``Batch.weighted``; a weighted case's input formed, ``combine``, and a weighted batch run a
  chunk of formed cases at a time, ``by_chunks``; a backend's result for no cases, ``empty``,
  and for some, ``finish``).
- :mod:`~elevib.sim.engines.superposition`: the backend ``superposition``, a weighted batch's
  responses as the same combinations of its basis responses (``basis_responses``, kept with the
  batch; ``reduce_chunk``, ``REDUCE_CHUNK``, ``REDUCE_BYTES``: the cases combined at a time;
  ``MAP_ROWS``: basis responses mapped at a time), ``Basis`` its GEMM.
- :mod:`~elevib.sim.engines.solver`: the exact solver of one case for piecewise-linear inputs
  (``simulate``, its ``Response`` and ``free_response``; its ``METHODS``, the modal
  ``RECURRENCES`` lapack or lfilter and ``expm``; ``MAX_MODAL_CONDITION``, ``STREAM_BLOCK``), the
  time grid and the sampled inputs
  (``time_grid``, ``grid_step``, ``grid_tolerance``, ``sample_input``, ``SampledInput``); the
  backend ``exact`` runs it case by case.
- :mod:`~elevib.sim.engines.batch`: the same discretisation vectorised across cases
  (``simulate_batch``, ``modal_plan``, ``check_grid``, ``CHUNK``), the backend
  ``recurrence``; ``Basis``, the superposition backend's combinations of basis responses.
- :mod:`~elevib.sim.engines.block`: the block engine, the exact recurrence as matrix products
  (``block_flops``, ``fill_modal_forms``, ``modal_plans``, ``restrict_plan``), with its entry
  point :mod:`~elevib.sim.engines.responses` (``block_responses``: full responses or extremes, the
  backend ``block``), its reduction to each case's max and min
  (:mod:`~elevib.sim.engines.block_extremes`) and its modal impulses
  (:mod:`~elevib.sim.engines.block_impulses`).
- :mod:`~elevib.sim.engines.periodic`: the periodic steady state (``periodic_initial_state``).
- :mod:`~elevib.sim.engines.reference`: a slow, independent reference by ``solve_ivp``
  (``reference_response``).

What it exports: the package itself imports nothing; other rooms import from its modules, and
only the names in each module's ``__all__`` (or, in a module without one, its names without a
leading underscore).

Examples
--------
>>> from elevib.sim.model.params import load_parameters
>>> from elevib.sim.cases.run import Settings, case_inputs, case_system
>>> from elevib.sim.engines.solver import simulate, time_grid
>>> p, s = load_parameters(), Settings(duration=2.0)
>>> u, _ = case_inputs(p, "stepped", "unilateral", 1e-3, s)
>>> r = simulate(case_system(p, s), u, time_grid(2.0, 1000.0), outputs="a_h")
>>> r.y.shape
(1, 2001)
>>> from elevib.sim.engines.dispatch import Batch, responses
>>> from elevib.sim.engines.solver import sample_input
>>> t = time_grid(2.0, 1000.0)
>>> responses(Batch.of(case_system(p, s), sample_input(u, t), t, extremes=0)).shape
(1, 2)
>>> scaled = Batch.of(case_system(p, s), sample_input(u, t), t, weights=[[1.0], [2.0]])
>>> y = responses(scaled)  # the superposition backend: the basis response, combined
>>> bool(abs(y[1] - 2 * y[0]).max() == 0.0)
True
"""
