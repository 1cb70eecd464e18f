"""The compiled wave-term panel integrals (sim/sections/_wave_kernel.c) against the numpy path.

The numpy path (wave_integrals_numpy) is the reference: its e^w E1(w) is tested against
scipy.special.exp1 (test_sections_rays.py) and its panel integrals against quadrature through the
close-fit coefficients (test_sections_closefit.py). The kernel evaluates the same closed forms pair
by pair (series summed in another order, Taylor series by Estrin's scheme), so the two agree to
rounding: within 1e-12 of the largest integral of each kind, against differences of order 1 where a
branch (series, Taylor table, asymptotic expansion, panel split, Z = 0) were wrong.
"""

from __future__ import annotations

import numpy as np
import pytest

from sim.sections import closefit, panel_integrals
from sim.sections.closefit import _panel_nodes, closefit_section


def test_the_kernel_is_built() -> None:
    """pip install builds it (setup.py); without a C compiler the install goes on with the numpy path,
    which this test reports: the solver is then about 3 times slower, not wrong."""
    assert panel_integrals._wave_kernel is not None, (
        "sim.sections._wave_kernel was not built, or was built from an older source: pip install -e . "
        "(with a C compiler, gcc or clang) builds it")
    assert panel_integrals._wave_kernel.SOURCE_VERSION == panel_integrals.KERNEL_SOURCE_VERSION


def _section_with_lid(kind: str, n_panels: int) -> tuple[np.ndarray, list[np.ndarray], np.ndarray]:
    """Field points (body then lid midpoints), the two mirrored chains and the body normals, as
    closefit._solve_half lays them out."""
    if kind == "semicircle":
        th = np.linspace(-0.5 * np.pi, 0.0, 40)
        y, z = 3.0 * np.cos(th), 2.5 * np.sin(th)
        y[0] = 0.0
    elif kind == "box":
        y, z = np.array([0.0, 4.0, 4.0]), np.array([-3.0, -3.0, 0.0])
    else:   # a vee (triangle) section
        y, z = np.array([0.0, 3.0]), np.array([-2.0, 0.0])
    ny, nz = _panel_nodes(y, z, n_panels)
    body = ny + 1j * nz
    lid = np.linspace(0.0, body[-1].real, 9) + 0j
    port = np.concatenate((body, lid[::-1][1:]))
    seg = np.diff(body)
    return 0.5 * (port[:-1] + port[1:]), [port, -np.conj(port)], -1j * seg / np.abs(seg)


@pytest.mark.parametrize("kind", ["semicircle", "box", "vee"])
def test_kernel_equals_the_numpy_path(kind: str) -> None:
    """Frequencies from nu B = 0.001 to |w| above 40 (all three branches of e^w E1(w)), ascending and
    shuffled; field points on the body (with normals) and on the lid (panels split at Z = 0)."""
    field, chains, normal = _section_with_lid(kind, 24)
    for omega in (np.geomspace(0.03, 14.0, 37), np.random.default_rng(3).permutation(np.geomspace(0.05, 30.0, 23))):
        nu = omega**2 / 9.81
        w_ref, d_ref = panel_integrals.wave_integrals_numpy(field, chains, nu, normal)
        w_c, d_c = panel_integrals.wave_integrals_compiled(field, chains, nu, normal)
        assert d_ref is not None and d_c is not None
        assert np.all(np.isfinite(w_c)) and np.all(np.isfinite(d_c))
        assert np.abs(w_c - w_ref).max() <= 1e-12 * np.abs(w_ref).max()
        assert np.abs(d_c - d_ref).max() <= 1e-12 * np.abs(d_ref).max()
    w_only, none = panel_integrals.wave_integrals_compiled(field, chains, nu)
    assert none is None and np.array_equal(w_only, w_c)


def test_close_fit_coefficients_are_the_same_either_way(monkeypatch: pytest.MonkeyPatch) -> None:
    """The whole close-fit solution (with the lid's blend) through the kernel and through numpy:
    coefficients within 1e-10 of each one's largest value."""
    th = np.linspace(-0.5 * np.pi, 0.0, 30)
    y, z = 3.2 * np.cos(th) ** 0.7, 2.1 * np.sin(th)
    y[0] = 0.0
    omega = np.linspace(0.2, 6.0, 25)
    fast = closefit_section(y, z, omega)
    monkeypatch.setattr(panel_integrals, "_wave_kernel", None)
    assert closefit.wave_integrals is panel_integrals.wave_integrals
    slow = closefit_section(y, z, omega)
    for name in ("a22", "b22", "a33", "b33", "a44", "b44", "a24", "b24"):
        a, b = getattr(fast, name), getattr(slow, name)
        assert np.abs(a - b).max() <= 1e-10 * np.abs(b).max(), name


def test_kernel_refuses_inconsistent_buffers() -> None:
    """A buffer of the wrong size, frequencies not ascending, a table of another layout or cell are a
    ValueError, not a write out of bounds; a table only 8-byte aligned (numpy's guarantee for
    complex128) is read as well as one 16-byte aligned (a reviewer's crash of an aligned vector load)."""
    kernel = panel_integrals._wave_kernel
    assert kernel is not None
    d_r, d_t, n_t, w0, coef = panel_integrals._kernel_table()
    terms = coef.shape[1]
    p = np.array([1.0 - 1.0j])
    nodes = np.array([0.0 - 2.0j, 1.0 - 2.0j, 2.0 - 1.0j])
    valid = np.array([1, 1, 0], dtype=np.uint8)
    normal = np.array([0.0 - 1.0j])
    nu = np.array([0.1, 0.5, 4.0, 30.0])            # |nu Z| from 0.2 to 90: series, table, asymptotic
    w_out = np.empty((4, 1, 3), dtype=complex)
    d_out = np.empty((4, 1, 3), dtype=complex)
    kernel.wave_integrals(p, nodes, valid, nu, normal, w_out, d_out, w0, coef, d_r, d_t, n_t, terms)
    raw = np.empty(coef.nbytes + 16, dtype=np.uint8)
    offset = (8 - raw.ctypes.data % 16) % 16       # the table's address 8 past a multiple of 16
    odd = np.frombuffer(raw.data, dtype=complex, count=coef.size, offset=offset).reshape(coef.shape)
    odd[...] = coef
    assert odd.ctypes.data % 16 == 8 and odd.flags.aligned
    w2, d2 = np.empty_like(w_out), np.empty_like(d_out)
    kernel.wave_integrals(p, nodes, valid, nu, normal, w2, d2, w0, odd, d_r, d_t, n_t, terms)
    assert np.array_equal(w2, w_out) and np.array_equal(d2, d_out)
    bad = [(w_out[:1], d_out, coef, d_r, terms), (w_out, d_out, coef, d_r, terms + 1),
           (w_out, d_out, coef, 0.0, terms), (w_out, d_out, coef, float("nan"), terms)]
    for wo, do, cf, dr, nt in bad:
        with pytest.raises(ValueError):
            kernel.wave_integrals(p, nodes, valid, nu, normal, wo, do, w0, cf, dr, d_t, n_t, nt)
    with pytest.raises(ValueError):
        kernel.wave_integrals(p, nodes, valid, nu[::-1].copy(), normal, w_out, d_out, w0, coef, d_r, d_t, n_t, terms)
