"""Frank close-fit method: 2D radiation problem of a section by pulsating sources on its contour.

The section contour is cut into straight panels carrying a constant source density;
the potential is phi(P) = sum_j sigma_j int_j G(P, Q) dl_Q with the deep-water
free-surface Green function of a pulsating source (time factor exp(+i omega t),
nu = omega^2 / g, field point P = (y, z), source Q = (eta, zeta), both z <= 0):

.. math::

    G = \\ln r - \\ln r' - 2\\,\\mathrm{Re}[e^{\\nu Z} E_1(\\nu Z)] + 2\\pi i\\, e^{\\nu \\bar Z},
    \\qquad Z = (z + \\zeta) + i |y - \\eta|,

r the distance P-Q, r' the distance from P to the image (eta, -zeta). G satisfies
G_z = nu G on z = 0 and radiates outgoing waves, G -> 2 pi i e^{nu (z + zeta)}
e^{-i nu |y - eta|}. E_1 is taken on the upper side of its cut (Im Z >= 0 always).
The log terms are integrated analytically over a panel, and so is the wave term,
using d/dZ [e^{nu Z} E_1(nu Z)] = nu e^{nu Z} E_1(nu Z) - 1/Z, whence
int e^{nu Z} E_1(nu Z) dZ = [e^{nu Z} E_1(nu Z) + ln Z] / nu (panels crossing
y = eta are split there). The body condition d phi_k / dn = n_k is collocated at
the panel midpoints, the midpoint of the panel itself contributing pi sigma
(limit from the fluid side). The panel integrals are in :mod:`sim.sections.panel_integrals`,
e^w E_1(w) in :mod:`sim.sections.exponential_integral`.

Irregular frequencies (the sloshing eigenfrequencies of the interior of the section,
at which a source distribution on the contour is not unique) are removed by an
extended boundary condition (Ohmatsu 1975): extra source panels on the interior
waterline -B/2 < y < B/2, z = 0 (the "lid"), and phi = 0 imposed at their midpoints.
The interior problem then has Dirichlet data on all of its boundary and is unique
at every frequency, and so is the source density. The lid is needed only where an irregular
frequency can be near: it is used from nu = LID_ONSET_FRACTION nu_R (blended in over +-0.1 nu_R), nu_R = (pi / B) coth(pi T / B),
the first irregular frequency of the section's bounding rectangle, which bounds the section's own
from below (a smaller interior domain has a larger Dirichlet-sloshing eigenvalue); below it, the
plain method, 2.5 times cheaper and as accurate.

References
----------
Frank, W. (1967). Oscillation of cylinders in or below the free surface of deep fluids.
    NSRDC report 2375.
Ohmatsu, S. (1975). On the irregular frequencies in the theory of oscillating bodies in a
    free surface. Papers of the Ship Research Institute 48, Tokyo.
Wehausen, J. V. and Laitone, E. V. (1960). Surface waves. Handbuch der Physik 9, section 13
    (the pulsating source in deep water).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from sim.constants import GRAVITY_M_S2, RHO_SEA_KG_M3
from sim.sections.panel_integrals import _log_integrals, wave_integrals
from sim.sections.result import (
    ComplexArray,
    FloatArray,
    SectionHydrodynamics,
    check_contour,
    check_omega,
    coefficients_from_potentials,
    mirror_to_full,
    zero_result,
)

DEFAULT_PANELS_PER_HALF: int = 24
"""Default number of panels on the half contour; 24 (with the Richardson step) gives the semicircle coefficients within
1 % of the converged values up to omega^2 R / g = 2.6 (tests/sim/test_sections_closefit.py)."""

LID_ONSET_FRACTION: float = 0.6
"""The lid is used from about nu = LID_ONSET_FRACTION nu_R, nu_R = (pi / B) coth(pi T / B) the first irregular
frequency of the section's bounding rectangle (beam B = twice its largest half-breadth, draught T), a lower
bound of the section's own (the interior Dirichlet-sloshing eigenvalue grows as the domain shrinks). Below
it the plain Frank method is as accurate: against 96-panel solutions with the lid, within 0.08-0.60 % of each
coefficient's peak up to 0.8 nu_R, the 24-panel solution with the lid within 0.08-0.46 % (box, semicircle,
triangle: tests/sim/sections/test_sections_closefit.py; FV2 stations 0.01-0.5 %), for 1/2.5 of the cost."""
LID_BLEND_HALF_WIDTH: float = 0.1
"""The two discretisations differ by their panel error (up to 0.46 % of a peak on FV2's stations), so the
lid's share grows linearly from 0 at (LID_ONSET_FRACTION - 0.1) nu_R to 1 at (LID_ONSET_FRACTION + 0.1) nu_R
(both solved there): the coefficients have no step for the database's interpolation to see."""

CORNER_ANGLE_RAD: float = math.radians(15.0)
"""Turning angle above which an input vertex is kept as a panel node (hard chine, keel corner)."""


def _panel_nodes(y: FloatArray, z: FloatArray, n_panels: int) -> tuple[FloatArray, FloatArray]:
    """Nodes of n_panels (about) straight panels along the polyline, keeping its corners.

    The polyline is split at vertices turning by more than CORNER_ANGLE_RAD; each piece
    gets panels in proportion to its length (at least one), spaced evenly in arc length.
    """
    seg = np.hypot(np.diff(y), np.diff(z))
    direction = (np.diff(y) + 1j * np.diff(z)) / seg
    turn = np.abs(np.angle(direction[1:] * np.conj(direction[:-1])))
    corners = np.concatenate(([0], np.flatnonzero(turn > CORNER_ANGLE_RAD) + 1, [y.size - 1]))
    s = np.concatenate(([0.0], np.cumsum(seg)))
    total = s[-1]
    ys: list[FloatArray] = []
    zs: list[FloatArray] = []
    for k0, k1 in zip(corners[:-1], corners[1:]):
        # an even count per piece, so that every other node (the coarse grid of the
        # Richardson extrapolation) still lands on each corner
        count = 2 * max(1, int(round(0.5 * n_panels * (s[k1] - s[k0]) / total)))
        s_new = np.linspace(s[k0], s[k1], count + 1)[:-1]
        ys.append(np.interp(s_new, s, y))
        zs.append(np.interp(s_new, s, z))
    ys.append(np.array([y[-1]]))
    zs.append(np.array([z[-1]]))
    return np.concatenate(ys), np.concatenate(zs)


def _solve_half(
    body: ComplexArray, nu: FloatArray, with_lid: bool
) -> tuple[ComplexArray, FloatArray, FloatArray, FloatArray, FloatArray, ComplexArray]:
    """Source strengths and midpoint potentials on the port half for sway, heave and roll.

    body: panel nodes y + i z from the keel to the waterline. Symmetry halves the system:
    heave sources are even in y, sway and roll sources odd. Returns midpoints (complex),
    n_y, n_z, n_4, panel lengths and potentials (n_omega, 3, n_panels).
    """
    nb = body.size - 1
    half_beam = float(body[-1].real)
    if with_lid:
        nl = max(2, int(math.ceil(half_beam / (float(np.sum(np.abs(np.diff(body)))) / nb))))
        lid = np.linspace(0.0, half_beam, nl + 1) + 0j
    else:
        nl = 0
        lid = np.zeros(0, dtype=complex)
    # source panels: the port body from the keel to the waterline and on along the lid back to
    # the centreline (one polyline), then its mirror image; the unknowns are the port strengths
    # (the starboard ones equal them times the parity). The results of wave_integrals are laid
    # out by node: port panels at [0, size), starboard at [size + 1, 2 size + 1)
    port = np.concatenate((body, lid[::-1][1:])) if nl else body
    chains = [port, -np.conj(port)]
    size = nb + nl
    a = np.concatenate([c[:-1] for c in chains])
    b = np.concatenate([c[1:] for c in chains])
    stbd = slice(size + 1, 2 * size + 1)

    mid = 0.5 * (body[:-1] + body[1:])
    seg = body[1:] - body[:-1]
    length = np.abs(seg)
    normal = -1j * seg / length  # (n_y, n_z) = (t_z, -t_y): out of the body into the fluid
    n_y, n_z = normal.real, normal.imag
    n_4 = mid.real * n_z - mid.imag * n_y

    # frequency-independent Rankine part, then the wave part for every frequency at once
    self_pairs = (np.arange(nb), np.arange(nb))
    i_r, g_r = _log_integrals(mid, a, b, self_pairs)
    i_i, g_i = _log_integrals(mid, np.conj(a), np.conj(b), None)
    field = 0.5 * (port[:-1] + port[1:])   # body midpoints, then lid midpoints
    w_int, dwdn = wave_integrals(field, chains, nu, normal)
    if dwdn is None:  # pragma: no cover - a normal is always given
        raise RuntimeError("wave-term normal derivatives missing")
    grad_log = g_r - g_i
    grad_n = grad_log.real * n_y[:, None] + grad_log.imag * n_z[:, None]
    rankine = i_r - i_i
    n_w = nu.size
    mat = np.empty((2, n_w, size, size), dtype=complex)   # parity +1 (heave), -1 (sway, roll)
    np.add(dwdn[..., :size], dwdn[..., stbd], out=mat[0, :, :nb])
    np.subtract(dwdn[..., :size], dwdn[..., stbd], out=mat[1, :, :nb])
    mat[0, :, :nb] += (grad_n[:, :size] + grad_n[:, size:])[None]
    mat[1, :, :nb] += (grad_n[:, :size] - grad_n[:, size:])[None]
    if nl:
        # lid condition d phi / dz = 0 just below the lid (Ohmatsu 1975); since G_z = nu G on
        # z = 0 but for the source's own delta, (phi_z - nu phi)(y, 0-) = -2 pi sigma_lid(y);
        # on z = 0, ln r - ln r' vanishes for every source, so G = W there (w_int is nu W)
        w_lid = w_int[:, nb:]
        np.add(w_lid[..., :size], w_lid[..., stbd], out=mat[0, :, nb:])
        np.subtract(w_lid[..., :size], w_lid[..., stbd], out=mat[1, :, nb:])
        diag = np.arange(nb, size)
        mat[:, :, diag, diag] -= 2.0 * np.pi
    rhs = np.zeros((2, 1, size, 2), dtype=complex)
    rhs[0, 0, :nb, 0] = n_z
    rhs[1, 0, :nb, 0] = n_y
    rhs[1, 0, :nb, 1] = n_4
    sigma = np.linalg.solve(mat, np.broadcast_to(rhs, (2, n_w, size, 2)))
    potentials = np.empty((n_w, 3, nb), dtype=complex)
    # phi = (ln r - ln r' + W) sigma on the body, W = w_int / nu
    w_body = w_int[:, :nb]
    inv_nu = (1.0 / nu)[:, None, None]
    phi_even = ((rankine[:, :size] + rankine[:, size:]) @ sigma[0, :, :, :1]
                + inv_nu * ((w_body[..., :size] + w_body[..., stbd]) @ sigma[0, :, :, :1]))
    phi_odd = ((rankine[:, :size] - rankine[:, size:]) @ sigma[1]
               + inv_nu * ((w_body[..., :size] - w_body[..., stbd]) @ sigma[1]))
    potentials[:, 1, :] = phi_even[..., 0]
    potentials[:, 0, :] = phi_odd[..., 0]
    potentials[:, 2, :] = phi_odd[..., 1]
    return mid, n_y, n_z, n_4, length, potentials


def _interpolate_half(s_from: FloatArray, pot_from: ComplexArray, s_to: FloatArray) -> ComplexArray:
    """Potentials at arc positions s_from (m from the keel) carried to s_to, linearly in arc length.

    The mirror image of the first point (sway and roll odd, heave even) is put before the
    keel; beyond the last point the last two are extrapolated linearly (waterline end).
    """
    parity = np.array([-1.0, 1.0, -1.0])[None, :, None]
    s_ext = np.concatenate(([-s_from[0]], s_from))
    pot_ext = np.concatenate((parity * pot_from[:, :, :1], pot_from), axis=-1)
    idx = np.clip(np.searchsorted(s_ext, s_to) - 1, 0, s_ext.size - 2)
    frac = (s_to - s_ext[idx]) / (s_ext[idx + 1] - s_ext[idx])
    return pot_ext[:, :, idx] * (1.0 - frac) + pot_ext[:, :, idx + 1] * frac


def closefit_section(
    y_m: ArrayLike,
    z_m: ArrayLike,
    omega: ArrayLike,
    *,
    rho: float = RHO_SEA_KG_M3,
    n_panels: int | None = None,
    irregular_frequency_removal: bool = True,
    lid_onset_fraction: float = LID_ONSET_FRACTION,
) -> SectionHydrodynamics:
    """Sway, heave and roll added mass, damping and potentials of a section by Frank's close-fit method.

    Parameters
    ----------
    y_m, z_m : array_like, shape (k,)
        Port half of a symmetric section: half-breadths (m, >= 0) and heights (m, <= 0,
        up from the calm waterline), from the keel (first point) to the waterline (last
        point, z = 0). A first point off the centreline gets a point (0, z) added before it.
    omega : array_like, shape (n,)
        Radian frequencies (rad/s, > 0). Deep water.
    rho : float
        Water density (kg/m^3).
    n_panels : int, optional
        Number of panels on the half contour (default DEFAULT_PANELS_PER_HALF = 24);
        vertices turning more than 15 degrees are kept, so a few more may be used.
    irregular_frequency_removal : bool
        Add the interior waterline lid (Ohmatsu 1975) so that no irregular frequency
        spoils the result (default True). False gives the plain Frank method.
    lid_onset_fraction : float
        With removal on, the lid is used from nu = omega^2 / g = lid_onset_fraction nu_R,
        nu_R the bound of the first irregular frequency, blended in linearly over
        +-LID_BLEND_HALF_WIDTH nu_R (see LID_ONSET_FRACTION, the default); 0 puts it at every
        frequency.

    Returns
    -------
    SectionHydrodynamics
        Coefficients per metre about (y=0, z=0); potentials at the full-section panel
        midpoints, time factor exp(+i omega t), unit velocity amplitude, with
        a_jk - i b_jk / omega = -rho * sum(phi_k n_j dl) (n out of the body).

    Raises
    ------
    ValueError
        Bad contour (see :func:`sim.sections.result.check_contour`) or omega <= 0.

    Notes
    -----
    A section of zero beam or zero draught returns zero coefficients, no panels and a
    warning. Frank (1967); Ohmatsu (1975); see the module docstring for the formulation.
    """
    w = check_omega(omega)
    y, z = check_contour(y_m, z_m)
    scale = max(float(y.max()), float(-z.min()), 0.0)
    if float(y.max()) <= 1e-9 * max(scale, 1.0) or float(-z.min()) <= 1e-9 * max(scale, 1.0):
        return zero_result(w, "closefit", "section of zero beam or zero draught: all coefficients are zero")
    if not (math.isfinite(lid_onset_fraction) and lid_onset_fraction >= 0.0):
        raise ValueError(f"lid_onset_fraction must be a finite number >= 0, got {lid_onset_fraction!r}")
    n = DEFAULT_PANELS_PER_HALF if n_panels is None else int(n_panels)
    if n < 2:
        raise ValueError(f"n_panels must be at least 2, got {n_panels!r}")
    nu = w * w / GRAVITY_M_S2

    ny_, nz_ = _panel_nodes(y, z, n)
    body = ny_ + 1j * nz_
    half_beam = float(y[-1])
    # the lid where an irregular frequency can be near: nu_R bounds the first one from below
    lid_ok = irregular_frequency_removal and half_beam > 1e-9 * scale
    beam, draught = 2.0 * float(y.max()), float(-z.min())
    nu_r = (math.pi / beam) / math.tanh(math.pi * draught / beam)
    if not lid_ok:
        share = np.zeros(nu.shape)
    elif lid_onset_fraction == 0.0:
        share = np.ones(nu.shape)
    else:
        share = np.clip((nu / nu_r - lid_onset_fraction + LID_BLEND_HALF_WIDTH) / (2.0 * LID_BLEND_HALF_WIDTH),
                        0.0, 1.0)
    # Richardson extrapolation: flat constant-strength panels on a curved contour converge
    # as O(h) (the curvature inside each panel is missed), so 2 phi(h) - phi(2h) is O(h^2).
    s_node = np.concatenate(([0.0], np.cumsum(np.abs(np.diff(body)))))
    s_fine = 0.5 * (s_node[:-1] + s_node[1:])
    s_coarse = 0.5 * (s_node[:-2:2] + s_node[2::2])
    potentials_half = np.zeros((nu.size, 3, body.size - 1), dtype=complex)
    for lid, sel in ((False, np.flatnonzero(share < 1.0)), (True, np.flatnonzero(share > 0.0))):
        if sel.size:
            fine = _solve_half(body, nu[sel], lid)
            coarse = _solve_half(body[::2], nu[sel], lid)
            mid, n_y, n_z, n_4, length, pot_fine = fine
            weight = (share[sel] if lid else 1.0 - share[sel])[:, None, None]
            potentials_half[sel] += weight * (2.0 * pot_fine - _interpolate_half(s_coarse, coarse[5], s_fine))

    coefs = coefficients_from_potentials(w, potentials_half, n_y, n_z, n_4, length, rho)
    py, pz, pny, pnz, plen, pot = mirror_to_full(mid.real, mid.imag, n_y, n_z, length, potentials_half)
    return SectionHydrodynamics(
        omega=w, **coefs, panel_y=py, panel_z=pz, panel_ny=pny, panel_nz=pnz, panel_length=plen,
        potentials=pot, method="closefit", warnings=(),
    )
