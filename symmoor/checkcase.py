"""``symmoor check``: a case file as symmoor reads it (SI beside the file's own units) and the
warnings about inputs that are valid but implausible.

Warnings (each a :class:`CaseWarning` naming the field):

* a line's pretension outside 5-40 % of its MBL;
* a line above 60 % of its MBL at rest: at the static equilibrium under the mean wind,
  current and wave drift (:func:`symmoor.model.mean_equilibrium`, static line stiffness);
* a free-floating hull natural period (heave, roll, pitch) where the wave spectrum holds more
  than :data:`SPECTRUM_FRACTION` of its peak density (a wave-frequency resonance);
* a fairlead at rest within :data:`EDGE_MARGIN` of its offset-tension table's edge (the
  dynamic excursion around the mean will leave the table).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .caseio import Table, read_toml
from .display import Units
from .model import build_parts, mean_equilibrium, pose_of
from .units import SUFFIX_TO_SI

__all__ = ["CaseWarning", "case_warnings", "interpreted_keys", "unit_rows", "rest_state",
           "PRETENSION_RANGE", "REST_LIMIT", "SPECTRUM_FRACTION", "EDGE_MARGIN"]

#: plausible pretension, fraction of MBL (a plausibility band for taut and catenary moorings, not a rule)
PRETENSION_RANGE = (0.05, 0.40)
#: largest plausible tension at rest, fraction of MBL (intact dynamic limit is 1/1.67 = 0.60)
REST_LIMIT = 0.60
#: a natural frequency where S(omega) exceeds this fraction of the peak density is "near" Tp
SPECTRUM_FRACTION = 0.10
#: a fairlead whose table margin at rest is below this fraction of the table size is "near"
EDGE_MARGIN = 0.10

#: SI unit label of each case-file unit suffix
_SI_LABEL = {"m": "m", "ft": "m", "in": "m", "mm": "m", "m2": "m^2", "ft2": "m^2",
             "N": "N", "kN": "N", "lbf": "N", "kip": "N", "kips": "N",
             "s": "s", "h": "s", "min": "s", "mps": "m/s", "ftps": "m/s", "knot": "m/s",
             "kts": "m/s", "deg": "rad", "rad": "rad", "kg": "kg", "t": "kg", "slug": "kg",
             "lb": "kg", "Npm": "N/m", "kNpm": "N/m", "lbfpft": "N/m", "kgpm": "kg/m"}


@dataclass(frozen=True)
class CaseWarning:
    """An implausible but valid input: the field it concerns and what is implausible."""

    field: str
    message: str

    def __str__(self) -> str:
        return f"{self.field}: {self.message}"


def interpreted_keys(path: str | Path) -> list[tuple[str, str, str]]:
    """Every key of the case file as ``(qualified key as written, value as written, value in
    SI)``, in file order (lists of tables numbered ``[i]``)."""
    out: list[tuple[str, str, str]] = []

    def walk(t: Table):
        for k, v in t.data.items():
            raw = t.raw_keys.get(k, k)
            here = f"{t.where}.{raw}" if t.where else raw
            if isinstance(v, Table):
                walk(v)
                continue
            if isinstance(v, list) and v and all(isinstance(x, Table) for x in v):
                for x in v:
                    walk(x)
                continue
            unit = raw[len(k) + 1:] if raw != k else ""
            if unit in SUFFIX_TO_SI:
                f = SUFFIX_TO_SI[unit]
                shown = _fmt(_unscale(v, f)) + f" {unit}"
                si = _fmt(v) + f" {_SI_LABEL.get(unit, '')}"
            else:
                shown = si = _fmt(v)
            out.append((here, shown, si))

    walk(read_toml(path))
    return out


def _unscale(v, f):
    return [_unscale(x, f) for x in v] if isinstance(v, list) else v / f


def _fmt(v) -> str:
    if isinstance(v, bool) or isinstance(v, str):
        return repr(v) if isinstance(v, str) else str(v).lower()
    if isinstance(v, list):
        return "[" + ", ".join(_fmt(x) for x in v) + "]"
    if isinstance(v, float | int):
        return f"{v:.6g}"
    return str(v)


def rest_state(case, parts=None) -> dict:
    """The case at rest under its mean load: ``pose`` (6) [m, rad], per line ``tension`` [N],
    ``fraction_MBL`` [-] and ``table_margin`` [-], and the hull's free-floating
    ``natural_periods`` [s]."""
    parts = parts or build_parts(case, 60.0, window=None)
    hull = parts.hull()
    q = pose_of(mean_equilibrium(parts))
    rows = []
    for t in parts.tables:
        r, h = case.mooring.span(t.line, q)
        T = float(t.tension(r, h))
        rows.append({"name": t.line.name, "tension": T, "fraction_MBL": T / t.line.MBL,
                     "table_margin": float(t.guard(r, h))})
    return {"pose": q, "lines": rows, "natural_periods": hull.natural_periods()}


def case_warnings(case, rest: dict | None = None) -> list[CaseWarning]:
    """The warnings of the module docstring for ``case`` (``rest``: :func:`rest_state`)."""
    out = []
    lo, hi = PRETENSION_RANGE
    for i, ln in enumerate(case.mooring.lines):
        f = ln.pretension / ln.MBL
        if not lo <= f <= hi:
            out.append(CaseWarning(f"mooring.line[{i}] ({ln.name}) pretension",
                                   f"{100 * f:.1f} % of MBL lies outside the usual "
                                   f"{100 * lo:.0f}-{100 * hi:.0f} %"))
    rest = rest or rest_state(case)
    for i, r in enumerate(rest["lines"]):
        if r["fraction_MBL"] > REST_LIMIT:
            out.append(CaseWarning(f"mooring.line[{i}] ({r['name']})",
                                   f"{100 * r['fraction_MBL']:.1f} % of MBL at rest under the mean "
                                   f"load (more than {100 * REST_LIMIT:.0f} %, the intact dynamic "
                                   f"limit, before any wave or gust)"))
        if r["table_margin"] < EDGE_MARGIN:
            out.append(CaseWarning(f"mooring.line[{i}] ({r['name']}) fairlead",
                                   f"at rest the fairlead lies {100 * r['table_margin']:.1f} % of its "
                                   f"table's size from the table's edge (less than "
                                   f"{100 * EDGE_MARGIN:.0f} %): the motion around the mean will "
                                   f"leave the table (widen r_margin/h_margin of "
                                   f"symmoor.tables.build_tables)"))
    waves = case.environment.waves
    if waves.Hs > 0:
        wp = 2 * math.pi / waves.Tp
        s_peak = float(waves.spectrum(np.array([wp]))[0])
        for dof, T in rest["natural_periods"].items():
            if dof == "pitch_coupled" or dof not in case.dofs:
                continue
            s = float(waves.spectrum(np.array([2 * math.pi / T]))[0])
            if s_peak > 0 and s > SPECTRUM_FRACTION * s_peak:
                out.append(CaseWarning(f"hull ({dof})",
                                       f"the free-floating {dof} natural period {T:.1f} s lies in "
                                       f"the wave spectrum (S = {100 * s / s_peak:.0f} % of its peak "
                                       f"at Tp = {waves.Tp:g} s): a wave-frequency resonance"))
    return out


def unit_rows(case, U: Units) -> list[tuple[str, str, str]]:
    """Derived quantities per line as ``(what, SI, user units)``: MBL, pretension, anchor radius."""
    rows = []
    for ln in case.mooring.lines:
        ra = math.hypot(ln.anchor[0], ln.anchor[1])
        rows += [(f"{ln.name} MBL", f"{ln.MBL:.6g} N", U.fmt(ln.MBL, "force")),
                 (f"{ln.name} pretension", f"{ln.pretension:.6g} N ({100 * ln.pretension / ln.MBL:.1f} % MBL)",
                  U.fmt(ln.pretension, "force")),
                 (f"{ln.name} anchor radius", f"{ra:.6g} m", U.fmt(ra, "length"))]
    return rows
