"""Sweeps: submit, list, show, cancel, and their trials, results, significance and curves."""

import csv
import io
from collections.abc import Callable, Iterator
from typing import Annotated, Any, Literal

import anyio
from fastapi import APIRouter, Query, Request
from fastapi.responses import StreamingResponse
from sqlalchemy.orm import Session

from service.api.deps import (
    PROFILE_POINTS,
    READ,
    READ_ONE,
    After,
    CacheDep,
    ConfigIds,
    Estimator,
    Level,
    Limit,
    Method,
    ReadAuth,
    SettingsDep,
    StoreDep,
    SweepId,
    SweepIds,
    WriteAuth,
    aggregate,
    id_set,
    reading,
    writing,
)
from service.api.errors import error_responses
from service.api.schemas import (
    Comparison,
    Created,
    Curves,
    IntervalSettings,
    Results,
    Significance,
    Status,
    SweepList,
    SweepOut,
    TrialList,
    TrialOut,
    Work,
)
from service.store import costs, estimates, pages, queue, results
from service.store.engine import Store
from service.store.models import Trial
from service.store.pages import get_sweep
from service.store.specs import SweepSpec, expand

router = APIRouter(tags=["sweeps"], dependencies=[ReadAuth])
Alpha = Annotated[float, Query(gt=0, lt=1, description="significance level")]
PAGE_DEFAULT = 1000


def read_sweep(session: Session, sweep_id: int) -> SweepOut:
    return SweepOut(**pages.sweep_view(session, get_sweep(session, sweep_id)))


def machine_speed(request: Request) -> Callable[[], float] | None:
    """This machine's speed (``core.costs.machine_scale``) where the service's trials run here and it
    is known (``mlsweep serve`` on an embedded Ray); else None: the database's trials scale the
    priors."""
    probe = getattr(request.app.state, "prior_scale", None)
    scale = probe() if probe else None
    return (lambda: scale) if scale else None


@router.post("/sweeps", status_code=201, response_model=Created, dependencies=[WriteAuth],
             responses=error_responses(413, 415, 422))
async def submit_sweep(spec: SweepSpec, request: Request, settings: SettingsDep) -> Created:
    configs, seeds = await anyio.to_thread.run_sync(lambda: expand(spec, max_trials=settings.max_trials))
    def submit(s: Session) -> dict[str, Any]:
        sweep = queue.enqueue_sweep(session=s, name=spec.name, spec=spec.model_dump(mode="json"), configs=configs,
                                    seeds=seeds)
        return costs.submitted(s, sweep.id, len(configs), len(configs) * len(seeds), machine_speed(request))

    created = await writing(request, submit)
    if after_submit := getattr(request.app.state, "after_submit", None):  # a dispatcher in this process
        after_submit()
    return Created(**created)


@router.get("/work", response_model=Work, responses=READ_ONE)
async def work_left(request: Request, sweeps: SweepIds) -> Work:
    """The trials of some sweeps that are not done, and the estimate of their work."""
    ids = id_set(sweeps) or ()

    def left(session: Session) -> Work:
        for sweep_id in ids:
            get_sweep(session, sweep_id)  # a 404 names the first that does not exist
        e = costs.estimate(session, ids, machine_speed(request))
        return Work(sweeps=list(ids), to_run=e.trials, estimated_seconds=e.seconds)

    return await reading(request, left)


@router.get("/sweeps", response_model=SweepList, responses=READ)
async def list_sweeps(request: Request, limit: Limit = PAGE_DEFAULT, after: After = 0) -> SweepList:
    page = await reading(request, lambda s: pages.sweep_page(session=s, after=after, limit=limit))
    return SweepList(sweeps=[SweepOut(**fields) for fields in page.items], next=page.next)


@router.get("/sweeps/{sweep_id}", response_model=SweepOut, responses=READ_ONE)
async def show_sweep(request: Request, sweep_id: SweepId) -> SweepOut:
    return await reading(request, lambda s: read_sweep(s, sweep_id))


@router.post("/sweeps/{sweep_id}/cancel", response_model=SweepOut, dependencies=[WriteAuth],
             responses=error_responses(404, 413, 415, 422))  # a body, though none is read, is guarded
async def cancel_sweep(request: Request, sweep_id: SweepId) -> SweepOut:
    def cancel(session: Session) -> SweepOut:
        get_sweep(session, sweep_id)  # a 404 before anything changes
        queue.cancel_sweep(session=session, sweep_id=sweep_id)
        session.expire_all()  # the cancel's UPDATEs bypassed the loaded sweep
        return read_sweep(session, sweep_id)

    return await writing(request, cancel)


TRIAL_FIELDS = ["trial_id", "config_id", "seed", "status", "attempts", "total_return", "events", "seconds",
                "node_id", "error"]


def trial_out(t: Trial, params: dict[str, Any]) -> TrialOut:
    return TrialOut(**pages.trial_fields(t, params))


@router.get("/sweeps/{sweep_id}/trials", response_model=TrialList,
            responses={200: {"content": {"text/csv": {"schema": {"type": "string"}}},
                             "description": "a page of trials (JSON), or every trial (CSV, streamed)"},
                       **READ_ONE})
async def list_trials(request: Request, sweep_id: SweepId, store: StoreDep, limit: Limit = PAGE_DEFAULT,
                      after: After = 0, format: Literal["json", "csv"] = "json",
                      status: Annotated[Status | None, Query(description="only trials with this status "
                                                             "(JSON pages; the CSV has every trial)")] = None,
                      ) -> TrialList | StreamingResponse:
    if format == "csv":
        def parameters(session: Session) -> dict[int, dict[str, Any]]:
            get_sweep(session, sweep_id)
            return pages.sweep_params(session=session, sweep_id=sweep_id)

        params = await reading(request, parameters)
        return StreamingResponse(_csv(store, sweep_id, params), media_type="text/csv",
                                 headers={"Content-Disposition": f'attachment; filename="sweep-{sweep_id}.csv"'})

    def page(session: Session) -> TrialList:
        get_sweep(session, sweep_id)
        p = pages.trial_page(session=session, sweep_id=sweep_id, after=after, limit=limit, status=status)
        return TrialList(trials=[trial_out(t, params) for t, params in p.items], next=p.next)

    return await reading(request, page)


def _csv(store: Store, sweep_id: int, params: dict[int, dict[str, Any]]) -> Iterator[str]:
    """Every trial of the sweep as CSV, a page at a time (constant memory however large)."""
    names = sorted({k for p in params.values() for k in p})
    out = io.StringIO()
    writer = csv.writer(out)
    writer.writerow(TRIAL_FIELDS + names)
    for i, t in enumerate(pages.all_trials(store.read, sweep_id), start=1):
        p = params[t.config_id]
        fields = pages.trial_fields(t, p)
        writer.writerow([fields[f] for f in TRIAL_FIELDS] + [p.get(n) for n in names])
        if i % 1000 == 0:
            yield out.getvalue()
            out.seek(0)
            out.truncate()
    yield out.getvalue()


@router.get("/sweeps/{sweep_id}/results", response_model=Results, responses=READ_ONE)
async def sweep_results(request: Request, sweep_id: SweepId, cache: CacheDep, settings: SettingsDep,
                        ci: Level | None = None,
                        estimator: Annotated[Estimator, Query(description="with ci: the estimate whose interval "
                                                              "is given")] = "mean",
                        method: Annotated[Method, Query(description="with ci: the bootstrap interval's kind")]
                        = "percentile") -> Results:
    if ci is None:
        configs = await reading(request, aggregate(cache, ("results", sweep_id), (sweep_id,),
                                                   lambda s: results.summaries(session=s, sweep_id=sweep_id)))
        return Results(configs=configs)
    reps = settings.bootstrap_reps
    configs = await reading(request, aggregate(
        cache, ("results", sweep_id, ci, estimator, method, reps), (sweep_id,),
        lambda s: estimates.summaries(session=s, sweep_id=sweep_id, estimator=estimator, level=ci, method=method,
                                      reps=reps, max_configs=settings.max_table_configs)))
    return Results(configs=configs, ci=IntervalSettings(level=ci, estimator=estimator, method=method, reps=reps))


@router.get("/sweeps/{sweep_id}/significance", response_model=Significance, responses=READ_ONE)
async def sweep_significance(request: Request, sweep_id: SweepId, cache: CacheDep, settings: SettingsDep,
                             alpha: Alpha = 0.05, configs: ConfigIds = None,
                             top: Annotated[int | None, Query(ge=2, le=1000, description=(
                                 "only the pairs among the k configurations with the highest mean, best first "
                                 "(a sweep of more than MLSWEEP_MAX_TABLE_CONFIGS needs this or configs)"))] = None,
                             ) -> Significance:
    chosen = id_set(configs)
    rows = await reading(request, aggregate(
        cache, ("significance", sweep_id, alpha, chosen, None if chosen else top), (sweep_id,),
        lambda s: results.significance(session=s, sweep_id=sweep_id, alpha=alpha, configs=chosen, top=top,
                                       max_configs=settings.max_table_configs)))
    return Significance(alpha=alpha, rows=rows)


@router.get("/sweeps/{sweep_id}/curves", response_model=Curves, responses=READ_ONE)
async def sweep_curves(request: Request, sweep_id: SweepId, cache: CacheDep, configs: ConfigIds = None) -> Curves:
    chosen = id_set(configs)
    curves = await reading(request, aggregate(
        cache, ("curves", sweep_id, chosen), (sweep_id,),
        lambda s: results.curves(session=s, sweep_id=sweep_id, configs=chosen)))
    return Curves(curves=curves)


@router.get("/compare", response_model=Comparison, responses=READ_ONE)
async def compare(request: Request, cache: CacheDep,
                  sweeps: Annotated[str, Query(pattern=r"^[1-9]\d{0,17},[1-9]\d{0,17}$",
                                               description="two sweep ids: A,B")],
                  settings: SettingsDep, alpha: Alpha = 0.05, ci: Level = 0.95) -> Comparison:
    a, b = (int(x) for x in sweeps.split(","))
    reps = settings.bootstrap_reps

    def both(s: Session) -> dict[str, Any]:  # each sweep's samples read once, for the tests and the estimates
        sa, sb = results.sweep_samples(session=s, sweep_id=a), results.sweep_samples(session=s, sweep_id=b)
        return {**results.compare_samples(sa, sb, alpha),
                **estimates.best_against_best(sa, sb, level=ci, reps=reps, points=PROFILE_POINTS)}

    out = await reading(request, aggregate(cache, ("compare", a, b, alpha, ci, reps), (a, b), both))
    return Comparison(sweeps=[a, b], **out)
