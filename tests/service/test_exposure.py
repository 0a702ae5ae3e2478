"""`mlsweep serve` is not exposed by accident: on anything but loopback it needs a token
(or says plainly that it runs without one), and the token never reaches its output."""

import os
import signal
import subprocess
import sys

import httpx
import pytest

from service.cli.main import main
from tests.support import free_port

TOKEN = "tok-7f3c9a1e5b"


@pytest.mark.parametrize("host", ["0.0.0.0", "::", "192.0.2.1"])
def test_a_public_address_without_a_token_is_refused_saying_why(host, monkeypatch, capsys):
    monkeypatch.delenv("MLSWEEP_API_TOKEN", raising=False)
    assert main(["serve", "--host", host, "--no-dispatcher"]) == 2
    err = capsys.readouterr().err
    assert f"refusing to listen on {host} without MLSWEEP_API_TOKEN" in err and "--allow-unauthenticated" in err


def serve(tmp_path, *args: str, token: str | None = None) -> tuple[subprocess.Popen, str]:
    env = {k: v for k, v in os.environ.items() if k != "MLSWEEP_API_TOKEN"}
    env |= {"MLSWEEP_DB": f"sqlite:///{tmp_path / 'exposed.db'}"} | ({"MLSWEEP_API_TOKEN": token} if token else {})
    port = free_port()
    proc = subprocess.Popen([sys.executable, "-m", "service.cli", "serve", "--port", str(port), "--no-dispatcher",
                             *args], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            start_new_session=True)
    url = f"http://127.0.0.1:{port}"
    for _ in range(120):
        try:
            httpx.get(url + "/health", timeout=1)
            return proc, url
        except httpx.HTTPError:
            if proc.poll() is not None:
                raise AssertionError(proc.stdout.read()) from None
            subprocess.run(["sleep", "0.5"], check=True)
    proc.kill()
    raise AssertionError("the service did not start")


def stop(proc: subprocess.Popen) -> str:
    proc.send_signal(signal.SIGTERM)
    out, _ = proc.communicate(timeout=60)
    return out


def test_with_a_token_it_listens_everywhere_and_never_prints_the_token(tmp_path):
    proc, url = serve(tmp_path, "--host", "0.0.0.0", token=TOKEN)
    try:
        spec = {"name": "t", "env": "cartpole", "algorithm": "ac", "steps": 10, "seeds": 1, "curve_points": 5}
        assert httpx.post(url + "/sweeps", json=spec).status_code == 401
        assert httpx.post(url + "/sweeps", json=spec, headers={"Authorization": "Bearer nope"}).status_code == 401
        r = httpx.post(url + "/sweeps", json=spec, headers={"Authorization": f"Bearer {TOKEN}"})
        assert r.status_code == 201 and TOKEN not in r.text
        assert TOKEN not in httpx.get(url + "/openapi.json").text
    finally:
        out = stop(proc)
    assert TOKEN not in out


def test_allow_unauthenticated_says_so_and_serves(tmp_path):
    proc, url = serve(tmp_path, "--host", "0.0.0.0", "--allow-unauthenticated")
    try:
        assert httpx.get(url + "/health").status_code == 200
    finally:
        out = stop(proc)
    assert "without a token" in out
