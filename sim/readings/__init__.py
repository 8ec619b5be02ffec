"""elevib.sim.readings: what an instrument reads from an acceleration record.

What lives here:

- :mod:`~elevib.sim.readings.metrics`: the ride-quality metrics of a sampled record and the
  GB/T 10058 limits (``GBT10058_LIMITS``, the one table; ``gbt10058_limit``; ``LIMIT``, its
  horizontal maximum, the paper's limit), with the checks of a signal and a number
  (``as_signal``, ``finite_scalar``, ``positive_scalar``).
- :mod:`~elevib.sim.readings.weighting`: the ISO 2631-1 weightings Wd and Wk.
- :mod:`~elevib.sim.readings.ride`: the ISO 18738-1 analysis of one ride (``analyse``, its
  ``AxisResult``, ``Motion`` and ``SeveralRides``, ``lowpass_10hz``, ``spectrum``).
- :mod:`~elevib.sim.readings.recording`: the reader of measured recordings (``read``, ``MG``).
- :mod:`~elevib.sim.readings.clauses`: the clauses of the standards each reading uses, as far as
  the project can back them: one table (``CLAUSES``, ``clauses_for``, ``records``).

What it exports: the package itself imports nothing; other rooms import from its modules, and
only the names in each module's ``__all__``.

Examples
--------
>>> from elevib.sim.readings.metrics import gbt10058_limit
>>> gbt10058_limit("iso_max"), gbt10058_limit("a95")
(0.2, 0.15)
"""
