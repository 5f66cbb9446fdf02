"""Issue 8: `mobman report` writes one page with every figure, the tables and the spec §5 checks,
and the page's images load in a real browser (headless Chromium, Debian's `chromium`)."""

import re
import shutil
import subprocess

import pytest

from conftest import mobman

pytestmark = pytest.mark.slow


def loaded_images(page):
    """``(loaded, total)`` as the page's own script counts them in headless Chromium."""
    chromium = shutil.which("chromium") or pytest.fail(
        "chromium is missing (.ci/run installs Debian's chromium)"
    )
    dom = subprocess.run(
        [
            chromium,
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--virtual-time-budget=10000",
            "--dump-dom",
            page.as_uri(),
        ],
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
    ).stdout
    m = re.search(r'<p id="images-loaded">images loaded: (\d+) of (\d+)</p>', dom)
    assert m, dom[-2000:]
    return int(m.group(1)), int(m.group(2))


def test_report_marks_every_check_and_its_images_load(tmp_path):
    # A robustness study of a sub-box (issue 23): the page shows what `mobman robustness` wrote.
    r = mobman("robustness", "--vary", "m_0,r", "--samples", "4", "--out", tmp_path / "robustness")
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    r = mobman("report", "--out", tmp_path, "--robustness", tmp_path / "robustness" / "robustness.json")
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    page = tmp_path / "report.html"
    text = page.read_text()
    # spec §5's 7 checks, spec §8's 10 of the car-like loop, the robustness study's 3.
    assert "(docs/specification.md, §5 and §8): 20 of 20 passed." in text
    assert text.count('<td class="passed">passed</td>') == 20 and "FAILED" not in text
    assert "Robustness (diff): the worst case over ±5 %" in text and "margin: every estimate within" in text
    assert text.count("car-like: ") >= 10 and "car-like: exact linearization at rest" in text
    tables = ("max|e| t&gt;=1.5s", "design (python-control)", "Monte Carlo (8 samples, seed 1)", "|e_F(end)|")
    for table in tables:
        assert table in text, table
    loaded, total = loaded_images(page)
    assert total >= 27 and loaded == total, (loaded, total)
    # The count can fail: one image's data cut short no longer loads.
    broken = tmp_path / "broken.html"
    broken.write_text(text.replace("base64,", "base64,AAAA", 1), encoding="utf-8")
    assert loaded_images(broken) == (total - 1, total)
