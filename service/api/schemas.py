"""Pydantic models of every HTTP response (requests: ``service.store.specs.SweepSpec``)."""

from datetime import datetime
from typing import Any, Literal

from pydantic import BaseModel, Field

Status = Literal["pending", "running", "done", "failed", "cancelled"]


class ErrorItem(BaseModel):
    loc: list[str | int] = Field(description="where: the path into the request, e.g. [\"grid\", \"lambda_w\"]")
    msg: str
    type: str = Field(description="what kind of problem; 'spec.relation': values each allowed alone but "
                      "not together, which the request schema cannot say")


class ErrorBody(BaseModel):
    """Every error answer: a sentence naming the problem, and the problems item by item."""

    detail: str
    errors: list[ErrorItem] = Field(default_factory=list)


class Created(BaseModel):
    id: int
    n_configs: int
    n_trials: int


class Progress(BaseModel):
    total: int
    pending: int
    running: int
    done: int
    failed: int
    cancelled: int
    pending_other_version: int = Field(
        0, description="pending trials of another core.RESULTS_VERSION than the service's, which its "
        "workers do not run (submitted before an upgrade, say)")


class SweepOut(BaseModel):
    id: int
    name: str
    status: Status
    spec: dict[str, Any]
    progress: Progress
    created_at: datetime = Field(description="when it was submitted (UTC)")
    finished_at: datetime | None = Field(description="when its last trial ended, or null while any is left")


class SweepList(BaseModel):
    sweeps: list[SweepOut]
    next: int | None = Field(description="pass as ?after= for the next page; null on the last page")


class TrialOut(BaseModel):
    trial_id: int
    config_id: int
    params: dict[str, Any]
    seed: int
    status: Status
    attempts: int
    total_return: float | None
    events: int | None
    seconds: float | None
    node_id: str | None
    error: str | None


class TrialList(BaseModel):
    trials: list[TrialOut]
    next: int | None = Field(description="pass as ?after= for the next page; null on the last page")


class ConfigSummary(BaseModel):
    config_id: int
    params: dict[str, Any]
    n: int
    mean: float | None
    sd: float | None
    se: float | None
    events_mean: float | None
    events_se: float | None


class Results(BaseModel):
    configs: list[ConfigSummary]


class SignificanceRow(BaseModel):
    a: int
    b: int
    n_a: int
    n_b: int
    mean_a: float | None
    mean_b: float | None
    normal_a: bool
    normal_b: bool
    shapiro_p_a: float | None
    shapiro_p_b: float | None
    variance_test: Literal["bartlett", "levene"]
    variance_p: float
    equal_var: bool
    test: Literal["student", "welch"]
    p_value: float
    significant: bool
    p_holm: float = Field(description="p_value adjusted by Holm's step-down method over the rows of this table")
    significant_holm: bool = Field(description="p_holm < alpha")


class Significance(BaseModel):
    alpha: float
    rows: list[SignificanceRow]


class Comparison(BaseModel):
    alpha: float
    sweeps: list[int]
    rows: list[SignificanceRow]
    best: SignificanceRow | None


class Curve(BaseModel):
    config_id: int
    params: dict[str, Any]
    n: int
    mean: list[float]
    se: list[float]


class Curves(BaseModel):
    curves: list[Curve]


class Health(BaseModel):
    status: Literal["ok"]
    database: str
    token_for_writes: bool = Field(description="writes need 'Authorization: Bearer <token>'")
    token_for_reads: bool = Field(description="reads need it too")


class ParameterOut(BaseModel):
    """A parameter a spec may name: its type, default, allowed values and meaning."""

    name: str
    type: Literal["number", "integer", "boolean", "string"]
    default: float | int | bool | str
    meaning: str
    minimum: float | None = Field(None, description="the lowest allowed value (numbers)")
    maximum: float | None = Field(None, description="the highest allowed value (numbers)")
    exclusive_minimum: bool = Field(False, description="the minimum itself is not allowed")
    exclusive_maximum: bool = Field(False, description="the maximum itself is not allowed")
    choices: list[str] | None = Field(None, description="the allowed values (strings)")


class TileVariableOut(BaseModel):
    name: str
    low: float
    high: float
    tiles: int


class EnvironmentOut(BaseModel):
    name: str
    doc: str
    events: str = Field(description="what a trial's events count")
    action: str = Field(description="how the action in [-1, 1] acts")
    type_split: str = Field(description="the natural split of the action space into action types")
    variables: list[TileVariableOut] = Field(description="the tiled state variables and their default tiles")
    offsets: int
    algorithms: dict[str, list[ParameterOut]] = Field(
        description="per algorithm, every parameter a spec for this environment may name")


class Environments(BaseModel):
    envs: list[EnvironmentOut]
