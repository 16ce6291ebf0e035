"""`gearkv report` opened in a real browser: Debian's chromium, headless, driven by Playwright.

The page must render every figure, log no console error, and ask for nothing beyond its own
file. With GEARMESH_BLESS=1 the test also writes the README's screenshot
(docs/figures/report.png). tests/run installs chromium (as root) and sets
GEARMESH_REQUIRE_CHROMIUM=1 when it has it, so that there a missing browser fails the test.
"""
import os
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SCREENSHOT = REPO / "docs" / "figures" / "report.png"
# The probe's flags for this closed network: no background connections, no first-run work.
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
SECTIONS = ["case", "kv", "standards", "sweep", "modes", "campbell", "stability",
            "stiffness", "spectrum", "study", "sobol"]
FIGURES = ["sweep", "campbell", "stability", "stiffness", "spectrum", "study", "sobol"]


def _gearkv() -> str:
    env = os.environ.get("GEARKV")
    exe = Path(env) if env else REPO / "target" / "release" / "gearkv"
    if exe.is_file():
        return str(exe)
    if os.environ.get("GEARMESH_REQUIRE_FMU") == "1":
        pytest.fail(f"no gearkv at {exe}")
    pytest.skip("no gearkv: run tests/run (or cargo build --release -p gearkv)")


def _chromium() -> str:
    exe = shutil.which("chromium") or "/usr/bin/chromium"
    if Path(exe).is_file():
        return exe
    if os.environ.get("GEARMESH_REQUIRE_CHROMIUM") == "1":
        pytest.fail("GEARMESH_REQUIRE_CHROMIUM=1 but there is no chromium")
    pytest.skip("no chromium (Debian package chromium; tests/run installs it as root)")


def test_the_report_renders_every_figure_in_headless_chromium(workdir):
    playwright = pytest.importorskip("playwright.sync_api")
    chromium = _chromium()
    page_path = workdir / "report.html"
    subprocess.run(
        [_gearkv(), "report", "--out", str(page_path), "--points", "6", "--samples", "10",
         "--rows", "4"],
        check=True, cwd=workdir, capture_output=True, text=True, timeout=600,
    )
    problems: list[str] = []
    requests: list[str] = []
    with playwright.sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=chromium, args=CHROMIUM_ARGS)
        try:
            page = browser.new_page(viewport={"width": 1280, "height": 900})
            page.on("console", lambda m: problems.append(f"console {m.type}: {m.text}")
                    if m.type in ("error", "warning") else None)
            page.on("pageerror", lambda e: problems.append(f"page error: {e}"))
            page.on("requestfailed", lambda r: problems.append(f"request failed: {r.url}"))
            page.on("request", lambda r: requests.append(r.url))
            page.goto(page_path.as_uri(), wait_until="load")

            assert page.title() == "GearMesh report: aviation_no3_rated"
            ids = page.eval_on_selector_all("section", "s => s.map(x => x.id)")
            assert ids == SECTIONS
            # Every contents link leads to its section.
            targets = page.eval_on_selector_all(
                "nav a", "as => as.map(a => !!document.querySelector(a.getAttribute('href')))")
            assert targets == [True] * len(SECTIONS)

            figures = page.eval_on_selector_all("figure", """fs => fs.map(f => {
                const svg = f.querySelector('svg'); const r = svg.getBoundingClientRect();
                return {section: f.closest('section').id, width: r.width, height: r.height,
                        shapes: svg.querySelectorAll('path, polyline, line, rect, circle').length,
                        texts: svg.querySelectorAll('text').length,
                        caption: f.querySelector('figcaption').textContent};
            })""")
            assert [f["section"] for f in figures] == FIGURES
            for f in figures:
                # Drawn at the column's width with its aspect ratio, with axes and labels.
                assert f["width"] > 1000 and f["height"] > 400, f
                assert f["shapes"] > 50 and f["texts"] > 10, f
                assert f["caption"], f
            # Painted, not only laid out: a blank figure's PNG would be a few hundred bytes.
            for i, name in enumerate(FIGURES):
                png = page.locator("figure").nth(i).screenshot()
                assert len(png) > 20_000, f"{name}: {len(png)} bytes"
            # Tables have their rows: the operating point, the standards, the modes.
            for section, rows in [("kv", 1), ("standards", 4), ("modes", 3)]:
                n = page.eval_on_selector_all(
                    f"#{section} > table tbody tr", "rs => rs.length")
                assert n >= rows, (section, n)
            kv = page.text_content("#kv p.key b")
            assert kv is not None and 1.0 < float(kv) < 5.0, kv

            shot = workdir / "report.png"
            page.screenshot(path=str(shot), clip={"x": 0, "y": 0, "width": 1280, "height": 1500},
                            full_page=True)
            assert shot.stat().st_size > 50_000
            if os.environ.get("GEARMESH_BLESS") == "1":
                SCREENSHOT.parent.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(shot, SCREENSHOT)
        finally:
            browser.close()
    assert problems == []
    assert requests == [page_path.as_uri()], "the page fetches nothing but itself"
