"""What an environment declares (design §1), the registry every other part reads, and the
compile-time dispatch that lets one trial kernel run any registered environment.

An environment is one module under ``core/envs/`` with a module-level ``ENVIRONMENT``:
its constants (a NamedTuple class with defaults, which is also what its compiled step
receives), their checks and meanings, its state variables with their tile ranges, its
offsets, its compiled step and reset, and what ``events`` counts.  ``core.envs`` finds
and registers every such module; an environment defined elsewhere (a test's) calls
``register`` itself.

The kernel calls ``env_step(constants, ...)``, ``env_reset`` and ``env_observe``; numba
types a NamedTuple by its class, so each environment's constants give the kernel its
own compiled specialisation with that environment's step inlined -- no dispatch on an
integer in the loop, and a new environment never touches the kernel.
"""

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from numba.extending import overload

from core.checks import Check, Param, finite, int_range
from core.errors import ParameterError


@dataclass(frozen=True)
class TileVariable:
    """A state variable as the tile coder sees it: its name and default range and tiles."""

    name: str
    low: float
    high: float
    tiles: int


@dataclass(frozen=True)
class Environment:
    name: str
    doc: str  # one line: what the problem is
    # NamedTuple class of the constants with their defaults; an instance is the step's ``p``
    constants: type
    # per constant: (allowed values, one line of meaning); every constant has one
    checks: Mapping[str, tuple[Check, str]]
    # the tiled variables, in the order ``observe`` gives them; the state is as long
    variables: tuple[TileVariable, ...]
    offsets: int  # tilings per variable (k) by default
    # compiled ``step(state, action, p) -> (reward, terminal, event)``, stepping ``state`` in
    # place; a terminal step is followed by a reset
    step: Any
    reset: Any  # compiled ``reset(rng, p, state)``: a start state written into ``state``
    events: str  # what the trial's ``events`` counts
    action: str  # how the action in [-1, 1] acts on the problem
    type_split: str  # the natural split of the action space into types
    # compiled ``observe(state, p, out)`` writing the tiled variables, when they are not the state itself
    observe: Any = None
    # checks between constants that one range cannot say (raise ParameterError with relation=True)
    relations: Callable[[Mapping[str, Any]], None] = field(default=lambda r: None)

    def __post_init__(self) -> None:
        fields = self.constants._fields  # type: ignore[attr-defined]  # a NamedTuple class
        if sorted(fields) != sorted(self.checks):
            raise ValueError(f"environment {self.name!r}: every constant needs a check and a meaning "
                             f"(constants {sorted(fields)}, checks {sorted(self.checks)})")

    def constant_params(self) -> list[Param]:
        defaults = self.constants._field_defaults  # type: ignore[attr-defined]
        return [Param(name, float(defaults[name]), float, check, doc) for name, (check, doc) in self.checks.items()]

    def tile_params(self) -> list[Param]:
        out = [Param("offsets", self.offsets, int, int_range(1, 64), "tilings per variable (offsets k)")]
        for v in self.variables:
            out += [
                Param(f"low_{v.name}", v.low, float, finite, f"tiled range of {v.name}: low end"),
                Param(f"high_{v.name}", v.high, float, finite, f"tiled range of {v.name}: high end"),
                Param(f"tiles_{v.name}", v.tiles, int, int_range(1, 1000), f"tiles across the range of {v.name}"),
            ]
        return out

    def make_constants(self, r: Mapping[str, Any]) -> Any:
        """The constants of a resolved parameter set, as the compiled step takes them."""
        return self.constants(**{name: float(r[name]) for name in self.checks})


ENVIRONMENTS: dict[str, Environment] = {}
_BY_CONSTANTS: dict[type, Environment] = {}


def register(env: Environment) -> Environment:
    """Make ``env`` known to every part of mlsweep (validation, the kernel, the service)."""
    known = ENVIRONMENTS.get(env.name)
    if known is not None and known is not env:
        raise ValueError(f"an environment named {env.name!r} is registered already")
    ENVIRONMENTS[env.name] = env
    _BY_CONSTANTS[env.constants] = env
    return env


def environment(name: str) -> Environment:
    """The registered environment of that name, or a ParameterError naming the known ones."""
    if name not in ENVIRONMENTS:
        raise ParameterError("env", f"unknown environment {name!r}; known: {', '.join(ENVIRONMENTS)}")
    return ENVIRONMENTS[name]


# The kernel's view of an environment, chosen by the type of its constants when numba compiles.

def env_step(p: Any, state: Any, action: float) -> tuple[float, bool, bool]:
    """(reward, terminal, event) of one step of the environment whose constants ``p`` are."""
    env = _BY_CONSTANTS[type(p)]
    return env.step(state, action, p)


def env_reset(p: Any, rng: Any, state: Any) -> None:
    _BY_CONSTANTS[type(p)].reset(rng, p, state)


def env_observe(p: Any, state: Any, out: Any) -> Any:
    """The tiled variables of ``state``: ``state`` itself, or ``out`` written by ``observe``."""
    env = _BY_CONSTANTS[type(p)]
    if env.observe is None:
        return state
    env.observe(state, p, out)
    return out


def _compiled_env(p: Any) -> Environment:
    return _BY_CONSTANTS[p.instance_class]


@overload(env_step, inline="always", jit_options={"error_model": "numpy"})
def _env_step(p: Any, state: Any, action: Any) -> Callable[..., Any]:
    step = _compiled_env(p).step

    def impl(p: Any, state: Any, action: Any) -> Any:
        return step(state, action, p)
    return impl


@overload(env_reset, inline="always", jit_options={"error_model": "numpy"})
def _env_reset(p: Any, rng: Any, state: Any) -> Callable[..., Any]:
    reset = _compiled_env(p).reset

    def impl(p: Any, rng: Any, state: Any) -> None:
        reset(rng, p, state)
    return impl


@overload(env_observe, inline="always", jit_options={"error_model": "numpy"})
def _env_observe(p: Any, state: Any, out: Any) -> Callable[..., Any]:
    observe = _compiled_env(p).observe
    if observe is None:
        def same(p: Any, state: Any, out: Any) -> Any:
            return state
        return same

    def impl(p: Any, state: Any, out: Any) -> Any:
        observe(state, p, out)
        return out
    return impl
