import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def root() -> pathlib.Path:
    return ROOT


@pytest.fixture(scope="session")
def cli():
    """Run the gaitsim command line: $GAITSIM_BIN, else the repository's release build."""
    exe = os.environ.get("GAITSIM_BIN") or str(ROOT / "target" / "release" / "gaitsim")
    if not os.path.exists(exe):
        pytest.fail(f"no gaitsim binary at {exe}: run `cargo build --release` or set GAITSIM_BIN")

    def run(*args, check=True):
        p = subprocess.run([exe, *map(str, args)], cwd=ROOT, capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError(f"gaitsim {' '.join(map(str, args))} failed: {p.stderr}")
        return p

    return run
