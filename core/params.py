"""The flat parameter namespace of design §1–§3: names, defaults, checks.

A sweep spec may name any agent, environment or tile-coding parameter; this
module is the one place that knows which names exist, which apply to which
environment and algorithm, what their defaults are and what values are allowed.
The environments declare their own (``core.envs``); the agents' are here.
``resolve_params`` turns a partial mapping into the full, validated set that
``run_trial`` and the results database store.
"""

from collections.abc import Mapping
from typing import Any

from core.checks import (
    Param,
    Range,
    anything,
    int_range,
    non_negative,
    one_of,
    positive,
    unit_closed,
    unit_open,
    unit_open_right,
)
from core.envs import ENVIRONMENTS, environment
from core.errors import ParameterError
from core.thesis_code import AGENTS as THESIS_AGENTS
from core.thesis_code import ENVS as THESIS_ENVS
from core.thesis_code import SWITCHES

CORRECT = ("ac", "double_ac", "catv")
THESIS = tuple(THESIS_AGENTS)  # the thesis' own code, bugs and all, on its own environments (design §13)
ALGORITHMS = CORRECT + THESIS


def algorithms_of(env: str) -> tuple[str, ...]:
    """The algorithms that run on an environment."""
    return ALGORITHMS if env in THESIS_ENVS else CORRECT

# The largest weight table a trial may allocate (float64 entries, all learners):
# a guard against grids that would exhaust a worker's memory.
MAX_WEIGHTS = 20_000_000


_AGENT = [
    Param("alpha_theta", 0.001, float, positive, "low-level actor step size"),
    Param("alpha_w", 0.001, float, positive, "low-level critic step size"),
    Param("alpha_r", 0.05, float, positive, "average-reward step size"),
    Param("lambda_theta", 0.75, float, unit_open_right, "actor trace decay"),
    Param("lambda_w", 0.9375, float, unit_open_right, "critic trace decay"),
    Param("truncated", False, bool, anything, "truncated normal (true) or clipped normal (false)"),
    Param("n_types", 2, int, int_range(1, 16), "number of action types"),
    Param("trace_threshold", 0.05, float, unit_open, "trace truncation: L = ceil(ln thr / ln lambda)"),
    Param("actor_step_scaling", "variance", str, one_of("variance", "none"),
          "scale the actor step by the sampling variance"),
    Param("reset_value", "bootstrap", str, one_of("bootstrap", "zero"),
          "V(s') at a terminal transition: the fresh start state's value, or 0"),
]
_SINGLE_LEVEL = Param("n_types", 1, int, Range("algorithm 'ac' is single-level: n_types must be 1", 1, 1),
                      "number of action types (one: single-level)")
_DOUBLE_AC = [
    Param("alpha_theta_hat", 0.01, float, positive, "high-level (action-type) actor step size"),
    Param("alpha_w_hat", 0.001, float, positive, "high-level critic step size"),
    Param("type_features", "binary", str, one_of("binary", "weighted"),
          "features of the type level: binary tiles, or the weighted ones of §2"),
    Param("shared_critic", False, bool, anything,
          "one critic for both levels: the type-level actor learns from the chosen type's TD error (no w_hat)"),
]
_CATV = [
    Param("epsilon", 0.1, float, unit_closed, "action-type exploration"),
    Param("greedy_type", "argmax", str, one_of("argmax", "first"),
          "the greedy type, in the choice and the TD target: the critics' argmax, or always the first "
          "(the thesis' code, whose NaN comparison never picked another; design §0)"),
    Param("type_target", "greedy", str, one_of("greedy", "chosen"),
          "the type whose value the TD error bootstraps from: the greedy one at s' (Algorithm 2), or the one "
          "chosen at s' and taken next (SARSA over types)"),
]

_TILES_COMMON = [
    Param("tile_weight_exponent", 0.5, float, non_negative,
          "feature weight T_S^-exponent before normalising"),
    Param("normalize_features", True, bool, anything, "unit-norm weighted features (false: binary)"),
]

def _named(params: list[Param], *names: str) -> list[Param]:
    by_name = {p.name: p for p in params}
    return [by_name[n] for n in names]


def _thesis_table(algorithm: str, env: str) -> list[Param]:
    """A thesis-code agent's parameters: the correct agents' step sizes and decays (the same
    meaning, defaults and checks), its switches, and its mountain car's start."""
    params = [*_named(_AGENT, "alpha_theta", "alpha_w", "alpha_r", "lambda_theta", "lambda_w"),
              Param("truncated", False, bool, anything, "truncated normal (true) or unbounded normal (false)")]
    if algorithm == "thesis_catv":
        params += _named(_CATV, "epsilon")
    if algorithm == "thesis_double_ac":
        params += _named(_DOUBLE_AC, "alpha_theta_hat", "alpha_w_hat")
    if env == "mountaincar":
        params.append(Param("fixed_start", True, bool, anything,
                            "every reset at 0.6 (the code's unsigned division), else uniform on [0.6, 0.8]"))
    return params + [Param(name, True, bool, anything, f"as the thesis code: {doc}")
                     for name, doc in SWITCHES[algorithm].items()]


def parameter_table(env: str, algorithm: str) -> dict[str, Param]:
    """Every parameter that applies to this environment and algorithm, by name."""
    check_env_algorithm(env, algorithm)
    if algorithm in THESIS:
        return {p.name: p for p in _thesis_table(algorithm, env)}
    params = list(_AGENT if algorithm != "ac" else [_SINGLE_LEVEL if p.name == "n_types" else p for p in _AGENT])
    if algorithm == "double_ac":
        params += _DOUBLE_AC
    if algorithm == "catv":
        params += _CATV
    e = environment(env)
    params += e.constant_params() + e.tile_params() + _TILES_COMMON
    return {p.name: p for p in params}


def all_parameter_names() -> set[str]:
    """Every name of the namespace, whatever the environment or algorithm."""
    return {name for env in ENVIRONMENTS for alg in algorithms_of(env) for name in parameter_table(env, alg)}


def check_env_algorithm(env: str, algorithm: str) -> None:
    environment(env)
    if algorithm not in ALGORITHMS:
        raise ParameterError(
            "algorithm", f"unknown algorithm {algorithm!r}; known: {', '.join(ALGORITHMS)}"
        )
    if algorithm not in algorithms_of(env):
        raise ParameterError("algorithm", f"{algorithm!r} runs the thesis code's own environments only: "
                             f"{', '.join(THESIS_ENVS)}, not {env!r}")


def _coerce(p: Param, value: Any) -> Any:
    """The value as the parameter's type, or a ParameterError naming it."""
    if p.kind is bool:
        if not isinstance(value, bool):
            raise ParameterError(p.name, f"must be true or false, not {value!r}")
        return value
    if p.kind is int:
        if isinstance(value, bool) or not isinstance(value, int | float) or value != int(value):
            raise ParameterError(p.name, f"must be an integer, not {value!r}")
        return int(value)
    if p.kind is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ParameterError(p.name, f"must be a number, not {value!r}")
        try:
            return float(value)
        except OverflowError:
            raise ParameterError(p.name, "must be finite") from None
    if not isinstance(value, str):
        raise ParameterError(p.name, f"must be a string, not {value!r}")
    return value


def resolve_params(env: str, algorithm: str, params: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The full parameter set (defaults filled in), validated; sorted by name.

    Raises ParameterError naming the first offending parameter.
    """
    table = parameter_table(env, algorithm)
    given = dict(params or {})
    for name in sorted(given):
        if name not in table:
            if name in all_parameter_names():
                raise ParameterError(name, f"does not apply to env {env!r} with algorithm {algorithm!r}")
            raise ParameterError(name, "unknown parameter")
    resolved: dict[str, Any] = {}
    for name, p in table.items():
        value = _coerce(p, given[name]) if name in given else p.default
        problem = p.check(value)
        if problem:
            raise ParameterError(name, problem)
        resolved[name] = value
    if algorithm not in THESIS:
        _check_relations(env, algorithm, resolved, table)
    return dict(sorted(resolved.items()))


def _check_relations(env: str, algorithm: str, r: dict[str, Any], table: dict[str, Param]) -> None:
    # a resolved set (as stored) carries the default; another value would be a setting with no effect
    if r.get("shared_critic") and r["alpha_w_hat"] != table["alpha_w_hat"].default:
        raise ParameterError("alpha_w_hat", "does not apply with shared_critic: there is no type-level critic",
                             relation=True)
    e = environment(env)
    for v in e.variables:
        if not r[f"low_{v.name}"] < r[f"high_{v.name}"]:
            raise ParameterError(f"high_{v.name}", f"must be greater than low_{v.name}", relation=True)
    e.relations(r)
    n_weights = weight_count(env, algorithm, r)
    if n_weights > MAX_WEIGHTS:
        raise ParameterError(
            "offsets", f"the tile coding needs {n_weights:,} weights, more than the limit {MAX_WEIGHTS:,}",
            relation=True)


def tile_variables(env: str, r: Mapping[str, Any]) -> list[tuple[float, float, int]]:
    """(low, high, tiles) of each state variable, in state order."""
    return [(r[f"low_{v.name}"], r[f"high_{v.name}"], r[f"tiles_{v.name}"]) for v in environment(env).variables]


def feature_count(env: str, r: Mapping[str, Any]) -> int:
    """Length of the feature vector of design §2 for these tile parameters."""
    k = r["offsets"]
    cells = [n + 1 for _, _, n in tile_variables(env, r)]
    total = 1 + k * sum(cells)
    for i in range(len(cells)):
        for j in range(i + 1, len(cells)):
            total += k * k * cells[i] * cells[j]
    return total


def learner_count(algorithm: str, n_types: int, shared_critic: bool = False) -> int:
    """Weight vectors an agent keeps: critic, actor mean and actor spread per type (+ the type
    level: its softmax rows and, without a shared critic, its own critic)."""
    if algorithm != "double_ac":
        return 3 * n_types
    return 3 * n_types + n_types + (0 if shared_critic else 1)


def weight_count(env: str, algorithm: str, r: Mapping[str, Any]) -> int:
    n_types = 1 if algorithm == "ac" else r["n_types"]
    return feature_count(env, r) * learner_count(algorithm, n_types, bool(r.get("shared_critic")))
