"""Exceptions raised by symmoor; each message names the offending field and value."""


class SymmoorError(Exception):
    """Base class of every error symmoor raises on purpose."""


class ModelError(SymmoorError):
    """A model (Block set) is inconsistent: missing equation, undeclared symbol, duplicate name."""


class CaseError(SymmoorError, ValueError):
    """A case file or case value is invalid; the message names the field and the value."""


class SolverError(SymmoorError, RuntimeError):
    """A numerical solver failed; the message says where (time reached) and why."""
