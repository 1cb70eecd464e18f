"""The state the nonlinear roll starts from: the linear roll with the quadratic damping stochastically
linearised over the sea (NonlinearRoll.equivalent_roll_transfer), not the small-wave roll."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sim.response.motion_engine import MotionEngine
from sim.response.roll_setup import NonlinearRoll
from sim.waves.jonswap import Jonswap
from sim.waves.spreading import Cos2s
from sim.waves.wave_field import Discretisation, SeaTimeline, ship_heading_rad
from sim.waves.wave_systems import WaveSystem
from tests.sim.response.nonlinear_roll_helpers import beam_course_deg, fishing_vessel

pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")


def _setup(hs_m: float):
    st = fishing_vessel("fv2")
    roll = NonlinearRoll.build(st.model, st.basis, st.surface)
    tp = 2.0 * math.pi / st.coefficients.natural_frequency_rad_s
    sea = SeaTimeline.constant([WaveSystem(Jonswap(hs_m=hs_m, tp_s=tp, gamma=3.3), 0.0, Cos2s(10.0))], seed=2,
                               discretisation=Discretisation(100, 32, omega_max_rad_s=3.5))
    return st, roll, sea


def test_the_equivalent_transfer_solves_roberts_fixed_point_and_has_the_small_wave_limit() -> None:
    st, roll, sea = _setup(1.0)
    c = sea.components[0]
    beta = np.mod(c.direction_rad - ship_heading_rad(beam_course_deg()), 2.0 * np.pi)
    var = 0.5 * c.amplitude_m**2
    x4, sigma = roll.equivalent_roll_transfer(st.basis, c.omega, beta, 0.0, var)
    we = st.basis.encounter(c.omega, beta, 0.0)
    # sigma is the RMS roll velocity of that very X4 (Roberts' fixed point), to the bisection's 1e-6
    assert sigma == pytest.approx(float(np.sqrt(np.sum(var * np.abs(we * x4) ** 2))), rel=1e-5)
    small = roll.roll_transfer(st.basis, c.omega, beta, 0.0)
    # more damping, less roll: never above the small-wave roll (FV2 here: 7.8 against 8.5 deg RMS)
    assert np.all(np.abs(x4) <= np.abs(small) * (1.0 + 1e-12))
    assert np.sqrt(np.sum(var * np.abs(x4) ** 2)) < 0.97 * np.sqrt(np.sum(var * np.abs(small) ** 2))
    # vanishing sea: the small-wave roll
    x4_tiny, _ = roll.equivalent_roll_transfer(st.basis, c.omega, beta, 0.0, var * 1e-12)
    assert np.allclose(x4_tiny, small, rtol=1e-4)


def test_the_engine_starts_from_the_equivalent_state() -> None:
    # FV2 stopped beam-on in a short-crested sea of Hs 1 m at its roll period: the engine's first roll
    # and rate are those of the equivalent X4 at t0 (before session 5: of the small-wave X4, which
    # carries only B1, zeta 0.002, and starts the roll off the settled one: a transient of
    # 1/(zeta w0) ~ 700 s). The two states differ here, so the check is not vacuous.
    st, roll, sea = _setup(1.0)
    eng = MotionEngine(st.basis, sea, points=st.vessel.points, dt_s=0.1, course_deg=beam_course_deg(),
                       roll="nonlinear", nonlinear_roll=roll)
    res = eng.run(10)
    c = sea.components[0]
    beta = np.mod(c.direction_rad - ship_heading_rad(beam_course_deg()), 2.0 * np.pi)
    x4, _ = roll.equivalent_roll_transfer(st.basis, c.omega, beta, 0.0, 0.5 * c.amplitude_m**2)
    small = roll.roll_transfer(st.basis, c.omega, beta, 0.0)
    z_eq = c.amplitude_m * x4 * np.exp(1j * c.phase_rad)
    z_small = c.amplitude_m * small * np.exp(1j * c.phase_rad)
    assert res.displacement[0, 3] == pytest.approx(float(np.sum(z_eq.real)), abs=1e-9)
    assert abs(float(np.sum(z_eq.real)) - float(np.sum(z_small.real))) > 1e-3
