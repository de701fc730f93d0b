"""SIGTERM handled like Ctrl-C, and signals held while results are written.

A command line installs :func:`terminate_as_interrupt` once: SIGTERM then raises
:class:`Terminated`, a :class:`KeyboardInterrupt`, wherever the program is, so every place
that keeps the samples of an interrupted run (the master's loop) or the finished runs of a
campaign handles both signals alike. :func:`held_signals` keeps SIGINT and SIGTERM from
cutting a block short (writing a run's files): a signal that arrives meanwhile is returned
for the caller to act on afterwards.
"""

from __future__ import annotations

import contextlib
import signal
import threading

HELD = (signal.SIGINT, signal.SIGTERM)


class Terminated(KeyboardInterrupt):
    """The process received SIGTERM (``str()``: ``by SIGTERM``)."""


class UserInterrupt(KeyboardInterrupt):
    """The process received SIGINT, Ctrl-C (``str()``: ``by the user``)."""


def _raise_terminated(signum, frame):
    raise Terminated(f"by {signal.Signals(signum).name}")


def _raise_user_interrupt(signum, frame):
    raise UserInterrupt("by the user")


def interruption(err: BaseException) -> str:
    """What interrupted: ``interrupted by SIGTERM`` or ``interrupted by the user``."""
    return f"interrupted {err}" if isinstance(err, Terminated) else "interrupted by the user"


def is_signal(err: BaseException) -> bool:
    """Whether a KeyboardInterrupt came from a signal (under :func:`terminate_as_interrupt`,
    which raises its own kinds), not from code that raised it (a component's own failure).
    Without those handlers a KeyboardInterrupt cannot be told apart and counts as a signal."""
    return (isinstance(err, (Terminated, UserInterrupt))
            or signal.getsignal(signal.SIGINT) is not _raise_user_interrupt)


@contextlib.contextmanager
def terminate_as_interrupt():
    """Within the block, SIGTERM raises :class:`Terminated` and SIGINT :class:`UserInterrupt`
    (main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {number: signal.signal(number, handler) for number, handler in
                ((signal.SIGTERM, _raise_terminated), (signal.SIGINT, _raise_user_interrupt))}
    try:
        yield
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)


@contextlib.contextmanager
def held_signals():
    """Within the block, SIGINT and SIGTERM are noted, not acted on; yields the list of the
    signals received (empty when none came)."""
    received: list[int] = []
    if threading.current_thread() is not threading.main_thread():
        yield received
        return
    previous = {s: signal.signal(s, lambda signum, frame: received.append(signum)) for s in HELD}
    try:
        yield received
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)
