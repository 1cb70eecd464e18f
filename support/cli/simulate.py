"""``seakeep simulate``: one constant sea state, heading and speed; the time series to CSV, the events beside it.

Columns (DESIGN.md): ``t_s``, the ``motions`` fields (surge_m .. yaw_deg, then their rates
surge_m_s .. yaw_deg_s) and ``<point>.<field>`` for the six ``points`` fields of every point of the
vessel. Events go to ``FILE.events.csv`` (``t_s,kind,point,severity,severity_unit``).

``--roll nonlinear`` (the default) integrates the roll equation in time (sim.response.roll_coupling;
the roll equation read from or stored in the cache, support.runtime.roll_cache) and adds the events
large_roll, deck_edge_immersion and capsize; after a capsize the series stops at its first sample
at the capsize angle. ``--roll linear`` is the RAO roll (large_roll and deck_edge_immersion still
detected).
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
from pathlib import Path


from support.errors import InputError
from support.cli.sea_args import add_sea_arguments

BASIS_STEP_RAD_S: float = 0.025
"""Frequency step of the RAO basis up to BASIS_FINE_LIMIT (tests/sim/test_rao_basis.py validates 0.025)."""
BASIS_FINE_LIMIT_RAD_S: float = 3.0
BASIS_COARSE_STEP_RAD_S: float = 0.1
BASIS_HEADING_STEP_DEG: float = 5.0


def motion_columns() -> list[str]:
    """The ``motions`` fields: displacements (m, deg) then rates (m/s, deg/s)."""
    from sim.strip.rao import MODES
    from sim.strip.rao import ROTATIONAL
    disp = [f"{m}_{'deg' if ROTATIONAL[j] else 'm'}" for j, m in enumerate(MODES)]
    rate = [f"{m}_{'deg_s' if ROTATIONAL[j] else 'm_s'}" for j, m in enumerate(MODES)]
    return disp + rate


def basis_omega(omega_min: float, omega_max: float) -> np.ndarray:
    """Frequencies of the RAO basis covering [omega_min, omega_max] (rad/s)."""
    import numpy as np
    lo = max(0.05, omega_min - BASIS_STEP_RAD_S)
    fine_hi = min(max(omega_max, lo + 2 * BASIS_STEP_RAD_S), BASIS_FINE_LIMIT_RAD_S)
    fine = np.arange(lo, fine_hi + BASIS_STEP_RAD_S, BASIS_STEP_RAD_S)
    if omega_max > fine[-1]:
        coarse = np.arange(fine[-1] + BASIS_COARSE_STEP_RAD_S, omega_max + 2 * BASIS_COARSE_STEP_RAD_S,
                           BASIS_COARSE_STEP_RAD_S)
        fine = np.concatenate((fine, coarse))
    return fine


def _positive(value: float, field: str, what: str) -> float:
    if not (math.isfinite(value) and value > 0.0):
        raise InputError("command line", field, f"expected {what}", value)
    return value


NYQUIST_FRACTION: float = 0.9
"""Encounter frequencies are kept below this fraction of the Nyquist limit pi / dt."""
MAX_CUT_VARIANCE_FRACTION: float = 0.05
"""A time step that would drop more than this share of the wave variance is refused."""


def _sea_within_nyquist(systems, args: argparse.Namespace, disc, dt: float, speed: float, g: float):  # noqa: ANN001
    """The sea, its wave frequencies cut where |w_e| would pass 0.9 pi/dt (or at --omega-max); the cut
    and the share of the wave variance it drops are said on stderr; more than 5 % dropped is refused."""
    import sys
    from dataclasses import replace

    import numpy as np

    from sim.waves.encounter import check_time_step
    from sim.waves.encounter import nyquist_wave_frequency_cut
    from sim.waves.wave_field import SeaTimeline

    def build(d):  # noqa: ANN001
        try:
            return SeaTimeline.constant(systems, seed=args.seed, discretisation=d, g=g)
        except ValueError as exc:
            raise InputError("command line", "--hs/--tp" if args.omega_max is None else "--omega-max", str(exc)) from None

    full = build(disc)
    c = full.components[0]
    beta = c.direction_rad - math.pi / 2.0
    limit = NYQUIST_FRACTION * math.pi / dt
    if args.omega_max is not None:
        if not (math.isfinite(args.omega_max) and args.omega_max > 0.0):
            raise InputError("command line", "--omega-max", "expected a positive frequency in rad/s", args.omega_max)
        cut = args.omega_max if args.omega_max < float(c.omega.max()) else None
    else:
        cut = nyquist_wave_frequency_cut(speed, beta, limit, float(c.omega.max()) * 1.000001, g)
    if cut is None:
        sea = full
    else:
        lost = float(np.sum(c.variance_m2[c.omega >= cut]) / np.sum(c.variance_m2))
        why = ("at --omega-max" if args.omega_max is not None else
               f"where |w_e| would pass 0.9 pi/dt = {limit:.2f} rad/s at dt {dt:g} s")
        if lost > MAX_CUT_VARIANCE_FRACTION and args.omega_max is None:
            raise InputError("command line", "--dt", f"time step {dt:g} s too coarse: cutting the waves above "
                             f"{cut:.3f} rad/s ({why}) would drop {100 * lost:.1f} % of the wave variance (more than "
                             f"{100 * MAX_CUT_VARIANCE_FRACTION:g} %); use a smaller --dt or set --omega-max", dt)
        print(f"seakeep: note: wave frequencies above {cut:.3f} rad/s cut ({why}): {100 * lost:.2f} % of the "
              "wave variance dropped", file=sys.stderr)
        sea = build(replace(disc, omega_max_rad_s=cut))
    c = sea.components[0]
    try:
        check_time_step(dt, c.omega - c.wavenumber * speed * np.cos(c.direction_rad - math.pi / 2.0))
    except ValueError as exc:
        raise InputError("command line", "--dt" if args.omega_max is None else "--omega-max", str(exc)) from None
    return sea


def _cmd_simulate(args: argparse.Namespace) -> int:
    from sim.constants import KNOT_M_S
    from sim.response.point_kinematics import POINT_QUANTITIES
    from sim.strip.rao import ROTATIONAL
    from support.cli.sea_args import sea_from_args
    import numpy as np
    from sim.response.events import EventDetectors
    from sim.response.motion_engine import MotionEngine
    from sim.strip.rao import StripModel
    from sim.strip.rao_basis import RaoBasis
    from sim.waves.wave_field import Discretisation
    from support.files.vessel_file import load_vessel, require_stable_upright

    duration = _positive(args.duration_s, "--duration-s", "a positive duration in seconds")
    dt = _positive(args.dt, "--dt", "a positive time step in seconds")
    if not (math.isfinite(args.speed_kn) and args.speed_kn >= 0.0):
        raise InputError("command line", "--speed-kn", "expected a speed >= 0 knots", args.speed_kn)
    if not math.isfinite(args.heading):
        raise InputError("command line", "--heading", "expected a wave heading in degrees (180 = head seas)",
                         args.heading)
    if args.seed < 0:
        raise InputError("command line", "--seed", "expected an integer >= 0", args.seed)
    if duration / dt > 5e7:
        raise InputError("command line", "--duration-s", "expected at most 5e7 time steps (duration / dt)",
                         duration)
    try:
        disc = Discretisation(args.frequencies, args.directions)
    except ValueError as exc:
        raise InputError("command line", "--frequencies/--directions", str(exc)) from None
    vessel = load_vessel(args.vessel)
    require_stable_upright(vessel, args.vessel)
    # the engine works in the earth frame: ship on course 0 (x axis north), waves travelling at
    # beta relative to it, i.e. at theta = pi/2 + beta counter-clockwise from east
    theta = math.radians(90.0 + args.heading)
    systems = sea_from_args(args, theta)
    speed = args.speed_kn * KNOT_M_S
    sea = _sea_within_nyquist(systems, args, disc, dt, speed, vessel.gravity_m_s2)
    comps = sea.components[0]
    model = StripModel(vessel, section_method=args.method)
    from sim.strip.resonance_grid import refined_grid_for, roll_band_of_basis
    from support.runtime.sea_notes import sparse_roll_band_notes

    grid = refined_grid_for(model, basis_omega(float(comps.omega.min()), float(comps.omega.max())))
    basis = RaoBasis.build(model, speeds_m_s=np.array([speed]), omega=grid, heading_step_deg=BASIS_HEADING_STEP_DEG)

    for line in sparse_roll_band_notes(sea.components, roll_band_of_basis(basis, speed), ["the sea"]):
        print(line, file=sys.stderr)
    roll_mode, roll_model = _roll_model(args, vessel, basis)
    engine = MotionEngine(basis, sea, points=vessel.points, dt_s=dt, course_deg=0.0, speed_m_s=speed,
                          roll=roll_mode, nonlinear_roll=roll_model)
    detectors = EventDetectors.for_vessel(vessel)
    from support.runtime.roll_run import RollWatch
    roll_watch = RollWatch(vessel, engine)
    n_total = int(math.floor(duration / dt + 1e-9)) + 1
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    events_path = out.with_name(out.stem + ".events.csv") if out.suffix == ".csv" else out.with_name(out.name + ".events.csv")
    header = ["t_s"] + motion_columns() + [f"{p.name}.{q}" for p in vessel.points for q in POINT_QUANTITIES]
    scale = np.array([180.0 / math.pi if ROTATIONAL[j] else 1.0 for j in range(6)] * 2)
    events = []
    n_events = 0
    with out.open("w", newline="") as f, events_path.open("w", newline="") as fe:
        f.write(",".join(header) + "\n")
        ew = csv.writer(fe)
        ew.writerow(("t_s", "kind", "point", "severity", "severity_unit"))
        done = rows = 0
        while done < n_total:
            blk = roll_watch.cut(engine.run(min(8192, n_total - done)))
            done += len(blk)
            rows += len(blk)
            cols = [blk.t_s[:, None], blk.values[:, 0:12] * scale[None, :], blk.values[:, 19:]]
            np.savetxt(f, np.hstack(cols), fmt="%.6g", delimiter=",")
            events = detectors.update(blk) + roll_watch.update(blk)
            if roll_watch.capsized:
                done = n_total                              # the motions stop at the capsize
            if done >= n_total:
                events += detectors.finish() + roll_watch.finish()
            events.sort(key=lambda e: e.t_s)
            for e in events:
                ew.writerow((f"{e.t_s:.3f}", e.kind, e.point, f"{e.severity:.4g}", e.severity_unit))
            n_events += len(events)
    print(f"{out}: {rows} steps of {dt:g} s, {len(header)} columns, {roll_mode} roll; {events_path}: "
          f"{n_events} events")
    if roll_watch.capsize_time_s is not None:
        print(f"CAPSIZED at t = {roll_watch.capsize_time_s:.1f} s: the series stops there")
    return 0


def _roll_model(args: argparse.Namespace, vessel, basis):  # noqa: ANN001, ANN202
    """(mode, NonlinearRoll or None) for --roll."""
    if args.roll == "linear":
        return "linear", None
    from support.runtime.roll_cache import get_nonlinear_roll

    return "nonlinear", get_nonlinear_roll(vessel, Path(args.vessel), basis, section_method=args.method)


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add ``simulate`` to the ``seakeep`` command line."""
    p = subparsers.add_parser("simulate", help="time series of motions and events in one sea state (CSV)")
    p.add_argument("vessel", type=Path, help="vessel file (TOML)")
    add_sea_arguments(p)
    p.add_argument("--heading", type=float, required=True, metavar="DEG",
                   help="wave heading beta in deg (180 head seas, 90 beam seas from starboard, 0 following)")
    p.add_argument("--speed-kn", type=float, required=True, metavar="KN", help="ship speed (knots)")
    p.add_argument("--duration-s", type=float, required=True, metavar="S", help="simulated time (s)")
    p.add_argument("--dt", type=float, default=0.1, metavar="S", help="time step (s, default 0.1)")
    p.add_argument("--seed", type=int, default=1, metavar="N", help="seed of the random phases (default 1)")
    p.add_argument("--frequencies", type=int, default=100, metavar="N", help="wave frequencies (default 100)")
    p.add_argument("--directions", type=int, default=32, metavar="N",
                   help="wave directions of a short-crested sea (default 32)")
    p.add_argument("--method", choices=("closefit", "lewis"), default="closefit", help="2D section method")
    p.add_argument("--omega-max", type=float, default=None, metavar="RAD_S",
                   help="cut the sea's wave frequencies here (rad/s); default: where |w_e| would pass 0.9 pi/dt")
    p.add_argument("--roll", choices=("nonlinear", "linear"), default="nonlinear",
                   help="roll integrated in time with GZ in waves (default) or the linear RAO roll")
    p.add_argument("--out", type=Path, required=True, metavar="FILE.csv", help="CSV of the time series")
    p.set_defaults(func=_cmd_simulate)
