"""One scenario run twice from the same sea, once with the master following the advice and once
ignoring it (the pair `seakeep run --compare` makes), for the tests of issue 12's scenarios."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from support.decision.advisor import Advisor
from support.files.scenario_file import load_scenario
from support.runtime.model_cache import get_basis
from support.runtime.runner import run_scenario


class MaxRoll:
    """A record sink keeping the largest |roll| of the motions records (deg)."""

    def __init__(self) -> None:
        self.max_deg = 0.0

    def record(self, kind: str, record: dict, data: bytes | None = None) -> None:
        if kind == "motions":
            self.max_deg = max(self.max_deg, abs(record["roll_deg"]))


def run_followed_and_ignored(path: str | Path, *, duration_s: float, seed: int,
                             sink: Callable[[], Any] | None = None) -> dict[bool, tuple[Any, Any]]:
    """{follows_advice: (summary, sink or None)} for the scenario at ``path`` on nonlinear roll,
    ``sink()`` making a fresh record sink for each run."""
    sc = load_scenario(path).with_overrides(duration_s=duration_s, seed=seed)
    assert sc.roll == "nonlinear"
    basis = get_basis(sc.vessel, sc.vessel_path, extra_speeds_kn=tuple(leg.speed_kn for leg in sc.legs))
    out: dict[bool, tuple[Any, Any]] = {}
    for follows in (True, False):
        s = sc.with_overrides(follows_advice=follows)
        one = sink() if sink is not None else None
        summary = run_scenario(s, basis, sinks=[one] if one is not None else [],
                               advisor=Advisor.for_scenario(s, basis), progress=False)
        out[follows] = (summary, one)
    return out


def parametric_roll_runs(path: str | Path, *, duration_s: float, seed: int,
                         linear_max_deg: float) -> tuple[Any, float, float]:
    """(followed summary, its max roll, the ignored run's max roll) (deg) of a parametric-roll scenario,
    after the checks both parametric-roll tests share: the advice was followed in one run only, and
    ignored, the roll grew past ten times the linear roll's maximum ``linear_max_deg``."""
    out = run_followed_and_ignored(path, duration_s=duration_s, seed=seed, sink=MaxRoll)
    followed, f_max = out[True][0], out[True][1].max_deg
    ignored, i_max = out[False][0], out[False][1].max_deg
    assert followed.advice_followed >= 1 and ignored.advice_followed == 0
    assert i_max > 10.0 * linear_max_deg                      # parametric roll, far above the linear roll
    return followed, f_max, i_max
