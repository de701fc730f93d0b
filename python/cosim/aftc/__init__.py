"""The AFTC-ISM paper's application on the engine.

The arm model (52)-(55) (:mod:`~cosim.aftc.arm`), the encoder of Section 6
(:mod:`~cosim.aftc.sensors`), the references (57) and (68) (:mod:`~cosim.aftc.references`),
the indexes (66)-(67) (:mod:`~cosim.aftc.indexes`), the five controllers
(:mod:`~cosim.aftc.controllers`), and the studies (:mod:`~cosim.aftc.compare`,
:mod:`~cosim.aftc.paper`). It imports the engine, and the verification layer's campaigns where a study needs them;
never the command line.
"""
