"""What a trial costs: for packing small trials into Ray tasks of about the same work, and
for the estimate of a sweep's work that a submit prints before anything runs.

A trial's time is a set-up (its parameters resolved, its learners built, its result sent)
plus a cost per step that depends on the environment and the algorithm -- and on what the
agent learns, which no table knows in advance: so both are learnt from the trials that
finish (an exponentially weighted mean, quick to follow a sweep whose agents speed up or
slow down), starting from what the database's finished trials measured (``from_observed``) or, on an
empty one, from priors measured on the thesis' own configurations on a 2-core machine of ours.
"""

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field

# seconds per step where nothing of the kind has finished yet: cart pole and mountain car as
# `bench/bench_core.py --estimate-only --calibrate` measured them over 5 full-length trials of
# each thesis sweep's own configurations (2-core VM, 2026-12-16; mountain car the mean of two
# runs); pendulum and acrobot are earlier rough figures, not yet calibrated on their sweeps
PRIOR_PER_STEP = {("cartpole", "ac"): 1.6e-6, ("cartpole", "catv"): 3.5e-6, ("cartpole", "double_ac"): 4.6e-6,
                  ("mountaincar", "ac"): 1.4e-6, ("mountaincar", "catv"): 1.8e-6, ("mountaincar", "double_ac"): 2.2e-6,
                  ("pendulum", "ac"): 3e-6, ("pendulum", "catv"): 4e-6, ("pendulum", "double_ac"): 6e-6,
                  ("acrobot", "ac"): 6e-6, ("acrobot", "catv"): 8e-6, ("acrobot", "double_ac"): 12e-6,
                  # the thesis code's agents, one run of each at its defaults (2026-12-16): dense loops
                  ("cartpole", "thesis_ac"): 30e-6, ("cartpole", "thesis_catv"): 93e-6,
                  ("cartpole", "thesis_double_ac"): 800e-6, ("mountaincar", "thesis_ac"): 15e-6,
                  ("mountaincar", "thesis_catv"): 39e-6, ("mountaincar", "thesis_double_ac"): 129e-6}
UNKNOWN_PER_STEP = 10e-6  # a plug-in environment's, until one of its trials finishes
PRIOR_SETUP = 1e-3  # seconds a trial costs besides its steps (about 0.5 ms on cart pole, rounded up)
WEIGHT = 0.2  # of the newest trial in the running means


@dataclass
class CostModel:
    per_step: dict[tuple[str, str], float] = field(default_factory=dict)
    setup: float = PRIOR_SETUP

    @classmethod
    def from_observed(cls, observed: Mapping[tuple[str, str], tuple[float, int]]) -> "CostModel":
        """A model that starts from measured (seconds, steps) per environment and algorithm."""
        return cls(per_step={k: seconds / steps for k, (seconds, steps) in observed.items() if steps > 0})

    def estimate(self, env: str, algorithm: str, steps: int) -> float:
        """Seconds the trial is expected to take in a task."""
        rate = self.per_step.get((env, algorithm), PRIOR_PER_STEP.get((env, algorithm), UNKNOWN_PER_STEP))
        return self.setup + steps * rate

    def observe(self, env: str, algorithm: str, steps: int, kernel_seconds: float, setup_seconds: float) -> None:
        """A finished trial: its steps took ``kernel_seconds`` (CPU time, where it is known), the
        rest of it (building its learners, the task around it) ``setup_seconds``."""
        key = (env, algorithm)
        rate = kernel_seconds / steps
        self.per_step[key] = rate if key not in self.per_step else (1 - WEIGHT) * self.per_step[key] + WEIGHT * rate
        self.setup = (1 - WEIGHT) * self.setup + WEIGHT * max(0.0, setup_seconds)


def work(model: CostModel, trials: Iterable[tuple[str, str, int, int]]) -> float:
    """Seconds of work of (env, algorithm, steps, how many trials) groups, on one CPU."""
    return sum(n * model.estimate(env, algorithm, steps) for env, algorithm, steps, n in trials)
