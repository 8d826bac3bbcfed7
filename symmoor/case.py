"""Case files: TOML with the unit in every key, converted to SI once, here.

A key ``<name>_<unit>`` (``length_ft``, ``Hs_m``, ``wind_speed_knot``) is read as the quantity
``<name>`` in SI; the unit suffixes are those of :data:`symmoor.units.SUFFIX_TO_SI`. A key
without a unit suffix is dimensionless or text and passes through. Two keys for the same
quantity (``length_ft`` and ``length_m``) are an error, and so is a key no reader asks for.

Each physics module owns the frozen dataclass of its section and reads it from an SI table with
:class:`Table`, which records every key it hands out so that unknown keys are reported.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

from .caseio import (KIM2010_CYLINDER, KIM2010_SPAR, Table, embedded_case_path, read_toml,  # noqa: F401 (re-export)
                     si_table)
from .environment import EnvironmentSpec
from .errors import CaseError
from .hull import HullSpec
from .kinematics import DOFS
from .mooring import LineSpec, MooringSpec
from .settings import StormSettings, check_settings, settings_from_table

__all__ = ["Table", "si_table", "read_toml", "embedded_case_path", "KIM2010_SPAR",
           "KIM2010_CYLINDER", "Case", "load_case"]

#: the six rigid-body degrees of freedom (re-exported from :mod:`symmoor.kinematics`)
DOF_NAMES = DOFS


@dataclass(frozen=True)
class Case:
    """A whole case in SI: the mooring, the hull, the environment and the run settings.

    Attributes
    ----------
    title, source
        Free text; ``source`` names where the numbers come from.
    path
        The file it was read from.
    mooring
        :class:`symmoor.mooring.MooringSpec`.
    hull
        :class:`symmoor.hull.HullSpec`.
    environment
        :class:`symmoor.environment.EnvironmentSpec`.
    run
        :class:`symmoor.storm.StormSettings` (defaults of ``symmoor run``).
    dofs
        Free rigid-body degrees of freedom.
    wiechert
        Arms ``((r_k, tau_k), ...)`` of the ``wiechert`` line model (relative shares ``r_k``,
        rescaled per line to ``sum r_k = r0 - 1`` by :meth:`wiechert_arms`); ``()`` when the
        case file gives no ``[rope] wiechert_tau_s``.
    lumped
        ``[rope] lumped``: ``"material"`` (the ``sls`` model uses the polyester's r0 and tau,
        the paper's method) or ``"line"`` (each line's fitted line-level SLS,
        :func:`symmoor.linesls.lumped_line_sls`).
    creep_arms
        ``[rope] creep_arms``: ``"sls"`` (the ``creep`` model's polyester creeps as its SLS)
        or ``"wiechert"`` (one creep strain per retardation time of the Wiechert arms).
    defaults
        Fully qualified keys the file leaves out, whose documented defaults the case takes
        (``docs/case-file.md``).
    """

    title: str
    source: str
    path: str
    mooring: MooringSpec
    hull: HullSpec
    environment: EnvironmentSpec
    run: StormSettings
    dofs: tuple[str, ...]
    wiechert: tuple[tuple[float, float], ...]
    lumped: str = "material"
    creep_arms: str = "sls"
    defaults: tuple[str, ...] = ()

    def check_models(self, models, where: str) -> None:
        """One :class:`~symmoor.errors.CaseError` if ``models`` (rope model names, given by
        ``where``) asks for the Wiechert arms and the case gives none."""
        if not self.wiechert and "wiechert" in models:
            raise CaseError(WIECHERT_MISSING.format(what=f"{where} lists the wiechert model"))

    def wiechert_arms(self, line: LineSpec) -> list[tuple[float, float]]:
        """Wiechert arms of ``line``; their ``r_k`` are scaled so that ``sum r_k = r0 - 1``.

        Raises :class:`~symmoor.errors.CaseError` naming ``rope.wiechert_tau_s`` when the case
        gives no arms."""
        if not self.wiechert:
            raise CaseError(WIECHERT_MISSING.format(what="the wiechert line model needs them"))
        total = sum(r for r, _ in self.wiechert)
        scale = (line.r0 - 1.0) / total
        return [(r * scale, tau) for r, tau in self.wiechert]


#: the one error of a case that asks for the Wiechert arms and gives none
WIECHERT_MISSING = ("rope.wiechert_tau_s is missing: {what}, whose arms' relaxation times the case "
                    "file must give ([rope] wiechert_tau_s = [...], docs/case-file.md)")


def _wiechert_arms(rope: Table) -> tuple[tuple[float, float], ...]:
    """``[rope] wiechert_r`` and ``wiechert_tau_s`` as arms ``((r_k, tau_k), ...)``; ``()`` when
    the file gives no arm times (then no model may use them); equal shares when it gives the
    times alone."""
    tau = rope.get("wiechert_tau")
    r = rope.get("wiechert_r")
    if tau is None:
        if r is not None:
            raise CaseError(f"rope.wiechert_r = {r!r} needs rope.wiechert_tau_s, the arms' relaxation times")
        return ()
    if r is None and isinstance(tau, list):
        r = [1.0] * len(tau)
    if not (isinstance(r, list) and isinstance(tau, list) and len(r) == len(tau) and r):
        raise CaseError(f"rope.wiechert_r and rope.wiechert_tau_s must be lists of equal length, "
                        f"got {r!r} and {tau!r}")
    for k, (rk, tk) in enumerate(zip(r, tau)):
        if not (isinstance(rk, (int, float)) and rk > 0):
            raise CaseError(f"rope.wiechert_r[{k}] must be positive, got {rk!r}")
        if not (isinstance(tk, (int, float)) and tk > 0):
            raise CaseError(f"rope.wiechert_tau_s[{k}] must be positive, got {tk!r}")
    return tuple((float(a), float(b)) for a, b in zip(r, tau))


def _choice(t, key: str, allowed: tuple[str, ...]) -> str:
    """``t[key]`` (default ``allowed[0]``), one of ``allowed``; else one error naming both."""
    v = t.get(key, allowed[0])
    if v not in allowed:
        raise CaseError(f"rope.{key} = {v!r} is not one of {', '.join(map(repr, allowed))}")
    return v


def load_case(path: str | Path | None = None) -> Case:
    """Read a case file (default: the embedded OMAE2010-20040 spar) into a :class:`Case` in SI.

    Raises
    ------
    CaseError
        For a missing, doubled, unknown or invalid field; the message names the field and
        the value.
    """
    path = Path(path) if path is not None else embedded_case_path()
    t = read_toml(path)
    dofs = t.get("dofs", list(DOF_NAMES))
    if not isinstance(dofs, list) or not dofs or any(d not in DOF_NAMES for d in dofs) \
            or len(set(dofs)) != len(dofs):
        raise CaseError(f"dofs must be distinct names among {list(DOF_NAMES)}, got {dofs!r}")
    rope = t.table("rope", optional=True)
    arms = _wiechert_arms(rope)
    case = Case(
        title=t.text("title", "untitled"), source=t.text("source", ""), path=str(path),
        mooring=MooringSpec.from_table(t.table("mooring")),
        hull=HullSpec.from_table(t.table("hull")),
        environment=EnvironmentSpec.from_table(t.table("environment")),
        run=settings_from_table(t.table("run", optional=True)),
        dofs=tuple(d for d in DOF_NAMES if d in dofs),
        wiechert=arms,
        lumped=_choice(rope, "lumped", ("material", "line")),
        creep_arms=_choice(rope, "creep_arms", ("sls", "wiechert")))
    t.check_unused()
    check_settings(case.run, len(case.mooring.lines))     # [run] against the mooring, at load
    case.check_models(case.run.models, "run.models")
    if not arms and case.creep_arms == "wiechert":
        raise CaseError(WIECHERT_MISSING.format(what='rope.creep_arms = "wiechert"'))
    return replace(case, defaults=tuple(t.defaulted(_ALTERNATIVES)))


#: keys given in one of several ways (or inherited from [mooring]): absent is not a default
_ALTERNATIVES = frozenset({"anchor_radius", "pretension", "pretension_fraction", "segment",
                           "fairlead_depth", "fairlead_radius"})
