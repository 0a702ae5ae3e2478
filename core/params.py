"""The flat parameter namespace of design §1–§3: names, defaults, checks.

A sweep spec may name any agent, environment or tile-coding parameter; this
module is the one place that knows which names exist, which apply to which
environment and algorithm, what their defaults are and what values are allowed.
``resolve_params`` turns a partial mapping into the full, validated set that
``run_trial`` and the results database store.
"""

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from core.envs.cartpole import STATE_NAMES as CARTPOLE_VARS
from core.envs.cartpole import CartPoleParams
from core.envs.mountaincar import STATE_NAMES as MOUNTAINCAR_VARS
from core.envs.mountaincar import MountainCarParams
from core.errors import ParameterError

ENVS = ("cartpole", "mountaincar")
ALGORITHMS = ("ac", "double_ac", "catv")

# The largest weight table a trial may allocate (float64 entries, all learners):
# a guard against grids that would exhaust a worker's memory.
MAX_WEIGHTS = 20_000_000


@dataclass(frozen=True)
class Range:
    """The allowed values of a number (always finite), checked here and said as JSON Schema."""

    text: str  # what the error says, e.g. "must be in [0, 1)"
    low: float | None = None
    high: float | None = None
    low_open: bool = False
    high_open: bool = False

    def __call__(self, v: float) -> str | None:
        try:
            ok = math.isfinite(v)
        except OverflowError:  # an integer beyond every float
            return self.text
        if self.low is not None:
            ok = ok and (v > self.low if self.low_open else v >= self.low)
        if self.high is not None:
            ok = ok and (v < self.high if self.high_open else v <= self.high)
        return None if ok else self.text

    def json_schema(self) -> dict[str, Any]:
        out: dict[str, Any] = {}
        if self.low is not None:
            out["exclusiveMinimum" if self.low_open else "minimum"] = self.low
        if self.high is not None:
            out["exclusiveMaximum" if self.high_open else "maximum"] = self.high
        return out


@dataclass(frozen=True)
class Choice:
    """One of a few strings."""

    choices: tuple[str, ...]

    def __call__(self, v: str) -> str | None:
        return None if v in self.choices else f"must be one of {', '.join(map(repr, self.choices))}"

    def json_schema(self) -> dict[str, Any]:
        return {"enum": list(self.choices)}


@dataclass(frozen=True)
class Anything:
    """Every value of the parameter's type."""

    def __call__(self, v: Any) -> str | None:
        return None

    def json_schema(self) -> dict[str, Any]:
        return {}


Check = Range | Choice | Anything
JSON_TYPES = {float: "number", int: "integer", bool: "boolean", str: "string"}


@dataclass(frozen=True)
class Param:
    name: str
    default: Any
    kind: type
    check: Check
    doc: str

    def json_schema(self) -> dict[str, Any]:
        """The parameter as JSON Schema: type, range or choices, default and meaning."""
        return {"type": JSON_TYPES[self.kind], **self.check.json_schema(), "default": self.default,
                "description": self.doc}


_positive = Range("must be positive and finite", low=0, low_open=True)
_finite = Range("must be finite")
_non_negative = Range("must be non-negative and finite", low=0)
_unit_open_right = Range("must be in [0, 1)", 0, 1, high_open=True)
_unit_closed = Range("must be in [0, 1]", 0, 1)
_unit_open = Range("must be in (0, 1)", 0, 1, low_open=True, high_open=True)
_any = Anything()


def _int_range(lo: int, hi: int) -> Range:
    return Range(f"must be an integer from {lo} to {hi}", lo, hi)


def _one_of(*choices: str) -> Choice:
    return Choice(choices)


_AGENT = [
    Param("alpha_theta", 0.001, float, _positive, "low-level actor step size"),
    Param("alpha_w", 0.001, float, _positive, "low-level critic step size"),
    Param("alpha_r", 0.05, float, _positive, "average-reward step size"),
    Param("lambda_theta", 0.75, float, _unit_open_right, "actor trace decay"),
    Param("lambda_w", 0.9375, float, _unit_open_right, "critic trace decay"),
    Param("truncated", False, bool, _any, "truncated normal (true) or clipped normal (false)"),
    Param("n_types", 2, int, _int_range(1, 16), "number of action types"),
    Param("trace_threshold", 0.05, float, _unit_open, "trace truncation: L = ceil(ln thr / ln lambda)"),
    Param("actor_step_scaling", "variance", str, _one_of("variance", "none"),
          "scale the actor step by the sampling variance"),
    Param("reset_value", "bootstrap", str, _one_of("bootstrap", "zero"),
          "V(s') at a terminal transition: the fresh start state's value, or 0"),
]
_SINGLE_LEVEL = Param("n_types", 1, int, Range("algorithm 'ac' is single-level: n_types must be 1", 1, 1),
                      "number of action types (one: single-level)")
_DOUBLE_AC = [
    Param("alpha_theta_hat", 0.01, float, _positive, "high-level (action-type) actor step size"),
    Param("alpha_w_hat", 0.001, float, _positive, "high-level critic step size"),
    Param("type_features", "binary", str, _one_of("binary", "weighted"),
          "features of the type level: binary tiles, or the weighted ones of §2"),
]
_CATV = [
    Param("epsilon", 0.1, float, _unit_closed, "action-type exploration"),
    Param("greedy_type", "argmax", str, _one_of("argmax", "first"),
          "the greedy type, in the choice and the TD target: the critics' argmax, or always the first "
          "(the thesis' code, whose NaN comparison never picked another; design §0)"),
]

_TILES_COMMON = [
    Param("tile_weight_exponent", 0.5, float, _non_negative,
          "feature weight T_S^-exponent before normalising"),
    Param("normalize_features", True, bool, _any, "unit-norm weighted features (false: binary)"),
]

# (variable, low, high, tiles) of design §2's defaults.
_TILE_DEFAULTS = {
    "cartpole": (10, [("x", -4.8, 4.8, 10), ("x_dot", -4.0, 4.0, 20),
                      ("theta", -0.419, 0.419, 10), ("theta_dot", -2.75, 2.75, 20)]),
    "mountaincar": (16, [("position", -1.2, 0.6, 10), ("velocity", -0.07, 0.07, 10)]),
}
assert [v for v, *_ in _TILE_DEFAULTS["cartpole"][1]] == list(CARTPOLE_VARS)
assert [v for v, *_ in _TILE_DEFAULTS["mountaincar"][1]] == list(MOUNTAINCAR_VARS)

_ENV_DEFAULTS: dict[str, CartPoleParams | MountainCarParams] = {"cartpole": CartPoleParams(),
                                                               "mountaincar": MountainCarParams()}
_ENV_CHECKS: dict[str, Check] = {
    "goal_velocity": _finite, "min_position": _finite, "max_position": _finite,
    "goal_position": _finite, "start_low": _finite, "start_high": _finite,
    "gravity": _non_negative,
}


def _env_params(env: str) -> list[Param]:
    defaults = _ENV_DEFAULTS[env]
    return [
        Param(name, value, float, _ENV_CHECKS.get(name, _positive), f"{env} constant")
        for name, value in defaults._asdict().items()
    ]


def _tile_params(env: str) -> list[Param]:
    offsets, variables = _TILE_DEFAULTS[env]
    out = [Param("offsets", offsets, int, _int_range(1, 64), "tilings per variable (offsets k)")]
    for var, lo, hi, n in variables:
        out += [
            Param(f"low_{var}", lo, float, _finite, f"tiled range of {var}: low end"),
            Param(f"high_{var}", hi, float, _finite, f"tiled range of {var}: high end"),
            Param(f"tiles_{var}", n, int, _int_range(1, 1000), f"tiles across the range of {var}"),
        ]
    return out + _TILES_COMMON


def parameter_table(env: str, algorithm: str) -> dict[str, Param]:
    """Every parameter that applies to this environment and algorithm, by name."""
    check_env_algorithm(env, algorithm)
    params = list(_AGENT if algorithm != "ac" else [_SINGLE_LEVEL if p.name == "n_types" else p for p in _AGENT])
    if algorithm == "double_ac":
        params += _DOUBLE_AC
    if algorithm == "catv":
        params += _CATV
    params += _env_params(env) + _tile_params(env)
    return {p.name: p for p in params}


def all_parameter_names() -> set[str]:
    """Every name of the namespace, whatever the environment or algorithm."""
    return {name for env in ENVS for alg in ALGORITHMS for name in parameter_table(env, alg)}


def check_env_algorithm(env: str, algorithm: str) -> None:
    if env not in ENVS:
        raise ParameterError("env", f"unknown environment {env!r}; known: {', '.join(ENVS)}")
    if algorithm not in ALGORITHMS:
        raise ParameterError(
            "algorithm", f"unknown algorithm {algorithm!r}; known: {', '.join(ALGORITHMS)}"
        )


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
    names = all_parameter_names()
    for name in sorted(given):
        if name not in table:
            if name in names:
                raise ParameterError(name, f"does not apply to env {env!r} with algorithm {algorithm!r}")
            raise ParameterError(name, "unknown parameter")
    resolved: dict[str, Any] = {}
    for name, p in table.items():
        value = _coerce(p, given[name]) if name in given else p.default
        problem = p.check(value)
        if problem:
            raise ParameterError(name, problem)
        resolved[name] = value
    _check_relations(env, algorithm, resolved)
    return dict(sorted(resolved.items()))


def _check_relations(env: str, algorithm: str, r: dict[str, Any]) -> None:
    for var, *_ in _TILE_DEFAULTS[env][1]:
        if not r[f"low_{var}"] < r[f"high_{var}"]:
            raise ParameterError(f"high_{var}", f"must be greater than low_{var}", relation=True)
    if env == "mountaincar":
        if not r["min_position"] < r["max_position"]:
            raise ParameterError("max_position", "must be greater than min_position", relation=True)
        if not r["start_low"] <= r["start_high"]:
            raise ParameterError("start_high", "must be at least start_low", relation=True)
    n_weights = weight_count(env, algorithm, r)
    if n_weights > MAX_WEIGHTS:
        raise ParameterError(
            "offsets", f"the tile coding needs {n_weights:,} weights, more than the limit {MAX_WEIGHTS:,}",
            relation=True)


def tile_variables(env: str, r: Mapping[str, Any]) -> list[tuple[float, float, int]]:
    """(low, high, tiles) of each state variable, in state order."""
    return [(r[f"low_{v}"], r[f"high_{v}"], r[f"tiles_{v}"]) for v, *_ in _TILE_DEFAULTS[env][1]]


def feature_count(env: str, r: Mapping[str, Any]) -> int:
    """Length of the feature vector of design §2 for these tile parameters."""
    k = r["offsets"]
    cells = [n + 1 for _, _, n in tile_variables(env, r)]
    total = 1 + k * sum(cells)
    for i in range(len(cells)):
        for j in range(i + 1, len(cells)):
            total += k * k * cells[i] * cells[j]
    return total


def learner_count(algorithm: str, n_types: int) -> int:
    """Weight vectors an agent keeps: critic, actor mean and actor spread per type (+ the type level)."""
    return 3 * n_types + (1 + n_types if algorithm == "double_ac" else 0)


def weight_count(env: str, algorithm: str, r: Mapping[str, Any]) -> int:
    n_types = 1 if algorithm == "ac" else r["n_types"]
    return feature_count(env, r) * learner_count(algorithm, n_types)


def env_params(env: str, r: Mapping[str, Any]) -> CartPoleParams | MountainCarParams:
    cls = CartPoleParams if env == "cartpole" else MountainCarParams
    return cls(**{name: r[name] for name in cls._fields})
