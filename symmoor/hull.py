"""The spar hull: a 6-DOF rigid body with hydrostatics, added mass, Morison strips, wind and drift.

Two hull types (``[hull] type``): ``"cylinder"``, an equivalent cylinder of the waterline
diameter whose draft gives the displacement (265 ft for OMAE2010-20040 Table 2), with a typed-in
KG and gyradii; and ``"sections"``, a stack of tanks and trusses with heave plates and topsides
(:mod:`symmoor.sections`), from which mass, inertia, buoyancy, strips, heave faces and wind
area are computed. All loads are written in the CasADi graph:

* hydrostatics (linear): ``F_z = (rho g V - m g) - rho g A_wp heave``, roll/pitch moments
  ``-(rho g I_wp + rho g V z_B - m g z_G) angle`` (this is ``rho g V GM`` when weight equals
  buoyancy; the net upward ``rho g V - m g`` equals the mooring's vertical pretension, so the
  hull is in equilibrium at zero offset with the lines attached);
* Morison strips: inertia from the tabulated wave acceleration (``C_M``) plus added mass
  ``C_a`` in the mass matrix; quadratic drag ``1/2 rho C_d D dz |u_r| u_r`` on the relative
  velocity ``u_r = wave + current - hull strip velocity`` (horizontal, 2-D);
* wind: ``1/2 rho_a C_s A |U_r| U_r``, ``U_r = (U(z_c) + u(t)) e_wind - hull velocity at z_c``;
* slow drift (Newman) along the wave heading at the still-water line;
* heave excitation: Froude-Krylov keel pressure (cylinder); for a section stack the pressure
  on every exposed tank face plus each face's and heave plate's added mass times the vertical
  particle acceleration, and the heave plates' quadratic drag on the relative vertical velocity;
* optional linear damping per DOF;
* the caller's external (mooring) generalised force.

DOFs ``surge, sway, heave`` [m] are the displacements of the body origin O (still-water line
above the spar centre at rest, z up) and ``roll, pitch, yaw`` [rad] the angles of
``R = Rz(yaw) Ry(pitch) Rx(roll)``. Dynamics are linearised in the angles: the angle rates
equal the angular velocity (small-angle Euler rates), and the mass matrix about O is constant.
Moments are about O in global axes.

References
----------
OMAE2010-20040 Table 2; theory §7, items 6-10; DNV-RP-C205 (Morison, C_M, C_a);
API RP 2SK (wind force); Newman, Marine Hydrodynamics (1977), section 4.13 (disc added mass)
and section 6.16 (hydrostatic restoring coefficients).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from .caseio import Table, read_flag, read_int
from .constants import G, RHO_AIR, RHO_WATER
from .dae import Block, sym
from .environment import mean_drift_force, npd_mean_speed
from .errors import CaseError, ModelError
from .forcing import Forcing, ForcingGeometry, build_forcing
from .kinematics import DOF_UNITS, DOFS, body_arm, fairlead_position, rotation_matrix
from .sections import (HeaveFace, HeavePlate, Hydrostatics, MassProperties, SectionStack,
                       StripTable, Tank, Topsides, Truss)
from .units import FT, FT2, KIP

__all__ = ["DOFS", "HULL_TYPES", "METOCEAN", "HullSpec", "HullModel", "MeanLoad", "hull_forcing",
           "metocean_values", "rotation", "HullBalance", "hull_balance"]

#: values of the case key ``hull.type``
HULL_TYPES = ("cylinder", "sections")

_UNITS = DOF_UNITS
_DRAG_EPS = 1e-3   # [m/s] regularises |u| at u = 0 in the quadratic drag


@dataclass(frozen=True)
class HullSpec:
    """Spar hull properties (SI). Defaults are the paper case (Table 2, theory §7).

    Attributes
    ----------
    displacement
        Weight of the displaced water [N] (300,000 kips).
    diameter, draft, hull_length
        Hull diameter [m], actual draft [m] (570 ft) and length [m] (615 ft; informative).
    equivalent_draft
        Draft of the equivalent cylinder [m]; ``None``: ``V / (pi D^2 / 4)`` = 265 ft.
    water_density, air_density
        [kg/m^3] (1025, 1.225).
    added_mass_coefficient, drag_coefficient, inertia_coefficient
        ``C_a`` (1.0), ``C_d`` (1.0, unstraked), ``C_M`` (2.0 = 1 + C_a) [-].
    heave_added_mass
        [kg]; ``None``: ``(4/3) rho R^3``, one face of a thin disc ((8/3) rho R^3 for both).
    KG
        Centre of gravity above the keel of the equivalent cylinder [m] (100 ft: 32.6 ft
        below the centre of buoyancy, GM = 37.9 ft; judgement, the paper gives none).
    roll_gyradius, pitch_gyradius, yaw_gyradius
        Radii of gyration about G [m]; ``None``: a uniform solid cylinder of the equivalent
        draft (``sqrt(T^2/12 + R^2/4)``, ``R / sqrt 2``).
    wind_area, wind_centroid, wind_shape_coefficient
        Projected area [m^2] (30,000 ft^2), centroid above MWL [m] (150 ft), ``C_s`` (1.0).
    n_strips
        Morison strips over the equivalent draft (16).
    heave_excitation
        Froude-Krylov keel pressure at ``keel_pressure_depth`` on the area ``pi R^2``.
    keel_pressure_depth
        [m]; ``None``: the actual draft (570 ft), where the real spar's keel is.
    wind_load_factor, current_load_factor
        Calibration factors on the wind and on the drag (current) load [-] (1.0); block
        parameters ``<name>.wind_factor``, ``<name>.current_factor``.
    linear_damping
        Linear damping per DOF [N s/m or N m s/rad] (all 0).
    damping_ratio
        Additional linear damping per DOF as a fraction of the critical damping
        ``2 sqrt(K_ii M_ii)`` of the free-floating hydrostatic mode [-]; only DOFs with
        hydrostatic stiffness (heave, roll, pitch) can use it. Default 0.05 for heave, roll
        and pitch (heave plates and viscous damping of truss spars; judgement), 0 otherwise:
        without it the 19 s heave resonance, which the Morison model does not damp, grows.
    sections
        A :class:`~symmoor.sections.SectionStack` (hull type ``"sections"``) or ``None`` (the
        equivalent cylinder). With a stack, ``displacement``, ``diameter`` (at the waterline),
        ``draft``, ``hull_length``, ``wind_area``, ``wind_centroid`` and
        ``wind_shape_coefficient`` (1, the area being ``sum C_s A``) are computed from it, and
        the cylinder's ``KG``, gyradii, strip coefficients and ``heave_added_mass`` are unused.
    """

    displacement: float = 300_000.0 * KIP
    diameter: float = 150.0 * FT
    draft: float = 570.0 * FT
    hull_length: float = 615.0 * FT
    equivalent_draft: float | None = None
    water_density: float = RHO_WATER
    air_density: float = RHO_AIR
    added_mass_coefficient: float = 1.0
    drag_coefficient: float = 1.0
    inertia_coefficient: float = 2.0
    heave_added_mass: float | None = None
    KG: float = 100.0 * FT
    roll_gyradius: float | None = None
    pitch_gyradius: float | None = None
    yaw_gyradius: float | None = None
    wind_area: float = 30_000.0 * FT2
    wind_centroid: float = 150.0 * FT
    wind_shape_coefficient: float = 1.0
    n_strips: int = 16
    heave_excitation: bool = True
    keel_pressure_depth: float | None = None
    wind_load_factor: float = 1.0
    current_load_factor: float = 1.0
    linear_damping: tuple = (0.0,) * 6
    damping_ratio: tuple = (0.0, 0.0, 0.05, 0.05, 0.05, 0.0)
    sections: SectionStack | None = None

    def __post_init__(self):
        if self.sections is not None:
            st = self.sections
            area, zc = st.wind()
            for k, v in (("displacement", st.displacement()), ("diameter", st.waterline_diameter),
                         ("draft", st.draft), ("hull_length", st.hull_length),
                         ("wind_area", area), ("wind_centroid", zc),
                         ("wind_shape_coefficient", 1.0), ("water_density", st.water_density)):
                object.__setattr__(self, k, float(v))
        for name in ("displacement", "diameter", "draft", "water_density", "air_density",
                     "KG", "wind_centroid"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise CaseError(f"hull.{name} must be positive, got {v!r}")
        for name in ("added_mass_coefficient", "drag_coefficient", "inertia_coefficient",
                     "wind_area", "wind_shape_coefficient", "wind_load_factor",
                     "current_load_factor"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise CaseError(f"hull.{name} must not be negative, got {v!r}")
        for name in ("equivalent_draft", "heave_added_mass", "roll_gyradius", "pitch_gyradius",
                     "yaw_gyradius", "keel_pressure_depth"):
            v = getattr(self, name)
            if v is not None and not (math.isfinite(v) and v > 0):
                raise CaseError(f"hull.{name} must be positive, got {v!r}")
        if self.n_strips < 1:
            raise CaseError(f"hull.n_strips must be >= 1, got {self.n_strips!r}")
        if len(self.linear_damping) != 6 or any(d < 0 for d in self.linear_damping):
            raise CaseError(f"hull.linear_damping must be 6 values >= 0, got {self.linear_damping!r}")
        if len(self.damping_ratio) != 6 or any(d < 0 for d in self.damping_ratio) or \
                any(self.damping_ratio[i] > 0 for i in (0, 1, 5)):
            raise CaseError(f"hull.damping_ratio must be 6 values >= 0, zero for surge, sway and "
                            f"yaw (no hydrostatic stiffness), got {self.damping_ratio!r}")
        if self.sections is None and self.KG >= self.T:
            raise CaseError(f"hull.KG = {self.KG:g} m must lie below the waterline "
                            f"(equivalent draft {self.T:g} m)")
        if self.sections is None:
            # upright cylinder: KM = KB + BM = T/2 + R^2/(4 T); the hull must be stable
            km = 0.5 * self.T + self.radius ** 2 / (4.0 * self.T)
            if self.KG >= km:
                raise CaseError(f"hull.KG = {self.KG:g} m lies at or above the metacentre "
                                f"(KM = KB + BM = {km:.4g} m for the equivalent cylinder), so "
                                f"GM = {km - self.KG:.4g} m <= 0 and the spar capsizes; lower KG")

    # -- derived geometry ------------------------------------------------------------------
    @property
    def hull_type(self) -> str:
        """``"cylinder"`` or ``"sections"``."""
        return "cylinder" if self.sections is None else "sections"

    @property
    def radius(self) -> float:
        """[m]"""
        return 0.5 * self.diameter

    @property
    def waterplane_area(self) -> float:
        """``A_wp = pi D^2/4`` [m^2]."""
        return math.pi * self.radius**2

    @property
    def volume(self) -> float:
        """Displaced volume ``V = displacement / (rho g)`` [m^3]."""
        return self.displacement / (self.water_density * G)

    @property
    def T(self) -> float:
        """Equivalent-cylinder draft [m]."""
        return self.equivalent_draft or self.volume / self.waterplane_area

    def mass(self, mooring_vertical_pretension: float = 0.0) -> float:
        """Structural mass [kg] from ``m g + V_moor = rho g V`` (weight + mooring pull = buoyancy)."""
        m = (self.displacement - mooring_vertical_pretension) / G
        if m <= 0:
            raise ModelError(f"mooring vertical pretension {mooring_vertical_pretension:g} N "
                             f"exceeds the displacement {self.displacement:g} N")
        return m

    def strip_table(self) -> StripTable:
        """Morison strips: the cylinder's ``n_strips`` equal strips over the equivalent draft
        (``C_d D``, ``C_a A_wp``, ``C_M A_wp``), or the section stack's over its wetted length."""
        if self.sections is not None:
            return self.sections.strips()
        n = self.n_strips
        dz = self.T / n
        A = self.waterplane_area
        return StripTable(-(np.arange(n) + 0.5) * dz, np.full(n, dz),
                          np.full(n, self.drag_coefficient * self.diameter),
                          np.full(n, self.added_mass_coefficient * A),
                          np.full(n, self.inertia_coefficient * A))

    def strips(self) -> tuple[np.ndarray, np.ndarray]:
        """Strip-centre elevations ``z_j`` [m] (< 0) and heights ``dz_j`` [m] over the wetted length."""
        st = self.strip_table()
        return st.z, st.dz

    def hydrostatics(self) -> Hydrostatics:
        """Displaced volume, centre of buoyancy, waterplane area and second moment."""
        if self.sections is not None:
            return self.sections.hydrostatics()
        return Hydrostatics(self.volume, -0.5 * self.T, self.waterplane_area,
                            math.pi * self.radius**4 / 4.0)

    def mass_properties(self, mooring_vertical_pretension: float = 0.0) -> MassProperties:
        """Mass, CG and inertias about G; for a stack the variable ballast closes the balance."""
        m = self.mass(mooring_vertical_pretension)
        if self.sections is not None:
            return self.sections.mass_properties(m)
        T, R = self.T, self.radius
        r_pitch = self.pitch_gyradius or math.sqrt(T**2 / 12 + R**2 / 4)
        r_roll = self.roll_gyradius or math.sqrt(T**2 / 12 + R**2 / 4)
        r_yaw = self.yaw_gyradius or R / math.sqrt(2.0)
        return MassProperties(m, self.KG - T, m * r_roll**2, m * r_pitch**2, m * r_yaw**2)

    def metacentric_height(self, mooring_vertical_pretension: float = 0.0) -> float:
        """``GM = K55 / (rho g V)`` [m]: ``(I_wp + V z_B)/V - m z_G/(rho V)`` (= KB + BM - KG
        when weight equals buoyancy)."""
        hs, mp = self.hydrostatics(), self.mass_properties(mooring_vertical_pretension)
        return (hs.waterplane_inertia + hs.volume * hs.z_B
                - mp.mass * mp.z_G / self.water_density) / hs.volume

    def heave_faces(self) -> list[HeaveFace]:
        """Faces loaded in heave: the cylinder's keel (pressure only, at the real keel) when
        ``heave_excitation``, or the stack's tank faces and plates."""
        if self.sections is not None:
            return self.sections.heave_faces()
        if not self.heave_excitation:
            return []
        return [HeaveFace("keel", self.keel_pressure_depth or self.draft, self.waterplane_area, 0.0)]

    def heave_added_mass_total(self) -> float:
        """Heave added mass [kg]: ``heave_added_mass`` or ``(4/3) rho R^3`` (cylinder), the
        faces' and plates' sum (stack)."""
        if self.sections is not None:
            return self.sections.heave_added_mass()
        if self.heave_added_mass is not None:
            return self.heave_added_mass
        return 4.0 / 3.0 * self.water_density * self.radius**3

    def plates(self) -> list[HeaveFace]:
        """Heave faces with a drag area (the stack's heave plates), in channel order ``w<p>``."""
        return [f for f in self.heave_faces() if f.drag_area > 0]

    def forcing_geometry(self) -> ForcingGeometry:
        """Strips, wind centroid, drift radius and heave faces for :func:`symmoor.forcing.build_forcing`."""
        st = self.strip_table()
        m = self.water_density * st.inertia_area * st.dz
        if self.sections is None:
            keel = (self.keel_pressure_depth or self.draft) if self.heave_excitation else None
            return ForcingGeometry(tuple(st.z), tuple(m), self.wind_centroid, self.radius, keel,
                                   self.waterplane_area, self.water_density)
        faces = tuple((f.depth, f.pressure_area, f.added_mass) for f in self.heave_faces())
        return ForcingGeometry(tuple(st.z), tuple(m), self.wind_centroid, self.radius, None, 0.0,
                               self.water_density, faces, tuple(f.depth for f in self.plates()))

    @classmethod
    def from_table(cls, t: Table) -> HullSpec:
        """Read the case's ``[hull]`` section (SI :class:`~symmoor.case.Table`).

        ``type``: ``"cylinder"`` (default) or ``"sections"``. Both take ``water_density_kgpm3``,
        ``air_density_kgpm3`` [kg/m^3], ``wind_load_factor``, ``current_load_factor``, a sub-table
        ``[hull.linear_damping]`` with ``surge .. yaw`` in SI and a sub-table
        ``[hull.damping_ratio]`` with ``heave``, ``roll``, ``pitch`` [-].

        Cylinder keys: ``displacement_kips``, ``diameter_ft``, ``draft_ft``, ``hull_length_ft``,
        ``equivalent_draft_ft``, ``added_mass_coefficient``, ``drag_coefficient``,
        ``inertia_coefficient``, ``heave_added_mass_kg``, ``KG_ft``, ``roll_gyradius_ft``,
        ``pitch_gyradius_ft``, ``yaw_gyradius_ft``, ``wind_area_ft2``, ``wind_centroid_ft``,
        ``wind_shape_coefficient``, ``n_strips``, ``heave_excitation``,
        ``keel_pressure_depth_ft``.

        Section keys: ``draft_ft``, ``variable_ballast_tank``, ``[[hull.section]]`` (keel
        first) and ``[hull.topsides]`` (:func:`stack_from_table`, docs/hull.md).
        """
        d = cls()
        kind = t.text("type", "cylinder", choices=HULL_TYPES)
        kw: dict = {}
        for key in ("water_density", "air_density"):
            kw[key] = t.number(key, getattr(d, key), positive=True)
        for key in ("wind_load_factor", "current_load_factor"):
            kw[key] = t.number(key, getattr(d, key), nonnegative=True)
        damp = t.table("linear_damping", optional=True)
        kw["linear_damping"] = tuple(damp.number(k, 0.0, nonnegative=True) for k in DOFS)
        ratio = t.table("damping_ratio", optional=True)
        kw["damping_ratio"] = tuple(ratio.number(k, d.damping_ratio[i], nonnegative=True)
                                    if k in ("heave", "roll", "pitch") else 0.0
                                    for i, k in enumerate(DOFS))
        if kind == "sections":
            kw["sections"] = stack_from_table(t, kw["water_density"])
            return cls(**kw)
        for key in ("displacement", "diameter", "draft", "hull_length", "KG", "wind_centroid"):
            kw[key] = t.number(key, getattr(d, key), positive=True)
        for key in ("added_mass_coefficient", "drag_coefficient", "inertia_coefficient",
                    "wind_area", "wind_shape_coefficient"):
            kw[key] = t.number(key, getattr(d, key), nonnegative=True)
        for key in ("equivalent_draft", "heave_added_mass", "roll_gyradius", "pitch_gyradius",
                    "yaw_gyradius", "keel_pressure_depth"):
            if key in t:
                kw[key] = t.number(key, positive=True)
        kw["n_strips"] = read_int(t, "n_strips", d.n_strips)
        kw["heave_excitation"] = read_flag(t, "heave_excitation", d.heave_excitation)
        return cls(**kw)


def _section_from_table(s: Table) -> Tank | Truss:
    name = s.text("name")
    kind = s.text("type", choices=("tank", "truss"))
    cd = s.number("drag_coefficient", 1.0, nonnegative=True)
    ca_ = s.number("added_mass_coefficient", 1.0, nonnegative=True)
    if kind == "tank":
        return Tank(name, diameter=s.number("diameter", positive=True),
                    length=s.number("length", positive=True),
                    weight=s.number("weight", 0.0, nonnegative=True),
                    ballast_weight=s.number("ballast_weight", 0.0, nonnegative=True),
                    ballast_specific_gravity=s.number("ballast_specific_gravity", 3.0, positive=True),
                    drag_coefficient=cd, added_mass_coefficient=ca_,
                    inertia_coefficient=(s.number("inertia_coefficient", nonnegative=True)
                                         if "inertia_coefficient" in s else None),
                    n_strips=read_int(s, "n_strips", 8))
    geometry = {k: s.number(k, positive=True) for k in ("length", "leg_spacing", "leg_diameter",
                                                         "brace_diameter")}
    weight = s.number("weight", 0.0, nonnegative=True)
    brace_length = s.number("brace_length", 0.0, nonnegative=True)
    leg_count = read_int(s, "leg_count", 4)
    n_strips = read_int(s, "n_strips", 6)
    depths = s.get("plate_depths", [])
    if not isinstance(depths, list) or not all(isinstance(x, float) for x in depths):
        raise CaseError(f"{s.where}.plate_depths_ft must be a list of depths, got {depths!r}")
    plates: tuple[HeavePlate, ...] = ()
    if depths:
        width = s.number("plate_width", positive=True)
        shape = s.text("plate_shape", "square", choices=("square", "disc"))
        plate_weight = s.number("plate_weight", 0.0, nonnegative=True)
        plate_cd = s.number("plate_drag_coefficient", 1.2, nonnegative=True)
        plate_ca = (s.number("plate_added_mass_coefficient", positive=True)
                    if "plate_added_mass_coefficient" in s else None)
        plates = tuple(HeavePlate(d, width=width, shape=shape, weight=plate_weight,
                                  added_mass_coefficient=plate_ca, drag_coefficient=plate_cd)
                       for d in depths)
    return Truss(name, geometry["length"], geometry["leg_spacing"], weight=weight, leg_count=leg_count,
                 leg_diameter=geometry["leg_diameter"], brace_diameter=geometry["brace_diameter"],
                 brace_length=brace_length, drag_coefficient=cd, added_mass_coefficient=ca_,
                 plates=plates, n_strips=n_strips)


def stack_from_table(t: Table, water_density: float = RHO_WATER) -> SectionStack:
    """A :class:`~symmoor.sections.SectionStack` from a ``[hull]`` table of type ``"sections"``.

    Keys: ``draft_ft``, ``variable_ballast_tank`` (default: the tank at the waterline);
    ``[[hull.section]]`` keel first, each with ``name`` and ``type``: ``"tank"``
    (``diameter_ft``, ``length_ft``, ``weight_kips``, ``ballast_weight_kips``,
    ``ballast_specific_gravity``, ``drag_coefficient``, ``added_mass_coefficient``,
    ``inertia_coefficient``, ``n_strips``) or ``"truss"`` (``length_ft``, ``leg_spacing_ft``,
    ``weight_kips``, ``leg_count``, ``leg_diameter_ft``, ``brace_diameter_ft``,
    ``brace_length_ft``, ``drag_coefficient``, ``added_mass_coefficient``, ``n_strips``,
    ``plate_depths_ft``, ``plate_width_ft``, ``plate_shape``, ``plate_weight_kips`` (each),
    ``plate_added_mass_coefficient``, ``plate_drag_coefficient``); ``[hull.topsides]`` with
    ``weight_kips``, ``cg_height_ft``, ``gyradius_ft``, ``yaw_gyradius_ft``, ``width_ft``,
    ``bottom_ft``, ``height_ft``, ``shape_coefficient``, ``hull_shape_coefficient``.
    """
    sections = tuple(_section_from_table(s) for s in t.tables("section"))
    top = t.table("topsides")
    tkw = {k: top.number(k, positive=True) for k in ("weight", "gyradius", "yaw_gyradius",
                                                      "width", "height")}
    tkw["cg_height"] = top.number("cg_height")
    tkw["bottom"] = top.number("bottom", nonnegative=True)
    tkw["shape_coefficient"] = top.number("shape_coefficient", 1.0, nonnegative=True)
    tkw["hull_shape_coefficient"] = top.number("hull_shape_coefficient", 0.5, nonnegative=True)
    vb = t.text("variable_ballast_tank") if "variable_ballast_tank" in t else None
    return SectionStack(sections, t.number("draft", positive=True), Topsides(**tkw), vb,
                        water_density)


#: ``Rz(yaw) Ry(pitch) Rx(roll)`` (body to global); one definition in :mod:`symmoor.kinematics`
rotation = rotation_matrix


@dataclass(frozen=True)
class HullBalance:
    """What a section-stack hull weighs and floats at under a mooring pull (SI): its mass
    items (ballast filled to balance ``mooring_vertical_pretension`` [N]), hydrostatics,
    metacentric height ``gm`` [m] and heave added mass [kg]."""

    mooring_vertical_pretension: float
    mass: MassProperties
    hydrostatics: Hydrostatics
    gm: float
    heave_added_mass: float


def hull_balance(spec: HullSpec, mooring_vertical_pretension: float = 0.0) -> HullBalance:
    """:class:`HullBalance` of the section-stack hull ``spec`` (``spec.sections``)."""
    st = spec.sections
    if st is None:
        raise ModelError("the hull balance needs a hull of type 'sections'")
    return HullBalance(float(mooring_vertical_pretension), spec.mass_properties(mooring_vertical_pretension),
                       st.hydrostatics(), spec.metacentric_height(mooring_vertical_pretension),
                       st.heave_added_mass())


@dataclass(frozen=True)
class MeanLoad:
    """A-priori mean environmental load, each a 6-vector ``[Fx, Fy, Fz, Mx, My, Mz]`` about O [N, N m]."""

    wind: np.ndarray
    current: np.ndarray
    drift: np.ndarray

    @property
    def total(self) -> np.ndarray:
        """Sum of the three [N, N m]."""
        return self.wind + self.current + self.drift


#: metocean parameters of the hull block (name -> unit): the travel directions of waves, wind
#: and current (CCW from +x), the mean wind speed at the wind centroid and a factor on the
#: case's current profile. One built (and compiled) model serves every heading, wind speed
#: and current of a sweep; the sea state's wave and gust tables are parameter data already.
METOCEAN = {"wave_heading": "rad", "wind_heading": "rad", "current_heading": "rad",
            "wind_mean_speed": "m/s", "current_scale": "-"}


def metocean_values(spec: HullSpec, env, current_scale: float = 1.0) -> dict[str, float]:
    """Values of the :data:`METOCEAN` parameters (block-local names) for environment ``env``.

    ``wind_mean_speed`` is the NPD 1-hour mean at the wind centroid, ``U(z_c)`` [m/s];
    ``current_scale`` multiplies the current profile the model was built with.
    """
    U = float(npd_mean_speed(env.wind.U0, spec.wind_centroid)) if env.wind.U0 > 0 else 0.0
    return {"wave_heading": float(env.waves.heading), "wind_heading": float(env.wind.heading),
            "current_heading": float(env.current.heading), "wind_mean_speed": U,
            "current_scale": float(current_scale)}


def _load6(fx, fy, z: float = 0.0, fz=0.0):
    """Generalised force of a horizontal force (fx, fy) at elevation z on the vertical axis."""
    return [fx, fy, fz, -z * fy, z * fx, 0.0]


def hull_forcing(spec: HullSpec, env, duration: float, *, name: str = "env",
                 seed: int | None = None, window: float | None = None) -> Forcing:
    """:func:`symmoor.forcing.build_forcing` with this hull's strips, wind centroid and radius."""
    return build_forcing(env, spec.forcing_geometry(), duration, name=name, seed=seed,
                         window=window)


@dataclass(frozen=True)
class HullModel:
    """The symbolic hull: pose and velocity symbols, kinematics, loads and the ODE block.

    Parameters
    ----------
    spec
        Hull properties.
    forcing
        Tabulated excitation built for this hull (:func:`hull_forcing`).
    dofs
        Free DOFs (a subset of :data:`DOFS`); the others are removed, their values 0.
    mooring_vertical_pretension
        Total downward vertical pull of the mooring at zero offset [N], so that weight plus it
        equals buoyancy.
    name
        Block name (``"hull"``): states ``hull.surge``, ``hull.surge_vel``, ...
    """

    spec: HullSpec
    forcing: Forcing
    dofs: Sequence[str] = DOFS
    mooring_vertical_pretension: float = 0.0
    name: str = "hull"
    _sym: dict = field(init=False, repr=False, default_factory=dict)
    _cache: dict = field(init=False, repr=False, default_factory=dict)

    def __post_init__(self):
        dofs = tuple(self.dofs)
        bad = [d for d in dofs if d not in DOFS]
        if bad or not dofs or len(set(dofs)) != len(dofs):
            raise ModelError(f"dofs must be distinct names among {DOFS}, got {dofs!r}")
        object.__setattr__(self, "dofs", tuple(d for d in DOFS if d in dofs))
        if not math.isfinite(self.mooring_vertical_pretension) or self.mooring_vertical_pretension < 0:
            raise ModelError(f"mooring_vertical_pretension must be >= 0 [N], got "
                             f"{self.mooring_vertical_pretension!r}")
        self.mass_properties()
        s = self._sym
        for d in self.dofs:
            s[d] = sym(self.name, d)
            s[d + "_vel"] = sym(self.name, d + "_vel")
        s["wind_factor"] = sym(self.name, "wind_factor")
        s["current_factor"] = sym(self.name, "current_factor")
        for k in METOCEAN:
            s[k] = sym(self.name, k)

    # -- numeric properties -------------------------------------------------------------------
    @property
    def mass(self) -> float:
        """Structural mass [kg]."""
        return self.spec.mass(self.mooring_vertical_pretension)

    def mass_properties(self) -> MassProperties:
        """Mass, CG and inertias about G (with the stack's variable ballast)."""
        if "mp" not in self._cache:
            self._cache["mp"] = self.spec.mass_properties(self.mooring_vertical_pretension)
        return self._cache["mp"]

    @property
    def z_G(self) -> float:
        """Centre of gravity elevation [m] (< 0)."""
        return self.mass_properties().z_G

    def mass_matrix(self) -> np.ndarray:
        """6x6 rigid-body plus added mass about O [kg, kg m, kg m^2] (all DOFs)."""
        sp, mp = self.spec, self.mass_properties()
        m, zg = mp.mass, mp.z_G
        M = np.diag([m, m, m, mp.Ixx + m * zg**2, mp.Iyy + m * zg**2, mp.Izz])
        M[0, 4] = M[4, 0] = m * zg
        M[1, 3] = M[3, 1] = -m * zg
        st = sp.strip_table()
        z = st.z
        a = sp.water_density * st.added_area * st.dz
        A = np.zeros((6, 6))
        A[0, 0] = A[1, 1] = a.sum()
        A[0, 4] = A[4, 0] = (a * z).sum()
        A[1, 3] = A[3, 1] = -(a * z).sum()
        A[3, 3] = A[4, 4] = (a * z**2).sum()
        A[2, 2] = sp.heave_added_mass_total()
        return M + A

    def hydrostatic_stiffness(self) -> np.ndarray:
        """6x6 hydrostatic restoring about O [N/m, N m/rad]."""
        sp, hs = self.spec, self.spec.hydrostatics()
        rg = sp.water_density * G
        c_rot = rg * hs.waterplane_inertia + rg * hs.volume * hs.z_B - self.mass * G * self.z_G
        return np.diag([0.0, 0.0, rg * hs.waterplane_area, c_rot, c_rot, 0.0])

    def damping_matrix(self) -> np.ndarray:
        """Diagonal linear damping [N s/m, N m s/rad]: ``linear_damping`` plus ``damping_ratio``
        times ``2 sqrt(K_ii M_ii)``."""
        M, K = self.mass_matrix(), self.hydrostatic_stiffness()
        b = np.asarray(self.spec.linear_damping, float) + np.asarray(self.spec.damping_ratio) * \
            2.0 * np.sqrt(np.diag(K) * np.diag(M))
        return np.diag(b)

    def natural_periods(self) -> dict[str, float]:
        """Free-floating periods [s]: ``heave``, ``roll``/``pitch`` uncoupled and ``pitch_coupled``
        (surge free: inertia ``M55 - M15^2/M11``)."""
        M, K = self.mass_matrix(), self.hydrostatic_stiffness()
        per = {d: 2 * math.pi * math.sqrt(M[i, i] / K[i, i]) for i, d in enumerate(DOFS) if K[i, i] > 0}
        per["pitch_coupled"] = 2 * math.pi * math.sqrt((M[4, 4] - M[0, 4]**2 / M[0, 0]) / K[4, 4])
        return per

    def mean_load(self) -> MeanLoad:
        """A-priori mean environmental load: mean wind ``U^2``, steady current drag, mean drift."""
        sp, env = self.spec, self.forcing.env
        U = float(npd_mean_speed(env.wind.U0, sp.wind_centroid)) if env.wind.U0 > 0 else 0.0
        fw = 0.5 * sp.air_density * sp.wind_shape_coefficient * sp.wind_area * sp.wind_load_factor * U * U
        bw = env.wind.heading
        wind = np.array(_load6(fw * math.cos(bw), fw * math.sin(bw), sp.wind_centroid))
        st = sp.strip_table()
        z = st.z
        uc = env.current.speed_at(z)
        f = 0.5 * sp.water_density * st.drag_width * st.dz * uc**2 * sp.current_load_factor
        bc = env.current.heading
        cur = np.array(_load6(f.sum() * math.cos(bc), f.sum() * math.sin(bc)))
        cur[3], cur[4] = -(z * f).sum() * math.sin(bc), (z * f).sum() * math.cos(bc)
        fd = mean_drift_force(env, self.forcing.geometry.drift_radius, sp.water_density)
        bd = env.waves.heading
        drift = np.array(_load6(fd * math.cos(bd), fd * math.sin(bd)))
        return MeanLoad(wind, cur, drift)

    # -- symbols --------------------------------------------------------------------------------
    def _vec(self, suffix: str) -> ca.MX:
        return ca.vertcat(*[self._sym.get(d + suffix, ca.MX(0.0)) for d in DOFS])

    @property
    def pose(self) -> ca.MX:
        """``[surge, sway, heave, roll, pitch, yaw]`` [m, rad]; frozen DOFs are constant 0."""
        return self._vec("")

    @property
    def velocity(self) -> ca.MX:
        """Time derivative of :attr:`pose` [m/s, rad/s] (small angles: angular velocity)."""
        return self._vec("_vel")

    def rotation(self) -> ca.MX:
        """Body-to-global rotation ``Rz(yaw) Ry(pitch) Rx(roll)`` (3x3)."""
        q = self.pose
        return rotation_matrix(q[3], q[4], q[5])

    def fairlead_position(self, r_body) -> ca.MX:
        """Global position [m] of the body point ``r_body`` [m] (body axes, origin O): ``q + R r``."""
        return fairlead_position(self.pose, r_body)

    def point_load(self, r_body, force) -> ca.MX:
        """Generalised force (6) about O of a global ``force`` [N] at the body point ``r_body``."""
        arm = body_arm(self.pose, r_body)
        return ca.vertcat(force, ca.cross(arm, force))

    def loads(self) -> dict[str, ca.MX]:
        """Symbolic environmental loads (6-vectors about O): ``wave``, ``drag``, ``wind``, ``drift``,
        ``hydrostatic``, ``damping``."""
        sp, fo, m = self.spec, self.forcing, self._sym
        q, v, r = self.pose, self.velocity, fo.ramp
        cw, sw = ca.cos(m["wave_heading"]), ca.sin(m["wave_heading"])
        Fw, Mw = fo.channel("wave_force"), fo.channel("wave_moment")
        Fz = fo.channel("wave_heave") if "wave_heave" in fo.channels else ca.MX(0.0)
        wave = ca.vertcat(cw * Fw, sw * Fw, Fz, -sw * Mw, cw * Mw, 0.0)

        cc, sc = ca.cos(m["current_heading"]), ca.sin(m["current_heading"])
        st = sp.strip_table()
        z, dz = st.z, st.dz
        uc = self.forcing.env.current.speed_at(z)
        kd = 0.5 * sp.water_density * m["current_factor"]
        drag = ca.MX.zeros(6)
        for j in range(len(z)):
            uw = fo.strip_velocity(j)
            ucj = r * uc[j] * m["current_scale"]
            ux = cw * uw + ucj * cc - (v[0] + v[4] * z[j])
            uy = sw * uw + ucj * sc - (v[1] - v[3] * z[j])
            mag = ca.sqrt(ux * ux + uy * uy + _DRAG_EPS**2) * kd * st.drag_width[j] * dz[j]
            drag += ca.vertcat(*_load6(mag * ux, mag * uy, z[j]))
        for j, plate in enumerate(sp.plates()):     # heave plates: drag on the relative heave
            wr = fo.channel(f"w{j}") - v[2]
            drag[2] += 0.5 * sp.water_density * plate.drag_area * ca.sqrt(wr * wr + _DRAG_EPS**2) * wr

        zc = sp.wind_centroid
        Ut = r * m["wind_mean_speed"] + fo.channel("gust")
        wx = Ut * ca.cos(m["wind_heading"]) - (v[0] + v[4] * zc)
        wy = Ut * ca.sin(m["wind_heading"]) - (v[1] - v[3] * zc)
        kw = 0.5 * sp.air_density * sp.wind_shape_coefficient * sp.wind_area * m["wind_factor"]
        mag = kw * ca.sqrt(wx * wx + wy * wy + _DRAG_EPS**2)
        wind = ca.vertcat(*_load6(mag * wx, mag * wy, zc))

        fd = fo.drift_force
        drift = ca.vertcat(*_load6(cw * fd, sw * fd))

        hydro = -ca.mtimes(ca.DM(self.hydrostatic_stiffness()), q)
        hydro[2] += sp.displacement - self.mass * G
        damping = -ca.mtimes(ca.DM(self.damping_matrix()), v)
        return {"wave": wave, "drag": drag, "wind": wind, "drift": drift, "hydrostatic": hydro,
                "damping": damping}

    def block(self, external_force6) -> Block:
        """The hull Block: ``M q'' = hydrostatics + Morison + wind + drift + external_force6``.

        Parameters
        ----------
        external_force6
            Mooring generalised force ``[Fx, Fy, Fz, Mx, My, Mz]`` [N, N m] about O in global
            axes, an MX expression (of :attr:`pose`, usually); ``None`` or 0 for none.

        Returns
        -------
        Block
            x: ``<dof>`` and ``<dof>_vel`` per free DOF. p: ``wind_factor``, ``current_factor``
            and the metocean parameters of :data:`METOCEAN` (defaults from the environment,
            :func:`metocean_values`).
            out: the six DOFs ``surge`` .. ``yaw`` [m, rad] and the loads ``wind_force_x/_y``,
            ``wave_force_x/_y/_z``, ``drift_force_x/_y``, ``drag_force_x/_y`` [N] (drag: the
            relative-velocity drag of current + waves on the strips).
        """
        ext = ca.MX.zeros(6) if external_force6 is None else ca.vertcat(external_force6)
        if ext.shape != (6, 1):
            raise ModelError(f"external_force6 must be a 6-vector, got shape {ext.shape}")
        L = self.loads()
        total = L["wave"] + L["drag"] + L["wind"] + L["drift"] + L["hydrostatic"] + L["damping"] + ext
        free = [DOFS.index(d) for d in self.dofs]
        Minv = np.linalg.inv(self.mass_matrix()[np.ix_(free, free)])
        acc = ca.mtimes(ca.DM(Minv), ca.vertcat(*[total[i] for i in free]))
        x, ode = {}, {}
        for k, d in enumerate(self.dofs):
            x[d], x[d + "_vel"] = self._sym[d], self._sym[d + "_vel"]
            ode[d], ode[d + "_vel"] = self._sym[d + "_vel"], acc[k]
        q = self.pose
        out = {d: q[i] for i, d in enumerate(DOFS)}
        for key, name in (("wind", "wind_force"), ("wave", "wave_force"), ("drift", "drift_force"),
                          ("drag", "drag_force")):
            out[name + "_x"], out[name + "_y"] = L[key][0], L[key][1]
        out["wave_force_z"] = L["wave"][2]
        units = {**{d: _UNITS[d] for d in DOFS}, **{d + "_vel": _UNITS[d] + "/s" for d in self.dofs},
                 **{k: "N" for k in out if k not in DOFS}, "wind_factor": "-", "current_factor": "-",
                 **METOCEAN}
        nominal = {**{d: 10.0 if _UNITS[d] == "m" else 0.05 for d in self.dofs},
                   **{d + "_vel": 1.0 if _UNITS[d] == "m" else 0.01 for d in self.dofs}}
        values = {**{k: 0.0 for k in x}, "wind_factor": self.spec.wind_load_factor,
                  "current_factor": self.spec.current_load_factor,
                  **metocean_values(self.spec, self.forcing.env)}
        return Block(self.name, x=x, ode=ode,
                     p={k: self._sym[k] for k in ("wind_factor", "current_factor", *METOCEAN)},
                     out=out, nominal=nominal, units=units, values=values)
