"""A precomputed RAO basis: fast RAOs at any frequency, heading and speed, with the roll damping
of any amplitude or sea state applied afterwards in closed form.

For each cell (U, beta, w) the solver's impedance Z0 holds the potential damping and the part
of the viscous roll damping that does not depend on the roll amplitude, B1(w_e, U). Ikeda's
eddy and bilge-keel parts grow linearly with the amplitude, B(phi_a) = B1 + D phi_a (D from two
evaluations of the full method; the friction part's weak dependence on amplitude is folded in).
With H0 = Z0^-1 F and u = Z0^-1 e4 (the response to a unit roll moment), an extra roll damping
dB gives, by the Sherman-Morrison formula (exact, not an approximation),

    H = H0 - (i w_e dB) u H0_4 / (1 + i w_e dB u_4).

In a regular wave dB = D phi_a; in an irregular sea (stochastic linearisation) the equivalent
amplitude is phi_a = 3 sqrt(pi/8) sigma_phidot / |w_e| (sim.roll_damping.equivalent_roll_amplitude),
so that dB = D 3 sqrt(pi/8) sigma_phidot / |w_e| and the fixed point on sigma_phidot costs only
array arithmetic.

Interpolation between grid cells: linear in w, in beta (periodic) and in U, on the complex
values; tests/sim/test_rao_basis.py measures its error against direct solves (within about 1 %
of the peak for half-steps of 2.5 deg and 0.025 rad/s). Between grid SPEEDS the resonance moves in
w (the encounter frequency changes), and linear interpolation in U can miss a roll peak by tens
of per cent in quartering seas: build the basis at the speeds that will be used.
Only headings 0..180 deg are solved: beta and 360 - beta give equal surge, heave and pitch and
opposite sway, roll and yaw (the hull is symmetric).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import brentq

from sim.strip.rao import DEFAULT_ROLL_AMPLITUDE_RAD, StripModel

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

AMPLITUDE_PROBES_RAD: tuple[float, float] = (np.radians(2.0), np.radians(12.0))
"""Roll amplitudes at which Ikeda's damping is evaluated to split it into B1 + D phi_a."""
EQUIVALENT_FACTOR: float = 3.0 * np.sqrt(np.pi / 8.0)
"""phi_a = EQUIVALENT_FACTOR sigma_phidot / w: the regular amplitude of equal damping (Roberts 1982)."""
MAX_EQUIVALENT_AMPLITUDE_RAD: float = np.radians(45.0)
LATERAL = np.array([False, True, False, True, False, True])


def amplitude_split(model: StripModel, omega_e: FloatArray, speed_m_s: float) -> tuple[FloatArray, FloatArray]:
    """(D, B1): the viscous roll damping as B1 + D phi_a (N m s/rad, N m s/rad^2), Ikeda's (or the
    vessel's method's) damping evaluated at the two AMPLITUDE_PROBES_RAD and split linearly, both >= 0."""
    lo = model.viscous_roll_damping(omega_e, speed_m_s, AMPLITUDE_PROBES_RAD[0])
    hi = model.viscous_roll_damping(omega_e, speed_m_s, AMPLITUDE_PROBES_RAD[1])
    slope = np.maximum((hi - lo) / (AMPLITUDE_PROBES_RAD[1] - AMPLITUDE_PROBES_RAD[0]), 0.0)
    return slope, np.maximum(lo - slope * AMPLITUDE_PROBES_RAD[0], 0.0)


@dataclass(frozen=True, slots=True, eq=False)
class RaoBasis:
    """RAO basis on speeds x headings (full circle) x frequencies.

    Attributes
    ----------
    speeds_m_s : (nu,)  increasing
    headings_rad : (nb,)  0 .. 2 pi (both ends), equal steps
    omega : (nw,)  increasing wave frequencies (rad/s)
    g : float
    h0 : complex (nu, nb, nw, 6)  RAOs with the amplitude-independent roll damping
    u : complex (nu, nb, nw, 6)  response to a unit roll moment (per N m)
    slope : (nu, nb, nw)  D, viscous roll damping per radian of roll amplitude (N m s/rad^2)
    b1 : (nu, nb, nw)  amplitude-independent viscous roll damping (N m s/rad)
    omega_floor : float  the solver's encounter-frequency floor (rad/s)
    """

    speeds_m_s: FloatArray
    headings_rad: FloatArray
    omega: FloatArray
    g: float
    h0: ComplexArray
    u: ComplexArray
    slope: FloatArray
    b1: FloatArray
    omega_floor: float

    # ------------------------------------------------------------------ build
    @classmethod
    def build(cls, model: StripModel, *, speeds_m_s: FloatArray, omega: FloatArray,
              heading_step_deg: float = 5.0) -> "RaoBasis":
        """Solve the basis on the grid; headings every ``heading_step_deg`` (must divide 180)."""
        u_grid = np.asarray(speeds_m_s, dtype=float).ravel()
        w = np.asarray(omega, dtype=float).ravel()
        if u_grid.size == 0 or np.any(np.diff(u_grid) <= 0) or np.any(u_grid < 0):
            raise ValueError("speeds must be increasing and >= 0 (m/s)")
        if w.size < 2 or np.any(np.diff(w) <= 0) or np.any(w <= 0):
            raise ValueError("omega must be increasing and > 0 (rad/s)")
        n_half = int(round(180.0 / heading_step_deg))
        if n_half < 1 or abs(n_half * heading_step_deg - 180.0) > 1e-9:
            raise ValueError("heading_step_deg must divide 180")
        half = np.radians(np.linspace(0.0, 180.0, n_half + 1))
        U, B, W = np.meshgrid(u_grid, half, w, indexing="ij")
        g = model.g
        we = model.floored(W - W * W * U * np.cos(B) / g, W)
        slope = np.empty_like(we)
        b1 = np.empty_like(we)
        for i, ui in enumerate(u_grid):
            slope[i], b1[i] = amplitude_split(model, we[i], float(ui))
        flat = (W.ravel(), B.ravel(), U.ravel())
        # RAOs and the response to a unit roll moment (F = e4) from the same impedance
        h0, u_resp = model.solve(*flat, b1.ravel(), with_roll_response=True)
        h0 = h0.reshape(we.shape + (6,))
        u_resp = u_resp.reshape(we.shape + (6,))
        # mirror to the full circle: beta -> 2 pi - beta, lateral modes change sign
        sign = np.where(LATERAL, -1.0, 1.0)
        h_full = np.concatenate((h0, sign * h0[:, -2:0:-1]), axis=1)
        # the impedance depends on beta only through w_e (cos beta): u(2 pi - beta) = u(beta)
        u_full = np.concatenate((u_resp, u_resp[:, -2:0:-1]), axis=1)
        slope_full = np.concatenate((slope, slope[:, -2:0:-1]), axis=1)
        b1_full = np.concatenate((b1, b1[:, -2:0:-1]), axis=1)
        headings = np.radians(np.linspace(0.0, 360.0, 2 * n_half + 1))
        h_full = np.concatenate((h_full, h_full[:, :1]), axis=1)
        u_full = np.concatenate((u_full, u_full[:, :1]), axis=1)
        slope_full = np.concatenate((slope_full, slope_full[:, :1]), axis=1)
        b1_full = np.concatenate((b1_full, b1_full[:, :1]), axis=1)
        return cls(u_grid, headings, w, g, h_full, u_full, slope_full, b1_full, model.omega_floor)

    # ------------------------------------------------------------------ lookup
    def _weights(self, omega: FloatArray, heading_rad: FloatArray, speed_m_s: float):
        w = np.asarray(omega, dtype=float)
        b = np.mod(np.asarray(heading_rad, dtype=float), 2.0 * np.pi)
        uq = float(np.clip(speed_m_s, self.speeds_m_s[0], self.speeds_m_s[-1]))
        iw = np.clip(np.searchsorted(self.omega, w) - 1, 0, self.omega.size - 2)
        fw = np.clip((w - self.omega[iw]) / (self.omega[iw + 1] - self.omega[iw]), 0.0, 1.0)
        step = self.headings_rad[1] - self.headings_rad[0]
        ib = np.clip(np.floor(b / step).astype(int), 0, self.headings_rad.size - 2)
        fb = (b - self.headings_rad[ib]) / step
        if self.speeds_m_s.size == 1:
            iu, fu = 0, 0.0
        else:
            iu = int(np.clip(np.searchsorted(self.speeds_m_s, uq) - 1, 0, self.speeds_m_s.size - 2))
            fu = (uq - self.speeds_m_s[iu]) / (self.speeds_m_s[iu + 1] - self.speeds_m_s[iu])
        return iw, fw, ib, fb, iu, fu

    def _interp(self, arr: np.ndarray, iw, fw, ib, fb, iu, fu) -> np.ndarray:
        def at_speed(k: int) -> np.ndarray:
            a = arr[k]
            fwv = fw[(...,) + (None,) * (a.ndim - 2)]
            fbv = fb[(...,) + (None,) * (a.ndim - 2)]
            v00, v01 = a[ib, iw], a[ib, iw + 1]
            v10, v11 = a[ib + 1, iw], a[ib + 1, iw + 1]
            return (1 - fbv) * ((1 - fwv) * v00 + fwv * v01) + fbv * ((1 - fwv) * v10 + fwv * v11)
        out = at_speed(iu)
        if fu > 0.0:
            out = (1.0 - fu) * out + fu * at_speed(iu + 1)
        return out

    def encounter(self, omega: FloatArray, heading_rad: FloatArray, speed_m_s: float) -> FloatArray:
        """Signed encounter frequency w - w^2 U cos(beta) / g (rad/s), deep water."""
        w = np.asarray(omega, dtype=float)
        return w - w * w * speed_m_s * np.cos(heading_rad) / self.g

    def parts(self, omega: FloatArray, heading_rad: FloatArray, speed_m_s: float):
        """Interpolated (h0, u, slope, w_e) for components (any shape).

        The roll resonance is a pole of u_4 = (Z0^-1)_44, and a linear interpolation of the RAOs
        misses it when the roll is lightly damped (the peak narrower than the grid step). So the
        RAOs are split exactly into smooth parts, interpolated, and put together again:

            H0 = Hc + r H0_4,   u = r / z_4,   H0_4 = m / z_4,

        with z_4 = 1 / u_4 the roll impedance (the Schur complement of Z0 on roll), r = u z_4 the
        response per unit roll (r_4 = 1), m = H0_4 z_4 the condensed wave moment (as the nonlinear
        roll's excitation) and Hc = H0 - r H0_4 the response with the roll held (Hc_4 = 0). r, m and
        Hc are interpolated linearly in w, z_4 ~ C - w_e^2 (I + A) + i w_e B linearly in w^2 (exact at
        zero speed for constant A and B), which keeps the resonance where it is between the nodes.
        Exact at the grid nodes; surge, heave and pitch (r = 0) are interpolated as before.
        """
        wts = self._weights(omega, heading_rad, speed_m_s)
        slope = self._interp(self.slope, *wts)
        we = self.encounter(omega, heading_rad, speed_m_s)
        # the split is made on the (one or two) basis speeds the interpolation reads, not all of them
        iu, fu = wts[4], wts[5]
        near = slice(iu, iu + 2)
        wts = (*wts[:4], 0, fu)
        u, h0 = self.u[near], self.h0[near]
        u4 = u[..., 3]
        if np.any(u4 == 0.0):
            return self._interp(h0, *wts), self._interp(u, *wts), slope, we
        z4 = 1.0 / u4
        r = u * z4[..., None]
        h04 = h0[..., 3]
        held = h0 - r * h04[..., None]
        iw = wts[0]
        w = np.asarray(omega, dtype=float)
        lo, hi = self.omega[iw] ** 2, self.omega[iw + 1] ** 2
        fw2 = np.clip((w * w - lo) / (hi - lo), 0.0, 1.0)
        z4i = self._interp(z4, iw, fw2, *wts[2:])
        ri = self._interp(r, *wts)
        roll = self._interp(h04 * z4, *wts) / z4i
        h0 = self._interp(held, *wts) + ri * roll[..., None]
        return h0, ri / z4i[..., None], slope, we

    @staticmethod
    def apply_roll_damping(h0: ComplexArray, u: ComplexArray, extra_damping: FloatArray,
                           omega_e: FloatArray) -> ComplexArray:
        """Sherman-Morrison: RAOs with the roll damping increased by ``extra_damping`` (N m s/rad)."""
        d = 1j * np.asarray(omega_e) * np.asarray(extra_damping)
        return h0 - (d / (1.0 + d * u[..., 3]))[..., None] * u * h0[..., 3:4]

    def rao(self, omega: FloatArray, heading_rad: FloatArray, speed_m_s: float, *,
            roll_amplitude_rad: float | None = None, roll_velocity_rms_rad_s: float | None = None) -> ComplexArray:
        """RAOs (..., 6) at components, roll damping at a regular amplitude or for an RMS roll velocity.

        Without either, the regular-wave default amplitude (5 deg) is used.
        """
        h0, u, slope, we = self.parts(omega, heading_rad, speed_m_s)
        return self.apply_roll_damping(h0, u, slope * self._amplitude(we, roll_amplitude_rad, roll_velocity_rms_rad_s), we)

    def _amplitude(self, we: FloatArray, amp: float | None, sigma: float | None) -> FloatArray:
        if sigma is not None:
            a = EQUIVALENT_FACTOR * sigma / np.maximum(np.abs(we), self.omega_floor)
            return np.minimum(a, MAX_EQUIVALENT_AMPLITUDE_RAD)
        return np.full(np.shape(we), DEFAULT_ROLL_AMPLITUDE_RAD if amp is None else amp)

    def stochastic_rao(self, omega: FloatArray, heading_rad: FloatArray, variance_m2: FloatArray,
                       speed_m_s: float) -> tuple[ComplexArray, float]:
        """RAOs of the components of a sea with the roll damping linearised for it, and sigma_phidot.

        sigma = sqrt(sum var |w_e H4(sigma)|^2) solved with Brent's method (unique root: more
        damping, less roll). Returns (rao (..., 6), sigma_phidot in rad/s).
        """
        h0, u, slope, we = self.parts(omega, heading_rad, speed_m_s)
        var = np.asarray(variance_m2, dtype=float)
        awe = np.abs(we)
        fac = slope * EQUIVALENT_FACTOR / np.maximum(awe, self.omega_floor)
        cap = slope * MAX_EQUIVALENT_AMPLITUDE_RAD

        def h_at(sigma: float) -> ComplexArray:
            return self.apply_roll_damping(h0, u, np.minimum(fac * sigma, cap), we)

        def g(sigma: float) -> float:
            return float(np.sqrt(np.sum(var * (awe * np.abs(h_at(sigma)[..., 3])) ** 2)))

        g0 = g(0.0)
        if g0 <= 1e-9:
            return h_at(0.0), 0.0
        sigma = brentq(lambda s: s - g(s), 0.0, g0, xtol=1e-10, rtol=1e-6)
        return h_at(sigma), float(sigma)
