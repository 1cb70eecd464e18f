"""The nonlinear roll of a vessel at every speed of its RAO basis: what the motion engine needs to
integrate roll in time (sim.response.nonlinear_roll) on any course and at any speed.

Built once per vessel from the strip model, the RAO basis and the GZ surface:

- at each basis speed U_s, the equation's coefficients (sim.response.roll_model: I = I44 + A44,
  B1, B2 at the roll frequency) and the condensed roll impedance Z_r(w_e; U_s) on a log-spaced
  table of |w_e| (sim.response.roll_excitation, with the equation's viscous damping);
- the angles at which the run capsizes (the calm angle of vanishing stability of the surface, or
  the first downflooding angle of the vessel's openings if smaller) and the calm deck-edge angle.

Between basis speeds I, B1, B2 and Z_r are interpolated linearly in U (clipped at the ends), so the
moment of a component

.. math:: M_4(\\omega, \\beta; U) = F_r(\\omega, \\beta; U)\\, \\frac{C_{44} - \\omega_e^2 I(U) + i\\omega_e B_1(U)}{Z_r(\\omega_e; U)}

(F_r = H0_4 / u4 interpolated in the basis like every RAO) and the equation integrated with I(U),
B1(U), B2(U) give the small-wave roll X4 = F_r / Z_r at any speed, the resonance exact however
coarse the basis (roll_excitation's docstring). Everything is plain arrays, so a caller can keep
it on disk (:meth:`NonlinearRoll.arrays` / :meth:`NonlinearRoll.from_arrays`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray

from sim.response.effective_wave import effective_wave_transfer
from sim.response.gz_surface import GzSurface
from sim.response.roll_excitation import TABLE_POINTS
from sim.response.roll_model import RollCoefficients, roll_coefficients, roll_impedance
from sim.strip.rao import StripModel
from sim.strip.rao_basis import RaoBasis

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

_COEFFICIENT_FIELDS = ("inertia_kg_m2", "linear_damping_n_m_s", "quadratic_damping_n_m_s2", "potential_damping_n_m_s")
_SURFACE_ARRAYS = ("curve_heel_rad", "calm_q_m", "modes_m", "coefficients", "table_heel_rad", "table_amplitude_m",
                   "table_crest_x_m", "table_gz_m", "table_calm_gz_m")
_SURFACE_SCALARS = ("wave_length_m", "max_amplitude_m", "displacement_n", "gm_m", "vanishing_angle_rad",
                    "n_amplitudes", "n_crests", "truncation_error_m", "filled")


@dataclass(frozen=True, eq=False)
class NonlinearRoll:
    """Roll equation of a vessel over the basis speeds (see the module docstring). SI.

    Attributes
    ----------
    surface : GzSurface
    speeds_m_s : (n_s,)  increasing
    coefficients : tuple of RollCoefficients, one per speed
    table_omega : (n_t,)  |w_e| of the impedance tables (rad/s)
    impedance : (n_s, n_t) complex  Z_r (N m/rad) at positive w_e
    restoring_n_m : float  C44 of the strip model (N m/rad)
    omega_floor : float  the solver's encounter-frequency floor (rad/s)
    capsize_angle_rad : float  vanishing angle, or the downflooding angle if smaller
    downflooding_angle_rad, deck_edge_angle_rad : float or None  (calm water)
    """

    surface: GzSurface
    speeds_m_s: FloatArray
    coefficients: tuple[RollCoefficients, ...]
    table_omega: FloatArray
    impedance: ComplexArray
    restoring_n_m: float
    omega_floor: float
    capsize_angle_rad: float
    downflooding_angle_rad: float | None = None
    deck_edge_angle_rad: float | None = None

    @classmethod
    def build(cls, model: StripModel, basis: RaoBasis, surface: GzSurface, *,
              downflooding_angle_rad: float | None = None,
              deck_edge_angle_rad: float | None = None) -> "NonlinearRoll":
        """Coefficients and impedance tables at every speed of ``basis`` (~1.3 s per speed for FV1)."""
        if abs(model.g - basis.g) > 1e-9:
            raise ValueError("the strip model and the RAO basis use different gravity")
        lo = float(model.database.omega_grid[0])
        hi = 2.0 * float(model.database.omega_grid[-1])
        w = np.geomspace(lo, hi, TABLE_POINTS)
        coefs, tables = [], []
        for u in basis.speeds_m_s:
            c = roll_coefficients(model, surface, speed_m_s=float(u))
            coefs.append(c)
            tables.append(roll_impedance(model, w, float(u), c.linear_damping_n_m_s - c.potential_damping_n_m_s))
        cap = surface.vanishing_angle_rad
        if downflooding_angle_rad is not None:
            cap = min(cap, float(downflooding_angle_rad))
        return cls(surface, np.asarray(basis.speeds_m_s, dtype=float).copy(), tuple(coefs), w, np.array(tables),
                   float(model.restoring[3, 3]), float(basis.omega_floor), float(cap),
                   None if downflooding_angle_rad is None else float(downflooding_angle_rad),
                   None if deck_edge_angle_rad is None else float(deck_edge_angle_rad))

    # ------------------------------------------------------------------ speed interpolation
    def _speed_weights(self, speed_m_s: float) -> tuple[int, float]:
        u = float(np.clip(speed_m_s, self.speeds_m_s[0], self.speeds_m_s[-1]))
        if self.speeds_m_s.size == 1:
            return 0, 0.0
        i = int(np.clip(np.searchsorted(self.speeds_m_s, u) - 1, 0, self.speeds_m_s.size - 2))
        return i, (u - self.speeds_m_s[i]) / (self.speeds_m_s[i + 1] - self.speeds_m_s[i])

    def coefficients_at(self, speed_m_s: float) -> RollCoefficients:
        """I, B1, B2 (and the potential part of B1) interpolated linearly in U."""
        i, f = self._speed_weights(speed_m_s)
        a = self.coefficients[i]
        if f == 0.0:
            return a
        b = self.coefficients[i + 1]
        vals = {k: (1.0 - f) * getattr(a, k) + f * getattr(b, k) for k in _COEFFICIENT_FIELDS}
        return replace(a, speed_m_s=float(speed_m_s), **vals)

    def condensed_impedance(self, omega_e: ArrayLike, speed_m_s: float) -> ComplexArray:
        """Z_r (N m/rad) at signed encounter frequencies (already floored), linear in U and in log |w_e|;
        beyond the table the inertia and damping of its end node."""
        i, f = self._speed_weights(speed_m_s)
        z = self.impedance[i] if f == 0.0 else (1.0 - f) * self.impedance[i] + f * self.impedance[i + 1]
        we = np.asarray(omega_e, dtype=float)
        a = np.abs(we)
        lw = np.log(self.table_omega)
        lg = np.log(np.clip(a, self.table_omega[0], self.table_omega[-1]))
        re = np.interp(lg, lw, z.real)
        im = np.interp(lg, lw, z.imag)
        hi = self.table_omega[-1]
        beyond = a > hi
        if np.any(beyond):
            inertia, damping = (self.restoring_n_m - z.real[-1]) / hi ** 2, z.imag[-1] / hi
            re = np.where(beyond, self.restoring_n_m - a * a * inertia, re)
            im = np.where(beyond, a * damping, im)
        return np.where(we < 0.0, re - 1j * im, re + 1j * im)

    def _floored(self, we: FloatArray, omega: FloatArray) -> FloatArray:
        sign = np.where(we < 0.0, -1.0, 1.0)
        return sign * np.maximum(np.abs(we), np.minimum(self.omega_floor, omega))

    # ------------------------------------------------------------------ transfer functions
    def moment_transfer(self, basis: RaoBasis, omega: ArrayLike, heading_rad: ArrayLike,
                        speed_m_s: float) -> tuple[ComplexArray, FloatArray]:
        """(M4 per unit amplitude (N m/m), signed w_e (rad/s)) of components (w, beta) at speed U."""
        w = np.asarray(omega, dtype=float)
        b = np.asarray(heading_rad, dtype=float)
        we = basis.encounter(w, b, speed_m_s)
        f_r = _condensed_moment(basis, w, b, speed_m_s)
        m4 = f_r * self.coefficients_at(speed_m_s).impedance(we) / self.condensed_impedance(self._floored(we, w),
                                                                                             speed_m_s)
        if not np.all(np.isfinite(m4)):
            raise ValueError("non-finite roll moment transfer")
        return m4, we

    def roll_transfer(self, basis: RaoBasis, omega: ArrayLike, heading_rad: ArrayLike, speed_m_s: float) -> ComplexArray:
        """X4 = F_r / Z_r (rad/m): the small-wave limit of the time-domain roll at speed U."""
        w = np.asarray(omega, dtype=float)
        b = np.asarray(heading_rad, dtype=float)
        we = basis.encounter(w, b, speed_m_s)
        return _condensed_moment(basis, w, b, speed_m_s) / self.condensed_impedance(self._floored(we, w), speed_m_s)

    def equivalent_roll_transfer(self, basis: RaoBasis, omega: ArrayLike, heading_rad: ArrayLike, speed_m_s: float,
                                 variance_m2: ArrayLike) -> tuple[ComplexArray, float]:
        """(X4 (rad/m), sigma (rad/s)): the roll RAO with the quadratic damping stochastically linearised
        over components of these elevation variances (m^2),

            X4 = F_r / (Z_r + i w_e B_eq),  B_eq = sqrt(8 / pi) sigma B2,  sigma^2 = sum var |w_e X4|^2

        (Roberts 1982: the equivalent linear damping of B2 phi' |phi'| for a Gaussian roll velocity of
        RMS sigma). sigma is the unique root (the right side decreases in sigma), by bisection to 1e-6.
        The small-wave X4 of :meth:`roll_transfer` is the limit of vanishing variance."""
        w = np.asarray(omega, dtype=float)
        b = np.asarray(heading_rad, dtype=float)
        var = np.asarray(variance_m2, dtype=float)
        we = basis.encounter(w, b, speed_m_s)
        f_r = _condensed_moment(basis, w, b, speed_m_s)
        z_r = self.condensed_impedance(self._floored(we, w), speed_m_s)
        b2 = math.sqrt(8.0 / math.pi) * self.coefficients_at(speed_m_s).quadratic_damping_n_m_s2

        def rate(sigma: float) -> float:
            x = f_r / (z_r + 1j * we * b2 * sigma)
            return float(np.sqrt(np.sum(var * np.abs(we * x) ** 2)))

        lo, hi = 0.0, rate(0.0)
        while hi - lo > 1e-6 * max(hi, 1e-12):
            mid = 0.5 * (lo + hi)
            if rate(mid) > mid:
                lo = mid
            else:
                hi = mid
        sigma = 0.5 * (lo + hi)
        return f_r / (z_r + 1j * we * b2 * sigma), sigma

    def forcing_transfer(self, basis: RaoBasis, omega: ArrayLike, wavenumber: ArrayLike, heading_rad: ArrayLike,
                         speed_m_s: float) -> ComplexArray:
        """(3, n) rows per unit amplitude: M4 (N m), the effective wave's p and q (m) (roll_forcing's rows)."""
        m4, _ = self.moment_transfer(basis, omega, heading_rad, speed_m_s)
        out = np.empty((3, m4.size), dtype=complex)
        out[0] = m4
        out[1:] = effective_wave_transfer(wavenumber, heading_rad, self.surface.wave_length_m)
        return out

    # ------------------------------------------------------------------ storage
    def arrays(self) -> dict[str, np.ndarray]:
        """Every field as named arrays (for np.savez)."""
        s = self.surface
        out: dict[str, np.ndarray] = {f"surface_{k}": np.asarray(getattr(s, k)) for k in _SURFACE_ARRAYS}
        out.update({f"surface_{k}": np.asarray(getattr(s, k)) for k in _SURFACE_SCALARS})
        out["coefficient_table"] = np.array([[getattr(c, k) for k in ("inertia_kg_m2", "linear_damping_n_m_s",
                                                                        "quadratic_damping_n_m_s2", "displacement_n",
                                                                        "gm_m", "speed_m_s", "potential_damping_n_m_s",
                                                                        "fit_max_error")] for c in self.coefficients])
        out["fit_amplitudes_rad"] = np.asarray(self.coefficients[0].fit_amplitudes_rad)
        for k in ("speeds_m_s", "table_omega", "impedance", "restoring_n_m", "omega_floor", "capsize_angle_rad"):
            out[k] = np.asarray(getattr(self, k))
        for k in ("downflooding_angle_rad", "deck_edge_angle_rad"):
            v = getattr(self, k)
            out[k] = np.asarray(np.nan if v is None else v)
        return out

    @classmethod
    def from_arrays(cls, a: dict[str, np.ndarray]) -> "NonlinearRoll":
        """The inverse of :meth:`arrays`."""
        surf = {k: np.asarray(a[f"surface_{k}"]) for k in _SURFACE_ARRAYS}
        for k in _SURFACE_SCALARS:
            v = np.asarray(a[f"surface_{k}"]).item()
            surf[k] = int(v) if k in ("n_amplitudes", "n_crests", "filled") else float(v)
        surface = GzSurface(**surf)
        amps = tuple(float(x) for x in np.asarray(a["fit_amplitudes_rad"]))
        coefs = tuple(RollCoefficients(*(float(x) for x in row[:7]), fit_amplitudes_rad=amps, fit_max_error=float(row[7]))
                      for row in np.asarray(a["coefficient_table"]))

        def opt(k: str) -> float | None:
            v = float(np.asarray(a[k]).item())
            return None if math.isnan(v) else v

        return cls(surface, np.asarray(a["speeds_m_s"], dtype=float), coefs, np.asarray(a["table_omega"], dtype=float),
                   np.asarray(a["impedance"], dtype=complex), float(np.asarray(a["restoring_n_m"]).item()),
                   float(np.asarray(a["omega_floor"]).item()), float(np.asarray(a["capsize_angle_rad"]).item()),
                   opt("downflooding_angle_rad"), opt("deck_edge_angle_rad"))


def _condensed_moment(basis: RaoBasis, omega: FloatArray, heading_rad: FloatArray, speed_m_s: float) -> ComplexArray:
    """F_r = H0_4 / u4 (N m per m of wave amplitude), interpolated in the basis (RaoBasis's weights)."""
    u4 = basis.u[..., 3]
    if np.any(u4 == 0.0):
        raise ValueError("the RAO basis has a zero roll compliance (no roll response)")
    wts = basis._weights(omega, heading_rad, speed_m_s)
    return basis._interp(basis.h0[..., 3] / u4, *wts)
