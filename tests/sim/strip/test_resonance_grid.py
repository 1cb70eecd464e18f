"""The frequency grid refined at the roll resonance: lattice sums of a Lorentzian, the peak finder,
and the advisor's roll of FV2 at zero speed against a grid twenty times finer."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from sim.strip.rao import StripModel
from sim.strip.resonance_grid import RollResonance, _roll_rao, refined_grid, roll_resonance
from sim.waves.jonswap import Jonswap
from sim.waves.spreading import Cos2s
from sim.waves.wave_systems import WaveSystem
from support.assessment.operability import build_fast_response
from support.files.vessel_file import load_vessel

pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")

ROOT = Path(__file__).resolve().parents[3]
BASE = np.linspace(0.15, 3.5, 96)          # the advisor's base grid, step 0.0353 rad/s


def _lattice_sum(w: np.ndarray, centre: float, g: float) -> float:
    """Trapezoid sum of the Lorentzian g / ((w - c)^2 + g^2); its integral over the line is pi."""
    f = g / ((w - centre) ** 2 + g**2)
    return float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(w)))


@pytest.mark.parametrize("g", [0.0018, 0.005, 0.012])
def test_a_lorentzian_between_the_nodes_is_summed_within_one_and_a_half_percent(g: float) -> None:
    # Closed form: on a lattice of step h the sum is pi sinh(a) / (cosh(a) - cos(b)), a = 2 pi g / h,
    # so the base grid misses a peak between its nodes by up to 1/sinh(a) (g = 0.0018: a factor 3).
    # On the refined grid (steps g at the peak) the sum is within 1.5 % of pi for any position
    # (measured 1.12 / 0.99 / 0.76 % for the three widths: the trapezoid on the convex flanks, where
    # the steps grow, and 0.4 % of it on the base grid's tails); in roll RMS, half of that. The tails
    # beyond the grid's ends are added in closed form.
    worst_base, worst_refined = 0.0, 0.0
    for c in np.linspace(0.70, 0.70 + 0.0353, 9):
        tails = math.atan(g / (c - BASE[0])) + math.atan(g / (BASE[-1] - c))   # pi minus the grid's span
        base = _lattice_sum(BASE, c, g) + tails
        fine = refined_grid(BASE, RollResonance(float(c), g))
        refined = _lattice_sum(fine, c, g) + tails
        worst_base = max(worst_base, abs(base / math.pi - 1.0))
        worst_refined = max(worst_refined, abs(refined / math.pi - 1.0))
    assert worst_refined < 0.015
    assert worst_base > (0.3 if g < 0.005 else 0.01)     # the defect the refinement mends


def test_the_refined_grid_keeps_the_base_outside_its_window_and_never_coarsens() -> None:
    res = RollResonance(0.7280, 0.0016)
    w = refined_grid(BASE, res)
    assert np.all(np.diff(w) > 0.0) and w[0] == BASE[0] and w[-1] == BASE[-1]
    assert np.max(np.diff(w)) <= np.max(np.diff(BASE)) + 0.5 * res.half_width_rad_s
    near = np.abs(w - res.omega_rad_s) <= 4.0 * res.half_width_rad_s
    assert np.max(np.diff(w[near])) <= res.half_width_rad_s * (1.0 + 1e-9)
    outside = np.abs(BASE - res.omega_rad_s) > 0.15
    assert np.all(np.isin(BASE[outside], w))
    # anywhere on the grid, near its ends too: the ends kept, no step shorter than g/2 or longer
    # than the base step plus g/2
    for c in np.linspace(BASE[0] + 0.001, BASE[-1] - 0.001, 2001):
        for g in (0.0016, 0.012, 0.03):
            v = refined_grid(BASE, RollResonance(float(c), g))
            d = np.diff(v)
            assert v[0] == BASE[0] and v[-1] == BASE[-1], (c, g)
            assert d.min() >= 0.5 * g * (1.0 - 1e-9) and d.max() <= BASE[1] - BASE[0] + 0.5 * g + 1e-12, (c, g)
    # nothing to refine: a band at least a base step wide, no resonance, a peak off the grid
    for r in (RollResonance(0.728, 0.04), None, RollResonance(5.0, 0.001)):
        assert np.array_equal(refined_grid(BASE, r), BASE)


@pytest.fixture(scope="module")
def fv2_model() -> StripModel:
    return StripModel(load_vessel(ROOT / "scenarios" / "vessels" / "fv2.toml"))


def test_the_peak_finder_agrees_with_a_dense_scan(fv2_model: StripModel) -> None:
    res = roll_resonance(fv2_model)
    assert res is not None
    # brute force: 4001 points over +-2 % of the found peak (step 1.5e-5 w_r, 0.7 % of the band)
    w = np.linspace(0.98 * res.omega_rad_s, 1.02 * res.omega_rad_s, 4001)
    r = _roll_rao(fv2_model, w)
    k = int(np.argmax(r))
    assert abs(res.omega_rad_s - w[k]) <= 2.0 * (w[1] - w[0])
    above = w[r >= r[k] / math.sqrt(2.0)]
    assert res.half_width_rad_s == pytest.approx(0.5 * (above[-1] - above[0]), rel=0.02)
    # FV2 without bilge keels at zero speed: a band far narrower than the base step
    assert res.half_width_rad_s < 0.1 * (BASE[1] - BASE[0])


@pytest.mark.parametrize("hs_m, tp_s", [(1.0, 6.25), (4.0, 6.0), (2.0, 8.75)])
def test_fv2_roll_at_zero_speed_equals_a_twenty_times_finer_grid(fv2_model: StripModel, hs_m: float,
                                                                  tp_s: float) -> None:
    # The advisor's roll (stochastic linearisation, moments summed over the grid) for FV2 stopped
    # beam-on in a short-crested JONSWAP sea. Measured before the refinement, on the 96 base
    # frequencies: 46 % and 32 % low at Tp 6.25 and 6 s (the resonance, 8.6 s, excited by the
    # spectrum's flank: little roll, little damping, a band of 0.003 rad/s). Refined: within 2 %
    # of a uniform grid of step 0.0018 (measured 0.1-1.0 %); the 2 % is the base grid's own
    # trapezoid error elsewhere in the spectrum.
    vessel = load_vessel(ROOT / "scenarios" / "vessels" / "fv2.toml")
    grids = {"refined": refined_grid(BASE, roll_resonance(fv2_model)), "base": BASE,
             "fine": np.linspace(0.15, 3.5, 20 * 95 + 1)}
    roll = {}
    for name, grid in grids.items():
        fr = build_fast_response(vessel, [0.0], model=fv2_model, omega=grid, heading_step_deg=30.0,
                                 all_quantities=True)
        beam = int(round(0.5 * math.pi / fr.heading_step_rad))
        sea = fr.grid_sea([WaveSystem(Jonswap(hs_m=hs_m, tp_s=tp_s, gamma=3.3), 0.0, Cos2s(10.0))])
        sigma = fr.solve_sigma([0], [beam], sea)
        m0 = fr.moments(["roll"], [0], [beam], sea, sigma, orders=(0,))["roll"].m0
        roll[name] = math.degrees(math.sqrt(float(np.asarray(m0).ravel()[0])))
    assert roll["refined"] == pytest.approx(roll["fine"], rel=0.02)
    if tp_s < 7.0:
        assert roll["base"] < 0.8 * roll["fine"]      # the defect, on the base grid
