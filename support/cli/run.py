"""``seakeep run SCENARIO``: a scenario end to end, with the feed, the recorder, the Rerun view and
the compare report (DESIGN.md CLI)."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any

from support.errors import InputError
from support.cli.feed_args import add_feed_arguments, feed_config

RECORDINGS = Path("recordings")


def register(sub: Any) -> None:
    p = sub.add_parser("run", help="run a scenario: motions, events, advice; MCAP recording, Zenoh feed, Rerun view")
    p.add_argument("scenario", type=Path, help="scenario file (TOML)")
    p.add_argument("--out", type=Path, default=None, metavar="FILE.mcap",
                   help="MCAP recording (default recordings/<scenario>_<seed>.mcap)")
    p.add_argument("--seed", type=int, default=None, help="random seed of the sea (default: the scenario's)")
    p.add_argument("--realtime", action="store_true", help="pace the run to the wall clock (the feed is on by default)")
    p.add_argument("--speed", type=float, default=1.0, metavar="X",
                   help="with --realtime: simulated seconds per wall second (default 1)")
    p.add_argument("--feed", dest="feed", action="store_true", default=None, help="publish every record on Zenoh")
    p.add_argument("--no-feed", dest="feed", action="store_false", help="do not publish on Zenoh")
    p.add_argument("--rrd", type=Path, default=None, metavar="FILE.rrd", help="also write a Rerun recording")
    p.add_argument("--compare", action="store_true",
                   help="run with the master following the advice and ignoring it, same sea; Markdown + PNG report")
    p.add_argument("--duration-s", type=float, default=None, metavar="S", help="shorten (or lengthen) the run")
    p.add_argument("--section-method", choices=("closefit", "lewis"), default="closefit",
                   help="2D section method of the strip solver (default closefit)")
    add_feed_arguments(p)
    p.set_defaults(func=cmd_run)


def _default_out(scenario_path: Path, seed: int, tag: str = "") -> Path:
    return RECORDINGS / f"{scenario_path.stem}_{seed}{tag}.mcap"


def cmd_run(args: argparse.Namespace) -> int:
    from support.files.scenario_file import load_scenario

    scenario = load_scenario(args.scenario)
    if args.seed is not None:
        if args.seed < 0:
            raise InputError("command line", "--seed", "expected a seed >= 0", args.seed)
        scenario = scenario.with_overrides(seed=args.seed)
    if args.duration_s is not None:
        if not (math.isfinite(args.duration_s) and args.duration_s > 0):
            raise InputError("command line", "--duration-s", "expected a positive duration in seconds", args.duration_s)
        scenario = scenario.with_overrides(duration_s=args.duration_s)
    if not (math.isfinite(args.speed) and args.speed > 0):
        raise InputError("command line", "--speed", "expected a positive factor", args.speed)
    feed = args.feed if args.feed is not None else bool(args.realtime)
    config = feed_config(args, "publisher") if feed else None
    out = args.out or _default_out(args.scenario, scenario.seed)
    if out.suffix.lower() != ".mcap":
        raise InputError("command line", "--out", "expected a file name ending in .mcap", str(out))
    if args.rrd is not None and args.rrd.suffix.lower() != ".rrd":
        raise InputError("command line", "--rrd", "expected a file name ending in .rrd", str(args.rrd))

    from support.files.vessel_file import unstable_upright_reason
    from support.runtime.model_cache import get_basis
    from support.runtime.run_session import run_with_sinks

    unstable = unstable_upright_reason(scenario.vessel)
    if unstable is not None:
        print(f"seakeep: warning: {unstable}; every advisory of this run is ALARM and the linear motions it "
              "simulates mean nothing", file=sys.stderr)

    basis = get_basis(scenario.vessel, scenario.vessel_path, section_method=args.section_method,
                      extra_speeds_kn=tuple(leg.speed_kn for leg in scenario.legs))
    _note_sparse_seas(scenario, basis)
    if args.compare:
        from support.runtime.compare_report import write_compare_report

        follow = scenario.with_overrides(follows_advice=True)
        ignore = scenario.with_overrides(follows_advice=False)
        out_f = out.with_name(out.stem + "_followed.mcap") if args.out else _default_out(args.scenario, scenario.seed, "_followed")
        out_i = out.with_name(out.stem + "_ignored.mcap") if args.out else _default_out(args.scenario, scenario.seed, "_ignored")
        s_f = run_with_sinks(follow, basis, out_f, config=config, realtime=args.realtime, speed=args.speed,
                             section_method=args.section_method)
        s_i = run_with_sinks(ignore, basis, out_i, config=None, realtime=False, speed=args.speed,
                             section_method=args.section_method)
        print(s_f.text())
        print(s_i.text())
        report = write_compare_report(scenario, s_f, s_i, out_f.with_name(out_f.stem.replace("_followed", "") + "_compare"))
        print(f"compare report: {report}")
        if args.rrd is not None:
            _write_rrd(out_f, args.rrd)
        return 0
    summary = run_with_sinks(scenario, basis, out, config=config, realtime=args.realtime, speed=args.speed,
                             section_method=args.section_method)
    print(summary.text())
    if args.rrd is not None:
        _write_rrd(out, args.rrd)
    return 0


def _note_sparse_seas(scenario, basis) -> None:  # noqa: ANN001
    """A note on stderr for each sea of the time line too sparse in the ship's roll band (at the first leg's speed)."""
    from sim.constants import KNOT_M_S
    from sim.strip.resonance_grid import roll_band_of_basis
    from support.runtime.runner import sea_timeline
    from support.runtime.sea_notes import sparse_roll_band_notes

    band = roll_band_of_basis(basis, scenario.legs[0].speed_kn * KNOT_M_S)
    sea = sea_timeline(scenario, float(basis.omega[-1]))
    for line in sparse_roll_band_notes(sea.components, band, [f"the sea at t = {e.t_s:g} s" for e in scenario.sea]):
        print(line, file=sys.stderr)


def _write_rrd(recording: Path, rrd: Path) -> None:
    from support.record.rerun_view import write_rrd

    result = write_rrd(recording, rrd)
    print(f"rerun: {rrd} ({result})" if result is not None else f"rerun: {rrd}")
