"""Benchmark (issues 3 and 10): the full RAO table of FV2 on one core, as a function and as the command.

41 stations (its default), 60 frequencies 0.2 to 2.5 rad/s, 13 headings 0-180 deg, speeds 0, 4, 8,
12 kn, all six modes, Ikeda damping. Prints, as medians over the repeats with their range, wall
AND CPU time (the machine is shared: CPU seconds are the figures to compare with the goals):

* the function: the strip model (its section database over the table's encounter frequencies,
  built once) and the table, close-fit (and Lewis with ``--lewis``), on one core (the distinct
  sections solved in one thread); goal < 1 s; then with the sections in SECTION_THREADS threads,
  the default (wall time);
* the command a user waits for, start-up included: ``seakeep rao scenarios/vessels/fv2.toml
  --speeds-kn 0,4,8,12 --headings 0:180:15 --omega <the 60 frequencies>`` (run as
  ``python -m support.cli``, the console script's code path), goal < 1.5 s; ``seakeep --version``,
  goal < 0.3 s, beside the bare interpreter start-up (``python -c pass``) for scale; the command
  both as this environment runs it (PYTHONDONTWRITEBYTECODE set: every module compiled at each
  start) and with Python's default bytecode caching, as a user's install runs it;
* the load average of the machine before and after each part.

Each measurement runs in a fresh interpreter (``--child``), so that ``--base DIR`` can time another
checkout (e.g. the code before a change, from ``git archive``) in the same run, alternating with
this one run by run: before and after under the same load.

Run by hand:
    OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 python tests/benchmarks/bench_rao_table.py [--repeats N] [--base DIR] [--lewis]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
ROOT = Path(__file__).resolve().parents[2]
OMEGA_TEXT = ",".join(f"{0.2 + i * (2.3 / 59):.6g}" for i in range(60))   # np.linspace(0.2, 2.5, 60)
SPEEDS_KN = "0,4,8,12"


def child(method: str) -> None:
    """In a fresh interpreter at the checkout on sys.path: time the model and the table once after
    two warm-up builds, on one core and then threaded, print JSON."""
    import numpy as np

    from sim.constants import KNOT_M_S
    from sim.strip.rao import StripModel
    from support.files.vessel_file import load_vessel

    vessel = load_vessel(Path.cwd() / "scenarios" / "vessels" / "fv2.toml")
    w = np.linspace(0.2, 2.5, 60)
    b = np.radians(np.arange(0.0, 181.0, 15.0))
    u = np.array([float(s) for s in SPEEDS_KN.split(",")]) * KNOT_M_S
    import sim.strip.section_database as section_database

    for _ in range(2):      # warm-up: imports, the Taylor table of E1, the allocator (a first timed build ran 15 % slower)
        StripModel.for_table(vessel, w, b, u, section_method=method)
    default_threads = getattr(section_database, "SECTION_THREADS", 1)
    out: dict[str, float | int] = {}
    # on one core (the goal's measure), then with the sections solved in threads (the default, if any)
    for tag, threads in (("", 1), ("threaded_", default_threads)):
        if hasattr(section_database, "SECTION_THREADS"):
            section_database.SECTION_THREADS = threads
        t0, c0 = time.perf_counter(), time.process_time()
        model = StripModel.for_table(vessel, w, b, u, section_method=method)
        t1, c1 = time.perf_counter(), time.process_time()
        table = model.rao_table(w, b, u)
        t2, c2 = time.perf_counter(), time.process_time()
        out |= {f"{tag}model_wall": t1 - t0, f"{tag}model_cpu": c1 - c0, f"{tag}table_wall": t2 - t1,
                f"{tag}table_cpu": c2 - c1}
    print(json.dumps(out | {"grid": int(model.database.omega_grid.size), "cells": int(table.omega_e.size),
                            "stations": len(vessel.hull.sections), "threads": int(default_threads)}))


def _run(cmd: list[str], cwd: Path, pycache: Path | None = None) -> tuple[float, float, str]:
    """(wall s, CPU s of the child: user + system, stdout) of a command; raises if it fails.

    pycache: with Python's default of caching compiled modules, as a user's install runs, where
    this machine's environment sets PYTHONDONTWRITEBYTECODE; the caches kept in that folder
    (PYTHONPYCACHEPREFIX), so that the runs without them compile every module as before."""
    env = {**os.environ, "PYTHONPATH": str(cwd)}
    if pycache is not None:
        env.pop("PYTHONDONTWRITEBYTECODE", None)
        env["PYTHONPYCACHEPREFIX"] = str(pycache)
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    out = subprocess.run(cmd, cwd=cwd, check=True, capture_output=True, text=True, env=env).stdout
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime), out


def _med(values: list[float]) -> str:
    v = sorted(values)
    return f"{v[len(v) // 2]:.3f} [{v[0]:.3f}, {v[-1]:.3f}]"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--base", type=Path, help="another checkout to time alternately (e.g. the code before)")
    ap.add_argument("--lewis", action="store_true", help="time the Lewis sections too")
    ap.add_argument("--child", choices=("closefit", "lewis"), help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        child(args.child)
        return
    roots = {"this": ROOT} | ({"base": args.base.resolve()} if args.base else {})
    me = str(Path(__file__).resolve())
    methods = ("closefit", "lewis") if args.lewis else ("closefit",)
    res: dict[tuple[str, str], list] = {}
    loads = [os.getloadavg()[0]]
    with tempfile.TemporaryDirectory() as tmp:
        rao = ["rao", "scenarios/vessels/fv2.toml", "--speeds-kn", SPEEDS_KN, "--headings", "0:180:15",
               "--omega", OMEGA_TEXT, "--out", str(Path(tmp) / "fv2_rao.csv")]
        caches = {name: Path(tmp) / f"pycache_{name}" for name in roots}
        for name, root in roots.items():               # the bytecode caches of both, written once
            _run([sys.executable, "-m", "support.cli", *rao], root, caches[name])
        for _ in range(args.repeats):
            for name, root in roots.items():           # alternate: the same load for both
                for m in methods:
                    res.setdefault((name, m), []).append(json.loads(_run([sys.executable, me, "--child", m], root)[2]))
                res.setdefault((name, "rao"), []).append(_run([sys.executable, "-m", "support.cli", *rao], root)[:2])
                res.setdefault((name, "rao_pyc"), []).append(
                    _run([sys.executable, "-m", "support.cli", *rao], root, caches[name])[:2])
                res.setdefault((name, "version"), []).append(
                    _run([sys.executable, "-m", "support.cli", "--version"], root)[:2])
            res.setdefault(("", "pass"), []).append(_run([sys.executable, "-c", "pass"], ROOT)[:2])
            loads.append(os.getloadavg()[0])
    for name in roots:
        tag = f"[{name}: {roots[name]}]"
        for m in methods:
            r = res[(name, m)]
            tot_w = [x["model_wall"] + x["table_wall"] for x in r]
            tot_c = [x["model_cpu"] + x["table_cpu"] for x in r]
            print(f"{tag} {m} FV2 table ({r[0]['stations']} stations x {r[0]['grid']} encounter frequencies, "
                  f"{r[0]['cells']} cells): model CPU {_med([x['model_cpu'] for x in r])} s, table CPU "
                  f"{_med([x['table_cpu'] for x in r])} s; total CPU {_med(tot_c)} s, wall {_med(tot_w)} s (goal 1 s)")
            if "threaded_model_wall" in r[0]:
                th_w = [x["threaded_model_wall"] + x["threaded_table_wall"] for x in r]
                th_c = [x["threaded_model_cpu"] + x["threaded_table_cpu"] for x in r]
                print(f"{tag} {m} the same with the sections solved in {r[0]['threads']} threads (the default): "
                      f"model wall {_med([x['threaded_model_wall'] for x in r])} s; total wall {_med(th_w)} s, "
                      f"CPU {_med(th_c)} s")
        for key, label, goal in (("rao", "command `seakeep rao` FV2 table (start-up, CSV, report)", 1.5),
                                 ("rao_pyc", "the same with bytecode caching (Python's default)", 1.5),
                                 ("version", "command `seakeep --version`", 0.3)):
            r = res[(name, key)]
            print(f"{tag} {label}: CPU {_med([c for _, c in r])} s, wall {_med([w for w, _ in r])} s (goal {goal} s)")
    r = res[("", "pass")]
    print(f"`python -c pass`: CPU {_med([c for _, c in r])} s, wall {_med([w for w, _ in r])} s")
    print(f"load average (1 min) {min(loads):.2f}-{max(loads):.2f} over the run ({os.cpu_count()} cores); "
          f"{args.repeats} runs each, medians [min, max]")


if __name__ == "__main__":
    main()
