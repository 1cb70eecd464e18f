"""Building, and caching, a vessel's strip model and RAO basis.

Solving the RAO basis of a fishing vessel on the advisor's grid (speeds every knot up to the
service speed, headings every 5 deg, 96 frequencies refined at the roll resonance) takes several seconds; the runner, the
advisor and the tests need the same basis many times. It is kept in memory for the process and on
disk (``$SEAKEEP_CACHE`` or ``$XDG_CACHE_HOME/seakeep`` or ``~/.cache/seakeep``) in an ``.npz``
whose name is a hash of everything it depends on: the vessel file's bytes, the grid, the section
method and the source code of the solver (so a changed solver never reads a stale basis).
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from dataclasses import fields
from pathlib import Path
from typing import Any

import numpy as np

from sim.constants import KNOT_M_S
from sim.strip.rao import StripModel
from sim.strip.rao_basis import RaoBasis
from sim.strip.resonance_grid import refined_grid_for
from sim.hull.vessel import Vessel

SOLVER_SOURCES = ("sim/strip", "sim/sections", "sim/roll_damping", "sim/hull")
DEFAULT_OMEGA = np.linspace(0.15, 3.5, 96)
"""Wave frequencies of the basis (rad/s): covers FV1's spectra down to Tp 3 s and up to Tp 30 s. The
basis itself is on this grid refined at the vessel's zero-speed roll resonance
(:func:`sim.strip.resonance_grid.refined_grid`), so that the advisor's sums over frequencies keep a
lightly damped roll peak (FV2: 96 -> 115 frequencies)."""
HEADING_STEP_DEG = 5.0

_MEMORY: dict[str, tuple[StripModel | None, RaoBasis]] = {}


def cache_dir() -> Path:
    env = os.environ.get("SEAKEEP_CACHE")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME")
    return (Path(base) if base else Path.home() / ".cache") / "seakeep"


def hash_sources(h: Any, sources: tuple[str, ...]) -> Any:
    """Feed ``h`` the names and bytes of the package's source files (Python and C) under ``sources``
    (paths from the repository root, folders or files): a cache keyed on it misses when that code changes."""
    root = Path(__file__).resolve().parents[2]
    for rel in sources:
        p = root / rel
        for f in (sorted([*p.rglob("*.py"), *p.rglob("*.c")]) if p.is_dir() else [p]):   # the compiled kernel's source too
            h.update(f.name.encode())
            h.update(f.read_bytes())
    return h


def _solver_hash() -> str:
    return hash_sources(hashlib.sha256(), SOLVER_SOURCES).hexdigest()[:16]


def speed_grid_m_s(vessel: Vessel, extra_kn: tuple[float, ...] = ()) -> np.ndarray:
    """Every knot from 0 to the service speed, plus any other speeds asked for (m/s)."""
    top = vessel.service_speed_m_s / KNOT_M_S
    kn = set(np.arange(0.0, np.floor(top + 1e-9) + 1.0, 1.0).tolist()) | {round(top, 6)} | {round(v, 6) for v in extra_kn}
    return np.array(sorted(kn)) * KNOT_M_S


def get_basis(vessel: Vessel, vessel_file: Path | None, *, section_method: str = "closefit",
              extra_speeds_kn: tuple[float, ...] = (), omega: np.ndarray = DEFAULT_OMEGA,
              use_disk: bool = True, refine_roll_resonance: bool = True) -> RaoBasis:
    """The vessel's RAO basis on the advisor's grid, from memory, disk, or solved now.

    ``omega`` (rad/s) is refined at the zero-speed roll resonance unless ``refine_roll_resonance``
    is False; the basis's own ``omega`` is the grid it was solved on."""
    speeds = speed_grid_m_s(vessel, extra_speeds_kn)
    h = hashlib.sha256()
    h.update((vessel_file.read_bytes() if vessel_file is not None else repr(vessel).encode()))
    h.update(speeds.tobytes())
    h.update(np.asarray(omega, dtype=float).tobytes())
    h.update(f"{section_method}|{HEADING_STEP_DEG}|{_solver_hash()}|refined={refine_roll_resonance}".encode())
    key = h.hexdigest()[:24]
    if key in _MEMORY:
        return _MEMORY[key][1]
    path = cache_dir() / f"basis_{vessel.name}_{key}.npz"
    basis = None
    if use_disk and path.is_file():
        try:
            with np.load(path) as z:
                basis = RaoBasis(**{f.name: (z[f.name] if z[f.name].ndim else z[f.name].item()) for f in fields(RaoBasis)})
        except (OSError, KeyError, ValueError):
            basis = None
    if basis is None:
        model = StripModel(vessel, section_method=section_method)
        grid = refined_grid_for(model, omega) if refine_roll_resonance else np.asarray(omega, dtype=float)
        basis = RaoBasis.build(model, speeds_m_s=speeds, omega=grid, heading_step_deg=HEADING_STEP_DEG)
        if use_disk:
            try:
                path.parent.mkdir(parents=True, exist_ok=True)
                with tempfile.NamedTemporaryFile(dir=path.parent, suffix=".npz", delete=False) as f:
                    np.savez(f, **{fl.name: getattr(basis, fl.name) for fl in fields(RaoBasis)})
                os.replace(f.name, path)
            except OSError:
                pass  # a read-only home is no reason to fail: the basis is simply not cached
    _MEMORY[key] = (None, basis)
    return basis
