"""Helpers shared by the study tests (test_paper.py, test_compare.py, test_cli.py)."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from cosim.aftc.runs import Run


def make_run(label="AFTC-ISM", t=None, e=None, tau=None, tau_max=None, saturated=None, indexes=None,
             name="section5_x", file=Path("x.yaml")):
    """A synthetic :class:`cosim.aftc.runs.Run`: zero signals on a 20 s, 1 ms grid unless given."""
    t = np.arange(0, 20.0001, 1e-3) if t is None else t
    zeros = np.zeros((len(t), 2))
    return Run(file=file, name=name, label=label, status="ok", t=t, q=zeros, q_ref=zeros,
               e=zeros if e is None else e, de=zeros, tau=zeros if tau is None else tau, S=None,
               saturated=saturated, tau_max=tau_max, indexes=indexes or {}, info={}, window=(3.0, 20.0),
               wall_time=0.0)


class Terminal(io.StringIO):
    """A text stream that says it is a terminal."""

    def isatty(self):
        return True
