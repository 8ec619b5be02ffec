"""elevib.reports.text: the words and the mathematics of the documents.

What lives here:

- :mod:`~elevib.reports.text.render`: the renderer of ``results.json`` into Markdown and HTML
  with the templates (``environment``, its filters such as ``tex``, and ``tidy``).
- :mod:`~elevib.reports.text.mathml`: LaTeX -> MathML (``tex_to_mathml``, ``TexError``), with the
  Unicode helpers of :mod:`~elevib.reports.text.unicode_math` (``bold_letters`` and ``GREEK``,
  the one table of Greek letters by their LaTeX names).
- the derivation as documents: :mod:`~elevib.reports.text.derivation_doc` (every step, computed
  live from the model) and :mod:`~elevib.reports.text.derivation_print` (SymPy as the report
  prints it: ``mathml_fragment``, ``wrap``, ``z_names``).
- :mod:`~elevib.reports.text.model_page`: the page of ``elevib model`` (``model_audit``).
- :mod:`~elevib.reports.text.ride_page`: the page of ``elevib ride`` (``ride_report``).
- the PDFs, from pandoc and Typst wheels: :mod:`~elevib.reports.text.pdf`
  (``markdown_to_pdf``) and :mod:`~elevib.reports.text.report_pdf` (the report's).

What it exports: the package itself imports nothing.  Other rooms use ``render`` and
``derivation_doc`` (the pipeline), ``environment``, ``tex`` and ``tidy`` (the studies and ride
pages, the text exports), the derivation printer (the text exports), ``model_audit``
(``elevib model``), ``ride_report`` (``elevib ride``), ``tex_to_mathml`` and ``markdown_to_pdf``
(the course) and ``GREEK`` (the course, the figures).

Examples
--------
>>> from elevib.reports.text.mathml import tex_to_mathml
>>> "<mi>x</mi>" in tex_to_mathml("x")
True
"""
