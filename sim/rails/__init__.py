"""elevib.sim.rails: what the rails do to the four shoes.

What lives here:

- :mod:`~elevib.sim.rails.excitation`: the paper's four rail-error models and the shoe inputs
  u1..u4 they give (``rail_inputs``, ``make_profile``, ``stepped``, ``triangular``,
  ``EXCITATIONS``, ``DISTRIBUTIONS``, ``distribution_signs``, ``channel_offsets``, ``LEADS``,
  ``default_period``, ``DEFAULT_PERIODS``), and the profiles (``PiecewiseLinear``,
  ``PeriodicPiecewiseLinear``, ``SampledProfile``, ``SinusoidalProfile``).
- :mod:`~elevib.sim.rails.survey`: rails from a shaft survey (``Rails``, ``load_rails_table``,
  ``rails_for``, ``survey_inputs``, ``survey_case_inputs``).
- :mod:`~elevib.sim.rails.psd`: random rails from a power spectral density (``PsdTable``,
  ``read_psd``, ``grid_size``, ``grid_values``, ``phases``, ``rng_for``).
- :mod:`~elevib.sim.rails.rail_files`: the rail files' CSV reader and its ``RailError``.
- :mod:`~elevib.sim.rails.rail_samples`: the sampled inputs of many cases at once
  (``sample_rails_many``, ``read_many``).
- :mod:`~elevib.sim.rails.harmonics`: rail shapes as Fourier series (``fourier_amplitudes``,
  ``explain_peaks``).
- :mod:`~elevib.sim.rails.envelope`: a roller's envelope over a step of finite rise
  (``envelope_length``, ``finite_rise``, ``ARC_SEGMENTS``), and the rail
  profile of a case as the roller's centre meets it (``rail_profile``; the envelope changes only
  the ``STEPPED_MODELS``).

What it exports: the package itself imports nothing; other rooms import from its modules, and
only the names in each module's ``__all__``.

Examples
--------
>>> from elevib.sim.rails.excitation import stepped
>>> rail = stepped(1e-3, 5.0)  # 1 mm, one rail length of 5 m
>>> [float(rail.value(s)) for s in (1.0, 3.0, 6.0)]
[0.0, 0.001, 0.0]
"""
