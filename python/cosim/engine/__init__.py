"""The co-simulation engine: FMUs and Python step functions stepped by one master.

It knows FMI, time and signals, and nothing of applications or of campaigns. What an
application adds (named sources, scenario sections) reaches it through entry points
(:mod:`cosim.engine.plugins`). Its modules import nothing from the packages that use it;
``tests/test_layers.py`` checks it.

- :mod:`~cosim.engine.run`: the one way to run a scenario (``prepare``, ``execute``, ``run``);
- :mod:`~cosim.engine.scenario`, :mod:`~cosim.engine.yamlfile`: the schema and the YAML reader;
- :mod:`~cosim.engine.build`, :mod:`~cosim.engine.master`, :mod:`~cosim.engine.loop`,
  :mod:`~cosim.engine.kernel`: from a scenario to a compiled schedule and its loop, and
  :mod:`~cosim.engine.recording`, what it records;
- :mod:`~cosim.engine.fmu` (:mod:`~cosim.engine.fmu_base`, :mod:`~cosim.engine.fmu2`,
  :mod:`~cosim.engine.fmu3`), :mod:`~cosim.engine.python_component`,
  :mod:`~cosim.engine.component`: the components; :mod:`~cosim.engine.fmu_archive`, the FMU
  files; :mod:`~cosim.engine.settings`, their parameter and start values;
- :mod:`~cosim.engine.ssp_read`, :mod:`~cosim.engine.ssp_export`: SSP archives in and out,
  with the format's names in :mod:`~cosim.engine.ssp_names`;
- :mod:`~cosim.engine.output`, :mod:`~cosim.engine.tables`, :mod:`~cosim.engine.signals`:
  results, tables, windows.
"""
