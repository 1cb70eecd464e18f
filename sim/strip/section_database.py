"""The 2D section hydrodynamics of every station, tabulated over encounter frequency.

Strip theory needs, at each station x and encounter frequency omega_e, the complex sectional
added-mass matrix (sway, heave, roll about the section's waterline centre)

    m_jk(x, omega_e) = a_jk - i b_jk / omega_e       (time factor exp(+i omega_e t))

and the radiation potentials on the contour (for the diffraction forces). They are computed
once on a grid of omega_e, uniform in log omega_e but coarser at low frequency (see
:func:`frequency_grid`), and interpolated (four-point cubic in log omega_e), so that a whole RAO
table at any frequencies, headings and speeds costs only the assembly.

Negative encounter frequencies (following seas, components overtaken by the ship) use the
symmetry of a real system: a(-w) = a(w), b(-w) = b(w), and the potential at -w is the complex
conjugate of the potential at w; the complex added mass m = a - i b/w is then the conjugate
as well.
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import Callable, Sequence, TypeVar

import numpy as np
from numpy.typing import NDArray

from sim.constants import GRAVITY_M_S2, RHO_SEA_KG_M3
from sim.hull.geometry import Hull
from sim.sections.closefit import closefit_section
from sim.sections.result import SectionHydrodynamics

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]
T = TypeVar("T")
R = TypeVar("R")

SECTION_METHODS = ("closefit", "lewis")
SECTION_THREADS: int = min(4, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1))
"""Threads that solve the distinct sections of a hull side by side, and the chunks of an RAO table's
(omega, heading) pairs (sim.strip.rao): the compiled panel integrals, LAPACK and numpy's loops run
without the GIL, so FV2's database is 1.4 times faster in wall time on two cores and its table 1.6
times, the same results bit for bit (tests/sim/strip/test_strip_database.py)."""


def thread_map(fn: Callable[[T], R], items: Sequence[T], threads: int | None = None) -> list[R]:
    """[fn(x) for x in items], in up to ``threads`` threads (default SECTION_THREADS, read at the call),
    in order; in this thread when one is enough. fn must not share mutable state between items."""
    n = max(1, min(SECTION_THREADS if threads is None else int(threads), len(items)))
    if n == 1:
        return [fn(x) for x in items]
    with ThreadPoolExecutor(n) as pool:
        return list(pool.map(fn, items))


DEFAULT_GRID_POINTS: int = 40
"""Resolution of the omega_e grid: the spacing in ln omega_e of 40 points over the range, kept above
the low-frequency crossover; cubic interpolation is within about 1 % of the peak of each coefficient
against a direct solve (0.5 % for most) (measured in tests/sim/test_strip_database.py)."""
LOW_FREQUENCY_NU_B: float = 0.1
"""Crossover of the grid, nu = omega^2 / g = LOW_FREQUENCY_NU_B min(2 / B, 1 / T): below it the 2D
coefficients vary slowly with ln omega (no peak, the long-wave limits), and the grid is coarser."""
LOW_FREQUENCY_COARSENING: float = 3.0
"""Spacing below the crossover, in units of the spacing above. Measured on FV2, FV4, the box barge
and the Wigley model (3 stations each, a, b of sway, heave, roll and the coupling at the geometric
midpoints of the grid): interpolation within 0.35 % of each peak below the crossover (0.02 % with the
fine spacing), against 0.5-4.6 % above it, where the largest errors are; FV2's table grid, 0.024 to
6.75 rad/s, has 27 points instead of 40."""


@dataclass(frozen=True, slots=True, eq=False)
class SectionDatabase:
    """Section hydrodynamics of a hull on an encounter-frequency grid.

    Attributes
    ----------
    x_m : ndarray (ns,)
        Station positions from midship (m).
    omega_grid : ndarray (nw,)
        Positive encounter frequencies of the grid (rad/s), increasing.
    added_mass : complex ndarray (ns, nw, 3, 3)
        m_jk = a_jk - i b_jk / omega (sway, heave, roll; roll about the waterline centre),
        per metre of length (kg/m, kg, kg m).
    panel_y, panel_z, panel_ny, panel_nz, panel_length : ndarray (ns, npan)
        Panels of the PORT half of each section (y > 0), padded with zero-length panels; the
        starboard half is the mirror image (heave potential even in y, sway and roll odd).
    potentials : complex ndarray (ns, nw, 3, npan)
        Radiation potentials for unit velocity (sway, heave, roll) on the port panels, zero on
        padding.
    method : str
    warnings : tuple of str
    """

    x_m: FloatArray
    omega_grid: FloatArray
    added_mass: ComplexArray
    panel_y: FloatArray
    panel_z: FloatArray
    panel_ny: FloatArray
    panel_nz: FloatArray
    panel_length: FloatArray
    potentials: ComplexArray
    method: str
    warnings: tuple[str, ...]

    def interpolation_weights(self, omega_e: FloatArray) -> tuple[NDArray[np.int64], FloatArray, NDArray[np.bool_]]:
        """Four-point cubic Lagrange interpolation in log |omega_e| on the grid nodes.

        Returns the first node index i (nodes i .. i+3, the point between nodes i+1 and i+2 but
        at the ends), the four weights (..., 4) and the negative-frequency mask. Values beyond
        the grid are held at the end values.
        """
        we = np.asarray(omega_e, dtype=float)
        lg = np.log(self.omega_grid)
        x = np.log(np.clip(np.abs(we), self.omega_grid[0], self.omega_grid[-1]))
        base = np.clip(np.searchsorted(lg, x) - 2, 0, lg.size - 4)
        nodes = lg[base[..., None] + np.arange(4)]           # (..., 4)
        dx = x[..., None] - nodes
        w = np.ones(nodes.shape)
        for k in range(4):
            for j in range(4):
                if j != k:
                    w[..., k] *= dx[..., j] / (nodes[..., k] - nodes[..., j])
        return base, w, we < 0.0

    def added_mass_at(self, omega_e: FloatArray) -> ComplexArray:
        """m_jk at encounter frequencies of any sign, shape (ns, *omega_e.shape, 3, 3)."""
        i, w, neg = self.interpolation_weights(omega_e)
        grid = self.omega_grid
        # interpolate a and b (not m = a - i b / w, whose imaginary part has the 1/w factor)
        a = self.added_mass.real
        b = -self.added_mass.imag * grid[None, :, None, None]
        a_i = sum(w[..., j, None, None] * a[:, i + j] for j in range(4))
        b_i = sum(w[..., j, None, None] * b[:, i + j] for j in range(4))
        wa = np.clip(np.abs(np.asarray(omega_e, dtype=float)), grid[0], grid[-1])[..., None, None]
        out = a_i - 1j * b_i / wa
        return np.where(neg[..., None, None], np.conj(out), out)

    def potentials_at(self, omega_e: FloatArray) -> ComplexArray:
        """Radiation potentials at encounter frequencies of any sign, shape (ns, *shape, 3, npan)."""
        i, w, neg = self.interpolation_weights(omega_e)
        p = self.potentials
        out = sum(w[..., j, None, None] * p[:, i + j] for j in range(4))
        return np.where(neg[..., None, None], np.conj(out), out)


def build_section_database(hull: Hull, omega_min: float, omega_max: float, *, method: str = "closefit",
                           n_grid: int = DEFAULT_GRID_POINTS, rho_kg_m3: float = RHO_SEA_KG_M3,
                           draught_m: float | None = None, threads: int | None = None) -> SectionDatabase:
    """Solve the 2D problem of every station on a log grid of encounter frequencies.

    Parameters
    ----------
    hull : Hull
    omega_min, omega_max : float
        Range of |omega_e| to cover (rad/s, 0 < min < max).
    method : str
        ``closefit`` (Frank, with the irregular frequencies removed; default) or ``lewis``.
    threads : int, optional
        Threads solving the distinct sections side by side (default SECTION_THREADS); the result
        does not depend on it.
    """
    if method not in SECTION_METHODS:
        raise ValueError(f"section method must be one of {SECTION_METHODS}, got {method!r}")
    if not (0.0 < omega_min < omega_max and np.isfinite(omega_max)):
        raise ValueError(f"need 0 < omega_min < omega_max, got {omega_min!r}, {omega_max!r}")
    grid = frequency_grid(hull, omega_min, omega_max, n_grid)
    # stations of the same contour (a parallel middle body) are solved once: the same result
    contours: dict[bytes, tuple[FloatArray, FloatArray]] = {}
    keys: list[bytes | None] = []
    for y, z in hull.immersed_contours(draught_m):
        if y.size < 2 or y.max() <= 1e-9 * hull.beam_m or -z.min() <= 1e-9 * hull.draught_m:
            keys.append(None)
            continue
        key = np.ascontiguousarray(y, dtype=float).tobytes() + b"|" + np.ascontiguousarray(z, dtype=float).tobytes()
        contours.setdefault(key, (y, z))
        keys.append(key)

    def solve(contour: tuple[FloatArray, FloatArray]) -> SectionHydrodynamics:
        y, z = contour
        if method == "closefit":
            return closefit_section(y, z, grid, rho=rho_kg_m3)
        from sim.sections.lewis_multipole import lewis_section_from_contour

        return lewis_section_from_contour(y, z, grid, rho=rho_kg_m3)

    solved = dict(zip(contours, thread_map(solve, list(contours.values()), threads)))
    results: list[SectionHydrodynamics] = []
    warnings: list[str] = []
    for s, key in zip(hull.sections, keys):
        if key is None:
            results.append(None)  # type: ignore[arg-type]
            continue
        r = solved[key]
        warnings += [f"station x = {s.x_m:.2f} m: {w}" for w in r.warnings]
        results.append(r)
    ns, nw = len(results), grid.size
    port = [None if r is None else np.nonzero(r.panel_y > 0.0)[0] for r in results]
    npan = max((p.size for p in port if p is not None), default=0)
    m = np.zeros((ns, nw, 3, 3), dtype=complex)
    pot = np.zeros((ns, nw, 3, npan), dtype=complex)
    py, pz, pny, pnz, pl = (np.zeros((ns, npan)) for _ in range(5))
    for k, r in enumerate(results):
        if r is None:
            continue
        inv = 1.0 / grid
        m[k, :, 0, 0] = r.a22 - 1j * r.b22 * inv
        m[k, :, 1, 1] = r.a33 - 1j * r.b33 * inv
        m[k, :, 2, 2] = r.a44 - 1j * r.b44 * inv
        m[k, :, 0, 2] = m[k, :, 2, 0] = r.a24 - 1j * r.b24 * inv
        sel = port[k]
        n = sel.size
        pot[k, :, :, :n] = r.potentials[:, :, sel]
        py[k, :n], pz[k, :n], pny[k, :n], pnz[k, :n], pl[k, :n] = (
            r.panel_y[sel], r.panel_z[sel], r.panel_ny[sel], r.panel_nz[sel], r.panel_length[sel])
    for arr in (m, pot):
        if not np.all(np.isfinite(arr)):
            raise ValueError("the section solver returned non-finite values")
    return SectionDatabase(hull.station_x_m, grid, m, py, pz, pny, pnz, pl, pot, method, tuple(warnings))


def frequency_grid(hull: Hull, omega_min: float, omega_max: float, n_grid: int = DEFAULT_GRID_POINTS,
                   g: float = GRAVITY_M_S2) -> FloatArray:
    """Grid of the database (rad/s, increasing): uniform in ln omega at the spacing of n_grid points
    over [omega_min, omega_max], LOW_FREQUENCY_COARSENING times coarser below the crossover
    omega_c = sqrt(g LOW_FREQUENCY_NU_B min(2 / B, 1 / T)) (B, T: the hull's beam and draught)."""
    if n_grid < 4:
        raise ValueError(f"the frequency grid needs at least 4 points, got {n_grid}")
    step = np.log(omega_max / omega_min) / (n_grid - 1)
    dims = [d for d in (0.5 * hull.beam_m, hull.draught_m) if d > 0.0]
    omega_c = np.sqrt(g * LOW_FREQUENCY_NU_B / max(dims)) if dims else omega_min
    if not omega_min < omega_c < omega_max:
        return np.geomspace(omega_min, omega_max, n_grid)
    n_hi = max(3, int(np.ceil(np.log(omega_max / omega_c) / step - 1e-9)))
    n_lo = max(1, int(np.ceil(np.log(omega_c / omega_min) / (LOW_FREQUENCY_COARSENING * step) - 1e-9)))
    return np.concatenate((np.geomspace(omega_min, omega_c, n_lo + 1)[:-1], np.geomspace(omega_c, omega_max, n_hi + 1)))


def encounter_frequency_range(omega: FloatArray, speeds_m_s: FloatArray, headings_rad: FloatArray,
                              floor_rad_s: float, g: float = GRAVITY_M_S2) -> tuple[float, float]:
    """Smallest and largest |omega_e| a table needs (rad/s), the smallest not below the floor."""
    w = np.asarray(omega, dtype=float)[:, None, None]
    u = np.asarray(speeds_m_s, dtype=float)[None, :, None]
    b = np.asarray(headings_rad, dtype=float)[None, None, :]
    we = np.abs(w - w * w * u * np.cos(b) / g)
    return floor_rad_s, max(float(we.max()) * 1.05, 2.0 * floor_rad_s)
