"""``report.html`` in a real browser: headless Chromium (Debian ``chromium``) loads the file
through the DevTools protocol; the test reads the DOM its script built (rows, pass rates,
sorting, filtering), the console (no error), the network (no request leaves the file) and a
screenshot (not blank). The table's rows and pass rates are counted here by hand."""

from __future__ import annotations

import io
import json
import re
import shutil
import subprocess
import tempfile
import time
import urllib.request
from pathlib import Path

import numpy as np
import pytest

from cosim.verify.report import main_report
from cosim.verify.store import CampaignTable
from cosim.verify.timeseries import write_run_series

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="needs the Debian package chromium")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run", "--hide-scrollbars",
         "--window-size=1280,1600", "--remote-debugging-port=0"]


def row(variant, index, e, status="ok"):
    """A run with one requirement, e <= 2e-3 (bound), and the metric Ep = e / 2."""
    reqs = [] if status != "ok" else [{"name": "e", "kind": "bound", "value": e, "limit": 2e-3,
                                       "margin": 2e-3 - e, "verdict": "pass" if e <= 2e-3 else "fail",
                                       "note": ""}]
    return {"run_id": f"{variant}/{index:05d}", "variant": variant, "index": index, "grid_index": 0,
            "sample": index, "seed": index, "values": {"components.arm.parameters.m1": 0.4 + 0.01 * index},
            "metrics": {"Ep": e / 2} if status == "ok" else {}, "requirements": reqs,
            "status": status, "reason": "" if status == "ok" else "arm: diverged",
            "wall_time": 0.1, "worker": "w:1"}


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    """A table of 7 runs: variant a passes 3 of 4 (a/00002 fails), b 1 of 3 (b/00001 failed,
    b/00002 fails); a/00002's series is kept."""
    folder = tmp_path_factory.mktemp("campaign")
    rows = [row("a", 0, 1e-3), row("a", 1, 1.5e-3), row("a", 2, 3e-3), row("a", 3, 0.5e-3),
            row("b", 0, 1e-3), row("b", 1, 0.0, status="failed"), row("b", 2, 2.5e-3)]
    store = CampaignTable(folder / "campaign.sqlite")
    store.set_meta("campaign", '{"name": "known </script> name", "seed": 7, "pass_rate_goal": 0.75}')
    for r in rows:
        store.insert(r)
    store.close()
    t = np.linspace(0.0, 2.0, 201)
    write_run_series(folder, "a", "a/00002", t, {"arm.q[1]": np.sin(t), "arm.q[2]": np.cos(t)},
                     {"time": "s", "arm.q[1]": "rad", "arm.q[2]": "rad"})
    assert main_report([str(folder)]) == 0
    return folder / "report.html"


class Browser:
    """Headless Chromium driven through the DevTools protocol (websocket-client)."""

    def __init__(self):
        import websocket

        self.profile = tempfile.mkdtemp(prefix="chromium-profile-")
        self.process = subprocess.Popen([CHROMIUM, *FLAGS, f"--user-data-dir={self.profile}", "about:blank"],
                                        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        port = self._port()
        deadline = time.monotonic() + 30
        while True:
            targets = json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list"))
            pages = [t for t in targets if t["type"] == "page"]
            if pages or time.monotonic() > deadline:
                break
            time.sleep(0.2)
        self.socket = websocket.create_connection(pages[0]["webSocketDebuggerUrl"], timeout=30)
        self.events, self.next_id = [], 0
        for domain in ("Runtime", "Log", "Page", "Network"):
            self.call(f"{domain}.enable")

    def _port(self) -> int:
        """The port Chromium prints on stderr: ``DevTools listening on ws://127.0.0.1:PORT/...``."""
        for line in self.process.stderr:
            found = re.search(r"DevTools listening on ws://[^:]+:(\d+)/", line)
            if found:
                return int(found.group(1))
        raise RuntimeError("chromium exited before listening")

    def call(self, method: str, **params) -> dict:
        """Send one command and wait for its answer, keeping the events that arrive first."""
        self.next_id += 1
        self.socket.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.socket.recv())
            if message.get("id") == self.next_id:
                assert "error" not in message, message
                return message.get("result", {})
            self.events.append(message)

    def wait_for(self, method: str, timeout: float = 30) -> None:
        """Read events until one named ``method`` arrives."""
        deadline = time.monotonic() + timeout
        while not any(e.get("method") == method for e in self.events):
            assert time.monotonic() < deadline, f"no {method}"
            self.events.append(json.loads(self.socket.recv()))

    def value(self, expression: str):
        """A JavaScript expression's value in the page."""
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        assert "exceptionDetails" not in result, result
        return result["result"].get("value")

    def close(self) -> None:
        self.socket.close()
        self.process.terminate()
        self.process.wait(timeout=30)
        shutil.rmtree(self.profile, ignore_errors=True)


@pytest.fixture(scope="module")
def page(report):
    browser = Browser()
    try:
        browser.call("Page.navigate", url=report.as_uri())
        browser.wait_for("Page.loadEventFired")
        yield browser
    finally:
        browser.close()


def test_the_script_builds_one_row_per_run(page):
    assert page.value("document.querySelectorAll('#runs tbody tr').length") == 7
    assert page.value("document.getElementById('shown').textContent") == "7 of 7 runs"


def test_the_pass_rates_are_those_counted_by_hand(page):
    cells = page.value("[...document.querySelectorAll('#pass-rates td[data-rate]')].map("
                       "td => [td.dataset.variant, td.dataset.requirement, td.textContent])")
    assert sorted(map(tuple, cells)) == [("a", "all", "75.0%"), ("a", "e", "75.0%"),
                                        ("b", "all", "33.3%"), ("b", "e", "33.3%")]
    below = page.value("[...document.querySelectorAll('#pass-rates td.below')].map(td => td.dataset.variant)")
    assert below == ["b", "b"]


def test_sorting_and_filtering(page):
    ids = "[...document.querySelectorAll('#runs tbody tr')].map(tr => tr.dataset.runId)"
    page.value("document.querySelector('#runs th[data-key=\"req:e\"]').click()")
    assert page.value(ids)[:2] == ["a/00003", "a/00000"]  # 0.5e-3, then 1e-3 (a/00000 before b/00000)
    page.value("document.querySelector('#runs th[data-key=\"req:e\"]').click()")
    assert page.value(ids)[0] == "a/00002"  # 3e-3, descending
    page.value("const f = document.getElementById('filter'); f.value = 'diverged';"
               "f.dispatchEvent(new Event('input'))")
    assert page.value(ids) == ["b/00001"]
    page.value("const g = document.getElementById('filter'); g.value = '';"
               "g.dispatchEvent(new Event('input'));"
               "const v = document.getElementById('variant-filter'); v.value = 'b';"
               "v.dispatchEvent(new Event('change'))")
    assert sorted(page.value(ids)) == ["b/00000", "b/00001", "b/00002"]


def test_figures_and_the_kept_trace_are_inline(page, report):
    assert page.value("document.querySelectorAll('.figures img').length") == 2  # Ep and e
    assert page.value("[...document.querySelectorAll('img')].every(i => i.complete && i.naturalWidth > 0)")
    assert page.value("[...document.querySelectorAll('.trace')].map(d => d.dataset.runId)") == ["a/00002"]
    assert page.value("document.querySelectorAll('.trace svg').length") == 1
    assert page.value("document.title") == "Campaign report: known </script> name"
    assert not re.search(r"""(src|href)=["']?(https?:|//)""", report.read_text())


def test_no_console_error_and_no_request_leaves_the_file(page):
    errors = [e for e in page.events if e.get("method") == "Runtime.exceptionThrown"
              or (e.get("method") == "Runtime.consoleAPICalled" and e["params"]["type"] in ("error", "assert"))
              or (e.get("method") == "Log.entryAdded" and e["params"]["entry"]["level"] == "error")]
    assert errors == []
    urls = [e["params"]["request"]["url"] for e in page.events if e.get("method") == "Network.requestWillBeSent"]
    assert urls and all(u.startswith(("file:", "data:")) for u in urls), urls


def test_the_screenshot_is_not_blank(page):
    from PIL import Image

    shot = page.call("Page.captureScreenshot", format="png")["data"]
    import base64
    pixels = np.asarray(Image.open(io.BytesIO(base64.b64decode(shot))).convert("L"), dtype=float)
    assert pixels.shape[0] > 500 and pixels.shape[1] > 500
    assert pixels.std() > 10.0  # a blank page is one grey level
    assert (pixels < 128).mean() > 0.01  # text and lines: dark pixels
