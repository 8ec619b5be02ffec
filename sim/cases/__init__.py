"""elevib.sim.cases: one simulated case of the paper.

What lives here:

- :mod:`~elevib.sim.cases.settings`: the choices a simulation makes that the paper leaves open
  (record length and sampling rate, start state, output height, metric and weighting, which
  shoes meet a rail feature first, the rails' period, the time cut before the metric):
  ``Settings``, and ``samples`` (the number of samples of a record).
- :mod:`~elevib.sim.cases.run`: the case itself, parameters + rail + settings -> response ->
  metric.  It builds the case's system, rails, inputs and start state (``case_system``,
  ``case_systems``, ``case_rails``, ``case_inputs``, ``initial_state``, ``start_states``), runs it
  (``response``) and reads it (``metric``, ``peak_to_peak``, ``case_metrics``, ``metric_rows``);
  it checks a case before it runs (``check_case``, ``check_budget``, ``resolution_check`` and its
  ``ResolutionWarning``, ``temporal_period``, ``SAMPLES_PER_PERIOD``), keeps the systems and
  rails of :func:`~elevib.sim.cases.run.response` in caches (``clear_case_caches``) and passes on
  ``Settings``, ``samples``, ``EXCITATIONS`` and the GB/T 10058 ``LIMIT`` for its callers.
- :mod:`~elevib.sim.cases.plan`: the case planner, many cases -> distinct systems, rails and
  start states -> engine -> metric or record: ``plan_cases`` keeps a study's cases (each a
  system and a ``Rail``: a rail model, or surveyed rails by ``Rail.surveyed``, with the study's
  record and start or its own) as a ``CaseBatch``, each distinct rail input and start once;
  ``case_batch_metrics`` computes their metrics, the rails' inputs a chunk at a time within
  ``RAIL_BYTES``, and ``case_batch_responses`` their full records, a system's cases on one grid
  in one engine call.
- :mod:`~elevib.sim.cases.record`: one case simulated and summed up, the record ``elevib
  simulate`` prints (``simulate_record``; ``SERIES``, the outputs ``--out`` writes).

What it exports: the package itself imports nothing; other rooms import from its modules, and
only the names in each module's ``__all__``.

Examples
--------
>>> from elevib.sim.cases.settings import Settings
>>> Settings().fs
1000.0
>>> from elevib.sim.model.params import load_parameters
>>> from elevib.sim.cases.run import response
>>> r = response(load_parameters(), "stepped", "unilateral", 1e-3, Settings(duration=2.0))
>>> r.y.shape
(1, 2001)
"""
