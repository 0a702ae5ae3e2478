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
    to_run: int = Field(description="trials not already in the database (the others are not run again)")
    estimated_seconds: float = Field(
        description="the work of those trials on one CPU, at the cost per step the database's newest finished "
                    "trials of each environment and algorithm measured (priors where none has finished)")


class Work(BaseModel):
    sweeps: list[int]
    to_run: int = Field(description="the sweeps' trials not done yet, each once however many of the sweeps hold it")
    estimated_seconds: float = Field(description="their work on one CPU (as `Created.estimated_seconds`)")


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
    seconds: float | None = Field(description="wall time of the trial's steps")
    cpu_seconds: float | None = Field(description="their CPU time (none for trials stored before it was kept)")
    node_id: str | None
    error: str | None


class TrialList(BaseModel):
    trials: list[TrialOut]
    next: int | None = Field(description="pass as ?after= for the next page; null on the last page")


class IntervalOut(BaseModel):
    """An estimate and its bootstrap confidence interval (all null for no values; low = high =
    estimate where no resample can differ, e.g. a constant sample)."""

    estimate: float | None
    low: float | None
    high: float | None


DIVERGED = ("a run whose learning diverged has a non-finite total return (null in a trial): a mean, a "
            "t-test or an interval of a sample with one is null, and orderings rank it below every finite run")


class ConfigSummary(BaseModel):
    config_id: int
    params: dict[str, Any]
    n: int
    mean: float | None = Field(description="null for no done trial, or a diverged run among them")
    sd: float | None
    se: float | None
    diverged: int = Field(description=f"how many of the n runs diverged ({DIVERGED})")
    events_mean: float | None
    events_se: float | None
    ci: IntervalOut | None = Field(None, description="with ?ci=: the estimator's (?estimator=) value over the "
                                   "seeds and its bootstrap interval")


class IntervalSettings(BaseModel):
    level: float = Field(description="the intervals' confidence level (?ci=)")
    estimator: Literal["mean", "iqm"] = Field(description="mean, or the interquartile mean (the middle half)")
    method: Literal["percentile", "bca"] = Field(description="percentile (rliable's) or BCa bootstrap")
    reps: int = Field(description="resamples of the seeds (MLSWEEP_BOOTSTRAP_REPS); each configuration's "
                      "draws are seeded by its id, so an interval is the same at every call")


class Results(BaseModel):
    configs: list[ConfigSummary]
    ci: IntervalSettings | None = Field(None, description="how the intervals were computed; null without ?ci=")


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
    variance_test: Literal["bartlett", "levene", "none"]
    variance_p: float | None
    equal_var: bool
    test: Literal["student", "welch", "diverged"] = Field(description=f"'diverged': no test ({DIVERGED})")
    p_value: float | None
    significant: bool
    p_holm: float | None = Field(description="p_value adjusted by Holm's step-down method over the rows of this "
                                 "table whose test is defined")
    significant_holm: bool = Field(description="p_holm < alpha")
    p_bh: float | None = Field(description="p_value adjusted by Benjamini and Hochberg's method (the false "
                               "discovery rate) over the rows of this table whose test is defined")
    significant_bh: bool = Field(description="p_bh < alpha")
    p_improvement: float | None = Field(description="P(a run of a returns more than one of b), ties counted "
                                        "half, a diverged run below every finite one; null if either has no "
                                        "done trial")


class Significance(BaseModel):
    alpha: float
    rows: list[SignificanceRow]


class Improvement(BaseModel):
    """The probability of improvement (Agarwal et al. 2021): how likely a run of a beats one of b."""

    a: int
    b: int
    n_a: int
    n_b: int
    level: float
    probability: float | None = Field(description="P(X_a > X_b) + P(X_a = X_b) / 2 over the done trials")
    low: float | None = Field(description="its bootstrap interval (a's and b's seeds resampled independently)")
    high: float | None


class Profile(BaseModel):
    config_id: int
    params: dict[str, Any]
    n: int
    fraction: list[float | None] = Field(description="the fraction of its runs returning more than each threshold")
    low: list[float | None] = Field(description="the bootstrap band of that fraction, threshold by threshold")
    high: list[float | None]


class Profiles(BaseModel):
    """Performance profiles (Agarwal et al. 2021): a run-score distribution per configuration."""

    level: float
    thresholds: list[float]
    profiles: list[Profile]


class Comparison(BaseModel):
    alpha: float
    sweeps: list[int]
    rows: list[SignificanceRow]
    best: SignificanceRow | None
    best_improvement: Improvement | None = Field(description="the best of A against the best of B, with its "
                                                 "interval (?ci=)")
    profiles: Profiles | None = Field(description="the performance profiles of the two best configurations")


class SensitivityValue(BaseModel):
    value: Any
    config_id: int | None = Field(description="the best configuration having this value (the other parameters "
                                  "tuned); null if none has run")
    estimate: float | None
    low: float | None
    high: float | None


class SensitivityParameter(BaseModel):
    name: str
    values: list[SensitivityValue]
    spread: IntervalOut = Field(description="the highest best minus the lowest, across the values, with its "
                                "interval (every configuration's seeds resampled and the best chosen again)")


class Sensitivity(BaseModel):
    """How much the result depends on each swept parameter (Patterson et al. 2024)."""

    estimator: Literal["mean", "iqm"]
    level: float
    parameters: list[SensitivityParameter]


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
    max_table_configs: int = Field(description="the most configurations a whole-sweep table is computed for "
                                   "(significance, intervals, sensitivity; MLSWEEP_MAX_TABLE_CONFIGS)")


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
