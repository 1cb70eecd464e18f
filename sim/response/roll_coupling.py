"""Nonlinear roll inside the motion engine: the linear roll taken out of every output, the roll
integrated in time put back.

Every engine output is linear in the six RAOs (sim.response.point_kinematics), so the part due to
roll is known per output: with H4 the roll RAO, the roll rows are H4, i w_e H4, -w_e^2 H4 and at a
point (x, y, z)

    Z_P: y H4,  Y_P: -z H4,  a_z: -w_e^2 y H4,  f_y: w_e^2 z H4 + g H4,  s: -y H4,  v_s: -i w_e y H4.

:func:`without_roll` subtracts these from the linear transfer rows and appends the three forcing
rows of the roll equation (M4, p, q: sim.response.roll_setup); the engine sums them like any
output. :class:`RollLayer` integrates the roll from the forcing of the samples it is given (once
per sample, in order: sim.response.nonlinear_roll) and adds, in the time domain,

    roll phi, phi', phi'';  Z_P += y phi,  Y_P -= z phi,  a_z += y phi'',  f_y += g phi - z phi'',
    s -= y phi,  v_s -= y phi'

(the small-angle kinematics of DESIGN.md, as in the linear engine). Sway, heave, pitch and yaw
keep their linear RAOs (they include the linear coupling with roll). At a speed change the
equation's coefficients follow the speed of the first sample of each delivered run of samples
(interpolated in U, roll_setup), the forcing rows the engine's transfer updates (every
RAMP_UPDATE_S during a ramp, interpolated in time).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from sim.hull.vessel import PointOfInterest
from sim.response.nonlinear_roll import RollIntegrator
from sim.response.point_kinematics import POINT_QUANTITIES
from sim.response.roll_setup import NonlinearRoll
from sim.response.samples import ACCELERATION_ROWS, FIRST_POINT_ROW, MODE_ROWS, VELOCITY_ROWS, SampleBlock
from sim.strip.rao_basis import RaoBasis
from sim.waves.wave_field import SeaTimeline

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

ROLL = 3
_ROW = {q: i for i, q in enumerate(POINT_QUANTITIES)}
INITIAL_STATE_FRACTION: float = 0.5
"""The run starts from the settled linear roll state at t0 (RollLayer._settled_state) unless that is beyond this fraction of the
capsize angle (then from rest)."""


def without_roll(t: ComplexArray, omega_e: FloatArray, points: Sequence[PointOfInterest], g: float,
                 forcing: ComplexArray) -> ComplexArray:
    """(n_out + 3, n): the linear rows ``t`` (n_out, n) with the roll's part removed, then ``forcing`` (3, n)."""
    h4 = t[MODE_ROWS.start + ROLL].copy()
    w2 = omega_e * omega_e
    out = np.empty((t.shape[0] + 3, t.shape[1]), dtype=complex)
    out[:t.shape[0]] = t
    out[t.shape[0]:] = forcing
    for rows in (MODE_ROWS, VELOCITY_ROWS, ACCELERATION_ROWS):
        out[rows.start + ROLL] = 0.0
    for p, pt in enumerate(points):
        r = FIRST_POINT_ROW + 6 * p
        out[r + _ROW["vertical_m"]] -= pt.y_m * h4
        out[r + _ROW["lateral_m"]] += pt.z_m * h4
        out[r + _ROW["vertical_acceleration_m_s2"]] += w2 * pt.y_m * h4
        out[r + _ROW["lateral_acceleration_m_s2"]] -= (w2 * pt.z_m + g) * h4
        out[r + _ROW["relative_motion_m"]] += pt.y_m * h4
        out[r + _ROW["relative_velocity_m_s"]] += 1j * omega_e * pt.y_m * h4
    return out


class RollLayer:
    """The roll integrator of one engine run and the time-domain roll added to its outputs.

    Parameters
    ----------
    model : NonlinearRoll
    basis : RaoBasis  (for the small-wave initial state)
    sea : SeaTimeline
    points : the engine's points
    dt_s, t0_s : float  the engine's step and first time (s)
    psi0_rad, speed0_m_s, x0_m, y0_m : the initial track state
    g : float
    roll0_rad : float or None  released from this roll at rest; None: the settled linear state at t0
    """

    def __init__(self, model: NonlinearRoll, basis: RaoBasis, sea: SeaTimeline, points: Sequence[PointOfInterest], *,
                 dt_s: float, t0_s: float, psi0_rad: float, speed0_m_s: float, x0_m: float, y0_m: float,
                 g: float, roll0_rad: float | None = None) -> None:
        self.model = model
        self.points = tuple(points)
        self.g = float(g)
        if roll0_rad is None:
            roll0, rate0 = self._settled_state(basis, sea, t0_s, psi0_rad, speed0_m_s, x0_m, y0_m)
            if abs(roll0) >= INITIAL_STATE_FRACTION * model.capsize_angle_rad:
                roll0, rate0 = 0.0, 0.0
        else:
            roll0, rate0 = float(roll0_rad), 0.0
        self._speed = float(speed0_m_s)
        self.integrator = RollIntegrator(model.coefficients_at(self._speed), model.surface, dt_s=dt_s,
                                         roll0_rad=roll0, rate0_rad_s=rate0, t0_s=t0_s,
                                         downflooding_angle_rad=model.downflooding_angle_rad)
        self.clamped_samples = 0

    @property
    def capsized(self) -> bool:
        return self.integrator.capsized

    @property
    def capsize_time_s(self) -> float | None:
        return self.integrator.capsize_time_s

    def _settled_state(self, basis: RaoBasis, sea: SeaTimeline, t0: float, psi: float, u: float, x0: float,
                          y0: float) -> tuple[float, float]:
        """(roll, rate) at t0 of the linear roll of the sea entries in force, X4 with the quadratic damping
        stochastically linearised over their components (roll_setup.equivalent_roll_transfer): the
        roll the equation settles to, without the transient a start from rest rings with (1/(zeta w0),
        700 s for FV2). The small-wave X4 (B1 alone) starts a lightly damped ship off that roll near
        resonance, with a transient as long (`seakeep simulate` FV2 beam-on, Hs 1 m, Tp 8.6 s,
        short-crested, seed 1 capsized 3 s in from it)."""
        gains = sea.gains(np.array([t0]))
        om, beta, we, amp, phase = [], [], [], [], []
        for e in sea.active(t0, t0):
            c = sea.components[e]
            b = np.mod(c.direction_rad - psi, 2.0 * np.pi)
            om.append(c.omega)
            beta.append(b)
            we.append(basis.encounter(c.omega, b, u))
            amp.append(float(gains[e][0]) * c.amplitude_m)
            phase.append(c.omega * t0 - c.wavenumber * (x0 * np.cos(c.direction_rad) + y0 * np.sin(c.direction_rad))
                         + c.phase_rad)
        if not om:
            return 0.0, 0.0
        a = np.concatenate(amp)
        x4, _ = self.model.equivalent_roll_transfer(basis, np.concatenate(om), np.concatenate(beta), u, 0.5 * a * a)
        z = a * x4 * np.exp(1j * np.concatenate(phase))
        return float(np.sum(z.real)), float(np.sum((1j * np.concatenate(we) * z).real))

    def apply(self, raw: SampleBlock, n_out: int) -> SampleBlock:
        """The outputs (n_out columns) of the next samples, from the engine's rows of those samples
        (n_out + 3 columns, the last three the forcing)."""
        m = len(raw)
        if m == 0:
            return SampleBlock(raw.t_s, raw.values[:, :n_out], raw.names, raw.point_names, raw.x_m, raw.y_m,
                               raw.psi_rad, raw.speed_m_s)
        u = float(raw.speed_m_s[0])
        if u != self._speed:
            self._speed = u
            self.integrator.set_coefficients(self.model.coefficients_at(u))
        f = raw.values[:, n_out:n_out + 3]
        blk = self.integrator.advance(f[:, 0], f[:, 1], f[:, 2])
        self.clamped_samples += blk.clamped_samples
        v = raw.values[:, :n_out].copy()
        phi, rate, acc = blk.roll_rad, blk.roll_rate_rad_s, blk.roll_acceleration_rad_s2
        v[:, MODE_ROWS.start + ROLL] = phi
        v[:, VELOCITY_ROWS.start + ROLL] = rate
        v[:, ACCELERATION_ROWS.start + ROLL] = acc
        for p, pt in enumerate(self.points):
            r = FIRST_POINT_ROW + 6 * p
            v[:, r + _ROW["vertical_m"]] += pt.y_m * phi
            v[:, r + _ROW["lateral_m"]] -= pt.z_m * phi
            v[:, r + _ROW["vertical_acceleration_m_s2"]] += pt.y_m * acc
            v[:, r + _ROW["lateral_acceleration_m_s2"]] += self.g * phi - pt.z_m * acc
            v[:, r + _ROW["relative_motion_m"]] -= pt.y_m * phi
            v[:, r + _ROW["relative_velocity_m_s"]] -= pt.y_m * rate
        return SampleBlock(raw.t_s, v, raw.names, raw.point_names, raw.x_m, raw.y_m, raw.psi_rad, raw.speed_m_s)


def capsize_angle_deg(layer: RollLayer | None) -> float:
    """The capsize angle of a layer (deg), NaN without one."""
    return math.nan if layer is None else math.degrees(layer.integrator.capsize_angle_rad)
