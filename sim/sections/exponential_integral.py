"""The exponential integral of a complex argument, e^w E1(w), vectorised, for the 2D Green functions.

Power series (A&S 5.1.11) for |w| < 6 and near the negative real axis, continued fraction
(A&S 5.1.22, even form) elsewhere below |w| = 40, asymptotic expansion (A&S 5.1.51) above;
relative accuracy better than 1e-11 against scipy.special.exp1.

References
----------
Abramowitz, M. and Stegun, I. A. (1964). Handbook of mathematical functions, 5.1.11 (series
    of E_1), 5.1.22 (continued fraction), 5.1.51 (asymptotic expansion).
"""

from __future__ import annotations

import math

import numpy as np

from sim.sections.result import ComplexArray, FloatArray

_SERIES_COEF = np.array([1.0 / (k * math.factorial(k)) for k in range(1, 131)])
# A&S 5.1.11: E1(w) = -gamma - ln w - sum_{k>=1} (-w)^k / (k k!)
_ASYMPTOTIC_COEF = np.array([(-1.0) ** k * math.factorial(k) for k in range(0, 21)])
# A&S 5.1.51: e^w E1(w) ~ sum_k (-1)^k k! / w^(k+1); 20 terms are exact to 1e-15 for |w| >= 40
_SERIES_RADIUS = 6.0      # |w| below which the power series (40 terms) is used: error < 1e-15
_ASYMPTOTIC_RADIUS = 40.0  # |w| above which the asymptotic expansion is used
_CF_DEPTH = 60             # depth of the continued fraction, rel. error < 2e-12 where used
_CHUNK = 8192              # elements per block in the series loop (kept in cache)


def _series_block(w: ComplexArray, n_terms: int, logw: ComplexArray, ew: ComplexArray) -> ComplexArray:
    """e^w E1(w) from the power series (A&S 5.1.11), evaluated block-wise in place."""
    out = np.empty_like(w)
    for start in range(0, w.size, _CHUNK):
        sl = slice(start, start + _CHUNK)
        mw = -w[sl]
        acc = np.full(mw.shape, _SERIES_COEF[n_terms - 1], dtype=complex)
        for k in range(n_terms - 2, -1, -1):
            np.multiply(acc, mw, out=acc)
            acc += _SERIES_COEF[k]
        np.multiply(acc, mw, out=acc)
        acc += np.euler_gamma
        acc += logw[sl]
        np.multiply(acc, ew[sl], out=acc)
        out[sl] = -acc
    return out


def exp_e1(w: ComplexArray) -> tuple[ComplexArray, ComplexArray, ComplexArray]:
    """f = e^w E1(w), g = f + ln w and e^w for Re w <= 0, Im w >= 0 (upper side of the cut).

    Vectorised; power series for |w| < 6 and near the negative real axis, continued
    fraction (A&S 5.1.22, even form) elsewhere below |w| = 40, asymptotic expansion above.
    Relative accuracy better than 1e-11 against scipy.special.exp1 over the quadrant.
    g is finite at w = 0 (g(0) = -gamma); f(0) is returned as 0 and must not be used.
    """
    shape = w.shape
    wf = np.ascontiguousarray(w, dtype=complex).ravel()
    x = wf.real
    y = np.abs(wf.imag)  # forces the upper side of the cut (+0 imaginary part)
    wf = x + 1j * y
    ex = np.exp(x)
    ew = np.empty_like(wf)
    ew.real = ex * np.cos(y)
    ew.imag = ex * np.sin(y)
    r2 = x * x + y * y
    logw = np.empty_like(wf)
    with np.errstate(divide="ignore"):
        logw.real = 0.5 * np.log(r2)
    logw.imag = np.arctan2(y, x)
    f = np.empty_like(wf)
    small = r2 < _SERIES_RADIUS**2
    if small.all():  # the common case at ship scale: no gathering needed
        with np.errstate(invalid="ignore"):
            f = _series_block(wf, 40, logw, ew)
        return _finish(f, logw, r2, ew, shape)
    large = r2 >= _ASYMPTOTIC_RADIUS**2
    middle = ~(small | large)
    near_axis = middle & (y < -x)  # within 45 deg of the negative real axis: continued fraction is slow there
    cf = middle & ~near_axis
    for mask, n_terms in ((small, 40), (near_axis, 130)):
        idx = np.flatnonzero(mask)
        if idx.size:
            with np.errstate(invalid="ignore"):
                f[idx] = _series_block(wf[idx], n_terms, logw[idx], ew[idx])
    idx = np.flatnonzero(cf)
    if idx.size:
        ww = wf[idx]
        t = ww + (2 * _CF_DEPTH + 1)
        for k in range(_CF_DEPTH, 0, -1):
            t = (ww + (2 * k - 1)) - (k * k) / t
        f[idx] = 1.0 / t
    idx = np.flatnonzero(large)
    if idx.size:
        iw = 1.0 / wf[idx]
        acc = np.full(idx.size, _ASYMPTOTIC_COEF[-1], dtype=complex)
        for c in _ASYMPTOTIC_COEF[-2::-1]:
            acc = c + acc * iw
        f[idx] = acc * iw
    return _finish(f, logw, r2, ew, shape)


def _finish(
    f: ComplexArray, logw: ComplexArray, r2: FloatArray, ew: ComplexArray, shape: tuple[int, ...]
) -> tuple[ComplexArray, ComplexArray, ComplexArray]:
    """g = f + ln w with its finite limit -gamma at w = 0 (where f itself is set to 0)."""
    with np.errstate(invalid="ignore"):
        g = f + logw
    zero = r2 == 0.0
    if np.any(zero):
        f[zero] = 0.0
        g[zero] = -np.euler_gamma
    return f.reshape(shape), g.reshape(shape), ew.reshape(shape)



# --- e^w E1(w) on rays w = nu z: many frequencies nu for each point z -------------------------
_RAY_TERMS = 41               # powers 0..40 of the series below |w| = 6: remainder below 1e-16
_HARMONIC = np.concatenate(([0.0], np.cumsum(1.0 / np.arange(1, _RAY_TERMS))))
_TAYLOR_STEP = 0.035          # cell of the log-polar table of Taylor centres, in ln|w| and in arg w
_TAYLOR_TERMS = 10            # |w - w0| <= 0.025 |w0| in a cell: remainder below 1e-16 |f|
_TABLE: tuple[float, float, int, ComplexArray, ComplexArray] | None = None


def taylor_table() -> tuple[float, float, int, ComplexArray, ComplexArray]:
    """Log-polar grid of centres w0 over 6 <= |w| <= 40, pi/2 <= arg w <= pi, with the Taylor
    coefficients f^(n)(w0) / n! of f = e^w E1(w); from f' = f - 1/w,
    f^(n) = f^(n-1) - (-1)^(n-1) (n-1)! / w^n. Built once, from :func:`exp_e1` (2475 centres)."""
    global _TABLE
    if _TABLE is None:
        span = math.log(_ASYMPTOTIC_RADIUS / _SERIES_RADIUS)
        n_r = int(math.ceil(span / _TAYLOR_STEP))
        n_t = int(math.ceil(0.5 * math.pi / _TAYLOR_STEP))
        d_r, d_t = span / n_r, 0.5 * math.pi / n_t
        lr = math.log(_SERIES_RADIUS) + (np.arange(n_r) + 0.5) * d_r
        th = 0.5 * math.pi + (np.arange(n_t) + 0.5) * d_t
        w0 = np.exp(lr[:, None] + 1j * th[None, :]).ravel()
        coef = np.empty((_TAYLOR_TERMS, w0.size), dtype=complex)
        deriv = exp_e1(w0)[0]
        coef[0] = deriv
        inv_w = 1.0 / w0
        term = inv_w.copy()            # (-1)^(n-1) (n-1)! / w^n for n = 1
        for n in range(1, _TAYLOR_TERMS):
            deriv = deriv - term
            coef[n] = deriv / math.factorial(n)
            term = term * (-n) * inv_w
        _TABLE = (d_r, d_t, n_t, w0, coef)
    return _TABLE


def _terms_for_radius(r: float) -> int:
    """Number of powers (0 .. K-1) of the series below |w| = r <= 6: H_n r^n / n! < 1e-18 for n >= K."""
    r = min(r, _SERIES_RADIUS)
    term = 1.0
    for n in range(1, _RAY_TERMS):
        term *= r / n
        if term * _HARMONIC[n] < 1e-18 and r < n + 1:
            return n
    return _RAY_TERMS


class ExpE1Rays:
    """s f + c e^w and e^w at w = nu_i z_j, f = e^w E1(w), for a fixed set of nu > 0 and any z.

    The same function as :func:`exp_e1` (Re z <= 0, Im z >= 0, upper side of the cut; f(0)
    taken as 0), organised for a sweep over frequencies: nu_i = omega_i^2 / g are fixed, the
    points z_j = (z + zeta) + i |y - eta| come in batches. Below |w| = 6 (A&S 5.1.11, times the
    series of e^w; the product of e^w with Ein(w) has the coefficients H_n / n!, H_n the
    harmonic numbers):

        e^w = sum_n w^n / n!,   f = sum_n H_n w^n / n! - (gamma + ln nu + ln z) e^w,

    with w^n = nu^n z^n, so that both sums for every (nu_i, z_j) are one matrix product of
    nu_i^n / n! (built here, once) with the powers z_j^n. From |w| = 6 to 40, f is the Taylor
    series about the nearest centre of a log-polar table (10 terms, the derivatives from
    f' = f - 1/w) and e^w = (e^{w/8})^8, e^{w/8} from the same product; above |w| = 40, the
    asymptotic expansion A&S 5.1.51 and numpy's exp. Against :func:`exp_e1`: absolute
    difference below 3e-13 (where |w| < 6, |f| >= 0.1 there), relative 4e-12 above, the
    accuracy of :func:`exp_e1` itself.

    Parameters
    ----------
    nu : array_like (n,)
        Wave numbers omega^2 / g (1/m, > 0), any order.
    f_scale, e_weight : float or complex
        s and c of the first result (default f itself).
    """

    def __init__(self, nu: FloatArray, f_scale: complex = 1.0, e_weight: complex = 0.0) -> None:
        self.nu = np.array(nu, dtype=float).ravel()
        self.f_scale, self.e_weight = f_scale, e_weight
        k = np.arange(_RAY_TERMS)
        inv_fact = np.array([1.0 / math.factorial(j) for j in k])
        vand = np.power(self.nu[:, None], k[None, :]) * inv_fact[None, :]
        vand[vand < 1e-200] = 0.0      # negligible terms, kept out of the subnormal range
        a = np.euler_gamma + np.log(self.nu)
        n = self.nu.size
        left = np.empty((2 * n, _RAY_TERMS), dtype=complex)
        left[:n] = vand
        left[n:] = f_scale * (vand * _HARMONIC[None, :] - a[:, None] * vand)
        self._real = bool(np.isreal(f_scale))
        # one real product when s is real: [e^w; s (P - a e^w)] with P = sum H_n w^n / n!
        self._left = np.ascontiguousarray(left.real) if self._real else left
        self._left8 = vand * np.power(0.125, k)[None, :]          # e^{w/8}
        self._log_nu = np.log(self.nu)
        self._nu_max = float(self.nu.max())
        self._order = np.argsort(self.nu, kind="stable")
        self._log_nu_sorted = self._log_nu[self._order]
        self._sorted = bool(np.all(np.diff(self.nu) >= 0.0))

    def __call__(self, z: ComplexArray, log_z: ComplexArray | None = None) -> tuple[ComplexArray, ComplexArray]:
        """(s f + c e^w, e^w), each of shape (nu.size, z.size), z flattened.

        log_z: ln z if the caller has it (any value where z = 0).
        """
        zz = np.asarray(z, dtype=complex).ravel()
        zz = zz.real + 1j * np.abs(zz.imag)
        n, m = self.nu.size, zz.size
        zero = np.flatnonzero(zz == 0.0)
        if log_z is None:
            lnz = np.log(np.where(zz == 0.0, 1.0, zz))
        else:
            lnz = np.asarray(log_z, dtype=complex).ravel().copy()
            lnz[zero] = 0.0
        # as many powers as the largest |w| below 6 needs: H_n r^n / n! < 1e-18 from there on
        r = self._nu_max * float(np.exp(lnz.real.max())) if m > zero.size else 0.0
        k = _terms_for_radius(r)
        pw = np.empty((k, m), dtype=complex)     # z^n, by doubling: z^(f+i) = z^i z^f
        pw[0] = 1.0
        filled = 1
        while filled < k:
            top = pw[filled - 1] * zz
            c = min(filled, k - filled)
            np.multiply(pw[:c], top[None, :], out=pw[filled:filled + c])
            filled += c
        pw_r = pw.view(float).reshape(k, 2 * m)
        with np.errstate(all="ignore"):  # the series is garbage (and may overflow) where |w| > 6
            prod = (self._left[:, :k] @ pw_r).view(complex) if self._real else self._left[:, :k] @ pw
            e, out = prod[:n], prod[n:]
            out += (self.e_weight - self.f_scale * lnz)[None, :] * e
        if zero.size:
            out[:, zero] = self.e_weight
            e[:, zero] = 1.0
        self._beyond_series(zz, lnz, zero, pw_r, out, e)
        return out, e

    def _beyond_series(self, zz: ComplexArray, lnz: ComplexArray, zero: np.ndarray, pw_r: FloatArray,
                       out: ComplexArray, e: ComplexArray) -> None:
        """Overwrite the pairs with |nu z| >= 6: rows nu >= 6 / |z| of each column."""
        n, m = self.nu.size, zz.size
        key = math.log(_SERIES_RADIUS) - lnz.real
        key[zero] = np.inf
        first = np.searchsorted(self._log_nu_sorted, key, side="left")
        count = n - first
        total = int(count.sum())
        if not total:
            return
        cols = np.repeat(np.arange(m), count)
        rank = np.arange(total) - np.repeat(np.cumsum(count) - count - first, count)   # row in sorted order
        rows = rank if self._sorted else self._order[rank]
        w = self.nu[rows] * zz[cols]
        lr = self._log_nu[rows] + lnz.real[cols]
        large = lr >= math.log(_ASYMPTOTIC_RADIUS)
        any_large = bool(large.any())
        mid = np.flatnonzero(~large) if any_large else slice(None)
        # e^w = (e^{w/8})^8 on the rows that reach |w| = 6, e^{w/8} from the series (|w/8| < 5)
        r0 = int(first.min())
        need = self._order[r0:]
        with np.errstate(all="ignore"):
            e8 = (self._left8[need, :pw_r.shape[0]] @ pw_r).view(complex)
        ew = e8.ravel()[(rank - r0) * m + cols]
        ew *= ew
        ew *= ew
        ew *= ew
        if any_large:
            big = np.flatnonzero(large)
            ew[big] = np.exp(w[big])
        d_r, d_t, n_t, w0, coef = taylor_table()
        ir = ((lr[mid] - math.log(_SERIES_RADIUS)) * (1.0 / d_r)).astype(np.int64)
        np.minimum(np.maximum(ir, 0, out=ir), w0.size // n_t - 1, out=ir)
        it = ((lnz.imag[cols[mid]] - 0.5 * math.pi) * (1.0 / d_t)).astype(np.int64)
        np.minimum(np.maximum(it, 0, out=it), n_t - 1, out=it)
        idx = ir * n_t + it
        d = w[mid] - w0[idx]
        acc = coef[-1].take(idx)
        for j in range(_TAYLOR_TERMS - 2, -1, -1):
            acc *= d
            acc += coef[j].take(idx)
        fv = acc if not any_large else np.empty(total, dtype=complex)
        if any_large:
            fv[mid] = acc
            iw = 1.0 / w[big]
            acc = np.full(big.size, _ASYMPTOTIC_COEF[-1], dtype=complex)
            for cc in _ASYMPTOTIC_COEF[-2::-1]:
                acc = cc + acc * iw
            fv[big] = acc * iw
        if self.f_scale != 1.0:
            fv *= self.f_scale
        if self.e_weight != 0.0:
            fv += self.e_weight * ew
        flat = rows * m + cols
        out.ravel()[flat] = fv
        e.ravel()[flat] = ew
