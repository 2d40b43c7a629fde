"""Shared fixtures: where the repository, the example robot and the shared test vectors
are. The vectors are in ``<repo>/../shared/data`` (CI lays ``shared/`` beside the clone),
or in ``$CABLERANK_SHARED/data``."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

import cablerank

REPO = Path(__file__).resolve().parents[2]
EXAMPLE = REPO / "examples" / "merlet2015-8cable.toml"
POSE = (0.0, 1.0, 2.0)


def shared_dir() -> Path:
    env = os.environ.get("CABLERANK_SHARED")
    return Path(env) if env else REPO.parent / "shared"


@pytest.fixture(scope="session")
def vectors() -> dict:
    path = shared_dir() / "data" / "merlet2015_8cable.json"
    if not path.is_file():
        pytest.fail(f"shared test vectors not found at {path} (set CABLERANK_SHARED to the shared/ folder)")
    return json.loads(path.read_text())


@pytest.fixture(scope="session")
def example_path() -> Path:
    return EXAMPLE


@pytest.fixture(scope="session")
def robot() -> cablerank.Robot:
    return cablerank.Robot.load(EXAMPLE)


@pytest.fixture(scope="session")
def ranking(robot: cablerank.Robot) -> cablerank.Ranking:
    return robot.rank(POSE)


@pytest.fixture
def write_robot(tmp_path: Path):
    """Write TOML text to a file in tmp_path and return its path (as str)."""

    def write(text: str, name: str = "robot.toml") -> str:
        p = tmp_path / name
        p.write_text(text)
        return str(p)

    return write


@pytest.fixture(scope="session")
def example_text() -> str:
    return EXAMPLE.read_text()
