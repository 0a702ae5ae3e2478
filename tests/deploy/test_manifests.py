"""The deployment files parse, and name only commands and settings the tests exercise."""

import re
import shlex
from pathlib import Path

import pytest
import yaml

from service.cli.main import build_parser

DEPLOY = Path(__file__).resolve().parents[2] / "deploy"
# what tests/deploy/test_cluster.py, tests/worker and tests/service run
# RAY_AUTH_TOKEN: tests/deploy/test_cluster.py runs its cluster with it
TESTED_SETTINGS = {"MLSWEEP_DB", "RAY_ADDRESS", "MLSWEEP_API_TOKEN", "MLSWEEP", "RAY_AUTH_TOKEN"}
POSTGRES_IMAGE_SETTINGS = {"POSTGRES_PASSWORD", "POSTGRES_DB"}
TESTED_RAY_FLAGS = {"head", "port", "address", "num-cpus", "include-dashboard", "disable-usage-stats", "block"}


def documents(name):
    return [d for d in yaml.safe_load_all((DEPLOY / name).read_text()) if d]


def check_mlsweep_args(args):
    """The arguments after deploy/start.sh are an mlsweep command line we accept."""
    build_parser().parse_args(list(args))
    assert args[0] in {"serve", "worker"}


def check_ray_start(args):
    assert args[0] == "start"
    for a in args[1:]:
        assert a.startswith("--") and a[2:].split("=")[0] in TESTED_RAY_FLAGS, a


def test_all_files_parse():
    for name in ("docker-compose.yml", "ray-cluster.yaml", "kuberay.yaml"):
        assert documents(name)
    assert (DEPLOY / "start.sh").stat().st_mode & 0o111


def test_compose_names_only_tested_commands_and_settings():
    (compose,) = documents("docker-compose.yml")
    for name, svc in compose["services"].items():
        env = set(svc.get("environment", {}))
        allowed = POSTGRES_IMAGE_SETTINGS if name == "db" else TESTED_SETTINGS
        assert env <= allowed, (name, env - allowed)
        if svc.get("entrypoint") == ["ray"]:
            check_ray_start(svc["command"])
        elif name != "db":
            check_mlsweep_args(svc["command"])
        for port in svc.get("ports", []):
            assert port.startswith("127.0.0.1:"), "publish on loopback only"


def test_ray_cluster_launcher_commands_are_tested_ones():
    (cfg,) = documents("ray-cluster.yaml")
    for key in ("head_start_ray_commands", "worker_start_ray_commands", "setup_commands"):
        for cmd in cfg[key]:
            words = shlex.split(cmd.replace("&&", " && "))
            if any(w.endswith("/ray") for w in words):
                check_ray_start(words[words.index(next(w for w in words if w.endswith("/ray"))) + 1:])
            if "deploy/start.sh" in words:
                rest = words[words.index("deploy/start.sh") + 1:]
                check_mlsweep_args(rest[: rest.index(">")] if ">" in rest else rest)
                assigned = {w.split("=")[0] for w in words if re.match(r"^[A-Z_]+=", w)}
                assert assigned <= TESTED_SETTINGS
            if "./dev" in words:
                assert words[words.index("./dev") + 1] == "test"


def test_kuberay_manifest_names_only_tested_commands_and_settings():
    docs = {d["kind"]: d for d in documents("kuberay.yaml")}
    spec = docs["RayCluster"]["spec"]
    for params in [spec["headGroupSpec"]["rayStartParams"]] + [g["rayStartParams"] for g in spec["workerGroupSpecs"]]:
        assert set(params) <= TESTED_RAY_FLAGS
    (container,) = docs["Deployment"]["spec"]["template"]["spec"]["containers"]
    check_mlsweep_args(container["args"])
    assert {e["name"] for e in container["env"]} <= TESTED_SETTINGS
    assert container["readinessProbe"]["httpGet"]["path"] == "/health"


@pytest.mark.parametrize("line", [x for x in (DEPLOY / "Dockerfile").read_text().splitlines()
                                  if x.startswith(("CMD", "ENTRYPOINT"))])
def test_dockerfile_runs_the_tested_start_script(line):
    import json

    words = json.loads(line.split(" ", 1)[1])
    if line.startswith("ENTRYPOINT"):
        assert words == ["/app/deploy/start.sh"]
    else:
        check_mlsweep_args(words)
