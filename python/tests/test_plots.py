"""Layer: pictures (`PathSegments.to_svg`/`save_plot`, `PathRanking.to_svg`/`save_plot`),
the same SVG as `cablerank segments|rank --path ... --plot`."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

import cablerank

SVG = "{http://www.w3.org/2000/svg}"


def classes(node: ET.Element) -> set:
    return set(node.get("class", "").split())


def test_segments_svg_has_a_stretch_per_interval(robot: cablerank.Robot, tmp_path: Path) -> None:
    s = robot.segments(cablerank.Path.parse("cos(t), sin(t), 2", 0.0, 2 * math.pi))
    root = ET.fromstring(s.to_svg())
    doc = s.to_dict()
    valid = [c for c in doc["configurations"] if c["intervals"]]
    legend = [g.get("data-cc") for g in root.iter(SVG + "g") if "legend-entry" in classes(g)]
    assert legend == [" ".join(map(str, c["cables"])) for c in valid]
    stretches = [p for p in root.iter(SVG + "path") if "stretch" in classes(p)]
    assert len(stretches) == sum(len(c["intervals"]) for c in valid)
    # The 0.1 mm stretch of CC 2 3 4 6 7 8 is drawn (as a dot).
    short = [p for p in stretches if p.get("data-cc") == "2 3 4 6 7 8" and abs(float(p.get("data-t0")) - 2.465475318) < 1e-8]
    assert len(short) == 1 and "short" in classes(short[0])
    s.save_plot(str(tmp_path / "circle.svg"))
    assert (tmp_path / "circle.svg").read_text().startswith("<?xml")
    s.save_plot(str(tmp_path / "circle.png"))
    assert (tmp_path / "circle.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(ValueError, match=r"\.svg"):
        s.save_plot(str(tmp_path / "circle.pdf"))


def test_rank_svg_has_the_index_along_the_path(robot: cablerank.Robot) -> None:
    r = robot.rank(path=cablerank.Path.circle((1, 0, 2), 0.4))
    root = ET.fromstring(r.to_svg())
    whole = [" ".join(map(str, c.cables)) for c in r.configurations if c.valid_on_whole_path]
    curves = [p.get("data-cc") for p in root.iter(SVG + "path") if "index-curve" in classes(p)]
    assert curves == whole and len(whole) > 0
    assert len([c for c in root.iter(SVG + "circle") if "argmin" in classes(c)]) == len(whole)
