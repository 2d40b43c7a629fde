"""Layer: the command line. `pip install ./python` installs the console script `cablerank`
(the same code as the Rust binary, `cablerank_cli::run`); `python -m cablerank` runs it
too. Its `--json` documents are the ones `to_dict()` returns."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

import cablerank

REPO = Path(__file__).resolve().parents[2]
EXAMPLE = "examples/merlet2015-8cable.toml"


def console_script() -> str:
    scripts = sysconfig.get_path("scripts")
    found = shutil.which("cablerank", path=os.pathsep.join([scripts, str(Path(sys.executable).parent), os.environ.get("PATH", "")]))
    if found is None:
        pytest.fail("the console script `cablerank` is not installed: run `pip install ./python`")
    return found


def run(*args: str, module: bool = False) -> subprocess.CompletedProcess:
    cmd = [sys.executable, "-m", "cablerank", *args] if module else [console_script(), *args]
    return subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=300)


def test_ccs_json_matches_the_api(robot: cablerank.Robot) -> None:
    p = run("ccs", EXAMPLE, "--pose", "0,1,2", "--json")
    assert p.returncode == 0, p.stderr
    doc = json.loads(p.stdout)
    ccs = robot.ccs((0, 1, 2))
    assert doc["configurations"] == [c.to_dict() for c in ccs]
    assert doc["robot"]["name"] == robot.name and doc["robot"]["num_cables"] == robot.num_cables
    assert doc["pose"]["position"] == [0.0, 1.0, 2.0]
    assert [c["cables"] for c in doc["configurations"] if c["status"] == "valid"] == [c.cables for c in ccs if c.status == "valid"]


def test_rank_json_is_to_dict(ranking: cablerank.Ranking) -> None:
    p = run("rank", EXAMPLE, "--pose", "0,1,2", "--json")
    assert p.returncode == 0, p.stderr
    assert json.loads(p.stdout) == ranking.to_dict()


def test_python_dash_m_is_the_same_command() -> None:
    a = run("ccs", EXAMPLE, "--pose", "0,1,2", "--json")
    b = run("ccs", EXAMPLE, "--pose", "0,1,2", "--json", module=True)
    assert b.returncode == 0, b.stderr
    assert a.stdout == b.stdout


def test_table_output() -> None:
    p = run("ccs", EXAMPLE, "--pose", "0,1,2")
    assert p.returncode == 0, p.stderr
    assert "valid" in p.stdout


def test_exit_codes() -> None:
    assert run("--help").returncode == 0
    assert run("--version").stdout.strip().endswith(cablerank.__version__)
    bad = run("ccs", "no/such/robot.toml", "--pose", "0,1,2")
    assert bad.returncode == 1
    assert bad.stderr.startswith("cablerank: error:") and "no/such/robot.toml" in bad.stderr
    outside = run("ccs", EXAMPLE, "--pose", "100,0,0")
    assert outside.returncode == 1 and "outside the frame" in outside.stderr
    usage = run("ccs", EXAMPLE, "--no-such-option")
    assert usage.returncode == 2
