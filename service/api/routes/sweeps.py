"""Sweeps: submit, list, show, cancel, and their trials, results, significance and curves."""

import csv
import io
from collections.abc import Iterator
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Query
from fastapi.responses import StreamingResponse
from sqlalchemy.orm import Session

from service.api.deps import After, Limit, ReadAuth, ReadSession, SettingsDep, StoreDep, SweepDep, SweepId, WriteAuth
from service.api.errors import error_responses
from service.db import pages, queue, results
from service.db.engine import Store
from service.db.models import Sweep, Trial
from service.errors import NotFound
from service.schemas import (
    Comparison,
    Created,
    Curves,
    Progress,
    Results,
    Significance,
    SweepList,
    SweepOut,
    TrialList,
    TrialOut,
)
from service.specs import SweepSpec, expand

router = APIRouter(tags=["sweeps"], dependencies=[ReadAuth])
Alpha = Annotated[float, Query(gt=0, lt=1, description="significance level")]
READ = error_responses(422)
READ_ONE = error_responses(404, 422)
PAGE_DEFAULT = 1000


def sweep_out(sweep: Sweep, status: str, counts: dict[str, int]) -> SweepOut:
    return SweepOut(id=sweep.id, name=sweep.name, status=status, spec=sweep.spec,  # type: ignore[arg-type]
                    progress=Progress(**counts))


def read_sweep(session: Session, sweep: Sweep) -> SweepOut:
    counts = queue.progress(session=session, sweep_id=sweep.id)
    return sweep_out(sweep, queue.derive_status(sweep.status, counts), counts)


@router.post("/sweeps", status_code=201, response_model=Created, dependencies=[WriteAuth],
             responses=error_responses(413, 415, 422))
def submit_sweep(spec: SweepSpec, store: StoreDep, settings: SettingsDep) -> Created:
    configs, seeds = expand(spec, max_trials=settings.max_trials)
    with store.write() as session:
        sweep = queue.enqueue_sweep(session=session, spec=spec, configs=configs, seeds=seeds)
    return Created(id=sweep.id, n_configs=len(configs), n_trials=len(configs) * len(seeds))


@router.get("/sweeps", response_model=SweepList, responses=READ)
def list_sweeps(session: ReadSession, limit: Limit = PAGE_DEFAULT, after: After = 0) -> SweepList:
    page = pages.sweep_page(session=session, after=after, limit=limit)
    return SweepList(sweeps=[sweep_out(*item) for item in page.items], next=page.next)


@router.get("/sweeps/{sweep_id}", response_model=SweepOut, responses=READ_ONE)
def show_sweep(sweep: SweepDep, session: ReadSession) -> SweepOut:
    return read_sweep(session, sweep)


@router.post("/sweeps/{sweep_id}/cancel", response_model=SweepOut, dependencies=[WriteAuth],
             responses=READ_ONE)
def cancel_sweep(sweep_id: SweepId, store: StoreDep) -> SweepOut:
    with store.write() as session:
        sweep = session.get(Sweep, sweep_id)
        if sweep is None:
            raise NotFound(f"sweep {sweep_id} not found")
        queue.cancel_sweep(session=session, sweep_id=sweep_id)
        session.refresh(sweep)
        return read_sweep(session, sweep)


TRIAL_FIELDS = ["trial_id", "config_id", "seed", "status", "attempts", "total_return", "events", "seconds",
                "node_id", "error"]


def trial_out(t: Trial, params: dict[str, Any]) -> TrialOut:
    return TrialOut(trial_id=t.id, config_id=t.config_id, params=params, seed=t.seed,
                    status=t.status, attempts=t.attempts,  # type: ignore[arg-type]
                    total_return=t.total_return, events=t.events, seconds=t.seconds, node_id=t.node_id,
                    error=t.error)


@router.get("/sweeps/{sweep_id}/trials", response_model=TrialList,
            responses={200: {"content": {"text/csv": {"schema": {"type": "string"}}},
                             "description": "a page of trials (JSON), or every trial (CSV, streamed)"},
                       **READ_ONE})
def list_trials(sweep: SweepDep, session: ReadSession, store: StoreDep, limit: Limit = PAGE_DEFAULT,
                after: After = 0, format: Literal["json", "csv"] = "json") -> TrialList | StreamingResponse:
    if format == "csv":
        params = pages.sweep_params(session=session, sweep_id=sweep.id)
        return StreamingResponse(_csv(store, sweep.id, params), media_type="text/csv",
                                 headers={"Content-Disposition": f'attachment; filename="sweep-{sweep.id}.csv"'})
    page = pages.trial_page(session=session, sweep_id=sweep.id, after=after, limit=limit)
    return TrialList(trials=[trial_out(t, p) for t, p in page.items], next=page.next)


def _csv(store: Store, sweep_id: int, params: dict[int, dict[str, Any]]) -> Iterator[str]:
    """Every trial of the sweep as CSV, a page at a time (constant memory however large)."""
    names = sorted({k for p in params.values() for k in p})
    out = io.StringIO()
    writer = csv.writer(out)
    writer.writerow(TRIAL_FIELDS + names)
    for i, t in enumerate(pages.all_trials(store.read, sweep_id), start=1):
        p = params[t.config_id]
        writer.writerow([getattr(trial_out(t, p), f) for f in TRIAL_FIELDS] + [p.get(n) for n in names])
        if i % 1000 == 0:
            yield out.getvalue()
            out.seek(0)
            out.truncate()
    yield out.getvalue()


@router.get("/sweeps/{sweep_id}/results", response_model=Results, responses=READ_ONE)
def sweep_results(sweep: SweepDep, session: ReadSession) -> Results:
    return Results(configs=results.summaries(session=session, sweep_id=sweep.id))


@router.get("/sweeps/{sweep_id}/significance", response_model=Significance, responses=READ_ONE)
def sweep_significance(sweep: SweepDep, session: ReadSession, alpha: Alpha = 0.05) -> Significance:
    return Significance(alpha=alpha, rows=results.significance(session=session, sweep_id=sweep.id, alpha=alpha))


@router.get("/sweeps/{sweep_id}/curves", response_model=Curves, responses=READ_ONE)
def sweep_curves(sweep: SweepDep, session: ReadSession) -> Curves:
    return Curves(curves=results.curves(session=session, sweep_id=sweep.id))


@router.get("/compare", response_model=Comparison, responses=READ_ONE)
def compare(session: ReadSession,
            sweeps: Annotated[str, Query(pattern=r"^[1-9]\d{0,17},[1-9]\d{0,17}$",
                                         description="two sweep ids: A,B")],
            alpha: Alpha = 0.05) -> Comparison:
    a, b = (int(x) for x in sweeps.split(","))
    for sid in (a, b):
        if session.get(Sweep, sid) is None:
            raise NotFound(f"sweep {sid} not found")
    out = results.compare_sweeps(session=session, sweep_a=a, sweep_b=b, alpha=alpha)
    return Comparison(alpha=alpha, sweeps=[a, b], rows=out["rows"], best=out["best"])
