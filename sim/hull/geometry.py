"""Hull geometry: stations with their section curves, and section properties at a waterline.

A hull is a list of stations (x from midship, positive forward). Each station holds one
half-section curve (y >= 0 half-breadth, z above the baseline), ordered from the keel to the
deck, as in a table of offsets. The hull is symmetric about the centre plane.

The section properties at a waterline (area, centroid, waterline half-breadth, girth) are
computed exactly for the polygon through the offsets: the half-section polygon is closed along
the centre line and clipped by the waterline (Sutherland-Hodgman against one half-plane),
and the shoelace formula gives area and centroid.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


class GeometryError(ValueError):
    """A hull description that is not a physical hull; ``field`` names the offending part."""

    def __init__(self, field: str, message: str) -> None:
        super().__init__(message)
        self.field = field


@dataclass(frozen=True, slots=True)
class Section:
    """One station of a hull.

    Attributes
    ----------
    x_m : float
        Longitudinal position from midship (m, positive forward).
    y_m : ndarray, shape (n,)
        Half-breadths from the keel to the deck (m, >= 0).
    z_m : ndarray, shape (n,)
        Heights above the baseline of the same points (m).
    """

    x_m: float
    y_m: FloatArray
    z_m: FloatArray

    def __post_init__(self) -> None:
        y = np.asarray(self.y_m, dtype=float)
        z = np.asarray(self.z_m, dtype=float)
        object.__setattr__(self, "y_m", y)
        object.__setattr__(self, "z_m", z)
        if y.ndim != 1 or y.shape != z.shape or y.size < 2:
            raise GeometryError("y_m", f"station x = {self.x_m:g} m: y_m and z_m need the same length >= 2")
        if not (np.all(np.isfinite(y)) and np.all(np.isfinite(z))):
            raise GeometryError("y_m", f"station x = {self.x_m:g} m: offsets must be finite numbers")
        if np.any(y < -1e-9):
            raise GeometryError("y_m", f"station x = {self.x_m:g} m: half-breadths must be >= 0")

    def properties(self, draught_m: float) -> "SectionProperties":
        """Area, centroid, waterline half-breadth and girth of the part below z = draught_m."""
        return section_properties(self.y_m, self.z_m, draught_m)

    def immersed_contour(self, draught_m: float) -> tuple[FloatArray, FloatArray]:
        """The curve below the waterline, from the keel to the waterline.

        Returns
        -------
        y_m, z_m : ndarray
            Half-breadth (m, >= 0) and height relative to the waterline (m, <= 0), first
            point at the keel, last point on the waterline (z = 0). Empty arrays when the
            station is dry.
        """
        return immersed_contour(self.y_m, self.z_m, draught_m)


@dataclass(frozen=True, slots=True)
class SectionProperties:
    """Properties of the immersed part of one section (both sides).

    Attributes
    ----------
    area_m2 : float
        Immersed area of the whole section (m^2).
    centroid_z_m : float
        Height of the area's centroid above the baseline (m).
    half_breadth_wl_m : float
        Half-breadth at the waterline (m).
    girth_m : float
        Wetted girth of one side, keel to waterline (m).
    keel_z_m : float
        Height of the lowest immersed point above the baseline (m).
    """

    area_m2: float
    centroid_z_m: float
    half_breadth_wl_m: float
    girth_m: float
    keel_z_m: float


def _clip_polygon_below(py: FloatArray, pz: FloatArray, level: float) -> tuple[FloatArray, FloatArray]:
    """Sutherland-Hodgman clip of a closed polygon (vertices py, pz) to the half-plane z <= level."""
    out_y: list[float] = []
    out_z: list[float] = []
    ys, zs = np.asarray(py, dtype=float).tolist(), np.asarray(pz, dtype=float).tolist()   # Python floats: the same doubles, faster to loop
    n = len(ys)
    for i in range(n):
        y0, z0 = ys[i - 1], zs[i - 1]
        y1, z1 = ys[i], zs[i]
        in0 = z0 <= level
        in1 = z1 <= level
        if in1:
            if not in0:
                s = (level - z0) / (z1 - z0)
                out_y.append(y0 + s * (y1 - y0))
                out_z.append(level)
            out_y.append(y1)
            out_z.append(z1)
        elif in0:
            s = (level - z0) / (z1 - z0)
            out_y.append(y0 + s * (y1 - y0))
            out_z.append(level)
    return np.asarray(out_y), np.asarray(out_z)


def section_properties(y_m: FloatArray, z_m: FloatArray, draught_m: float) -> SectionProperties:
    """Immersed area, centroid height, waterline half-breadth and girth of a half-section curve.

    The half polygon is (0, z_0), the curve, (0, z_end); it is clipped to z <= draught_m and
    its area A_half and first moment follow from the shoelace formula:
    A = 2 A_half, z_c = (1 / (6 A_half)) sum (z_i + z_{i+1}) (y_i z_{i+1} - y_{i+1} z_i).
    """
    y = np.asarray(y_m, dtype=float)
    z = np.asarray(z_m, dtype=float)
    py = np.concatenate(([0.0], y, [0.0]))
    pz = np.concatenate(([z[0]], z, [z[-1]]))
    cy, cz = _clip_polygon_below(py, pz, draught_m)
    keel = float(z.min())
    if cy.size < 3:
        return SectionProperties(0.0, draught_m, 0.0, 0.0, min(keel, draught_m))
    cross = cy * np.roll(cz, -1) - np.roll(cy, -1) * cz
    a_half = 0.5 * cross.sum()
    if abs(a_half) < 1e-14:
        zc = draught_m
    else:
        zc = float(((cz + np.roll(cz, -1)) * cross).sum() / (6.0 * a_half))
    on_wl = np.abs(cz - draught_m) < 1e-12
    half_b = float(cy[on_wl].max()) if np.any(on_wl) else 0.0
    cyc, czc = immersed_contour(y, z, draught_m)
    girth = float(np.hypot(np.diff(cyc), np.diff(czc)).sum()) if cyc.size > 1 else 0.0
    return SectionProperties(abs(2.0 * a_half), zc, half_b, girth, keel)


def immersed_contour(y_m: FloatArray, z_m: FloatArray, draught_m: float) -> tuple[FloatArray, FloatArray]:
    """Part of a half-section curve below the waterline, from the keel up to its first crossing.

    Returns y (m) and z relative to the waterline (m, <= 0); the last point lies on the
    waterline. Empty arrays when the curve has no point below the waterline.
    """
    y = np.asarray(y_m, dtype=float)
    z = np.asarray(z_m, dtype=float) - draught_m
    if z[0] >= 0.0:
        return np.empty(0), np.empty(0)
    above = np.nonzero(z >= 0.0)[0]
    if above.size == 0:
        # the curve ends below the waterline (deck below water): close at the last point
        return y.copy(), np.minimum(z, 0.0)
    j = int(above[0])
    s = -z[j - 1] / (z[j] - z[j - 1])
    y_wl = y[j - 1] + s * (y[j] - y[j - 1])
    return np.concatenate((y[:j], [y_wl])), np.concatenate((z[:j], [0.0]))


def curve_self_intersects(y_m: FloatArray, z_m: FloatArray) -> bool:
    """True when the polyline through (y, z) crosses itself (segments that are not neighbours)."""
    p = np.column_stack((y_m, z_m))
    a, b = p[:-1], p[1:]
    n = a.shape[0]
    if n < 3:
        return False
    d = b - a

    def orient(p0: FloatArray, p1: FloatArray, q: FloatArray) -> FloatArray:
        return (p1[..., 0] - p0[..., 0]) * (q[..., 1] - p0[..., 1]) - (p1[..., 1] - p0[..., 1]) * (q[..., 0] - p0[..., 0])

    i, j = np.triu_indices(n, k=2)
    ai, bi, aj, bj = a[i], b[i], a[j], b[j]
    o1 = orient(ai, bi, aj)
    o2 = orient(ai, bi, bj)
    o3 = orient(aj, bj, ai)
    o4 = orient(aj, bj, bi)
    scale = float(np.abs(d).max()) ** 2 + 1e-30
    eps = 1e-12 * scale
    proper = (o1 * o2 < -eps) & (o3 * o4 < -eps)
    return bool(np.any(proper))


@dataclass(frozen=True, slots=True)
class Hull:
    """A hull as stations of half-section curves.

    Attributes
    ----------
    name : str
        Hull name, for reports.
    kind : str
        How it was built: box, wigley, parametric, offsets or mesh.
    lpp_m, beam_m, draught_m, depth_m : float
        Main particulars (m): length between perpendiculars, moulded beam, design draught
        (baseline to waterline), depth at side midship.
    sections : tuple of Section
        Stations ordered from aft to forward (x increasing).
    notes : tuple of str
        What the builder did and reports (e.g. the block coefficient reached).
    """

    name: str
    kind: str
    lpp_m: float
    beam_m: float
    draught_m: float
    depth_m: float
    sections: tuple[Section, ...]
    notes: tuple[str, ...] = field(default=())

    def __post_init__(self) -> None:
        for label, v in (("lpp_m", self.lpp_m), ("beam_m", self.beam_m), ("draught_m", self.draught_m), ("depth_m", self.depth_m)):
            if not (np.isfinite(v) and v > 0.0):
                raise GeometryError(label, f"{label} must be a positive number of metres, got {v!r}")
        if self.draught_m >= self.depth_m:
            raise GeometryError("draught_m", f"draught {self.draught_m:g} m must be below the depth {self.depth_m:g} m")
        if len(self.sections) < 3:
            raise GeometryError("stations", "a hull needs at least 3 stations")
        x = self.station_x_m
        if np.any(np.diff(x) <= 0.0):
            raise GeometryError("stations", "stations must be ordered from aft to forward with increasing, distinct x_m")

    @property
    def station_x_m(self) -> FloatArray:
        """Station positions from midship (m, positive forward), shape (n_stations,)."""
        return np.array([s.x_m for s in self.sections])

    def immersed_contours(self, draught_m: float | None = None) -> list[tuple[FloatArray, FloatArray]]:
        """Immersed half contours (y, z relative to the waterline) of every station."""
        t = self.draught_m if draught_m is None else draught_m
        return [s.immersed_contour(t) for s in self.sections]
