"""elevib.reports.results: results.json, and the verdicts of the headline table.

What lives here:

- :mod:`~elevib.reports.results.merge`: the merge of the data files into ``results.json``, every
  number the report states in one place.
- :mod:`~elevib.reports.results.contact_results`: its ``contact`` entry.
- :mod:`~elevib.reports.results.headline`: the headline table, one rule per claim of the paper
  (``headline``, ``RULES``), with the rules of Figs. 11-14 in the instrument reading in
  :mod:`~elevib.reports.results.headline_instrument` (``INSTRUMENT_RULES``).
- :mod:`~elevib.reports.results.readings`: Fig. 10's four limit amplitudes of many cars at once,
  in the report's two readings (``limit_amplitudes``, ``literal_per_mm``,
  ``instrument_per_mm``).

What it exports: the package itself imports nothing.  Other rooms use ``merge`` (the pipeline)
and ``readings`` (the tyre scan, the sensitivity and the instrument sweeps); the Makefile runs
``python -m elevib.reports.results.merge``.

Examples
--------
>>> from elevib.reports.results import headline
>>> callable(headline.headline)
True
>>> from elevib.reports.results.readings import instrument_per_mm
>>> callable(instrument_per_mm)
True
"""
