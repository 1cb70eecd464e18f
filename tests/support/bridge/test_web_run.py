"""The web bridge display in a real headless Chromium, during a real ``seakeep run --realtime``
on loopback (issue 14): the page shows the status, course and speed of the latest advisory
within 3 s of its publication and follows the next one; killing the run shows FEED LOST within
6 s; a new run clears it. A screenshot is checked for being non-blank, in both themes."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

from support.feed.zenoh_config import peer_config
from support.feed.zenoh_subscriber import FeedSubscriber
from tests.conftest import REPO
from tests.support.bridge.conftest import (Proc, page_feed_changes, page_text, wait_update, save_screenshot, screenshot_stats, shows_advisory,
                                           start_bridge, wait_page)
from tests.support.conftest import free_port, warm_models

SHOW_WITHIN_S = 3.0
LOST_WITHIN_S = 6.0
SPEED = 4.0
"""Simulated seconds per wall second: an advisory every 5 simulated s is one every 1.25 s."""


def _scenario(path: Path) -> Path:
    """FV1 in beam seas, changing course and speed every 5 s so that successive advisories differ."""
    legs = "\n".join(f"[[leg]]\nt_s = {t}\ncourse_deg = {c}\nspeed_kn = {u}\n"
                     for t, c, u in ((0, 0, 3), (1, 60, 5), (6, 150, 7), (11, 240, 4), (16, 330, 6), (21, 30, 2),
                                     (26, 120, 5), (31, 210, 7), (36, 300, 3)))
    path.write_text(f"""name = "FV1 web display test"
vessel = "{REPO / 'scenarios' / 'vessels' / 'fv1.toml'}"
duration_s = 600
seed = 7
rate_hz = 10
criteria = "fishing"

[[sea]]
t_s = 0
hs_m = 2.5
tp_s = 8.0
spectrum = "jonswap"
wave_from_deg = 90
spreading_s = 10

{legs}
[master]
follows_advice = false

[advisor]
interval_s = 5
""")
    return path


@pytest.fixture(scope="module", autouse=True)
def warm_basis_cache():
    """FV1's basis and roll equation (as the feed tests'), read by the runs in subprocesses."""
    warm_models(REPO / "scenarios" / "fv1_dead_beam.toml")


def _mean_grey(png: bytes) -> float:
    import io

    from matplotlib import image

    return float(image.imread(io.BytesIO(png), format="png")[..., :3].mean())


class Probe:
    """A feed subscriber in the test: the advisories and the time each arrived (monotonic s)."""

    def __init__(self, endpoint: str) -> None:
        self.advisories: list[tuple[float, dict[str, Any]]] = []
        self.advisory_wall: list[float] = []
        """time.time() of each advisory's arrival: the page's own time stamps are on the same clock."""
        self.records: list[float] = []
        self.latencies: list[float] = []
        """time.time() on arrival less the record's ``sent_s``, for records that carry one (s)."""
        self._stop = threading.Event()
        self._sub = FeedSubscriber(peer_config(connect=[endpoint]), "FV1")
        self._sub.open()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.is_set():
            got = self._sub.recv(timeout=0.1)
            if got is None:
                continue
            now = time.monotonic()
            self.records.append(now)
            if got[0] == "advisory":
                self.advisory_wall.append(time.time())
                self.advisories.append((now, got[1]))
            if "sent_s" in got[1]:
                self.latencies.append(time.time() - got[1]["sent_s"])

    def next_advisory(self, after: int, timeout: float) -> tuple[float, dict[str, Any]]:
        deadline = time.monotonic() + timeout
        while len(self.advisories) <= after:
            if time.monotonic() > deadline:
                pytest.fail(f"no advisory number {after + 1} on the feed within {timeout} s")
            time.sleep(0.01)
        return self.advisories[after]

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=2)
        self._sub.close()


def _run_args(scenario: Path, endpoint: str, out: Path, duration_s: float = 45.0) -> list[str]:
    return ["-m", "support.cli", "run", str(scenario), "--realtime", "--speed", str(SPEED), "--duration-s",
            str(duration_s), "--listen", endpoint, "--out", str(out)]


@dataclass
class Live:
    """The module's feed: an endpoint, the web bridge on it, a probe and the run going on (if any)."""

    endpoint: str
    url: str
    health: str
    scenario: Path
    folder: Path
    probe: Probe
    start: Callable[..., Proc]
    bridge: Proc
    run: Proc | None = None


@pytest.fixture(scope="module")
def live(tmp_path_factory) -> Iterator[Live]:
    started: list[Proc] = []

    def start(*args: str) -> Proc:
        pr = Proc(*args)
        started.append(pr)
        return pr

    folder = tmp_path_factory.mktemp("web")
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    bridge, url = start_bridge(start, endpoint)
    probe = Probe(endpoint)
    try:
        yield Live(endpoint, url, url.replace("/?", "/health?"), _scenario(folder / "web.toml"), folder, probe, start,
                   bridge)
    finally:
        probe.close()
        for pr in reversed(started):
            pr.stop()


_STAMPS: list[float] = []


def _stamp(what: str) -> None:
    """Where the test's time goes (shown with pytest -s)."""
    _STAMPS.append(time.monotonic())
    print(f"[{_STAMPS[-1] - _STAMPS[0]:7.2f} s] {what}", flush=True)


def test_page_follows_a_real_run_and_shows_feed_lost_when_it_dies(live, browser):
    probe = live.probe
    _stamp("start")
    browser.get(live.url)
    wait_page(browser, lambda s: s["feed"] == "FEED LOST", 5, "FEED LOST before any simulator")
    _stamp("page loaded")
    run = live.run = live.start(*_run_args(live.scenario, live.endpoint, live.folder / "a.mcap"))
    probe.next_advisory(len(probe.advisories), 120)      # the run's start-up (imports, the cached basis)
    first = len(probe.advisories) - 1
    shown = []
    for k in range(first, first + 3):                     # three successive advisories, each in time
        _, adv = probe.next_advisory(k, 30)
        entry = wait_update(browser, adv, probe.advisory_wall[k], SHOW_WITHIN_S)
        shown.append(tuple(entry["shown"].values()))
    assert shown[0] != shown[1] and shown[1] != shown[2], f"successive advisories look the same: {shown}"
    wait_page(browser, lambda s: shows_advisory(s, probe.advisories[-1][1]), SHOW_WITHIN_S,
              "the latest advisory on the page")
    assert page_text(browser)["feed"] == "FEED OK" and page_text(browser)["criteria"] >= 6

    _stamp("three advisories shown")
    # the screenshot: non-blank in the night theme, brighter in the day theme
    night = browser.get_screenshot_as_png()
    var_night, colours = screenshot_stats(night)
    assert var_night > 0.002 and colours > 100, (var_night, colours)
    path = save_screenshot(night, "bridge_web_test_night.png")
    browser.find_element("id", "theme").click()
    time.sleep(0.3)
    day = browser.get_screenshot_as_png()
    save_screenshot(day, "bridge_web_test_day.png")
    assert browser.execute_script("return document.body.classList.contains('day')")
    assert screenshot_stats(day)[0] > 0.002
    assert _mean_grey(day) > _mean_grey(night) + 0.3, (_mean_grey(day), _mean_grey(night))
    browser.find_element("id", "theme").click()
    print(f"screenshot: {path}")

    _stamp("screenshots")
    # kill the simulator: FEED LOST within 6 s
    run.kill()
    killed = time.time()
    wait_page(browser, lambda s: s["feed"] == "FEED LOST", LOST_WITHIN_S + 2, "FEED LOST after the kill")
    change = [c for c in page_feed_changes(browser) if c["lost"]][-1]
    assert change["wall"] / 1000 - killed < LOST_WITHIN_S, change
    assert "liveliness" in change["why"] or "no record" in change["why"], change
    _stamp("feed lost")

    # a new run on the same endpoint clears it 
    seen = len(probe.records)
    live.run = live.start(*_run_args(live.scenario, live.endpoint, live.folder / "b.mcap"))
    deadline = time.monotonic() + 120
    while len(probe.records) <= seen:
        assert time.monotonic() < deadline, "the restarted run published nothing"
        time.sleep(0.01)
    back_wall = time.time() - (time.monotonic() - probe.records[seen])
    _stamp("restarted run publishes")
    wait_page(browser, lambda s: s["feed"] == "FEED OK", SHOW_WITHIN_S + 2, "FEED OK again after the new run")
    change = page_feed_changes(browser)[-1]
    assert not change["lost"] and change["wall"] / 1000 - back_wall < SHOW_WITHIN_S, change
    k = len(probe.advisories)
    _, adv = probe.next_advisory(k, 60)
    wait_update(browser, adv, probe.advisory_wall[k], SHOW_WITHIN_S)



CLIENTS = 50
PACED_S = 3.0
PACED_HZ = 200.0
"""Records per second of the paced phase: a run at 5x real time publishes about as many."""
BURST = 2000
BURSTS = 5
"""Records published back to back in each of the bursts of a phase (as a run that is not paced does)."""
LATENCY_TOLERANCE_S = 0.010
"""The median publish -> receive latency of the feed may grow by at most 10 ms (it is about 2 ms)."""
PUT_TOLERANCE_S = 100e-6
"""The median wall time of one publish() may grow by at most 100 us (it is about 250 us here, with
the probe's thread in this process): a bridge that pushed back on the publisher through Zenoh
would add up to the 1 ms of wait_before_drop to each."""
CPU_TOLERANCE = 0.4
"""The publisher's CPU time per record in a burst (the best of five), in units of a fixed reference
work timed just before each burst, may grow by at most 40 %. CPU rather than wall time: the machine
is shared (2 cores, other jobs), and its wall times move threefold between two phases of a few
seconds. Its CPU times moved by up to 27 % between the phases (session 5: ratios 1.02-1.27 of the
plain CPU time in five runs, two of them over the 25 % this test allowed; 0.94-1.22 against the
reference in three). Work of the publisher's that grew with the pages (50 of them) would show as a
multiple, not as 40 %."""


def _cpu_s(pid: int) -> float:
    """CPU time (user + system) of a process so far, s (Linux /proc)."""
    import os

    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _measure(pub: Any, probe: Probe, example: dict[str, dict[str, Any]]) -> tuple[float, float, float, float]:
    """One phase: median and p95 feed latency (s) over PACED_S of paced records, the median wall
    time of one publish() in it (s), and the best CPU time per record of BURSTS bursts (s)."""
    import numpy as np

    probe.latencies.clear()
    start = time.monotonic()
    i = 0
    kinds = ("motions", "points", "navigation")
    puts = []
    while time.monotonic() - start < PACED_S:
        kind = kinds[i % 3]
        record = dict(example[kind], t=i * 0.1, sent_s=time.time())
        t0 = time.perf_counter()
        pub.publish(kind, record)
        puts.append(time.perf_counter() - t0)
        i += 1
        pause = start + i / PACED_HZ - time.monotonic()
        if pause > 0:
            time.sleep(pause)
    time.sleep(0.3)
    lat = np.array(probe.latencies)
    assert len(lat) >= 0.9 * i, f"the probe received {len(lat)} of {i} paced records"
    record = dict(example["motions"])
    cpu = []
    for _ in range(BURSTS):
        # each burst against a fixed piece of work timed just before it, in the same thread: the
        # machine's own speed moves by 20-30 % between phases seconds apart (measured), which a
        # plain CPU time per record would take for the pages' cost
        r0 = time.thread_time()
        _reference_work()
        ref = time.thread_time() - r0
        c0 = time.thread_time()
        for k in range(BURST):
            record["t"] = 1e4 + k * 0.1
            pub.publish("motions", record)
        cpu.append((time.thread_time() - c0) / BURST / ref)
        time.sleep(0.3)
    return float(np.median(lat)), float(np.percentile(lat, 95)), float(np.median(puts)), min(cpu)


def _reference_work() -> int:
    """A fixed amount of pure-Python work (about 20 ms), the yardstick of the CPU times per record."""
    total = 0
    for k in range(400_000):
        total += k % 7
    return total


def test_fifty_stream_clients_slow_neither_the_publisher_nor_the_feed(live, procs):
    import json
    import urllib.request

    import numpy as np

    from support.feed.examples import example_records
    from support.feed.zenoh_publisher import FeedPublisher

    if live.run is not None:
        live.run.kill()                     # this test publishes on the feed itself
        live.run = None
    example = example_records("FV1", 0.0)
    probe = live.probe
    with FeedPublisher("FV1", peer_config(listen=[live.endpoint])) as pub:
        assert pub.wait_matching(kinds=("motions", "points", "navigation"), timeout=10)
        time.sleep(0.5)                     # the bridge and the probe both subscribed
        c0, w0 = _cpu_s(live.bridge.p.pid), time.monotonic()
        without = _measure(pub, probe, example)
        bridge_cpu = [(_cpu_s(live.bridge.p.pid) - c0) / (time.monotonic() - w0)]
        stream = live.url.replace("/?", "/stream?")
        clients = procs(str(Path(__file__).with_name("sse_clients.py")), str(CLIENTS), stream, str(PACED_S + 6.0))
        clients.wait_line(clients.out, lambda s: s == f"connected {CLIENTS}", 30)
        with urllib.request.urlopen(live.health, timeout=5) as r:
            assert json.load(r)["clients"] >= CLIENTS      # (and the page of the test above, if open)
        c0, w0 = _cpu_s(live.bridge.p.pid), time.monotonic()
        with_pages = _measure(pub, probe, example)
        bridge_cpu.append((_cpu_s(live.bridge.p.pid) - c0) / (time.monotonic() - w0))
        line = clients.wait_line(clients.out, lambda s: s.startswith("{"), 30)
    stats = json.loads(line)
    print(f"without pages: latency median {without[0] * 1e3:.2f} ms, p95 {without[1] * 1e3:.2f} ms, publish() "
          f"{without[2] * 1e6:.0f} us, CPU {without[3]:.3e} references/record; with {CLIENTS}: {with_pages[0] * 1e3:.2f} ms, "
          f"{with_pages[1] * 1e3:.2f} ms, {with_pages[2] * 1e6:.0f} us, {with_pages[3]:.3e} references/record; "
          f"messages per page {min(stats['messages'])}..{max(stats['messages'])}; the bridge's CPU "
          f"{bridge_cpu[0] * 100:.0f} % / {bridge_cpu[1] * 100:.0f} % of a core")
    assert not any(stats["errors"]), stats["errors"]
    messages = np.array(stats["messages"])
    assert messages.min() >= 0.9 * PACED_HZ * PACED_S, messages       # every page got the paced records
    assert with_pages[0] - without[0] < LATENCY_TOLERANCE_S, (without, with_pages)
    assert with_pages[2] - without[2] < PUT_TOLERANCE_S, (without, with_pages)
    assert with_pages[3] <= (1.0 + CPU_TOLERANCE) * without[3], (without, with_pages)
