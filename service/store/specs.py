"""Sweep specs (design §5): validation and expansion into configurations and seeds.

A configuration is one point of the grid (the cartesian product of ``grid``) over
``params`` and the defaults, fully resolved by ``core.params``; its identity is a
hash of everything that determines its trials' results, the version of core's
arithmetic (``core.RESULTS_VERSION``) included.
"""

import hashlib
import itertools
import json
from dataclasses import dataclass
from typing import Annotated, Any

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, Strict, WithJsonSchema

from core.envs import ENVIRONMENTS
from core.params import ALGORITHMS, ParameterError, algorithms_of, check_env_algorithm, parameter_table, resolve_params
from core.trial import MAX_CURVE_POINTS, MAX_STEPS, RESULTS_VERSION
from service.errors import SpecError

MAX_SEED = 2**31 - 1
MAX_SEEDS = 100_000

def _whole_number(v: Any) -> Any:
    """JSON does not tell 30 from 30.0, so neither do we; 1.5, "30" and true stay refused."""
    return int(v) if isinstance(v, float) and v.is_integer() else v


# integers as JSON has them (30 or 30.0), in their ranges
Steps = Annotated[int, Strict(), Field(ge=1, le=MAX_STEPS), BeforeValidator(_whole_number)]
CurvePoints = Annotated[int, Strict(), Field(ge=1, le=MAX_CURVE_POINTS), BeforeValidator(_whole_number)]


def _seeds(v: Any) -> int | list[int]:
    """``seeds``: a count n (seeds 0..n-1) or a list of distinct seeds, with one clear message."""
    v = _whole_number(v)
    if isinstance(v, int) and not isinstance(v, bool):
        if not 1 <= v <= MAX_SEEDS:
            raise ValueError(f"a count of seeds must be from 1 to {MAX_SEEDS}")
        return v
    if not isinstance(v, list):
        raise ValueError("must be a count of seeds or a list of seeds")
    seeds = [_whole_number(s) for s in v]
    if not 1 <= len(seeds) <= MAX_SEEDS:
        raise ValueError(f"a list of seeds must have 1 to {MAX_SEEDS} seeds")
    if any(isinstance(s, bool) or not isinstance(s, int) or not 0 <= s <= MAX_SEED for s in seeds):
        raise ValueError(f"seeds must be integers from 0 to {MAX_SEED}")
    if len(set(seeds)) != len(seeds):
        raise ValueError("seeds must be distinct")
    return seeds


SEEDS_SCHEMA = {"anyOf": [
    {"type": "integer", "minimum": 1, "maximum": MAX_SEEDS, "description": "n: seeds 0..n-1"},
    {"type": "array", "items": {"type": "integer", "minimum": 0, "maximum": MAX_SEED}, "minItems": 1,
     "maxItems": MAX_SEEDS, "uniqueItems": True, "description": "distinct seeds"}]}
Seeds = Annotated[int | list[int], BeforeValidator(_seeds), WithJsonSchema(SEEDS_SCHEMA)]
GridAxis = Annotated[list[Any], Field(min_length=1, json_schema_extra={"uniqueItems": True})]


EXAMPLE = {"name": "cart pole: trace decay rates", "env": "cartpole", "algorithm": "double_ac", "steps": 10000,
           "seeds": 30, "params": {"alpha_theta": 0.001, "alpha_w": 0.001, "alpha_r": 0.05},
           "grid": {"lambda_w": [0.9375, 0.75, 0], "lambda_theta": [0.9375, 0.75, 0]}, "curve_points": 100}


def _parameter_variants(schema: dict[str, Any]) -> None:
    """The spec's schema says, for each environment and algorithm, which parameters
    ``params`` and ``grid`` may name and which values each takes (from ``core.params``)."""
    variants = []
    for env in ENVIRONMENTS:
        for algorithm in algorithms_of(env):
            table = {name: p.json_schema() for name, p in parameter_table(env, algorithm).items()}
            axes = {name: {"type": "array", "items": s, "minItems": 1, "uniqueItems": True}
                    for name, s in table.items()}
            variants.append({"properties": {
                "env": {"const": env}, "algorithm": {"const": algorithm},
                "params": {"type": "object", "properties": table, "additionalProperties": False},
                "grid": {"type": "object", "properties": axes, "additionalProperties": False}}})
    schema["anyOf"] = variants
    schema["examples"] = [EXAMPLE]
    schema["properties"]["env"]["enum"] = list(ENVIRONMENTS)
    schema["properties"]["algorithm"]["enum"] = list(ALGORITHMS)


class SweepSpec(BaseModel):
    """A sweep as submitted (JSON or YAML)."""

    model_config = ConfigDict(extra="forbid", json_schema_extra=_parameter_variants)

    name: str = Field(min_length=1, max_length=200)
    env: str
    algorithm: str
    steps: Steps
    seeds: Seeds = Field(description="n (seeds 0..n-1) or a list of distinct seeds")
    params: dict[str, Any] = Field(default_factory=dict)
    grid: dict[str, GridAxis] = Field(default_factory=dict)
    curve_points: CurvePoints = 100

    def seed_list(self) -> list[int]:
        return list(range(self.seeds)) if isinstance(self.seeds, int) else list(self.seeds)


@dataclass(frozen=True)
class ExpandedConfig:
    env: str
    algorithm: str
    params: dict[str, Any]  # resolved: every parameter, defaults included
    steps: int
    curve_points: int
    hash: str
    results_version: int = RESULTS_VERSION


def config_hash(env: str, algorithm: str, params: dict[str, Any], steps: int, curve_points: int,
                results_version: int = RESULTS_VERSION) -> str:
    """A stable content hash: the same work by the same version of core always hashes the same.

    A new parameter changes every hash of its algorithm: give the stored configurations
    its default and their new hash in a migration (as alembic/versions/0002 does).
    """
    canonical = json.dumps({"env": env, "algorithm": algorithm, "params": params, "steps": steps,
                            "curve_points": curve_points, "results_version": results_version},
                           sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(canonical.encode()).hexdigest()


def expand(spec: SweepSpec, max_trials: int) -> tuple[list[ExpandedConfig], list[int]]:
    """The sweep's configurations, in grid order, and its seeds; SpecError names what is wrong."""
    try:
        check_env_algorithm(spec.env, spec.algorithm)
    except ParameterError as e:
        raise SpecError(e.name, e.message) from None
    both = sorted(set(spec.params) & set(spec.grid))
    if both:
        raise SpecError(f"grid.{both[0]}", "is also fixed in params; name it in one place", relation=True)
    if spec.curve_points > spec.steps:
        raise SpecError("curve_points", "must not exceed steps", relation=True)
    n_configs = 1
    for values in spec.grid.values():
        n_configs *= len(values)
    seeds = spec.seed_list()
    if n_configs * len(seeds) > max_trials:
        raise SpecError("grid", f"{n_configs:,} configurations x {len(seeds):,} seeds is more than "
                                f"the limit of {max_trials:,} trials", relation=True)
    names = list(spec.grid)
    configs: list[ExpandedConfig] = []
    seen: set[str] = set()
    for point in itertools.product(*(spec.grid[n] for n in names)):
        given = {**spec.params, **dict(zip(names, point, strict=True))}
        try:
            resolved = resolve_params(spec.env, spec.algorithm, given)
        except ParameterError as e:
            raise SpecError(_where(e.name, spec), e.message, e.relation) from None
        h = config_hash(spec.env, spec.algorithm, resolved, spec.steps, spec.curve_points)
        if h in seen:
            raise SpecError("grid", "two grid points give the same configuration", relation=True)
        seen.add(h)
        configs.append(ExpandedConfig(spec.env, spec.algorithm, resolved, spec.steps, spec.curve_points, h))
    return configs, seeds


def _where(name: str, spec: SweepSpec) -> str:
    if name in spec.grid:
        return f"grid.{name}"
    if name in spec.params:
        return f"params.{name}"
    return name
