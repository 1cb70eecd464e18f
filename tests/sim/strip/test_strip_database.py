"""The section database: interpolation in encounter frequency against direct 2D solves, and the
conjugate symmetry used for negative encounter frequencies."""

from __future__ import annotations

import numpy as np
import pytest

from sim.sections.closefit import closefit_section
from sim.strip.section_database import build_section_database
from support.files.vessel_file import load_vessel
from tests.conftest import VESSELS


@pytest.fixture(scope="module")
def fv2_db():
    hull = load_vessel(VESSELS / "fv2.toml").hull
    return hull, build_section_database(hull, 0.02, 8.0)


def test_interpolation_between_grid_nodes(fv2_db):
    """At the geometric midpoints of the grid (the worst place), a, b of sway, heave, roll and the
    coupling within 1.5 % of each coefficient's peak (measured: at most 1.0 %, 0.5 % for most)."""
    hull, db = fv2_db
    g = db.omega_grid
    mid = np.sqrt(g[:-1] * g[1:])
    m = db.added_mass_at(mid)
    for s in (5, 20, 35):
        y, z = hull.sections[s].immersed_contour(hull.draught_m)
        r = closefit_section(y, z, mid)
        for (j, k), a, b in (((1, 1), r.a33, r.b33), ((0, 0), r.a22, r.b22), ((2, 2), r.a44, r.b44),
                             ((0, 2), r.a24, r.b24)):
            ai, bi = m[s, :, j, k].real, -m[s, :, j, k].imag * mid
            assert np.abs(ai - a).max() <= 0.015 * np.abs(a).max(), (s, j, k)
            assert np.abs(bi - b).max() <= 0.015 * np.abs(b).max(), (s, j, k)


def test_negative_frequency_is_the_conjugate(fv2_db):
    _, db = fv2_db
    w = np.array([0.3, 0.9, 2.2])
    assert np.allclose(db.added_mass_at(-w), np.conj(db.added_mass_at(w)))
    assert np.allclose(db.potentials_at(-w), np.conj(db.potentials_at(w)))
    # damping b = -w Im(m) stays positive for both signs: Im m(-w) = -Im m(w) and -w flips it back
    b_pos = -w[None, :] * db.added_mass_at(w)[:, :, 1, 1].imag
    b_neg = w[None, :] * db.added_mass_at(-w)[:, :, 1, 1].imag
    assert np.allclose(b_pos, b_neg) and np.all(b_pos >= 0.0)


def test_no_nan_and_zero_end_sections(fv2_db):
    _, db = fv2_db
    assert np.all(np.isfinite(db.added_mass)) and np.all(np.isfinite(db.potentials))
    # the parametric hull ends in stations of no area: no panels, zero coefficients
    assert db.panel_length[-1].sum() == 0.0 and np.all(db.added_mass[-1] == 0.0)


@pytest.mark.parametrize("method", ["closefit", "lewis"])
def test_threads_give_the_same_database(method: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """The distinct sections solved in 3 threads and in one: the same arrays bit for bit, the same
    warnings in station order; with the numpy panel integrals (their shared cache) as well."""
    from sim.sections import panel_integrals

    hull = load_vessel(VESSELS / "fv1.toml").hull
    one = build_section_database(hull, 0.1, 4.0, method=method, n_grid=12, threads=1)
    many = build_section_database(hull, 0.1, 4.0, method=method, n_grid=12, threads=3)
    for name in ("omega_grid", "added_mass", "panel_y", "panel_z", "potentials"):
        assert np.array_equal(getattr(one, name), getattr(many, name)), name
    assert one.warnings == many.warnings
    if method == "closefit":
        monkeypatch.setattr(panel_integrals, "_wave_kernel", None)
        slow = build_section_database(hull, 0.1, 4.0, n_grid=12, threads=3)
        assert np.abs(slow.added_mass - one.added_mass).max() <= 1e-10 * np.abs(one.added_mass).max()


def test_threads_give_the_same_rao_table(monkeypatch: pytest.MonkeyPatch) -> None:
    """The table's chunks of (omega, heading) pairs solved in 2 threads and in one: the same RAOs bit
    for bit (the chunks write disjoint cells)."""
    from sim.constants import KNOT_M_S
    from sim.strip import section_database
    from sim.strip.rao import PAIR_CHUNK, StripModel

    vessel = load_vessel(VESSELS / "fv1.toml")
    w, b = np.linspace(0.3, 2.0, 45), np.radians(np.arange(0.0, 181.0, 15.0))
    u = np.array([0.0, 6.0]) * KNOT_M_S
    assert w.size * b.size > 2 * PAIR_CHUNK    # three chunks at least
    model = StripModel.for_table(vessel, w, b, u)
    monkeypatch.setattr(section_database, "SECTION_THREADS", 1)
    one = model.rao_table(w, b, u)
    monkeypatch.setattr(section_database, "SECTION_THREADS", 2)
    two = model.rao_table(w, b, u)
    assert np.array_equal(one.rao, two.rao) and np.all(np.isfinite(two.rao))
