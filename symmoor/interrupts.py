"""Ctrl-C and SIGTERM: one clean "interrupted" instead of tracebacks or fallback runs.

:func:`install` (called by the ``symmoor`` command) makes SIGINT and SIGTERM raise
:class:`Interrupted` (a :class:`KeyboardInterrupt`) and remembers the signal, because CasADi
turns an exception raised inside IDAS into a ``RuntimeError``: :func:`check` re-raises the
interrupt wherever a solver error is handled. A JIT compile runs gcc through ``system()``,
which ignores SIGINT in this process; the compiler wrapper of :func:`jit_directory` records
that the compiler was interrupted so that :func:`check` still sees it.

The JIT's generated C files and shared objects go to a private temporary folder
(:func:`jit_directory`), removed when the process ends.
"""

from __future__ import annotations

import atexit
import logging
import os
import shutil
import signal
import tempfile
import threading
from pathlib import Path

__all__ = ["Interrupted", "install", "check", "pending", "jit_directory", "compiler_wrapper",
           "jit_options"]

_log = logging.getLogger(__name__)
_PENDING: list[int] = []
_JIT_DIR: list[Path] = []


class Interrupted(KeyboardInterrupt):
    """The run was interrupted by signal ``signum`` (SIGINT: Ctrl-C, or SIGTERM)."""

    def __init__(self, signum: int = signal.SIGINT):
        super().__init__(signal.Signals(signum).name)
        self.signum = int(signum)


def _handler(signum, frame):
    _PENDING.append(int(signum))
    raise Interrupted(signum)


def install():
    """Make SIGINT and SIGTERM raise :class:`Interrupted` (main thread only); returns a
    function restoring the previous handlers."""
    if threading.current_thread() is not threading.main_thread():
        return lambda: None
    _PENDING.clear()
    old = {s: signal.signal(s, _handler) for s in (signal.SIGINT, signal.SIGTERM)}

    def restore() -> None:
        for s, h in old.items():
            signal.signal(s, h)
    return restore


def pending() -> int | None:
    """The signal received since :func:`install` (or seen by the JIT compiler), or ``None``."""
    if _PENDING:
        return _PENDING[-1]
    if _JIT_DIR and os.path.exists(os.path.join(_JIT_DIR[0], "INTERRUPTED")):   # per chunk: no Path
        return signal.SIGINT
    return None


def check() -> None:
    """Raise :class:`Interrupted` if a signal arrived (call where solver errors are handled)."""
    s = pending()
    if s is not None:
        raise Interrupted(s)


def jit_directory() -> Path:
    """A private temporary folder for CasADi JIT files (created once, removed at exit)."""
    if not _JIT_DIR:
        d = Path(tempfile.mkdtemp(prefix="symmoor-jit-"))
        _JIT_DIR.append(d)
        pid = os.getpid()

        def _remove() -> None:          # only the process that made the folder removes it
            if os.getpid() == pid:
                shutil.rmtree(d, ignore_errors=True)

        atexit.register(_remove)
    return _JIT_DIR[0]


def compiler_wrapper(compiler: str) -> str:
    """A shell script in :func:`jit_directory` that runs ``compiler`` and, when the compiler is
    interrupted (Ctrl-C reaches the whole process group), leaves a note :func:`pending` sees."""
    d = jit_directory()
    path = d / "cc"
    if not path.exists():
        note = d / "INTERRUPTED"
        path.write_text(f"#!/bin/sh\ntrap 'echo interrupted > \"{note}\"; exit 130' INT TERM\n"
                        f"\"{compiler}\" \"$@\"\n")
        path.chmod(0o755)
    return str(path)


def jit_options(flags: str = "-O1") -> dict:
    """CasADi JIT options (gcc ``flags``) with files in :func:`jit_directory` and the compiler
    run through :func:`compiler_wrapper`; ``{}`` (interpreted) when no C compiler is found."""
    cc = shutil.which("gcc") or shutil.which("cc")
    if not cc:
        _log.warning("no C compiler found: running the model interpreted (slow for long runs)")
        return {}
    # the folder is removed at exit; CasADi's own clean-up would then only warn
    return {"jit": True, "compiler": "shell", "jit_cleanup": False,
            "jit_options": {"flags": [flags], "verbose": False, "compiler": compiler_wrapper(cc),
                            "directory": f"{jit_directory()}{os.sep}", "cleanup": False}}
