"""A wave-frequency grid that resolves the zero-speed roll resonance, for sums over frequencies.

Spectral moments on a grid are sums m_n = sum_k S(w_k) |H(w_k)|^2 w_k^n dw_k (trapezoid). Near
a lightly damped resonance |H|^2 is close to a Lorentzian of half width at half power g
(= zeta w_r); on an infinite lattice of step h its sum is, exactly,

    h sum_k g / ((w_k - w_r)^2 + g^2) = pi sinh(a) / (cosh(a) - cos(b)),   a = 2 pi g / h,

b = 2 pi (w_r - w_0) / h the offset of the peak from a node (Poisson summation). The exact integral
is pi: the sum is off by up to 1 / sinh(a) relatively, 9 % at h = 2 g, 0.4 % at h = g. A small
fishing vessel at zero speed without bilge keels has a roll half-power band 2 g of 0.003 rad/s
(FV2), against the advisor's 0.035 rad/s steps: its roll is then missed by 30-52 % in beam seas
(Hs 0.5-4 m, measured against a 20 times finer grid). The grid built here keeps the base grid and
puts steps of g (the band's half width) within CORE_HALF_WIDTHS g = 4 g of the peak, then steps
growing by GROWTH per step back to the base step: a = 2 pi at the peak; with the trapezoid on the
flanks, where the steps grow, the Lorentzian's sum is within 1.5 % of pi at any position (1.1 %
measured, tests/sim/strip/test_resonance_grid.py).

The peak and its band are those of the zero-speed roll RAO with the amplitude-independent
damping (the least damping the ship can have; the stochastic linearisation only widens the
band), found on the strip model by a scan. At speed the band widens (lift damping) and the peak
moves in w by w_r^2 U cos(beta) / g; the graded steps around it cover low speeds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from sim.strip.rao import StripModel
from sim.strip.rao_basis import RaoBasis, amplitude_split

FloatArray = NDArray[np.float64]

GROWTH: float = 1.5
"""Ratio of neighbouring steps outside the core of the refined window."""
CORE_HALF_WIDTHS: float = 4.0
"""The core, at steps of one half width g, spans +-CORE_HALF_WIDTHS g around the peak (+-2 bands)."""
SCAN_SPAN: tuple[float, float] = (0.75, 1.35)
"""Frequencies scanned for the peak, as fractions of the uncoupled natural roll frequency."""
SCAN_POINTS: int = 241


@dataclass(frozen=True, slots=True)
class RollResonance:
    """Zero-speed roll resonance of the RAO with the amplitude-independent damping.

    omega_rad_s : the peak of |roll RAO| in beam seas (rad/s)
    half_width_rad_s : half width at half power, g = zeta w_r (rad/s)
    """

    omega_rad_s: float
    half_width_rad_s: float


def _roll_rao(model: StripModel, omega: FloatArray) -> FloatArray:
    """|roll RAO| (rad/m) at zero speed in beam seas, roll damping without its amplitude part."""
    w = np.asarray(omega, dtype=float)
    beam = np.full(w.shape, 0.5 * math.pi)
    zero = np.zeros(w.shape)
    _, b1 = amplitude_split(model, w, 0.0)
    return np.abs(model.solve(w, beam, zero, b1)[:, 3])


def roll_resonance(model: StripModel) -> RollResonance | None:
    """The zero-speed beam-sea roll peak and its half-power half width, or None without one.

    A scan over SCAN_SPAN of the uncoupled natural frequency, then a second one of 201 points over
    +-4 half widths of the first estimate. None when the ship has no roll restoring (GM <= 0) or
    the peak lies at an end of the scan (no resonance there).
    """
    if not float(model.restoring[3, 3]) > 0.0:
        return None             # unstable upright: no roll resonance (the callers refuse or warn)
    period = float(model.natural_periods().roll_s)
    if not (math.isfinite(period) and period > 0.0):
        return None
    wn = 2.0 * math.pi / period
    w = np.linspace(SCAN_SPAN[0] * wn, SCAN_SPAN[1] * wn, SCAN_POINTS)
    r = _roll_rao(model, w)
    k = int(np.argmax(r))
    if k == 0 or k == w.size - 1:
        return None
    half = _half_width(w, r, k)
    lo, hi = max(w[0], w[k] - 4.0 * half), min(w[-1], w[k] + 4.0 * half)
    w2 = np.linspace(lo, hi, 201)
    r2 = _roll_rao(model, w2)
    k2 = int(np.argmax(r2))
    if 0 < k2 < w2.size - 1:
        # the vertex of the parabola through the three largest samples
        y0, y1, y2 = r2[k2 - 1], r2[k2], r2[k2 + 1]
        den = y0 - 2.0 * y1 + y2
        shift = 0.5 * (y0 - y2) / den if den < 0.0 else 0.0
        peak = float(w2[k2] + shift * (w2[1] - w2[0]))
        half = _half_width(w2, r2, k2)
    else:
        peak = float(w[k])
    return RollResonance(peak, half)


def _half_width(w: FloatArray, r: FloatArray, k: int) -> float:
    """Half width at half power around sample k: where r falls to r_k / sqrt 2, interpolated linearly."""
    level = r[k] / math.sqrt(2.0)
    i = k
    while i > 0 and r[i] > level:
        i -= 1
    j = k
    while j < r.size - 1 and r[j] > level:
        j += 1
    def cross(a: int, b: int) -> float:
        if r[a] == r[b]:
            return float(w[a])
        return float(w[a] + (level - r[a]) * (w[b] - w[a]) / (r[b] - r[a]))
    left = cross(i, i + 1) if r[i] <= level else float(w[0])
    right = cross(j - 1, j) if r[j] <= level else float(w[-1])
    return max(0.5 * (right - left), 0.5 * float(w[min(k + 1, w.size - 1)] - w[max(k - 1, 0)]))


def refined_grid_for(model: StripModel, base: FloatArray) -> FloatArray:
    """The base grid (rad/s) refined at the model's zero-speed roll resonance (the two steps above)."""
    return refined_grid(base, roll_resonance(model))


def refined_grid(base: FloatArray, resonance: RollResonance | None) -> FloatArray:
    """The base grid (rad/s, increasing) with the resonance resolved (see the module docstring).

    Steps of g within +-CORE_HALF_WIDTHS g of the peak, growing by GROWTH outwards until they reach
    the base grid's local step; the base nodes inside that window are replaced, so that no step
    exceeds the base grid's by more than g/2, nor is shorter than g/2. The ends stay the base grid's. Nothing changes
    where g is already at least the base step, or for a peak outside the base grid.
    """
    w = np.asarray(base, dtype=float).ravel()
    if resonance is None or w.size < 2:
        return w.copy()
    wr, g = resonance.omega_rad_s, resonance.half_width_rad_s
    if not (w[0] < wr < w[-1]) or not g > 0.0:
        return w.copy()
    k = int(np.clip(np.searchsorted(w, wr), 1, w.size - 1))
    step = float(w[k] - w[k - 1])
    if g >= step:
        return w.copy()
    n_core = int(math.ceil(CORE_HALF_WIDTHS))
    sides = []
    for sign in (-1.0, 1.0):
        pts = [wr + sign * g * i for i in range(1, n_core + 1)]
        h = g
        while True:
            h *= GROWTH
            if h >= step:
                break
            pts.append(pts[-1] + sign * h)
        sides.append(np.array(pts))
    left, right = sides
    lo, hi = float(left[-1]), float(right[-1])
    keep = (w < lo) | (w > hi)          # steps stay at most the base step at the window's edges
    keep[[0, -1]] = True                # the grid's span is the base grid's
    inner = np.concatenate((left[::-1], [wr], right))
    inner = inner[(inner > w[0]) & (inner < w[-1])]
    merged = np.unique(np.concatenate((w[keep], inner)))
    # a node closer than g/2 to the one before it is dropped (a graded point that lands next to a
    # kept base node): the step there grows by g/2 at most, and no step is shorter than g/2
    out = [merged[0]]
    for x in merged[1:-1]:
        if x - out[-1] >= 0.5 * g:
            out.append(x)
    if merged[-1] - out[-1] < 0.5 * g and len(out) > 1:
        out.pop()
    out.append(merged[-1])
    return np.array(out)


def roll_band_of_basis(basis: RaoBasis, speed_m_s: float) -> RollResonance | None:
    """The beam-sea roll peak and half width read off a basis (rad/s): the row of the basis speed
    nearest ``speed_m_s``, heading 90 deg, the RAO with the amplitude-independent damping (h0).
    On a grid refined at the resonance (:func:`refined_grid`) the band is resolved; on a coarser
    one the half width is at least half the two steps around the peak. None when the peak is at an end of the grid."""
    w = basis.omega
    iu = int(np.argmin(np.abs(basis.speeds_m_s - speed_m_s)))
    ib = int(np.argmin(np.abs(basis.headings_rad - 0.5 * math.pi)))
    r = np.abs(basis.h0[iu, ib, :, 3])
    k = int(np.argmax(r))
    if k == 0 or k == w.size - 1 or not np.isfinite(r[k]):
        return None
    return RollResonance(float(w[k]), _half_width(w, r, k))


def components_in_band(omega_rad_s: FloatArray, band: RollResonance) -> int:
    """How many wave components have their frequency within the band's half-power width,
    omega_r - g <= w <= omega_r + g (a lightly damped roll needs a few there: with none or one, one
    component's amplitude and place decide the roll)."""
    w = np.asarray(omega_rad_s, dtype=float)
    return int(np.count_nonzero(np.abs(w - band.omega_rad_s) <= band.half_width_rad_s))
