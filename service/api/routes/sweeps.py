"""Sweeps: submit, list, show, cancel, and their trials, results, significance and curves."""

import csv
import io
from typing import Annotated

from fastapi import APIRouter, Query
from fastapi.responses import Response
from sqlalchemy import select

from service.api.deps import ReadAuth, SessionDep, SettingsDep, SweepDep, WriteAuth
from service.db import queue, results
from service.db.models import Config, Sweep, SweepTrial, Trial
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


def sweep_out(session, sweep: Sweep) -> SweepOut:  # type: ignore[no-untyped-def]
    counts = queue.progress(session=session, sweep_id=sweep.id)
    status = queue.refresh_sweep_status(session=session, sweep_id=sweep.id, counts=counts)
    return SweepOut(id=sweep.id, name=sweep.name, status=status, spec=sweep.spec, progress=Progress(**counts))


@router.post("/sweeps", status_code=201, response_model=Created, dependencies=[WriteAuth])
def submit_sweep(spec: SweepSpec, session: SessionDep, settings: SettingsDep) -> Created:
    configs, seeds = expand(spec, max_trials=settings.max_trials)
    sweep = queue.enqueue_sweep(session=session, spec=spec, configs=configs, seeds=seeds)
    return Created(id=sweep.id, n_configs=len(configs), n_trials=len(configs) * len(seeds))


@router.get("/sweeps", response_model=SweepList)
def list_sweeps(session: SessionDep) -> SweepList:
    sweeps = session.scalars(select(Sweep).order_by(Sweep.id)).all()
    return SweepList(sweeps=[sweep_out(session, s) for s in sweeps])


@router.get("/sweeps/{sweep_id}", response_model=SweepOut)
def show_sweep(sweep: SweepDep, session: SessionDep) -> SweepOut:
    return sweep_out(session, sweep)


@router.post("/sweeps/{sweep_id}/cancel", response_model=SweepOut, dependencies=[WriteAuth])
def cancel_sweep(sweep: SweepDep, session: SessionDep) -> SweepOut:
    queue.cancel_sweep(session=session, sweep_id=sweep.id)
    session.refresh(sweep)
    return sweep_out(session, sweep)


@router.get("/sweeps/{sweep_id}/trials", response_model=TrialList,
            responses={200: {"content": {"text/csv": {}}}})
def list_trials(sweep: SweepDep, session: SessionDep,
                format: Annotated[str, Query(pattern="^(json|csv)$")] = "json") -> TrialList | Response:
    rows = session.execute(
        select(Trial, Config.params).join(SweepTrial, SweepTrial.trial_id == Trial.id)
        .join(Config, Config.id == Trial.config_id).where(SweepTrial.sweep_id == sweep.id)
        .order_by(Trial.config_id, Trial.seed)).all()
    trials = [TrialOut(trial_id=t.id, config_id=t.config_id, params=params, seed=t.seed, status=t.status,
                       attempts=t.attempts, total_return=t.total_return, events=t.events, seconds=t.seconds,
                       node_id=t.node_id, error=t.error) for t, params in rows]
    if format == "csv":
        return Response(_csv(trials), media_type="text/csv")
    return TrialList(trials=trials)


def _csv(trials: list[TrialOut]) -> str:
    names = sorted({k for t in trials for k in t.params})
    out = io.StringIO()
    writer = csv.writer(out)
    fields = ["trial_id", "config_id", "seed", "status", "attempts", "total_return", "events", "seconds",
              "node_id", "error"]
    writer.writerow(fields + names)
    for t in trials:
        writer.writerow([getattr(t, f) for f in fields] + [t.params.get(n) for n in names])
    return out.getvalue()


@router.get("/sweeps/{sweep_id}/results", response_model=Results)
def sweep_results(sweep: SweepDep, session: SessionDep) -> Results:
    return Results(configs=results.summaries(session=session, sweep_id=sweep.id))


@router.get("/sweeps/{sweep_id}/significance", response_model=Significance)
def sweep_significance(sweep: SweepDep, session: SessionDep, alpha: Alpha = 0.05) -> Significance:
    return Significance(alpha=alpha, rows=results.significance(session=session, sweep_id=sweep.id, alpha=alpha))


@router.get("/sweeps/{sweep_id}/curves", response_model=Curves)
def sweep_curves(sweep: SweepDep, session: SessionDep) -> Curves:
    return Curves(curves=results.curves(session=session, sweep_id=sweep.id))


@router.get("/compare", response_model=Comparison)
def compare(session: SessionDep,
            sweeps: Annotated[str, Query(pattern=r"^\d+,\d+$", description="two sweep ids: A,B")],
            alpha: Alpha = 0.05) -> Comparison:
    a, b = (int(x) for x in sweeps.split(","))
    for sid in (a, b):
        if session.get(Sweep, sid) is None:
            raise NotFound(f"sweep {sid} not found")
    out = results.compare_sweeps(session=session, sweep_a=a, sweep_b=b, alpha=alpha)
    return Comparison(alpha=alpha, sweeps=[a, b], rows=out["rows"], best=out["best"])
