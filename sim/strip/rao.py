"""Complex RAOs of the six rigid-body modes from strip theory, with viscous roll damping.

The equations of motion about the origin (midship, calm waterline), for each wave frequency
w, heading beta and speed U, at the encounter frequency w_e = w - k U cos(beta):

    [-w_e^2 (M + A(w_e, U)) + i w_e (B(w_e, U) + B_visc) + C] eta = F(w, beta, U)

solved for eta per unit wave amplitude (m/m and rad/m), phases relative to the wave elevation at
the origin, time factor exp(+i w_e t) (DESIGN.md).

**Encounter frequency near zero and negative.** Negative w_e (components overtaken by the ship
in following and quartering seas) is solved as it is: the section coefficients are even in w_e
and the potentials and complex added mass are conjugated (a real system), so the response of a
component of any sign comes out right without transforming the spectrum. Surge, sway and yaw
have no restoring, so their response grows without bound as w_e -> 0 while w stays finite; the
impedance is therefore evaluated at |w_e| no smaller than min(floor, w), floor =
``ENCOUNTER_FLOOR * sqrt(g / Lpp)`` (the sign of w_e kept; long waves at rest, w_e = w, are not
touched), and every cell where a wave keeps pace with the ship (|w_e| < floor < w) is flagged in
``RaoTable.low_encounter``: quasi-static there, surf-riding risk in following seas. Heave, roll
and pitch tend there to their quasi-static values, which the floor leaves unchanged.

**Roll damping.** The potential roll damping of the strips is completed by Ikeda's viscous
components (friction, eddy, lift, bilge keels, and the speed correction of the wave part), by
the simplified Ikeda method, or by a fraction of critical damping added to the potential part;
equivalently linearised at a roll amplitude (regular waves). For irregular seas the amplitude
follows from the RMS roll velocity (see :func:`sim.strip.roll_linearisation`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from sim.constants import NU_SEA_M2_S
from sim.hull.hydrostatics import section_table
from sim.roll_damping import RollDampingHull, simplified_ikeda_validity
from sim.strip.section_database import SectionDatabase, build_section_database, encounter_frequency_range, thread_map
from sim.strip.excitation import diffraction_forces, diffraction_products, excitation_kernels
from sim.strip.stf import (FORM_FACTOR, SURGE_ADDED_MASS_FRACTION, NodeIntegrals, StripGeometry, complex_added_mass,
                           mass_matrix, node_integrals, restoring_matrix, strip_geometry)
from sim.strip.strip_roll_damping import NaturalPeriods, StripRollDamping
from sim.hull.vessel import Vessel

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

MODES: tuple[str, ...] = ("surge", "sway", "heave", "roll", "pitch", "yaw")
ROTATIONAL = np.array([False, False, False, True, True, True])
ENCOUNTER_FLOOR: float = 0.15
"""|w_e| floor as a fraction of sqrt(g/Lpp) (FV1: 0.10 rad/s, a 61 s encounter period)."""
TRUSTED_FROUDE: float = 0.4
"""Strip theory is trusted up to about this Froude number; beyond it seakeep warns."""
DEFAULT_ROLL_AMPLITUDE_RAD: float = np.radians(5.0)
"""Roll amplitude at which the viscous damping is linearised for regular-wave RAOs."""
DATABASE_LOW_FRACTION: float = 0.25
"""The section database reaches down to this fraction of the floor; below it the coefficients are
held at their last value (forces there are negligible against the restoring)."""
PAIR_CHUNK: int = 256
"""(omega, beta) pairs whose kernels and diffraction products are held at once (bounds the memory:
about 55 kB per pair for a hull of 41 stations on a grid of 27 encounter frequencies)."""


@dataclass(frozen=True, slots=True, eq=False)
class RaoTable:
    """RAOs on a grid of speeds x headings x wave frequencies x modes.

    Attributes
    ----------
    speeds_m_s : (nu,)
    headings_rad : (nb,)  wave heading beta (rad), 180 deg = head seas
    omega : (nw,)  wave frequencies (rad/s)
    omega_e : (nu, nb, nw)  encounter frequencies (rad/s, signed)
    rao : complex (nu, nb, nw, 6)  per unit wave amplitude: m/m for translations, rad/m for rotations
    low_encounter : bool (nu, nb, nw)  |w_e| below the floor (quasi-static; surf-riding risk)
    roll_damping_viscous : (nu, nb, nw)  the viscous roll damping used (N m s/rad)
    roll_amplitude_rad : float  the amplitude it was linearised at
    warnings : tuple of str
    """

    speeds_m_s: FloatArray
    headings_rad: FloatArray
    omega: FloatArray
    omega_e: FloatArray
    rao: ComplexArray
    low_encounter: NDArray[np.bool_]
    roll_damping_viscous: FloatArray
    roll_amplitude_rad: float = DEFAULT_ROLL_AMPLITUDE_RAD
    warnings: tuple[str, ...] = field(default=())

    def amplitude(self, mode: str) -> FloatArray:
        """|RAO| of a mode: m/m, or deg/m for rotations (DESIGN.md units)."""
        j = MODES.index(mode)
        a = np.abs(self.rao[..., j])
        return np.degrees(a) if ROTATIONAL[j] else a

    def phase_deg(self, mode: str) -> FloatArray:
        """Phase lead relative to the wave elevation at the origin (deg)."""
        return np.degrees(np.angle(self.rao[..., MODES.index(mode)]))


class StripModel(StripRollDamping):
    """A vessel's strip-theory model: the section database and the rigid-body matrices.

    Build it once; :meth:`rao_table` is then cheap for any frequencies, headings and speeds
    whose encounter frequencies stay inside the database (it is extended when they do not).
    """

    def __init__(self, vessel: Vessel, *, section_method: str = "closefit", end_terms: bool = True,
                 omega_e_max: float = 8.0) -> None:
        self.vessel = vessel
        self.section_method = section_method
        self.end_terms = end_terms
        hull, hs, ld = vessel.hull, vessel.hydrostatics, vessel.loading
        self.g = vessel.gravity_m_s2
        self.rho = vessel.rho_kg_m3
        self.omega_floor = ENCOUNTER_FLOOR * np.sqrt(self.g / hull.lpp_m)
        self.geometry: StripGeometry = strip_geometry(hull)
        self._db_max = omega_e_max
        self.database: SectionDatabase = build_section_database(hull, DATABASE_LOW_FRACTION * self.omega_floor, omega_e_max,
                                                                method=section_method, rho_kg_m3=self.rho)
        self.zg_m = ld.kg_m - hull.draught_m
        self.mass = mass_matrix(mass_kg=ld.mass_kg, xg_m=ld.lcg_m, zg_m=self.zg_m, kxx_m=ld.kxx_m,
                                kyy_m=ld.kyy_m, kzz_m=ld.kzz_m)
        self.restoring = restoring_matrix(rho_kg_m3=self.rho, g=self.g, volume_m3=hs.volume_m3, awp_m2=hs.awp_m2,
                                          lcf_m=hs.lcf_m, gmt_m=hs.gmt_m, gml_m=hs.gml_m)
        tab = section_table(hull)
        self.roll_hull = RollDampingHull(
            lpp_m=hull.lpp_m, beam_m=hull.beam_m, draught_m=hull.draught_m,
            block_coefficient=min(hs.cb, 1.0), midship_coefficient=min(max(hs.cm, 1e-3), 1.0),
            og_m=hull.draught_m - ld.kg_m, volume_m3=hs.volume_m3,
            station_x_m=tab.x_m, station_beam_m=2.0 * tab.half_breadth_m, station_draught_m=tab.draught_m,
            station_area_coefficient=np.clip(tab.area_coefficient, 0.0, 1.0),
            wetted_surface_m2=hs.wetted_surface_m2,
            bilge_keel_length_m=vessel.roll_damping.bilge_keel_length_m,
            bilge_keel_breadth_m=vessel.roll_damping.bilge_keel_breadth_m,
            rho_kg_m3=self.rho, g_m_s2=self.g,
        )
        self._bw0_grid: tuple[FloatArray, FloatArray] | None = None
        self._integrals: NodeIntegrals | None = None
        self._periods: tuple[SectionDatabase, NaturalPeriods] | None = None
        warnings = list(self.database.warnings)
        if vessel.roll_damping.method == "simplified_ikeda":
            # the hull limits, checked at the natural roll frequency (the one the damping matters at)
            h = self.roll_hull
            t_roll = self.natural_periods().roll_s
            w_roll = 2.0 * np.pi / t_roll if np.isfinite(t_roll) else self.database.omega_grid[0]
            warnings += [f"simplified Ikeda method outside its validity: {w}" for w in simplified_ikeda_validity(
                lpp_m=h.lpp_m, beam_m=h.beam_m, draught_m=h.draught_m, block_coefficient=h.block_coefficient,
                midship_coefficient=h.midship_coefficient, og_m=h.og_m, omega=w_roll,
                bilge_keel_length_m=h.bilge_keel_length_m, bilge_keel_breadth_m=h.bilge_keel_breadth_m, g_m_s2=self.g)]
        self.warnings: tuple[str, ...] = tuple(warnings)

    @classmethod
    def for_table(cls, vessel: Vessel, omega: FloatArray, headings_rad: FloatArray, speeds_m_s: FloatArray,
                  **kwargs) -> "StripModel":
        """A model whose section database covers that table's encounter frequencies (built once: 1.05
        max |w - w^2 U cos(beta) / g|, rad/s); keywords go to the constructor."""
        floor = ENCOUNTER_FLOOR * np.sqrt(vessel.gravity_m_s2 / vessel.hull.lpp_m)
        top = encounter_frequency_range(_check_positive("omega", omega), speeds_m_s, headings_rad, floor,
                                        vessel.gravity_m_s2)[1]
        return cls(vessel, omega_e_max=top, **kwargs)

    # --- hydrodynamic pieces -------------------------------------------------------------
    @property
    def integrals(self) -> NodeIntegrals:
        """The strip integrals at the nodes of the current section database (built once per database)."""
        if self._integrals is None or self._integrals.database is not self.database:
            self._integrals = node_integrals(self.geometry, self.database)
        return self._integrals

    def _ensure_range(self, omega_e_abs_max: float) -> None:
        if omega_e_abs_max > self.database.omega_grid[-1]:
            self._db_max = 1.25 * omega_e_abs_max
            self.database = build_section_database(self.vessel.hull, DATABASE_LOW_FRACTION * self.omega_floor, self._db_max,
                                                   method=self.section_method, rho_kg_m3=self.rho)

    def floored(self, omega_e: FloatArray, omega: FloatArray | None = None) -> FloatArray:
        """Encounter frequencies with |w_e| raised to the floor, sign kept (w_e = 0 counts as +).

        The floor is min(floor, w): a long wave at rest (w_e = w, small) is left as it is; only
        components that keep pace with a moving ship (w_e -> 0 while w is not small) are raised.
        """
        we = np.asarray(omega_e, dtype=float)
        sign = np.where(we < 0.0, -1.0, 1.0)
        floor = self.omega_floor if omega is None else np.minimum(self.omega_floor, np.asarray(omega, dtype=float))
        return sign * np.maximum(np.abs(we), floor)

    def added_mass(self, omega_e: FloatArray, speed_m_s: FloatArray) -> ComplexArray:
        """Complex added mass A - i B / w_e (cells, 6, 6), including the surge model; w_e as given."""
        we = np.asarray(omega_e, dtype=float)
        m = complex_added_mass(self.geometry, self.database, we, speed_m_s, end_terms=self.end_terms,
                               integrals=self.integrals)
        mass = self.vessel.loading.mass_kg
        u = np.broadcast_to(np.asarray(speed_m_s, dtype=float), we.shape)
        m[:, 0, 0] += SURGE_ADDED_MASS_FRACTION * mass - 1j * self.surge_damping(u) / we
        return m

    def surge_damping(self, speed_m_s: FloatArray) -> FloatArray:
        """Linearised resistance 2R/U = rho S U C_F (1 + k) (N s/m), ITTC-57 friction line."""
        u = np.asarray(speed_m_s, dtype=float)
        hs = self.vessel.hydrostatics
        rn = np.maximum(u * self.vessel.hull.lpp_m / NU_SEA_M2_S, 1e5)
        cf = 0.075 / (np.log10(rn) - 2.0) ** 2
        return self.rho * hs.wetted_surface_m2 * u * cf * FORM_FACTOR

    @property
    def roll_about_g(self) -> FloatArray:
        """Mode vector of a pure roll about G: sway zg per radian of roll (Y_G = x2 - zg x4 = 0)."""
        v = np.zeros(6)
        v[1], v[3] = self.zg_m, 1.0
        return v

    def impedance(self, omega_e: FloatArray, speed_m_s: FloatArray, roll_damping_viscous: FloatArray) -> ComplexArray:
        """Z = -w_e^2 (M + A) + i w_e (B + B_visc) + C for cells (floored w_e), shape (cells, 6, 6)."""
        we = np.asarray(omega_e, dtype=float)
        z = -(we * we)[:, None, None] * (self.mass[None] + self.added_mass(we, speed_m_s)) + self.restoring[None]
        z[:, 3, 3] += 1j * we * np.asarray(roll_damping_viscous, dtype=float)
        return z

    # --- the table --------------------------------------------------------------------
    def solve(self, omega: FloatArray, heading_rad: FloatArray, speed_m_s: FloatArray,
              roll_damping_viscous: FloatArray, *, with_roll_response: bool = False):
        """RAOs for flat arrays of cells (w, beta, U) with a given viscous B44 per cell, shape (cells, 6).

        With ``with_roll_response`` also u = Z^-1 e4 (the response to a unit roll moment, per N m),
        from the same factorisation: returns (rao, u).
        """
        w = np.asarray(omega, dtype=float)
        b = np.asarray(heading_rad, dtype=float)
        u = np.asarray(speed_m_s, dtype=float)
        we_raw = w - w * w * u * np.cos(b) / self.g
        self._ensure_range(float(np.abs(we_raw).max()) if we_raw.size else 0.0)
        out = np.empty((w.size, 6), dtype=complex)
        resp = np.empty((w.size, 6), dtype=complex) if with_roll_response else None
        # the kernels and their products with the potentials depend on (w, beta) only: computed once
        # per pair, for all the speeds that share it, PAIR_CHUNK pairs at a time
        pairs, inv = np.unique(np.stack((w, b), axis=1), axis=0, return_inverse=True)
        inv = inv.ravel()
        order = np.argsort(inv, kind="stable")
        starts = np.searchsorted(inv[order], np.arange(0, pairs.shape[0] + PAIR_CHUNK, PAIR_CHUNK))
        integrals = self.integrals

        def chunk(k: int, p0: int) -> None:
            cells = order[starts[k]:starts[k + 1]]
            if cells.size == 0:
                return
            kern = excitation_kernels(self.geometry, self.database, pairs[p0:p0 + PAIR_CHUNK, 0],
                                      pairs[p0:p0 + PAIR_CHUNK, 1], rho_kg_m3=self.rho, g=self.g)
            products = diffraction_products(integrals, kern)
            local = inv[cells] - p0
            wc, uc = w[cells], u[cells]
            we = self.floored(we_raw[cells], wc)
            z = self.impedance(we, uc, roll_damping_viscous[cells])
            diff = diffraction_forces(self.geometry, self.database, kern, wc, uc, we, rho_kg_m3=self.rho,
                                      end_terms=self.end_terms, pair_index=local, products=products)
            rhs = (kern.froude_krylov[local] + diff)[..., None]
            if with_roll_response:
                e4 = np.zeros_like(rhs)
                e4[:, 3, 0] = 1.0
                sol = np.linalg.solve(z, np.concatenate((rhs, e4), axis=-1))
                out[cells], resp[cells] = sol[..., 0], sol[..., 1]
            else:
                out[cells] = np.linalg.solve(z, rhs)[..., 0]

        # the chunks write disjoint cells: side by side in threads (numpy and LAPACK release the GIL)
        thread_map(lambda job: chunk(*job), list(enumerate(range(0, pairs.shape[0], PAIR_CHUNK))))
        if not np.all(np.isfinite(out)):
            raise FloatingPointError("non-finite RAO: the equations of motion are singular for some cell")
        return (out, resp) if with_roll_response else out

    def rao_table(self, omega: FloatArray, headings_rad: FloatArray, speeds_m_s: FloatArray, *,
                  roll_amplitude_rad: float = DEFAULT_ROLL_AMPLITUDE_RAD) -> RaoTable:
        """The full table, viscous roll damping linearised at ``roll_amplitude_rad``."""
        w = _check_positive("omega", omega)
        b = np.asarray(headings_rad, dtype=float).ravel()
        if b.size == 0 or not np.all(np.isfinite(b)):
            raise ValueError("headings must be finite numbers (rad)")
        u = np.asarray(speeds_m_s, dtype=float).ravel()
        if u.size == 0 or not np.all(np.isfinite(u)) or np.any(u < 0.0):
            raise ValueError("speeds must be finite and >= 0 (m/s)")
        if not roll_amplitude_rad > 0.0:
            raise ValueError("the roll amplitude for the damping linearisation must be > 0 (rad)")
        U, B, W = np.meshgrid(u, b, w, indexing="ij")
        we = W - W * W * U * np.cos(B) / self.g
        visc = np.empty_like(we)
        for i, ui in enumerate(u):
            visc[i] = self.viscous_roll_damping(self.floored(we[i], W[i]), float(ui), roll_amplitude_rad)
        rao = self.solve(W.ravel(), B.ravel(), U.ravel(), visc.ravel()).reshape(we.shape + (6,))
        warnings = list(self.warnings)
        fn = u / np.sqrt(self.g * self.vessel.hull.lpp_m)
        for ui, f in zip(u, fn):
            if f > TRUSTED_FROUDE:
                warnings.append(f"speed {ui:.2f} m/s is Fn {f:.2f}: strip theory is trusted up to Fn {TRUSTED_FROUDE}")
        low = (np.abs(we) < self.omega_floor) & (W > self.omega_floor)
        return RaoTable(u, b, w, we, rao, low, visc, roll_amplitude_rad, tuple(warnings))


def _check_positive(name: str, values: FloatArray) -> FloatArray:
    a = np.asarray(values, dtype=float).ravel()
    if a.size == 0 or not np.all(np.isfinite(a)) or np.any(a <= 0.0):
        raise ValueError(f"{name} must be finite and > 0 (rad/s)")
    return a
