"""Exceptions raised by symmoor; each message names the offending field and value."""

from typing import Any


class SymmoorError(Exception):
    """Base class of every error symmoor raises on purpose."""


class ModelError(SymmoorError):
    """A model (Block set) is inconsistent: missing equation, undeclared symbol, duplicate name."""


class CaseError(SymmoorError, ValueError):
    """A case file or case value is invalid; the message names the field and the value."""


class SolverError(SymmoorError, RuntimeError):
    """A numerical solver failed; the message says where (time reached) and why."""

    #: time the solver reached [s] (``None``: not reported), set where the error is raised
    t_reached: float | None = None
    #: the result up to the last good output (a ``simulate.SimResult``), when there is one
    partial: Any = None
    #: the rope model, seed and likely cause of a failed storm run (``StormModel.explain``)
    model: str | None = None
    seed: int | None = None
    cause: str | None = None


class OutputError(SymmoorError, ValueError):
    """A results folder cannot be written or must not be replaced; the message names it."""


class RunFailures(SymmoorError):
    """Some runs of a study failed while others finished; the finished ones were written.

    ``failed`` lists ``{"model", "seed", "t_reached", "message"}`` per failed run, ``runs``
    the finished runs and ``out`` the folder holding them, if written (``summary.json`` has
    ``"complete": false``).
    """

    def __init__(self, message: str, failed=(), out=None, runs=()):
        super().__init__(message)
        self.failed = list(failed)
        self.out = out
        self.runs = list(runs)
