"""``run_trial`` of design §4: one configuration, one seed, one compiled loop."""

import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, NamedTuple, TypeVar

import numpy as np
from numba.core import event as numba_events

from core.agents import Agent, run_agent, run_agent_in_process
from core.envs import SHARED, environment
from core.errors import ParameterError
from core.params import THESIS, resolve_params
from core.policy import initial_sigma_preference
from core.thesis_code import code_trial
from core.tiles import TileCoder, make_tile_coder
from core.traces import Group, GroupPlan, History, make_group, make_history, plan_group, trace_length
from core.workspace import Tables, Workspace, fresh_tables, worth_reusing

# The version of run_trial's results.  Bump it with any change to core that gives a
# configuration and seed a different result (tests/core/test_golden.py tells): it is
# part of every configuration's hash, so a results database never mixes two versions'
# trials, and a worker runs only the trials of its own version.
RESULTS_VERSION = 1

MAX_STEPS = 100_000_000
MAX_CURVE_POINTS = 10_000


@dataclass(frozen=True)
class TrialResult:
    total_return: float
    events: int
    curve: np.ndarray
    steps: int
    seconds: float  # wall time of the steps
    cpu_seconds: float | None = None  # CPU time of the thread that ran them (a busy machine does not stretch it)


def trial_streams(seed: int) -> tuple[np.random.Generator, np.random.Generator]:
    """The agent's and the environment's independent generators of a seed."""
    agent, env = np.random.SeedSequence(seed).spawn(2)
    return np.random.Generator(np.random.PCG64(agent)), np.random.Generator(np.random.PCG64(env))


class LearnerPlan(NamedTuple):
    """What the learners of a configuration's trials share whatever their seed."""

    critics: GroupPlan
    actors: GroupPlan
    critic_init: np.ndarray  # each critic's initial weight, on every feature
    actor_init: np.ndarray
    longest: int  # the longer trace, in steps


class Learners(NamedTuple):
    history: History
    critics: Group
    actors: Group
    tables: Tables  # their weights, and the rows a trial writes


def plan_learners(algorithm: str, r: Mapping[str, Any], coder: TileCoder) -> LearnerPlan:
    """The critic and actor groups of an algorithm, with the initial weights of design §3."""
    n = r["n_types"]
    double = algorithm == "double_ac"
    cw = coder.class_weights
    type_cw = np.ones(3) if r.get("type_features") == "binary" else cw
    critic_cw = [cw] * n + ([type_cw] if double and not r["shared_critic"] else [])
    actor_cw = [cw] * (2 * n) + ([type_cw] * n if double else [])
    # every state's mean is the middle of its type's interval and its sigma W/8:
    # a constant per feature, as the active weights sum to the same for every state
    per_feature = 1.0 / float(coder.weights.sum())
    centres = -1.0 + (np.arange(n) + 0.5) * (2.0 / n)
    critic_init = np.zeros(len(critic_cw))
    actor_init = np.zeros(len(actor_cw))
    actor_init[0 : 2 * n : 2] = centres * per_feature
    actor_init[1 : 2 * n : 2] = initial_sigma_preference() * per_feature
    thr = r["trace_threshold"]
    longest = max(trace_length(r["lambda_w"], thr), trace_length(r["lambda_theta"], thr))
    return LearnerPlan(plan_group(np.array(critic_cw), r["lambda_w"], thr),
                       plan_group(np.array(actor_cw), r["lambda_theta"], thr), critic_init, actor_init, longest)


def build_learners(plan: LearnerPlan, coder: TileCoder, workspace: Workspace | None = None) -> Learners:
    """A trial's shared history and its critic and actor groups at their initial weights (on
    tables lent by ``workspace`` where one is given: they mark the rows the trial writes)."""
    tables = (workspace.lend if workspace is not None else fresh_tables)(coder.n_features, plan.critic_init,
                                                                         plan.actor_init)
    history = make_history(coder.n_active, coder.sizes, len(coder.low), plan.longest)
    ring = history.ring_idx.shape[0]
    return Learners(history, make_group(tables.critic_w, plan.critics, ring),
                    make_group(tables.actor_w, plan.actors, ring), tables)


def agent_settings(algorithm: str, r: Mapping[str, Any]) -> Agent:
    """The loop's view of an algorithm and its resolved parameters."""
    return Agent(double=algorithm == "double_ac", n_types=int(r["n_types"]), truncated=bool(r["truncated"]),
                 reset_zero=r["reset_value"] == "zero", variance_scaling=r["actor_step_scaling"] == "variance",
                 alpha_theta=float(r["alpha_theta"]), alpha_w=float(r["alpha_w"]),
                 alpha_theta_hat=float(r.get("alpha_theta_hat", 0.0)), alpha_w_hat=float(r.get("alpha_w_hat", 0.0)),
                 alpha_r=float(r["alpha_r"]), epsilon=float(r.get("epsilon", 0.0)),
                 greedy_first=r.get("greedy_type") == "first", chosen_target=r.get("type_target") == "chosen",
                 shared_critic=bool(r.get("shared_critic", False)))


class Prepared(NamedTuple):
    """A configuration made ready to run: what its trials share whatever their seed, made once
    for every seed of it that a batch runs (``worker.tasks.run_batch``).  Its arrays are read,
    never written, by a trial."""

    env: str
    algorithm: str
    resolved: dict[str, Any]
    coder: TileCoder | None  # None for the thesis code's agents, which tile in their own way
    plan: LearnerPlan | None
    agent: Agent | None
    constants: Any  # the environment's, as its compiled step takes them


def prepare(env: str, algorithm: str, params: Mapping[str, Any] | None) -> Prepared:
    """Resolve and check a configuration, and make what all its trials share; raises
    ParameterError naming the first offending parameter."""
    r = resolve_params(env, algorithm, params)
    if algorithm in THESIS:
        return Prepared(env, algorithm, r, None, None, None, None)
    coder = make_tile_coder(env, r)
    return Prepared(env, algorithm, r, coder, plan_learners(algorithm, r, coder), agent_settings(algorithm, r),
                    environment(env).make_constants(r))


def run_trial(
    env: str,
    algorithm: str,
    params: Mapping[str, Any] | None,
    steps: int,
    seed: int,
    curve_points: int = 100,
    workspace: Workspace | None = None,
) -> TrialResult:
    """Run one trial; the same inputs give bit-identical results in any process.  Trials run
    one after another may share a ``workspace`` (``core.workspace``): the same results, sooner."""
    return run_trial_recorded(env, algorithm, params, steps, seed, curve_points, workspace=workspace)[0]


def run_trial_recorded(
    env: str,
    algorithm: str,
    params: Mapping[str, Any] | None,
    steps: int,
    seed: int,
    curve_points: int = 100,
    record: bool = False,
    workspace: Workspace | None = None,
) -> tuple[TrialResult, np.ndarray]:
    """``run_trial``, and with ``record`` each step's (type, action) as float64[steps, 2]."""
    return run_prepared(prepare(env, algorithm, params), steps, seed, curve_points, record, workspace)


def run_prepared(p: Prepared, steps: int, seed: int, curve_points: int = 100, record: bool = False,
                 workspace: Workspace | None = None) -> tuple[TrialResult, np.ndarray]:
    """``run_trial_recorded`` of a prepared configuration: the same result, without making again
    what its trials share."""
    if isinstance(steps, bool) or not isinstance(steps, int) or not 1 <= steps <= MAX_STEPS:
        raise ParameterError("steps", f"must be an integer from 1 to {MAX_STEPS}")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ParameterError("seed", "must be a non-negative integer")
    if (isinstance(curve_points, bool) or not isinstance(curve_points, int)
            or not 1 <= curve_points <= min(steps, MAX_CURVE_POINTS)):
        raise ParameterError("curve_points", f"must be an integer from 1 to min(steps, {MAX_CURVE_POINTS})")
    if p.coder is None or p.plan is None or p.agent is None:
        return _thesis_trial(p.env, p.algorithm, p.resolved, steps, seed, curve_points, record)
    coder = p.coder
    if workspace is not None and not worth_reusing(steps, coder.n_active, coder.n_features):
        workspace = None
    learners = build_learners(p.plan, coder, workspace)
    agent_rng, env_rng = trial_streams(seed)
    actions = np.zeros((steps if record else 0, 2))
    kernel = run_agent if p.env in SHARED else run_agent_in_process
    try:
        (total, events, curve), seconds, cpu = timed(lambda: kernel(
            p.agent, p.constants, coder, learners.history, learners.critics, learners.actors,
            learners.tables.written, steps, curve_points, agent_rng, env_rng, actions))
    finally:
        if workspace is not None:
            workspace.give_back(learners.tables)
    return TrialResult(float(total), int(events), curve, steps, seconds, cpu), actions


T = TypeVar("T")


class Compiling(numba_events.Listener):
    """The wall and CPU time numba holds its compiler's lock, the outermost hold of nested ones."""

    def __init__(self) -> None:
        self.depth, self.seconds, self.cpu_seconds = 0, 0.0, 0.0
        self._since = (0.0, 0.0)

    def on_start(self, event: numba_events.Event) -> None:
        if self.depth == 0:
            self._since = (time.perf_counter(), time.thread_time())
        self.depth += 1

    def on_end(self, event: numba_events.Event) -> None:
        self.depth -= 1
        if self.depth == 0:
            self.seconds += time.perf_counter() - self._since[0]
            self.cpu_seconds += time.thread_time() - self._since[1]


def timed(steps: Callable[[], T]) -> tuple[T, float, float]:
    """``steps()``, and the wall and CPU seconds it took less numba's compiling meanwhile: a
    process's first trial of a kind compiles its loop or loads it from the cache (10-30 s, 0.4 s),
    no part of what the trial costs (typing its arguments the first time, 20-30 ms, still counts)."""
    compiling = Compiling()
    start, cpu = time.perf_counter(), time.thread_time()
    with numba_events.install_listener("numba:compiler_lock", compiling):
        out = steps()
    seconds, cpu = time.perf_counter() - start, time.thread_time() - cpu
    return out, seconds - compiling.seconds, cpu - compiling.cpu_seconds


def _thesis_trial(env: str, algorithm: str, r: Mapping[str, Any], steps: int, seed: int, curve_points: int,
                  record: bool) -> tuple[TrialResult, np.ndarray]:
    """A trial of the thesis code's own agents (``core.thesis_code``): its streams are
    std::mt19937(seed), as the code's were."""
    (total, events, curve, actions), seconds, cpu = timed(
        lambda: code_trial(env, algorithm, r, steps, seed, curve_points, record))
    return TrialResult(total, events, curve, steps, seconds, cpu), actions
