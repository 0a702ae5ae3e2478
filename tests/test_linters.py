"""The project's own rules, run by the test command: ruff (pycodestyle, pyflakes, isort,
bugbear, pyupgrade; pyproject.toml) over every folder of code, mypy over core, service and
worker (pyproject.toml: every function typed, but numba's kernels)."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


def run(*command: str) -> subprocess.CompletedProcess:
    return subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=600)


def test_ruff_is_clean():
    out = run(str(BIN / "ruff"), "check", "core", "service", "worker", "tests", "bench", "alembic")
    assert out.returncode == 0, out.stdout + out.stderr


def test_mypy_is_clean():
    out = run(str(BIN / "mypy"))
    assert out.returncode == 0, out.stdout + out.stderr
