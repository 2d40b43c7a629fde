"""Layer: the HTML report (`cablerank report`, `Robot.report`), rendered in headless
Chromium (Debian's `chromium`, installed by install.sh): the screenshot must show the page,
not a blank one. Without Chromium the rendering test is skipped locally and fails in CI."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import cablerank
from cablerank.__main__ import main

from conftest import EXAMPLE, POSE


def chromium() -> str:
    for name in ("chromium", "chromium-browser"):
        found = shutil.which(name)
        if found:
            return found
    if os.environ.get("CI"):
        pytest.fail("chromium is not installed (install.sh installs Debian's chromium)")
    pytest.skip("chromium is not installed (install.sh installs Debian's chromium)")


def screenshot(html: Path, png: Path) -> np.ndarray:
    cmd = [chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", f"--screenshot={png}", "--window-size=1200,2000", html.resolve().as_uri()]
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=120, env={**os.environ, "HOME": str(png.parent)})
    assert run.returncode == 0 and png.is_file(), run.stderr[-2000:]
    from PIL import Image  # a dependency of matplotlib, installed by test.sh

    with Image.open(png) as im:
        return np.asarray(im.convert("RGB"))


def near(img: np.ndarray, rgb: tuple, tol: int = 40) -> int:
    return int((np.abs(img.astype(int) - np.array(rgb)).sum(axis=-1) < tol).sum())


def test_report_renders_in_headless_chromium(tmp_path: Path) -> None:
    html = tmp_path / "report.html"
    # A small criterion-3 budget: this test is about the page, not the verdicts.
    assert main(["report", str(EXAMPLE), "--pose", "0,1,2", "--circle", "1,0,2,0.4", "--max-boxes", "200", "-o", str(html)]) == 0
    img = screenshot(html, tmp_path / "report.png")
    assert img.shape[:2] == (2000, 1200)
    ink = (img < 235).any(axis=-1).mean()
    assert ink > 0.05, f"the screenshot is almost blank ({ink:.1%} non-white)"
    colours = {tuple(c) for c in (img[::4, ::4] // 32).reshape(-1, 3)}
    assert len(colours) >= 8, f"only {len(colours)} distinct colours"
    # The page was laid out with its style and its picture: the header rule and links
    # (#1f77b4), and the top view's taut cables (cable 2 of the best CC is #d62728).
    assert near(img, (0x1F, 0x77, 0xB4)) > 500
    assert near(img, (0xD6, 0x27, 0x28)) > 100


def test_robot_report_is_the_page_of_the_command(robot: cablerank.Robot, tmp_path: Path) -> None:
    path = cablerank.Path.circle((1, 0, 2), 0.4)
    out = tmp_path / "r.html"
    html = robot.report((1, 0, 2), path=path, file=out, dA=0.004, max_boxes=300)
    assert out.read_text() == html
    assert html.startswith("<!DOCTYPE html>") and "<script" not in html
    for section in ("robot", "ccs", "criterion1", "criterion2", "path"):
        assert f'<section id="{section}">' in html
    best = robot.rank((1, 0, 2)).configurations[0]
    assert f'<line class="cable taut" data-cable="{best.cables[0]}"' in html
    # The command gives the same page (but for the file name shown in the summary).
    cli = tmp_path / "cli.html"
    assert "With the anchors within 0.004 m" in html
    assert main(["report", str(EXAMPLE), "--pose", "1,0,2", "--circle", "1,0,2,0.4", "--dA", "0.004", "--max-boxes", "300", "-o", str(cli)]) == 0
    strip = lambda s: s.replace(str(EXAMPLE), "(given in memory)")  # noqa: E731
    # Criterion 2 prints its run times: compare the rest.
    import re

    times = lambda s: re.sub(r"<td>\d+\.\d\d</td></tr>", "", s)  # noqa: E731
    assert times(strip(cli.read_text())) == times(html)


def test_robot_report_errors(robot: cablerank.Robot, tmp_path: Path) -> None:
    with pytest.raises(cablerank.PoseError, match="outside"):
        robot.report((50, 0, 2))
    with pytest.raises(cablerank.PoseError):
        robot.report((0, 1))
    with pytest.raises(cablerank.ArgumentError, match="file"):
        robot.report(POSE, file=tmp_path / "no-such-dir" / "r.html")
    with pytest.raises(cablerank.ArgumentError, match="max_boxes"):
        robot.report(POSE, max_boxes=0)
    with pytest.raises(cablerank.ArgumentError, match="dA"):
        robot.report(POSE, dA=-1.0)
