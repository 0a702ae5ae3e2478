"""An environment that lives only in the tests: a point on a line, pushed towards a target.

It is registered here and nowhere else, so that a test can show that an environment is a
plug-in: this module, imported (or named in ``MLSWEEP_ENVIRONMENTS``), is all it takes
for ``core.run_trial``, ``GET /envs`` and a sweep through the service to run it.
"""

from typing import NamedTuple

from core.checks import finite, positive
from core.compiled import compiled
from core.envs import Environment, TileVariable, register


class CorridorParams(NamedTuple):
    speed: float = 0.1
    target: float = 0.5
    tolerance: float = 0.05


@compiled
def corridor_step(state, action, p):
    x = min(max(state[0] + p.speed * min(max(action, -1.0), 1.0), -1.0), 1.0)
    state[0] = x
    arrived = abs(x - p.target) < p.tolerance
    return (0.0 if arrived else -1.0), arrived, arrived


@compiled
def corridor_reset(rng, p, state):
    state[0] = -1.0 + 2.0 * rng.random()


ENVIRONMENT = register(Environment(
    name="corridor",
    doc="a point on [-1, 1] moved by the action; -1 every step until it is at the target",
    constants=CorridorParams,
    checks={"speed": (positive, "the move of the action 1"), "target": (finite, "where the point should be"),
            "tolerance": (positive, "how near counts as there")},
    variables=(TileVariable("x", -1.0, 1.0, 8),),
    offsets=4,
    step=corridor_step,
    reset=corridor_reset,
    events="arrivals",
    action="x += speed * clip(a, -1, 1)",
    type_split="left or right",
))
