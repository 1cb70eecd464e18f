"""The note on a sea too sparse in the ship's roll band: the band read off a basis, the count of
components in it, and `seakeep simulate` saying so on stderr."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sim.strip.rao import StripModel
from sim.strip.rao_basis import RaoBasis
from sim.strip.resonance_grid import components_in_band, refined_grid, roll_band_of_basis, roll_resonance
from sim.waves.jonswap import Jonswap
from sim.waves.spreading import Cos2s
from sim.waves.wave_field import Discretisation, SeaTimeline
from sim.waves.wave_systems import WaveSystem
from support.files.vessel_file import load_vessel
from support.runtime.sea_notes import MIN_COMPONENTS_IN_BAND, sparse_roll_band_notes
from tests.conftest import VESSELS, run_cli

pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")


@pytest.fixture(scope="module")
def fv2_band():
    model = StripModel(load_vessel(VESSELS / "fv2.toml"))
    res = roll_resonance(model)
    grid = refined_grid(np.linspace(0.3, 1.5, 35), res)
    basis = RaoBasis.build(model, speeds_m_s=np.array([0.0]), omega=grid, heading_step_deg=30.0)
    return res, roll_band_of_basis(basis, 0.0)


def test_the_band_read_off_a_refined_basis_is_the_strip_models(fv2_band) -> None:
    # the basis at zero speed, beam seas, on the grid refined at the resonance: its peak within one
    # refined step (g) of the strip model's, its half width within 25 % (read off steps of g)
    res, band = fv2_band
    assert band is not None
    assert abs(band.omega_rad_s - res.omega_rad_s) <= res.half_width_rad_s
    assert band.half_width_rad_s == pytest.approx(res.half_width_rad_s, rel=0.25)


def _components(n_frequencies: int, spreading: Cos2s | None):
    system = WaveSystem(Jonswap(hs_m=1.0, tp_s=8.6, gamma=3.3), 0.0, spreading)
    disc = Discretisation(n_frequencies, 32 if spreading is not None else 1)
    return SeaTimeline.constant([system], seed=1, discretisation=disc).components[0]


def test_a_long_crested_sea_of_100_components_is_noted_a_short_crested_one_not(fv2_band) -> None:
    _, band = fv2_band
    sparse = _components(100, None)          # 0.02 rad/s apart: FV2's band (0.003 rad/s) holds at most one
    dense = _components(100, Cos2s(10.0))     # 3200 distinct frequencies, 0.0006 rad/s apart
    assert components_in_band(sparse.omega, band) < MIN_COMPONENTS_IN_BAND
    assert components_in_band(dense.omega, band) >= MIN_COMPONENTS_IN_BAND
    notes = sparse_roll_band_notes([sparse, dense], band, ["A", "B"])
    assert len(notes) == 1 and notes[0].startswith("seakeep: note: A has") and "half-power band" in notes[0]
    # the count the note asks for is enough: that many long-crested components do carry the band
    need = int(notes[0].rsplit("about ", 1)[1])
    assert components_in_band(_components(need, None).omega, band) >= MIN_COMPONENTS_IN_BAND
    assert sparse_roll_band_notes([sparse], None, ["A"]) == []


def test_simulate_says_so_on_stderr(tmp_path) -> None:
    args = [str(VESSELS / "fv2.toml"), "--hs", "0.5", "--tp", "8.6", "--heading", "90", "--speed-kn", "0",
            "--duration-s", "10", "--roll", "linear"]
    r = run_cli("simulate", *args, "--out", str(tmp_path / "a.csv"))
    assert r.returncode == 0, r.stderr
    assert "within the roll's half-power band" in r.stderr
    r = run_cli("simulate", *args, "--spreading-s", "10", "--out", str(tmp_path / "b.csv"))
    assert r.returncode == 0, r.stderr
    assert "half-power band" not in r.stderr
    assert math.isfinite(float(np.loadtxt(tmp_path / "b.csv", delimiter=",", skiprows=1)[:, 4].std()))
