"""Benchmark (issue 10): seakeep's close-fit strip theory against Capytaine on the same Wigley hull.

Wigley hull y = (B/2)(1 - (2x/L)^2)(1 - (z/T)^2), L 100 m, B 10 m, T 6.25 m.

* Capytaine 3 (a 3D panel code, NOT a dependency of seakeep: ``python -m pip install capytaine``
  to run this part): about 3000 quadrilateral panels with the interior lid (irregular frequencies
  removed), 6 radiation and 3 diffraction problems (headings 0, 90, 180 deg) at one frequency. The
  body, the mesh and the solver (its Green-function tables) are built once, outside the timing.
* seakeep: the strip model of the same hull (41 stations, the close-fit section database over the
  table's encounter frequencies) and the RAO table of 60 frequencies, 0.3 to 1.5 rad/s, x the same
  3 headings at zero speed; the cost per frequency is the whole, model build included, over 60.

Both on one core (OpenMP and OpenBLAS threads 1), measured alternately in one run; prints the
medians of the wall and CPU times, their spread, the load average and the ratio per frequency.

Run by hand: python tests/benchmarks/bench_capytaine.py [repeats, default 3]
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from sim.strip.rao import StripModel  # noqa: E402
from support.files.vessel_file import load_vessel  # noqa: E402

L_M, B_M, T_M = 100.0, 10.0, 6.25
OMEGA = np.linspace(0.3, 1.5, 60)          # rad/s, lambda / L from 0.27 to 6.8
HEADINGS_DEG = (0.0, 90.0, 180.0)
CAPYTAINE_OMEGA = 0.8                      # rad/s, lambda = 96 m, about L
CAPYTAINE_PANELS = (64, 21)                # along the length, down the draught, per side: 2978 with the lid


def wigley_vessel():
    """scenarios/vessels/wigley.toml (Journee's model III) at L 100 m, B 10 m, T 6.25 m, sea water."""
    text = (ROOT / "scenarios" / "vessels" / "wigley.toml").read_text()
    for old, new in (("lpp_m = 3.0", "lpp_m = 100.0"), ("beam_m = 0.3", "beam_m = 10.0"),
                     ("draught_m = 0.1875", "draught_m = 6.25"), ("depth_m = 0.30", "depth_m = 10.0"),
                     ("kg_m = 0.10", "kg_m = 3.33"), ("x_m = 1.5", "x_m = 50.0"), ("z_m = 0.1", "z_m = 3.3"),
                     ("water_density_t_m3 = 1.000", "water_density_t_m3 = 1.025")):
        if old not in text:
            raise RuntimeError(f"wigley.toml changed: {old!r} not found")
        text = text.replace(old, new)
    path = Path(tempfile.mkdtemp()) / "wigley_100m.toml"
    path.write_text(text)
    return load_vessel(path)


def seakeep_once(vessel) -> tuple[float, float]:
    """(wall, cpu) seconds of the model build and the 60 x 3 RAO table."""
    t0, c0 = time.perf_counter(), time.process_time()
    b = np.radians(HEADINGS_DEG)
    model = StripModel.for_table(vessel, OMEGA, b, np.zeros(1))
    table = model.rao_table(OMEGA, b, np.zeros(1))
    if not np.all(np.isfinite(table.rao)):
        raise RuntimeError("seakeep returned non-finite RAOs")
    return time.perf_counter() - t0, time.process_time() - c0


def capytaine_setup():
    """(capytaine, body, solver) for the Wigley hull with its lid, or None when capytaine is absent."""
    try:
        import logging

        import capytaine as cpt
    except ImportError:
        return None
    logging.getLogger("capytaine").setLevel(logging.ERROR)   # curved quads are "non-coplanar"
    nx, nz = CAPYTAINE_PANELS
    x = np.linspace(-0.5 * L_M, 0.5 * L_M, nx + 1)
    z = np.linspace(-T_M, 0.0, nz + 1)
    xx, zz = np.meshgrid(x, z, indexing="ij")
    yy = 0.5 * B_M * (1.0 - (2.0 * xx / L_M) ** 2) * (1.0 - (zz / T_M) ** 2)
    port = np.stack((xx, yy, zz), axis=-1).reshape(-1, 3)
    idx = np.arange(port.shape[0]).reshape(nx + 1, nz + 1)
    quads = np.stack((idx[:-1, :-1], idx[:-1, 1:], idx[1:, 1:], idx[1:, :-1]), axis=-1).reshape(-1, 4)
    # port quads with normals out of the hull (+y), starboard their mirror images, reversed
    vertices = np.concatenate((port, port * np.array([1.0, -1.0, 1.0])))
    faces = np.concatenate((quads, quads[:, ::-1] + port.shape[0]))
    mesh = cpt.Mesh(vertices, faces, name="wigley")
    lid = mesh.generate_lid()
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)),
                            center_of_mass=(0.0, 0.0, 0.0), name="wigley")
    return cpt, body, cpt.BEMSolver(), mesh.nb_faces + lid.nb_faces


def capytaine_once(cpt, body, solver, omega: float) -> tuple[float, float]:
    """(wall, cpu) seconds of 6 radiation + 3 diffraction problems at one frequency."""
    t0, c0 = time.perf_counter(), time.process_time()
    problems = [cpt.RadiationProblem(body=body, omega=omega, radiating_dof=dof, rho=1025.0) for dof in body.dofs]
    problems += [cpt.DiffractionProblem(body=body, omega=omega, wave_direction=np.radians(b), rho=1025.0)
                 for b in HEADINGS_DEG]
    results = solver.solve_all(problems, progress_bar=False)
    if len(results) != 9:
        raise RuntimeError("capytaine did not solve the 9 problems")
    return time.perf_counter() - t0, time.process_time() - c0


def main() -> None:
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    vessel = wigley_vessel()
    seakeep_once(vessel)                     # warm-up: imports, the Taylor table of E1
    capy = capytaine_setup()
    if capy is None:
        print("capytaine is not installed (it is not a seakeep dependency): python -m pip install capytaine")
    load0 = os.getloadavg()
    sk, cp = [], []
    for i in range(repeats):
        sk.append(seakeep_once(vessel))
        if capy is not None:
            cp.append(capytaine_once(*capy[:3], CAPYTAINE_OMEGA + 0.01 * i))   # no cached matrices
    load1 = os.getloadavg()
    n = OMEGA.size
    sk_w, sk_c = (np.array([s[k] for s in sk]) for k in (0, 1))
    print(f"load average {load0[0]:.2f} before, {load1[0]:.2f} after ({os.cpu_count()} cores); {repeats} runs each")
    print(f"seakeep   model + table ({len(vessel.hull.sections)} stations, {n} freq x {len(HEADINGS_DEG)} headings): "
          f"wall median {np.median(sk_w):.3f} s [{sk_w.min():.3f}, {sk_w.max():.3f}], cpu {np.median(sk_c):.3f} s; "
          f"per frequency wall {1e3 * np.median(sk_w) / n:.2f} ms, cpu {1e3 * np.median(sk_c) / n:.2f} ms")
    if capy is not None:
        cp_w, cp_c = (np.array([c[k] for c in cp]) for k in (0, 1))
        print(f"capytaine {capy[3]} panels with lid, 6 radiation + 3 diffraction problems per frequency: "
              f"wall median {np.median(cp_w):.2f} s [{cp_w.min():.2f}, {cp_w.max():.2f}], cpu {np.median(cp_c):.2f} s")
        print(f"ratio per frequency: wall {np.median(cp_w) / (np.median(sk_w) / n):.0f}, "
              f"cpu {np.median(cp_c) / (np.median(sk_c) / n):.0f} (goal >= 300)")


if __name__ == "__main__":
    main()
