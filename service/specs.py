"""Sweep specs (SPEC §5): validation and expansion into configurations and seeds.

A configuration is one point of the grid (the cartesian product of ``grid``) over
``params`` and the defaults, fully resolved by ``core.params``; its identity is a
hash of everything that determines its trials' results, the version of core's
arithmetic (``core.RESULTS_VERSION``) included.
"""

import hashlib
import itertools
import json
from dataclasses import dataclass
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, StrictInt, field_validator

from core.params import ParameterError, check_env_algorithm, resolve_params
from core.trial import MAX_CURVE_POINTS, MAX_STEPS, RESULTS_VERSION

MAX_SEED = 2**31 - 1
MAX_SEEDS = 100_000


class SpecError(ValueError):
    """A spec that cannot run; ``field`` names the offending part (e.g. ``grid.lambda_w``)."""

    def __init__(self, field: str, message: str) -> None:
        super().__init__(f"{field}: {message}")
        self.field = field
        self.message = message


class SweepSpec(BaseModel):
    """A sweep as submitted (JSON or YAML)."""

    model_config = ConfigDict(extra="forbid")

    name: str = Field(min_length=1, max_length=200)
    env: str
    algorithm: str
    steps: StrictInt = Field(ge=1, le=MAX_STEPS)
    seeds: StrictInt | list[StrictInt] = Field(description="n (seeds 0..n-1) or a list of seeds")
    params: dict[str, Any] = Field(default_factory=dict)
    grid: dict[str, list[Any]] = Field(default_factory=dict)
    curve_points: StrictInt = Field(100, ge=1, le=MAX_CURVE_POINTS)

    @field_validator("seeds")
    @classmethod
    def _seeds(cls, v: int | list[int]) -> int | list[int]:
        if isinstance(v, int):
            if not 1 <= v <= MAX_SEEDS:
                raise ValueError(f"must be from 1 to {MAX_SEEDS}")
            return v
        if not v:
            raise ValueError("must not be empty")
        if len(v) > MAX_SEEDS:
            raise ValueError(f"at most {MAX_SEEDS} seeds")
        if any(not 0 <= s <= MAX_SEED for s in v):
            raise ValueError(f"seeds must be integers from 0 to {MAX_SEED}")
        if len(set(v)) != len(v):
            raise ValueError("seeds must be distinct")
        return v

    @field_validator("grid")
    @classmethod
    def _grid(cls, v: dict[str, list[Any]]) -> dict[str, list[Any]]:
        for name, values in v.items():
            if not values:
                raise ValueError(f"{name}: a grid axis needs at least one value")
        return v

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
        raise SpecError(f"grid.{both[0]}", "is also fixed in params; name it in one place")
    if spec.curve_points > spec.steps:
        raise SpecError("curve_points", "must not exceed steps")
    n_configs = 1
    for values in spec.grid.values():
        n_configs *= len(values)
    seeds = spec.seed_list()
    if n_configs * len(seeds) > max_trials:
        raise SpecError("grid", f"{n_configs:,} configurations x {len(seeds):,} seeds is more than "
                                f"the limit of {max_trials:,} trials")
    names = list(spec.grid)
    configs: list[ExpandedConfig] = []
    seen: set[str] = set()
    for point in itertools.product(*(spec.grid[n] for n in names)):
        given = {**spec.params, **dict(zip(names, point, strict=True))}
        try:
            resolved = resolve_params(spec.env, spec.algorithm, given)
        except ParameterError as e:
            raise SpecError(_where(e.name, spec), e.message) from None
        h = config_hash(spec.env, spec.algorithm, resolved, spec.steps, spec.curve_points)
        if h in seen:
            raise SpecError("grid", "two grid points give the same configuration")
        seen.add(h)
        configs.append(ExpandedConfig(spec.env, spec.algorithm, resolved, spec.steps, spec.curve_points, h))
    return configs, seeds


def _where(name: str, spec: SweepSpec) -> str:
    if name in spec.grid:
        return f"grid.{name}"
    if name in spec.params:
        return f"params.{name}"
    return name
