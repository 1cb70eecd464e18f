"""Parametric roll in head seas (issue 12): scenarios/fv4_head_seas_ship_length.toml, FV4 (passes the
IS Code) at 3 kn into a narrow, long-crested head sea of its own length (Hs 3 m, Tp 5.4 s, gamma 7)
with a low beam wind sea, on nonlinear roll. There the encounter frequency (1.38 rad/s) is twice the
roll frequency in the wave (0.70 rad/s from the mean GM) and the GM swings between crest and trough
far beyond the Mathieu threshold (h = 0.53 against 4 zeta = 0.10). Ignoring the advice, the roll
grows far beyond the linear prediction; following it (the advisor sends the ship to 10 kn head on,
off the resonance), it does not. Same sea in both runs, two seeds, 10 min each.

Measured over 10 min, seeds 1-4: ignored, roll peaks 24.4, 23.1, 28.6, 23.9 deg; followed, 1.0, 1.1,
4.5, 2.0 deg; no capsize either way. Over 15 min, ignored, seed 5 23.4 deg, seeds 6 and 41 6.7 and
9.2 deg (the growth waits for a group of high waves; still far above the linear roll).
"""

from __future__ import annotations

import pytest

from tests.conftest import REPO
from tests.support.runtime.followed_ignored import parametric_roll_runs

DURATION_S = 600.0
LINEAR_MAX_DEG = 1.0
"""The linear (RAO) roll of this case, ignoring the advice, stays below 1 deg
(measured 0.4-0.6 deg peak over 10 min, seeds 1-4, roll = "linear")."""


@pytest.mark.parametrize("seed", [1, 2])
def test_parametric_roll_grows_in_head_seas_when_the_advice_is_ignored_and_not_when_it_is_followed(seed):
    followed, f_max, i_max = parametric_roll_runs(REPO / "scenarios" / "fv4_head_seas_ship_length.toml", duration_s=DURATION_S,
                                                  seed=seed, linear_max_deg=LINEAR_MAX_DEG)
    assert followed.capsize_time_s is None and f_max < 0.25 * i_max
    assert followed.events.get("large_roll", 0) == 0 and followed.events.get("deck_edge_immersion", 0) == 0
