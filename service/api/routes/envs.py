"""The catalogue of environments and algorithms with their parameters, from the registry."""

from fastapi import APIRouter

from core.checks import JSON_TYPES, Choice, Param, Range
from core.envs import ENVIRONMENTS
from core.params import algorithms_of, parameter_table
from service.api.deps import ReadAuth
from service.api.errors import error_responses
from service.api.schemas import EnvironmentOut, Environments, ParameterOut, TileVariableOut

router = APIRouter(tags=["envs"], dependencies=[ReadAuth])


def parameter_out(p: Param) -> ParameterOut:
    out = ParameterOut(name=p.name, type=JSON_TYPES[p.kind], default=p.default, meaning=p.doc)
    if isinstance(p.check, Range):
        out.minimum, out.maximum = p.check.low, p.check.high
        out.exclusive_minimum, out.exclusive_maximum = p.check.low_open, p.check.high_open
    if isinstance(p.check, Choice):
        out.choices = list(p.check.choices)
    return out


@router.get("/envs", response_model=Environments, responses=error_responses())
async def list_envs() -> Environments:
    """Every environment and algorithm with every parameter a spec may name."""
    return Environments(envs=[
        EnvironmentOut(name=e.name, doc=e.doc, events=e.events, action=e.action, type_split=e.type_split,
                       variables=[TileVariableOut(name=v.name, low=v.low, high=v.high, tiles=v.tiles)
                                  for v in e.variables],
                       offsets=e.offsets,
                       algorithms={a: [parameter_out(p) for p in parameter_table(e.name, a).values()]
                                   for a in algorithms_of(e.name)})
        for e in ENVIRONMENTS.values()])
