"""A sweep's interval estimates beyond its results: the probability that one configuration
beats another, performance profiles, and how much the result depends on each parameter."""

from typing import Annotated

from fastapi import APIRouter, Query, Request

from service.api.deps import (
    PROFILE_POINTS,
    READ_ONE,
    CacheDep,
    Estimator,
    Level,
    ReadAuth,
    SettingsDep,
    SomeConfigIds,
    SweepId,
    aggregate,
    id_set,
    reading,
)
from service.api.schemas import Improvement, Profiles, Sensitivity
from service.store import estimates

router = APIRouter(tags=["estimates"], dependencies=[ReadAuth])
ConfigId = Annotated[int, Query(ge=1, le=2**62, description="a configuration of the sweep")]
Bound = Annotated[float | None, Query(ge=-1e300, le=1e300, description="an end of the thresholds (default: the "
                                      "lowest / highest return among the configurations)")]


@router.get("/sweeps/{sweep_id}/improvement", response_model=Improvement, responses=READ_ONE)
async def sweep_improvement(request: Request, sweep_id: SweepId, a: ConfigId, b: ConfigId, cache: CacheDep,
                            settings: SettingsDep, ci: Level = 0.95) -> Improvement:
    reps = settings.bootstrap_reps
    out = await reading(request, aggregate(
        cache, ("improvement", sweep_id, a, b, ci, reps), (sweep_id,),
        lambda s: estimates.improvement(session=s, sweep_id=sweep_id, a=a, b=b, level=ci, reps=reps)))
    return Improvement(**out)


@router.get("/sweeps/{sweep_id}/profile", response_model=Profiles, responses=READ_ONE)
async def sweep_profile(request: Request, sweep_id: SweepId, cache: CacheDep, settings: SettingsDep,
                        configs: SomeConfigIds,
                        ci: Level = 0.95,
                        points: Annotated[int, Query(ge=2, le=1000, description="how many thresholds")]
                        = PROFILE_POINTS,
                        low: Bound = None, high: Bound = None) -> Profiles:
    chosen = id_set(configs) or ()
    reps = settings.bootstrap_reps
    out = await reading(request, aggregate(
        cache, ("profile", sweep_id, chosen, ci, points, low, high, reps), (sweep_id,),
        lambda s: estimates.sweep_profiles(session=s, sweep_id=sweep_id, configs=chosen, level=ci, reps=reps,
                                           points=points, low=low, high=high)))
    return Profiles(**out)


@router.get("/sweeps/{sweep_id}/sensitivity", response_model=Sensitivity, responses=READ_ONE)
async def sweep_sensitivity(request: Request, sweep_id: SweepId, cache: CacheDep, settings: SettingsDep,
                            estimator: Estimator = "mean", ci: Level = 0.95) -> Sensitivity:
    reps = settings.bootstrap_reps
    out = await reading(request, aggregate(
        cache, ("sensitivity", sweep_id, estimator, ci, reps), (sweep_id,),
        lambda s: estimates.sensitivity(session=s, sweep_id=sweep_id, estimator=estimator, level=ci, reps=reps,
                                        max_configs=settings.max_table_configs)))
    return Sensitivity(**out)
