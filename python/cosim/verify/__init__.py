"""Verification: requirements on runs, campaigns on Dask, and their reports.

- :mod:`~cosim.verify.requirements`: the ``requirements:`` section and the pass rule, with
  the kinds of check in :mod:`~cosim.verify.requirement_kinds` and what they share (verdict,
  window, samples) in :mod:`~cosim.verify.requirement_base`;
- :mod:`~cosim.verify.check`: ``cosim verify``;
- :mod:`~cosim.verify.campaign` (the file), :mod:`~cosim.verify.plan`,
  :mod:`~cosim.verify.shipping`, :mod:`~cosim.verify.runs`, :mod:`~cosim.verify.store`,
  :mod:`~cosim.verify.sweep`: ``cosim sweep``;
- :mod:`~cosim.verify.report`: ``cosim report``.

It imports the engine, never the paper's application.
"""
