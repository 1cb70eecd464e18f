"""Frank close-fit solver: irregular frequencies, degenerate and bad input, the result contract."""

from __future__ import annotations

import numpy as np
import pytest

from sim.constants import GRAVITY_M_S2 as G
from sim.sections import MODE_NAMES, closefit_section

BOX_Y = np.array([0.0, 1.0, 1.0])  # B = 2, T = 1: B/T = 2
BOX_Z = np.array([-1.0, -1.0, 0.0])
THETA = np.linspace(0.0, 0.5 * np.pi, 181)
CIRCLE_Y = np.sin(THETA)
CIRCLE_Z = -np.cos(THETA)

# First irregular frequency of the plain source method (interior Dirichlet sloshing mode):
# box nu = (pi/B) coth(pi T/B); semicircle near nu R = 1.8 (validation notes). The discrete
# spike sits within 2 % of these, so sweep +-10 % on 201 frequencies (step 0.1 % in nu).
CASES = {
    "box": (BOX_Y, BOX_Z, (np.pi / 2.0) / np.tanh(np.pi / 2.0)),
    "semicircle": (CIRCLE_Y, CIRCLE_Z, 1.8),
}


def _roughness(values: np.ndarray) -> float:
    """Largest second difference over the sweep, relative to the largest value."""
    return float(np.max(np.abs(np.diff(values, 2))) / np.max(np.abs(values)))


@pytest.mark.parametrize("case", sorted(CASES))
def test_no_irregular_frequency_spike_with_lid(case: str) -> None:
    y, z, nu0 = CASES[case]
    nu = np.linspace(0.9 * nu0, 1.1 * nu0, 201)
    on = closefit_section(y, z, np.sqrt(nu * G))
    off = closefit_section(y, z, np.sqrt(nu * G), irregular_frequency_removal=False)
    # smooth curves sampled every 0.1 % have second differences ~1e-5 of their size (measured
    # 1.5e-5 at most); a spike gives 1e-1 or more (measured 0.15-2.8 without the lid). 1e-3
    # separates the two by two decades on either side.
    for q in ("a33", "b33"):
        assert _roughness(getattr(on, q)) < 1e-3, f"{case} {q}: spike with removal on"
        assert _roughness(getattr(off, q)) > 1e-2, f"{case} {q}: no spike without removal (test would be vacuous)"
    # sway and roll have no irregular frequency in this band (first antisymmetric mode is higher)
    assert _roughness(on.a22) < 1e-3


def test_lid_does_not_change_regular_results() -> None:
    # Away from irregular frequencies the lid must not alter the exterior solution; the two
    # discretisations differ only by panel error near the waterline: 0.3 % of the peak.
    omega = np.sqrt(np.linspace(0.05, 1.5, 12) * G)
    on = closefit_section(CIRCLE_Y, CIRCLE_Z, omega, lid_onset_fraction=0.0)   # the lid at every frequency
    off = closefit_section(CIRCLE_Y, CIRCLE_Z, omega, irregular_frequency_removal=False)
    for q in ("a22", "b22", "a33", "b33"):
        a, b = getattr(on, q), getattr(off, q)
        assert np.max(np.abs(a - b)) <= 0.003 * np.max(np.abs(b)), q


def test_result_contract_shapes_and_signs() -> None:
    omega = np.linspace(0.3, 3.0, 7)
    res = closefit_section(CIRCLE_Y * 5.0, CIRCLE_Z * 3.0, omega, n_panels=20)
    m = res.panel_y.size
    assert res.method == "closefit" and res.warnings == ()
    assert res.potentials.shape == (omega.size, len(MODE_NAMES), m)
    for name in ("panel_z", "panel_ny", "panel_nz", "panel_length"):
        assert getattr(res, name).shape == (m,)
    assert np.allclose(np.hypot(res.panel_ny, res.panel_nz), 1.0)
    # full section, symmetric: starboard half mirrors port, normals point outwards
    assert np.allclose(res.panel_y, -res.panel_y[::-1])
    assert np.all(res.panel_y * res.panel_ny >= -1e-12) and np.all(res.panel_nz <= 1e-12)
    # the documented relation a_jk - i b_jk / omega = -rho * sum(phi_k n_j dl)
    rho = 1025.0
    c = -rho * np.sum(res.potentials[:, 1, :] * res.panel_nz * res.panel_length, axis=-1)
    assert np.allclose(c.real, res.a33) and np.allclose(-omega * c.imag, res.b33)
    n4 = res.panel_y * res.panel_nz - res.panel_z * res.panel_ny
    c = -rho * np.sum(res.potentials[:, 2, :] * n4 * res.panel_length, axis=-1)
    assert np.allclose(c.real, res.a44) and np.allclose(-omega * c.imag, res.b44)
    # damping is never negative (energy radiates away)
    for q in ("b22", "b33", "b44"):
        assert np.all(getattr(res, q) >= -1e-9 * np.max(np.abs(getattr(res, q))))
    with pytest.raises(AttributeError):
        res.method = "x"  # type: ignore[misc]
    with pytest.raises(ValueError):
        res.a33[0] = 1.0  # arrays are read-only


def test_sway_roll_coupling_is_symmetric() -> None:
    # a24 (sway force from roll) equals a42 (roll moment from sway) by Green's theorem; here
    # a42 is recomputed from the potentials. On a smooth contour (Lewis form B/T = 2.67,
    # sigma = 0.85) the discrete solutions agree to 0.14 % of the peak at 24 panels: allow 0.5 %.
    # (On a box the sharp bilge corners limit this to 3-5 % at 24 panels, 1.2-1.6 % at 48.)
    from sim.hull.lewis_form import lewis_coefficients, lewis_contour

    omega = np.linspace(0.3, 2.5, 9)
    y, z = lewis_contour(lewis_coefficients(8.0, 3.0, 0.85), 401)
    res = closefit_section(y, z, omega)
    n4 = res.panel_y * res.panel_nz - res.panel_z * res.panel_ny
    c42 = -1025.0 * np.sum(res.potentials[:, 0, :] * n4 * res.panel_length, axis=-1)
    assert np.max(np.abs(c42.real - res.a24)) <= 0.005 * np.max(np.abs(res.a24))
    assert np.max(np.abs(-omega * c42.imag - res.b24)) <= 0.005 * np.max(np.abs(res.b24))


def test_zero_beam_section_returns_zeros() -> None:
    res = closefit_section([0.0, 0.0, 0.0], [-2.0, -1.0, 0.0], [0.5, 1.0])
    for q in ("a22", "b22", "a33", "b33", "a44", "b44", "a24", "b24"):
        assert np.array_equal(getattr(res, q), np.zeros(2))
    assert res.potentials.shape == (2, 3, 0)
    assert res.warnings and "zero beam" in res.warnings[0]


def test_flat_keel_start_off_centreline_is_accepted() -> None:
    # a contour starting at (B/2, -T) gets the keel point (0, -T) added: same as the full box
    a = closefit_section([1.0, 1.0], [-1.0, 0.0], [1.0, 2.0])
    b = closefit_section(BOX_Y, BOX_Z, [1.0, 2.0])
    assert np.allclose(a.a33, b.a33) and np.allclose(a.b22, b.b22)


def test_no_nan_over_a_wide_frequency_range() -> None:
    # deep, wide ship section from very low to very high frequency: all finite
    res = closefit_section(CIRCLE_Y * 12.0, CIRCLE_Z * 9.0, np.geomspace(0.01, 8.0, 40))
    for q in ("a22", "b22", "a33", "b33", "a44", "b44", "a24", "b24"):
        assert np.all(np.isfinite(getattr(res, q))), q
    assert np.all(np.isfinite(res.potentials))


def test_contour_not_reaching_waterline_raises() -> None:
    with pytest.raises(ValueError, match="does not reach the waterline"):
        closefit_section([0.0, 1.0, 1.0], [-1.0, -1.0, -0.2], [1.0])


def test_contour_above_waterline_raises() -> None:
    with pytest.raises(ValueError, match="cut the section at the waterline"):
        closefit_section([0.0, 1.0, 1.0], [-1.0, -1.0, 0.5], [1.0])


def test_negative_half_breadth_raises() -> None:
    with pytest.raises(ValueError, match="half-breadths y_m must be >= 0"):
        closefit_section([0.0, -1.0, 1.0], [-1.0, -1.0, 0.0], [1.0])


@pytest.mark.parametrize("omega", [[0.0, 1.0], [-1.0], [np.nan], [np.inf]])
def test_non_positive_frequency_raises(omega: list[float]) -> None:
    with pytest.raises(ValueError, match="strictly positive"):
        closefit_section(BOX_Y, BOX_Z, omega)


TRIANGLE_Y = np.array([0.0, 1.0])
TRIANGLE_Z = np.array([-1.0, 0.0])


@pytest.mark.parametrize("case", ["box", "semicircle", "triangle"])
def test_plain_method_below_the_lid_onset_is_as_accurate(case: str) -> None:
    # Below 0.6 nu_R (nu_R = (pi/B) coth(pi T/B) bounds the first irregular frequency from below)
    # the solver drops the lid. Against 96-panel solutions with the lid everywhere (converged to
    # ~1e-4), the 24-panel plain solutions up to 0.8 nu_R are within 0.60 % of each peak (box a33;
    # 0.08-0.40 % elsewhere), the 24-panel solutions with the lid within 0.46 % (box a33): the
    # lid buys nothing there. 0.8 % leaves room for the panel error alone, not for a spike (> 10 %).
    y, z = {"box": (BOX_Y, BOX_Z), "semicircle": (CIRCLE_Y, CIRCLE_Z), "triangle": (TRIANGLE_Y, TRIANGLE_Z)}[case]
    beam, draught = 2.0 * y.max(), -z.min()
    nu_r = (np.pi / beam) / np.tanh(np.pi * draught / beam)
    omega = np.sqrt(np.array([0.05, 0.2, 0.4, 0.59, 0.61, 0.7, 0.8]) * nu_r * G)
    ref = closefit_section(y, z, omega, n_panels=96, lid_onset_fraction=0.0)
    auto = closefit_section(y, z, omega)
    plain = closefit_section(y, z, omega, irregular_frequency_removal=False)
    lid = closefit_section(y, z, omega, lid_onset_fraction=0.0)
    for q in ("a22", "b22", "a33", "b33"):
        r = getattr(ref, q)
        peak = np.max(np.abs(r))
        assert np.max(np.abs(getattr(plain, q) - r)) <= 0.008 * peak, q
        # the automatic choice: plain up to 0.5 nu_R, the lid from 0.7 nu_R, blended linearly between
        a, p, li = getattr(auto, q), getattr(plain, q), getattr(lid, q)
        share = np.array([0.0, 0.0, 0.0, 0.45, 0.55, 1.0, 1.0])
        assert np.allclose(a, (1.0 - share) * p + share * li, rtol=1e-12, atol=1e-12 * peak), q


@pytest.mark.parametrize("case", ["box", "semicircle"])
def test_no_step_in_the_coefficients_where_the_lid_comes_in(case: str) -> None:
    # Plain and lid solutions differ by their panel error (0.2-0.5 % of a peak). Switched at one
    # frequency, that is a step: second differences of 1.1e-4 to 2.4e-3 of the peak on a sweep every
    # 0.001 nu_R (measured, box a22 the largest). Blended in over 0.5-0.7 nu_R, only kinks are left
    # at the blend's ends: at most 5e-5 (box a22; 4e-6 to 2e-5 for the others).
    y, z = {"box": (BOX_Y, BOX_Z), "semicircle": (CIRCLE_Y, CIRCLE_Z)}[case]
    nu_r = (np.pi / 2.0) / np.tanh(np.pi / 2.0)
    res = closefit_section(y, z, np.sqrt(np.linspace(0.4, 0.8, 401) * nu_r * G))
    for q in ("a22", "b22", "a33", "b33"):
        assert _roughness(getattr(res, q)) < 1e-4, q


def test_lid_onset_fraction_must_be_finite_and_not_negative() -> None:
    for bad in (-0.1, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="lid_onset_fraction"):
            closefit_section(CIRCLE_Y, CIRCLE_Z, [1.0], lid_onset_fraction=bad)
