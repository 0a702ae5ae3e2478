"""A small Python client of the HTTP API (the command line uses it)."""

import os
from typing import Any

import httpx


class ApiError(RuntimeError):
    """An error answer of the service: its status and its ``detail``."""

    def __init__(self, status: int, detail: str) -> None:
        super().__init__(f"HTTP {status}: {detail}")
        self.status = status
        self.detail = detail

    def __reduce__(self) -> tuple[Any, ...]:
        return type(self), (self.status, self.detail)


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

    def work(self, sweep_ids: list[int]) -> dict[str, Any]:
        """The sweeps' trials not done yet and the estimate of their work (``GET /work``)."""
        return self._call("GET", "/work", params={"sweeps": ",".join(map(str, sweep_ids))})

    def _all(self, path: str, key: str, page: int) -> list[dict[str, Any]]:
        """Every item of a paginated list, following ``next`` page by page."""
        items: list[dict[str, Any]] = []
        after: int | None = 0
        while after is not None:
            body = self._call("GET", path, params={"limit": page, "after": after})
            items += body[key]
            after = body["next"]
        return items

    def sweeps(self, page: int = 1000) -> list[dict[str, Any]]:
        return self._all("/sweeps", "sweeps", page)

    def cancel(self, sweep_id: int) -> dict[str, Any]:
        return self._call("POST", f"/sweeps/{sweep_id}/cancel")

    def trials(self, sweep_id: int, page: int = 1000) -> list[dict[str, Any]]:
        return self._all(f"/sweeps/{sweep_id}/trials", "trials", page)

    def results(self, sweep_id: int) -> list[dict[str, Any]]:
        return self._call("GET", f"/sweeps/{sweep_id}/results")["configs"]

    def significance(self, sweep_id: int, alpha: float = 0.05) -> dict[str, Any]:
        return self._call("GET", f"/sweeps/{sweep_id}/significance", params={"alpha": alpha})

    def curves(self, sweep_id: int) -> list[dict[str, Any]]:
        return self._call("GET", f"/sweeps/{sweep_id}/curves")["curves"]

    def health(self) -> dict[str, Any]:
        return self._call("GET", "/health")
