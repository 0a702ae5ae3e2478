"""The ``mlsweep`` command line: serve, worker, migrate, submit, status, results, reproduce."""

import argparse
import contextlib
import ipaddress
import json
import os
import socket
import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any

import httpx
import yaml

from service.client import ApiError, Client

if TYPE_CHECKING:  # imported where used: `mlsweep submit` should not load the web stack
    from fastapi import FastAPI
    from fastapi.testclient import TestClient

    from service.cli.local import LocalService
    from service.settings import Settings

Hook = Callable[["FastAPI"], None]

DEFAULT_URL = "http://127.0.0.1:8000"


def _settings(args: argparse.Namespace) -> "Settings":
    from service.settings import Settings

    return Settings(**({"db": args.db} if args.db else {}))


def dispatcher_hooks(settings: "Settings", ray_address: str | None) -> tuple[Hook, Hook]:
    """(on_start, on_stop) that run a dispatcher thread in the app's process (an embedded
    service in one process: `reproduce`, tests); it is the database's only dispatcher, so it
    takes back at once what a killed predecessor left running."""
    from service.store.engine import Store, is_sqlite
    from worker.dispatcher import dispatching

    running = contextlib.ExitStack()

    def on_start(app: "FastAPI") -> None:
        store = running.enter_context(contextlib.closing(Store.open(settings.db, pool_size=2)))
        dispatcher = running.enter_context(dispatching(store.writes, settings.lease_seconds, is_sqlite(settings.db),
                                                       ray_address))
        app.state.after_submit = dispatcher.nudge  # the route calls it: a new sweep is claimed at once

    return on_start, lambda app: running.close()


PROBE_FIRST_SECONDS = 10.0  # the longest a dispatcher on an embedded Ray waits for this machine's probe


def dispatcher_process_hooks(settings: "Settings", ray_address: str | None) -> tuple[Hook, Hook]:
    """(on_start, on_stop) that run the dispatcher as a child process of the service; on an
    embedded Ray its trials run on this machine, whose speed a probe measures for the estimates."""
    from worker.child import DispatcherProcess
    from worker.probe import MachineProbe

    child = DispatcherProcess({"MLSWEEP_DB": settings.db, "MLSWEEP_LEASE_SECONDS": str(settings.lease_seconds)},
                              ray_address)
    embedded = not (ray_address or os.environ.get("RAY_ADDRESS"))
    probe: MachineProbe | None = None
    stopping = threading.Event()

    def start_child() -> None:
        if probe is not None:  # measured alone: Ray's start beside it would slow it twofold
            probe.wait(PROBE_FIRST_SECONDS)
        if not stopping.is_set():
            child.start()
            stopping.wait()  # the child dies with the thread that started it (PR_SET_PDEATHSIG)

    starter = threading.Thread(target=start_child, name="dispatcher-start")

    def on_start(app: "FastAPI") -> None:
        nonlocal probe
        if embedded:
            probe = MachineProbe()
            app.state.prior_scale = probe.scale
        starter.start()

    def on_stop(app: "FastAPI") -> None:
        stopping.set()
        if probe is not None:
            probe.stop()
        starter.join()
        child.stop()

    return on_start, on_stop


def cmd_serve(args: argparse.Namespace) -> int:
    import uvicorn

    from service.api.app import create_app
    from service.heap import settle_heap

    settings = _settings(args)
    exposed = not settings.api_token and not is_loopback(args.host)
    if exposed and not args.allow_unauthenticated:
        print(f"mlsweep serve: refusing to listen on {args.host} without MLSWEEP_API_TOKEN: anyone who can "
              "reach it could submit and cancel sweeps. Set MLSWEEP_API_TOKEN (clients send it as "
              "'Authorization: Bearer <token>'), or pass --allow-unauthenticated on a network you trust.",
              file=sys.stderr)
        return 2
    if exposed:
        print(f"mlsweep serve: listening on {args.host} without a token (--allow-unauthenticated): anyone who "
              "can reach it can submit and cancel sweeps", file=sys.stderr, flush=True)
    on_start, on_stop = (None, None) if args.no_dispatcher else dispatcher_process_hooks(settings, args.ray_address)

    def started(app: "FastAPI") -> None:
        if on_start:
            on_start(app)
        settle_heap()  # readers' requests wait out every full collection otherwise

    app = create_app(settings, on_start=started, on_stop=on_stop)
    uvicorn.run(app, host=args.host, port=args.port, log_level="warning")
    return 0


def is_loopback(host: str) -> bool:
    """Whether ``host`` (an address or a name) is reachable from this machine only."""
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        pass
    try:
        addresses = {info[4][0] for info in socket.getaddrinfo(host, None)}
    except OSError:
        return False
    return bool(addresses) and all(ipaddress.ip_address(str(a).split("%")[0]).is_loopback for a in addresses)


def cmd_worker(args: argparse.Namespace) -> int:
    import signal

    from service.store.engine import is_sqlite, make_engine, make_sessionmaker
    from service.store.migrate import upgrade
    from worker.dispatcher import Dispatcher, start_ray, stop_ray

    settings = _settings(args)
    if is_sqlite(settings.db) and not args.sole_dispatcher:
        print("mlsweep worker: with SQLite the dispatcher is the one that `mlsweep serve` starts. Use "
              "PostgreSQL (--db postgresql://...) for separate workers.", file=sys.stderr)
        return 2
    upgrade(settings.db)
    dispatcher = Dispatcher(make_sessionmaker(make_engine(settings.db, pool_size=2)),
                            lease_seconds=settings.lease_seconds, exclusive=args.sole_dispatcher)
    # SIGTERM (systemd, docker stop) and Ctrl-C end the loop, and then Ray is shut down, so
    # that an embedded Ray leaves no process behind (also when they come while Ray starts);
    # trials in flight go back to pending by their lease
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: dispatcher.stop())
    try:
        start_ray(args.ray_address)
        dispatcher.recover()
        print(f"mlsweep worker {dispatcher.name}: dispatching from {settings.db.split('@')[-1]}",
              file=sys.stderr, flush=True)
        dispatcher.run()
    finally:
        stop_ray()
    print(f"mlsweep worker {dispatcher.name}: stopped", file=sys.stderr, flush=True)
    return 0


def cmd_migrate(args: argparse.Namespace) -> int:
    from sqlalchemy import text
    from sqlalchemy.exc import OperationalError

    from service.store.engine import make_engine
    from service.store.migrate import upgrade

    settings = _settings(args)
    engine = make_engine(settings.db)
    deadline = time.monotonic() + args.wait
    while True:  # a database container may still be starting
        try:
            with engine.connect() as conn:
                conn.execute(text("SELECT 1"))
            break
        except OperationalError as e:
            if time.monotonic() > deadline:
                print(f"mlsweep migrate: the database did not answer within {args.wait:g} s: {e}", file=sys.stderr)
                return 1
            time.sleep(1.0)
    engine.dispose()
    upgrade(settings.db)
    print("mlsweep migrate: the database is at the newest schema", file=sys.stderr)
    return 0


def specs_folder() -> Path:
    """The shipped specs: the top-level ``specs/`` of a checkout, or an installed wheel's copy
    (``service/spec_files``, pyproject.toml's package data)."""
    package = Path(__file__).resolve().parents[1]
    installed = package / "spec_files"
    return installed if installed.is_dir() else package.parent / "specs"


THESIS_SPECS = specs_folder() / "thesis"


def scaled(spec: dict[str, Any], seeds: int | None, steps_scale: float) -> dict[str, Any]:
    """A thesis spec with fewer seeds or shorter trials, for a quick look."""
    out = dict(spec)
    if seeds is not None:
        out["seeds"] = seeds
    if steps_scale != 1.0:
        out["steps"] = max(10, round(spec["steps"] * steps_scale))
        out["name"] = f"{spec['name']} [steps x {steps_scale:g}]"
    out["curve_points"] = min(spec.get("curve_points", 100), out["steps"])
    return out


def spec_files(folders: list[Path]) -> dict[str, Path]:
    """The spec files of the folders by id (file name without .json); an id in two folders
    must be the same spec in both (specs/extra repeats a thesis sweep to compare with)."""
    found: dict[str, Path] = {}
    for folder in folders:
        if not folder.is_dir():
            raise ValueError(f"no folder of specs at {folder}")
        for path in sorted(folder.glob("*.json")):
            other = found.setdefault(path.stem, path)
            if other != path and json.loads(other.read_text()) != json.loads(path.read_text()):
                raise ValueError(f"sweep {path.stem} is in {other.parent} and in {folder}, differently")
    return found


def cmd_reproduce(args: argparse.Namespace) -> int:
    from service.analysis.report import fetch, load_comparisons, write_report
    from service.cli.local import LocalService, local_service

    try:
        specs = spec_files([Path(d) for d in args.specs or [THESIS_SPECS]])
    except ValueError as e:
        print(f"mlsweep reproduce: {e}", file=sys.stderr)
        return 2
    known = sorted(specs)
    ids = args.ids or known
    unknown = [i for i in ids if i not in known]
    if unknown:
        print(f"mlsweep reproduce: unknown sweep {', '.join(unknown)}; known: {', '.join(known)}", file=sys.stderr)
        return 2
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    start = time.monotonic()
    kept = args.url or out / "mlsweep.db"
    with contextlib.ExitStack() as stack, _interruptible(f"finished trials are kept in {kept}; "
                                                          "the same command resumes"):
        client: Client | LocalService
        if args.url:
            client = Client(args.url)
        else:  # the store and a dispatcher in this process, on SQLite in the output folder
            client = stack.enter_context(local_service(f"sqlite:///{out / 'mlsweep.db'}"))
            print(f"estimates for this machine: {_machine()}", file=sys.stderr)
        submitted = {}
        for i in ids:
            spec = scaled(json.loads(specs[i].read_text()), args.seeds, args.steps_scale)
            created = client.submit(spec)
            submitted[i] = created["id"]
            print(f"{i}: sweep {submitted[i]}, {_work(created)}", file=sys.stderr)
        print(f"all: {_work(client.work(list(submitted.values())))} (a trial shared by sweeps runs once)",
              file=sys.stderr)
        wait_for_sweeps(client, list(submitted.values()))
        data = {i: fetch(client, i, sid) for i, sid in submitted.items()}
    wall = time.monotonic() - start
    header = (f"Sweeps: {', '.join(ids)}; seeds {args.seeds or 'as specified'}, steps x {args.steps_scale:g}; "
              f"this invocation's wall time {wall / 60:.1f} min on {os.cpu_count()} CPUs (trials already in the "
              "database are not run again).")
    path = write_report(data, out, header, load_comparisons(specs_folder() / "comparisons.yaml"))
    print(f"report: {path} ({wall / 60:.1f} min)")
    return 0


def committed_load(results: Path) -> Callable[[str, list[str]], dict[str, Any]]:
    """What a findings block reads: a results subfolder's committed sweeps by spec id."""
    from service.cli.local import committed_sweeps

    shared = spec_files([specs_folder() / d for d in ("thesis", "extra", "next", "thesis-code-ablation")])
    own = {"thesis-code": spec_files([specs_folder() / "thesis-code"])}  # the thesis' ids, the code's agents

    def load(folder: str, keys: list[str]) -> dict[str, Any]:
        specs = own.get(folder, shared)
        return committed_sweeps(results / folder / "mlsweep.db", {k: specs[k] for k in keys})
    return load


def cmd_findings(args: argparse.Namespace) -> int:
    from service.analysis.findings import rewrite

    results = Path(args.results)
    readme = results / "README.md"
    if not readme.is_file():
        print(f"mlsweep findings: no {readme}", file=sys.stderr)
        return 2
    try:
        text = rewrite(readme, committed_load(results))
    except (KeyError, LookupError) as e:
        print(f"mlsweep findings: {e}", file=sys.stderr)
        return 2
    if args.check:
        if text != readme.read_text():
            print(f"mlsweep findings: {readme} differs from its databases; run mlsweep findings", file=sys.stderr)
            return 1
        return 0
    readme.write_text(text)
    print(f"findings: {readme}")
    return 0


@contextlib.contextmanager
def _interruptible(resume: str) -> Iterator[None]:
    """Ctrl-C ends a long wait with a hint, not a traceback (which Ray's exception hook
    would try to report to a cluster that the same Ctrl-C is taking down)."""
    try:
        yield
    except KeyboardInterrupt:
        print(f"\nmlsweep: interrupted; {resume}", file=sys.stderr)
        raise SystemExit(130) from None


def embedded_service(db: str, lease_seconds: float = 60.0) -> "TestClient":
    """The app and its dispatcher in this process, as an HTTP client (use it as a context)."""
    from fastapi.testclient import TestClient

    from service.api.app import create_app
    from service.settings import Settings

    settings = Settings(db=db, lease_seconds=lease_seconds)
    on_start, on_stop = dispatcher_hooks(settings, None)
    return TestClient(create_app(settings, on_start=on_start, on_stop=on_stop))


class BadInput(ValueError):
    """What the user gave cannot be used (a file, a spec): the CLI says why and exits 2."""


def load_spec(path: str) -> dict[str, Any]:
    try:
        text = sys.stdin.read() if path == "-" else Path(path).read_text()
        spec = yaml.safe_load(text)  # YAML is a superset of JSON
    except (OSError, UnicodeDecodeError) as e:
        raise BadInput(f"cannot read {path}: {e}") from None
    except yaml.YAMLError as e:
        raise BadInput(f"{path} is neither JSON nor YAML: {e}") from None
    if not isinstance(spec, dict):
        raise BadInput(f"{path}: a spec is a mapping (JSON object)")
    return spec


class Progress:
    """A progress bar redrawn in place on a terminal; in a log (stderr not a terminal),
    a line when the count has moved, at most every ``every`` seconds, and the last one."""

    def __init__(self, every: float = 30.0) -> None:
        self.tty = sys.stderr.isatty()
        self.every = every
        self.last: tuple[str, float] | None = None
        self.drawn = 0  # the longest line redrawn on the terminal, whose end a shorter one blanks

    def show(self, p: dict[str, int], finished: bool, left: str = "") -> None:
        bar = _bar(p, left)
        if self.tty:
            self.drawn = max(self.drawn, len(bar))
            print("\r" + bar.ljust(self.drawn), end="\n" if finished else "", file=sys.stderr, flush=True)
            return
        now = time.monotonic()
        if finished or self.last is None or (bar != self.last[0] and now - self.last[1] >= self.every):
            print(bar, file=sys.stderr, flush=True)
            self.last = (bar, now)


ENDED = ("done", "failed", "cancelled")  # a sweep's statuses that no longer change


def wait_for_sweeps(client: "Client | LocalService", sweep_ids: list[int],
                    refresh: float = 30.0) -> list[dict[str, Any]]:
    """Poll the sweeps, showing their trials' progress summed, until every one has ended; with
    the time left, the work not done at the costs the finished trials measured, asked again every
    ``refresh`` seconds: a machine's speed drifts (25-30 % within half an hour on a shared VM of
    ours), and the estimate printed before the run cannot know it."""
    progress = Progress()
    left, asked = "", -refresh
    ended: dict[int, dict[str, Any]] = {}  # asked no more: a reproduction's 14 views a second were 2 % of a CPU
    while True:
        sweeps = [ended.get(i) or client.sweep(i) for i in sweep_ids]
        ended.update((i, s) for i, s in zip(sweep_ids, sweeps, strict=True) if s["status"] in ENDED)
        total = {k: sum(s["progress"][k] for s in sweeps) for k in sweeps[0]["progress"]}
        finished = len(ended) == len(sweep_ids)
        if not finished and time.monotonic() - asked >= refresh:
            left, asked = _left(client.work(sweep_ids)), time.monotonic()
        progress.show(total, finished, "" if finished else left)
        if finished:
            return sweeps
        time.sleep(1.0)


def _machine() -> str:
    """What the estimates take this machine's speed to be (``core.costs.machine_scale``)."""
    from core.costs import PRIORS, host_cpu, machine_priors, machine_scale

    cpu = host_cpu()
    if cpu in PRIORS:
        return f"{cpu}, the priors of its kind of CPU (the speed full reproductions ran at there)"
    scale = machine_scale()
    return (f"{cpu}, no priors of its own: the default priors scaled by its probe, "
            f"{scale * machine_priors().probe_seconds:.4f} s, {scale:.2f} times theirs")


def _left(estimate: dict[str, Any]) -> str:
    """The work not done on this machine's CPUs, as the progress bar shows it."""
    cpus = os.cpu_count() or 1
    return f"~{_duration(estimate['estimated_seconds'] / cpus)} left on {cpus} CPUs" if estimate["to_run"] else ""


def _work(estimate: dict[str, Any]) -> str:
    """Trials to run and their estimated work, as a submit prints it."""
    seconds = estimate["estimated_seconds"]
    cpus = os.cpu_count() or 1
    return (f"{estimate['to_run']:,} to run, about {_duration(seconds)} of work on one CPU "
            f"({_duration(seconds / cpus)} on {cpus} like this machine's)")


def _duration(seconds: float) -> str:
    return (f"{seconds / 3600:.2f} h" if seconds >= 3600 else f"{seconds / 60:.1f} min" if seconds >= 60
            else f"{seconds:.0f} s")


def _bar(p: dict[str, int], left: str = "", width: int = 30) -> str:
    finished = p["done"] + p["failed"] + p["cancelled"]
    filled = int(width * finished / max(1, p["total"]))
    other = f", {p['pending_other_version']} of another results version" if p.get("pending_other_version") else ""
    return (f"[{'#' * filled}{'.' * (width - filled)}] {finished}/{p['total']} "
            f"(running {p['running']}, failed {p['failed']}{other}{', ' + left if left else ''})")


def cmd_submit(args: argparse.Namespace) -> int:
    client = Client(args.url)
    created = client.submit(load_spec(args.spec))
    print(f"sweep {created['id']}: {created['n_configs']} configurations, {created['n_trials']} trials; "
          f"{_work(created)}")
    if not args.wait:
        return 0
    with _interruptible(f"the sweep goes on; `mlsweep status {created['id']}` follows it"):
        (sweep,) = wait_for_sweeps(client, [created["id"]])
    print_results(client, created["id"], 0.05)
    return 0 if sweep["status"] == "done" else 1


def cmd_status(args: argparse.Namespace) -> int:
    sweep = Client(args.url).sweep(args.id)
    print(f"sweep {sweep['id']} {sweep['name']!r}: {sweep['status']}  {_bar(sweep['progress'])}")
    if sweep["progress"].get("pending_other_version"):
        print(f"{sweep['progress']['pending_other_version']} pending trials are of another version of mlsweep's"
              " results (core.RESULTS_VERSION) than the service's, whose workers do not run them: run a worker"
              " of their version, or submit the spec again to run them with this one")
    return 0


def _varying(configs: list[dict[str, Any]]) -> list[str]:
    names = sorted({k for c in configs for k in c["params"]})
    return [n for n in names if len({json.dumps(c["params"].get(n)) for c in configs}) > 1]


def print_results(client: "Client | LocalService", sweep_id: int, alpha: float) -> None:
    configs = client.results(sweep_id)
    varying = _varying(configs)
    head = ["config"] + varying + ["n", "mean", "se", "events"]
    rows = [[str(c["config_id"])] + [str(c["params"][v]) for v in varying]
            + [str(c["n"]), _num(c["mean"]), _num(c["se"]), _num(c["events_mean"])] for c in configs]
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(head)] if rows else [len(h) for h in head]
    print("  ".join(h.rjust(w) for h, w in zip(head, widths, strict=True)))
    for r in rows:
        print("  ".join(x.rjust(w) for x, w in zip(r, widths, strict=True)))
    sig = client.significance(sweep_id, alpha)
    same = [(r["a"], r["b"]) for r in sig["rows"] if not r["significant"]]
    print(f"of {len(sig['rows'])} pairwise comparisons (alpha {alpha}), {len(same)} are not significantly"
          f" different" + (": " + ", ".join(f"{a}-{b}" for a, b in same) if same else ""))


def _num(x: float | None) -> str:
    return "-" if x is None else f"{x:.4g}"


def cmd_results(args: argparse.Namespace) -> int:
    print_results(Client(args.url), args.id, args.alpha)
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="mlsweep", description="Sweeps of multilevel-action RL experiments.")
    sub = parser.add_subparsers(dest="command", required=True)

    serve = sub.add_parser("serve", help="the HTTP service with its dispatcher")
    serve.add_argument("--db", help="database URL (default MLSWEEP_DB or sqlite:///mlsweep.db)")
    serve.add_argument("--host", default="127.0.0.1")
    serve.add_argument("--port", type=int, default=8000)
    serve.add_argument("--ray-address", help="a Ray cluster (default RAY_ADDRESS, else an embedded Ray)")
    serve.add_argument("--no-dispatcher", action="store_true", help="serve the API only")
    serve.add_argument("--allow-unauthenticated", action="store_true",
                       help="listen on a non-loopback address without MLSWEEP_API_TOKEN (a trusted network)")
    serve.set_defaults(fn=cmd_serve)

    worker = sub.add_parser("worker", help="a dispatcher alone, for more machines (PostgreSQL)")
    worker.add_argument("--db")
    worker.add_argument("--ray-address")
    # the one `mlsweep serve` starts: the database's only dispatcher (SQLite allowed; what a
    # killed predecessor left running goes back to pending at once)
    worker.add_argument("--sole-dispatcher", action="store_true", help=argparse.SUPPRESS)
    worker.set_defaults(fn=cmd_worker)

    migrate = sub.add_parser("migrate", help="wait for the database, then upgrade it to the newest schema")
    migrate.add_argument("--db")
    migrate.add_argument("--wait", type=float, default=0.0, help="seconds to wait for the database to answer")
    migrate.set_defaults(fn=cmd_migrate)

    submit = sub.add_parser("submit", help="submit a sweep spec (JSON or YAML; - for stdin)")
    submit.add_argument("spec")
    submit.add_argument("--url", default=DEFAULT_URL)
    submit.add_argument("--wait", action="store_true", help="show progress, then the results")
    submit.set_defaults(fn=cmd_submit)

    status = sub.add_parser("status", help="a sweep's status and progress")
    status.add_argument("id", type=int)
    status.add_argument("--url", default=DEFAULT_URL)
    status.set_defaults(fn=cmd_status)

    res = sub.add_parser("results", help="a sweep's results table and significance summary")
    res.add_argument("id", type=int)
    res.add_argument("--url", default=DEFAULT_URL)
    res.add_argument("--alpha", type=float, default=0.05)
    res.set_defaults(fn=cmd_results)

    rep = sub.add_parser("reproduce", help="run the thesis' sweeps and write a report")
    rep.add_argument("ids", nargs="*", help="sweep ids of specs/thesis (default: all)")
    rep.add_argument("--seeds", type=int, help="seeds per configuration (default: the spec's 30)")
    rep.add_argument("--steps-scale", type=float, default=1.0, help="scale every trial's steps")
    rep.add_argument("--url", help="a running service (default: an embedded one)")
    rep.add_argument("--out", required=True, help="the report's folder")
    rep.add_argument("--specs", action="append",
                     help="a folder of specs; repeat it for more (default: specs/thesis)")
    rep.set_defaults(fn=cmd_reproduce)

    find = sub.add_parser("findings", help="rewrite the findings blocks of a results README from its databases")
    find.add_argument("--results", default="docs/results", help="the results folder (its README.md and databases)")
    find.add_argument("--check", action="store_true", help="write nothing; exit 1 if a block is not what its data say")
    find.set_defaults(fn=cmd_findings)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Every error is reported one way: a line on stderr, then exit 2 for bad input (a file,
    a spec, an argument the service refuses: any 4xx) and 1 for a failure (the service did
    not answer, or answered 5xx)."""
    args = build_parser().parse_args(argv)
    try:
        return int(args.fn(args))
    except BadInput as e:
        print(f"mlsweep: {e}", file=sys.stderr)
        return 2
    except ApiError as e:
        print(f"mlsweep: {e}", file=sys.stderr)
        return 2 if 400 <= e.status < 500 else 1
    except httpx.HTTPError as e:
        where = getattr(args, "url", None) or "the service"
        print(f"mlsweep: {where} did not answer ({type(e).__name__}: {e}); is `mlsweep serve` running?",
              file=sys.stderr)
        return 1

