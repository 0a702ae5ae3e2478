"""`pip install .` (a wheel, not editable) gives a working `mlsweep migrate`, `mlsweep serve`
and `mlsweep reproduce` in a fresh virtual environment outside the checkout: the migrations
and the specs travel inside the package."""

import os
import re
import shutil
import signal
import subprocess
import sys
import sysconfig
from pathlib import Path

import httpx
import pytest

from tests.support import free_port, wait_until

pytestmark = [pytest.mark.slow, pytest.mark.ray]
ROOT = Path(__file__).resolve().parents[2]


def run(*command, cwd=None, env=None) -> str:
    out = subprocess.run([str(c) for c in command], cwd=cwd, env=env, capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, f"{command}: {out.stdout}\n{out.stderr}"
    return out.stdout + out.stderr


def sources(into: Path) -> Path:
    """A copy of the files a commit of this checkout would hold (tracked, and new ones git does
    not ignore): setuptools builds in the source tree, and a module left in a checkout's
    ``build/lib`` by an earlier build would go into the wheel although the sources lost it."""
    files = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"], cwd=ROOT,
                           capture_output=True, text=True, check=True).stdout.split("\0")
    for name in filter(None, files):
        if (ROOT / name).is_file():  # a tracked file deleted from the working tree is not copied
            (into / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, into / name)
    return into


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Path:
    """A fresh venv with the wheel installed; the pinned dependencies are this environment's
    own (a path in a .pth file: its site-packages' own .pth files, this checkout's editable
    install among them, are not read from there), so nothing is downloaded but the build's."""
    tmp = tmp_path_factory.mktemp("wheel")
    run(sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", tmp / "dist", sources(tmp / "src"))
    (wheel,) = (tmp / "dist").glob("mlsweep-*.whl")
    venv = tmp / "venv"
    run(sys.executable, "-m", "venv", venv)
    site = Path(run(venv / "bin" / "python", "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])").strip())
    (site / "dependencies.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    run(venv / "bin" / "python", "-m", "pip", "install", "--no-deps", "-q", wheel)
    return venv


def test_the_package_comes_from_the_wheel(installed, tmp_path):
    where = run(installed / "bin" / "python", "-c", "import core, service, worker; "
                "print(core.__file__, service.__file__, worker.__file__)", cwd=tmp_path)
    assert str(ROOT) not in where and str(installed) in where


def test_migrate_serve_and_reproduce_from_the_wheel(installed, tmp_path):
    env = {k: v for k, v in os.environ.items() if not k.startswith("MLSWEEP_")}
    mlsweep = installed / "bin" / "mlsweep"
    db = f"sqlite:///{tmp_path / 'wheel.db'}"
    assert "newest schema" in run(mlsweep, "migrate", "--db", db, cwd=tmp_path, env=env)
    port = free_port()
    serve = subprocess.Popen([str(mlsweep), "serve", "--db", db, "--port", str(port), "--no-dispatcher"],
                             cwd=tmp_path, env=env, start_new_session=True,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}"
    try:
        def health() -> bool:
            try:
                return httpx.get(url + "/health", timeout=1).status_code == 200
            except httpx.HTTPError:
                return False

        wait_until("the wheel's service answers", health, timeout=120)
        spec = {"name": "w", "env": "cartpole", "algorithm": "ac", "steps": 10, "seeds": 1, "curve_points": 5}
        assert httpx.post(url + "/sweeps", json=spec).status_code == 201
        # the dashboard's files come with the wheel: its page and every file the page loads
        page = httpx.get(url + "/").text
        for path in ["/dashboard/app.js", "/dashboard/pages/sweep.js", "/dashboard/vendor/js-yaml-5.6.0.min.mjs",
                     *re.findall(r'(?:src|href)="(/dashboard/[^"]+)"', page)]:
            assert httpx.get(url + path).status_code == 200, path
    finally:
        os.killpg(serve.pid, signal.SIGTERM)
        serve.wait(60)
    # mountain car's CATV, the kernel the machine's probe (core.costs.PROBE) compiles first: the
    # wheel's sources are new to numba's cache, and the workers load that one instead of compiling another
    out = run(mlsweep, "reproduce", "mc-trace", "--seeds", "2", "--steps-scale", "0.01", "--out", tmp_path / "r",
              cwd=tmp_path, env=env)
    assert "report:" in out and (tmp_path / "r" / "README.md").read_text().count("mc-trace") > 0
