"""Shared fixtures: the repository, the `forceclosure` command (the Rust library's answers,
by another path) and the grasp files."""

from __future__ import annotations

import csv
import os
import subprocess
from pathlib import Path
from typing import Dict, List, Tuple

import pytest

ROOT = Path(__file__).resolve().parents[3]
FIXTURES = ROOT / "crates" / "forceclosure" / "tests" / "fixtures" / "grasps.csv"
PUBLIC = ROOT.parent / "shared" / "data" / "grasps-public.csv"


def command() -> str:
    """The command's path: FORCECLOSURE_BIN, or the workspace's release build (built once
    here when missing)."""
    given = os.environ.get("FORCECLOSURE_BIN")
    if given:
        return given
    binary = ROOT / "target" / "release" / "forceclosure"
    if not binary.exists():
        subprocess.run(
            ["cargo", "build", "--release", "-q", "-p", "forceclosure-cli"], cwd=ROOT, check=True
        )
    return str(binary)


@pytest.fixture(scope="session")
def cli() -> str:
    return command()


def run(cli: str, *args: str) -> str:
    return subprocess.run([cli, *args], capture_output=True, text=True, check=True).stdout


Row = Dict[str, str]


def read_rows(path: Path) -> List[Row]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def grasp_of(row: Row) -> Tuple[List[List[float]], float]:
    """Contacts and mu of a data-set row, read with Python's float()."""
    contacts = [
        [float(row[f"p{i}x"]), float(row[f"p{i}y"]), float(row[f"n{i}x"]), float(row[f"n{i}y"])]
        for i in (1, 2, 3)
    ]
    return contacts, float(row["mu"])


def check_columns(cli: str, path: Path, *extra: str) -> Dict[str, Row]:
    """`forceclosure check` on a file, its rows by id."""
    out = run(cli, "check", str(path), *extra)
    return {r["id"]: r for r in csv.DictReader(out.splitlines())}
