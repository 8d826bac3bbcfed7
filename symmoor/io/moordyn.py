"""MoorDyn v2 input files in and out (docs/interop.md).

:func:`read` parses a MoorDyn v2 input file into a :class:`MoorDynSystem`: the symmoor
:class:`~symmoor.mooring.MooringSpec` it describes (built through the case-file reader from
the ``[mooring]`` table that :func:`mooring_toml` writes), plus what only MoorDyn's dynamic
lines use (drag and added-mass coefficients, segment counts, solver options), kept so that a
file read and written back is equivalent. :func:`write` writes a MoorDyn v2 file of a symmoor
case (or of a read system).

Mapping (both ways; SI in MoorDyn files):

* a symmoor line (segments from the anchor to the fairlead) is a chain of MoorDyn lines
  joined by massless ``Free`` points, from a ``Fixed`` point on the seabed to a point on the
  vessel (``Body1`` on a coupled body at the origin, or a ``Coupled`` point);
* a segment's submerged weight is ``w = (mass - rho pi d^2 / 4) g`` with MoorDyn's
  volume-equivalent diameter ``d`` (written as ``d = sqrt(4 (mass - w/g) / (pi rho))``);
* a viscoelastic rope (symmoor's SLS: static stiffness ``AE_inf``, storm stiffness ``E0A``,
  relaxation time ``tau``) is MoorDyn's constant-dynamic-stiffness model ``EA = EA_s|EA_D``,
  ``BA = BA_s|BA_D`` with ``EA_s = AE_inf``, ``EA_D = E0A``, ``BA_D = 0`` and
  ``tau = BA_s (EA_D - EA_s) / EA_D^2`` (a Kelvin-Voigt element ``EA_1 = EA_D EA_s /
  (EA_D - EA_s)`` with dashpot ``BA_s`` in series with ``EA_D``: at constant strain its
  tension relaxes from ``EA_D`` to ``EA_s`` at the rate ``(EA_1 + EA_D) / BA_s``).

What symmoor cannot represent is refused with a :class:`~symmoor.errors.CaseError` naming the
entry: rods, free or several bodies, clump weights and buoys (free points with mass or
volume), lines between two anchors or two vessel points or meeting at a free point with more
than two lines, non-linear (tabulated) or load-dependent EA, Syrope, bending stiffness,
dynamic damping ``BA_D``, bathymetry files, wave or current kinematics, failures, controls,
external loads, fairleads off their anchor's azimuth and anchors off the seabed.

MoorDyn files carry no breaking load and no material. symmoor writes both (and the nominal
diameter and chain grade) as ``symmoor:`` lines in the file's free-form front matter, which
MoorDyn ignores; a file without them gets symmoor's defaults, said in the TOML it converts to.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..caseio import embedded_case_path, si_table
from ..catenary import solve_line
from ..errors import CaseError
from ..kinematics import fairlead_position
from ..lines import GRAVITY, RHO_SEAWATER
from ..lines import chain as chain_segment
from ..lines import polyester as polyester_segment
from ..mooring import MooringSpec

__all__ = [
    "MoorDynSystem",
    "case_toml",
    "dynamic_segment_defaults",
    "mooring_toml",
    "read",
    "sls_damping",
    "sls_tau",
    "volume_diameter",
    "write",
    "write_moordyn_text",
]

#: MoorDyn-C's defaults of the options symmoor maps (docs/inputs.rst, v2 options list)
MOORDYN_G = 9.81
MOORDYN_RHO = 1025.0

#: hydrodynamic coefficients written for symmoor's materials when the source has none:
#: normal drag 2.4 (studless chain) and 1.2 (fibre rope) on the nominal diameter, tangential
#: 1.15 (chain) and 0.008 (rope) (DNV-OS-E301 Ch.2 Sec.2 Table 2), rescaled to MoorDyn's
#: volume-equivalent diameter (Cd on d, CdAx on pi d); added mass 1.0 normal, 0.5 (chain) /
#: 0.0 (rope) tangential (judgement). Internal damping of elastic types: -0.8, i.e. 80 % of
#: critical of a segment's axial mode (MoorDyn's documented negative-BA option; judgement).
_HYDRO = {"chain": (2.4, 1.0, 1.15, 0.5), "polyester": (1.2, 1.0, 0.008, 0.0)}
ELASTIC_BA = -0.8


def sls_tau(EA_s: float, EA_D: float, BA_s: float) -> float:
    """Relaxation time [s] of MoorDyn's constant-dynamic-stiffness viscoelastic line, ``BA_D = 0``.

    ``tau = BA_s (EA_D - EA_s) / EA_D^2`` (MoorDyn docs, viscoelastic line types).
    """
    return BA_s * (EA_D - EA_s) / EA_D ** 2


def sls_damping(EA_s: float, EA_D: float, tau: float) -> float:
    """``BA_s`` [N s] giving relaxation time ``tau`` [s]: the inverse of :func:`sls_tau`."""
    return tau * EA_D ** 2 / (EA_D - EA_s)


def volume_diameter(mass: float, w: float, g: float, rho: float) -> float:
    """Volume-equivalent diameter [m] whose buoyancy turns ``mass`` [kg/m] into weight ``w`` [N/m]."""
    disp = mass - w / g
    if disp <= 0:
        raise CaseError(f"a segment of mass {mass:g} kg/m and submerged weight {w:g} N/m displaces "
                        f"no water; MoorDyn needs a positive diameter")
    return math.sqrt(4.0 * disp / (math.pi * rho))


def dynamic_segment_defaults(seg, g: float, rho: float) -> dict:
    """MoorDyn dynamic properties written for a symmoor segment without carried ones."""
    Cd, Ca, CdAx, CaAx = _HYDRO[seg.material]
    d = volume_diameter(seg.mass, seg.w, g, rho)
    return {"Cd": Cd * seg.diameter / d, "Ca": Ca, "CdAx": CdAx * seg.diameter / (math.pi * d),
            "CaAx": CaAx, "BA": None if seg.E0A is not None else ELASTIC_BA, "EI": 0.0}


# --------------------------------------------------------------------------------------------
# the parsed file
# --------------------------------------------------------------------------------------------
@dataclass
class LineType:
    """One row of LINE TYPES (SI); ``EA_D`` set for the viscoelastic model, ``BA`` as written."""

    name: str
    d: float
    mass: float
    EA: float
    BA: str
    EI: float
    Cd: float
    Ca: float
    CdAx: float
    CaAx: float
    EA_D: float | None = None
    extra: tuple[str, ...] = ()
    row: int = 0


@dataclass
class Point:
    """One row of POINTS: ``kind`` is ``fixed``, ``free`` or ``vessel``; ``r`` as written [m]."""

    id: int
    kind: str
    r: tuple[float, float, float]
    mass: float
    volume: float
    CdA: float
    Ca: float
    row: int = 0


@dataclass
class MDLine:
    """One row of LINES."""

    id: int
    type: str
    a: int
    b: int
    length: float
    nseg: int
    outputs: str
    row: int = 0


@dataclass
class MoorDynSystem:
    """A MoorDyn v2 file as symmoor reads it.

    Attributes
    ----------
    path
        The file read.
    mooring
        :class:`~symmoor.mooring.MooringSpec` (SI) built by the case-file reader from
        :attr:`mooring_table`.
    mooring_table
        The ``[mooring]`` table in case-file form (unit-suffixed keys), as :func:`mooring_toml`
        writes it.
    notes
        What the file did not say and symmoor assumed (defaults of breaking loads, materials).
    segments
        Per symmoor line name, the MoorDyn line ids from the anchor to the fairlead.
    dynamics
        Per ``(line name, segment index)``: the MoorDyn-only properties ``Cd, Ca, CdAx, CaAx``,
        ``BA`` (elastic types), ``EI`` and ``nseg`` (segments of the MoorDyn line).
    options
        MoorDyn options as written, ``{name: value}`` (names as in the file).
    title
        Free-form front matter (without the ``symmoor:`` lines).
    """

    path: str
    mooring: MooringSpec
    mooring_table: dict
    notes: list[str]
    segments: dict[str, list[int]]
    dynamics: dict[tuple[str, int], dict]
    options: dict[str, str]
    title: str = ""
    gravity: float = MOORDYN_G
    density: float = MOORDYN_RHO


# --------------------------------------------------------------------------------------------
# parsing
# --------------------------------------------------------------------------------------------
_SECTIONS = [  # (key, header phrases); checked in this order, like MoorDyn's findStartOfSection
    ("linetypes", ("LINE DICTIONARY", "LINE TYPES")),
    ("rodtypes", ("ROD DICTIONARY", "ROD TYPES")),
    ("bodies", ("BODIES", "BODY LIST", "BODY PROPERTIES")),
    ("rods", ("RODS", "ROD LIST", "ROD PROPERTIES")),
    ("points", ("POINTS", "POINT LIST", "POINT PROPERTIES", "CONNECTION PROPERTIES", "NODE PROPERTIES")),
    ("lines", ("LINES", "LINE LIST", "LINE PROPERTIES")),
    ("failure", ("FAILURE",)),
    ("control", ("CONTROL",)),
    ("external", ("EXTERNAL LOADS",)),
    ("syrope", ("SYROPE IC",)),
    ("options", ("OPTIONS",)),
    ("outputs", ("OUTPUT",)),
]
_TABLES = {"linetypes", "rodtypes", "bodies", "rods", "points", "lines", "failure", "control",
           "external", "syrope"}


def _section_of(line: str) -> str | None:
    if "---" not in line:
        return None
    up = line.upper()
    for key, names in _SECTIONS:
        if any(n in up for n in names):
            return key
    return ""


def _split(text: str, where: str) -> tuple[list[str], dict[str, list[tuple[int, list[str]]]]]:
    """Front matter lines and, per section, its data rows ``(line number, fields)``."""
    front: list[str] = []
    sections: dict[str, list[tuple[int, list[str]]]] = {}
    current: str | None = None
    skip = 0
    for n, raw in enumerate(text.splitlines(), start=1):
        sec = _section_of(raw)
        if sec is not None and (sec or current is not None):
            if sec == "":                       # a dashed line closing a section (or "END" banner)
                current = "_closed"
                continue
            if sec in sections:
                raise CaseError(f"{where}:{n}: section {raw.strip()!r} appears twice")
            current, skip = sec, (2 if sec in _TABLES else 0)
            sections[sec] = []
            continue
        if current is None:
            front.append(raw)
            continue
        if current == "_closed":
            continue
        if skip:                                # column names and units
            skip -= 1
            continue
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        if current == "outputs" and line.upper() == "END":
            current = "_closed"
            continue
        sections[current].append((n, line.split()))
    return front, sections


def _num(s: str, what: str) -> float:
    try:
        v = float(s)
    except ValueError:
        raise CaseError(f"{what} = {s!r} is not a number") from None
    if not math.isfinite(v):
        raise CaseError(f"{what} = {s!r} is not finite")
    return v


def _refuse(where: str, n: int, entry: str, why: str) -> CaseError:
    return CaseError(f"{where}:{n}: {entry}: {why}; symmoor cannot represent it (docs/interop.md)")


def _line_types(rows, where) -> dict[str, LineType]:
    out = {}
    for n, f in rows:
        if len(f) < 10:
            raise CaseError(f"{where}:{n}: line type row needs 10 columns (TypeName Diam Mass/m EA "
                            f"BA/-zeta EI Cd Ca CdAx CaAx), got {len(f)}")
        name = f[0]
        what = f"{where}:{n}: line type {name}"
        ea = f[3].split("|")
        if ea[0].upper().startswith("SYROPE:"):
            raise _refuse(where, n, f"line type {name} EA {f[3]}", "the Syrope rope model")
        if len(ea) > 2:
            raise _refuse(where, n, f"line type {name} EA {f[3]}",
                          "load-dependent dynamic stiffness EA_s|EA_Dc|EA_D_Lm")
        try:
            float(ea[0])
        except ValueError:
            raise _refuse(where, n, f"line type {name} EA {f[3]}",
                          "a non-linear (tabulated) stiffness") from None
        EA = _num(ea[0], f"{what} EA")
        EA_D = _num(ea[1], f"{what} EA_D") if len(ea) == 2 else None
        ba = f[4].split("|")
        if len(ba) > len(ea):
            raise CaseError(f"{what}: BA {f[4]!r} has more |-separated values than EA {f[3]!r}")
        for b in ba:
            try:
                float(b)
            except ValueError:
                raise _refuse(where, n, f"line type {name} BA {f[4]}",
                              "a non-linear (tabulated) damping") from None
        if EA_D is not None:
            if len(ba) == 2 and float(ba[1]) != 0.0:
                raise _refuse(where, n, f"line type {name} BA {f[4]}",
                              "dynamic damping BA_D (symmoor's SLS is MoorDyn's model with BA_D = 0)")
            if not EA_D > EA > 0:
                raise CaseError(f"{what}: EA {f[3]!r} must be EA_s|EA_D with EA_D > EA_s > 0")
        EI = _num(f[5], f"{what} EI")
        if EI != 0.0:
            raise _refuse(where, n, f"line type {name} EI {f[5]}", "bending stiffness")
        Cd, Ca, CdAx, CaAx = (_num(f[k], f"{what} column {k + 1}") for k in range(6, 10))
        lt = LineType(name, _num(f[1], f"{what} Diam"), _num(f[2], f"{what} Mass/m"), EA, f[4], EI,
                      Cd, Ca, CdAx, CaAx, EA_D=EA_D, extra=tuple(f[10:]), row=n)
        for extra, v in zip(("Cl",), lt.extra):
            if _num(v, f"{what} {extra}") != 0.0:
                raise _refuse(where, n, f"line type {name} Cl {v}", "vortex-induced vibration")
        if name in out:
            raise CaseError(f"{what}: the type name appears twice")
        if not (lt.d > 0 and lt.mass > 0 and lt.EA > 0):
            raise CaseError(f"{what}: Diam, Mass/m and EA must be positive, got {f[1]}, {f[2]}, {f[3]}")
        out[name] = lt
    return out


def _bodies(rows, where) -> tuple[float, float, float] | None:
    """Reference point of the one coupled body (the vessel), or None without bodies."""
    ref = None
    for n, f in rows:
        word = f[1].upper() if len(f) > 1 else ""
        if len(f) < 8:
            raise CaseError(f"{where}:{n}: body row needs at least 8 columns, got {len(f)}")
        if not re.fullmatch(r"(COUPLED|CPLD|VESSEL|VES)", word):
            raise _refuse(where, n, f"body {f[0]} ({f[1]})", "a body that is not the coupled vessel "
                          "(free, fixed or pinned bodies)")
        if ref is not None:
            raise _refuse(where, n, f"body {f[0]}", "a second coupled body (symmoor has one hull)")
        angles = [_num(f[k], f"{where}:{n}: body {f[0]} column {k + 1}") for k in (5, 6, 7)]
        if any(a != 0.0 for a in angles):
            raise _refuse(where, n, f"body {f[0]} orientation {f[5]} {f[6]} {f[7]} deg",
                          "a vessel body rotated at rest")
        x0, y0, z0 = (_num(f[k], f"{where}:{n}: body {f[0]} column {k + 1}") for k in (2, 3, 4))
        ref = (x0, y0, z0)
        if any(v != 0.0 for v in ref):
            raise _refuse(where, n, f"body {f[0]} at X0 Y0 Z0 = {f[2]} {f[3]} {f[4]} m",
                          "a vessel body away from the origin (symmoor's hull origin is the body "
                          "reference: shift the file's coordinates so that the body is at 0 0 0)")
    return ref


def _points(rows, where, body) -> dict[int, Point]:
    out = {}
    for n, f in rows:
        if len(f) < 9:
            raise CaseError(f"{where}:{n}: point row needs 9 columns (ID Attachment X Y Z Mass "
                            f"Volume CdA Ca), got {len(f)}")
        pid = int(_num(f[0], f"{where}:{n}: point ID"))
        word = f[1].upper()
        vals = [_num(v, f"{where}:{n}: point {pid} column {k + 3}") for k, v in enumerate(f[2:])]
        if len(f) >= 12 and any(v != 0.0 for v in vals[5:8]):
            raise _refuse(where, n, f"point {pid} external force", "a steady force on a point")
        mass, vol = vals[3], vals[4]
        CdA, Ca = (vals[8], vals[9]) if len(f) >= 12 else (vals[5], vals[6])
        r = (vals[0], vals[1], vals[2])
        if word in ("FIXED", "FIX", "ANCHOR"):
            kind = "fixed"
        elif word in ("POINT", "CONNECT", "CON", "FREE"):
            kind = "free"
            if mass != 0.0 or vol != 0.0:
                raise _refuse(where, n, f"point {pid} (Mass {f[5]} kg, Volume {f[6]} m^3)",
                              "a clump weight or buoy")
        elif word in ("COUPLED", "CPLD", "VESSEL", "VES", "FAIRLEAD"):
            if body is not None:
                raise _refuse(where, n, f"point {pid} ({f[1]})", "a coupled point beside a coupled "
                              "body (fairleads must all move with one vessel)")
            kind = "vessel"
        elif re.fullmatch(r"BODY1", word) and body is not None:
            kind = "vessel"
        else:
            raise _refuse(where, n, f"point {pid} ({f[1]})", "an attachment other than Fixed, Free, "
                          "Coupled or Body1 on the coupled vessel")
        if pid in out:
            raise CaseError(f"{where}:{n}: point {pid} appears twice")
        out[pid] = Point(pid, kind, r, mass, vol, CdA, Ca, n)
    return out


def _lines(rows, where, types, points) -> dict[int, MDLine]:
    out = {}
    for n, f in rows:
        if len(f) < 7:
            raise CaseError(f"{where}:{n}: line row needs 7 columns (ID LineType AttachA AttachB "
                            f"UnstrLen NumSegs LineOutputs), got {len(f)}")
        lid = int(_num(f[0], f"{where}:{n}: line ID"))
        if f[1] not in types:
            raise CaseError(f"{where}:{n}: line {lid}: unknown line type {f[1]!r}; "
                            f"types: {', '.join(types)}")
        ends = []
        for k in (2, 3):
            if not re.fullmatch(r"\d+", f[k]):
                raise _refuse(where, n, f"line {lid} attachment {f[k]}", "a line attached to a rod")
            pid = int(f[k])
            if pid not in points:
                raise CaseError(f"{where}:{n}: line {lid}: attachment {pid} is not a point")
            ends.append(pid)
        length = _num(f[4], f"{where}:{n}: line {lid} UnstrLen")
        nseg = int(_num(f[5], f"{where}:{n}: line {lid} NumSegs"))
        if length <= 0 or nseg < 1:
            raise CaseError(f"{where}:{n}: line {lid}: UnstrLen {f[4]} and NumSegs {f[5]} must be positive")
        out[lid] = MDLine(lid, f[1], ends[0], ends[1], length, nseg, f[6], n)
    return out


def _chains(lines: dict[int, MDLine], points: dict[int, Point], where) -> list[list[tuple[MDLine, bool]]]:
    """Lines grouped into anchor-to-vessel chains: ``[(line, reversed?), ...]`` per chain."""
    at: dict[int, list[int]] = {}
    for ln in lines.values():
        if ln.a == ln.b:
            raise CaseError(f"{where}:{ln.row}: line {ln.id} starts and ends at point {ln.a}")
        at.setdefault(ln.a, []).append(ln.id)
        at.setdefault(ln.b, []).append(ln.id)
    for pid, p in points.items():
        k = len(at.get(pid, []))
        if p.kind == "free" and k != 2:
            raise _refuse(where, p.row, f"free point {pid} joining {k} line(s)",
                          "a free point that is not the joint of two segments")
        if p.kind != "free" and k > 1:
            raise _refuse(where, p.row, f"{p.kind} point {pid} with lines {at[pid]}",
                          "several lines at one anchor or fairlead")
    chains, used = [], set()
    for pid in sorted(p for p in points if points[p].kind == "fixed" and p in at):
        chain, here, lid = [], pid, at[pid][0]
        while True:
            ln = lines[lid]
            rev = ln.b == here
            chain.append((ln, rev))
            used.add(lid)
            here = ln.a if rev else ln.b
            kind = points[here].kind
            if kind == "vessel":
                break
            if kind == "fixed":
                raise _refuse(where, ln.row, f"lines {[c[0].id for c in chain]} from point {pid} "
                              f"to point {here}", "a line between two anchors")
            lid = next(i for i in at[here] if i != lid)
        chains.append(chain)
    for ln in lines.values():
        if ln.id not in used:
            raise _refuse(where, ln.row, f"line {ln.id} (points {ln.a}, {ln.b})",
                          "a line that does not run from an anchor to the vessel")
    return chains


def _meta(front: list[str]) -> tuple[dict, dict, list[str]]:
    """``symmoor:`` lines of the front matter: per type name its fields, per line its ids."""
    types, lines, title = {}, {}, []
    for raw in front:
        s = raw.strip()
        if not s.startswith("symmoor:"):
            if s and "---" not in s:
                title.append(s)
            continue
        f = s[len("symmoor:"):].split()
        if len(f) >= 2 and f[0] == "type":
            types[f[1]] = dict(kv.split("=", 1) for kv in f[2:] if "=" in kv)
        elif len(f) == 3 and f[0] == "line":
            lines[tuple(int(i) for i in f[2].split(","))] = f[1]
    return types, lines, title


def read(path: str | Path) -> MoorDynSystem:
    """Read a MoorDyn v2 input file into a :class:`MoorDynSystem` (SI).

    Raises
    ------
    CaseError
        For a missing file, a malformed row, or an entry symmoor cannot represent; the message
        names the file, the line number and the entry.
    """
    path = Path(path)
    try:
        text = path.read_text()
    except (FileNotFoundError, IsADirectoryError):
        raise CaseError(f"MoorDyn file not found: {path}") from None
    where = str(path)
    front, sec = _split(text, where)
    if "lines" not in sec or "linetypes" not in sec:
        raise CaseError(f"{where}: not a MoorDyn v2 input file (no LINE TYPES and LINES sections)")
    for key, what in (("rodtypes", "rod types"), ("rods", "rods"), ("failure", "failures"),
                      ("control", "line controls"), ("external", "external loads"),
                      ("syrope", "Syrope initial conditions")):
        if sec.get(key):
            n, f = sec[key][0]
            raise _refuse(where, n, f"{what} ({' '.join(f)})", f"{what} in the mooring")
    opts = {}
    for _n, f in sec.get("options", []):
        if len(f) >= 2:
            opts[f[1]] = f[0]
    low = {k.lower(): (k, v) for k, v in opts.items()}
    for key, why in (("seafloorfile", "a bathymetry file"),):
        if key in low:
            raise CaseError(f"{where}: option {low[key][0]} = {low[key][1]}: {why}; symmoor cannot "
                            f"represent it (docs/interop.md)")
    for key in ("wavekin", "currents", "waterkin"):
        if key in low and low[key][1] not in ("0", "0.0", '""', "''"):
            raise CaseError(f"{where}: option {low[key][0]} = {low[key][1]}: wave or current "
                            f"kinematics on the lines; symmoor's quasi-static lines carry none "
                            f"(docs/interop.md)")
    g = _num(low["g"][1], f"{where}: option g") if "g" in low else \
        _num(low["gravity"][1], f"{where}: option gravity") if "gravity" in low else MOORDYN_G
    rho = _num(low["rho"][1], f"{where}: option rho") if "rho" in low else \
        _num(low["wtrdnsty"][1], f"{where}: option WtrDnsty") if "wtrdnsty" in low else MOORDYN_RHO
    cb = _num(low["frictioncoefficient"][1], f"{where}: option FrictionCoefficient") \
        if "frictioncoefficient" in low else 0.0
    types = _line_types(sec["linetypes"], where)
    body = _bodies(sec.get("bodies", []), where)
    points = _points(sec.get("points", []), where, body)
    lines = _lines(sec["lines"], where, types, points)
    chains = _chains(lines, points, where)
    if not chains:
        raise CaseError(f"{where}: no line runs from a Fixed point to the vessel")
    depth = max([-p.r[2] for p in points.values()])
    if "wtrdpth" in low:
        try:
            depth = max(depth, float(low["wtrdpth"][1]))
        except ValueError:
            raise CaseError(f"{where}: option WtrDpth = {low['wtrdpth'][1]}: a bathymetry file; "
                            f"symmoor cannot represent it (docs/interop.md)") from None
    meta_types, meta_lines, title = _meta(front)
    table, notes, seg_ids, dyn = _mooring_table(chains, types, points, depth, cb, g, rho, meta_types,
                                                meta_lines, where)
    mooring = MooringSpec.from_table(si_table({"mooring": table}).table("mooring"))
    return MoorDynSystem(where, mooring, table, notes, seg_ids, dyn, opts, "\n".join(title), g, rho)


def _seg_entry(lt: LineType, ln: MDLine, g, rho, meta, where) -> tuple[dict, list[str]]:
    """Case-file table of one segment (unit-suffixed keys) and what was assumed."""
    notes = []
    w = (lt.mass - rho * math.pi * lt.d ** 2 / 4.0) * g
    visco = lt.EA_D is not None
    material = meta.get("material", "polyester" if visco else "chain")
    if material not in ("chain", "polyester"):
        raise CaseError(f"{where}: symmoor: type {lt.name} material={material!r} is not chain or polyester")
    if material == "polyester" and not visco:
        raise CaseError(f"{where}:{lt.row}: line type {lt.name} is marked polyester but its EA "
                        f"{lt.EA:g} is not viscoelastic EA_s|EA_D")
    if "diameter_m" in meta:
        dnom = float(meta["diameter_m"])
    elif material == "chain":
        dnom = lt.d / 1.8          # studless chain: volume-equivalent diameter 1.8 d (MoorPy's rule)
        notes.append(f"line type {lt.name}: nominal chain diameter {dnom:.4g} m = Diam / 1.8")
    else:
        dnom = lt.d
        notes.append(f"line type {lt.name}: nominal rope diameter taken as Diam = {dnom:.4g} m")
    e = {"name": lt.name, "material": material, "diameter_m": dnom, "length_m": ln.length}
    if "MBL_N" in meta:
        mbl = float(meta["MBL_N"])
    else:
        mbl = chain_segment("_", dnom, 1.0).MBL if material == "chain" else polyester_segment("_", dnom, 1.0).MBL
        notes.append(f"line type {lt.name}: MBL {mbl:.6g} N is symmoor's {material} default for "
                     f"{dnom * 1e3:.1f} mm (MoorDyn files carry no breaking load): check it")
    if material == "chain":
        e["grade"] = meta.get("grade", "R5")
        e["MBL_N"] = mbl
    else:
        EA_D = lt.EA_D
        assert EA_D is not None          # a polyester type is viscoelastic (checked above)
        BA_s = float(lt.BA.split("|")[0])
        if BA_s < 0:       # a damping ratio: MoorDyn's BA = -zeta (L/N) sqrt(EA m) per segment
            BA_s = -BA_s * ln.length / ln.nseg * math.sqrt(lt.EA * lt.mass)
            notes.append(f"line {ln.id}: BA_s = {lt.BA.split('|')[0]} (fraction of critical) is "
                         f"{BA_s:.6g} N s for {ln.nseg} segments")
        if BA_s <= 0:
            raise CaseError(f"{where}:{lt.row}: line type {lt.name}: BA_s {lt.BA} must be positive "
                            f"for a viscoelastic line (relaxation time BA_s (EA_D - EA_s)/EA_D^2)")
        e["MBL_N"] = mbl
        e["E0A_over_MBL"] = EA_D / mbl
        e["AEinf_over_MBL"] = lt.EA / mbl
        e["tau_s"] = sls_tau(lt.EA, EA_D, BA_s)
    e["EA_N"] = lt.EA
    e["mass_kgpm"] = lt.mass
    e["w_Npm"] = w
    if g != GRAVITY:
        notes.append(f"line type {lt.name}: submerged weight uses the file's g = {g:g} m/s^2")
    return e, notes


def _mooring_table(chains, types, points, depth, cb, g, rho, meta_types, meta_lines, where):
    lines_t, notes, seg_ids, dyn = [], [], {}, {}
    for k, chain in enumerate(chains):
        ids = tuple(c[0].id for c in chain)
        name = meta_lines.get(ids, f"line{k + 1}")
        first, last = chain[0], chain[-1]
        anchor = points[first[0].b if first[1] else first[0].a]
        fair = points[last[0].a if last[1] else last[0].b]
        ax, ay, az = anchor.r
        fx, fy, fz = fair.r
        ra, rf = math.hypot(ax, ay), math.hypot(fx, fy)
        ha = az + depth                             # anchor height above the (flat) seabed
        if abs(ha) <= 1e-6 * max(depth, 1.0):
            ha = 0.0
        if ha < 0:
            raise _refuse(where, anchor.row, f"point {anchor.id} at z = {az:g} m (line {ids[0]})",
                          f"an anchor below the seabed (water depth {depth:g} m)")
        if ra <= 0:
            raise _refuse(where, anchor.row, f"point {anchor.id}", "an anchor under the vessel origin")
        if rf > 0 and (abs(fx * ay - fy * ax) / ra > 1e-6 * max(ra, 1.0) or fx * ax + fy * ay <= 0):
            raise _refuse(where, fair.row, f"point {fair.id} ({fx:g}, {fy:g}) with anchor point "
                          f"{anchor.id} ({ax:g}, {ay:g})",
                          "a fairlead off its anchor's azimuth from the vessel origin")
        if fz >= 0 or -fz >= depth:
            raise CaseError(f"{where}:{fair.row}: point {fair.id}: fairlead z = {fz:g} m must be "
                            f"below the water line and above the seabed ({-depth:g} m)")
        segs = []
        for j, (ln, _rev) in enumerate(chain):
            lt = types[ln.type]
            e, nts = _seg_entry(lt, ln, g, rho, meta_types.get(lt.name, {}), where)
            segs.append(e)
            notes += [n for n in nts if n not in notes]
            dyn[(name, j)] = {"Cd": lt.Cd, "Ca": lt.Ca, "CdAx": lt.CdAx, "CaAx": lt.CaAx,
                              "BA": None if lt.EA_D is not None else lt.BA, "EI": lt.EI,
                              "nseg": ln.nseg, "outputs": ln.outputs}
        entry = {"name": name, "azimuth_deg": math.degrees(math.atan2(ay, ax)),
                 "fairlead_radius_m": rf, "fairlead_depth_m": -fz, "anchor_radius_m": ra}
        if ha:
            entry["anchor_height_m"] = ha
        entry["segment"] = segs
        lines_t.append(entry)
        seg_ids[name] = list(ids)
    table = {"water_depth_m": depth, "seabed_friction": cb, "line": lines_t}
    return table, notes, seg_ids, dyn


# --------------------------------------------------------------------------------------------
# TOML of the mooring part
# --------------------------------------------------------------------------------------------
def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(float(v)) if isinstance(v, float) else str(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    raise TypeError(v)


def _toml_table(prefix: str, table: dict, out: list[str]) -> None:
    subs = []
    for k, v in table.items():
        if isinstance(v, list) and v and isinstance(v[0], dict):
            subs.append((k, v))
        else:
            out.append(f"{k} = {_toml_value(v)}")
    for k, arr in subs:
        for t in arr:
            out.append("")
            out.append(f"[[{prefix}.{k}]]")
            _toml_table(f"{prefix}.{k}", t, out)


def mooring_toml(system: MoorDynSystem) -> str:
    """The ``[mooring]`` part of a case file (SI keys) for a read MoorDyn system."""
    out = ["[mooring]"]
    _toml_table("mooring", system.mooring_table, out)
    return "\n".join(out) + "\n"


def _without_mooring(text: str) -> str:
    """A case file's text without its ``[mooring]`` tables (kept: comments and other sections)."""
    keep, drop = [], False
    for line in text.splitlines():
        m = re.match(r"\s*\[\[?\s*([A-Za-z0-9_.]+)\s*\]\]?", line)
        if m:
            drop = m.group(1) == "mooring" or m.group(1).startswith("mooring.")
        if not drop:
            keep.append(line)
    return "\n".join(keep).rstrip() + "\n"


def case_toml(system: MoorDynSystem, rest_from: str | Path | None = None) -> str:
    """A case file of a read MoorDyn system: its mooring, and the rest copied from ``rest_from``.

    Without ``rest_from`` the file holds the mooring only and says which sections the user must
    add (``[hull]``, ``[environment]``; ``[run]`` and ``[rope]`` are optional).
    """
    head = [f"# Case file converted by symmoor from the MoorDyn v2 file {system.path}",
            "# The [mooring] tables below come from that file (SI units, keys with _m, _N, ...)."]
    if system.title:
        head += [f"# Its front matter: {t}" for t in system.title.splitlines()]
    if system.notes:
        head.append("# Assumed where the MoorDyn file says nothing (check these values):")
        head += [f"#   {n}" for n in system.notes]
    head.append("# MoorDyn-only properties (drag, added mass, segment counts, solver options) are "
                "not used by symmoor's quasi-static lines.")
    if rest_from is None:
        head += ["#", "# TO FILL IN: a case also needs [hull] and [environment] (see docs/case-file.md",
                 "# or the embedded case symmoor/cases/kim2010_spar.toml); [run] and [rope] are optional.",
                 'title = "mooring converted from MoorDyn"', ""]
        return "\n".join(head) + "\n" + mooring_toml(system)
    src = embedded_case_path() if str(rest_from) == "paper" else Path(rest_from)
    try:
        rest = src.read_text()
    except FileNotFoundError:
        raise CaseError(f"--rest-from case file not found: {src}") from None
    head += ["#", (f"# Every section other than [mooring] is copied from {src}: replace it with your "
             "own hull, environment and run settings."), ""]
    return "\n".join(head) + "\n" + _without_mooring(rest) + "\n" + mooring_toml(system)


# --------------------------------------------------------------------------------------------
# writing
# --------------------------------------------------------------------------------------------
def _g(v: float) -> str:
    return repr(float(v))


def write(case, path: str | Path, *, segment_length: float = 50.0, options: dict | None = None,
          system: MoorDynSystem | None = None) -> Path:
    """Write a MoorDyn v2 input file of a symmoor case's mooring.

    Parameters
    ----------
    case
        A :class:`~symmoor.case.Case`, a :class:`~symmoor.mooring.MooringSpec` or a
        :class:`MoorDynSystem` (written back with its carried MoorDyn-only properties).
    path
        Output file; written whole or not at all.
    segment_length
        Target length of MoorDyn's line segments [m] where the source has no segment count.
    options
        Extra or overriding MoorDyn options ``{name: value}``.
    system
        Carried MoorDyn-only properties to use (set automatically when ``case`` is a
        :class:`MoorDynSystem`).

    Returns
    -------
    Path
        ``path``.
    """
    text = write_moordyn_text(case, segment_length=segment_length, options=options, system=system)
    path = Path(path)
    tmp = path.with_name(path.name + ".part")
    tmp.write_text(text)
    tmp.replace(path)
    return path


def write_moordyn_text(case, *, segment_length: float = 50.0, options: dict | None = None,
                       system: MoorDynSystem | None = None, taus: dict | None = None,
                       pose=None) -> str:
    """Text of the MoorDyn v2 file :func:`write` writes; ``taus`` overrides the SLS relaxation
    time per line name [s] (used to relax MoorDyn's initial state with a short-tau copy);
    ``pose`` places the free joints' initial guesses on the catenary with the hull there."""
    if isinstance(case, MoorDynSystem):
        system, mooring = case, case.mooring
        title = case.title.splitlines()[0] if case.title else "symmoor"
    elif isinstance(case, MooringSpec):
        mooring, title = case, "symmoor mooring"
    else:
        mooring, title = case.mooring, case.title
    if not (segment_length > 0):
        raise CaseError(f"segment_length must be positive, got {segment_length!r}")
    require_plain(mooring, "a MoorDyn file")
    g = system.gravity if system else GRAVITY
    rho = system.density if system else RHO_SEAWATER
    types: dict[str, tuple] = {}          # name -> (row fields, meta)
    type_of: dict[tuple[str, int], str] = {}
    for ln in mooring.lines:
        for j, s in enumerate(ln.segments):
            dyn = (system.dynamics.get((ln.name, j)) if system else None) or \
                dynamic_segment_defaults(s, g, rho)
            d = volume_diameter(s.mass, s.w, g, rho)
            tau = (taus or {}).get(ln.name, s.tau)
            if s.E0A is not None:
                if tau is None:
                    raise CaseError(f"line {ln.name}: segment {s.name} is viscoelastic but has no "
                                    f"relaxation time tau")
                EA, BA = f"{_g(s.EA)}|{_g(s.E0A)}", f"{_g(sls_damping(s.EA, s.E0A, tau))}|0"
            else:
                EA, BA = _g(s.EA), str(dyn["BA"])
            row = (_g(d), _g(s.mass), EA, BA, _g(dyn.get("EI", 0.0)), _g(dyn["Cd"]), _g(dyn["Ca"]),
                   _g(dyn["CdAx"]), _g(dyn["CaAx"]))
            meta = f"material={s.material} diameter_m={_g(s.diameter)} MBL_N={_g(s.MBL)}"
            name = s.name
            copy = 2
            while name in types and types[name] != (row, meta):
                name, copy = f"{s.name}_{copy}", copy + 1
            types[name] = (row, meta)
            type_of[(ln.name, j)] = name
    out = ["--------------------- MoorDyn Input File ------------------------------------",
           f"{title}",
           "Written by symmoor (docs/interop.md). The symmoor: lines below carry what MoorDyn does",
           "not read (material, nominal diameter, breaking load, line names) for the way back."]
    for name, (_row, meta) in types.items():
        out.append(f"symmoor: type {name} {meta}")
    pid = 0
    points: list[tuple[int, str, np.ndarray]] = []
    lines: list[tuple[int, str, int, int, float, int, str]] = []
    for ln in mooring.lines:
        a, fb = np.asarray(ln.anchor, float), np.asarray(ln.fairlead_body, float)
        joints = line_joints(mooring, ln, pose)
        pid += 1
        points.append((pid, "Fixed", a))
        ids = []
        for j, s in enumerate(ln.segments):
            start = pid
            if j < len(ln.segments) - 1:
                pid += 1
                points.append((pid, "Free", joints[j]))
            else:
                pid += 1
                points.append((pid, "Body1", fb))
            given = system.dynamics.get((ln.name, j)) if system else None
            nseg = given["nseg"] if given else max(1, math.ceil(s.length / segment_length))
            lines.append((len(lines) + 1, type_of[(ln.name, j)], start, pid, s.length, nseg,
                          given["outputs"] if given else "-"))
            ids.append(len(lines))
        out.append(f"symmoor: line {ln.name} {','.join(map(str, ids))}")
    out += ["---------------------- LINE TYPES ----------------------------------------------------------",
            "TypeName  Diam  Mass/m  EA  BA/-zeta  EI  Cd  Ca  CdAx  CaAx",
            "(name)  (m)  (kg/m)  (N)  (N-s/-)  (N-m^2)  (-)  (-)  (-)  (-)"]
    for name, (row, _m) in types.items():
        out.append("  ".join((name,) + row))
    out += ["---------------------- BODIES ------------------------------------------------------------",
            "ID  Attachment  X0  Y0  Z0  r0  p0  y0  Mass  CG*  I*  Volume  CdA*  Ca*",
            "(#)  (word)  (m)  (m)  (m)  (deg)  (deg)  (deg)  (kg)  (m)  (kg-m^2)  (m^3)  (m^2)  (-)",
            "1  Coupled  0  0  0  0  0  0  0  0  0  0  0  0",
            "---------------------- POINTS ------------------------------------------------------------",
            "ID  Attachment  X  Y  Z  Mass  Volume  CdA  Ca",
            "(#)  (word/ID)  (m)  (m)  (m)  (kg)  (m^3)  (m^2)  (-)"]
    for i, kind, p in points:
        out.append(f"{i}  {kind}  {_g(p[0])}  {_g(p[1])}  {_g(p[2])}  0  0  0  0")
    out += ["---------------------- LINES -------------------------------------------------------------",
            "ID  LineType  AttachA  AttachB  UnstrLen  NumSegs  LineOutputs",
            "(#)  (name)  (ID)  (ID)  (m)  (-)  (-)"]
    for lr in lines:
        out.append(f"{lr[0]}  {lr[1]}  {lr[2]}  {lr[3]}  {_g(lr[4])}  {lr[5]}  {lr[6]}")
    opts = {"writeLog": "0", "g": _g(g), "rho": _g(rho), "WtrDpth": _g(mooring.water_depth)}
    if mooring.cb > 0:
        opts["FrictionCoefficient"] = _g(mooring.cb)
    opts.update({"dtM": _g(_time_step(mooring, system, segment_length)), "TmaxIC": "100", "dtIC": "2",
                 "threshIC": "1e-5", "CdScaleIC": "1", "tScheme": "RK4"})
    if system:
        low = {k.lower(): k for k in opts}
        for k, v in system.options.items():
            opts.pop(low.get(k.lower(), k), None)
            opts[k] = v
    for k, v in (options or {}).items():
        opts[k] = str(v)
    out.append("---------------------- OPTIONS -----------------------------------------------------------")
    out += [f"{v}  {k}" for k, v in opts.items()]
    out.append("---------------------- OUTPUTS -----------------------------------------------------------")
    out += [f"FairTen{row[0]}" for row in lines if row[3] in {p[0] for p in points if p[1] == "Body1"}]
    out += ["END", "------------------------- need this line -------------------------------------", ""]
    return "\n".join(out)


def require_plain(mooring, what: str) -> None:
    """A :class:`CaseError` naming the line when a line has features ``what`` does not map yet:
    point bodies (clump weights, buoys) or a sloped seabed."""
    for ln in mooring.lines:
        extra = [k for k, v in (("[[mooring.line.point]] bodies", ln.points),
                                ("seabed_slope", ln.seabed_slope_deg)) if v]
        if extra:
            raise CaseError(f"line {ln.name!r}: {', '.join(extra)} cannot be written to {what} yet "
                            f"(docs/interop.md)")


def line_joints(mooring, line, pose=None) -> list[np.ndarray]:
    """Global positions [m] of the joints between a line's segments (static catenary) with the
    hull at ``pose`` (default zero offset)."""
    a = np.asarray(line.anchor, float)
    fb = np.asarray(line.fairlead_body if pose is None else fairlead_position(pose, line.fairlead_body), float)
    r = float(np.hypot(*(fb[:2] - a[:2])))
    e = (fb[:2] - a[:2]) / r
    s_, x_, z_ = solve_line(line.items, r, fb[2] - a[2], mooring.cb, n_points=400,
                            **line.catenary_kwargs).profile
    out = []
    for cum in np.cumsum([s.length for s in line.segments])[:-1]:
        x, z = float(np.interp(cum, s_, x_)), float(np.interp(cum, s_, z_))
        out.append(np.array([a[0] + x * e[0], a[1] + x * e[1], a[2] + z]))
    return out


def _time_step(mooring, system, segment_length) -> float:
    """MoorDyn time step: 1/5 of the shortest segment's axial wave transit, at its storm stiffness."""
    dt = math.inf
    for ln in mooring.lines:
        for j, s in enumerate(ln.segments):
            dyn = system.dynamics.get((ln.name, j)) if system else None
            n = dyn["nseg"] if dyn else max(1, math.ceil(s.length / segment_length))
            c = math.sqrt((s.E0A or s.EA) / s.mass)
            dt = min(dt, 0.2 * (s.length / n) / c)
    return float(f"{dt:.2g}")

