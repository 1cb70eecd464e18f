"""Maximum allowed significant wave height and operability index over a wave climate.

Maximum allowed Hs, per criterion, period, heading and speed
------------------------------------------------------------
With the sea shape fixed by its period (Hs = 1 m moments, sim.fast_response), a criterion
whose response does not depend on the roll damping is linear in Hs: closed forms
(:meth:`support.assessment.criteria.Evaluator.closed_form_hs`), or for MSI and MII a root
search in Hs on the scaled moments (bisection in log Hs, 60 halvings: relative precision 1e-15
of the bracket).
A criterion that depends on the roll damping (roll, sway, yaw and what they enter: lateral
accelerations, MII) is not linear: the RMS roll velocity sigma of the stochastic linearisation
parametrises the sea state, Hs(sigma) = sigma / sqrt(m2_roll,1(sigma)) (the fixed point read
backwards: with the damping linearised at sigma, the sea of that Hs has RMS roll velocity sigma;
Hs(sigma) increases with sigma), and the Illinois root search in log sigma finds where the
criterion reaches its limit. At Hs = Hs_max each criterion is at its limit (tests: within 0.5 %).

Operability
-----------
Every criterion grows with Hs, so a sea state (Hs_i, T_j) is workable at a heading and speed
when Hs_i <= min over criteria of Hs_max(T_j). The operability is the probability of the
workable sea states; the limiting criterion is the one that removes the most probability (the
one with the lowest Hs_max in each lost state). The global index averages over headings
(equal probability of every direction of the full circle unless a distribution is given: a
heading 0 < beta < 180 also stands for 360 - beta, by the hull's symmetry, so it counts twice
when only 0..180 is given) and over a speed profile (equal weights unless given).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np
from numpy.typing import NDArray

from sim.response.fast_response import FastResponse
from sim.response.grid_records import GridSea, MomentArrays
from sim.strip.rao import StripModel
from sim.strip.rao_basis import RaoBasis
from sim.strip.resonance_grid import refined_grid_for
from sim.hull.vessel import Vessel
from support.assessment.criteria import Evaluator, evaluators, required_keys
from support.files.criteria import CriteriaSet
from support.files.scatter import ScatterDiagram

FloatArray = NDArray[np.float64]

DEFAULT_OMEGA = np.arange(0.15, 3.5001, 0.025)
"""Wave frequencies of the basis for an assessment (rad/s), refined at the vessel's zero-speed roll
resonance when none is given (:func:`sim.strip.resonance_grid.refined_grid`)."""
HS_BRACKET_M = (1e-3, 1e3)
SIGMA_BRACKET_RAD_S = (1e-7, 50.0)
ROOT_RTOL = 1e-7
MAX_ITER = 80
ProgressFn = Callable[[int, int, str], None]


@dataclass(frozen=True, slots=True, eq=False)
class MaxHsTable:
    """Maximum allowed Hs (m), shape (n_speeds, n_headings, n_periods, n_criteria); inf = never limiting."""

    speeds_kn: FloatArray
    headings_deg: FloatArray
    periods_s: FloatArray
    period_kind: str
    criteria: tuple[str, ...]
    max_hs_m: FloatArray

    def limiting_hs(self) -> FloatArray:
        """min over criteria (n_speeds, n_headings, n_periods)."""
        return self.max_hs_m.min(axis=-1)


@dataclass(frozen=True, slots=True, eq=False)
class OperabilityResult:
    """Operability per speed and heading, the limiting criterion, and the global indexes."""

    vessel: str
    criteria_set: str
    scatter: str
    speeds_kn: FloatArray
    headings_deg: FloatArray
    operability: FloatArray                 # (n_speeds, n_headings)
    limiting: tuple[tuple[str, ...], ...]   # [speed][heading] criterion name or "none"
    lost: FloatArray                        # (n_speeds, n_headings, n_criteria) probability removed
    max_hs: MaxHsTable
    heading_weights: FloatArray
    speed_weights: FloatArray
    captured_fraction: FloatArray          # (n_periods,) share of the spectra on the frequency grid

    @property
    def per_speed(self) -> FloatArray:
        """Operability averaged over headings, per speed."""
        return self.operability @ self.heading_weights

    @property
    def global_index(self) -> float:
        """Operability averaged over headings and the speed profile."""
        return float(self.speed_weights @ self.per_speed)


def heading_weights_for(headings_deg: Sequence[float]) -> FloatArray:
    """Equal probability of every direction of the full circle, folding 360 - beta onto beta."""
    h = np.mod(np.asarray(headings_deg, dtype=float), 360.0)
    if np.all(h <= 180.0 + 1e-9):
        w = np.where((np.abs(h) < 1e-9) | (np.abs(h - 180.0) < 1e-9), 1.0, 2.0)
    else:
        w = np.ones_like(h)
    return w / w.sum()


def build_fast_response(vessel: Vessel, speeds_m_s: Sequence[float], criteria: CriteriaSet | None = None, *,
                        model: StripModel | None = None, section_method: str = "closefit",
                        omega: FloatArray | None = None, heading_step_deg: float = 5.0,
                        heading_offset_rad: float = 0.0, all_quantities: bool = False) -> FastResponse:
    """Strip model -> RAO basis at the given speeds -> FastResponse with what the criteria need."""
    m = model if model is not None else StripModel(vessel, section_method=section_method)
    w = refined_grid_for(m, DEFAULT_OMEGA) if omega is None else np.asarray(omega, dtype=float)
    basis = RaoBasis.build(m, speeds_m_s=np.asarray(speeds_m_s, dtype=float), omega=w,
                           heading_step_deg=heading_step_deg)
    keys = None
    if criteria is not None and not all_quantities:
        keys = required_keys(evaluators(criteria, vessel))
    return FastResponse.build(basis, vessel.points, keys=keys, heading_offset_rad=heading_offset_rad)


def scatter_sea(fr: FastResponse, scatter: ScatterDiagram, spreading: object | None = None) -> GridSea:
    """The period columns of a scatter diagram as sea states of Hs = 1 m on the response grid."""
    return fr.grid_sea_from_densities(scatter.unit_densities(), spreading=spreading)


def _bisect_log(f: Callable[[FloatArray], FloatArray], lo: float, hi: float, shape: tuple[int, ...]) -> FloatArray:
    """Vectorised bisection in log x of an increasing f(x) - 0 on [lo, hi]; inf where f(hi) < 0."""
    a = np.full(shape, math.log(lo))
    b = np.full(shape, math.log(hi))
    fa = f(np.exp(a))
    fb = f(np.exp(b))
    never = fb < 0
    always = fa >= 0
    for _ in range(MAX_ITER):
        mid = 0.5 * (a + b)
        fm = f(np.exp(mid))
        up = fm < 0
        a = np.where(up, mid, a)
        b = np.where(up, b, mid)
        if float(np.max(b - a)) < ROOT_RTOL:
            break
    x = np.exp(0.5 * (a + b))
    return np.where(never, np.inf, np.where(always, lo, x))


def max_allowed_hs(fr: FastResponse, evs: Sequence[Evaluator], speed_idx: Sequence[int],
                   heading_idx: Sequence[int], sea_unit: GridSea) -> FloatArray:
    """Maximum allowed Hs (m) per (speed, heading, sea state, criterion) for sea shapes at Hs = 1 m."""
    iu = np.asarray(speed_idx)
    ib = np.asarray(heading_idx)
    shape = (iu.size, ib.size, sea_unit.n_states)
    out = np.empty(shape + (len(evs),))
    plain_keys = tuple({k: None for e in evs for k in e.keys}) + ("roll",)
    unit0 = fr.moments(plain_keys, iu, ib, sea_unit, np.zeros(shape))
    # cells with no roll at all (head and following long-crested seas): damping does not matter
    roll_m2_unit0 = unit0["roll"].m2
    rolling = roll_m2_unit0 > 1e-18
    for c, ev in enumerate(evs):
        lim = ev.criterion.limit
        coupled = any(fr.coupled(k) for k in ev.keys)
        # linear part (also the answer for non-rolling cells of coupled criteria)
        cf = ev.closed_form_hs(unit0)
        if cf is None:
            def f_hs(hs: FloatArray, ev: Evaluator = ev) -> FloatArray:
                return ev.value({k: unit0[k].scaled(hs * hs) for k in ev.keys}) - ev.criterion.limit
            cf = _bisect_log(f_hs, *HS_BRACKET_M, shape)
        res = np.asarray(cf, dtype=float)
        if coupled and np.any(rolling):
            keys = tuple(dict.fromkeys(ev.keys + ("roll",)))

            def f_sigma(sig: FloatArray, ev: Evaluator = ev, keys: tuple[str, ...] = keys) -> FloatArray:
                mo = fr.moments(keys, iu, ib, sea_unit, sig)
                with np.errstate(divide="ignore", invalid="ignore"):
                    hs2 = np.where(mo["roll"].m2 > 0, sig * sig / mo["roll"].m2, np.inf)
                hs2 = np.minimum(hs2, HS_BRACKET_M[1] ** 2)
                return ev.value({k: mo[k].scaled(hs2) for k in ev.keys}) - lim

            sig_star = _illinois_log(f_sigma, *SIGMA_BRACKET_RAD_S, shape)
            r4 = np.sqrt(fr.moments(("roll",), iu, ib, sea_unit, np.where(np.isfinite(sig_star), sig_star, 0.0))["roll"].m2)
            with np.errstate(divide="ignore", invalid="ignore"):
                hs_c = np.where(np.isfinite(sig_star), sig_star / r4, np.inf)
            hs_c = np.where(sig_star <= SIGMA_BRACKET_RAD_S[0] * 1.0000001, 0.0, hs_c)
            res = np.where(rolling, hs_c, res)
        out[..., c] = res
    return out


def _illinois_log(f: Callable[[FloatArray], FloatArray], lo: float, hi: float, shape: tuple[int, ...]) -> FloatArray:
    """Vectorised Illinois (regula falsi) in log x for increasing f; inf where f(hi) < 0, lo where f(lo) >= 0."""
    a = np.full(shape, math.log(lo))
    b = np.full(shape, math.log(hi))
    fa = f(np.exp(a))
    fb = f(np.exp(b))
    never = fb < 0
    always = fa >= 0
    live = ~(never | always)
    side = np.zeros(shape, dtype=np.int8)
    x = 0.5 * (a + b)
    for _ in range(MAX_ITER):
        denom = fb - fa
        ok = live & (denom != 0)
        x = np.where(ok, b - fb * (b - a) / np.where(denom == 0, 1.0, denom), 0.5 * (a + b))
        lo_ab, hi_ab = np.minimum(a, b), np.maximum(a, b)
        x = np.clip(x, lo_ab, hi_ab)
        fx = np.where(live, f(np.exp(x)), 0.0)
        same = np.sign(fx) == np.sign(fb)
        a_new = np.where(same, a, b)
        fa_new = np.where(same, np.where(side == 1, 0.5 * fa, fa), fb)
        side = np.where(same, 1, -1).astype(np.int8)
        a, fa, b, fb = a_new, fa_new, x, fx
        if not np.any(live & (np.abs(b - a) > ROOT_RTOL) & (fx != 0)):
            break
    res = np.exp(x)
    return np.where(never, np.inf, np.where(always, lo, res))


def assess(vessel: Vessel, fr: FastResponse, criteria: CriteriaSet, scatter: ScatterDiagram,
           speeds_kn: Sequence[float], headings_deg: Sequence[float], *, spreading: object | None = None,
           heading_weights: Sequence[float] | None = None, speed_weights: Sequence[float] | None = None,
           progress: ProgressFn | None = None) -> OperabilityResult:
    """Maximum allowed Hs and operability of a vessel over a scatter diagram.

    Parameters
    ----------
    fr : FastResponse
        Built at the speeds (m/s) of ``speeds_kn`` with a heading grid that holds ``headings_deg``.
    speeds_kn, headings_deg : sequences
        The speeds (kn) and wave headings beta (deg, 180 = head seas) to assess.
    heading_weights, speed_weights : optional
        Probabilities of the headings and of the speed profile (normalised); defaults as in the
        module docstring.
    progress : callable(done, total, label), optional
        Called after each speed (the CLI's progress bar).
    """
    from sim.constants import KNOT_M_S

    evs = evaluators(criteria, vessel)
    sp = np.asarray(speeds_kn, dtype=float)
    hd = np.asarray(headings_deg, dtype=float)
    iu_all = fr.speed_index(sp * KNOT_M_S)
    ib = fr.heading_index(np.radians(hd))
    sea = scatter_sea(fr, scatter, spreading)
    table = np.empty((sp.size, hd.size, scatter.periods_s.size, len(evs)))
    for i, iu in enumerate(iu_all):
        table[i] = max_allowed_hs(fr, evs, [int(iu)], ib, sea)[0]
        if progress is not None:
            progress(i + 1, sp.size, f"{sp[i]:g} kn")
    names = tuple(e.criterion.name for e in evs)
    mh = MaxHsTable(sp, hd, scatter.periods_s.copy(), scatter.period_kind, names, table)
    prob = scatter.probability                                    # (nh, nt)
    hs = scatter.hs_m[:, None]
    lim = mh.limiting_hs()                                        # (nu, nb, nt)
    ok = hs[None, None] <= lim[:, :, None, :] * (1.0 + 1e-9)      # (nu, nb, nh, nt)
    op = np.einsum("ubht,ht->ub", ok.astype(float), prob)
    # lost probability charged to the criterion with the lowest Hs_max in that period column
    arg = np.argmin(table, axis=-1)                               # (nu, nb, nt)
    lost_cell = (~ok) * prob[None, None]                          # (nu, nb, nh, nt)
    lost_col = lost_cell.sum(axis=2)                              # (nu, nb, nt)
    lost = np.zeros((sp.size, hd.size, len(evs)))
    for c in range(len(evs)):
        lost[..., c] = np.where(arg == c, lost_col, 0.0).sum(axis=-1)
    limiting = tuple(tuple(names[int(np.argmax(lost[i, j]))] if lost[i, j].max() > 0 else "none"
                           for j in range(hd.size)) for i in range(sp.size))
    hw = heading_weights_for(hd) if heading_weights is None else _normalised(heading_weights, hd.size, "heading")
    sw = np.full(sp.size, 1.0 / sp.size) if speed_weights is None else _normalised(speed_weights, sp.size, "speed")
    return OperabilityResult(vessel.name, criteria.name, scatter.source, sp, hd, np.clip(op, 0.0, 1.0), limiting,
                             lost, mh, hw, sw, sea.captured_fraction)


def _normalised(w: Sequence[float], n: int, what: str) -> FloatArray:
    a = np.asarray(w, dtype=float)
    if a.size != n or np.any(a < 0) or not a.sum() > 0:
        raise ValueError(f"{what} weights must be {n} non-negative numbers with a positive sum")
    return a / a.sum()


def evaluate_sea_states(fr: FastResponse, evs: Sequence[Evaluator], speed_idx: Sequence[int],
                        heading_idx: Sequence[int], sea: GridSea) -> tuple[dict[str, FloatArray], FloatArray]:
    """Criterion values for actual sea states (stochastic linearisation solved per cell).

    Returns ({criterion name: values (n_speeds, n_headings, n_states)}, sigma of each cell).
    This is what the advisor evaluates on a polar grid of speeds and headings.
    """
    sig = fr.solve_sigma(speed_idx, heading_idx, sea)
    keys = tuple(dict.fromkeys(k for e in evs for k in e.keys))
    mo = fr.moments(keys, speed_idx, heading_idx, sea, sig)
    return {e.criterion.name: np.asarray(e.value(mo)) for e in evs}, sig


def moments_for(fr: FastResponse, keys: Sequence[str], speed_idx: Sequence[int], heading_idx: Sequence[int],
                sea: GridSea) -> tuple[dict[str, MomentArrays], FloatArray]:
    """Moments of any quantities with the roll damping linearised per cell (and that sigma)."""
    sig = fr.solve_sigma(speed_idx, heading_idx, sea)
    return fr.moments(tuple(keys), speed_idx, heading_idx, sea, sig), sig
