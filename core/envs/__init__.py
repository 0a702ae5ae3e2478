"""The environments of design §1, one module each, found here and registered; and
``step`` for checking one against its reference.

Every module of this package but ``environment`` declares an ``ENVIRONMENT``; adding a
problem is adding such a module (and its tests), and no other file changes.  Modules
elsewhere that call ``register`` are imported when named in ``MLSWEEP_ENVIRONMENTS``
(comma-separated module names), so that every process of a sweep -- the service, the
dispatcher, each Ray worker -- knows the same environments.
"""

import importlib
import pkgutil
from collections.abc import Mapping

import numpy as np

from core.compile_cache import plugin_modules
from core.envs.environment import ENVIRONMENTS, Environment, TileVariable, environment, register
from core.errors import ParameterError

for _info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
    if _info.name != "environment":
        register(importlib.import_module(f"{__name__}.{_info.name}").ENVIRONMENT)
for _module in plugin_modules():
    importlib.import_module(_module)
# the environments every process sharing this version's compile cache knows (core.compile_cache):
# kernels for these may be cached; one registered later, by a module imported on its own (a
# script's, a test's), is compiled in its process only (core.trial)
SHARED = frozenset(ENVIRONMENTS)


def constants_of(env: str, params: Mapping[str, float] | None = None) -> object:
    """The environment's constants (defaults overridden by ``params``) as its compiled step takes them."""
    e = environment(env)
    for name in params or {}:
        if name not in e.checks:
            raise ParameterError(name, f"not a parameter of {env!r}")
    defaults = e.constants._field_defaults  # type: ignore[attr-defined]  # a NamedTuple class
    return e.make_constants({**defaults, **(params or {})})


def step(
    env: str, state: np.ndarray, action: float, params: Mapping[str, float] | None = None
) -> tuple[np.ndarray, float, bool]:
    """One step of the dynamics, without the reset: ``(next_state, reward, terminal)``."""
    p = constants_of(env, params)
    nxt = np.array(state, dtype=np.float64)  # a copy: the kernels step in place
    reward, terminal, _ = environment(env).step(nxt, float(action), p)
    return nxt, float(reward), bool(terminal)


__all__ = ["ENVIRONMENTS", "SHARED", "Environment", "TileVariable", "constants_of", "environment", "register", "step"]
