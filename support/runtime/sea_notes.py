"""Notes for the user on a sea that cannot carry the ship's roll resonance (stderr lines of run and simulate)."""

from __future__ import annotations

import math
from typing import Sequence

from sim.strip.resonance_grid import RollResonance, components_in_band
from sim.waves.wave_field import WaveComponents

MIN_COMPONENTS_IN_BAND: int = 3
"""Fewer wave components than this within the roll's half-power band, and one or two of them decide
the roll of a lightly damped ship (FV2 in a long-crested sea of 100-200 components: 2.7-5.6 deg RMS
over seeds where the resolved value is 6.4 deg)."""


def sparse_roll_band_notes(components: Sequence[WaveComponents], band: RollResonance | None,
                           labels: Sequence[str]) -> list[str]:
    """One note per sea whose components are too few in the band (empty when the band is None)."""
    if band is None:
        return []
    notes = []
    for comps, label in zip(components, labels):
        n = components_in_band(comps.omega, band)
        if n >= MIN_COMPONENTS_IN_BAND:
            continue
        span = float(comps.omega.max() - comps.omega.min())
        # twice the minimum on average: one component per bin, so at least 2 MIN - 1 fall in the band
        need = int(math.ceil(2 * MIN_COMPONENTS_IN_BAND * span / (2.0 * band.half_width_rad_s) / 100.0)) * 100
        notes.append(
            f"seakeep: note: {label} has {n} wave component{'s' if n != 1 else ''} within the roll's half-power band "
            f"({band.omega_rad_s:.4f} +- {band.half_width_rad_s:.4f} rad/s): so lightly damped a roll is decided by "
            f"one or two components and differs from seed to seed; give the sea a spreading (short-crested) or "
            f"raise [waves] frequencies (--frequencies) to about {need}")
    return notes

