"""Shared fixtures: the `gyrobeam` command line, the reference the Python results are
checked against (both call the same Rust library)."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path
from typing import Any, List

import pytest

REPO = Path(__file__).resolve().parents[2]


def _find_cli() -> Path:
    """`GYROBEAM_BIN`, else the newest built binary of the repository, else build it."""
    env = os.environ.get("GYROBEAM_BIN")
    if env:
        return Path(env)
    built = [REPO / "target" / p / "gyrobeam" for p in ("debug", "release")]
    built = [p for p in built if p.exists()]
    if not built:
        subprocess.run(
            ["cargo", "build", "--quiet", "--bin", "gyrobeam"], cwd=REPO, check=True
        )
        built = [REPO / "target" / "debug" / "gyrobeam"]
    return max(built, key=lambda p: p.stat().st_mtime)


class Cli:
    """Runs the command line and returns what it printed."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def run(self, *args: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            [str(self.path), *args], capture_output=True, text=True, timeout=600
        )

    def json(self, *args: str) -> Any:
        p = self.run(*args, "--format", "json")
        assert p.returncode == 0, p.stderr
        return json.loads(p.stdout)

    def error(self, *args: str) -> str:
        """The one-line message of a failing command (exit status 2)."""
        p = self.run(*args)
        assert p.returncode == 2, (p.returncode, p.stdout, p.stderr)
        lines: List[str] = p.stderr.strip().splitlines()
        assert len(lines) == 1, p.stderr
        return lines[0]


@pytest.fixture(scope="session")
def cli() -> Cli:
    return Cli(_find_cli())
