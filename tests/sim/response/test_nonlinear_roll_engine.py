"""Nonlinear roll through the motion engine (MotionEngine(roll="nonlinear")): small waves equal the
linear engine in every output, the roll resonance right on a coarse basis, the sign of the large-wave
difference from the GZ curve, free decay, parametric roll in head seas and capsize (issue 12)."""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest

from sim.response.motion_engine import MotionEngine
from sim.response.roll_setup import NonlinearRoll
from sim.stability.gz import gz_curve, mass_condition
from sim.strip.rao_basis import RaoBasis
from sim.waves.jonswap import Jonswap
from sim.waves.spreading import Cos2s
from sim.waves.wave_field import Discretisation, SeaTimeline, WaveComponents
from sim.waves.wave_systems import WaveSystem
from tests.sim.response.nonlinear_roll_helpers import BASE_OMEGA, beam_course_deg, fishing_vessel, fit_decay

pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")

DT_S = 0.1


@functools.lru_cache(maxsize=4)
def roll_of(name: str) -> NonlinearRoll:
    st = fishing_vessel(name)
    return NonlinearRoll.build(st.model, st.basis, st.surface)


def _sea(hs: float, tp: float, spreading: float | None, n_f: int = 100, n_d: int = 8, seed: int = 1,
         gamma: float = 3.3) -> SeaTimeline:
    return SeaTimeline.constant([WaveSystem(Jonswap(hs_m=hs, tp_s=tp, gamma=gamma), 0.0,
                                            None if spreading is None else Cos2s(spreading))],
                                seed=seed, discretisation=Discretisation(n_f, n_d if spreading else 1, omega_max_rad_s=3.5))


def _pair(name: str, sea: SeaTimeline, n: int, basis=None, roll=None, **kw):
    st = fishing_vessel(name)
    b = st.basis if basis is None else basis
    common = dict(points=st.vessel.points, dt_s=DT_S, course_deg=beam_course_deg(), **kw)
    lin = MotionEngine(st.basis, sea, **common).run(n)
    eng = MotionEngine(b, sea, roll="nonlinear", nonlinear_roll=roll_of(name) if roll is None else roll, **common)
    return lin, eng.run(n), eng


@pytest.mark.parametrize("name", ["fv1", "fv2", "fv3", "fv4"])
def test_small_waves_every_output_equals_the_linear_engine(name):
    """Hs 0.5 m, Tp 4 s, cos-2s s = 10 from starboard, 100 x 8 components, 30 min: the RMS of every
    output (roll, its rate and acceleration, and the six quantities at each point, in which roll
    enters through y phi, z phi and g phi) within 3 % of the linear engine's on the same components
    (the small-wave limit; the two records of one sea are correlated, so the ratio scatters far less
    than either RMS: measured within 1.5 % on one hour, test_nonlinear_roll_small_waves)."""
    lin, nl, eng = _pair(name, _sea(0.5, 4.0, 10.0), 18000)
    assert not eng.capsized and eng.roll_layer.clamped_samples == 0
    a, b = lin.values[600:].std(axis=0), nl.values[600:].std(axis=0)
    live = a > 1e-9
    bad = {n: round(float(r), 3) for n, r, ok in zip(lin.names, b / np.where(live, a, 1.0), live)
           if ok and abs(r - 1.0) > 0.03}
    assert not bad, bad
    np.testing.assert_array_equal(lin.values[:, 2], nl.values[:, 2])          # heave untouched


def test_the_roll_resonance_does_not_depend_on_the_basis_step():
    """FV2 (linear damping ratio 0.002) in a long-crested beam sea at its roll period, Hs 0.05 m (roll
    0.6 deg RMS): the linear engine on a 0.1 rad/s basis keeps the resonance (within 2 % of its value
    on the resolved basis, 0.005 rad/s steps about w0; measured 0.15 %), since the basis interpolates
    the lateral RAOs with the roll pole factored out (sim.strip.rao_basis.RaoBasis.parts; before that
    it was more than 10 % off); the nonlinear roll on that coarse basis
    (its moment F_r and impedance Z_r interpolated, not the resonant RAO) equals the nonlinear roll on
    the resolved basis within 1 %, and the resolved linear roll within 12 % (measured 9.5 %; 4.5 %
    before the basis kept its resonance, by the luck of its interpolation error). What remains is the
    two engines' damping at 0.6 deg, two extrapolations below 2 deg: the basis's B1 + D phi_a from
    Ikeda at 2 and 12 deg, the roll equation's B1 + B2 fitted over 2-30 deg; at a damping ratio of
    0.002 the roll is as sensitive to them as it can be. On one damping model the two agree within
    3 % (test_nonlinear_roll_resonance). Both the 200 bins of this sea (0.015 rad/s) and the resolved basis's steps
    (0.005 rad/s) are wider than FV2's resonance band here (about 0.004 rad/s), so single components
    and the RAO interpolation decide. With the sea resolved, see test_nonlinear_roll_resonance."""
    st = fishing_vessel("fv2")
    coarse = RaoBasis.build(st.model, speeds_m_s=np.array([0.0]), omega=BASE_OMEGA, heading_step_deg=10.0)
    tp = 2.0 * math.pi / st.coefficients.natural_frequency_rad_s
    sea = _sea(0.05, tp, None, n_f=200)
    fine_lin, nl, _ = _pair("fv2", sea, 18000, basis=coarse, roll=NonlinearRoll.build(st.model, coarse, st.surface))
    _, nl_fine, _ = _pair("fv2", sea, 18000)
    coarse_lin = MotionEngine(coarse, sea, dt_s=DT_S, course_deg=beam_course_deg()).run(18000)
    ref = fine_lin.displacement[600:, 3].std()
    assert coarse_lin.displacement[600:, 3].std() == pytest.approx(ref, rel=0.02)
    assert nl.displacement[600:, 3].std() == pytest.approx(nl_fine.displacement[600:, 3].std(), rel=0.01)
    assert nl.displacement[600:, 3].std() == pytest.approx(ref, rel=0.12)


def test_large_waves_differ_with_the_sign_of_the_gz_curve():
    """FV2 (GZ max at 12 deg): read from gz_curve, its GZ at 10 and 15 deg lies below GM sin(phi)
    (a softening spring), so the effective roll frequency falls with amplitude, towards a sea whose
    peak is below w0: in a narrow-band (gamma 7) long-crested beam sea peaked at 0.8 w0, Hs 1 m (roll
    5 deg RMS, peaks 25 deg) the nonlinear roll exceeds the linear by more than 10 % (measured 116 %;
    39 and 49 % for seeds 2 and 3), although its quadratic damping alone would make it smaller. The
    sea has 2000 components, so that FV2's roll band (+-0.0016 rad/s at rest) holds several: with
    150 (and, before session 5, the roll started from its small-wave state) the ratio was 0.8-2.1
    from one seed and 10-minute window to the next. Not asserted (measured with 150 components,
    before session 5):
    the mirror case, a sea above w0 (1.25 w0), where softening should give less roll, measured
    +0.6 % (Hs 0.5 m) and +6 % (Hs 1 m): the spectrum's tail below its peak, nearer the softened
    resonance, outweighs it in an irregular sea."""
    st = fishing_vessel("fv2")
    h = np.radians([10.0, 15.0])
    gz = gz_curve(st.vessel.hull, mass_condition(st.vessel), h).gz_fluid_m
    assert np.all(gz < st.surface.gm_m * np.sin(h))                         # softening
    w0 = st.coefficients.natural_frequency_rad_s
    sea = _sea(1.0, 2.0 * math.pi / (0.8 * w0), None, n_f=2000, gamma=7.0)
    lin, nl, eng = _pair("fv2", sea, 12000)
    assert not eng.capsized
    assert nl.displacement[600:, 3].std() > 1.10 * lin.displacement[600:, 3].std()


def test_free_decay_through_the_engine_recovers_b1_and_b2():
    """Calm water (Hs 1 mm), FV1 released from 10 and 30 deg at rest: per half cycle the log decrement
    pi B_eq / (2 I w) with B_eq = B1 + (8 / (3 pi)) w phi_a B2 (refs); the straight-line fit over the
    half cycles above 1 deg returns the engine's B1 and B2 within 3 % (as the core test, here with the
    roll taken from the engine's output)."""
    st = fishing_vessel("fv1")
    coef = roll_of("fv1").coefficients[0]
    sea = _sea(0.001, 4.0, None, n_f=40)
    records = []
    for start in (10.0, 30.0):
        eng = MotionEngine(st.basis, sea, dt_s=DT_S, course_deg=beam_course_deg(), roll="nonlinear",
                           nonlinear_roll=roll_of("fv1"), roll0_rad=math.radians(start))
        blk = eng.run(3000)
        assert blk.displacement[0, 3] == pytest.approx(math.radians(start))
        records.append((blk.t_s, blk.displacement[:, 3]))
    intercept, slope, n = fit_decay(records, coef.inertia_kg_m2)
    assert n > 20
    assert intercept == pytest.approx(coef.linear_damping_n_m_s, rel=0.03)
    assert slope == pytest.approx(coef.quadratic_damping_n_m_s2, rel=0.03)


def test_steep_beam_sea_capsizes_in_the_engine_and_small_waves_do_not():
    """FV2 (vanishing angle 29 deg): long-crested beam sea at the roll period, Hs 4 m: the engine
    reports the capsize at the time the roll passes the capsize angle (within the step before the
    first output sample at it), the roll output holds that angle from there; Hs 0.5 m for 20 min
    does not capsize."""
    st = fishing_vessel("fv2")
    tp = 2.0 * math.pi / st.coefficients.natural_frequency_rad_s
    eng = MotionEngine(st.basis, _sea(4.0, tp, None, n_f=200), dt_s=DT_S, course_deg=beam_course_deg(),
                       roll="nonlinear", nonlinear_roll=roll_of("fv2"))
    blk = eng.run(6000)
    cap = roll_of("fv2").capsize_angle_rad
    assert eng.capsized and cap == pytest.approx(st.surface.vanishing_angle_rad)
    roll = np.abs(blk.displacement[:, 3])
    k = int(np.argmax(roll >= cap))
    assert k > 0 and np.all(roll[:k] < cap) and np.all(roll[k:] == cap)
    assert blk.t_s[k] - DT_S <= eng.capsize_time_s <= blk.t_s[k]
    calm = MotionEngine(st.basis, _sea(0.5, tp, None, n_f=200), dt_s=DT_S, course_deg=beam_course_deg(),
                        roll="nonlinear", nonlinear_roll=roll_of("fv2"))
    small = calm.run(12000)
    assert not calm.capsized and np.abs(small.displacement[:, 3]).max() < 0.7 * cap


def test_nonlinear_engine_needs_its_roll_equation():
    st = fishing_vessel("fv1")
    with pytest.raises(ValueError, match="needs the vessel's roll equation"):
        MotionEngine(st.basis, _sea(0.5, 4.0, None), roll="nonlinear")
    with pytest.raises(ValueError, match="roll must be one of"):
        MotionEngine(st.basis, _sea(0.5, 4.0, None), roll="quadratic")


def regular_sea(omega: float, theta_rad: float, amplitude_m: float) -> SeaTimeline:
    """A one-component (regular) sea travelling at theta (rad from east)."""
    sea = _sea(0.1, 5.0, None, n_f=8)
    sea.components = (WaveComponents(np.array([omega]), np.array([theta_rad]), np.array([amplitude_m]),
                                     np.array([0.0]), sea.g, np.array([0])),)
    return sea


@functools.lru_cache(maxsize=1)
def _head_sea_case():
    """FV3 in head regular waves of its length, H = L/14: the mean GM over the crest positions of the
    surface in that wave gives the roll frequency w0m in the wave, and the speed U puts the encounter
    frequency at 2 w0m (w_e = w + k U). Basis and roll equation at U."""
    st = fishing_vessel("fv3")
    L = st.vessel.hull.lpp_m
    w = math.sqrt(st.basis.g * 2.0 * math.pi / L)
    k = w * w / st.basis.g
    height = L / 14.0
    th = np.linspace(0.0, 2.0 * math.pi, 33)[:-1]
    gm_mean = float(np.mean(st.surface.gm(0.5 * height * np.cos(th), 0.5 * height * np.sin(th))))
    w0m = st.coefficients.natural_frequency_rad_s * math.sqrt(gm_mean / st.surface.gm_m)
    speed = (2.0 * w0m - w) / k
    basis = RaoBasis.build(st.model, speeds_m_s=np.array([speed]), omega=BASE_OMEGA, heading_step_deg=10.0)
    return st, basis, NonlinearRoll.build(st.model, basis, st.surface), w, speed, height, w0m


def _head_run(omega: float, amplitude_m: float) -> float:
    """Largest roll (deg) in the last minute of 10 min, released from 0.5 deg, ship heading east into waves
    travelling west (beta = 180 deg)."""
    _, basis, roll, _, speed, _, _ = _head_sea_case()
    eng = MotionEngine(basis, regular_sea(omega, math.pi, amplitude_m), dt_s=DT_S, course_deg=90.0, speed_m_s=speed,
                       roll="nonlinear", nonlinear_roll=roll, roll0_rad=math.radians(0.5))
    blk = eng.run(6000)
    assert not eng.capsized
    return float(np.degrees(np.abs(blk.displacement[-600:, 3]).max()))


def test_parametric_roll_in_head_seas_grows_above_the_mathieu_threshold():
    """FV3 in head regular waves lambda = L at w_e = 2 w0 (w0 with the mean GM in the wave; U = 7.9 kn).
    The Mathieu threshold from our own GM along the wave (gm_in_waves over 32 crest positions, first
    harmonic): h = GM_a / GM_m against 4 zeta, zeta the engine's linear damping ratio at U. At
    H = L/14, h = 0.31 > 4 zeta = 0.22: the roll grows from 0.5 deg to a bounded large roll (> 5 deg,
    measured 12 deg: the GZ's nonlinearity and the quadratic damping stop it); at H/2 (h = 0.006, below
    half the threshold) it decays below 0.01 deg; at H = L/14 detuned to w_e = 1.5 w0 (the wave frequency
    from w + w^2 U / g = 1.5 w0m) it decays too."""
    from sim.stability.in_waves import gm_in_waves

    st, _, roll, w, speed, height, w0m = _head_sea_case()
    zeta = roll.coefficients[0].damping_ratio
    L = st.vessel.hull.lpp_m

    def h_of(hgt: float) -> float:
        gm = gm_in_waves(st.vessel.hull, mass_condition(st.vessel), L, hgt, L * np.arange(32) / 32)[0]
        return float(2.0 * abs(np.fft.rfft(gm)[1]) / gm.size / gm.mean())

    assert h_of(height) > 4.0 * zeta
    assert h_of(0.5 * height) < 2.0 * zeta
    assert _head_run(w, 0.5 * height) > 5.0
    assert _head_run(w, 0.25 * height) < 0.01
    g = st.basis.g
    w_detuned = (-1.0 + math.sqrt(1.0 + 4.0 * speed / g * 1.5 * w0m)) / (2.0 * speed / g)
    assert _head_run(w_detuned, 0.5 * height) < 0.01
