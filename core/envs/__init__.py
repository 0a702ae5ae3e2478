"""The two continuing environments of design §1, and ``step`` for checking them."""

from collections.abc import Mapping

import numpy as np

from core.envs.cartpole import CartPoleParams, cartpole_reset, cartpole_step
from core.envs.mountaincar import MountainCarParams, mountaincar_reset, mountaincar_step
from core.errors import ParameterError

PARAMS: dict[str, type[CartPoleParams] | type[MountainCarParams]] = {
    "cartpole": CartPoleParams, "mountaincar": MountainCarParams}
STEPS = {"cartpole": cartpole_step, "mountaincar": mountaincar_step}
RESETS = {"cartpole": cartpole_reset, "mountaincar": mountaincar_reset}
# The code the trial kernel switches on.
ENV_CODES = {"cartpole": 0, "mountaincar": 1}


def env_param_array(env: str, params: Mapping[str, float] | None = None) -> np.ndarray:
    """The environment's constants (defaults overridden by ``params``) as the kernels read them."""
    if env not in PARAMS:
        raise ParameterError("env", f"unknown environment {env!r}; known: {', '.join(PARAMS)}")
    cls = PARAMS[env]
    for name in params or {}:
        if name not in cls._fields:
            raise ParameterError(name, f"not a parameter of {env!r}")
    return np.array(cls(**{k: float(v) for k, v in (params or {}).items()}), dtype=np.float64)


def step(
    env: str, state: np.ndarray, action: float, params: Mapping[str, float] | None = None
) -> tuple[np.ndarray, float, bool]:
    """One step of the dynamics, without the reset: ``(next_state, reward, terminal)``."""
    p = env_param_array(env, params)
    nxt = np.array(state, dtype=np.float64)  # a copy: the kernels step in place
    reward, terminal = STEPS[env](nxt, float(action), p)
    return nxt, float(reward), bool(terminal)


__all__ = ["CartPoleParams", "MountainCarParams", "step", "env_param_array", "ENV_CODES"]
