"""The layers point one way: core <- the results store <- {the HTTP API, the Ray worker,
the analysis} <- the command line, the only place that wires them together. A walk over
every module's imports (``import`` statements, those inside functions included) fails on
any arrow that runs back or sideways."""

import ast
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

# module (or package) -> layer; the longest matching prefix decides
LAYERS = {
    "core": "core",
    # the service package's base (its errors and settings) sits with the store, below everything else
    "service": "store", "service.store": "store",
    "service.api": "api", "service.dashboard": "api",
    "worker": "worker",
    "service.analysis": "analysis",
    "service.client": "client",
    "service.cli": "cli",
}
MAY_IMPORT = {
    "core": {"core"},
    "store": {"core", "store"},
    "api": {"core", "store", "api"},
    "worker": {"core", "store", "worker"},
    "analysis": {"core", "store", "analysis"},
    "client": {"client"},
    "cli": set(LAYERS.values()),
}


def layer(module: str) -> str | None:
    best = max((p for p in LAYERS if module == p or module.startswith(p + ".")), key=len, default=None)
    return LAYERS[best] if best else None


def modules() -> dict[str, Path]:
    out = {}
    for package in ("core", "service", "worker"):
        for path in (ROOT / package).rglob("*.py"):
            name = ".".join(path.relative_to(ROOT).with_suffix("").parts)
            out[name.removesuffix(".__init__")] = path
    return out


def imports(path: Path) -> set[str]:
    """Every module ``path`` imports; the project imports absolutely, so a relative import
    is named as such (and fails the test)."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            found.add(f"relative import in {path.name}" if node.level else str(node.module))
    return found


def test_every_module_has_a_layer():
    assert [m for m in modules() if layer(m) is None] == []


def test_no_import_points_back():
    wrong = []
    for module, path in modules().items():
        mine = layer(module)
        for target in imports(path):
            theirs = "?" if target.startswith("relative import") else layer(target)
            if theirs is not None and theirs not in MAY_IMPORT[mine]:
                wrong.append(f"{module} ({mine}) imports {target} ({theirs})")
    assert wrong == []


def test_the_walk_sees_an_arrow_back(tmp_path):
    """The check itself: a store module importing the API is caught."""
    bad = tmp_path / "bad.py"
    bad.write_text("def f():\n    from service.api.app import create_app\n")
    assert layer("service.store.bad") == "store" and "service.api.app" in imports(bad)
    assert "api" not in MAY_IMPORT["store"]


def test_a_ray_worker_process_starts_without_the_database_layer():
    """What a worker process imports before its first trial (the task's module, and the claimed
    trials it unpickles) leaves out SQLAlchemy and the queue: they were 0.19 s of every start."""
    code = ("import sys, worker.tasks, service.store.claims; "
            "print(sorted(m for m in sys.modules if m.split('.')[0] == 'sqlalchemy' or m == 'service.store.queue'))")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
