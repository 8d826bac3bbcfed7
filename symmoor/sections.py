"""A spar hull as a stack of sections: tanks, a truss with heave plates, and topsides.

A :class:`SectionStack` lists the hull's sections from the keel up (hard tank, truss, soft
tank of a truss spar; any number of tanks and trusses), the topsides, and where the variable
(water) ballast goes. Everything the rigid-body model needs follows from it, numerically:

* buoyancy: displaced volume, centre of buoyancy, waterplane area and inertia
  (:meth:`SectionStack.hydrostatics`);
* mass: section structures, fixed ballast (its height from its specific gravity), heave
  plates, topsides, and the variable ballast that closes ``weight + mooring pull = buoyancy``
  (:meth:`SectionStack.mass_properties`);
* Morison strips over the real wetted length, with each section's drag width and added and
  inertia areas per unit height (:meth:`SectionStack.strips`);
* heave: added mass of the exposed tank faces and of the heave plates, the Froude-Krylov and
  added-mass excitation of each face and plate, the plates' drag areas
  (:meth:`SectionStack.heave_faces`);
* wind: the topsides' and the freeboard's projected areas and their centroid
  (:meth:`SectionStack.wind`).

Axes: ``z`` up from the still-water line, the hull's axis at ``x = y = 0``. SI units.

Formulas (docs/hull.md)
-----------------------
* Heave added mass of a thin plate: ``A_33 = rho C_A V_R`` with ``V_R = (pi/4) a^2 b`` for a
  rectangle ``a x b`` (``a <= b``) and ``C_A(b/a)`` from DNV-RP-C205 (2010) Table D-2
  (0.579 for a square), and ``V_R = (4/3) pi r^3``, ``C_A = 2/pi`` for a disc, i.e.
  ``(8/3) rho r^3`` (Newman, Marine Hydrodynamics, 1977, section 4.13).
* Each exposed horizontal face of a tank (the keel, a face on a truss): one side of a disc,
  ``(4/3) rho R^3``.
* Inertia of a uniform solid cylinder ``m (R^2/4 + L^2/12)`` about a horizontal axis through
  its centre, ``m R^2 / 2`` about its axis; of a truss structure ``m (b^2/4 + L^2/12)`` and
  ``m b^2/2`` (mass on the four legs at the corners of a square of side ``b``); of a square
  plate of side ``a``: ``m a^2/12``, ``m a^2/6``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .constants import RHO_WATER, G
from .errors import CaseError, ModelError

__all__ = [
    "RECT_PLATE_CA",
    "HeaveFace",
    "HeavePlate",
    "Hydrostatics",
    "MassItem",
    "MassProperties",
    "SectionStack",
    "StripTable",
    "Tank",
    "Topsides",
    "Truss",
    "disc_face_added_mass",
    "plate_added_mass",
    "rectangular_plate_ca",
]

#: DNV-RP-C205 (2010) Table D-2, thin rectangular plate in heave: ``(b/a, C_A)`` with
#: ``A_33 = rho C_A (pi/4) a^2 b``
RECT_PLATE_CA = ((1.00, 0.579), (1.25, 0.642), (1.50, 0.704), (1.59, 0.719), (2.00, 0.757),
                 (2.50, 0.801), (3.00, 0.830), (3.17, 0.840), (4.00, 0.872), (5.00, 0.897),
                 (6.25, 0.917), (8.00, 0.934), (10.00, 0.947))


def rectangular_plate_ca(aspect: float) -> float:
    """``C_A`` of a thin rectangular plate of side ratio ``b/a >= 1`` (DNV-RP-C205 Table D-2).

    Linear between the tabulated ratios; above 10 it tends to 1 as ``1 - 0.53 a/b`` (the
    table's last entry, 0.947 at 10, and its limit 1.0)."""
    if not aspect >= 1.0:
        raise ValueError(f"plate side ratio b/a must be >= 1, got {aspect!r}")
    r, c = np.array(RECT_PLATE_CA).T
    if aspect <= r[-1]:
        return float(np.interp(aspect, r, c))
    return 1.0 - (1.0 - c[-1]) * r[-1] / aspect


def plate_added_mass(width: float, shape: str = "square", rho: float = RHO_WATER,
                     coefficient: float | None = None, length: float | None = None) -> float:
    """Heave added mass [kg] of a thin plate in unbounded fluid.

    ``shape="square"`` (side ``width``; ``length`` for a rectangle): ``rho C_A (pi/4) a^2 b``,
    ``C_A`` from DNV-RP-C205 Table D-2 unless ``coefficient`` is given; ``shape="disc"``
    (diameter ``width``): ``rho C_A (4/3) pi r^3`` with ``C_A = 2/pi`` by default, i.e.
    ``(8/3) rho r^3`` (Newman 1977).
    """
    if shape == "disc":
        r = 0.5 * width
        ca_ = 2.0 / math.pi if coefficient is None else coefficient
        return rho * ca_ * 4.0 / 3.0 * math.pi * r**3
    if shape != "square":
        raise ValueError(f"plate shape must be 'square' or 'disc', got {shape!r}")
    a, b = sorted((width, width if length is None else length))
    ca_ = rectangular_plate_ca(b / a) if coefficient is None else coefficient
    return rho * ca_ * math.pi / 4.0 * a * a * b


def disc_face_added_mass(diameter: float, rho: float = RHO_WATER) -> float:
    """One side of a disc: ``(4/3) rho R^3`` [kg], half of Newman's ``(8/3) rho R^3``."""
    return 4.0 / 3.0 * rho * (0.5 * diameter) ** 3


def _positive(where: str, **values):
    for k, v in values.items():
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise CaseError(f"{where}.{k} must be positive, got {v!r}")


def _nonnegative(where: str, **values):
    for k, v in values.items():
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0):
            raise CaseError(f"{where}.{k} must not be negative, got {v!r}")


@dataclass(frozen=True)
class Tank:
    """A closed cylindrical section (hard tank, soft tank, or a simple hull).

    Attributes
    ----------
    name
    diameter, length
        [m].
    weight
        Structure (steel) weight [N], spread uniformly over the tank's volume.
    ballast_weight, ballast_specific_gravity
        Fixed ballast [N] and its specific gravity [-]; it fills the tank from its bottom
        to the height ``W / (g SG rho_w A)``.
    drag_coefficient, added_mass_coefficient, inertia_coefficient
        Morison ``C_d``, ``C_a``, ``C_M`` (``None``: ``1 + C_a``) of the strips [-].
    n_strips
        Morison strips over the tank's wetted length.
    """

    name: str
    diameter: float
    length: float
    weight: float = 0.0
    ballast_weight: float = 0.0
    ballast_specific_gravity: float = 3.0
    drag_coefficient: float = 1.0
    added_mass_coefficient: float = 1.0
    inertia_coefficient: float | None = None
    n_strips: int = 8

    def __post_init__(self):
        w = f"hull.section {self.name!r}"
        _positive(w, diameter=self.diameter, length=self.length,
                  ballast_specific_gravity=self.ballast_specific_gravity)
        _nonnegative(w, weight=self.weight, ballast_weight=self.ballast_weight,
                     drag_coefficient=self.drag_coefficient,
                     added_mass_coefficient=self.added_mass_coefficient)
        if self.n_strips < 1:
            raise CaseError(f"{w}.n_strips must be >= 1, got {self.n_strips!r}")

    @property
    def area(self) -> float:
        """Cross-section ``pi D^2/4`` [m^2]."""
        return math.pi * self.diameter**2 / 4.0

    @property
    def c_m(self) -> float:
        """Morison inertia coefficient [-]."""
        return 1.0 + self.added_mass_coefficient if self.inertia_coefficient is None \
            else self.inertia_coefficient


@dataclass(frozen=True)
class HeavePlate:
    """A thin horizontal plate on a truss, centred on the hull's axis.

    Attributes
    ----------
    depth
        Below the still-water line [m] (> 0).
    width
        Side (square) or diameter (disc) [m].
    shape
        ``"square"`` or ``"disc"``.
    weight
        [N].
    added_mass_coefficient
        ``C_A``; ``None``: DNV-RP-C205 Table D-2 (square 0.579, disc 2/pi).
    drag_coefficient
        Heave drag ``C_D`` on the plate area [-].
    """

    depth: float
    width: float
    shape: str = "square"
    weight: float = 0.0
    added_mass_coefficient: float | None = None
    drag_coefficient: float = 1.2

    def __post_init__(self):
        _positive("hull.section.plate", depth=self.depth, width=self.width)
        _nonnegative("hull.section.plate", weight=self.weight, drag_coefficient=self.drag_coefficient)
        if self.shape not in ("square", "disc"):
            raise CaseError(f"hull.section.plate_shape = {self.shape!r} is not one of "
                            f"['disc', 'square']")
        if self.added_mass_coefficient is not None:
            _positive("hull.section.plate", added_mass_coefficient=self.added_mass_coefficient)

    @property
    def area(self) -> float:
        """Plan area [m^2]."""
        return self.width**2 if self.shape == "square" else math.pi * self.width**2 / 4.0

    def added_mass(self, rho: float) -> float:
        """Heave added mass [kg] (:func:`plate_added_mass`)."""
        return plate_added_mass(self.width, self.shape, rho, self.added_mass_coefficient)


@dataclass(frozen=True)
class Truss:
    """An open truss section: vertical legs, braces and heave plates.

    Attributes
    ----------
    name
    length
        [m].
    leg_spacing
        Side of the square at whose corners the legs stand [m].
    weight
        Structure weight [N] (legs and braces), on the legs.
    leg_count, leg_diameter
        Vertical legs (chords), each running the section's length [-, m].
    brace_diameter, brace_length
        Braces' diameter [m] and their total length [m] (horizontal and diagonal members
        together), smeared over the section's height; half of them cross a horizontal flow
        (the braces on the two faces normal to it).
    drag_coefficient, added_mass_coefficient
        Morison ``C_d``, ``C_a`` of the members (``C_M = 1 + C_a``) [-].
    plates
        :class:`HeavePlate` s.
    n_strips
        Morison strips over the length.
    """

    name: str
    length: float
    leg_spacing: float
    weight: float = 0.0
    leg_count: int = 4
    leg_diameter: float = 3.0
    brace_diameter: float = 1.5
    brace_length: float = 0.0
    drag_coefficient: float = 1.0
    added_mass_coefficient: float = 1.0
    plates: tuple[HeavePlate, ...] = ()
    n_strips: int = 6

    def __post_init__(self):
        w = f"hull.section {self.name!r}"
        _positive(w, length=self.length, leg_spacing=self.leg_spacing,
                  leg_diameter=self.leg_diameter, brace_diameter=self.brace_diameter)
        _nonnegative(w, weight=self.weight, brace_length=self.brace_length,
                     drag_coefficient=self.drag_coefficient,
                     added_mass_coefficient=self.added_mass_coefficient)
        if self.leg_count < 1 or self.n_strips < 1:
            raise CaseError(f"{w}: leg_count and n_strips must be >= 1, got "
                            f"{self.leg_count!r}, {self.n_strips!r}")

    def member_area_per_height(self, direction: str) -> float:
        """Displaced member area per unit height [m^2]: ``"vertical"`` counts every member's
        volume, ``"horizontal"`` only the legs and the half of the braces normal to a flow."""
        legs = self.leg_count * math.pi * self.leg_diameter**2 / 4.0
        braces = math.pi * self.brace_diameter**2 / 4.0 * self.brace_length / self.length
        return legs + (braces if direction == "vertical" else 0.5 * braces)

    @property
    def drag_width(self) -> float:
        """``sum C_d D`` of the members a horizontal flow crosses, per unit height [m]."""
        legs = self.leg_count * self.leg_diameter
        braces = 0.5 * self.brace_diameter * self.brace_length / self.length
        return self.drag_coefficient * (legs + braces)

    @property
    def volume(self) -> float:
        """Members' displaced volume [m^3] (closed members; plates are thin)."""
        return self.member_area_per_height("vertical") * self.length


@dataclass(frozen=True)
class Topsides:
    """Deck and facilities above the hull.

    Attributes
    ----------
    weight
        [N].
    cg_height
        Centre of gravity above the still-water line [m].
    gyradius, yaw_gyradius
        Radii of gyration about horizontal axes and about the vertical through its CG [m].
    width, bottom, height
        Projected wind area: ``width x height`` [m] from ``bottom`` [m] above the still-water
        line.
    shape_coefficient
        Wind ``C_s`` of the topsides [-] (1.0: API RP 2SK, sides of buildings).
    hull_shape_coefficient
        Wind ``C_s`` of the hull's freeboard [-] (0.5: API RP 2SK, cylindrical shapes).
    """

    weight: float
    cg_height: float
    gyradius: float
    yaw_gyradius: float
    width: float
    bottom: float
    height: float
    shape_coefficient: float = 1.0
    hull_shape_coefficient: float = 0.5

    def __post_init__(self):
        _nonnegative("hull.topsides", weight=self.weight, gyradius=self.gyradius,
                     yaw_gyradius=self.yaw_gyradius, width=self.width, height=self.height,
                     bottom=self.bottom, shape_coefficient=self.shape_coefficient,
                     hull_shape_coefficient=self.hull_shape_coefficient)
        if not math.isfinite(self.cg_height):
            raise CaseError(f"hull.topsides.cg_height must be finite, got {self.cg_height!r}")


@dataclass(frozen=True)
class MassItem:
    """One mass of the hull: ``mass`` [kg] at ``z`` [m] with inertias about its own CG
    about a horizontal axis (``Ixx``) and the vertical (``Izz``) [kg m^2]."""

    name: str
    mass: float
    z: float
    Ixx: float
    Izz: float


@dataclass(frozen=True)
class MassProperties:
    """Total mass [kg], CG elevation ``z_G`` [m] and inertias about G [kg m^2]."""

    mass: float
    z_G: float
    Ixx: float
    Iyy: float
    Izz: float
    items: tuple[MassItem, ...] = ()


@dataclass(frozen=True)
class Hydrostatics:
    """Displaced volume [m^3], centre of buoyancy ``z_B`` [m], waterplane area [m^2] and its
    second moment about a horizontal axis through the hull's axis [m^4]."""

    volume: float
    z_B: float
    waterplane_area: float
    waterplane_inertia: float


@dataclass(frozen=True)
class StripTable:
    """Morison strips: centres ``z`` [m] (< 0), heights ``dz`` [m], drag width ``sum C_d D``
    [m], added area ``sum C_a A`` [m^2] and inertia area ``sum C_M A`` [m^2] per unit height."""

    z: np.ndarray
    dz: np.ndarray
    drag_width: np.ndarray
    added_area: np.ndarray
    inertia_area: np.ndarray


@dataclass(frozen=True)
class HeaveFace:
    """A horizontal face loaded in heave.

    ``depth`` [m] below the still-water line; ``pressure_area`` [m^2] signed (+ a face looking
    down, pressed up; - a face looking up; 0 a thin plate); ``added_mass`` [kg]; ``drag_area``
    ``C_D A`` [m^2] of a plate (0 for a tank face)."""

    name: str
    depth: float
    pressure_area: float
    added_mass: float
    drag_area: float = 0.0


@dataclass(frozen=True)
class SectionStack:
    """The hull's sections from the keel up, the topsides and the variable ballast.

    Attributes
    ----------
    sections
        :class:`Tank` and :class:`Truss` sections, keel first, stacked without gaps.
    draft
        Keel depth below the still-water line [m].
    topsides
        :class:`Topsides`.
    variable_ballast_tank
        Name of the tank whose bottom holds the variable (sea-water) ballast; ``None``: the
        tank that pierces the still-water line.
    water_density
        [kg/m^3].
    """

    sections: tuple
    draft: float
    topsides: Topsides
    variable_ballast_tank: str | None = None
    water_density: float = RHO_WATER
    _z: tuple = field(init=False, repr=False, default=())

    def __post_init__(self):
        if not self.sections:
            raise CaseError("hull: a section stack needs at least one [[hull.section]]")
        _positive("hull", draft=self.draft, water_density=self.water_density)
        names = [s.name for s in self.sections]
        if len(set(names)) != len(names):
            raise CaseError(f"hull.section names must be distinct, got {names}")
        z, out = -self.draft, []
        for s in self.sections:
            out.append((z, z + s.length))
            z += s.length
        object.__setattr__(self, "_z", tuple(out))
        if z <= 0:
            raise CaseError(f"hull sections end {-z:g} m below the still-water line: the hull "
                            f"length {sum(s.length for s in self.sections):g} m must exceed the "
                            f"draft {self.draft:g} m")
        wl = self.waterline_section
        if not isinstance(wl, Tank):
            raise CaseError(f"hull.section {wl.name!r} pierces the still-water line; it must be "
                            f"a tank")
        for s, (zb, zt) in zip(self.sections, self._z):
            if isinstance(s, Truss):
                for p in s.plates:
                    if not zb < -p.depth < zt:
                        raise CaseError(f"hull.section {s.name!r}: a heave plate at depth "
                                        f"{p.depth:g} m lies outside the truss ({-zt:g} to "
                                        f"{-zb:g} m deep)")
        vb = self.ballast_tank
        if not isinstance(vb, Tank):
            raise CaseError(f"hull.variable_ballast_tank = {self.variable_ballast_tank!r} is not "
                            f"a tank section; tanks: {[s.name for s in self.tanks]}")
        for s in self.tanks:
            self._fixed_ballast_height(s)

    # -- geometry -----------------------------------------------------------------------------
    @property
    def hull_length(self) -> float:
        """Keel to top of the hull [m]."""
        return sum(s.length for s in self.sections)

    @property
    def tanks(self) -> list[Tank]:
        """The tank sections."""
        return [s for s in self.sections if isinstance(s, Tank)]

    def span(self, section) -> tuple[float, float]:
        """``(z_bottom, z_top)`` of a section [m]."""
        return self._z[self.sections.index(section)]

    @property
    def waterline_section(self):
        """The section that pierces the still-water line."""
        for s, (zb, zt) in zip(self.sections, self._z):
            if zb < 0 <= zt:
                return s
        return self.sections[-1]

    @property
    def waterline_diameter(self) -> float:
        """Diameter at the still-water line [m]."""
        return self.waterline_section.diameter

    @property
    def ballast_tank(self):
        """The section holding the variable ballast."""
        if self.variable_ballast_tank is None:
            return self.waterline_section
        for s in self.sections:
            if s.name == self.variable_ballast_tank:
                return s
        raise CaseError(f"hull.variable_ballast_tank = {self.variable_ballast_tank!r} names no "
                        f"section; sections: {[s.name for s in self.sections]}")

    def _fixed_ballast_height(self, tank: Tank) -> float:
        h = tank.ballast_weight / (G * tank.ballast_specific_gravity * self.water_density * tank.area)
        if h > tank.length:
            raise CaseError(f"hull.section {tank.name!r}: fixed ballast of {tank.ballast_weight:g} N "
                            f"at specific gravity {tank.ballast_specific_gravity:g} needs {h:g} m, "
                            f"more than the tank's length {tank.length:g} m")
        return h

    # -- buoyancy -----------------------------------------------------------------------------
    def hydrostatics(self) -> Hydrostatics:
        """Displaced volume, centre of buoyancy and waterplane of the stack."""
        V = Vz = 0.0
        for s in self.sections:
            zb, zt = self.span(s)
            top = min(zt, 0.0)
            if top <= zb:
                continue
            if isinstance(s, Tank):
                v = s.area * (top - zb)
            else:
                v = s.member_area_per_height("vertical") * (top - zb)
            V += v
            Vz += v * 0.5 * (zb + top)
        wl = self.waterline_section
        return Hydrostatics(V, Vz / V, wl.area, math.pi * wl.diameter**4 / 64.0)

    def displacement(self) -> float:
        """Weight of the displaced water [N]."""
        return self.water_density * G * self.hydrostatics().volume

    # -- mass ---------------------------------------------------------------------------------
    def fixed_items(self) -> list[MassItem]:
        """Every mass but the variable ballast."""
        out = []
        for s in self.sections:
            zb, zt = self.span(s)
            L = zt - zb
            if isinstance(s, Tank):
                R = 0.5 * s.diameter
                m = s.weight / G
                out.append(MassItem(s.name, m, 0.5 * (zb + zt), m * (R * R / 4 + L * L / 12),
                                    m * R * R / 2))
                if s.ballast_weight > 0:
                    h = self._fixed_ballast_height(s)
                    mb = s.ballast_weight / G
                    out.append(MassItem(f"{s.name} fixed ballast", mb, zb + 0.5 * h,
                                        mb * (R * R / 4 + h * h / 12), mb * R * R / 2))
            else:
                m, b = s.weight / G, s.leg_spacing
                out.append(MassItem(s.name, m, 0.5 * (zb + zt), m * (b * b / 4 + L * L / 12),
                                    m * b * b / 2))
                for k, p in enumerate(s.plates):
                    mp = p.weight / G
                    if p.shape == "square":
                        ixx, izz = mp * p.width**2 / 12, mp * p.width**2 / 6
                    else:
                        ixx, izz = mp * p.width**2 / 16, mp * p.width**2 / 8
                    out.append(MassItem(f"{s.name} plate {k + 1}", mp, -p.depth, ixx, izz))
        t = self.topsides
        mt = t.weight / G
        out.append(MassItem("topsides", mt, t.cg_height, mt * t.gyradius**2, mt * t.yaw_gyradius**2))
        return out

    def mass_properties(self, mass: float) -> MassProperties:
        """Mass properties with the variable ballast that makes the total mass ``mass`` [kg].

        The ballast is sea water filling :attr:`ballast_tank` from its bottom. Raises
        :class:`~symmoor.errors.ModelError` when the fixed masses exceed ``mass`` or the
        ballast does not fit in the tank.
        """
        items = self.fixed_items()
        fixed = sum(i.mass for i in items)
        mv = mass - fixed
        tank = self.ballast_tank
        zb, zt = self.span(tank)
        if tank.ballast_weight > 0:
            zb += self._fixed_ballast_height(tank)
        if mv < -1e-9 * mass:
            raise ModelError(f"the hull's fixed masses ({fixed * G:.6g} N) exceed its weight "
                             f"{mass * G:.6g} N (displacement minus the mooring's vertical "
                             f"pull): lighten the hull or the ballast by {-mv * G:.4g} N")
        if mv > 0:
            h = mv / (self.water_density * tank.area)
            if zb + h > zt:
                raise ModelError(f"variable ballast of {mv * G:.6g} N needs {h:g} m of sea water in "
                                 f"{tank.name!r}, more than its {zt - zb:g} m: add fixed mass")
            R = 0.5 * tank.diameter
            items.append(MassItem(f"{tank.name} variable ballast", mv, zb + 0.5 * h,
                                  mv * (R * R / 4 + h * h / 12), mv * R * R / 2))
        m = sum(i.mass for i in items)
        zg = sum(i.mass * i.z for i in items) / m
        ixx = sum(i.Ixx + i.mass * (i.z - zg) ** 2 for i in items)
        izz = sum(i.Izz for i in items)
        return MassProperties(m, zg, ixx, ixx, izz, tuple(items))

    # -- hydrodynamics ------------------------------------------------------------------------
    def strips(self) -> StripTable:
        """Morison strips over the wetted length of every section (keel first)."""
        cols: list[list] = [[], [], [], [], []]
        for s in self.sections:
            zb, zt = self.span(s)
            top = min(zt, 0.0)
            if top <= zb:
                continue
            n = s.n_strips
            dz = (top - zb) / n
            zc = zb + (np.arange(n) + 0.5) * dz
            if isinstance(s, Tank):
                width, added, inertia = (s.drag_coefficient * s.diameter, s.added_mass_coefficient * s.area,
                                         s.c_m * s.area)
            else:
                ah = s.member_area_per_height("horizontal")
                width, added, inertia = (s.drag_width, s.added_mass_coefficient * ah,
                                         (1.0 + s.added_mass_coefficient) * ah)
            for c, v in zip(cols, (zc, np.full(n, dz), np.full(n, width), np.full(n, added),
                                   np.full(n, inertia))):
                c.append(v)
        z, dz, d, a, cm = (np.concatenate(c) for c in cols)
        order = np.argsort(-z)                    # from the surface down, like the cylinder
        return StripTable(z[order], dz[order], d[order], a[order], cm[order])

    def heave_faces(self) -> list[HeaveFace]:
        """Exposed horizontal tank faces (the keel, faces on a truss) and the heave plates."""
        rho = self.water_density
        out = []
        secs = self.sections
        for i, s in enumerate(secs):
            zb, zt = self.span(s)
            if isinstance(s, Tank):
                below = secs[i - 1] if i > 0 else None
                above = secs[i + 1] if i + 1 < len(secs) else None
                if (below is None or isinstance(below, Truss)) and zb < 0:
                    out.append(HeaveFace(f"{s.name} bottom", -zb, s.area,
                                         disc_face_added_mass(s.diameter, rho)))
                if isinstance(above, Truss) and zt < 0:
                    out.append(HeaveFace(f"{s.name} top", -zt, -s.area,
                                         disc_face_added_mass(s.diameter, rho)))
            else:
                for k, p in enumerate(s.plates):
                    out.append(HeaveFace(f"{s.name} plate {k + 1}", p.depth, 0.0,
                                         p.added_mass(rho), p.drag_coefficient * p.area))
        return out

    def heave_added_mass(self) -> float:
        """Sum of the faces' and plates' heave added masses [kg]."""
        return float(sum(f.added_mass for f in self.heave_faces()))

    def wind(self) -> tuple[float, float]:
        """``(sum C_s A [m^2], centroid [m])``: the topsides and the freeboard (to the topsides'
        bottom, or the top of the hull), centroid weighted by ``C_s A``."""
        t = self.topsides
        parts = [(t.shape_coefficient * t.width * t.height, t.bottom + 0.5 * t.height)]
        for s, (zb, zt) in zip(self.sections, self._z):
            lo, hi = max(zb, 0.0), min(zt, t.bottom) if t.bottom > 0 else zt
            if hi > lo and isinstance(s, Tank):
                parts.append((t.hull_shape_coefficient * s.diameter * (hi - lo), 0.5 * (lo + hi)))
        area = sum(a for a, _ in parts)
        if area <= 0:
            raise CaseError("hull: no wind area (topsides width x height and freeboard are 0)")
        return area, sum(a * z for a, z in parts) / area
