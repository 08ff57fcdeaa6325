"""Shared fixtures of the fmpy-driven test suite.

The suite runs after `scripts/test-all` has built the release binary and packaged the FMUs
(`target/fmu/<id>.fmu`). Nothing is downloaded at run time.
"""
import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
FMU_DIR = TARGET / "fmu"
ARCC_BIN = TARGET / "release" / "arcc"


def fmu_path(fmu_id: str) -> pathlib.Path:
    """Path of a packaged FMU; fails the test clearly when it has not been built."""
    path = FMU_DIR / f"{fmu_id}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo run --release -- package` first")
    return path


def arcc_json(*args: str) -> dict:
    """Runs `arcc <args> --json` and parses its one JSON object."""
    if not ARCC_BIN.is_file():
        pytest.fail(f"{ARCC_BIN} is missing: run `cargo build --release` first")
    out = subprocess.run(
        [str(ARCC_BIN), *args, "--json"], check=True, capture_output=True, text=True
    )
    return json.loads(out.stdout)


@pytest.fixture(scope="session")
def root() -> pathlib.Path:
    return ROOT
