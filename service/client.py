"""A small Python client of the HTTP API (the command line uses it)."""

import os
from typing import Any

import httpx


class ApiError(RuntimeError):
    def __init__(self, status: int, detail: str) -> None:
        super().__init__(f"HTTP {status}: {detail}")
        self.status = status
        self.detail = detail


class Client:
    def __init__(self, url: str = "http://127.0.0.1:8000", timeout: float = 30.0,
                 token: str | None = None, http: httpx.Client | None = None) -> None:
        token = token or os.environ.get("MLSWEEP_API_TOKEN")
        headers = {"Authorization": f"Bearer {token}"} if token else {}
        # ``http``: an already open client, e.g. an in-process app's TestClient
        self.http = http or httpx.Client(base_url=url.rstrip("/"), timeout=timeout, headers=headers)

    def _call(self, method: str, path: str, **kwargs: Any) -> Any:
        r = self.http.request(method, path, **kwargs)
        if r.status_code >= 400:
            try:
                detail = r.json().get("detail", r.text)
            except ValueError:
                detail = r.text
            raise ApiError(r.status_code, str(detail))
        return r.json()

    def submit(self, spec: dict[str, Any]) -> dict[str, Any]:
        return self._call("POST", "/sweeps", json=spec)

    def sweep(self, sweep_id: int) -> dict[str, Any]:
        return self._call("GET", f"/sweeps/{sweep_id}")

    def sweeps(self) -> list[dict[str, Any]]:
        return self._call("GET", "/sweeps")["sweeps"]

    def cancel(self, sweep_id: int) -> dict[str, Any]:
        return self._call("POST", f"/sweeps/{sweep_id}/cancel")

    def trials(self, sweep_id: int) -> list[dict[str, Any]]:
        return self._call("GET", f"/sweeps/{sweep_id}/trials")["trials"]

    def results(self, sweep_id: int) -> list[dict[str, Any]]:
        return self._call("GET", f"/sweeps/{sweep_id}/results")["configs"]

    def significance(self, sweep_id: int, alpha: float = 0.05) -> dict[str, Any]:
        return self._call("GET", f"/sweeps/{sweep_id}/significance", params={"alpha": alpha})

    def curves(self, sweep_id: int) -> list[dict[str, Any]]:
        return self._call("GET", f"/sweeps/{sweep_id}/curves")["curves"]

    def health(self) -> dict[str, Any]:
        return self._call("GET", "/health")
