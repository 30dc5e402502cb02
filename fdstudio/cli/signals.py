"""SIGINT, SIGTERM and SIGHUP during a command: unwind like Ctrl-C, so temporary files go.

:func:`signals_unwind` is in force for the whole command (:func:`fdstudio.cli.entry.run_cli`
turns :class:`Terminated` into exit status 128 + the signal); :func:`signals_deferred`
holds a signal while frames are drawn and encoded, acted on at the next
:func:`checkpoint`.
"""

from __future__ import annotations

import contextlib
import signal
from collections.abc import Iterator
from typing import Any, NoReturn


class Terminated(BaseException):
    """SIGTERM or SIGHUP arrived: unwind like Ctrl-C, so temporary files are removed."""

    def __init__(self, signum: int) -> None:
        super().__init__(signum)
        self.signum = signum
        #: the output, when the signal came once its files were in place (else None)
        self.written: str | None = None


# While frames are drawn and encoded, a signal is only noted and acted on at the next
# frame (checkpoint, from the progress callback): an exception raised in the middle of
# a Qt call leaves Qt's objects half-used (a QImage freed while painted crashes the
# process; PySide reports a SystemError). Elsewhere (loading, interpolating) it raises
# at once.
_deferring = False
_pending: list[int] = []


def _raise_for(signum: int) -> NoReturn:
    if signum == signal.SIGINT:
        raise KeyboardInterrupt
    raise Terminated(signum)


#: A signal that came inside PySide's lazy set-up is sent again after this long.
_RETRY_S = 0.05


def _in_qt_bootstrap(frame: Any) -> bool:
    """Whether the interrupted code is an import or PySide's lazy signature set-up: an
    exception raised inside the latter is a fatal error of the interpreter
    ("libshiboken/signature: could not initialize"), and inside PySide's import it
    becomes "could not import module 'PySide6.QtCore'" (an import is short: the signal
    waits for it)."""
    while frame is not None:
        name = frame.f_code.co_filename
        if ("signature_bootstrap" in name or "shibokensupport" in name
                or name.startswith("<frozen importlib")):
            return True
        frame = frame.f_back
    return False


def _on_signal(signum: int, frame: Any) -> None:
    if _deferring:
        _pending.append(signum)
        return
    if _in_qt_bootstrap(frame):  # acted on once that set-up is over: sent again soon
        import os
        import threading

        retry = threading.Timer(_RETRY_S, os.kill, (os.getpid(), signum))
        retry.daemon = True
        retry.start()
        return
    _raise_for(signum)


def checkpoint() -> None:
    """Act on a signal noted while drawing (called between frames)."""
    if _pending:
        signum = _pending[0]
        _pending.clear()
        _raise_for(signum)


@contextlib.contextmanager
def signals_deferred() -> Iterator[None]:
    global _deferring
    _deferring = True
    try:
        yield
    finally:
        _deferring = False
    checkpoint()


@contextlib.contextmanager
def signals_unwind() -> Iterator[None]:
    """SIGINT, SIGTERM and SIGHUP unwind the main thread while inside (then restored)."""
    import threading

    if threading.current_thread() is not threading.main_thread():
        yield
        return
    saved = {}
    for name in ("SIGINT", "SIGTERM", "SIGHUP"):
        sig = getattr(signal, name, None)
        if sig is None:
            continue
        try:
            saved[sig] = signal.signal(sig, _on_signal)
        except (OSError, ValueError):
            pass
    _pending.clear()
    try:
        yield
    finally:
        for sig, old in saved.items():
            with contextlib.suppress(OSError, ValueError, TypeError):
                signal.signal(sig, old)

