"""Integrals over straight panels of the 2D pulsating-source Green function in deep water.

G = ln r - ln r' - 2 Re[e^{nu Z} E_1(nu Z)] + 2 pi i e^{nu conj(Z)}, Z = (z + zeta) + i |y - eta|
(time factor exp(+i omega t), nu = omega^2 / g): the log terms and the wave term are
integrated analytically over each panel, the latter through
d/dZ [e^{nu Z} E_1(nu Z)] = nu e^{nu Z} E_1(nu Z) - 1/Z (panels crossing y = eta are split
there). Used by the close-fit section solver, :mod:`sim.sections.closefit`.

References
----------
Frank, W. (1967). Oscillation of cylinders in or below the free surface of deep fluids.
    NSRDC report 2375.
Wehausen, J. V. and Laitone, E. V. (1960). Surface waves. Handbuch der Physik 9, section 13
    (the pulsating source in deep water).
"""

from __future__ import annotations

import threading
from typing import Sequence

import numpy as np

from sim.sections.exponential_integral import ExpE1Rays, taylor_table
from sim.sections.result import ComplexArray, FloatArray

KERNEL_SOURCE_VERSION: int = 2
"""The version of sim/sections/_wave_kernel.c this module calls (its SOURCE_VERSION): a build older
than the source is not used (and tests/sim/sections/test_wave_kernel.py fails to say so)."""

try:  # the compiled kernel (setup.py; optional): the same integrals as wave_integrals_numpy
    from sim.sections import _wave_kernel
except ImportError:  # pragma: no cover - a build without a C compiler
    _wave_kernel = None
if _wave_kernel is not None and getattr(_wave_kernel, "SOURCE_VERSION", None) != KERNEL_SOURCE_VERSION:
    _wave_kernel = None  # pragma: no cover - a stale build: pip install -e . rebuilds it


def _log_integrals(
    p: ComplexArray, a: ComplexArray, b: ComplexArray, self_pairs: tuple[np.ndarray, np.ndarray] | None
) -> tuple[FloatArray, ComplexArray]:
    """int_a^b ln|p - q| dl_q over straight segments, and its gradient w.r.t. p.

    p: field points (Nf,) as y + i z; a, b: segment ends (Ns,). Returns the integral
    (Nf, Ns) and its gradient as d/dy + i d/dz (Nf, Ns). In the local frame
    (xi along the segment, eta to its left): I = [x ln r - x] + eta * theta,
    dI/dxi = ln(r_a / r_b), dI/deta = theta (angle subtended). For self_pairs (field
    point at the segment midpoint) theta is the limit -pi from the right-hand side,
    which is the fluid side for the contour orientation used here.
    """
    d = b - a
    length = np.abs(d)
    t = d / length
    u = (p[:, None] - a[None, :]) * np.conj(t)[None, :]
    xi = u.real
    eta = u.imag
    x1 = -xi
    x2 = length[None, :] - xi
    r1sq = x1 * x1 + eta * eta
    r2sq = x2 * x2 + eta * eta
    theta = np.arctan2(eta * length[None, :], eta * eta + x1 * x2)
    if self_pairs is not None:
        theta[self_pairs] = -np.pi
        eta[self_pairs] = 0.0
    with np.errstate(divide="ignore", invalid="ignore"):
        l1 = np.where(r1sq > 0.0, 0.5 * np.log(r1sq), 0.0)
        l2 = np.where(r2sq > 0.0, 0.5 * np.log(r2sq), 0.0)
    integral = x2 * l2 - x1 * l1 - length[None, :] + eta * theta
    grad = ((l1 - l2) + 1j * theta) * t[None, :]
    return integral, grad


_BLOCK_ELEMENTS: int = 24_000
"""Frequencies x (field point, node) pairs evaluated together: the complex arrays of a block (about
400 kB each) stay in cache."""


_LAST_RAYS: list[ExpE1Rays] = []
_RAYS_KEPT: int = 8
_RAYS_LOCK = threading.Lock()


def _rays(nu: FloatArray) -> ExpE1Rays:
    """The evaluator of A = -2 f - 2 pi i e and e for these frequencies; the last few are kept, since
    the stations of a hull are solved on the same grid (in one or two groups: without and with the lid)."""
    with _RAYS_LOCK:     # the sections of a hull may be solved in threads
        found = _cached_rays(nu)
    if found is not None:
        return found
    rays = ExpE1Rays(nu, -2.0, -2j * np.pi)
    with _RAYS_LOCK:
        found = _cached_rays(nu)      # another thread may have built it meanwhile
        if found is not None:
            return found
        _LAST_RAYS.insert(0, rays)
        del _LAST_RAYS[_RAYS_KEPT:]
    return rays


def _cached_rays(nu: FloatArray) -> ExpE1Rays | None:
    """The kept evaluator for these frequencies, moved to the front; None if there is none (hold the lock)."""
    for k, rays in enumerate(_LAST_RAYS):
        if rays.nu.shape == nu.shape and np.array_equal(rays.nu, nu):
            _LAST_RAYS.insert(0, _LAST_RAYS.pop(k))
            return rays
    return None


def wave_integrals(
    p: ComplexArray, chains: Sequence[ComplexArray], nu: FloatArray, normal: ComplexArray | None = None
) -> tuple[ComplexArray, ComplexArray | None]:
    """Panel integrals of the wave part W (see :func:`wave_integrals_numpy`, same arguments and results).

    By the compiled kernel (sim/sections/_wave_kernel.c, the same formulas evaluated pair by pair,
    2.7 times faster on FV2's stations) where it was built, else by the numpy path. The two agree
    within 1e-12 of the largest integral on the close-fit solver's panels (tests/sim/sections/
    test_wave_kernel.py); next to a panel a thousand times shorter than its neighbours both lose
    digits to the cancellation in the differences of f near |nu Z| = 6 (up to 3e-10 for numpy and
    1.5e-9 for the kernel against mpmath, a reviewer found), which no section of the solver has.
    """
    if _wave_kernel is None:  # pragma: no cover - a build without a C compiler
        return wave_integrals_numpy(p, chains, nu, normal)
    return wave_integrals_compiled(p, chains, nu, normal)


_KERNEL_TABLE: tuple[float, float, int, ComplexArray, ComplexArray] | None = None


def _kernel_table() -> tuple[float, float, int, ComplexArray, ComplexArray]:
    """The Taylor table of :func:`sim.sections.exponential_integral.taylor_table` with the coefficients
    of each centre contiguous (centre, power), as the kernel reads them."""
    global _KERNEL_TABLE
    if _KERNEL_TABLE is None:
        d_r, d_t, n_t, w0, coef = taylor_table()
        _KERNEL_TABLE = (d_r, d_t, n_t, np.ascontiguousarray(w0), np.ascontiguousarray(coef.T))
    return _KERNEL_TABLE


def wave_integrals_compiled(
    p: ComplexArray, chains: Sequence[ComplexArray], nu: FloatArray, normal: ComplexArray | None = None
) -> tuple[ComplexArray, ComplexArray | None]:
    """:func:`wave_integrals` by the compiled kernel; ImportError if it was not built."""
    if _wave_kernel is None:
        raise ImportError("sim.sections._wave_kernel was not built (pip install needs a C compiler)")
    nu = np.ascontiguousarray(nu, dtype=float).ravel()
    field = np.ascontiguousarray(p, dtype=complex).ravel()
    nodes = np.ascontiguousarray(np.concatenate(chains), dtype=complex)
    valid = np.ones(nodes.size, dtype=np.uint8)
    valid[np.cumsum([c.size for c in chains]) - 1] = 0
    grad = np.zeros(0, dtype=complex) if normal is None else np.ascontiguousarray(normal, dtype=complex).ravel()
    order = None if np.all(np.diff(nu) >= 0.0) else np.argsort(nu, kind="stable")   # the kernel sweeps nu upwards
    w_out = np.empty((nu.size, field.size, nodes.size), dtype=complex)
    d_out = np.empty((nu.size, grad.size, nodes.size), dtype=complex)
    d_r, d_t, n_t, w0, coef = _kernel_table()
    _wave_kernel.wave_integrals(field, nodes, valid, nu if order is None else np.ascontiguousarray(nu[order]),
                                grad, w_out, d_out, w0, coef, d_r, d_t, n_t, coef.shape[1])
    if order is not None:
        inverse = np.empty_like(order)
        inverse[order] = np.arange(order.size)
        w_out, d_out = w_out[inverse], d_out[inverse]
    return w_out, (None if normal is None else d_out)


def wave_integrals_numpy(
    p: ComplexArray, chains: Sequence[ComplexArray], nu: FloatArray, normal: ComplexArray | None = None
) -> tuple[ComplexArray, ComplexArray | None]:
    """Panel integrals of the wave part W = -2 Re[e^{nu Z} E1(nu Z)] + 2 pi i e^{nu conj(Z)}.

    p: field points (Nf,) as y + i z; chains: polylines of source panels (nodes y + i z, z <= 0);
    nu (n_omega,). Results are laid out by node: with the chains' nodes concatenated (Nn),
    entry q is the panel from node q to node q + 1, and the last entry of each chain is zero.
    Returns nu int W dl (n_omega, Nf, Nn) (the 1/nu below left out) and, with ``normal`` (unit
    normals n_y + i n_z of the first n_grad field points), int dW/dn_p dl (n_omega, n_grad, Nn).

    With f = e^{nu Z} E1(nu Z), e = e^{nu Z}, g = f + ln(nu Z) and, on a panel (or piece of it)
    where s = sign(y - eta) is constant, c = 1 / (dZ/dl) = 1 / (t_zeta - i s t_eta):

        int W dl = [-2 Re(g c) + 2 pi i conj(e c)] / nu,
        int dW/dn dl = -2 Re(f kappa) + 2 pi i conj(e kappa),  kappa = c (n_z + i s n_y),

    differences between the panel's ends, i.e. Re(Delta A c) + 2 pi i Re(Delta e c) with
    A = -2 f - 2 pi i e, plus -2 Re(Delta ln Z c) in the first (nu cancels in Delta ln(nu Z)).
    A panel crossing the vertical through the field point (Z real there) is split at the
    crossing. f and e come for every frequency at once from :class:`ExpE1Rays`.
    """
    nu = np.asarray(nu, dtype=float)
    rays = _rays(nu)
    nodes = np.concatenate(chains)
    nn = nodes.size
    ends = np.cumsum([c.size for c in chains]) - 1          # last node of each chain: no panel
    valid = np.ones(nn, dtype=bool)
    valid[ends] = False
    a = nodes
    b = np.roll(nodes, -1)
    b[~valid] = a[~valid] + 1.0                               # a dummy unit panel, zeroed below
    length = np.abs(b - a)
    t = (b - a) / length
    n_nu, nf = nu.size, p.size
    n_grad = 0 if normal is None else normal.size
    w_out = np.empty((n_nu, nf, nn), dtype=complex)
    d_out = np.empty((n_nu, n_grad, nn), dtype=complex) if normal is not None else None
    log_nu = np.log(nu)
    two_pi = 2.0 * np.pi
    step = max(1, _BLOCK_ELEMENTS // (nn * max(1, nu.size)))
    for r0 in range(0, nf, step):
        r1 = min(nf, r0 + step)
        rows = r1 - r0
        m = rows * nn
        y_p = p.real[r0:r1, None]
        z_p = p.imag[r0:r1, None]
        zq = (z_p + nodes.imag[None, :]) + 1j * np.abs(y_p - nodes.real[None, :])
        dy_a = y_p - a.real[None, :]
        sig1 = np.sign(dy_a)
        sig2 = np.sign(y_p - b.real[None, :])
        sig1 = np.where(sig1 == 0.0, sig2, sig1)
        sig2 = np.where(sig2 == 0.0, sig1, sig2)
        sig1 = np.where(sig1 == 0.0, 1.0, sig1)
        sig2 = np.where(sig2 == 0.0, 1.0, sig2)
        c2 = 1.0 / (t.imag[None, :] - 1j * sig2 * t.real[None, :])
        c2[:, ~valid] = 0.0
        ii, jj = np.nonzero((sig1 != sig2) & valid[None, :])
        with np.errstate(divide="ignore", invalid="ignore"):
            s_star = np.clip(dy_a[ii, jj] / t.real[jj], 0.0, length[jj])
        z_star = z_p[ii, 0] + a.imag[jj] + s_star * t.imag[jj] + 0j
        dc = 1.0 / (t.imag[jj] - 1j * sig1[ii, jj] * t.real[jj]) - c2[ii, jj]
        # ln Z, frequency-independent (ln(nu Z) = ln nu + ln Z), and g(0) = -gamma (f(0) taken as 0)
        zq_f = np.concatenate((zq.ravel(), z_star))
        zero = zq_f == 0.0
        lnz_f = np.log(np.where(zero, 1.0, zq_f))
        big_a, big_e = rays(zq_f, lnz_f)
        lnz_f[zero] = -np.euler_gamma
        lnz, lnz_s = lnz_f[:m].reshape(rows, nn), lnz_f[m:]
        d_lnz = np.empty((rows, nn), dtype=complex)
        np.subtract(lnz.ravel()[1:], lnz.ravel()[:-1], out=d_lnz.ravel()[:-1])
        d_lnz[-1, -1] = 0.0
        log_term = -2.0 * (d_lnz * c2).real
        log_term[ii, jj] -= 2.0 * ((lnz_s - lnz[ii, jj]) * dc).real
        # the -ln nu that g(0) = -gamma leaves out where Z = 0: 2 ln nu Re(Delta[Z = 0] c)
        zero_term = None
        if zero.any():
            zr = zero[:m].reshape(rows, nn).astype(float)
            d_zero = np.zeros((rows, nn))
            d_zero.ravel()[:-1] = zr.ravel()[1:] - zr.ravel()[:-1]
            zero_term = 2.0 * (d_zero * c2).real
            zero_term[ii, jj] += 2.0 * ((zero[m:] - zr[ii, jj]) * dc).real
        # differences node q+1 - node q over the flattened block (junk at the chain ends, where c = 0)
        d_a = np.empty((n_nu, m), dtype=complex)
        d_e = np.empty((n_nu, m), dtype=complex)
        np.subtract(big_a[:, 1:m], big_a[:, :m - 1], out=d_a[:, :-1])
        np.subtract(big_e[:, 1:m], big_e[:, :m - 1], out=d_e[:, :-1])
        d_a[:, -1] = 0.0
        d_e[:, -1] = 0.0
        d_a = d_a.reshape(n_nu, rows, nn)
        d_e = d_e.reshape(n_nu, rows, nn)
        # corrections of the panels split at the crossing: (v* - v_a) (c1 - c2)
        flat_a = ii * nn + jj
        da1 = big_a[:, m:] - big_a[:, flat_a]
        de1 = big_e[:, m:] - big_e[:, flat_a]
        blk = w_out[:, r0:r1]
        np.add((d_a * c2).real, log_term, out=blk.real)
        np.multiply((d_e * c2).real, two_pi, out=blk.imag)
        blk[:, ii, jj] += (da1 * dc).real + 1j * two_pi * (de1 * dc).real
        if zero_term is not None:
            blk.real += log_nu[:, None, None] * zero_term
        g1 = min(r1, n_grad)
        if d_out is not None and normal is not None and g1 > r0:
            gr = g1 - r0
            nrm = normal[r0:g1, None]
            kap = c2[:gr] * (nrm.imag + 1j * sig2[:gr] * nrm.real)
            dblk = d_out[:, r0:g1]
            np.copyto(dblk.real, (d_a[:, :gr] * kap).real)
            np.multiply((d_e[:, :gr] * kap).real, two_pi, out=dblk.imag)
            sel = ii < gr
            ig, jg = ii[sel], jj[sel]
            nk = nrm[ig, 0]
            dk = (dc[sel] + c2[ig, jg]) * (nk.imag + 1j * sig1[ig, jg] * nk.real) - kap[ig, jg]
            dblk[:, ig, jg] += (da1[:, sel] * dk).real + 1j * two_pi * (de1[:, sel] * dk).real
    return w_out, d_out
