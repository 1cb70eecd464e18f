"""Parametric roll in a following sea (issue 12): scenarios/fv2_following_parametric.toml, FV2 at
2 kn before a narrow sea of its own length, the sea 10 deg off the stern, on nonlinear roll. Ignoring
the advice, the roll grows far beyond the linear prediction (the RAO roll there is below 1 deg);
following it (the advisor forbids the parametric-roll cells about the stern), it does not. Same sea
in both runs, two seeds, 10 min each.

Measured over 15 min, seeds 1, 2, 3, 61: ignored, capsized at 885, 630, 534 and 348 s (each after
a large_roll event); followed (course 300 deg at 2 kn from t = 120 s), no large roll, no capsize.
"""

from __future__ import annotations

import pytest

from tests.conftest import REPO
from tests.support.runtime.followed_ignored import parametric_roll_runs

DURATION_S = 600.0
LINEAR_MAX_DEG = 1.0
"""The linear (RAO) roll of this case stays below 1 deg (measured 0.7 deg peak over 20 min)."""


@pytest.mark.parametrize("seed", [1, 2])
def test_parametric_roll_grows_when_the_advice_is_ignored_and_not_when_it_is_followed(seed):
    followed, f_max, i_max = parametric_roll_runs(REPO / "scenarios" / "fv2_following_parametric.toml", duration_s=DURATION_S,
                                                  seed=seed, linear_max_deg=LINEAR_MAX_DEG)
    assert followed.capsize_time_s is None and f_max < 0.5 * i_max
    assert followed.events.get("large_roll", 0) == 0
